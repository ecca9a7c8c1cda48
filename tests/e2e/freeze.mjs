// The page never freezes (issue 13): the worst links the page accepts, and those it refuses,
// are opened in headless Chromium and the longest main-thread task after start-up (connecting
// to the GPU; the link's scenario is planned from the first frame on) is measured with
// PerformanceObserver's `longtask` entries (tasks over 50 ms). Heavy
// plans must go on between frames; what the page cannot step finely enough it refuses, saying so.
// Not part of scripts/test (it asserts a time, and on a loaded machine with an emulated GPU even
// the default scenario's frames take longer); run it with `env -C tests/e2e node --test freeze.mjs`.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { shareBrowser, openPage, waitForFrames, hashFor, shown } from './support.mjs';

const VIEWPORT = { width: 1280, height: 800 };
const LAYERS = ['knowledge', 'obstacles', 'construction', 'straight', 'ghosts', 'path', 'target', 'figure'];
const shared = shareBrowser();

/** Records every long task's start and duration in window.longTasks, from the page's start. */
function observeLongTasks() {
  window.longTasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.longTasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
}

const rect = (i) => ({ rect: { center: [-100 + 7 * (i % 8), 110 - 6 * Math.floor(i / 8)], size: [3, 3], angle: 0 } });
const LINKS = {
  'a million postures among 32 obstacles': { knowledge: { count: 1000000 }, obstacles: Array.from({ length: 32 }, (_, i) => rect(i)) },
  'a million postures, no obstacles': { knowledge: { count: 1000000 } },
  'the README example: 100,000 postures, every via point tried': {
    target: [100.2, 27.7], obstacles: [{ rect: { center: [21.8, 55.7], size: [25.4, 23.7], angle: 6 } }], knowledge: { count: 100000, seed: 1 },
  },
  '100,000 postures drawn, no obstacles': { knowledge: { count: 100000 } },
  'a 100-clearance search with 600 postures': {
    target: [100.2, 27.7], obstacles: [{ rect: { center: [21.8, 55.7], size: [25.4, 23.7], angle: 6 } }],
    avoidance: { clearance: 0, clearance_step: 0.4, max_clearance: 39.6 },
  },
  '6,250 postures among 32 obstacles': { knowledge: { count: 6250 }, obstacles: Array.from({ length: 32 }, (_, i) => rect(i)) },
};

describe('no link freezes the page', { timeout: 600_000 }, () => {
  for (const [name, scenario] of Object.entries(LINKS)) {
    test(name, async () => {
      const page = await shared.browser.newPage({ viewport: VIEWPORT });
      await page.addInitScript(observeLongTasks);
      await page.goto(`${shared.server.url}?backend=webgl2${hashFor(scenario, LAYERS)}`);
      await waitForFrames(page);
      await page.waitForFunction(() => !JSON.parse(window.reach.shown()).pending, null, { timeout: 120_000 });
      // A drag of the target once planned, then the movement scrubbed through five frames.
      await page.evaluate(() => window.reach.set_target(70, 30));
      await page.waitForFunction(() => !JSON.parse(window.reach.shown()).pending, null, { timeout: 120_000 });
      const frames = Number(await page.getAttribute('#scene', 'data-frames'));
      for (let i = 1; i <= 5; i++) {
        await page.$eval('#time', (el, v) => {
          el.value = String(v);
          el.dispatchEvent(new Event('input', { bubbles: true }));
        }, i * 150);
      }
      await waitForFrames(page, frames + 5);
      const state = await shown(page);
      const tasks = await page.evaluate(() => {
        const loaded = performance.getEntriesByName('reach-started')[0]?.startTime ?? 0;
        return window.longTasks.filter(([start, duration]) => start + duration > loaded);
      });
      const longest = Math.max(0, ...tasks.map(([, d]) => d));
      console.log(`${name}: longest task ${longest.toFixed(0)} ms (${tasks.length} over 50 ms); ${state.summary}`);
      assert.ok(longest < 100, `the longest task took ${longest} ms`);
      await page.close();
    });
  }

  test('a link with more postures than the page plans is refused, saying why', async () => {
    const { page } = await openPage(shared.browser, `${shared.server.url}?backend=webgl2${hashFor(LINKS['a million postures, no obstacles'])}`, { viewport: VIEWPORT });
    await waitForFrames(page);
    const state = await shown(page);
    assert.equal(state.error, true);
    assert.match(state.notice, /the link's scenario was refused \(knowledge\.count: the page plans at most 100000 stored postures, got 1000000/);
    await page.close();
  });
});
