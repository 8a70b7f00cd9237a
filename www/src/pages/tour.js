// Entry of the tour (www/tour.html → www/dist/tour.js): start the wasm, then build each
// section's figure into its <figure data-figure="...">. A figure that cannot start says so in
// its place; the text around it stays. Nothing animates until the reader presses play.
//
// `window.CA` is a handle for the browser tests (tests/js/tour.test.mjs) and the console; the
// tour's own code never reads it.
import { el } from "../core/dom.js";
import { errText } from "../core/format.js";
import { message, showUncaught } from "../core/messages.js";
import { loadPlanners } from "../planners.js";
import { loadWasm } from "../core/wasm.js";
import { MAPS } from "../tour/maps.js";
import { Stepper } from "../tour/stepper.js";
import { GridFigure } from "../tour/figures/grid.js";
import { SearchSection } from "../tour/figures/search.js";
import { OpenSection } from "../tour/figures/open.js";
import { CosineSection } from "../tour/figures/cosine.js";
import { FilterSection } from "../tour/figures/filter.js";
import { FailSection } from "../tour/figures/fail.js";
import { CornerSection } from "../tour/figures/corner.js";
import { ExperimentSection } from "../tour/figures/experiment.js";
import { MilpSection } from "../tour/figures/milp.js";
import { cliCommand } from "../tour/maps.js";
import { command, workbenchLink } from "../tour/common.js";
import { markTourSeen } from "../workbench/tour-offer.js";

showUncaught();

/** @type {Record<string, new (root: HTMLElement) => object>} */
const FIGURES = {
  grid: GridFigure,
  search: SearchSection,
  open: OpenSection,
  cosine: CosineSection,
  filter: FilterSection,
  fail: FailSection,
  corner: CornerSection,
  experiment: ExperimentSection,
  milp: MilpSection,
};

/**
 * §9: each figure's map in the workbench (with the views its own link shows) and on the
 * command line.
 * @type {[string, string, string, Partial<import("../planners.js").PaneOptions>[], string[]?][]}
 */
const TRY = [
  ["2 Searching", "search", "astar", [{ algorithm: "bfs" }, { algorithm: "astar", tie: "fifo" }]],
  ["3 Ties", "ties", "astar --tie high-g", [{ algorithm: "astar", tie: "fifo" }, { algorithm: "astar", tie: "high-g" }]],
  // ω = 64, not the figure's first 1: the weight at which the path gets longer (the section's question).
  ["4 The cosine term, ω = 64 (a longer path than A*'s)", "cosine", "improved --filter off --omega 64", [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "off", omega: 64 }]],
  ["5 The 60° filter", "ties", "improved --filter strict", [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "strict" }]],
  ["6 When the filter fails", "fail", "improved --filter strict", [{ algorithm: "bfs" }, { algorithm: "improved", filter: "strict" }]],
  ["7 Corner to corner", "corner", "improved", [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "strict" }]],
  ["8 The exact model", "milp", "milp", [{ algorithm: "bfs" }, { algorithm: "astar", tie: "fifo" }], ["exact"]],
];

function fillTry() {
  const list = document.getElementById("try-list");
  if (!list) return;
  for (const [name, map, algo, panes, show] of TRY) {
    const spec = MAPS[map];
    const text = show ? "in the workbench (Exact pane)" : "in the workbench";
    list.append(el("li", {}, [el("b", { text: name + ": " }), workbenchLink(spec, panes, show ? { text, show } : { text }), command(cliCommand(spec, algo))]));
  }
}

function start() {
  // The workbench offers the tour on a first visit until the tour was opened once.
  markTourSeen();
  /** @type {Record<string, unknown>} */
  const handle = { MAPS, Stepper, figures: {} };
  window.CA = handle;
  try {
    handle.wasm = loadWasm();
    loadPlanners();
  } catch (e) {
    message("The planner could not start, so the figures cannot run: " + errText(e), "error", "wasm");
    document.body.classList.add("no-wasm");
    return;
  }
  const figures = /** @type {Record<string, object>} */ (handle.figures);
  for (const root of document.querySelectorAll("figure[data-figure]")) {
    const name = /** @type {HTMLElement} */ (root).dataset.figure || "";
    const Make = FIGURES[name];
    if (!Make) continue;
    try {
      figures[name] = new Make(/** @type {HTMLElement} */ (root));
    } catch (e) {
      root.prepend(el("p", { class: "fig-error", role: "alert", text: "This figure could not start: " + errText(e) }));
    }
  }
  fillTry();
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
