// End-to-end tests of the twenty figures in headless Chromium, in one page, preset after
// preset: each figure's claim checked on the planned result of every one of its panels, read
// through the page's handle (window.reach.panel_results_json, src/web/shell.rs), and no two
// figures showing the same picture; then a figure saved for print (A4 width at 300 dpi, with
// its caption band) and the page printed (the figure and its caption, no controls).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { shareBrowser, openPage, waitForFrames, waitForStill, decodePng, shown, sameColour, canvasShot } from './support.mjs';

const shared = shareBrowser();

async function open() {
  const { page, problems } = await openPage(shared.browser, `${shared.server.url}?backend=webgl2`, { viewport: { width: 1280, height: 800 } });
  await waitForFrames(page);
  return { page, problems };
}

/** Opens figure `n` (1 to 20) and waits until it is planned and its movement played out. */
async function openFigure(page, n) {
  await page.selectOption('#preset', String(n - 1));
  await page.waitForFunction(() => !JSON.parse(window.reach.shown()).pending);
  await waitForStill(page);
  return JSON.parse(await page.evaluate(() => window.reach.panel_results_json()));
}

const START_HIP = 90;
const viaPoints = (r) => r.avoidance?.via_points?.length ?? 0;
const hipHighest = (r) => Math.max(...r.trajectory.postures.map((p) => p[0]));
const firstContact = (r) => r.avoidance?.straight?.collision?.segment ?? null;
const largest = (weights) => weights.indexOf(Math.max(...weights));
const differs = (a, b, by) => a.some((v, j) => Math.abs(v - b[j]) > by);

/** The gap (cm) between the segment a–b and the circle at `center` of `radius`. */
function gap([a, b], center, radius) {
  const [dx, dy] = [b[0] - a[0], b[1] - a[1]];
  const length2 = dx * dx + dy * dy;
  const t = length2 === 0 ? 0 : Math.max(0, Math.min(1, ((center[0] - a[0]) * dx + (center[1] - a[1]) * dy) / length2));
  return Math.hypot(center[0] - a[0] - t * dx, center[1] - a[1] - t * dy) - radius;
}

/**
 * The body parts (torso, upper arm, forearm) that the straight move to the target posture
 * brings into the scenario file's circle, each once, in the order they first touch
 * (the limbs drawn as lines: the figures' scenarios have no limb thickness).
 */
function partsAtRisk(r, file) {
  const { circle } = JSON.parse(readFileSync(new URL(`../../scenarios/figures/${file}.json`, import.meta.url))).obstacles[0];
  const parts = [];
  for (const joints of r.avoidance.straight.trajectory.joints) {
    ['torso', 'upper arm', 'forearm'].forEach((part, k) => {
      if (gap([joints[k], joints[k + 1]], circle.center, circle.radius) <= 0 && !parts.includes(part)) parts.push(part);
    });
  }
  return parts;
}

/**
 * Where the world point `p` (cm) is drawn in panel `k` of the figure shown, in CSS pixels
 * from the canvas's top-left corner.
 */
async function drawnAt(page, k, [x, y]) {
  const { rect, px_per_cm: scale, origin } = (await shown(page)).views[k];
  return [rect[0] + origin[0] + x * scale, rect[1] + origin[1] - y * scale];
}

/**
 * The beams' tangent points, where the beams meet and the via point of every panel lie in
 * the panel, drawn at 4 CSS pixels a centimetre or more (Fig. 11, 17): the smallest clearance,
 * 5 cm, 20 pixels or more, where the whole work-space at 1280 × 800 gives it about 11.
 */
async function beamsVisible(page, results) {
  const { views } = await shown(page);
  for (const [k, r] of results.entries()) {
    const { touching, intersection, point } = r.avoidance.via_points[0];
    const [x, y, w, h] = views[k].rect;
    for (const p of [...touching, intersection, point]) {
      const [px, py] = await drawnAt(page, k, p);
      assert.ok(px > x && px < x + w && py > y && py < y + h, `panel ${k}: (${px}, ${py}) in its viewport`);
    }
    assert.ok(views[k].px_per_cm >= 4, `panel ${k}: ${views[k].px_per_cm} px a centimetre`);
  }
}

