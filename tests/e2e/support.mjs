// Helpers for the end-to-end tests: a static server for dist/, the browser (Debian's Chromium
// headless, or with BROWSER=firefox Debian's Firefox ESR over WebDriver BiDi, headed on a
// virtual X display so that it has WebGL2 through Mesa), PNG decoding, and the figure's
// geometry worked out independently of the wasm code (thesis eq. 1-2, docs/model.md §1).
//
// The tests drive either browser through the same Playwright API; what differs between them
// is only here: how each is launched, and which capabilities (WebGPU, no WebGL) each can be
// launched with.
import { after, before } from 'node:test';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { chromium, firefox } from 'playwright-core';
import { PNG } from 'pngjs';

export const REPO = resolve(fileURLToPath(new URL('../..', import.meta.url)));
export const DIST = join(REPO, 'dist');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.json': 'application/json',
};

/** Serves the built page from dist/ on a free local port; resolves to { url, close }. */
export async function serveDist() {
  const server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url, 'http://x').pathname);
    const file = normalize(join(DIST, path.endsWith('/') ? `${path}index.html` : path));
    if (!file.startsWith(DIST)) {
      response.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(file);
      response.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  return {
    url: `http://127.0.0.1:${server.address().port}/`,
    close: () => new Promise((ok) => server.close(ok)),
  };
}

/** The browser under test: `chromium` (the default) or `firefox` (BROWSER=firefox). */
export const BROWSER = process.env.BROWSER === 'firefox' ? 'firefox' : 'chromium';

/** Chromium's flags for each capability a test can ask for. */
const CHROMIUM_FLAGS = {
  // WebGPU on a SwiftShader Vulkan adapter that draws.
  webgpu: ['--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader'],
  // Neither WebGL nor WebGPU: with only the first two flags, Chromium still gives a worker's
  // OffscreenCanvas WebGL2 (where the page draws), so the GPU and its software fallback go too.
  noGpu: ['--disable-webgl', '--disable-3d-apis', '--disable-gpu', '--disable-software-rasterizer'],
};

/** Whether the browser under test can be launched with `capability` (a CHROMIUM_FLAGS key):
 * Firefox ESR has no WebGPU on Linux; headless, it has no WebGL at all. */
export function supports(capability) {
  return BROWSER === 'chromium' || capability === 'noGpu';
}

/**
 * The browser under test, with the given capabilities ('webgpu', 'noGpu'); Playwright gives
 * each launch a new, empty profile of its own.
 */
export async function launchBrowser(capabilities = []) {
  if (BROWSER === 'firefox') return launchFirefox(capabilities.includes('noGpu'));
  return launchChromium(capabilities.flatMap((c) => CHROMIUM_FLAGS[c]));
}

/** Debian's Chromium, headless, with the flags it needs in a container and any `extra` ones. */
async function launchChromium(extra = []) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: [
      '--no-sandbox',
      '--disable-gpu-sandbox',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      '--disable-quic',
      '--enable-unsafe-swiftshader',
      ...extra,
    ],
  });
}

/** Firefox's preferences that turn WebGL and WebGPU off, as Chromium's `noGpu` flags do. */
const FIREFOX_NO_GPU = { 'webgl.disabled': true, 'dom.webgpu.enabled': false };

/**
 * Debian's Firefox ESR over WebDriver BiDi (Playwright's `moz-firefox` channel drives a
 * stock Firefox through the WebDriver BiDi server built into it, so no geckodriver is needed).
 * With WebGL it runs headed on an X display (a virtual one when there is none): headless
 * Firefox has no WebGL here. Without, it runs headless with WebGL turned off by preference,
 * since whether headless Firefox finds a GL depends on the display around it.
 */
async function launchFirefox(noGpu) {
  if (!noGpu) await ensureDisplay();
  return firefox.launch({
    channel: 'moz-firefox',
    executablePath: process.env.FIREFOX ?? '/usr/bin/firefox-esr',
    headless: noGpu,
    firefoxUserPrefs: {
      'browser.shell.checkDefaultBrowser': false,
      'datareporting.policy.dataSubmissionEnabled': false,
      'app.update.enabled': false,
      ...(noGpu ? FIREFOX_NO_GPU : {}),
    },
  });
}

