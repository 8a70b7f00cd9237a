// A background worker running this page's wasm, shared by the Exact (MILP) pane and the
// Experiment panel. It is started from a Blob made of wasm-bindgen's glue source (carried as
// text by pkg/cosine_astar_wasm.js, COSINE_ASTAR_GLUE_JS) followed by a message loop and the
// caller's handler function, and is handed the wasm bytes by postMessage: no URL to fetch, so
// it works on file:// as over HTTP. A caller whose worker cannot start (startWasmWorker throws,
// or onFail is called) does the work on the page's thread instead and says so.


import { errText } from "./format.js";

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

/**
 * The worker of one page part: started on first use, stopped to cancel (a fresh one starts
 * next time), and given up for good once it fails, after which the part works on the page's
 * thread (`mode` "main thread") and `onFallback(why)` tells it so.
 */
export class WorkerSlot {
  /**
   * @param {(api: typeof wasm_bindgen, m: any, post: (msg: any) => void) => void} handle see startWasmWorker
   * @param {(msg: any) => void} onMessage every message the handler posts
   * @param {(why: string) => void} onFallback the worker cannot be used (any more)
   */
  constructor(handle, onMessage, onFallback) {
    this.handle = handle;
    this.onMessage = onMessage;
    this.onFallback = onFallback;
    /** @type {Worker | null} */
    this.worker = null;
    /** @type {"worker" | "main thread" | null} */
    this.mode = null;
  }

  /** Starts the worker if needed; false when the work must run on the page's thread. */
  ensure() {
    if (this.mode === "main thread") return false;
    if (this.worker) return true;
    try {
      this.worker = startWasmWorker(this.handle, this.onMessage, (why) => this.fail(why));
      this.mode = "worker";
      return true;
    } catch (e) {
      this.fail(errText(e));
      return false;
    }
  }

  /** @param {string} why */
  fail(why) {
    this.stop();
    this.mode = "main thread";
    this.onFallback(why);
  }

  /** Stops the worker (a job inside wasm cannot be interrupted); the next ensure() starts a fresh one. */
  stop() {
    if (this.worker) this.worker.terminate();
    this.worker = null;
    this.mode = null;
  }
}
