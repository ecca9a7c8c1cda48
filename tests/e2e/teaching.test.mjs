// End-to-end tests of the teaching layer in headless Chromium: the twenty figure presets and
// the tour, the learning panel (progress, cancel, and the same numbers as `reach experiment`),
// and the configuration-space panel.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { REPO, shareBrowser, openPage, waitForFrames, decodePng, sameColour, result, fillField, canvasShot, waitForStill } from './support.mjs';

const shared = shareBrowser();

async function open() {
  const { page, problems } = await openPage(shared.browser, `${shared.server.url}?backend=webgl2`, { viewport: { width: 1280, height: 860 } });
  await waitForFrames(page);
  return { page, problems };
}

/** `reach experiment …` as CSV rows of numbers (the native build). */
function cli(args) {
  const out = execFileSync('cargo', ['run', '--quiet', '--locked', '--bin', 'reach', '--', 'experiment', ...args], { cwd: REPO, encoding: 'utf8' });
  return out.trim().split('\n').slice(1).map((line) => line.split(',').map(Number));
}

function rows(text) {
  return text.trim().split('\n').slice(1).map((line) => line.split(',').map(Number));
}

function assertSameNumbers(found, expected) {
  assert.equal(found.length, expected.length);
  found.forEach((row, i) => row.forEach((v, j) => assert.ok(Math.abs(v - expected[i][j]) <= 1e-9 * Math.max(1, Math.abs(v)), `row ${i}, column ${j}: ${v} vs ${expected[i][j]}`)));
}

