// The map both panes search: a wasm Grid plus start and goal, and where it came from (a
// random map can be shared as a link; a drawn or loaded one is kept in local storage).
// Every change is checked first, so a bad request leaves the current map untouched.
import { wasm } from "../core/wasm.js";

/** @typedef {import("../core/format.js").XY} XY */
/**
 * Where the map came from. A random map's `keep` holds the cells kept free when it was made
 * (part of its recipe: they shift the random cells), apart from start and goal, which may be
 * dragged later.
 * @typedef {{ kind: "random", width: number, height: number, rate: number, seed: number, keep: { start: XY, goal: XY } }
 *   | { kind: "edited" } | { kind: "file", name: string }} MapSource
 */
/** @typedef {"grid" | "walls" | "endpoints"} ChangeKind */
/** One wall set or taken off (what a "walls" change did). @typedef {{ x: number, y: number, blocked: boolean }} WallChange */

/** The largest side the page shows (the core allows more; the page would be too slow). */
export const MAX_PAGE_SIDE = 1024;
/** The smallest side of a map the page makes (start and goal need two cells). */
export const MIN_SIDE = 2;

/**
 * Default start and goal for a w×h map: not at opposite corners, so the filter matters.
 * @param {number} w
 * @param {number} h
 * @returns {{ start: XY, goal: XY }}
 */
export function defaultEndpoints(w, h) {
  /** @param {number} v */
  const clampX = (v) => Math.max(0, Math.min(w - 1, v));
  /** @param {number} v */
  const clampY = (v) => Math.max(0, Math.min(h - 1, v));
  const start = { x: clampX(Math.round(w * 0.2)), y: clampY(Math.round(h * 0.75)) };
  let goal = { x: clampX(Math.round(w * 0.8) - 1), y: clampY(Math.round(h * 0.3)) };
  if (goal.x === start.x && goal.y === start.y) goal = { x: w - 1, y: 0 };
  return { start, goal };
}

/**
 * @param {number} v
 * @param {string} what
 */
function checkSide(v, what) {
  if (!Number.isInteger(v) || v < MIN_SIDE || v > MAX_PAGE_SIDE) throw new Error(`${what} must be a whole number from ${MIN_SIDE} to ${MAX_PAGE_SIDE} (got ${v})`);
}

/** @param {XY} a @param {XY} b */
const same = (a, b) => a.x === b.x && a.y === b.y;

export class MapModel {
  constructor() {
    /** @type {wasm_bindgen.Grid | null} */
    this.grid = null;
    /** @type {XY} */
    this.start = { x: 0, y: 0 };
    /** @type {XY} */
    this.goal = { x: 1, y: 0 };
    /** @type {MapSource | null} */
    this.source = null;
    /** @type {((kind: ChangeKind, wall?: WallChange) => void)[]} */
    this.listeners = [];
  }

  get width() { return this.grid ? this.grid.width : 0; }
  get height() { return this.grid ? this.grid.height : 0; }

  /** The grid; throws before the first map is made. */
  get g() {
    if (!this.grid) throw new Error("there is no map yet");
    return this.grid;
  }

  /**
   * Calls fn(kind, wall) after every change (`wall`: the cell, for one wall set or taken off).
   * @param {(kind: ChangeKind, wall?: WallChange) => void} fn
   */
  onChange(fn) { this.listeners.push(fn); }

  /** @param {ChangeKind} kind @param {WallChange} [wall] */
  emit(kind, wall) {
    for (const fn of this.listeners) fn(kind, wall);
  }

  /**
   * Replaces the grid (the old one is freed).
   * @param {wasm_bindgen.Grid} grid
   * @param {XY} start
   * @param {XY} goal
   * @param {MapSource} source
   */
  replace(grid, start, goal, source) {
    if (this.grid) this.grid.free();
    this.grid = grid;
    this.start = start;
    this.goal = goal;
    this.source = source;
    this.emit("grid");
  }

