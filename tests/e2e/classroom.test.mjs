// End-to-end tests of the page on a classroom's devices, in the browser under test
// (support.mjs): the layout on phones (portrait and landscape), a tablet-sized phone, a
// 1024 × 768 projector and a large screen (nothing overlaps, every control reachable and at
// least 44 px), axe-core on the opening page, with each panel open and after a learning run,
// the focus moving into a panel and back, two-state buttons, the drawing's text alternative,
// the layers under simulated colour-vision deficiencies, the loading progress, and the
// README's screenshots.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { shareBrowser, openPage, waitForFrames, waitForStill, hashFor, decodePng, readmeScreenshot, fillField, canvasShot } from './support.mjs';

const require = createRequire(import.meta.url);
const shared = shareBrowser();

const VIEWPORTS = {
  'phone, portrait': { width: 360, height: 740 },
  'phone, landscape': { width: 740, height: 360 },
  'large phone': { width: 390, height: 844 },
  projector: { width: 1024, height: 768 },
  'large screen': { width: 1920, height: 1080 },
};
/** The page's regions that must never overlap. */
const REGIONS = ['.canvas-wrap', '#status', '#playback', '.plots', '#learning', '#controls'];
const AROUND = { target: [53.1, 55.6], obstacles: [{ circle: { center: [56.3, 44.4], radius: 5.1 } }] };

async function open(viewport, hash = '') {
  const { page, problems } = await openPage(shared.browser, `${shared.server.url}?backend=webgl2${hash}`, { viewport });
  await waitForFrames(page);
  return { page, problems };
}

/** The visible regions' boxes in page coordinates. */
function regionBoxes(page) {
  return page.evaluate((selectors) => selectors.map((s) => {
    const e = document.querySelector(s);
    if (!e || !e.checkVisibility()) return null;
    const r = e.getBoundingClientRect();
    return { s, x: r.left + scrollX, y: r.top + scrollY, w: r.width, h: r.height };
  }).filter(Boolean), REGIONS);
}

function overlaps(a, b) {
  return a.x < b.x + b.w - 0.5 && b.x < a.x + a.w - 0.5 && a.y < b.y + b.h - 0.5 && b.y < a.y + a.h - 0.5;
}

/**
 * Every visible control: scrolled into view, whether the point at its centre hits it (so a
 * finger can reach it) and its touch target (the control with its label) in CSS pixels.
 */
function controlReport(page) {
  return page.evaluate(async () => {
    const controls = [...document.querySelectorAll('input, select, button, canvas[tabindex], pre[tabindex]')]
      .filter((e) => e.checkVisibility() && e.type !== 'hidden');
    const report = [];
    for (const e of controls) {
      e.scrollIntoView({ block: 'center', inline: 'center' });
      await new Promise((r) => requestAnimationFrame(r));
      const label = e.closest('label') ?? (e.id ? document.querySelector(`label[for="${e.id}"]`) : null);
      const own = e.getBoundingClientRect();
      const boxes = [own, label?.getBoundingClientRect()].filter(Boolean);
      const left = Math.min(...boxes.map((b) => b.left));
      const right = Math.max(...boxes.map((b) => b.right));
      const top = Math.min(...boxes.map((b) => b.top));
      const bottom = Math.max(...boxes.map((b) => b.bottom));
      const hit = document.elementFromPoint(own.left + own.width / 2, own.top + own.height / 2);
      report.push({
        id: e.id || e.textContent.trim().slice(0, 20),
        reachable: hit === e || e.contains(hit) || (label && label.contains(hit)),
        width: Math.round(label?.contains(e) ? right - left : Math.max(own.width, 0)),
        height: Math.round(label?.contains(e) ? bottom - top : own.height),
      });
    }
    return report;
  });
}

