// The WebAssembly planner: instantiated synchronously from the base64 bytes that
// pkg/cosine_astar_wasm.js carries (works on file://, where fetch of .wasm and ES modules are
// not allowed). wasm-bindgen's no-modules glue (pkg/cosine_astar.js) declares the global
// `wasm_bindgen`; both are classic scripts loaded before the page's bundle.

/** @typedef {typeof wasm_bindgen} WasmApi */

/**
 * The loaded API (`wasm.Grid`, `wasm.Search`, ...); set by loadWasm().
 * @type {WasmApi}
 */
// eslint-disable-next-line import/no-mutable-exports
export let wasm;

/**
 * Instantiates the wasm once and returns its API; throws with the build command when the
 * build is missing.
 * @returns {WasmApi}
 */
export function loadWasm() {
  if (wasm) return wasm;
  // `let wasm_bindgen` at the glue's top level is a global binding but not a property of
  // window, so it is named directly.
  if (typeof wasm_bindgen === "undefined" || typeof self.cosineAstarWasmBytes !== "function") {
    throw new Error("the WebAssembly build is missing (www/pkg/cosine_astar.js and cosine_astar_wasm.js): run ./tasks.sh build");
  }
  wasm_bindgen.initSync({ module: self.cosineAstarWasmBytes() });
  wasm = wasm_bindgen;
  return wasm;
}
