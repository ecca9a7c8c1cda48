// End-to-end tests of the real index.html, built into dist/ and served locally, in headless
// Chromium: the figure's pixels on WebGL2 and on WebGPU, backend choice and fallback, high-DPI,
// resizing, and errors shown in the page.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import {
  REPO, serveDist, launchChromium, openPage, waitForFrames, waitForStill, checkCanvas, hashFor, result,
} from './support.mjs';

/** The default scenario with only the figure drawn, for pixel checks. */
const FIGURE_ONLY = hashFor({}, ['figure']);

/** Flags under which headless Chromium gives WebGPU a SwiftShader Vulkan adapter that draws. */
const WEBGPU_FLAGS = [
  '--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader',
];
const VIEWPORT = { width: 960, height: 640 };

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

async function withBrowser(flags, body) {
  const browser = await launchChromium(flags);
  try {
    await body(browser);
  } finally {
    await browser.close();
  }
}

describe('the page', { timeout: 120_000 }, () => {
  test('WebGL2 draws the figure where forward kinematics puts it', async () => {
    await withBrowser([], async (browser) => {
      const { page, problems } = await openPage(browser, `${server.url}?backend=webgl2${FIGURE_ONLY}`, { viewport: VIEWPORT });
      await waitForFrames(page);
      await waitForStill(page);
      assert.equal(await page.getAttribute('#scene', 'data-backend'), 'WebGL2');
      assert.match(await page.textContent('#status'), /^reached · eq\. 12: 1 cycle, \d\.\d cm · movement \d+ ms · WebGL2$/);
      const plan = await result(page);
      const counts = await checkCanvas(page, plan.target_posture);
      assert.ok(counts.background > 3000, `only ${counts.background} background samples`);
      assert.deepEqual(problems, []);
    });
  });

  test('the README screenshot: a reach around an obstacle, every layer but the attempts', async () => {
    await withBrowser([], async (browser) => {
      const scenario = { target: [50.3, 102.4], obstacles: [{ circle: { center: [50.3, 19.4], radius: 4.4 } }] };
      const layers = ['knowledge', 'obstacles', 'construction', 'straight', 'ghosts', 'strobe', 'path', 'target', 'figure'];
      const { page } = await openPage(browser, `${server.url}?backend=webgl2${hashFor(scenario, layers)}`, { viewport: { width: 1280, height: 800 } });
      await waitForFrames(page);
      await waitForStill(page);
      assert.match(await page.textContent('#status'), /^reached · .* avoidance side (above|below) · delay 40 % · clearance 5 cm/);
      mkdirSync(join(REPO, 'docs'), { recursive: true });
      await page.screenshot({ path: join(REPO, 'docs', 'screenshot.png') });
    });
  });

  test('auto picks WebGPU when the browser gives an adapter, and WebGPU draws the figure', async () => {
    await withBrowser(WEBGPU_FLAGS, async (browser) => {
      const { page, problems } = await openPage(browser, `${server.url}${FIGURE_ONLY}`, { viewport: VIEWPORT });
      await waitForFrames(page);
      await waitForStill(page);
      assert.equal(await page.getAttribute('#scene', 'data-backend'), 'WebGPU');
      assert.match(await page.textContent('#status'), / · WebGPU$/);
      await checkCanvas(page, (await result(page)).target_posture);
      assert.deepEqual(problems, []);
    });
  });

  test('auto falls back to WebGL2 when navigator.gpu gives no adapter', async () => {
    await withBrowser([], async (browser) => {
      const { page } = await openPage(browser, `${server.url}${FIGURE_ONLY}`, { viewport: VIEWPORT });
      await waitForFrames(page);
      await waitForStill(page);
      assert.equal(await page.evaluate(() => 'gpu' in navigator), true, 'this Chromium exposes navigator.gpu');
      assert.equal(await page.getAttribute('#scene', 'data-backend'), 'WebGL2');
      await checkCanvas(page, (await result(page)).target_posture);
    });
  });

  test('on a high-DPI screen the drawing buffer has the screen\'s pixels', async () => {
    await withBrowser([], async (browser) => {
      const { page } = await openPage(browser, `${server.url}?backend=webgl2${FIGURE_ONLY}`, { viewport: VIEWPORT, deviceScaleFactor: 2 });
      await waitForFrames(page);
      await waitForStill(page);
      const size = await page.evaluate(() => {
        const c = document.getElementById('scene');
        const r = c.getBoundingClientRect();
        return { width: c.width, height: c.height, css: [r.width, r.height] };
      });
      assert.equal(size.width, Math.round(size.css[0] * 2));
      assert.equal(size.height, Math.round(size.css[1] * 2));
      await checkCanvas(page, (await result(page)).target_posture);
    });
  });

  test('the canvas follows the window size', async () => {
    await withBrowser([], async (browser) => {
      const { page } = await openPage(browser, `${server.url}?backend=webgl2${FIGURE_ONLY}`, { viewport: VIEWPORT });
      await waitForFrames(page);
      await waitForStill(page);
      const before = await page.evaluate(() => document.getElementById('scene').width);
      const frames = Number(await page.getAttribute('#scene', 'data-frames'));
      await page.setViewportSize({ width: 1280, height: 800 });
      await waitForFrames(page, frames + 1);
      const after = await page.evaluate(() => {
        const c = document.getElementById('scene');
        return { width: c.width, css: Math.round(c.getBoundingClientRect().width) };
      });
      assert.ok(after.width > before, `the canvas stayed ${after.width} px wide`);
      assert.equal(after.width, after.css);
      await checkCanvas(page, (await result(page)).target_posture);
    });
  });

  test('with neither WebGPU nor WebGL2 the page says so instead of showing a blank canvas', async () => {
    await withBrowser(['--disable-webgl', '--disable-3d-apis'], async (browser) => {
      const { page } = await openPage(browser, server.url, { viewport: VIEWPORT });
      const status = page.locator('#status.error');
      await status.waitFor({ timeout: 30_000 });
      assert.match(await status.textContent(), /could draw with neither WebGPU nor WebGL2/);
    });
  });

  test('an unknown backend in the URL is reported in the status line', async () => {
    await withBrowser([], async (browser) => {
      const { page } = await openPage(browser, `${server.url}?backend=vulkan`, { viewport: VIEWPORT });
      const status = page.locator('#status.error');
      await status.waitFor({ timeout: 30_000 });
      assert.match(await status.textContent(), /backend=vulkan is not known: use auto, webgpu or webgl2/);
    });
  });

  test('a panic shows a message in the page, not only in the console', async () => {
    await withBrowser([], async (browser) => {
      const { page } = await openPage(browser, `${server.url}?backend=webgl2`, { viewport: VIEWPORT });
      await waitForFrames(page);
      await page.evaluate(async () => {
        const module = await import('./pkg/reach.js');
        try { module.panic_for_test(); } catch { /* the wasm trap after the hook has run */ }
      });
      const status = page.locator('#status.error');
      await status.waitFor({ timeout: 10_000 });
      assert.match(await status.textContent(), /internal error \(panic_for_test was called, at src\/web\/mod.rs:\d+\)\. Reload the page\./);
    });
  });
});
