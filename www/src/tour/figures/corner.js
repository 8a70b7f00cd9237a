// §7, first figure: S and G in opposite corners of a square map, as the paper's experiment
// appears to place them. The cone covers the whole map, the filter drops nothing (shown:
// counted by the planner), and the smallest cos θ on the map is cos 45°.
import { el } from "../../core/dom.js";
import { wasm } from "../../core/wasm.js";
import { cone, vector } from "../../view/overlay.js";
import { live, legend, workbenchLink } from "../common.js";
import { MAPS } from "../maps.js";
import { SearchFigure } from "../search-figure.js";

export class CornerSection extends SearchFigure {
  /** @param {HTMLElement} root */
  constructor(root) {
    super(root, MAPS.corner, "Strict improved A* from corner to corner of a 16 by 16 map");
    const s = this.use({ algorithm: "improved", filter: "strict", tie: "fifo" });
    // The smallest cos θ over the free cells, from the planner.
    const probe = new wasm.Search(this.grid, this.start.x, this.start.y, this.goal.x, this.goal.y, { algorithm: "improved" });
    let min = 1;
    for (let y = 0; y < this.mapH; y++) for (let x = 0; x < this.mapW; x++) if (!this.grid.isBlocked(x, y)) min = Math.min(min, probe.inspect(x, y).cos);
    probe.free();
    this.minCos = min;
    this.summary = el("p", { class: "corner-summary", "data-role": "summary", "data-filtered": String(s.final.filtered), "data-min-cos": String(min) });
    this.summary.textContent = `Filtered over the whole search: ${s.final.filtered} cells. Smallest cos θ of a free cell: ${min.toFixed(3)} (c_min is 0.5).`;
    live("s7-corner-filtered", s.final.filtered);
    live("s7-min-cos", min.toFixed(3));
    this.side.prepend(legend([["open", "OPEN"], ["closed", "CLOSED"], ["filtered", "filtered (none here)"], ["cone", "cone edge"]]), this.summary);
    this.side.append(el("p", {}, [workbenchLink(this.spec, [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "strict" }])]));
  }

  layers() {
    cone(this.r, this.start, this.goal, 0.5);
    vector(this.r, this.start, this.goal);
  }
}
