// End-to-end tests of the real index.html, built into dist/ and served locally, in the browser
// under test (support.mjs): the figure's pixels on WebGL2 and on WebGPU, backend choice and
// fallback, high-DPI, resizing, the page without a GPU, and errors shown in the page.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import {
  BROWSER, serveDist, launchBrowser, supports, openPage, waitForFrames, waitForStill, checkCanvas, hashFor, result, readmeScreenshot, offeredFile,
} from './support.mjs';

/** The default scenario with only the figure drawn, for pixel checks. */
const FIGURE_ONLY = hashFor({}, ['figure']);

const VIEWPORT = { width: 960, height: 640 };

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

async function withBrowser(capabilities, body) {
  const browser = await launchBrowser(capabilities);
  try {
    await body(browser);
  } finally {
    await browser.close();
  }
}

describe('the page', { timeout: 300_000 }, () => {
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

  test('the README screenshot: Fig. 16, the same reach with no, a small and a large obstacle', async () => {
    await withBrowser([], async (browser) => {
      const { page } = await openPage(browser, `${server.url}?backend=webgl2`, { viewport: { width: 1280, height: 800 } });
      await waitForFrames(page);
      await page.selectOption('#preset', '15');
      await page.waitForFunction(() => !JSON.parse(window.reach.shown()).pending);
      await waitForStill(page);
      assert.match(await page.textContent('#status'), /^reached · /);
      const titles = await page.$$eval('#labels .label-title', (ls) => ls.map((l) => l.textContent));
      assert.deepEqual(titles, ['No obstacle', 'A: small obstacle', 'B: large obstacle']);
      await readmeScreenshot(page, 'screenshot.png');
    });
  });

  test('auto picks WebGPU when the browser gives an adapter, and WebGPU draws the figure', { skip: !supports('webgpu') && 'this browser has no WebGPU here' }, async () => {
    await withBrowser(['webgpu'], async (browser) => {
      const { page, problems } = await openPage(browser, `${server.url}${FIGURE_ONLY}`, { viewport: VIEWPORT });
      await waitForFrames(page);
      await waitForStill(page);
      assert.equal(await page.getAttribute('#scene', 'data-backend'), 'WebGPU');
      assert.match(await page.textContent('#status'), / · WebGPU$/);
      await checkCanvas(page, (await result(page)).target_posture);
      assert.deepEqual(problems, []);
    });
  });

  test('auto falls back to WebGL2 when navigator.gpu gives no adapter', { skip: BROWSER !== 'chromium' && 'only Chromium exposes navigator.gpu without an adapter' }, async () => {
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
      // The drawing worker sizes the buffer when it draws the frame made for the new size.
      await page.waitForFunction(() => {
        const c = document.getElementById('scene');
        const r = c.getBoundingClientRect();
        return c.width === Math.round(r.width * 2) && c.height === Math.round(r.height * 2);
      }, null, { timeout: 20_000 });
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

  test('with neither WebGPU nor WebGL2 the drawing area says why and the page still teaches', async () => {
    await withBrowser(['noGpu'], async (browser) => {
      const { page, problems } = await openPage(browser, server.url, { viewport: VIEWPORT });
      await waitForFrames(page);
      const message = page.locator('#stage-message');
      await message.waitFor({ state: 'visible', timeout: 30_000 });
      const text = await message.textContent();
      assert.match(text, /neither WebGPU nor WebGL2, so the figure cannot be drawn/);
      assert.match(text, /turn on hardware \(graphics\) acceleration/);
      assert.equal(await page.getAttribute('#scene', 'data-backend'), 'none');
      await page.waitForFunction(() => /^reached · /.test(document.getElementById('status').textContent));
      assert.equal(await page.$eval('#status', (e) => e.classList.contains('error')), false);
      await page.selectOption('#preset', '8');
      await page.waitForFunction(() => document.getElementById('caption').textContent.length > 80);
      await page.waitForFunction(() => /avoidance side/.test(document.getElementById('status').textContent));
      const plotted = await page.$eval('#speed-plot', (c) => {
        const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        return data.some((v, i) => i % 4 === 3 && v > 0);
      });
      assert.ok(plotted, 'the speed plot is drawn');
      const file = await offeredFile(page, '#export-result');
      assert.deepEqual(JSON.parse(file.data), await result(page));
      await page.click('#save-png');
      await page.waitForFunction(() => /there is no picture to save/.test(document.getElementById('status').textContent));
      assert.deepEqual(problems, []);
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