  /**
   * A new random map; start and goal default unless given, and are kept free.
   * @param {number} width
   * @param {number} height
   * @param {number} rate
   * @param {number} seed
   * @param {{ start: XY, goal: XY }} [endpoints]
   */
  random(width, height, rate, seed, endpoints) {
    checkSide(width, "width");
    checkSide(height, "height");
    if (!Number.isFinite(rate) || rate < 0 || rate > 0.9) throw new Error(`obstacle rate must be between 0 and 0.9 (got ${rate})`);
    if (!Number.isInteger(seed) || seed < 0 || seed > Number.MAX_SAFE_INTEGER) throw new Error(`seed must be a whole number from 0 to ${Number.MAX_SAFE_INTEGER.toLocaleString("en-US")} (got ${seed})`);
    const ep = endpoints || defaultEndpoints(width, height);
    for (const [p, what] of /** @type {[XY, string][]} */ ([[ep.start, "start"], [ep.goal, "goal"]])) {
      if (p.x >= width || p.y >= height) throw new Error(`${what} (${p.x}, ${p.y}) is outside the ${width}×${height} map`);
    }
    if (same(ep.start, ep.goal)) throw new Error("start and goal must differ");
    const grid = wasm.Grid.random(width, height, rate, seed, ep.start.x, ep.start.y, ep.goal.x, ep.goal.y);
    const keep = { start: { ...ep.start }, goal: { ...ep.goal } };
    this.replace(grid, { ...ep.start }, { ...ep.goal }, { kind: "random", width, height, rate, seed, keep });
  }

  /** An empty map of the current size, same start and goal. */
  clearWalls() {
    const grid = wasm.Grid.empty(this.width, this.height);
    this.replace(grid, this.start, this.goal, { kind: "edited" });
  }

  /**
   * A map from the text of a Moving AI .map file. Throws (keeping the current map) when the
   * text is malformed. Start and goal stay if they are free cells of the new map; otherwise
   * they move to the free cells nearest to the defaults, and the returned note says so.
   * @param {string} text
   * @param {string} [name]
   * @returns {string} a note on moved endpoints, or ""
   */
  loadText(text, name) {
    const grid = wasm.Grid.fromMap(text); // throws "line N: ..." on a malformed file
    try {
      if (grid.width > MAX_PAGE_SIDE || grid.height > MAX_PAGE_SIDE)
        throw new Error(`the page shows maps up to ${MAX_PAGE_SIDE}×${MAX_PAGE_SIDE}; this one is ${grid.width}×${grid.height}`);
      if (grid.blockedCount() >= grid.width * grid.height - 1) throw new Error("the map has fewer than two free cells: there is nothing to search");
    } catch (e) {
      grid.free();
      throw e;
    }
    /** @type {string[]} */
    const notes = [];
    /**
     * @param {XY} p
     * @param {XY} fallback
     * @param {string} what
     * @param {XY | null} other
     */
    const place = (p, fallback, what, other) => {
      /** @param {XY} q */
      const ok = (q) => q.x < grid.width && q.y < grid.height && !grid.isBlocked(q.x, q.y) && !(other && same(q, other));
      if (ok(p)) return { ...p };
      const q = nearestFree(grid, fallback, other);
      notes.push(`${what} moved to (${q.x}, ${q.y})`);
      return q;
    };
    const def = defaultEndpoints(grid.width, grid.height);
    const start = place(this.start, def.start, "start", null);
    const goal = place(this.goal, def.goal, "goal", start);
    this.replace(grid, start, goal, { kind: "file", name: name || "map" });
    return notes.length ? notes.join(", ") + " (the old position is a wall or outside this map)" : "";
  }

  /** The map as Moving AI .map text. */
  toText() { return this.g.toMap(); }

  /**
   * Whether (x, y) is inside the map.
   * @param {number} x
   * @param {number} y
   */
  contains(x, y) { return x >= 0 && y >= 0 && x < this.width && y < this.height; }

  /** @param {number} x @param {number} y */
  isStart(x, y) { return this.start.x === x && this.start.y === y; }
  /** @param {number} x @param {number} y */
  isGoal(x, y) { return this.goal.x === x && this.goal.y === y; }

  /**
   * Sets or clears a wall; start and goal cells are left alone. Returns whether it changed.
   * @param {number} x
   * @param {number} y
   * @param {boolean} blocked
   */
  setWall(x, y, blocked) {
    if (!this.contains(x, y) || this.isStart(x, y) || this.isGoal(x, y)) return false;
    if (this.g.isBlocked(x, y) === blocked) return false;
    this.g.setBlocked(x, y, blocked);
    this.source = { kind: "edited" };
    this.emit("walls", { x, y, blocked });
    return true;
  }

