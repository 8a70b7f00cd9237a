// Globals the classic scripts before the bundle define (see scripts/embed-wasm.mjs), and the
// debugging handle the workbench page sets for tests and the console.
declare function cosineAstarWasmBytes(): Uint8Array;
declare var COSINE_ASTAR_WASM_BASE64: string;
declare var COSINE_ASTAR_GLUE_JS: string | undefined;

interface Window {
  cosineAstarWasmBytes(): Uint8Array;
  COSINE_ASTAR_GLUE_JS?: string;
  /** Set by the page entry (www/src/pages/*.js): its app and modules, for tests and the console. */
  CA: Record<string, unknown>;
}
