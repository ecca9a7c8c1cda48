// The frame-time benchmark page (bench.html) and the download size, in the browser under test.
// Prints the figures the README reports; the test asserts only that the benchmark ran to the
// end and that the page stays within its size budget, never a time.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gunzipSync } from 'node:zlib';
import { BROWSER, DIST, serveDist, launchBrowser } from './support.mjs';

let server;
before(async () => { server = await serveDist(); });
after(async () => { await server?.close(); });

test('the benchmark page drags the target for 240 frames, then plans a worst case with 25,000 postures between frames', { timeout: 180_000 }, async () => {
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(`${server.url}bench.html?backend=webgl2`);
    await page.waitForFunction(() => !document.getElementById('results').textContent.startsWith('running'), null, { timeout: 170_000 });
    const text = await page.textContent('#results');
    assert.doesNotMatch(text, /^failed/);
    const results = JSON.parse(text);
    const where = BROWSER === 'chromium' ? 'headless Chromium, WebGL2 on SwiftShader' : 'Firefox ESR under Xvfb, WebGL2 on Mesa';
    console.log(`benchmark (${where}): ${JSON.stringify(results)}`);
    assert.equal(results.drag.frames, 240);
    assert.ok(results.drag.plan_and_draw.median_ms > 0);
    assert.match(results.heavy.status, /^insoluble/);
    assert.ok(results.heavy.frames > 3, 'the heavy plan went on between frames');
  } finally {
    await browser.close();
  }
});

// The page's budget (issue 12): 1.0 MB, that is 1,000,000 bytes, gzip-compressed, as it is sent:
// the FILE.gz copies beside the files (scripts/serve sends them), each checked to hold its file.
test('the wasm and JavaScript the page loads stay within 1.0 MB gzip-compressed', () => {
  const files = [
    ...readdirSync(join(DIST, 'pkg')).map((f) => join(DIST, 'pkg', f)),
    // index.html loads web/main.js; web/bench.js is the benchmark page's.
    join(DIST, 'web', 'main.js'),
  ].filter((f) => f.endsWith('.js') || f.endsWith('.wasm'));
  const sizes = Object.fromEntries(files.map((f) => {
    const sent = readFileSync(`${f}.gz`);
    assert.ok(gunzipSync(sent).equals(readFileSync(f)), `${f}.gz holds ${f}`);
    return [f.slice(DIST.length + 1), sent.length];
  }));
  const total = Object.values(sizes).reduce((a, b) => a + b, 0);
  console.log(`gzip-compressed sizes as sent: ${JSON.stringify(sizes)}, total ${total} bytes`);
  assert.ok(total <= 1.0e6, `${total} bytes`);
});
