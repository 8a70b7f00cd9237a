// One planner on one map, stepped an expansion at a time. The search runs once when it is
// made, to learn the order in which it expands cells; the figure then moves to "after k
// expansions" (with the neighbours of the k-th handled) by stepping forward or seeking back.
// That order is what predict mode checks the reader's pick against: the planner's own.
import { wasm } from "../core/wasm.js";

/**
 * @typedef {import("./maps.js").XY} XY
 * @typedef {{ at: number, cell: number }} Expansion the event index just before an expansion, and its cell
 */

export class Stepper {
  /**
   * @param {wasm_bindgen.Grid} grid
   * @param {XY} start
   * @param {XY} goal
   * @param {wasm_bindgen.SearchOptions} options
   */
  constructor(grid, start, goal, options) {
    this.width = grid.width;
    this.height = grid.height;
    this.options = options;
    this.search = new wasm.Search(grid, start.x, start.y, goal.x, goal.y, options);
    /** @type {Expansion[]} */
    this.expansions = [];
    const s = this.search;
    // One event per call, read from the search's step-info view (no object per event).
    const { EventKind, StepInfo } = wasm;
    let info = s.stepInfo();
    for (let at = s.eventIndex, kind; (kind = s.stepOne()) !== EventKind.None; at++) {
      if (!info.length) info = s.stepInfo(); // wasm memory grew
      if (kind === EventKind.Expand) this.expansions.push({ at, cell: info[StepInfo.Cell] });
    }
    if (!info.length) info = s.stepInfo();
    this.total = s.eventIndex;
    this.found = info[StepInfo.Found] === 2;
    /** The counters at the end. */
    this.final = s.counters();
    this.length = this.final.pathLength;
    this.path = Array.from(s.path());
    s.reset();
    /** Expansions done now. */
    this.k = 0;
  }

  /** Number of expansions of the whole search. */
  get steps() {
    return this.expansions.length;
  }

  /** Whether the search has ended (every event done). */
  get finished() {
    return this.search.eventIndex >= this.total;
  }

  /**
   * Moves to the state after `k` expansions (clamped); `k = steps` is the end of the search.
   * @param {number} k
   */
  goTo(k) {
    k = Math.max(0, Math.min(this.steps, Math.round(k)));
    const target = k < this.steps ? this.expansions[k].at : this.total;
    const s = this.search;
    if (target > s.eventIndex) s.step(target - s.eventIndex);
    else if (target === 0) s.reset();
    else if (target < s.eventIndex) s.seek(target);
    this.k = k;
  }

  /** The cell the planner expands next (id), or null at the end. */
  next() {
    return this.k < this.steps ? this.expansions[this.k].cell : null;
  }

  /** The cell expanded last (id), or null before the first. */
  current() {
    return this.k > 0 ? this.expansions[this.k - 1].cell : null;
  }

  /** @param {number} id */
  xy(id) {
    return { x: id % this.width, y: Math.floor(id / this.width) };
  }

  /**
   * OPEN in the planner's own pop order (the wasm Search's `openList`: each entry's F, G, tie
   * key and rank among tied cells); entries[0] is the next expansion. Empty for a finished
   * search; null for planners without OPEN.
   * @param {number} [limit]
   * @returns {wasm_bindgen.OpenList | null}
   */
  openList(limit) {
    return this.search.openList(limit);
  }

  free() {
    this.search.free();
  }
}
