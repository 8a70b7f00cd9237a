// A background worker running this page's wasm, shared by the Exact (MILP) pane and the
// Experiment panel. It is started from a Blob made of wasm-bindgen's glue source (carried as
// text by pkg/cosine_astar_wasm.js, COSINE_ASTAR_GLUE_JS) followed by a message loop and the
// caller's handler function, and is handed the wasm bytes by postMessage: no URL to fetch, so
// it works on file:// as over HTTP. A caller whose worker cannot start (startWasmWorker throws,
// or onFail is called) does the work on the page's thread instead and says so.

/**
 * The worker's message loop (its source is sent as text, followed by the handler's): an init
 * with the wasm bytes (answered "ready", or "fatal" when the wasm does not start), then every
 * other message goes to `handle` with the glue's global `wasm_bindgen` as the API.
 * @param {(api: typeof wasm_bindgen, m: any, post: (msg: any) => void) => void} handle
 */
function workerMain(handle) {
  const scope = /** @type {any} */ (self);
  const post = (/** @type {any} */ msg) => scope.postMessage(msg);
  scope.onmessage = (/** @type {MessageEvent} */ e) => {
    const m = e.data;
    if (m.type === "init") {
      try {
        wasm_bindgen.initSync({ module: m.bytes });
        post({ type: "ready" });
      } catch (err) {
        post({ type: "fatal", message: String((err && /** @type {Error} */ (err).message) || err) });
      }
      return;
    }
    handle(wasm_bindgen, m, post);
  };
}

/**
 * Starts a worker whose messages (other than "init") are handled by `handle`. `handle` runs in
 * the worker from its source text, so it must name nothing outside itself (its callers also run
 * it, or an equivalent, on the page's thread as the fallback). Throws when this browser cannot
 * make the worker; `onFail(why)` is called when it fails later (the wasm does not start there,
 * or the worker throws).
 * @param {(api: typeof wasm_bindgen, m: any, post: (msg: any) => void) => void} handle
 * @param {(msg: any) => void} onMessage every message the handler posts
 * @param {(why: string) => void} onFail
 * @returns {Worker}
 */
export function startWasmWorker(handle, onMessage, onFail) {
  if (typeof Worker === "undefined" || typeof window.COSINE_ASTAR_GLUE_JS !== "string") throw new Error("no worker source");
  const src = window.COSINE_ASTAR_GLUE_JS + "\n;(" + workerMain.toString() + ")(" + handle.toString() + ");\n";
  const url = URL.createObjectURL(new Blob([src], { type: "text/javascript" }));
  let worker;
  try {
    worker = new Worker(url);
  } finally {
    URL.revokeObjectURL(url);
  }
  const bytes = window.cosineAstarWasmBytes();
  worker.postMessage({ type: "init", bytes }, [bytes.buffer]);
  worker.onmessage = (e) => {
    const m = e.data;
    if (m.type === "ready") return;
    if (m.type === "fatal") onFail(m.message);
    else onMessage(m);
  };
  worker.onerror = (e) => {
    e.preventDefault();
    onFail("the worker stopped: " + (e.message || "error"));
  };
  return worker;
}