async function checkLayout(page, name, viewport) {
  const boxes = await regionBoxes(page);
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      assert.ok(!overlaps(boxes[i], boxes[j]), `${name}: ${boxes[i].s} overlaps ${boxes[j].s}: ${JSON.stringify([boxes[i], boxes[j]])}`);
    }
  }
  const canvas = boxes.find((b) => b.s === '.canvas-wrap');
  assert.ok(canvas.y < viewport.height * 0.25 && canvas.h >= Math.min(240, viewport.height * 0.6), `${name}: the drawing is in the first screen: ${JSON.stringify(canvas)}`);
  assert.ok(canvas.x >= 0 && canvas.x + canvas.w <= viewport.width + 0.5, `${name}: the drawing fits the width`);
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= viewport.width, `${name}: the page scrolls sideways (${width} px wide)`);
  const report = await controlReport(page);
  assert.ok(report.length > 40, `${name}: ${report.length} controls`);
  const unreachable = report.filter((c) => !c.reachable).map((c) => c.id);
  assert.deepEqual(unreachable, [], `${name}: controls a finger cannot reach`);
  const small = report.filter((c) => c.width < 44 || c.height < 44).map((c) => `${c.id} ${c.width}×${c.height}`);
  assert.deepEqual(small, [], `${name}: touch targets under 44 × 44 px`);
}

