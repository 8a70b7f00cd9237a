// Colours: the cells' colours are the ones Rust paints with (src/wasm/paint.rs, read from the
// catalog): the Okabe–Ito colour-blind-safe palette, with OPEN and CLOSED told apart by
// lightness as well as hue, so the map reads in grey-scale and on a washed-out projector. The
// page adds the colours of what it draws over the cells.
import { catalog } from "./catalog.js";
import { el } from "./core/dom.js";

/**
 * CSS colours, one per role: the cell states, start and goal (from the catalog), and the
 * overlays.
 * @typedef {Record<wasm_bindgen.CellStateName | "start" | "goal" | "current" | "exact" | "cone" | "grid", string>} Colors
 */
/** @typedef {keyof Colors} ColorRole */

/** What the page draws over the cells. */
const OVERLAY_COLORS = {
  current: "#000000",
  exact: "#000000", // the MILP path: black dashes on a white halo
  cone: "#5b5b5b",
  grid: "rgba(0,0,0,0.08)",
};

/** @type {Colors | null} */
let table = null;

/** The colour of every role. @returns {Colors} */
export function colors() {
  if (table) return table;
  const p = catalog().palette;
  /** @type {Record<string, string>} */
  const states = {};
  for (const s of p.states) states[s.name] = s.color;
  table = /** @type {Colors} */ ({ ...states, start: p.start, goal: p.goal, ...OVERLAY_COLORS });
  return table;
}

/** What each colour means, for the legend and screen readers. @type {[ColorRole, string][]} */
export const LEGEND = [
  ["free", "free"],
  ["blocked", "wall"],
  ["open", "OPEN (frontier)"],
  ["closed", "CLOSED (expanded)"],
  ["filtered", "filtered by cos θ"],
  ["path", "path"],
  ["start", "start S"],
  ["goal", "goal E"],
  ["current", "current node"],
  ["exact", "exact path (MILP), dashed"],
];

/**
 * Fills the legend element.
 * @param {HTMLElement} root
 */
export function buildLegend(root) {
  root.replaceChildren();
  for (const [key, label] of LEGEND) {
    const sw = el("span", { class: "swatch swatch-" + key, "aria-hidden": "true" });
    sw.style.setProperty("--c", colors()[key]);
    root.append(el("span", { class: "legend-item" }, [sw, label]));
  }
  const cone = el("span", { class: "swatch swatch-cone", "aria-hidden": "true" });
  root.append(el("span", { class: "legend-item" }, [cone, "shaded: outside the c_min cone, where improved A* filters neighbours"]));
}
