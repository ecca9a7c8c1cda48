// End-to-end tests of the interactive page in the browser under test (support.mjs) on the WebGL2 path: dragging,
// sliders, the URL, import and export, bad input, pixels where the model puts things,
// keyboard-only operation, playback, and heavy settings that must not freeze the page.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import {
  shareBrowser, openPage, waitForFrames, waitForStill, hashFor, result,
  checkCanvas, decodePng, COLOURS, sameColour, offeredFile, fillField, canvasShot,
} from './support.mjs';

const VIEWPORT = { width: 1280, height: 800 };
const AROUND = { target: [53.1, 55.6], obstacles: [{ circle: { center: [56.3, 44.4], radius: 5.1 } }] };
const ALL = ['knowledge', 'obstacles', 'construction', 'straight', 'ghosts', 'path', 'target', 'figure'];

const shared = shareBrowser();

async function open(hash = '', options = {}) {
  const { page, problems } = await openPage(shared.browser, `${shared.server.url}?backend=webgl2${hash}`, { viewport: VIEWPORT, ...options });
  await waitForFrames(page);
  await waitForStill(page);
  return { page, problems };
}

/** The CSS-pixel position in the page of a world point (cm). */
async function pagePoint(page, [x, y]) {
  const view = JSON.parse(await page.getAttribute('#scene', 'data-view'));
  const box = await page.locator('#scene').boundingBox();
  const ratio = await page.evaluate(() => devicePixelRatio);
  return { x: box.x + (view.originX + x * view.scale) / ratio, y: box.y + (view.originY - y * view.scale) / ratio };
}

