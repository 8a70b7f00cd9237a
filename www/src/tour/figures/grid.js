// §1 The grid: free and blocked cells, S and E, the four neighbours of a cell. The reader
// draws walls (tap or drag; Enter on the keyboard) and the shortest path, found by BFS on
// every change, follows.
import { wasm } from "../../core/wasm.js";
import { colors } from "../../palette.js";
import { endpoint, path as pathLine, ring } from "../../view/overlay.js";
import { live, legend } from "../common.js";
import { Figure } from "../figure.js";
import { MAPS, makeGrid } from "../maps.js";

/** @typedef {import("../maps.js").XY} XY */

export class GridFigure extends Figure {
  /** @param {HTMLElement} root */
  constructor(root) {
    const spec = MAPS.grid;
    super(root, { width: spec.width, height: spec.height, label: "A small grid map: tap cells to draw or erase walls" });
    this.spec = spec;
    this.grid = makeGrid(spec);
    /** @type {XY} */
    this.focus = { x: 4, y: 2 };
    /** @type {boolean | null} what a drag paints: wall (true) or free (false) */
    this.paint = null;
    this.button("Reset map", () => {
      this.grid.free();
      this.grid = makeGrid(this.spec);
      this.plan();
    }, "reset");
    this.side.append(legend([["free", "free cell"], ["blocked", "wall"], ["start", "start S"], ["goal", "end E (the goal)"], ["path", "shortest path"]]));
    this.onPick = (/** @type {import("../maps.js").XY} */ cell) => {
      this.focus = cell;
      if (this.isEnd(cell)) {
        this.paint = null;
        this.redraw();
        return;
      }
      this.paint = !this.grid.isBlocked(cell.x, cell.y);
      this.grid.setBlocked(cell.x, cell.y, this.paint);
      this.plan();
    };
    this.onDrag = (/** @type {import("../maps.js").XY} */ cell) => {
      if (this.paint === null || this.isEnd(cell) || this.grid.isBlocked(cell.x, cell.y) === this.paint) return;
      this.focus = cell;
      this.grid.setBlocked(cell.x, cell.y, this.paint);
      this.plan();
    };
    this.plan();
  }

  /** @param {XY} c */
  isEnd(c) {
    const { start, goal } = this.spec;
    return (c.x === start.x && c.y === start.y) || (c.x === goal.x && c.y === goal.y);
  }

  /** BFS on the map as it is now. */
  plan() {
    const { start, goal } = this.spec;
    if (this.search) this.search.free();
    this.search = new wasm.Search(this.grid, start.x, start.y, goal.x, goal.y, { algorithm: "bfs" });
    const res = this.search.run();
    this.result = res;
    /** A fresh search, not stepped: its pixels are just free and blocked. */
    if (this.blank) this.blank.free();
    this.blank = new wasm.Search(this.grid, start.x, start.y, goal.x, goal.y, { algorithm: "bfs" });
    this.status.textContent = res.found
      ? `Shortest path from S to E: ${res.length} steps (found by BFS, section 2).`
      : "No path: the walls cut E off from S.";
    live("s1-length", res.found ? `${res.length} steps` : "gone: no path is left");
    // The caption's question, answered once E is cut off.
    live("s1-ask", res.found ? "Can you cut E off?" : "You cut E off: tap a wall to open a way again.");
    this.redraw();
  }

  draw() {
    if (!this.blank || !this.result) return;
    const r = this.r;
    r.drawSearch(this.blank);
    if (this.result.found) {
      const on = new Set(this.result.path.map(([x, y]) => y * this.mapW + x));
      this.fillCells((x, y) => (on.has(y * this.mapW + x) ? colors().path : null));
      pathLine(r, [...on], this.mapW);
    }
    // The four neighbours of the focused cell: where one step can go.
    const f = this.focus;
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const x = f.x + dx, y = f.y + dy;
      if (x < 0 || y < 0 || x >= this.mapW || y >= this.mapH) continue;
      const [cx, cy] = r.center(x, y);
      const ctx = r.ctx;
      ctx.beginPath();
      ctx.arc(cx, cy, r.cell * 0.16, 0, 2 * Math.PI);
      ctx.fillStyle = this.grid.isBlocked(x, y) ? "#bbbbbb" : colors().open;
      ctx.fill();
    }
    ring(r, f, "#444", 8);
    endpoint(r, this.spec.start, colors().start, "S");
    endpoint(r, this.spec.goal, colors().goal, "E");
  }
}