/** Peaks of the hand's speed above a fifth of its highest. */
function speedPeaks(r) {
  const s = r.trajectory.contact_speed;
  const top = Math.max(...s);
  let peaks = 0;
  for (let i = 1; i + 1 < s.length; i++) if (s[i] > s[i - 1] && s[i] >= s[i + 1] && s[i] > 0.2 * top) peaks += 1;
  return peaks;
}

/**
 * The lines a plot drew (its canvas's data-lines: name, colour, dash, speed peaks, from
 * src/web/plot_lines.rs), each with how many of its pixels are in that line's colour.
 */
async function plotLines(page, id) {
  const lines = JSON.parse(await page.getAttribute(`#${id}`, 'data-lines'));
  const image = decodePng(await canvasShot(page, `#${id}`));
  for (const line of lines) {
    const rgb = [1, 3, 5].map((i) => parseInt(line.colour.slice(i, i + 2), 16));
    line.pixels = 0;
    for (let y = 0; y < image.height; y++) for (let x = 0; x < image.width; x++) if (sameColour(image.pixel(x, y), rgb, 40)) line.pixels += 1;
  }
  return lines;
}

/**
 * A learning figure opens with its run under way, without a click: the progress is in the
 * status line, and when it is done its data and chart are there.
 */
async function runsOnOpening(page, rows) {
  assert.ok(await page.isVisible('#learning'), 'the learning panel opens');
  const { learning, summary } = await shown(page);
  assert.ok(learning.running || /^done/.test(learning.state), `the run starts on opening: ${learning.state}`);
  if (learning.running) assert.match(summary, / run: \d+ of \d+…| practice: \d+ of \d+…/, 'its progress in the status line');
  await page.waitForFunction(() => /^done/.test(document.getElementById('learning-state').textContent), null, { timeout: 300_000 });
  const data = (await page.textContent('#learning-data')).trim().split('\n');
  assert.ok(data.length - 1 >= rows, `the chart's data: ${data.length - 1} rows`);
  // Both charts draw their data in the hand path's blue (the first-cycle error, the hand
  // locations now; src/web/learning_panel.rs), and nothing before there is data.
  const chart = decodePng(await page.locator('#learning-plot').screenshot());
  let blue = 0;
  for (let y = 0; y < chart.height; y++) for (let x = 0; x < chart.width; x++) if (sameColour(chart.pixel(x, y), [0x00, 0x72, 0xb2], 40)) blue += 1;
  assert.ok(blue > 30, `the chart shows the data: ${blue} pixels of it`);
}