let display = null;

/** Starts Xvfb on a free display for this process's browsers, unless DISPLAY is set. */
async function ensureDisplay() {
  if (process.env.DISPLAY || display) return;
  let number = 90 + (process.pid % 400);
  while (existsSync(`/tmp/.X11-unix/X${number}`) || existsSync(`/tmp/.X${number}-lock`)) number += 1;
  display = spawn('Xvfb', [`:${number}`, '-screen', '0', '1920x1080x24', '-nolisten', 'tcp'], { stdio: 'ignore' });
  // The display must not keep the test process alive once its tests are done; it ends with it.
  display.unref();
  process.on('exit', () => display.kill());
  process.env.DISPLAY = `:${number}`;
  for (let i = 0; i < 100 && !existsSync(`/tmp/.X11-unix/X${number}`); i++) {
    await new Promise((ok) => setTimeout(ok, 50));
  }
}

/**
 * For a test file whose tests share one served dist/ and one browser: starts both before the
 * file's tests and closes both after them. The returned object's `server` and `browser` are set
 * once the tests run.
 */
export function shareBrowser(capabilities = []) {
  const shared = {};
  before(async () => {
    shared.server = await serveDist();
    shared.browser = await launchBrowser(capabilities);
  });
  after(async () => {
    await shared.browser?.close();
    await shared.server?.close();
  });
  return shared;
}

/**
 * Screenshots `page` for the README as docs/`name`. The README shows Chromium's pictures, so in
 * another browser the screenshot is taken, and must succeed, but is not saved.
 */
export async function readmeScreenshot(page, name) {
  await painted(page);
  return page.screenshot(BROWSER === 'chromium' ? { path: join(REPO, 'docs', name) } : {});
}

/**
 * Types `text` into the field `selector` in place of what it held, as `page.fill` does. In
 * Firefox `page.fill` cannot select a number field's text first (number inputs have no text
 * selection there) and would add to the old value, so there the field is emptied first.
 */
export async function fillField(page, selector, text) {
  if (BROWSER === 'firefox') await page.fill(selector, '');
  await page.fill(selector, text);
}

/**
 * Clicks `selector` and returns the file the page then offers for download, as { name, data }.
 * Firefox ESR's WebDriver BiDi announces a download without the download id that Playwright
 * waits for, so there no download event comes: the page's own link is read instead, in the page,
 * as it is clicked (its file name, and the bytes at its address, fetched before the page lets
 * the address go).
 */
export async function offeredFile(page, selector) {
  if (BROWSER === 'chromium') {
    const [file] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
    const chunks = [];
    for await (const chunk of await file.createReadStream()) chunks.push(chunk);
    return { name: file.suggestedFilename(), data: Buffer.concat(chunks) };
  }
  const count = await page.evaluate(() => {
    if (!window.offeredFiles) {
      window.offeredFiles = [];
      const click = HTMLAnchorElement.prototype.click;
      HTMLAnchorElement.prototype.click = function offer() {
        if (this.download) {
          const file = fetch(this.href).then((r) => r.blob()).then((blob) => new Promise((ok) => {
            const reader = new FileReader();
            reader.onload = () => ok({ name: this.download, base64: reader.result.split(',')[1] });
            reader.readAsDataURL(blob);
          }));
          window.offeredFiles.push(file);
        }
        return click.call(this);
      };
    }
    return window.offeredFiles.length;
  });
  await page.click(selector);
  await page.waitForFunction((n) => window.offeredFiles.length > n, count, { timeout: 30_000 });
  const { name, base64 } = await page.evaluate((n) => window.offeredFiles[n], count);
  return { name, data: Buffer.from(base64, 'base64') };
}

/** Opens `url` in a new page and waits until the canvas reports at least one drawn frame. */
export async function openPage(browser, url, options = {}) {
  const page = await browser.newPage(options);
  const problems = [];
  page.on('pageerror', (error) => problems.push(String(error)));
  await page.goto(url);
  return { page, problems };
}

