// §4 The cosine term (Eq. 6–7): θ between A→E and S→E for the cell under the pointer, cos θ
// as a heat map, H₁ = H − ω·cos θ; S and E can be dragged. The ω slider runs A* and improved
// A* (filter off, so only the term acts) to the end and compares them; the F values of A* are
// checked for their parity, the reason ω = 1 only breaks ties.
import { el } from "../../core/dom.js";
import { degrees, fmt } from "../../core/format.js";
import { wasm } from "../../core/wasm.js";
import { colors } from "../../palette.js";
import { endpoint, path as pathLine, vector } from "../../view/overlay.js";
import { legendItem, live, question, workbenchLink } from "../common.js";
import { Figure } from "../figure.js";
import { MAPS, makeGrid } from "../maps.js";

/** @typedef {import("../maps.js").XY} XY */

export const OMEGAS = [0, 0.5, 1, 2, 4, 8, 16, 32, 64];

/**
 * The bands of cos θ the figure paints, 30° wide so the 60° cone shows: blue, lighter as θ
 * grows, and a neutral grey beyond 90° (not the filtered pink: the filter is off here). The
 * figure has a legend of its own, since these blues are not OPEN's.
 */
export const COS_BANDS = [
  { min: Math.cos(Math.PI / 6), color: "rgba(0,114,178,0.62)", label: "θ ≤ 30°" },
  { min: 0.5, color: "rgba(0,114,178,0.36)", label: "30° to 60° (inside the cone)" },
  { min: 0, color: "rgba(0,114,178,0.12)", label: "60° to 90°" },
  { min: -Infinity, color: "rgba(128,128,128,0.32)", label: "beyond 90° (behind E)" },
];

/**
 * The colour of cos θ: that of its band in [`COS_BANDS`].
 * @param {number} c
 */
export function cosColor(c) {
  const band = COS_BANDS.find((b) => c >= b.min - 1e-9) || COS_BANDS[COS_BANDS.length - 1];
  return band.color;
}

/** The legend of [`COS_BANDS`]. */
function cosLegend() {
  return el("p", { class: "fig-legend", "data-role": "cos-legend" }, COS_BANDS.map((b) => legendItem(b.color, b.label)));
}

/**
 * Drag S and E on a figure: a press on S or E picks it up, moving drags it, and on the
 * keyboard S or E (or G) puts it on the cursor. `moved` is called with the new endpoints.
 * @param {Figure} fig
 * @param {{ start: XY, goal: XY, grid: wasm_bindgen.Grid }} state
 * @param {() => void} moved
 * @param {(cell: XY) => void} [other] a press elsewhere
 */
export function dragEndpoints(fig, state, moved, other) {
  /** @type {"start" | "goal" | null} */
  let held = null;
  const same = (/** @type {XY} */ a, /** @type {XY} */ b) => a.x === b.x && a.y === b.y;
  const place = (/** @type {"start" | "goal"} */ which, /** @type {XY} */ cell) => {
    const otherEnd = which === "start" ? state.goal : state.start;
    if (state.grid.isBlocked(cell.x, cell.y) || same(cell, otherEnd) || same(cell, state[which])) return;
    state[which] = { ...cell };
    moved();
  };
  fig.onPick = (cell, ev) => {
    if (ev instanceof KeyboardEvent && ev.key !== "Enter" && ev.key !== " ") return;
    held = same(cell, state.start) ? "start" : same(cell, state.goal) ? "goal" : null;
    if (!held && other) other(cell);
  };
  fig.onDrag = (cell) => {
    if (held) place(held, cell);
  };
  fig.canvas.addEventListener("pointerup", () => (held = null));
  fig.canvas.addEventListener("keydown", (ev) => {
    const k = ev.key.toLowerCase();
    if ((k === "s" || k === "e" || k === "g") && fig.cursor) {
      ev.preventDefault();
      place(k === "s" ? "start" : "goal", fig.cursor);
    }
  });
}

