// Colours: the Okabe–Ito colour-blind-safe palette, with OPEN and CLOSED told apart by
// lightness as well as hue, so the map reads in grey-scale and on a washed-out projector.
import { el } from "./core/dom.js";

/** Cell-state bytes of the wasm states() view. */
export const STATE = { free: 0, blocked: 1, open: 2, closed: 3, filtered: 4, path: 5 };

/** CSS colours, one per role. */
export const COLORS = {
  free: "#ffffff",
  blocked: "#3a3a3a",
  open: "#0072B2", // Okabe–Ito blue: the frontier, dark
  closed: "#A9D4EF", // sky blue, lightened: the explored area
  filtered: "#CC79A7", // reddish purple: rejected by the cosine filter
  path: "#E69F00", // orange
  start: "#009E73", // bluish green
  goal: "#D55E00", // vermillion
  current: "#000000",
  exact: "#000000", // the MILP path: black dashes on a white halo
  cone: "#5b5b5b",
  grid: "rgba(0,0,0,0.08)",
};

/** @typedef {keyof typeof COLORS} ColorRole */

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
    sw.style.setProperty("--c", COLORS[key]);
    root.append(el("span", { class: "legend-item" }, [sw, label]));
  }
  const cone = el("span", { class: "swatch swatch-cone", "aria-hidden": "true" });
  root.append(el("span", { class: "legend-item" }, [cone, "shaded: outside the c_min cone, where improved A* filters neighbours"]));
}