  /**
   * Why `which` cannot be at (x, y), or null when it can.
   * @param {"start" | "goal"} which
   * @param {XY} p
   */
  endpointProblem(which, p) {
    if (!this.contains(p.x, p.y)) return `${which} (${p.x}, ${p.y}) is outside the ${this.width}×${this.height} map`;
    if (this.g.isBlocked(p.x, p.y)) return `${which} (${p.x}, ${p.y}) is on a wall`;
    return null;
  }

  /**
   * The sentence for a move of `which` refused for reason `why`: where it stays. One wording
   * for the field, the keyboard and a drag.
   * @param {"start" | "goal"} which
   * @param {string} why
   */
  stays(which, why) {
    const p = this[which];
    return `${why}; it stays at (${p.x}, ${p.y}).`;
  }

  /**
   * Moves start or goal; throws with a clear message when it cannot. Returns whether it moved.
   * @param {"start" | "goal"} which
   * @param {number} x
   * @param {number} y
   */
  moveEndpoint(which, x, y) {
    const p = { x, y };
    const problem = this.endpointProblem(which, p);
    if (problem) throw new Error(problem);
    if (same(which === "start" ? this.goal : this.start, p)) throw new Error("start and goal must be different cells");
    if (same(this[which], p)) return false;
    this[which] = p;
    this.emit("endpoints");
    return true;
  }

  /**
   * Puts start and goal as near the given cells as the map allows: a cell on a wall, outside
   * the map, or taken by the other endpoint is replaced by the nearest free cell. Returns one
   * note per endpoint that moved ("" when none did).
   * @param {XY | null | undefined} start
   * @param {XY | null | undefined} goal
   * @returns {string}
   */
  placeEndpoints(start, goal) {
    const g = this.g;
    /** @type {string[]} */
    const notes = [];
    /** @param {XY} p @param {"start" | "goal"} what @param {XY | null} other */
    const fix = (p, what, other) => {
      const inside = this.contains(p.x, p.y);
      if (inside && !g.isBlocked(p.x, p.y) && !(other && same(p, other))) return { x: p.x, y: p.y };
      const q = nearestFree(g, { x: Math.max(0, p.x), y: Math.max(0, p.y) }, other);
      const why = !inside ? `is outside the ${this.width}×${this.height} map` : other && same(p, other) ? "is the start's cell" : "is on a wall";
      notes.push(`${what} (${p.x}, ${p.y}) ${why}: moved to the nearest free cell (${q.x}, ${q.y})`);
      return q;
    };
    const s = fix(start || this.start, "start", null);
    const e = fix(goal || this.goal, "goal", s);
    this.setEndpoints(s, e);
    return notes.join("; ");
  }

  /**
   * Puts start and goal on the given cells together (either may be left out to keep it), so
   * no order of moves matters: swapping them, or moving the start onto the old goal, works.
   * Throws, changing nothing, when either cannot be there.
   * @param {XY | null | undefined} start
   * @param {XY | null | undefined} goal
   */
  setEndpoints(start, goal) {
    const s = start ? { x: start.x, y: start.y } : this.start;
    const g = goal ? { x: goal.x, y: goal.y } : this.goal;
    const problem = this.endpointProblem("start", s) || this.endpointProblem("goal", g);
    if (problem) throw new Error(problem);
    if (same(s, g)) throw new Error("start and goal must be different cells");
    if (same(s, this.start) && same(g, this.goal)) return false;
    this.start = s;
    this.goal = g;
    this.emit("endpoints");
    return true;
  }
}

/**
 * The free cell nearest to p (by rings), other than `avoid`.
 * @param {wasm_bindgen.Grid} grid
 * @param {XY} p
 * @param {XY | null} avoid
 * @returns {XY}
 */
function nearestFree(grid, p, avoid) {
  const w = grid.width, h = grid.height;
  const px = Math.min(p.x, w - 1), py = Math.min(p.y, h - 1);
  for (let r = 0; r < Math.max(w, h); r++) {
    for (let y = py - r; y <= py + r; y++) {
      for (let x = px - r; x <= px + r; x++) {
        if (Math.max(Math.abs(x - px), Math.abs(y - py)) !== r) continue;
        if (x < 0 || y < 0 || x >= w || y >= h || grid.isBlocked(x, y)) continue;
        if (avoid && avoid.x === x && avoid.y === y) continue;
        return { x, y };
      }
    }
  }
  throw new Error("the map has no free cell for start or goal");
}
