// The map both panes search: a wasm Grid plus start and goal, and where it came from (a
// random map can be shared as a link; a drawn or loaded one is kept in local storage).
// Every change is checked first, so a bad request leaves the current map untouched.
(function () {
  "use strict";
  const CA = window.CA;

  const MAX_PAGE_SIDE = 1024;

  /** Default start and goal for a w×h map: not at opposite corners, so the filter matters. */
  CA.defaultEndpoints = function (w, h) {
    const clampX = (v) => Math.max(0, Math.min(w - 1, v));
    const clampY = (v) => Math.max(0, Math.min(h - 1, v));
    const start = { x: clampX(Math.round(w * 0.2)), y: clampY(Math.round(h * 0.75)) };
    let goal = { x: clampX(Math.round(w * 0.8) - 1), y: clampY(Math.round(h * 0.3)) };
    if (goal.x === start.x && goal.y === start.y) goal = { x: w - 1, y: 0 };
    return { start, goal };
  };

  function checkSide(v, what) {
    if (!Number.isInteger(v) || v < 2 || v > MAX_PAGE_SIDE)
      throw new Error(`${what} must be a whole number from 2 to ${MAX_PAGE_SIDE} (got ${v})`);
  }

  CA.MapModel = class MapModel {
    constructor() {
      this.grid = null;
      this.start = { x: 0, y: 0 };
      this.goal = { x: 1, y: 0 };
      /** {kind: "random", width, height, rate, seed, keep: {start, goal}} | {kind: "edited"} | {kind: "file", name} */
      this.source = null;
      this.listeners = [];
      /** Bumped on every change; panes compare it to know when to rebuild. */
      this.version = 0;
    }

    get width() { return this.grid ? this.grid.width : 0; }
    get height() { return this.grid ? this.grid.height : 0; }

    /** Calls fn(kind) after every change; kind: "grid" | "walls" | "endpoints". */
    onChange(fn) { this.listeners.push(fn); }
    emit(kind) {
      this.version++;
      for (const fn of this.listeners) fn(kind);
    }

    /** Replaces the grid (the old one is freed). */
    replace(grid, start, goal, source) {
      if (this.grid) this.grid.free();
      this.grid = grid;
      this.start = start;
      this.goal = goal;
      this.source = source;
      this.emit("grid");
    }

    /** A new random map; start and goal default unless given, and are kept free. */
    random(width, height, rate, seed, endpoints) {
      checkSide(width, "width");
      checkSide(height, "height");
      if (!Number.isFinite(rate) || rate < 0 || rate > 0.9) throw new Error(`obstacle rate must be between 0 and 0.9 (got ${rate})`);
      if (!Number.isInteger(seed) || seed < 0 || seed > Number.MAX_SAFE_INTEGER) throw new Error(`seed must be a whole number ≥ 0 (got ${seed})`);
      const ep = endpoints || CA.defaultEndpoints(width, height);
      for (const [p, what] of [[ep.start, "start"], [ep.goal, "goal"]]) {
        if (p.x >= width || p.y >= height) throw new Error(`${what} (${p.x}, ${p.y}) is outside the ${width}×${height} map`);
      }
      if (ep.start.x === ep.goal.x && ep.start.y === ep.goal.y) throw new Error("start and goal must differ");
      const grid = CA.wasm.Grid.random(width, height, rate, seed, ep.start.x, ep.start.y, ep.goal.x, ep.goal.y);
      // The cells kept free are part of the recipe (they shift the random cells), so they are
      // remembered apart from start and goal, which may be dragged later.
      const keep = { start: { ...ep.start }, goal: { ...ep.goal } };
      this.replace(grid, { ...ep.start }, { ...ep.goal }, { kind: "random", width, height, rate, seed, keep });
    }

    /** An empty map of the current size, same start and goal. */
    clearWalls() {
      const grid = CA.wasm.Grid.empty(this.width, this.height);
      this.replace(grid, this.start, this.goal, { kind: "edited" });
    }

    /**
     * A map from the text of a Moving AI .map file. Throws (keeping the current map) when the
     * text is malformed. Start and goal stay if they are free cells of the new map; otherwise
     * they move to the free cells nearest to the defaults, and the returned note says so.
     */
    loadText(text, name) {
      const grid = CA.wasm.Grid.fromMap(text); // throws "line N: ..." on a malformed file
      try {
        if (grid.width > MAX_PAGE_SIDE || grid.height > MAX_PAGE_SIDE)
          throw new Error(`the page shows maps up to ${MAX_PAGE_SIDE}×${MAX_PAGE_SIDE}; this one is ${grid.width}×${grid.height}`);
        if (grid.blockedCount() >= grid.width * grid.height - 1)
          throw new Error("the map has fewer than two free cells: there is nothing to search");
      } catch (e) {
        grid.free();
        throw e;
      }
      const notes = [];
      const place = (p, fallback, what, other) => {
        const ok = (q) => q.x < grid.width && q.y < grid.height && !grid.isBlocked(q.x, q.y) && !(other && q.x === other.x && q.y === other.y);
        if (ok(p)) return { ...p };
        const q = nearestFree(grid, fallback, other);
        notes.push(`${what} moved to (${q.x}, ${q.y})`);
        return q;
      };
      const def = CA.defaultEndpoints(grid.width, grid.height);
      const start = place(this.start, def.start, "start", null);
      const goal = place(this.goal, def.goal, "goal", start);
      this.replace(grid, start, goal, { kind: "file", name: name || "map" });
      return notes.length ? notes.join(", ") + " (the old position is a wall or outside this map)" : "";
    }

    /** The map as Moving AI .map text. */
    toText() { return this.grid.toMap(); }

    /** Whether (x, y) is inside the map. */
    contains(x, y) { return x >= 0 && y >= 0 && x < this.width && y < this.height; }

    isStart(x, y) { return this.start.x === x && this.start.y === y; }
    isGoal(x, y) { return this.goal.x === x && this.goal.y === y; }

    /** Sets or clears a wall; start and goal cells are left alone. Returns whether it changed. */
    setWall(x, y, blocked) {
      if (!this.contains(x, y) || this.isStart(x, y) || this.isGoal(x, y)) return false;
      if (this.grid.isBlocked(x, y) === blocked) return false;
      this.grid.setBlocked(x, y, blocked);
      this.source = { kind: "edited" };
      this.emit("walls");
      return true;
    }

    /** Moves start or goal ("start" | "goal"); throws with a clear message when it cannot. */
    moveEndpoint(which, x, y) {
      const label = which === "start" ? "start" : "goal";
      if (!this.contains(x, y)) throw new Error(`${label} (${x}, ${y}) is outside the ${this.width}×${this.height} map`);
      if (this.grid.isBlocked(x, y)) throw new Error(`${label} (${x}, ${y}) is on a wall`);
      const other = which === "start" ? this.goal : this.start;
      if (other.x === x && other.y === y) throw new Error("start and goal must be different cells");
      const p = this[which];
      if (p.x === x && p.y === y) return false;
      this[which] = { x, y };
      // A random map stays reproducible: its endpoints are part of the link.
      this.emit("endpoints");
      return true;
    }
  };

  /** The free cell nearest to p (by rings), other than `avoid`. */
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

  CA.MAX_PAGE_SIDE = MAX_PAGE_SIDE;
})();