/** Each figure's claim (docs/model.md §8), on its panels' results `r`, left to right. */
const CLAIMS = {
  1: async (r, page) => {
    const [edge, many] = r;
    assert.ok(edge.target_posture[0] < 45 && edge.target_posture[2] < 25, 'A: the torso leant, the arm straight');
    assert.ok(many.weights.filter((w) => w > 0.02).length >= 3, 'B: several stored postures share the weight');
    const layers = await page.$$eval('#legend li[data-layer]', (rows) => rows.map((row) => row.dataset.layer));
    assert.ok(layers.includes('reaching'), `the postures that reach the target are drawn: ${layers}`);
  },
  2: async (r, page) => {
    assert.deepEqual(r[0].trajectory.postures[0], [75, 230, 60], 'the torso leant, the arm down and forward, the forearm level: the segments apart');
    const angles = await page.$$eval('#labels .label-angle', (ls) => ls.map((l) => l.textContent));
    assert.deepEqual(angles.map((a) => a.slice(0, 2)), ['θ1', 'θ2', 'θ3'], 'the angles are labelled');
  },
  3: async (r, page) => {
    const [accuracy, economy] = r.map((p) => p.weights);
    assert.equal(largest(accuracy), 1, 'wd 0.79: B weighs most');
    assert.equal(largest(economy), 0, 'wd 0.21: A weighs most');
    assert.ok(accuracy[2] < 0.05 && economy[2] < 0.05, 'C gets almost nothing');
    const names = await page.$$eval('#labels .label-posture', (ls) => ls.map((l) => l.textContent[0]));
    assert.deepEqual(names, ['A', 'B', 'C', 'A', 'B', 'C']);
  },
  4: async (r) => assert.equal(r[0].weights.length, 600, '600 stored postures'),
  5: async (r, page) => runsOnOpening(page, 4),
  6: async (r, page) => runsOnOpening(page, 2),
  7: async (r) => assert.ok(r[0].target_posture[0] - r[1].target_posture[0] > 10, 'with the obstacle in the arm\'s way, the torso leans over 10° further'),
  8: async (r, page) => assert.notEqual(await page.getAttribute('#scene', 'data-space'), 'null', 'the configuration space is shown'),
  9: async (r) => {
    const sides = new Set(r[0].avoidance.candidates.map((c) => c.side));
    assert.deepEqual([...sides].sort(), ['above', 'below'], 'each side blended apart');
  },
  10: async (r) => {
    assert.ok(firstContact(r[0]), 'the straight move collides');
    assert.equal(viaPoints(r[0]), 1, 'so the figure goes through a via point');
  },
  11: async (r, page) => {
    r.forEach((p) => assert.equal(p.avoidance.via_points[0].method, 'beams', 'the via point from the beams'));
    await beamsVisible(page, r);
  },
  12: async (r) => {
    assert.ok(r.every((p) => viaPoints(p) === 1));
    assert.ok(differs(r[0].avoidance.via_points[0].posture, r[1].avoidance.via_points[0].posture, 1), 'anticipation changes the via posture');
  },
  13: async (r, page) => {
    assert.deepEqual(r.map((p) => p.status), ['reached', 'reached']);
    assert.deepEqual(r.map((p) => p.avoidance.delay), [0.1, 0.6]);
    assert.deepEqual(r.map(speedPeaks), [1, 2], 'one speed peak at 10 %, two at 60 %');
    const lines = await plotLines(page, 'speed-plot');
    assert.deepEqual(lines.map((l) => [l.name, l.speed_peaks]), [['A: delay 10 %', 1], ['B: delay 60 %', 2]], 'the speed plot compares the panels');
    assert.notEqual(lines[0].colour, lines[1].colour);
    assert.notDeepEqual(lines[0].dash, lines[1].dash);
    for (const line of lines) assert.ok(line.pixels > 100, `${line.name}'s line is drawn: ${line.pixels} pixels`);
    const key = await page.textContent('#speed-plot + figcaption');
    assert.ok(key.includes('A: delay 10 %') && key.includes('B: delay 60 %'), `the caption names the lines: ${key}`);
  },
  14: async (r) => {
    assert.ok(r[0].attempts[0].collision, 'the first delay collides');
    assert.ok(r[0].avoidance.delay > r[0].attempts[0].delay, 'a later, larger delay works');
  },
  15: async (r) => {
    assert.equal(r[0].avoidance.stage, 'clearance', 'no delay works with the first via point');
    const clearances = new Set(r[0].attempts.map((a) => a.clearance));
    assert.ok(clearances.size >= 2, 'the via point moves out');
  },
  16: async (r, page) => {
    const [free, small, large] = r;
    assert.equal(viaPoints(free), 0, 'no via point without an obstacle');
    assert.ok(viaPoints(small) >= 1 && viaPoints(large) >= 1, 'a via point with both obstacles');
    assert.ok(hipHighest(large) > START_HIP + 5, `the large one leans the torso back: θ1 up to ${hipHighest(large)}°`);
    assert.ok(hipHighest(small) < START_HIP + 5, 'the small one hardly moves the torso');
    const apart = (a, b) => Math.max(...a.target_posture.map((angle, k) => Math.abs(angle - b.target_posture[k])));
    for (const [name, panel] of [['small', small], ['large', large]]) {
      assert.ok(apart(panel, free) > 15, `the ${name} one changes the target posture markedly: ${apart(panel, free)}°`);
    }
    assert.deepEqual(partsAtRisk(small, 'fig16-small-obstacle'), ['forearm'], 'the small one puts the forearm at risk');
    assert.deepEqual(partsAtRisk(large, 'fig16-large-obstacle'), ['forearm', 'upper arm'], 'the large one the upper arm too');
    const lines = await plotLines(page, 'angle-plot');
    assert.deepEqual(lines.map((l) => l.name), ['No obstacle', 'A: small obstacle', 'B: large obstacle'], 'θ1 with and without the obstacle');
    assert.equal(new Set(lines.map((l) => l.colour)).size, 3);
    for (const line of lines) assert.ok(line.pixels > 100, `${line.name}'s lines are drawn: ${line.pixels} pixels`);
  },
  17: async (r, page) => {
    assert.ok(r.every((p) => viaPoints(p) === 1));
    assert.notEqual(firstContact(r[0]), firstContact(r[1]), 'different body parts at risk');
    await beamsVisible(page, r);
    const layers = await page.$$eval('#legend li[data-layer]', (rows) => rows.map((row) => row.dataset.layer));
    assert.ok(layers.includes('straight'), `the straight move and the segment it would hit are drawn: ${layers}`);
  },
  18: async (r) => assert.equal(r[0].avoidance.side, 'below'),
  19: async (r, page) => {
    assert.equal(r[0].avoidance.side, 'above');
    assert.ok(JSON.parse(await page.evaluate(() => window.reach.scenario_json())).obstacles[0].circle, 'a circle');
  },
  20: async (r, page) => {
    assert.equal(r[0].status, 'insoluble');
    // B: without the obstacle a target posture reaches the target, its forearm where A's
    // obstacle lies (the thesis's TP).
    assert.equal(r[1].status, 'reached');
    const { circle } = JSON.parse(readFileSync(new URL('../../scenarios/figures/fig20-insoluble.json', import.meta.url))).obstacles[0];
    const tp = r[1].trajectory.joints.at(-1);
    assert.ok(gap([tp[2], tp[3]], circle.center, circle.radius) < 0, 'the target posture\'s forearm enters the obstacle');
    assert.equal(await page.locator('#labels .label', { hasText: 'TP: forearm would hit' }).count(), 1, 'TP drawn and named in the first panel');
    if ((await shown(page)).check.verdict === null) await page.click('#run-check');
    await page.waitForFunction(() => {
      const { check } = JSON.parse(window.reach.shown());
      return check.verdict !== null && !check.running;
    }, null, { timeout: 60_000 });
    assert.match((await shown(page)).check.verdict, /^confirmed/, 'the check confirms it');
    const withTruth = decodePng(await canvasShot(page));
    const frames = Number(await page.getAttribute('#scene', 'data-frames'));
    await page.uncheck('#layer-truth');
    await waitForFrames(page, frames + 1);
    const without = decodePng(await canvasShot(page));
    await page.check('#layer-truth');
    assert.ok(pixelsDiffering(withTruth, without) > 100, 'the extreme postures A and B are drawn');
    await namesApartOnALaptop(page);
  },
};

