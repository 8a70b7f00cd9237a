// The wasm catalog (src/wasm/catalog.rs): the planners, their options with ranges, defaults and
// help text, the tie-breaks and filter modes, the cells' palette and the core's limits, read
// once after the wasm has started. Pages build their menus, inputs and checks from it.
import { wasm } from "./core/wasm.js";

/** @type {wasm_bindgen.Catalog | null} */
let cached = null;

/** The catalog; the wasm must have been loaded (core/wasm.js loadWasm). */
export function catalog() {
  if (!cached) {
    if (!wasm) throw new Error("the catalog is read after the wasm has started");
    cached = wasm.catalog();
  }
  return cached;
}