describe('the teaching layer', { timeout: 240_000 }, () => {
  test('every preset opens without error and shows its caption', async () => {
    const { page, problems } = await open();
    const captions = new Set();
    for (let i = 0; i < 20; i++) {
      await page.selectOption('#preset', String(i));
      await page.waitForFunction((i) => document.getElementById('preset').value === String(i), i);
      const caption = await page.textContent('#caption');
      assert.ok(caption.length > 80, `Fig. ${i + 1} has a caption`);
      captions.add(caption);
      const status = page.locator('#status');
      assert.ok(!(await status.getAttribute('class') ?? '').includes('error'), `Fig. ${i + 1}: ${await status.textContent()}`);
      assert.equal(await page.isVisible('#try-this'), true, `Fig. ${i + 1} asks a question`);
      const expected = i === 19 ? 'insoluble' : 'reached';
      await page.waitForFunction((status) => JSON.parse(window.reach.shown()).status === status, expected);
    }
    assert.equal(captions.size, 20, 'each figure has its own caption');
    assert.deepEqual(problems, []);
  });

  test('the tour steps through all twenty figures and wraps around', async () => {
    const { page } = await open();
    const seen = [];
    for (let i = 0; i < 21; i++) {
      await page.click('#preset-next');
      seen.push(await page.$eval('#preset', (e) => e.value));
    }
    assert.deepEqual(seen, [...Array.from({ length: 20 }, (_, i) => String(i)), '0']);
    await page.click('#preset-previous');
    assert.equal(await page.$eval('#preset', (e) => e.value), '19');
    await page.click('#preset-previous');
    await page.click('#preset-previous');
    assert.equal(await page.$eval('#preset', (e) => e.value), '17');
    assert.equal(await page.locator('#preset-variants button').count(), 0, 'Fig. 18 has one panel');
    await page.click('#preset-previous');
    const variants = page.locator('#preset-variants button');
    assert.deepEqual(await variants.allTextContents(), ['A: rectangle', 'B: circle'], 'Fig. 17 has two panels');
    const titles = await page.$$eval('#labels .label-title', (ls) => ls.map((l) => l.textContent));
    assert.deepEqual(titles, ['A: rectangle', 'B: circle'], 'drawn side by side under their titles');
    await variants.nth(1).click();
    await page.waitForFunction(() => decodeURIComponent(location.hash).includes('"circle"'));
  });

  test('the legend lists the layers drawn and the labels sit beside what they name', async () => {
    const { page, problems } = await open();
    await page.selectOption('#preset', '10');
    await page.waitForFunction(() => JSON.parse(window.reach.shown()).status === 'reached' && !JSON.parse(window.reach.shown()).pending);
    const legend = await page.$$eval('#legend li', (rows) => rows.map((r) => r.dataset.item));
    // Fig. 11 draws its obstacles with their handles, the construction with "above" and
    // "below" underlined, the start, via and target postures, the target, the figure on its
    // seat and the scale bar, and not the hand path, which would lie along the beams; its
    // obstacles lie within reach, so no part-within-reach outline.
    assert.deepEqual(legend, ['obstacles', 'handles', 'construction', 'sides', 'start', 'via', 'goal', 'target', 'figure', 'seat', 'scale']);
    const layers = await page.$$eval('#legend li[data-layer]', (rows) => [...new Set(rows.map((r) => r.dataset.layer))]);
    assert.deepEqual(layers, ['obstacles', 'construction', 'ghosts', 'target', 'figure', 'scale']);
    for (const name of layers) assert.equal(await page.$eval(`#layer-${name}`, (e) => e.checked), true, `${name} is on`);
    const ghosts = await page.$$eval('#legend li[data-layer="ghosts"] .mark', (ms) => ms.map((m) => getComputedStyle(m).getPropertyValue('--mark').trim()));
    assert.equal(new Set(ghosts).size, 3, `the start, via and target postures each in its colour: ${ghosts}`);
    // The construction's swatches in the order its name lists them: the JTO lines in grey, the
    // beams, the via-point lines (dashed) and the via points in the construction's colour.
    const swatches = await page.$$eval('#legend li[data-item="construction"] .mark', (ms) => ms.map((m) => [m.className, getComputedStyle(m).getPropertyValue('--mark').trim()]));
    assert.deepEqual(swatches.map(([c]) => c), ['mark mark-line', 'mark mark-line', 'mark mark-dashed', 'mark mark-diamond']);
    const [jto, ...construction] = swatches.map(([, colour]) => colour);
    assert.equal(new Set(construction).size, 1, `the beams, via-point lines and via points in one colour: ${construction}`);
    assert.notEqual(jto, construction[0], 'the JTO lines in another');

    await page.click('#layer-straight');
    await page.waitForFunction(() => document.querySelector('#legend li[data-layer="straight"]'));

    const view = JSON.parse(await page.getAttribute('#scene', 'data-view'));
    const canvas = await page.locator('#scene').boundingBox();
    const plan = await result(page);
    const [vx, vy] = plan.avoidance.via_points[0].point;
    const at = [canvas.x + view.originX + vx * view.scale, canvas.y + view.originY - vy * view.scale];
    const label = page.locator('#labels .label-point', { hasText: /^V1$/ }).first();
    const box = await label.boundingBox();
    const centre = [box.x + box.width / 2, box.y + box.height / 2];
    const [dx, dy] = [centre[0] - at[0], centre[1] - at[1]];
    assert.ok(dx > 3 && dy < -3 && Math.hypot(dx, dy) < 25, `V1 beside its via point: ${dx.toFixed(1)}, ${dy.toFixed(1)} px`);
    assert.ok(box.x > at[0] || box.y + box.height < at[1], 'V1 does not cover its via point');

    const [tx, ty] = plan.target;
    const t = await page.locator('#labels .label-point', { hasText: /^T$/ }).first().boundingBox();
    const tAt = [canvas.x + view.originX + tx * view.scale, canvas.y + view.originY - ty * view.scale];
    // The ring is 12 px in radius and 2.5 px wide; its ticks lie on the axes from 14 to 20 px out
    // (src/render/reach.rs). T sits between the upper and right ticks, clear of the ring, close.
    const [left, bottom] = [t.x - tAt[0], t.y + t.height - tAt[1]];
    assert.ok(left > 1.25 && bottom < -1.25, `T is clear of the ticks: ${left.toFixed(1)}, ${bottom.toFixed(1)} px`);
    assert.ok(Math.hypot(left, bottom) > 13.25, 'T is clear of the ring');
    const tCentre = [t.x + t.width / 2 - tAt[0], t.y + t.height / 2 - tAt[1]];
    assert.ok(Math.hypot(...tCentre) < 32, `T is beside its ring: ${tCentre.map((v) => v.toFixed(1))}`);
    assert.deepEqual(problems, []);
  });

  test('the learning panel shows progress, can be cancelled, and gives the numbers reach experiment gives', async () => {
    const { page } = await open();
    await page.selectOption('#preset', '4');
    assert.equal(await page.isVisible('#learning'), true, 'Fig. 5 opens the learning panel');
    await fillField(page, '#learning-targets', '1000');
    await fillField(page, '#learning-trials', '5');
    await page.click('#run-fig5');
    await page.waitForFunction(() => Number(document.getElementById('learning-progress').getAttribute('value')) > 0);
    const part = Number(await page.getAttribute('#learning-progress', 'value'));
    assert.ok(part > 0 && part < 20000, `progress is shown along the way: ${part} of 20000`);
    assert.match(await page.textContent('#learning-state'), /^\d+ of 20000…$/);
    await page.click('#cancel-learning');
    assert.equal(await page.textContent('#learning-state'), 'cancelled');

    await fillField(page, '#learning-targets', '20');
    await fillField(page, '#learning-trials', '1');
    await fillField(page, '#learning-seed', '3');
    await page.click('#run-fig5');
    await page.waitForFunction(() => /^done/.test(document.getElementById('learning-state').textContent));
    assertSameNumbers(rows(await page.textContent('#learning-data')), cli(['postures', '--targets', '20', '--trials', '1', '--seed', '3']));

    await page.selectOption('#preset', '5');
    await fillField(page, '#learning-presentations', '50');
    await fillField(page, '#learning-practice-seed', '2');
    await page.click('#run-fig6');
    await page.waitForFunction(() => /^done/.test(document.getElementById('learning-state').textContent));
    assertSameNumbers(rows(await page.textContent('#learning-data')), cli(['learning', '--trials', '50', '--every', '50', '--seed', '2']));

    await fillField(page, '#learning-presentations', '100000');
    await page.click('#run-fig6');
    await page.waitForFunction(() => Number(document.getElementById('learning-progress').getAttribute('value')) > 0);
    await page.click('#cancel-learning');
    assert.equal(await page.textContent('#learning-state'), 'cancelled');
    const stopped = await page.getAttribute('#learning-progress', 'value');
    await page.waitForTimeout(300);
    assert.equal(await page.getAttribute('#learning-progress', 'value'), stopped, 'nothing more runs after cancel');
    assert.ok(Number(stopped) < 100000);

    await fillField(page, '#learning-presentations', '0');
    await page.click('#run-fig6');
    assert.match(await page.textContent('#learning-state'), /not started: presentations: must be a whole number from 1 to 100000/);
  });

  test('the configuration-space panel shades the obstacle regions and shows the postures', async () => {
    const { page } = await open();
    await page.selectOption('#preset', '7');
    await page.waitForFunction(() => document.getElementById('scene').dataset.space !== 'null');
    await waitForStill(page);
    // At the start posture's hip angle, where the obstacle blocks a wide region.
    await page.uncheck('#space-follow');
    await page.$eval('#space-hip', (el) => { el.value = '90'; el.dispatchEvent(new Event('input', { bubbles: true })); });
    await page.waitForFunction(() => JSON.parse(document.getElementById('scene').dataset.space).hip === 90);
    const space = JSON.parse(await page.getAttribute('#scene', 'data-space'));
    const image = decodePng(await canvasShot(page));
    const [x0, y0, w, h] = space.rect;
    let blocked = 0;
    let free = 0;
    for (let y = y0; y < y0 + h; y += 3) {
      for (let x = x0; x < x0 + w; x += 3) {
        const p = image.pixel(x, y);
        if (sameColour(p, [0x9a, 0x70, 0x70])) blocked += 1;
        if (sameColour(p, [0xf4, 0xf1, 0xea])) free += 1;
      }
    }
    assert.ok(blocked > 50 && free > blocked, `blocked ${blocked}, free ${free}`);
    await page.$eval('#space-hip', (el) => { el.value = '40'; el.dispatchEvent(new Event('input', { bubbles: true })); });
    await page.waitForFunction(() => JSON.parse(document.getElementById('scene').dataset.space).hip === 40);
    await page.click('#toggle-cspace');
    await page.waitForFunction(() => document.getElementById('scene').dataset.space === 'null');
  });
});
