// Editing the map with mouse, pen or touch (pointer events): drag on free cells to draw
// walls, on walls to erase (or a fixed tool), drag S and G to move them. A fast drag is
// filled in with a line so it leaves no gaps. Hover reports the cell for the inspector.
(function () {
  "use strict";
  const CA = window.CA;

  CA.Editor = class Editor {
    /**
     * @param {CA.MapModel} model
     * @param {() => string} tool "auto" | "draw" | "erase"
     * @param {(cell|null, e?: PointerEvent) => void} onHover
     */
    constructor(model, tool, onHover) {
      this.model = model;
      this.tool = tool;
      this.onHover = onHover;
      this.drag = null; // {mode: "wall" | "start" | "goal", blocked, last, pointerId}
    }

    /** Starts listening on a pane's canvas. */
    attach(canvas, renderer) {
      canvas.addEventListener("pointerdown", (e) => this.down(e, canvas, renderer));
      canvas.addEventListener("pointermove", (e) => this.move(e, renderer));
      canvas.addEventListener("pointerup", (e) => this.up(e, renderer));
      canvas.addEventListener("pointercancel", () => { this.drag = null; });
      canvas.addEventListener("pointerleave", () => { if (!this.drag) this.onHover(null); });
    }

    down(e, canvas, r) {
      if (e.button !== 0 && e.pointerType === "mouse") return;
      const c = r.cellAt(e.clientX, e.clientY);
      if (!c) return;
      e.preventDefault();
      canvas.setPointerCapture(e.pointerId);
      const m = this.model;
      if (m.isStart(c.x, c.y)) this.drag = { mode: "start", last: c, pointerId: e.pointerId };
      else if (m.isGoal(c.x, c.y)) this.drag = { mode: "goal", last: c, pointerId: e.pointerId };
      else {
        const tool = this.tool();
        const blocked = tool === "draw" ? true : tool === "erase" ? false : !m.grid.isBlocked(c.x, c.y);
        this.drag = { mode: "wall", blocked, last: c, pointerId: e.pointerId };
        m.setWall(c.x, c.y, blocked);
      }
      canvas.classList.toggle("dragging-endpoint", this.drag.mode !== "wall");
    }

    move(e, r) {
      const c = r.cellAt(e.clientX, e.clientY);
      if (!this.drag) {
        this.onHover(c, e);
        return;
      }
      if (!c || e.pointerId !== this.drag.pointerId) return;
      const d = this.drag, m = this.model;
      if (c.x === d.last.x && c.y === d.last.y) return;
      if (d.mode === "wall") {
        for (const p of line(d.last, c)) m.setWall(p.x, p.y, d.blocked);
      } else if (!m.grid.isBlocked(c.x, c.y) && !(d.mode === "start" ? m.isGoal(c.x, c.y) : m.isStart(c.x, c.y))) {
        // Endpoints follow the pointer over free cells and wait at the last free one.
        m.moveEndpoint(d.mode, c.x, c.y);
      }
      d.last = c;
      this.onHover(c, e);
    }

    up(e, r) {
      const d = this.drag;
      this.drag = null;
      e.target.classList.remove("dragging-endpoint");
      if (!d || d.mode === "wall") return;
      const c = r.cellAt(e.clientX, e.clientY);
      if (c && this.model.grid.isBlocked(c.x, c.y)) {
        const p = this.model[d.mode];
        CA.message(`The ${d.mode} cannot be on a wall; it stays at (${p.x}, ${p.y}).`, "warning", "endpoint");
      }
    }
  };

  /** Cells on the line from a to b (Bresenham), b included, a excluded. */
  function line(a, b) {
    const out = [];
    let x = a.x, y = a.y;
    const dx = Math.abs(b.x - x), dy = -Math.abs(b.y - y);
    const sx = x < b.x ? 1 : -1, sy = y < b.y ? 1 : -1;
    let err = dx + dy;
    while (x !== b.x || y !== b.y) {
      const e2 = 2 * err;
      if (e2 >= dy) { err += dy; x += sx; }
      if (e2 <= dx) { err += dx; y += sy; }
      out.push({ x, y });
    }
    return out;
  }
  CA.lineCells = line;
})();