async function setRange(page, id, value) {
  await page.$eval(`#${id}`, (el, v) => {
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, value);
}

/** Waits until the URL holds a scenario for which `accept(scenario, arg)` is true (the page
 * rewrites its URL at most every 250 ms); returns that scenario. */
async function urlScenario(page, accept, arg = null) {
  await page.waitForFunction(([source, arg]) => {
    const part = location.hash.slice(1).split('&').find((p) => p.startsWith('s='));
    return part && new Function('s', 'arg', `return (${source})(s, arg)`)(JSON.parse(decodeURIComponent(part.slice(2))), arg);
  }, [accept.toString(), arg]);
  return scenarioInUrl(page.url());
}

function scenarioInUrl(url) {
  const hash = new URL(url).hash;
  const part = hash.slice(1).split('&').find((p) => p.startsWith('s='));
  return JSON.parse(decodeURIComponent(part.slice(2)));
}

describe('the interactive page', { timeout: 180_000 }, () => {
  test('dragging the target replans and changes the status line and the URL', async () => {
    const { page, problems } = await open();
    const before = await page.textContent('#status');
    const from = await pagePoint(page, [60, 45]);
    const to = await pagePoint(page, [75, 20]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) {
      await page.mouse.move(from.x + ((to.x - from.x) * i) / 5, from.y + ((to.y - from.y) * i) / 5);
    }
    await page.mouse.up();
    await page.waitForFunction((b) => document.getElementById('status').textContent !== b, before);
    const plan = await result(page);
    assert.ok(Math.hypot(plan.target[0] - 75, plan.target[1] - 20) < 1, `the target is at ${plan.target}`);
    assert.ok(Math.hypot(plan.contact[0] - 75, plan.contact[1] - 20) < 3, 'the figure reaches for it');
    const inUrl = await urlScenario(page, (s, t) => s.target[0] === t[0] && s.target[1] === t[1], plan.target);
    assert.deepEqual(inUrl.target, plan.target);
    assert.deepEqual(problems, []);
  });

  test('moving a slider updates the scene, the read-out and the URL', async () => {
    const { page } = await open(hashFor({}, ALL));
    const before = await canvasShot(page);
    const weightsBefore = (await result(page)).target_posture;
    await setRange(page, 'w_d', 0.21);
    await page.waitForFunction(() => document.getElementById('w_d-value').textContent === '0.21 (wv 0.79)');
    assert.equal((await urlScenario(page, (s) => s.params?.w_d === 0.21)).params.w_d, 0.21);
    const plan = await result(page);
    assert.notDeepEqual(plan.target_posture, weightsBefore, 'the target posture changes with wd');
    const after = await canvasShot(page);
    assert.notDeepEqual(decodePng(after).pixel(10, 10), undefined);
    assert.ok(!before.equals(after), 'the scene is redrawn');
  });

  test('a saved URL restores exactly the same result', async () => {
    const { page } = await open(hashFor(AROUND, ALL));
    await setRange(page, 'k_hip', 150);
    await setRange(page, 'clearance', 7.5);
    await page.click('#add-rect');
    await waitForStill(page);
    await urlScenario(page, (s) => s.obstacles?.length === 2 && s.avoidance?.clearance === 7.5);
    const saved = page.url();
    const expected = await result(page);
    await page.close();
    const { page: again } = await openPage(shared.browser, saved, { viewport: VIEWPORT });
    await waitForFrames(again);
    await waitForStill(again);
    assert.deepEqual(await result(again), expected);
    assert.equal(await again.$eval('#layer-attempts', (e) => e.checked), false);
    assert.equal(await again.$eval('#layer-knowledge', (e) => e.checked), true);
  });

  test('an invalid import or link shows an error naming the problem and keeps the state', async () => {
    const { page } = await open(hashFor(AROUND, ALL));
    const before = await result(page);
    for (const [contents, problem] of [
      ['{"params": {"w_d": 7}}', /Not applied: params\.w_d: the spatial error weight must be a number from 0 to 1, got 7/],
      ['{"target": [1, 2', /Not applied: the file is not a scenario \(target: EOF while parsing/],
      ['{"obstacles": [{"circle": {"center": [20, 17], "radius": 3}}]}', /Not applied: obstacles\[0\]: the start posture's forearm already touches this obstacle/],
    ]) {
      await page.setInputFiles('#import-scenario', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(contents) });
      await page.waitForFunction(
        ([source, flags]) => new RegExp(source, flags).test(document.querySelector('#status.error')?.textContent ?? ''),
        [problem.source, problem.flags],
      );
      assert.deepEqual(await result(page), before, 'the previous state is kept');
    }
    await page.setInputFiles('#import-scenario', { name: 'good.json', mimeType: 'application/json', buffer: Buffer.from('{"target": [70, 30]}') });
    await page.waitForFunction(() => !document.getElementById('status').classList.contains('error'));
    assert.deepEqual((await result(page)).target, [70, 30]);

    const { page: link } = await openPage(shared.browser, `${shared.server.url}?backend=webgl2#s=%7Bnot%20json`, { viewport: VIEWPORT });
    await waitForFrames(link);
    assert.match(await link.textContent('#status'), /the link's scenario could not be read \(scenario: .*\); showing the default instead/);
    assert.deepEqual((await result(link)).target, [60, 45]);
  });

  test('an out-of-range value typed into a control is refused, named, and the previous state kept', async () => {
    const { page } = await open();
    const before = await result(page);
    await fillField(page, '#seed', '-5');
    await page.dispatchEvent('#seed', 'change');
    const status = page.locator('#status.error');
    await status.waitFor({ timeout: 10_000 });
    assert.match(await status.textContent(), /Not applied: seed: must be a whole number from 0 to 1000000, got -5/);
    assert.deepEqual(await result(page), before);
    assert.equal(await page.inputValue('#seed'), '1', 'the field shows the value in force again');
  });

  test('figure, obstacle and path pixels are where the model puts them', async () => {
    const { page } = await open(hashFor(AROUND, ['obstacles', 'path', 'figure']));
    const plan = await result(page);
    assert.equal(plan.status, 'reached');
    const view = JSON.parse(await page.getAttribute('#scene', 'data-view'));
    const px = 1 / view.scale;
    const [ox, oy] = AROUND.obstacles[0].circle.center;
    const r = AROUND.obstacles[0].circle.radius;
    const OBSTACLE = [201, 206, 214];
    const EDGE = [92, 98, 112];
    const PATH = [0, 114, 178];
    const path = plan.trajectory.contact;
    const below = [
      [[ox, oy], [ox, oy], r - 2 * px, OBSTACLE],
      [[ox, oy], [ox, oy], r, null],
      [[ox + r, oy], [ox + r, oy], 6 * px, null],
      ...path.slice(1).map((p, i) => [path[i], p, 1.5 * px, PATH]),
    ];
    // Below the figure: the obstacle (its edge band and size handle are left unchecked) and
    // the hand path; checkCanvas checks what it covers against the expected colour.
    const counts = await checkCanvas(page, plan.target_posture, below);
    assert.ok(counts.background > 1000);
    const image = decodePng(await canvasShot(page));
    const toPx = ([x, y]) => [Math.floor(view.originX + x * view.scale), Math.floor(view.originY - y * view.scale)];
    const [cx, cy] = toPx([ox, oy - r / 2]);
    assert.ok(sameColour(image.pixel(cx, cy), OBSTACLE) || sameColour(image.pixel(cx, cy), PATH) || sameColour(image.pixel(cx, cy), COLOURS.limb), 'inside the obstacle');
    let onPath = 0;
    for (const p of path.filter((_, i) => i % 10 === 5)) {
      const [x, y] = toPx(p);
      if (sameColour(image.pixel(x, y), PATH)) onPath += 1;
    }
    assert.ok(onPath > path.length / 30, `only ${onPath} path samples show the path colour`);
    assert.ok(!sameColour(image.pixel(...toPx([ox, oy])), EDGE));
  });

  test('the keyboard alone reaches every control and moves the target', async () => {
    const { page } = await open();
    const wanted = await page.evaluate(() => [...document.querySelectorAll('input:not([disabled]), select:not([disabled]), button:not([disabled]), canvas[tabindex]')]
      .filter((e) => e.checkVisibility()).map((e) => e.id).filter(Boolean));
    assert.ok(wanted.length > 40, `${wanted.length} controls`);
    const reached = new Set();
    await page.evaluate(() => document.activeElement?.blur());
    // Until every control was reached: Firefox also stops on the scrolling side panel.
    for (let i = 0; i < 120 && wanted.some((id) => !reached.has(id)); i++) {
      await page.keyboard.press('Tab');
      const id = await page.evaluate(() => document.activeElement?.id);
      if (id) reached.add(id);
    }
    const missed = wanted.filter((id) => !reached.has(id));
    assert.deepEqual(missed, [], 'controls the Tab key never reached');

    await page.focus('#scene');
    const before = (await result(page)).target;
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    await page.waitForFunction((b) => {
      const s = decodeURIComponent(location.hash);
      return !s.includes(`"target":[${b[0]},${b[1]}]`);
    }, before);
    assert.deepEqual((await result(page)).target, [before[0] + 1, before[1] + 5]);

    await page.focus('#w_d');
    await page.keyboard.press('ArrowLeft');
    await page.waitForFunction(() => document.getElementById('w_d-value').textContent.startsWith('0.78'));
  });

  test('playback plays, pauses, steps, scrubs and replays at the chosen speed', async () => {
    const { page } = await open();
    const time = async () => Number(await page.getAttribute('#scene', 'data-time'));
    const duration = (await result(page)).movement_time;
    assert.ok(Math.abs((await time()) - duration) < 1e-6, 'after a change the figure shows the end');
    await page.selectOption('#speed', '0.25');
    await page.click('#replay');
    await page.waitForTimeout(300);
    const t1 = await time();
    assert.ok(t1 > 0 && t1 < duration, `playing at 0.25×: ${t1} of ${duration} ms`);
    await page.click('#play');
    // Firefox's click can return before the page has handled it: wait for the page to say so.
    await page.waitForFunction(() => document.getElementById('play').textContent === 'Play');
    const paused = await time();
    await page.waitForTimeout(200);
    assert.equal(await time(), paused, 'paused');
    const shown = (t) => page.waitForFunction((want) => Math.abs(Number(document.getElementById('scene').dataset.time) - want) < 1, t);
    await setRange(page, 'time', 500);
    await shown(duration / 2);
    await page.click('#step');
    await shown(duration * 0.55);
  });

  test('overt correction moves through each cycle in turn, and the status line says which', async () => {
    const { page } = await open(hashFor({ target: [30, 44], params: { mode: 'overt', refine: 'none' } }, ['figure']));
    const plan = await result(page);
    assert.ok(plan.cycles > 2);
    assert.match(await page.textContent('#status'), new RegExp(`showing cycle ${plan.cycles} of ${plan.cycles}`));
    await setRange(page, 'time', 1);
    await page.waitForFunction(() => /showing cycle 1 of/.test(document.getElementById('status').textContent));
    for (const cycle of plan.history) {
      const nearest = Math.min(...plan.trajectory.postures.map((p) => Math.max(...p.map((a, j) => Math.abs(a - cycle.posture[j])))));
      assert.ok(nearest < 1e-9, 'the movement passes through every cycle posture');
    }
  });

  test('exports: the scenario, the result, the trajectory as CSV, and a PNG of the canvas', async () => {
    const { page } = await open(hashFor(AROUND, ALL));
    const download = (id) => offeredFile(page, `#${id}`);
    const scenario = await download('export-scenario');
    assert.equal(scenario.name, 'reach-scenario.json');
    assert.deepEqual(JSON.parse(scenario.data).obstacles, AROUND.obstacles);
    const json = await download('export-result');
    assert.deepEqual(JSON.parse(json.data), await result(page));
    const csv = (await download('export-csv')).data.toString().trim().split('\n');
    assert.match(csv[0], /^t_ms,hip,shoulder,elbow,/);
    assert.equal(csv.length - 1, (await result(page)).trajectory.t_ms.length);
    const png = await download('save-png');
    assert.equal(png.name, 'reach.png');
    const image = decodePng(png.data);
    const canvas = await page.evaluate(() => [document.getElementById('scene').width, document.getElementById('scene').height]);
    assert.deepEqual([image.width, image.height], canvas);
    const colours = new Set();
    for (let y = 0; y < image.height; y += 17) for (let x = 0; x < image.width; x += 17) colours.add(image.pixel(x, y).join());
    assert.ok(colours.size > 5, 'the saved picture is not blank');
  });

  test('twenty-five thousand stored postures among obstacles do not freeze the page', async () => {
    const { page } = await open();
    const heavy = {
      target: [100.2, 27.7],
      obstacles: [{ rect: { center: [21.8, 55.7], size: [25.4, 23.7], angle: 6 } }],
      knowledge: { count: 25000, seed: 1 },
    };
    const seen = await page.evaluate(async (scenario) => {
      const { reach } = window;
      const canvas = document.getElementById('scene');
      const status = document.getElementById('status');
      reach.load_scenario(JSON.stringify(scenario));
      const frames = [];
      const texts = new Set();
      while (JSON.parse(reach.shown()).pending || frames.length === 0) {
        await new Promise((r) => requestAnimationFrame(r));
        frames.push(Number(canvas.dataset.frames));
        texts.add(status.textContent.replace(/\d+/g, '#'));
        if (frames.length > 5000) break;
      }
      return { frames, texts: [...texts], final: status.textContent };
    }, heavy);
    assert.ok(seen.texts.some((t) => t.includes('planning around the obstacle')), `progress was shown: ${seen.texts}`);
    assert.ok(seen.frames.length > 3 && seen.frames.at(-1) > seen.frames[0], 'frames went on while it planned');
    assert.match(seen.final, /^insoluble: no via point, clearance and delay gives a movement/);
    // Every via point of the search on the avoidance side, then with the via points on the
    // other side, each with its second via point (docs/model.md §7), as `reach plan` gives.
    assert.equal((await result(page)).attempts.length, 240);
  });
});