/**
 * Fig. 20's names of TP, A and B on a laptop of 1024 × 768, where TP's and B's take two lines
 * each and lie one over the other: the space between two names is three quarters of a line or
 * more, so that they do not read as one name of four lines (set 1.2 lines apart, their lines
 * 2 px more apart than the space between them, they did).
 */
async function namesApartOnALaptop(page) {
  const frames = Number(await page.getAttribute('#scene', 'data-frames'));
  await page.setViewportSize({ width: 1024, height: 768 });
  await waitForFrames(page, frames + 1);
  // Narrower than 420 CSS px, the panel sets TP's name on two lines.
  await page.waitForFunction(() => [...document.querySelectorAll('#labels .label')].some((l) => /^TP.*\n/.test(l.textContent)));
  const boxes = await page.evaluate(() => [...document.querySelectorAll('#labels .label')]
    .filter((l) => /^TP|from T/.test(l.textContent))
    .map((l) => {
      const r = l.getBoundingClientRect();
      return { text: l.textContent, r: [r.left, r.top, r.right, r.bottom], line: parseFloat(getComputedStyle(l).lineHeight) };
    }));
  await page.setViewportSize({ width: 1280, height: 800 });
  assert.equal(boxes.length, 3, `TP, A and B named: ${boxes.map((b) => b.text)}`);
  for (const [i, a] of boxes.entries()) {
    for (const b of boxes.slice(0, i)) {
      const across = Math.max(a.r[0] - b.r[2], b.r[0] - a.r[2]);
      const up = Math.max(a.r[1] - b.r[3], b.r[1] - a.r[3]);
      assert.ok(across >= 8 || up >= 0.75 * a.line, `"${a.text}" and "${b.text}" ${across.toFixed(1)} px across, ${up.toFixed(1)} px up apart`);
    }
  }
}