export async function waitForFrames(page, atLeast = 1) {
  await page.waitForFunction(
    (n) => window.reach !== undefined && Number(document.getElementById('scene')?.dataset.frames ?? 0) >= n,
    atLeast,
    { timeout: 30_000 },
  );
  await painted(page);
}

/**
 * Waits until the canvas shows the newest frame: the page draws in a worker
 * (src/web/painter.rs), which says when it has drawn each frame (`data-painted`), and the
 * browser shows a drawn frame at its next display frame or two.
 */
export async function painted(page) {
  await page.waitForFunction(() => document.getElementById('scene')?.dataset.painted !== 'false', null, { timeout: 60_000 });
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
}

/** A screenshot of the element `selector` (the canvas by default) once it shows the newest frame. */
export async function canvasShot(page, selector = '#scene') {
  await painted(page);
  return page.locator(selector).screenshot();
}

/** Decodes a PNG buffer into { width, height, pixel(x, y) -> [r, g, b, a] }. */
export function decodePng(buffer) {
  const png = PNG.sync.read(buffer);
  return {
    width: png.width,
    height: png.height,
    pixel(x, y) {
      const i = 4 * (y * png.width + x);
      return [...png.data.subarray(i, i + 4)];
    },
  };
}

/**
 * Waits until the movement has played to its end, so that the figure shows the target posture:
 * asked of the page's state (nothing planned under way, nothing playing), since the play
 * button's label is brought up to date only at the next drawn frame and still reads 'Play'
 * from the movement before just after a new plan starts one.
 */
export async function waitForStill(page) {
  await page.waitForFunction(
    () => {
      const shown = window.reach && JSON.parse(window.reach.shown());
      return shown && !shown.pending && !shown.playing && document.getElementById('play')?.textContent === 'Play';
    },
    null,
    { timeout: 30_000 },
  );
}

/** The current result, as `reach plan` prints it, from the page's handle (src/web/shell.rs). */
export async function result(page) {
  return JSON.parse(await page.evaluate(() => window.reach.result_json()));
}

/** What the page shows, as data, from its handle (State::shown_json in src/web/state.rs). */
export async function shown(page) {
  return JSON.parse(await page.evaluate(() => window.reach.shown()));
}

/** The hash that opens `scenario` with only the named layers on (see src/web/link.rs). */
export function hashFor(scenario, layers = ['figure']) {
  return `#s=${encodeURIComponent(JSON.stringify(scenario))}&l=${layers.join(',')}`;
}

/** The colours the scene uses (src/render/scene.rs), as sRGB bytes. */
export const COLOURS = {
  background: [0xf8, 0xf6, 0xf1],
  scenery: [0x8a, 0x84, 0x79],
  limb: [0x2b, 0x4c, 0x7e],
  joint: [0x14, 0x21, 0x3d],
  fingertip: [0xd5, 0x5e, 0x00],
};
export const RADII = { limb: 1.0, joint: 1.8, fingertip: 1.5 };
/** The least half-thickness of a limb as drawn, in pixels (src/render/scene.rs, LEAST_LIMB_PX). */
export const LEAST_LIMB_PX = 3.5;

/** Hip, shoulder, elbow and fingertip (cm) of the default body at `posture` (eq. 1-2). */
export function joints(posture = [90, 180, 90], lengths = [50, 33, 45]) {
  const points = [[0, 0]];
  let direction = 0;
  for (let k = 0; k < 3; k++) {
    direction += (posture[k] * Math.PI) / 180;
    const [x, y] = points[k];
    points.push([x + lengths[k] * Math.cos(direction), y + lengths[k] * Math.sin(direction)]);
  }
  return points;
}

/**
 * The figure's shapes in drawing order, as [a, b, radius, colour], at a view of `scale` pixels
 * a centimetre: where a limb would be under LEAST_LIMB_PX, the figure is drawn thicker.
 */