export class CosineSection extends Figure {
  /** @param {HTMLElement} root */
  constructor(root) {
    const spec = MAPS.cosine;
    super(root, { width: spec.width, height: spec.height, label: "cos θ over the map; drag S or E, point at a cell to see its angle" });
    this.spec = spec;
    this.grid = makeGrid(spec);
    this.start = { ...spec.start };
    this.goal = { ...spec.goal };
    this.omega = 1;
    /** @type {XY | null} */
    this.hover = { x: 6, y: 2 };
    this.showPath = true;
    const w = this.slider("ω", { min: 0, max: OMEGAS.length - 1, value: 2, name: "omega" }, (i) => {
      this.omega = OMEGAS[i];
      this.touched = true;
      this.compare();
    });
    this.omegaOut = w.out;
    this.detail = el("p", { class: "cos-detail", "aria-live": "polite" });
    this.result = el("table", { class: "omega-table" });
    this.parity = el("p", { class: "parity" });
    this.side.append(cosLegend(), this.detail, this.result, this.parity);
    this.onHover = (/** @type {import("../maps.js").XY | null} */ cell) => {
      if (cell) this.hover = cell;
      this.explain();
      this.redraw();
    };
    dragEndpoints(this, this, () => {
      this.touched = true;
      this.rebuild();
    });
    // A press explains the cell pressed, S and E included (a tap is a phone's only pointer).
    const drag = this.onPick;
    this.onPick = (/** @type {XY} */ cell, /** @type {PointerEvent | KeyboardEvent} */ ev) => {
      if (drag) drag(cell, ev);
      if (this.onHover) this.onHover(cell);
    };
    this.qLonger = question(this.side, "s4-longer", "Find a ω for which improved A* returns a longer path than A*.");
    this.qMore = question(this.side, "s4-more", "Find a ω for which improved A* expands more cells than A*.");
    /** Whether the reader changed something (questions are checked only then). */
    this.touched = false;
    this.link = workbenchLink(spec, [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "off", omega: 1 }]);
    this.side.append(el("p", {}, [this.link]));
    this.rebuild();
  }

  /** S or E moved: new searches. */
  rebuild() {
    this.compare();
  }

  /** Runs A* and improved A* (ω, no filter) to the end and compares them. */
  compare() {
    this.omegaOut.textContent = String(this.omega);
    if (this.probe) this.probe.free();
    // A search at event 0 answers cos θ, H and ω·cos θ for every cell.
    this.probe = new wasm.Search(this.grid, this.start.x, this.start.y, this.goal.x, this.goal.y, { algorithm: "improved", filter: "off", omega: this.omega });
    const { start, goal } = this;
    const runOne = (/** @type {wasm_bindgen.SearchOptions} */ o) => {
      const s = new wasm.Search(this.grid, start.x, start.y, goal.x, goal.y, o);
      const res = s.run();
      // Every F this search computed, for the parity check.
      const fs = new Set();
      if (o.algorithm === "astar") {
        for (let y = 0; y < this.mapH; y++) for (let x = 0; x < this.mapW; x++) {
          const f = s.inspect(x, y).f;
          if (f !== null) fs.add(f);
        }
      }
      s.free();
      return { found: res.found, length: res.length, expanded: res.counters.expanded, path: res.path, fs };
    };
    const a = runOne({ algorithm: "astar", tie: "fifo" });
    const b = runOne({ algorithm: "improved", filter: "off", omega: this.omega, tie: "fifo" });
    this.improvedPath = b.path;
    this.link.update({ start, goal, panes: [{ algorithm: "astar", tie: "fifo" }, { algorithm: "improved", filter: "off", omega: this.omega, tie: "fifo" }] });
    const row = (/** @type {string} */ name, /** @type {typeof a} */ r, /** @type {string} */ role) =>
      el("tr", { "data-run": role }, [el("th", { text: name }), el("td", { text: r.found ? `path ${fmt(r.length, 0)}` : "no path" }), el("td", { text: `${r.expanded} expanded` })]);
    this.result.replaceChildren(
      el("caption", { text: "Run to the end (FIFO ties)" }),
      row("A*", a, "astar"),
      row(`improved, ω = ${this.omega}`, b, "improved"),
    );
    const fs = [...a.fs];
    const even = fs.filter((f) => f % 2 === 0).length;
    const same = even === 0 || even === fs.length;
    this.parity.textContent = `A* computed ${fs.length} different F values here: ${fs.sort((p, q) => p - q).join(", ")} — ` +
      (same ? `all ${even ? "even" : "odd"}, so two different F differ by at least 2.` : "not all of one parity.");
    this.parity.dataset.sameParity = String(same);
    // The least cos θ of a free cell, E aside (its angle is undefined), from the probe.
    let minCos = 1;
    for (let y = 0; y < this.mapH; y++) for (let x = 0; x < this.mapW; x++) {
      if (x === goal.x && y === goal.y) continue;
      const i = this.probe.inspect(x, y);
      if (i.state !== "blocked") minCos = Math.min(minCos, i.cos);
    }
    const spread = this.omega * (1 - minCos);
    live("s4-min-cos", fmt(minCos, 4));
    live("s4-spread", fmt(spread, 4));
    live("s4-verdict", verdict(this.omega, spread, a, b));
    if (this.touched && a.found && b.found && b.length !== null && a.length !== null) {
      this.qLonger.check(b.length > a.length);
      this.qMore.check(b.expanded > a.expanded);
    }
    this.explain();
    this.redraw();
  }

  /** The numbers of the cell under the pointer (or the keyboard cursor). */
  explain() {
    const c = this.hover;
    if (!c || !this.probe) return;
    const i = this.probe.inspect(c.x, c.y);
    const isGoal = c.x === this.goal.x && c.y === this.goal.y;
    if (i.state === "blocked") {
      this.detail.textContent = `(${c.x}, ${c.y}) is a wall.`;
      return;
    }
    this.detail.textContent = isGoal
      ? "At E the angle is undefined: the goal is never filtered (cos θ taken as 1)."
      : `A = (${c.x}, ${c.y}): θ = ${fmt(degrees(i.cos), 1)}°, cos θ = ${i.cos.toFixed(3)}; H = ${fmt(i.h, 0)}, ` +
        `ω·cos θ = ${fmt(this.omega * i.cos, 3)}, H₁ = H − ω·cos θ = ${fmt(i.h - this.omega * i.cos, 3)}.`;
  }

  draw() {
    const probe = this.probe;
    if (!probe) return;
    const r = this.r;
    r.drawSearch(probe);
    this.fillCells((x, y) => {
      if (this.grid.isBlocked(x, y)) return null;
      return cosColor(probe.inspect(x, y).cos);
    });
    if (this.improvedPath && this.improvedPath.length > 1) {
      pathLine(r, this.improvedPath.map(([x, y]) => y * this.mapW + x), this.mapW);
    }
    vector(r, this.start, this.goal);
    const c = this.hover;
    if (c && !this.grid.isBlocked(c.x, c.y) && !(c.x === this.goal.x && c.y === this.goal.y)) {
      vector(r, c, this.goal);
      // The angle at E between E→A and E→S (the same θ as between A→E and S→E).
      const [gx, gy] = r.center(this.goal.x, this.goal.y);
      const [ax, ay] = r.center(c.x, c.y);
      const [sx, sy] = r.center(this.start.x, this.start.y);
      const a1 = Math.atan2(ay - gy, ax - gx), a2 = Math.atan2(sy - gy, sx - gx);
      let d = a2 - a1;
      while (d > Math.PI) d -= 2 * Math.PI;
      while (d < -Math.PI) d += 2 * Math.PI;
      const ctx = r.ctx;
      ctx.save();
      ctx.beginPath();
      const rad = Math.max(r.cell * 2.4, 26 * r.dpr);
      ctx.arc(gx, gy, rad, a1, a1 + d, d < 0);
      ctx.strokeStyle = "#222";
      ctx.lineWidth = 2.5 * r.dpr;
      ctx.stroke();
      // θ, written just outside the arc's middle.
      const mid = a1 + d / 2, lr = rad + 11 * r.dpr;
      ctx.font = `700 ${Math.round(14 * r.dpr)}px system-ui, sans-serif`;
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.lineWidth = 3 * r.dpr;
      ctx.strokeStyle = "rgba(255,255,255,0.9)";
      ctx.strokeText("θ", gx + lr * Math.cos(mid), gy + lr * Math.sin(mid));
      ctx.fillStyle = "#111";
      ctx.fillText("θ", gx + lr * Math.cos(mid), gy + lr * Math.sin(mid));
      ctx.restore();
      const ctx2 = r.ctx;
      ctx2.save();
      ctx2.strokeStyle = "#000";
      ctx2.lineWidth = 2 * r.dpr;
      ctx2.strokeRect(r.ox + c.x * r.cell, r.oy + c.y * r.cell, r.cell, r.cell);
      ctx2.restore();
    }
    endpoint(r, this.start, colors().start, "S");
    endpoint(r, this.goal, colors().goal, "E");
  }
}

