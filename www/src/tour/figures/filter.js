// §5 The 60° filter (Algorithm 1): the c_min cone over the map, the cells it drops, a slider
// for c_min; strict improved A* stepped like the other searches, with predict mode.
import { el } from "../../core/dom.js";
import { degrees, fmt } from "../../core/format.js";
import { colors } from "../../palette.js";
import { cone, ring, vector } from "../../view/overlay.js";
import { live, legend, question, workbenchLink } from "../common.js";
import { MAPS } from "../maps.js";
import { SearchFigure } from "../search-figure.js";
import { dragEndpoints } from "./cosine.js";

/** @param {number} n */
export const cells = (n) => `${n} cell${n === 1 ? "" : "s"}`;

export class FilterSection extends SearchFigure {
  /** @param {HTMLElement} root */
  constructor(root) {
    super(root, MAPS.ties, "Strict improved A* with the c_min cone drawn from E", { predict: true });
    this.minCos = 0.5;
    const c = this.slider("c_min", { min: -1, max: 0.95, step: 0.05, value: 0.5, name: "mincos" }, (v) => {
      this.minCos = Math.round(v * 100) / 100;
      this.run();
    });
    this.cOut = c.out;
    this.summary = el("p", { class: "filter-summary", "data-role": "summary" });
    this.side.prepend(legend([["filtered", "filtered (dropped)"], ["open", "OPEN"], ["closed", "CLOSED"], ["cone", "cone edge"]], { shade: "shaded: outside the cone, where neighbours are dropped" }), this.summary);
    dragEndpoints(this, this, () => this.run());
    const drag = /** @type {((cell: import("../maps.js").XY, ev: PointerEvent | KeyboardEvent) => void) | null} */ (this.onPick);
    this.onPick = (/** @type {import("../maps.js").XY} */ cell, /** @type {PointerEvent | KeyboardEvent} */ ev) => {
      if (this.predict && this.predict.on) this.predict.pick(cell);
      else if (drag) drag(cell, ev);
    };
    this.qNone = question(this.side, "s5-none", "Move the slider until the filter drops no cell on this map.");
    this.qFail = question(this.side, "s5-fail", "Find a c_min at which strict improved A* finds no path, though one exists.");
    this.link = workbenchLink(this.spec, [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "strict" }]);
    this.side.append(el("p", {}, [this.link]));
    this.run();
  }

  run() {
    const s = this.use({ algorithm: "improved", filter: "strict", minCos: this.minCos, omega: 1, tie: "fifo" });
    this.cOut.textContent = `${this.minCos.toFixed(2)} (${fmt(degrees(this.minCos), 0)}°)`;
    this.summary.textContent = `Keeps a neighbour only when cos θ ≥ ${this.minCos.toFixed(2)}, i.e. θ ≤ ${fmt(degrees(this.minCos), 0)}°. ` +
      `Over the whole search it drops ${s.final.filtered} cell${s.final.filtered === 1 ? "" : "s"} and ` +
      (s.found ? `finds a path of length ${fmt(s.length, 0)}.` : "finds no path.");
    this.link.update({ start: this.start, goal: this.goal, panes: [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "strict", minCos: this.minCos, tie: "fifo" }] });
    this.summary.dataset.filtered = String(s.final.filtered);
    this.summary.dataset.found = String(s.found);
    if (this.minCos === 0.5 && this.start.x === this.spec.start.x && this.goal.x === this.spec.goal.x) live("s5-filtered", cells(s.final.filtered));
    this.qNone.check(s.final.filtered === 0);
    this.qFail.check(!s.found);
  }

  layers() {
    cone(this.r, this.start, this.goal, this.minCos);
    vector(this.r, this.start, this.goal);
    // The dropped cells, ringed so a single one is seen.
    const s = this.stepper;
    if (!s) return;
    const st = s.search.states();
    for (let i = 0; i < st.length; i++) if (st[i] === 4) ring(this.r, s.xy(i), colors().filtered, 10);
  }
}