export function figureShapes(posture, scale = Infinity) {
  const j = joints(posture);
  const knee = [45, 0];
  const foot = [45, -45];
  const thick = Math.max(1, LEAST_LIMB_PX / (scale * RADII.limb));
  const [limb, joint, fingertip] = [RADII.limb, RADII.joint, RADII.fingertip].map((r) => r * thick);
  return [
    [j[0], knee, limb, COLOURS.scenery],
    [knee, foot, limb, COLOURS.scenery],
    ...[0, 1, 2].map((k) => [j[k], j[k + 1], limb, COLOURS.limb]),
    ...[0, 1, 2].map((k) => [j[k], j[k], joint, COLOURS.joint]),
    [j[3], j[3], fingertip, COLOURS.fingertip],
  ];
}

function distanceToSegment([px, py], [ax, ay], [bx, by]) {
  const [dx, dy] = [bx - ax, by - ay];
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.min(1, Math.max(0, ((px - ax) * dx + (py - ay) * dy) / len2)) : 0;
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/**
 * The colour expected at a world point: the topmost shape's that covers it with `edge` cm to
 * spare, the background where no shape comes within `edge`, or null on an edge. A shape whose
 * colour is null marks a region left unchecked (drawn in a colour the test does not predict).
 */
export function expectedColour(shapes, point, edge) {
  let colour = COLOURS.background;
  for (const [a, b, radius, c] of shapes) {
    const d = distanceToSegment(point, a, b);
    if (d < radius - edge && c !== null) colour = c;
    else if (d <= radius + edge) colour = null;
  }
  return colour;
}

export function sameColour(found, wanted, tolerance = 3) {
  return wanted.every((w, i) => Math.abs(found[i] - w) <= tolerance);
}

/**
 * Checks a screenshot of the canvas against the figure at `posture`, using the world-to-pixel
 * map the page publishes in the canvas's data-view attribute: every segment's centre line has
 * the colour of the topmost shape there, and every grid point away from the figure is the
 * background. Returns counts of what was checked; throws on the first wrong pixel.
 */
export function checkFigure(image, view, posture = [90, 180, 90], extra = []) {
  const shapes = [...extra, ...figureShapes(posture, view.scale)];
  const edge = 2.0 / view.scale;
  const toPx = ([x, y]) => [view.originX + x * view.scale, view.originY - y * view.scale];
  const toWorld = ([px, py]) => [(px - view.originX) / view.scale, (view.originY - py) / view.scale];
  const check = (world, what) => {
    const wanted = expectedColour(shapes, world, edge);
    if (wanted === null) return null;
    const [px, py] = toPx(world).map(Math.floor);
    const found = image.pixel(px, py);
    if (!sameColour(found, wanted)) {
      throw new Error(`${what} at (${world.map((v) => v.toFixed(2))}) cm, pixel (${px}, ${py}): found ${found}, expected ${wanted}`);
    }
    return wanted;
  };
  const j = joints(posture);
  let limb = 0;
  for (let k = 0; k < 3; k++) {
    for (let i = 0; i <= 40; i++) {
      const t = i / 40;
      const p = [j[k][0] + t * (j[k + 1][0] - j[k][0]), j[k][1] + t * (j[k + 1][1] - j[k][1])];
      if (check(p, `segment ${k}`) === COLOURS.limb) limb++;
    }
  }
  for (const p of j) check(p, 'joint');
  let background = 0;
  for (let y = 0; y < image.height; y += 6) {
    for (let x = 0; x < image.width; x += 6) {
      if (check(toWorld([x + 0.5, y + 0.5]), 'grid point') === COLOURS.background) background++;
    }
  }
  if (limb < 40) throw new Error(`only ${limb} samples on the limbs had the limb colour`);
  return { limb, background };
}

/** Screenshots the canvas and checks the figure in it; returns what checkFigure counted. */
export async function checkCanvas(page, posture, extra = []) {
  const view = JSON.parse(await page.getAttribute('#scene', 'data-view'));
  const image = decodePng(await canvasShot(page));
  return checkFigure(image, view, posture, extra);
}

/** Opens `scenario` with only `layers`, waits for the movement's end, and checks the figure at
 * the target posture (and any `extra` shapes drawn below it); returns the result. */
export async function openStill(browser, url, scenario, layers, options = {}) {
  const { page, problems } = await openPage(browser, url + hashFor(scenario, layers), options);
  await waitForFrames(page);
  await waitForStill(page);
  return { page, problems, plan: await result(page) };
}
