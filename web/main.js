// Loads the wasm module and starts Reach. Everything else happens in Rust (src/web/); this file
// only reports what Rust cannot: a module that fails to load, or a browser without WebAssembly.
// The running page's handle (see src/web/shell.rs) is kept as window.reach, for the tests.
import init, { start } from '../pkg/reach.js';

const status = document.getElementById('status');

function showError(message) {
  status.textContent = message;
  status.classList.add('error');
}

async function main() {
  if (typeof WebAssembly !== 'object') {
    showError('Reach needs a browser with WebAssembly; try a current Chrome, Edge, Firefox or Safari.');
    return;
  }
  try {
    await init();
  } catch (error) {
    showError(`Reach could not load its WebAssembly module: ${error}`);
    return;
  }
  // start() shows its own errors in the status line; the rejection is kept for the console.
  window.reach = await start('scene', 'status').catch((error) => console.error(error));
  // The tests measure the page's longest tasks from here on (tests/e2e/freeze.test.mjs): the
  // link's scenario is planned from the first frame on.
  performance.mark('reach-started');
}

main();
