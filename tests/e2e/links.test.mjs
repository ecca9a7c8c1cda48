// The largest links the page accepts open without freezing it: each is planned through the stepped
// path (the status line shows progress while the page keeps its frames going) and ends in a plan;
// links beyond what the page plans are refused, saying why. The longest main-thread task once the
// first frame is drawn is measured with PerformanceObserver's `longtask` entries (tasks over 50
// ms), printed, with the start-up's (the page's first layout, the GPU's pipelines, the first frame:
// the same whatever the link) beside it, and held to issue 13's bound of 100 ms
// (`REACH_LONGTASK_MS` sets another, for a slower machine). What keeps it there
// (docs/model.md §9): the plan, the check, a learning run and a large knowledge base go on in
// pieces of a few milliseconds, sharing 8 ms a frame; a frame that only shows their progress does
// not redraw the picture; and the picture is drawn in a worker (src/web/painter.rs), so that
// where Chromium composites in software (headless, SwiftShader) its read-back of the canvas, which
// alone passed 100 ms a frame on the 2-core CI machine, no longer falls on the page's thread.
// Firefox reports no long tasks, so there the bound is not measured.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { shareBrowser, openPage, waitForFrames, hashFor, shown } from './support.mjs';

const VIEWPORT = { width: 1280, height: 800 };
const LAYERS = ['knowledge', 'obstacles', 'construction', 'straight', 'ghosts', 'path', 'target', 'figure'];
const shared = shareBrowser();
/** Issue 13's bound on a main-thread task (ms), or REACH_LONGTASK_MS's. */
const LONGTASK_MS = Number(process.env.REACH_LONGTASK_MS ?? 100);

/**
 * Records every long task's start and duration in window.longTasks, from the page's start, and
 * marks 'reach-first-frame' once the first frame is drawn; null where the browser reports no
 * long tasks (Firefox).
 */
function observeLongTasks() {
  window.longTasks = PerformanceObserver.supportedEntryTypes.includes('longtask') ? [] : null;
  if (window.longTasks === null) return;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.longTasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
  const drawn = () => {
    if (Number(document.getElementById('scene')?.dataset.frames ?? 0) >= 1) performance.mark('reach-first-frame');
    else requestAnimationFrame(drawn);
  };
  requestAnimationFrame(drawn);
}

const rect = (i) => ({ rect: { center: [-100 + 7 * (i % 8), 110 - 6 * Math.floor(i / 8)], size: [3, 3], angle: 0 } });
const LINKS = {
  'the heaviest search: 25,000 postures, every via point tried': {
    target: [100.2, 27.7], obstacles: [{ rect: { center: [21.8, 55.7], size: [25.4, 23.7], angle: 6 } }], knowledge: { count: 25000, seed: 1 },
  },
  '100,000 postures drawn, no obstacles': { knowledge: { count: 100000 } },
  'a 100-clearance search with 600 postures': {
    target: [100.2, 27.7], obstacles: [{ rect: { center: [21.8, 55.7], size: [25.4, 23.7], angle: 6 } }],
    avoidance: { clearance: 0, clearance_step: 0.4, max_clearance: 39.6 },
  },
  '6,250 postures among 32 obstacles': { knowledge: { count: 6250 }, obstacles: Array.from({ length: 32 }, (_, i) => rect(i)) },
};

describe('the largest links open without freezing the page', { timeout: 900_000 }, () => {
  for (const [name, scenario] of Object.entries(LINKS)) {
    test(name, async () => {
      const page = await shared.browser.newPage({ viewport: VIEWPORT });
      await page.addInitScript(observeLongTasks);
      await page.goto(`${shared.server.url}?backend=webgl2${hashFor(scenario, LAYERS)}`);
      await waitForFrames(page);
      const first = Number(await page.getAttribute('#scene', 'data-frames'));
      const wasPending = JSON.parse(await page.evaluate(() => window.reach.shown())).pending;
      await page.waitForFunction(() => !JSON.parse(window.reach.shown()).pending, null, { timeout: 180_000 });
      const planned = Number(await page.getAttribute('#scene', 'data-frames'));
      if (wasPending) assert.ok(planned > first, 'frames went on while the link was planned');
      assert.equal((await shown(page)).error, false, 'the link was accepted');
      // A drag of the target once planned, then the movement scrubbed through five frames.
      await page.evaluate(() => window.reach.set_target(70, 30));
      await page.waitForFunction(() => !JSON.parse(window.reach.shown()).pending, null, { timeout: 120_000 });
      const frames = Number(await page.getAttribute('#scene', 'data-frames'));
      for (let i = 1; i <= 5; i++) {
        await page.$eval('#time', (el, v) => {
          el.value = String(v);
          el.dispatchEvent(new Event('input', { bubbles: true }));
        }, i * 150);
        await waitForFrames(page, frames + i);
      }
      const state = await shown(page);
      const measured = await page.evaluate(() => {
        if (window.longTasks === null) return undefined;
        const drawn = performance.getEntriesByName('reach-first-frame')[0].startTime;
        const first = window.longTasks.filter(([start]) => start < drawn);
        return { startUp: Math.max(0, ...first.map(([, d]) => d)), tasks: window.longTasks.filter(([start]) => start >= drawn) };
      });
      if (measured === undefined) {
        console.log(`${name}: this browser reports no long tasks, so the bound is not measured; ${state.summary}`);
      } else {
        const { startUp, tasks } = measured;
        const longest = Math.max(0, ...tasks.map(([, d]) => d));
        console.log(`${name}: longest task ${longest.toFixed(0)} ms (${tasks.length} over 50 ms) after the start-up's ${startUp.toFixed(0)} ms; ${state.summary}`);
        assert.ok(longest < LONGTASK_MS, `the longest task took ${longest} ms`);
      }
      await page.close();
    });
  }

  test('a link with more postures than the page plans is refused, saying why', async () => {
    const { page } = await openPage(shared.browser, `${shared.server.url}?backend=webgl2${hashFor({ knowledge: { count: 1000000 } })}`, { viewport: VIEWPORT });
    await waitForFrames(page);
    const state = await shown(page);
    assert.equal(state.error, true);
    assert.match(state.notice, /the link's scenario was refused \(knowledge\.count: the page plans at most 100000 stored postures, got 1000000/);
    await page.close();
  });
});