/**
 * What the run at this ω shows, for the paragraph under the figure: a tie-break (the shift is
 * below 2 and the paths are equal) or ω outweighing real distance.
 * @param {number} omega
 * @param {number} spread ω·(1 − least cos θ)
 * @param {{ found: boolean, length: number | null, expanded: number }} a A*'s run
 * @param {{ found: boolean, length: number | null, expanded: number }} b improved A*'s run
 */
function verdict(omega, spread, a, b) {
  // As the slider writes it (0.5, not 0.50).
  const w = `ω = ${omega}`;
  const counts = `A* expands ${a.expanded} cells and improved A* with ${w} expands ${b.expanded}`;
  if (!a.found || !b.found || a.length === null || b.length === null) return `Here ${counts}.`;
  const steps = (/** @type {number} */ n) => `${fmt(n, 0)} step${n === 1 ? "" : "s"}`;
  if (b.length > a.length) {
    return `Here, with ${w}, the shift reaches ${fmt(spread, 4)}: cos θ outweighs real distance, and improved A* returns a path of ${steps(b.length)} against A*'s ${steps(a.length)} (${counts}).`;
  }
  const shortest = `both paths have ${steps(a.length)}`;
  return spread < 2
    ? `Here ${counts}; ${shortest}.`
    : `Here, with ${w}, the shift reaches ${fmt(spread, 4)}, so nothing promises a shortest path, but on this map ${shortest} (${counts}). A larger ω may return a longer one.`;
}
