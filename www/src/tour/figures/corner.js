// §7, first figure: S and E in opposite corners of a square map, an assumption (the paper
// does not say where they are). The cone covers the whole map, the filter drops nothing (shown:
// counted by the planner), and the smallest cos θ on the map is cos 45°.
import { el } from "../../core/dom.js";
import { wasm } from "../../core/wasm.js";
import { cone, vector } from "../../view/overlay.js";
import { live, legend, question, workbenchLink } from "../common.js";
import { MAPS } from "../maps.js";
import { SearchFigure } from "../search-figure.js";
import { dragEndpoints } from "./cosine.js";

export class CornerSection extends SearchFigure {
  /** @param {HTMLElement} root */
  constructor(root) {
    super(root, MAPS.corner, "Strict improved A* from corner to corner of a 16 by 16 map");
    this.summary = el("p", { class: "corner-summary", "data-role": "summary" });
    this.side.prepend(legend([["open", "OPEN"], ["closed", "CLOSED"], ["filtered", "filtered (dropped)"], ["cone", "cone edge"]], { shade: "shaded: outside the cone" }), this.summary);
    this.qMove = question(this.side, "s7-move", "Drag S or E away from its corner until the filter drops a cell.");
    this.link = workbenchLink(this.spec, [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "strict" }]);
    this.side.append(el("p", {}, [this.link]));
    dragEndpoints(this, this, () => this.run());
    this.run();
  }

  /** Strict improved A* from S to E, and the smallest cos θ of a free cell (from the planner). */
  run() {
    const s = this.use({ algorithm: "improved", filter: "strict", tie: "fifo" });
    this.link.update({ start: this.start, goal: this.goal });
    const probe = new wasm.Search(this.grid, this.start.x, this.start.y, this.goal.x, this.goal.y, { algorithm: "improved" });
    let min = 1;
    for (let y = 0; y < this.mapH; y++) for (let x = 0; x < this.mapW; x++) if (!this.grid.isBlocked(x, y)) min = Math.min(min, probe.inspect(x, y).cos);
    probe.free();
    const corners = this.start.x === this.spec.start.x && this.start.y === this.spec.start.y && this.goal.x === this.spec.goal.x && this.goal.y === this.spec.goal.y;
    this.summary.dataset.filtered = String(s.final.filtered);
    this.summary.dataset.minCos = String(min);
    this.summary.textContent = `${corners ? "Corner to corner" : "S and E moved"}: the search filters ${s.final.filtered} cell${s.final.filtered === 1 ? "" : "s"}; the smallest cos θ of a free cell is ${min.toFixed(3)} (c_min is 0.5)` +
      (s.found ? "." : ", and it finds no path.");
    if (corners) {
      live("s7-corner-filtered", s.final.filtered);
      live("s7-min-cos", min.toFixed(3));
    } else this.qMove.check(s.final.filtered > 0);
  }

  layers() {
    cone(this.r, this.start, this.goal, 0.5);
    vector(this.r, this.start, this.goal);
  }
}
