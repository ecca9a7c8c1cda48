// Screenshots of some figures at two sizes (not a test; run by hand).
import { serveDist, launchBrowser, openPage, waitForFrames, waitForStill } from './support.mjs';
const server = await serveDist();
const browser = await launchBrowser();
const figures = (process.env.FIGS ?? '1,8,10,16').split(',').map(Number);
for (const [w, h] of [[1280, 800], [390, 844]]) {
  const { page, problems } = await openPage(browser, `${server.url}?backend=webgl2`, { viewport: { width: w, height: h } });
  await waitForFrames(page);
  for (const i of figures) {
    await page.selectOption('#preset', String(i));
    await page.waitForFunction(() => !JSON.parse(window.reach.shown()).pending, null, { timeout: 120_000 });
    await waitForStill(page);
    await page.waitForTimeout(300);
    await page.screenshot({ path: `/tmp/i11fig-shots/fig${i + 1}-${w}.png`, fullPage: process.env.FULL === '1' });
    await page.locator('.canvas-wrap').screenshot({ path: `/tmp/i11fig-shots/fig${i + 1}-${w}-canvas.png` });
    if (w === 1280) await page.locator('.plots').screenshot({ path: `/tmp/i11fig-shots/fig${i + 1}-plots.png` });
  }
  console.log(w, problems);
  await page.close();
}
await browser.close();
await server.close();