describe('the page in every classroom', { timeout: 300_000 }, () => {
  for (const [name, viewport] of Object.entries(VIEWPORTS)) {
    test(`${name} (${viewport.width} × ${viewport.height}): nothing overlaps, every control is reachable and large enough, charts keep their size, panel titles stay apart`, async () => {
      const { page, problems } = await open(viewport);
      await checkLayout(page, name, viewport);
      await page.selectOption('#preset', '4');
      await page.waitForSelector('#learning', { state: 'visible' });
      await checkLayout(page, `${name}, Fig. 5`, viewport);
      const chart = await page.locator('#learning-plot').boundingBox();
      assert.ok(chart.width >= 240 && chart.height >= 180, `${name}: the learning chart is ${chart.width} × ${chart.height}`);
      for (const id of ['#speed-plot', '#angle-plot']) {
        const plot = await page.locator(id).boundingBox();
        assert.ok(plot.width >= 150 && plot.height >= 100, `${name}: ${id} is ${plot.width} × ${plot.height}`);
      }
      await page.selectOption('#preset', '15');
      await page.waitForFunction(() => document.querySelectorAll('.label-title').length === 3);
      await waitForStill(page);
      // One evaluation: `$$eval` queries and measures in two, and a frame between them may
      // rebuild the labels, leaving it to measure detached spans.
      const titles = await page.evaluate(() => [...document.querySelectorAll('.label-title')].map((s) => {
        const r = s.getBoundingClientRect();
        const c = document.getElementById('scene').getBoundingClientRect();
        return { text: s.textContent, left: r.left - c.left, right: r.right - c.left, top: r.top - c.top, bottom: r.bottom - c.top, width: c.width };
      }));
      for (const [i, t] of titles.entries()) {
        assert.ok(t.left >= -1 && t.right <= t.width + 1 && t.top >= -1, `${name}: Fig. 16's title "${t.text}" stays on the drawing: ${JSON.stringify(t)}`);
        for (const u of titles.slice(0, i)) {
          const apart = u.right <= t.left || t.right <= u.left || u.bottom <= t.top || t.bottom <= u.top;
          assert.ok(apart, `${name}: Fig. 16's titles "${u.text}" and "${t.text}" overlap`);
        }
      }
      assert.deepEqual(problems, []);
      await page.close();
    });
  }

  test('the README screenshots: a phone and a projector', async () => {
    const phone = await open(VIEWPORTS['phone, portrait'], hashFor(AROUND, ['obstacles', 'construction', 'straight', 'ghosts', 'path', 'target', 'figure']));
    await waitForStill(phone.page);
    await readmeScreenshot(phone.page, 'phone.png');
    const projector = await open(VIEWPORTS.projector);
    await projector.page.selectOption('#preset', '4');
    await fillField(projector.page, '#learning-targets', '20');
    await fillField(projector.page, '#learning-trials', '1');
    await projector.page.click('#run-fig5');
    await projector.page.waitForFunction(() => /^done/.test(document.getElementById('learning-state').textContent));
    // The click scrolled the drawing's column to the run button; the screenshot shows it from
    // the top, the figure's title whole.
    await projector.page.evaluate(() => document.querySelector('.stage').scrollTo(0, 0));
    await readmeScreenshot(projector.page, 'projector.png');
  });

  test('axe-core finds no violations: at first, with each panel open, and after a learning run', async () => {
    const { page } = await open({ width: 1280, height: 860 });
    const audit = async (when) => {
      await page.addScriptTag({ path: require.resolve('axe-core/axe.min.js') });
      const violations = await page.evaluate(async () => (await window.axe.run(document, { resultTypes: ['violations'] })).violations
        .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`));
      assert.deepEqual(violations, [], when);
    };
    await audit('the opening page');
    await page.click('#toggle-cspace');
    await audit('the configuration-space panel open');
    await page.click('#toggle-cspace');
    await page.click('#toggle-learning');
    await audit('the learning panel open');
    await fillField(page, '#learning-targets', '20');
    await fillField(page, '#learning-trials', '1');
    await page.click('#run-fig5');
    await page.waitForFunction(() => /^done/.test(document.getElementById('learning-state').textContent));
    await audit('after a learning run');
  });

  test('the focus moves into a panel when it opens and back to its button when it closes', async () => {
    const { page } = await open({ width: 1280, height: 860 });
    const focused = () => page.evaluate(() => document.activeElement?.id);
    await page.focus('#toggle-learning');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.activeElement?.id === 'learning-targets');
    assert.equal(await page.isVisible('#learning'), true);
    await page.focus('#toggle-learning');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.activeElement?.id === 'toggle-learning');
    assert.equal(await page.isVisible('#learning'), false);
    await page.click('#toggle-cspace');
    assert.equal(await focused(), 'space-hip');
    assert.equal(await page.getAttribute('#toggle-cspace', 'aria-pressed'), 'true');
    await page.click('#toggle-cspace');
    assert.equal(await focused(), 'toggle-cspace');
    assert.equal(await page.getAttribute('#toggle-cspace', 'aria-pressed'), 'false');
  });

  test('a figure\'s panel buttons say which is pressed', async () => {
    const { page } = await open({ width: 1280, height: 860 });
    await page.selectOption('#preset', '16');
    const variants = page.locator('#preset-variants button');
    await page.waitForFunction(() => document.querySelectorAll('#preset-variants button').length === 2);
    assert.deepEqual(await variants.evaluateAll((b) => b.map((e) => e.getAttribute('aria-pressed'))), ['true', 'false']);
    await variants.nth(1).click();
    await page.waitForFunction(() => document.querySelector('#preset-variants button[data-variant="1"]').getAttribute('aria-pressed') === 'true');
    assert.equal(await variants.nth(0).getAttribute('aria-pressed'), 'false');
  });

  test('the drawing\'s text alternative describes the scene and follows it; the status line is announced', async () => {
    const { page } = await open({ width: 1280, height: 860 });
    assert.equal(await page.getAttribute('#scene', 'aria-describedby'), 'scene-description');
    assert.equal(await page.getAttribute('#status', 'role'), 'status');
    assert.match(await page.textContent('#scene-description'), /target at 60\.0 cm forward and 45\.0 cm up\. Outcome: the hand reaches the target/);
    await page.evaluate((s) => window.reach.load_scenario(JSON.stringify(s)), AROUND);
    await page.waitForFunction(() => /passing (above|below) the obstacle/.test(document.getElementById('scene-description').textContent));
    assert.match(await page.textContent('#scene-description'), /target at 53\.1 cm forward and 55\.6 cm up, past a round obstacle/);
    await page.selectOption('#preset', '19');
    await page.waitForFunction(() => /^Fig\. 20: .*Outcome: insoluble/.test(document.getElementById('scene-description').textContent));
  });

  test('under simulated deuteranopia and protanopia the hand path, the straight move and the target stay apart', async () => {
    const { page } = await open({ width: 1000, height: 700 }, hashFor(AROUND, ['straight', 'path', 'target']));
    await waitForStill(page);
    const image = decodePng(await canvasShot(page));
    const LAYERS = { path: [0x00, 0x72, 0xb2], straight: [0xa8, 0x50, 0x7f], target: [0xd5, 0x5e, 0x00] };
    const found = Object.fromEntries(Object.keys(LAYERS).map((k) => [k, []]));
    for (let y = 0; y < image.height; y += 1) {
      for (let x = 0; x < image.width; x += 1) {
        const p = image.pixel(x, y).slice(0, 3);
        for (const [name, colour] of Object.entries(LAYERS)) {
          if (p.every((v, i) => Math.abs(v - colour[i]) <= 3)) found[name].push(p);
        }
      }
    }
    for (const [name, pixels] of Object.entries(found)) assert.ok(pixels.length > 30, `${name}: ${pixels.length} pixels in its colour`);
    for (const [kind, matrix] of Object.entries(CVD)) {
      const seen = Object.fromEntries(Object.entries(found).map(([name, pixels]) => [name, lab(mean(pixels.map((p) => simulate(p, matrix))))]));
      for (const [a, b] of [['path', 'straight'], ['path', 'target'], ['straight', 'target']]) {
        assert.ok(deltaE(seen[a], seen[b]) > 20, `${kind}: ${a} and ${b} are ${deltaE(seen[a], seen[b]).toFixed(1)} apart`);
      }
    }
    // The check can fail: the old palette's red target and orange path (and its red straight
    // move) merge under deuteranopia.
    const old = { path: [224, 122, 31], straight: [230, 57, 70], target: [230, 57, 70] };
    assert.ok(deltaE(lab(simulate(old.path, CVD.deuteranopia)), lab(simulate(old.target, CVD.deuteranopia))) < 25);
  });

  test('while the wasm downloads and compiles, the drawing area shows the progress', async () => {
    const page = await shared.browser.newPage({ viewport: { width: 1000, height: 700 } });
    await page.addInitScript(() => {
      window.loadTexts = [];
      new MutationObserver(() => {
        const text = document.getElementById('load-state')?.textContent;
        if (text && window.loadTexts.at(-1) !== text) window.loadTexts.push(text);
      }).observe(document, { subtree: true, childList: true, characterData: true });
    });
    await page.goto(`${shared.server.url}?backend=webgl2`);
    await waitForFrames(page);
    const texts = await page.evaluate(() => window.loadTexts);
    assert.ok(texts.some((t) => /^Downloading Reach… (\d+ %|\d+\.\d MB)$/.test(t)), JSON.stringify(texts));
    assert.ok(texts.includes('Starting Reach…'), JSON.stringify(texts));
    assert.equal(await page.isVisible('#stage-message'), false, 'the message goes once the page runs');
  });
});

/** Machado, Oliveira and Fernandes (2009), severity 1, on linear RGB. */
const CVD = {
  deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.01182, 0.04294, 0.968881]],
  protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
};

const toLinear = (c) => { const v = c / 255; return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
const toCode = (v) => { const c = Math.min(1, Math.max(0, v)); return 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055); };

function simulate(rgb, m) {
  const l = rgb.map(toLinear);
  return m.map((row) => toCode(row[0] * l[0] + row[1] * l[1] + row[2] * l[2]));
}

function mean(pixels) {
  return [0, 1, 2].map((i) => pixels.reduce((s, p) => s + p[i], 0) / pixels.length);
}

/** CIELAB (D65) of an sRGB colour. */
function lab(rgb) {
  const [r, g, b] = rgb.map(toLinear);
  const x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const f = (t) => (t > 0.008856 ? Math.cbrt(t) : 7.787 * t + 16 / 116);
  return [116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))];
}

function deltaE(a, b) {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