/**
 * The leader lines of figure `n`'s "above" and "below" (src/web/figure.rs, side_leader): each
 * starts at a dot and is drawn in its side's colour, as the name is underlined, not in the ink
 * of the other leaders. Returns how many there are.
 */
async function sideLeadersStartOnTheirLine(page, n) {
  const leaders = await page.evaluate(() => [...document.querySelectorAll('#labels .leader')]
    .filter((l) => /label-(above|below)/.test(l.nextElementSibling?.className))
    .map((l) => {
      const dot = getComputedStyle(l, '::before');
      return { round: dot.borderRadius, colour: dot.backgroundColor, underline: getComputedStyle(l.nextElementSibling).borderBottomColor };
    }));
  for (const l of leaders) {
    assert.equal(l.round, '50%', `Fig. ${n}: a side's leader starts at a dot`);
    assert.equal(l.colour, l.underline, `Fig. ${n}: a side's leader is drawn in its underline's colour`);
  }
  return leaders.length;
}

/** How many of every third pixel differ between two pictures of the same size. */
function pixelsDiffering(a, b) {
  let n = 0;
  for (let y = 0; y < a.height; y += 3) {
    for (let x = 0; x < a.width; x += 3) {
      const [p, q] = [a.pixel(x, y), b.pixel(x, y)];
      if (p.some((v, i) => Math.abs(v - q[i]) > 24)) n += 1;
    }
  }
  return n;
}

/**
 * The page as printed: the print media emulated, or, where the driver does not emulate it
 * (Firefox over WebDriver BiDi), the stylesheet's own `@media print` rules applied to the screen.
 */
async function emulatePrint(page) {
  await page.emulateMedia({ media: 'print' });
  if (await page.evaluate(() => matchMedia('print').matches)) return;
  await page.evaluate(() => {
    const rules = [...document.styleSheets]
      .flatMap((sheet) => [...sheet.cssRules])
      .filter((rule) => rule instanceof CSSMediaRule && rule.media.mediaText.includes('print'));
    const style = document.createElement('style');
    style.id = 'print-emulation';
    style.textContent = rules.flatMap((rule) => [...rule.cssRules].map((r) => r.cssText)).join('\n');
    document.head.append(style);
  });
}

