// The frame-time benchmark (bench.html): drags the target around a circle, one replan and
// redraw per animation frame, and records how long each takes and how far apart frames come;
// then plans a worst case (every via point tried, then insoluble) with 25,000 stored postures
// and records the gaps between frames while that plan is carried out between them. The results
// go to #results as JSON.
import init, { start } from '../pkg/reach.js';

const scenario = {
  target: [53.1, 55.6],
  obstacles: [{ circle: { center: [56.3, 44.4], radius: 5.1 } }],
};
const FRAMES = 240;

function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))];
}

function summary(values) {
  return {
    median_ms: percentile(values, 0.5),
    p95_ms: percentile(values, 0.95),
    max_ms: Math.max(...values),
  };
}

function frames(count, each) {
  return new Promise((done) => {
    const intervals = [];
    let last = null;
    let i = 0;
    const tick = (now) => {
      if (last !== null) intervals.push(now - last);
      last = now;
      if (i === count || each(i) === false) {
        done(intervals);
        return;
      }
      i += 1;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

async function main() {
  location.hash = `#s=${encodeURIComponent(JSON.stringify(scenario))}&l=knowledge,obstacles,construction,attempts,straight,path,target,figure`;
  await init();
  const reach = await start('scene', 'status');
  const work = [];
  const intervals = await frames(FRAMES, (i) => {
    const angle = (2 * Math.PI * i) / 60;
    const t0 = performance.now();
    reach.set_target(53.1 + 6 * Math.cos(angle), 55.6 + 6 * Math.sin(angle));
    work.push(performance.now() - t0);
  });
  // The worst case: every via point and delay is tried before the task is found insoluble.
  // The browser's own limit: frames that only redraw (scrubbing the time, no replanning), then
  // the same with 2 ms of idle JavaScript added to each; under software rendering the second
  // already misses every other frame, which bounds what any page can do there.
  const time = document.getElementById('time');
  const scrub = (spin) => frames(120, (i) => {
    const start = performance.now();
    while (performance.now() - start < spin);
    time.value = String((i * 8) % 1000);
    time.dispatchEvent(new Event('input'));
  });
  const redrawOnly = summary(await scrub(0));
  const redrawPlus2ms = summary(await scrub(2));
  const heavy = {
    target: [100.2, 27.7],
    obstacles: [{ rect: { center: [21.8, 55.7], size: [25.4, 23.7], angle: 6 } }],
    knowledge: { count: 25000, seed: 1 },
  };
  const t0 = performance.now();
  reach.load_scenario(JSON.stringify(heavy));
  const blocking = performance.now() - t0;
  const status = document.getElementById('status');
  const heavyIntervals = await frames(100000, () => JSON.parse(reach.shown()).pending);
  const results = {
    drag: { frames: FRAMES, plan_and_draw: summary(work), frame_interval: summary(intervals) },
    browser: { redraw_only_interval: redrawOnly, redraw_plus_2ms_interval: redrawPlus2ms },
    heavy: {
      stored_postures: 25000,
      first_call_ms: blocking,
      frames: heavyIntervals.length,
      total_ms: performance.now() - t0,
      frame_interval: summary(heavyIntervals),
      status: JSON.parse(reach.shown()).status,
      status_line: status.textContent,
    },
  };
  document.getElementById('results').textContent = JSON.stringify(results, null, 2);
}

main().catch((error) => {
  document.getElementById('results').textContent = `failed: ${error}`;
});
