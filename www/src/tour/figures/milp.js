// §8 The exact model (§III-B) on a tiny map: one arrow per 0/1 variable (a move between two
// neighbouring free cells), solved live by the same MILP code as the workbench's Exact pane;
// its length next to BFS's.
import { el } from "../../core/dom.js";
import { fmt } from "../../core/format.js";
import { wasm } from "../../core/wasm.js";
import { colors } from "../../palette.js";
import { endpoint } from "../../view/overlay.js";
import { live, workbenchLink } from "../common.js";
import { Figure } from "../figure.js";
import { MAPS, makeGrid } from "../maps.js";

/** @typedef {import("../maps.js").XY} XY */

export class MilpSection extends Figure {
  /** @param {HTMLElement} root */
  constructor(root) {
    const spec = MAPS.milp;
    super(root, { width: spec.width, height: spec.height, label: "An 8 by 6 map with one arrow per variable of the exact model" });
    this.spec = spec;
    this.grid = makeGrid(spec);
    this.milp = new wasm.Search(this.grid, spec.start.x, spec.start.y, spec.goal.x, spec.goal.y, { algorithm: "milp" });
    const bfs = new wasm.Search(this.grid, spec.start.x, spec.start.y, spec.goal.x, spec.goal.y, { algorithm: "bfs" });
    this.bfsLength = bfs.run().length;
    bfs.free();
    /** @type {[XY, XY][]} every move between neighbouring free cells: the model's variables */
    this.arcs = [];
    for (let y = 0; y < this.mapH; y++) for (let x = 0; x < this.mapW; x++) {
      if (this.grid.isBlocked(x, y)) continue;
      for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
        const nx = x + dx, ny = y + dy;
        if (nx >= 0 && ny >= 0 && nx < this.mapW && ny < this.mapH && !this.grid.isBlocked(nx, ny)) this.arcs.push([{ x, y }, { x: nx, y: ny }]);
      }
    }
    /** @type {Set<string>} moves set to 1 */
    this.chosen = new Set();
    this.solveButton = this.button("Solve", () => this.solve(), "solve");
    this.button("Clear", () => {
      this.chosen.clear();
      this.milp.reset();
      this.status.textContent = this.sizeText();
      // The answer goes with the solution it described.
      this.result.textContent = "";
      delete this.result.dataset.length;
      delete this.result.dataset.bfs;
      this.redraw();
    }, "clear");
    const info = this.milp.milp();
    live("s8-variables", info ? info.variables : null);
    live("s8-constraints", info ? info.constraints : null);
    live("s8-bfs-length", this.bfsLength);
    // The text quotes the exact length: a second model, solved at once (the figure's waits for Solve).
    const exact = new wasm.Search(this.grid, spec.start.x, spec.start.y, spec.goal.x, spec.goal.y, { algorithm: "milp" });
    const ex = exact.run();
    const exInfo = exact.milp();
    live("s8-length", ex.found ? ex.length : "none");
    live("s8-nodes", exInfo ? exInfo.nodes : null);
    exact.free();
    this.status.textContent = this.sizeText();
    this.result = el("p", { class: "milp-result", "data-role": "milp-result" });
    this.side.append(this.result, el("p", {}, [workbenchLink(spec, [{ algorithm: "bfs" }, { algorithm: "astar", tie: "fifo" }], { text: "Open this map in the workbench (Exact pane) →", show: ["exact"] })]));
  }

  sizeText() {
    const info = this.milp.milp();
    return info ? `${info.variables} variables (arrows; ${this.arcs.length} drawn) and ${info.constraints} constraints (one per free cell). Not solved yet.` : "";
  }

  solve() {
    const res = this.milp.run();
    const info = this.milp.milp();
    this.chosen.clear();
    for (let i = 1; i < res.path.length; i++) this.chosen.add(`${res.path[i - 1]}>${res.path[i]}`);
    if (info) {
      this.status.textContent = `Solved (${info.status}) in ${fmt(info.solveMs, 1)} ms: ${info.lpIterations} simplex steps, ${info.nodes} branch-and-bound nodes.`;
      this.result.textContent = res.found ? `The exact path has ${fmt(res.length, 0)} moves; BFS's has ${fmt(this.bfsLength, 0)}.` : "The model has no solution: no path.";
      this.result.dataset.length = String(res.length);
      this.result.dataset.bfs = String(this.bfsLength);
    }
    this.redraw();
  }

  draw() {
    const r = this.r, ctx = r.ctx;
    r.drawSearch(this.milp);
    ctx.save();
    for (const [a, b] of this.arcs) {
      const on = this.chosen.has(`${a.x},${a.y}>${b.x},${b.y}`);
      if (!on && this.chosen.size) ctx.globalAlpha = 0.35;
      else ctx.globalAlpha = 1;
      arrow(ctx, r, a, b, on ? "#5a3b00" : "#7d8590", on ? 3 : 1.2);
    }
    ctx.restore();
    endpoint(r, this.spec.start, colors().start, "S");
    endpoint(r, this.spec.goal, colors().goal, "E");
  }
}

/**
 * A short arrow from the centre of a towards b, offset to its side so a→b and b→a both show.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import("../../view/render.js").Renderer} r
 * @param {XY} a
 * @param {XY} b
 * @param {string} color
 * @param {number} width
 */
function arrow(ctx, r, a, b, color, width) {
  const [ax, ay] = r.center(a.x, a.y);
  const [bx, by] = r.center(b.x, b.y);
  const ux = bx - ax, uy = by - ay;
  const len = Math.hypot(ux, uy);
  const nx = -uy / len, ny = ux / len; // left of the direction
  const off = r.cell * 0.12;
  const x0 = ax + ux * 0.22 + nx * off, y0 = ay + uy * 0.22 + ny * off;
  const x1 = ax + ux * 0.78 + nx * off, y1 = ay + uy * 0.78 + ny * off;
  const head = Math.max(3 * r.dpr, r.cell * 0.12);
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = width * r.dpr;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  const dx = ux / len, dy = uy / len;
  ctx.beginPath();
  ctx.moveTo(x1 + dx * head * 0.3, y1 + dy * head * 0.3);
  ctx.lineTo(x1 - dx * head + nx * head * 0.6, y1 - dy * head + ny * head * 0.6);
  ctx.lineTo(x1 - dx * head - nx * head * 0.6, y1 - dy * head - ny * head * 0.6);
  ctx.closePath();
  ctx.fill();
}
