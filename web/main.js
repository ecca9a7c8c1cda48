// Loads the wasm module, with its progress in the drawing area, and starts Reach. Everything
// else happens in Rust (src/web/); this file only reports what Rust cannot: a module that fails
// to load, or a browser without WebAssembly.
// The running page's handle (see src/web/shell.rs) is kept as window.reach, for the tests.
import init, { start } from '../pkg/reach.js';

const WASM = new URL('../pkg/reach_bg.wasm', import.meta.url);
const status = document.getElementById('status');
const message = document.getElementById('stage-message');
const state = document.getElementById('load-state');
const progress = document.getElementById('load-progress');

function showError(text) {
  status.textContent = text;
  status.classList.add('error');
  state.textContent = text;
  progress.hidden = true;
}

/** The module's bytes, with the download's progress shown: a share of the size when the
 * server says it (and sends it uncompressed), else the megabytes so far. */
async function download() {
  const response = await fetch(WASM);
  if (!response.ok) throw new Error(`${WASM.pathname}: HTTP ${response.status}`);
  const encoded = response.headers.get('content-encoding');
  const total = encoded ? 0 : Number(response.headers.get('content-length') ?? 0);
  if (!response.body) return new Uint8Array(await response.arrayBuffer());
  const reader = response.body.getReader();
  const chunks = [];
  let received = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(value);
    received += value.length;
    if (total > 0) {
      progress.max = total;
      progress.value = received;
      state.textContent = `Downloading Reach… ${Math.round((100 * received) / total)} %`;
    } else {
      state.textContent = `Downloading Reach… ${(received / 1e6).toFixed(1)} MB`;
    }
  }
  const bytes = new Uint8Array(received);
  let at = 0;
  for (const chunk of chunks) {
    bytes.set(chunk, at);
    at += chunk.length;
  }
  return bytes;
}

async function main() {
  if (typeof WebAssembly !== 'object') {
    showError('Reach needs a browser with WebAssembly; try a current Chrome, Edge, Firefox or Safari.');
    return;
  }
  try {
    const bytes = await download();
    state.textContent = 'Starting Reach…';
    progress.removeAttribute('value');
    await init({ module_or_path: bytes });
  } catch (error) {
    showError(`Reach could not load its WebAssembly module: ${error}`);
    return;
  }
  message.hidden = true;
  // start() shows its own errors in the status line (and, without a GPU, in the drawing
  // area); the rejection is kept for the console.
  window.reach = await start('scene', 'status').catch((error) => console.error(error));
}

main();