describe('the twenty figures', { timeout: 600_000 }, () => {
  test('each figure shows its claim on every panel, and no two show the same picture', async () => {
    const { page, problems } = await open();
    const pictures = [];
    let sideLeaders = 0;
    for (let n = 1; n <= 20; n++) {
      const results = await openFigure(page, n);
      assert.equal(results.length, (await page.locator('#labels .label-title').count()) || 1, `Fig. ${n}: a result per panel`);
      await CLAIMS[n](results, page);
      sideLeaders += await sideLeadersStartOnTheirLine(page, n);
      pictures.push(decodePng(await canvasShot(page, '.canvas-wrap')));
    }
    assert.ok(sideLeaders > 0, 'some side names are joined to their line');
    for (let i = 0; i < pictures.length; i++) {
      for (let j = i + 1; j < pictures.length; j++) {
        const [a, b] = [pictures[i], pictures[j]];
        const alike = a.width === b.width && a.height === b.height && pixelsDiffering(a, b) < 100;
        assert.ok(!alike, `Fig. ${i + 1} and Fig. ${j + 1} look the same`);
      }
    }
    assert.deepEqual(problems, []);
  });

  test('a figure saved for print is A4 wide at 300 dpi, with its caption band under the drawing', async () => {
    const { page } = await open();
    await openFigure(page, 13);
    const [file] = await Promise.all([page.waitForEvent('download'), page.click('#save-figure')]);
    assert.equal(file.suggestedFilename(), 'reach-fig-13.png');
    const chunks = [];
    for await (const chunk of await file.createReadStream()) chunks.push(chunk);
    const image = decodePng(Buffer.concat(chunks));
    assert.equal(image.width, 2480, 'A4 width (210 mm) at 300 dpi');
    const [cssWidth, cssHeight] = await page.$eval('#scene', (c) => [c.clientWidth, c.clientHeight]);
    const drawing = Math.round((cssHeight * 2480) / cssWidth);
    assert.ok(image.height > drawing + 200, `a caption band under the ${drawing} px drawing: ${image.height} px in all`);
    let ink = 0;
    for (let y = drawing; y < image.height; y += 2) {
      for (let x = 0; x < image.width; x += 2) {
        const [r, g, b] = image.pixel(x, y);
        if (r + g + b < 300) ink += 1;
      }
    }
    assert.ok(ink > 2000, `the caption band has text: ${ink} dark pixels`);
    const colours = new Set();
    for (let y = 0; y < drawing; y += 23) for (let x = 0; x < image.width; x += 23) colours.add(image.pixel(x, y).join());
    assert.ok(colours.size > 5, 'the drawing is there');
    await page.waitForFunction(() => document.getElementById('scene').width < 2480, null, { timeout: 5_000 });
  });

  test('printing shows the figure and its caption on the page, and hides the controls', async () => {
    const { page } = await open();
    await openFigure(page, 16);
    await emulatePrint(page);
    for (const shownOnPaper of ['#scene', '#caption']) assert.ok(await page.isVisible(shownOnPaper), `${shownOnPaper} is printed`);
    for (const hidden of ['#preset', '#save-figure', '#status', '#speed-plot', '#playback', '#try-this', '#glossary']) {
      assert.equal(await page.isVisible(hidden), false, `${hidden} is not printed`);
    }
    assert.equal(await page.getAttribute('#caption', 'data-figure'), 'Fig. 16: A small and a large obstacle');
    const heading = await page.$eval('#caption', (c) => getComputedStyle(c, '::before').content);
    assert.ok(!['none', 'normal', ''].includes(heading), `the figure's name is printed before its caption: ${heading}`);
    const [scene, caption] = await Promise.all(['#scene', '#caption'].map((s) => page.locator(s).boundingBox()));
    assert.ok(caption.y >= scene.y + scene.height - 1, 'the caption under the figure');
    const a4Height = (297 - 24) * (96 / 25.4);
    assert.ok(caption.y + caption.height - scene.y < a4Height, 'both on one A4 page');
    await page.emulateMedia({ media: 'screen' });
    await page.evaluate(() => document.getElementById('print-emulation')?.remove());
  });
});
