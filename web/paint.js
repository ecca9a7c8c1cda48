// The drawing worker: the page (src/web/painter.rs) sends it the wasm module it runs, the
// canvas (as an OffscreenCanvas) and the backends to try; Rust (src/web/paint_worker.rs) then
// connects to the GPU and draws every frame the page sends. Only a module that fails to load
// is reported from here.
import init, { paint } from '../pkg/reach.js';

self.onmessage = async (event) => {
  self.onmessage = null;
  try {
    await init({ module_or_path: event.data.module });
  } catch (error) {
    self.postMessage({ kind: 'failed', problem: `the drawing worker could not load Reach (${error})`, retry: null });
    return;
  }
  await paint(event.data);
};
