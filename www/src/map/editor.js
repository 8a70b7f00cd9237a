// Editing the map with mouse, pen or touch (pointer events): drag on free cells to draw
// walls, on walls to erase (or a fixed tool), drag S and E to move them. A fast drag is
// filled in with a line so it leaves no gaps. Hover reports the cell for the inspector.
// With the keyboard, on a focused map: arrows move a cursor cell (Shift: 5 cells), Enter
// toggles a wall there, S and E (or G) move the start or the goal to it.
// A finger edits only while the map is being edited (the Map & walls panel shown): otherwise
// a tap inspects the cell, and a swipe scrolls the page (css: body:not(.show-map) canvas.map).
import { errText } from "../core/format.js";
import { clearMessage, message } from "../core/messages.js";

/** @typedef {import("../core/format.js").XY} XY */
/** @typedef {import("./model.js").MapModel} MapModel */
/** @typedef {import("../view/render.js").Renderer} Renderer */
/** @typedef {"auto" | "draw" | "erase"} Tool */
/**
 * @typedef {{ mode: "wall", blocked: boolean, last: XY, pointerId: number, pending?: boolean, inspect?: boolean, timer?: ReturnType<typeof setTimeout> }
 *   | { mode: "start" | "goal", last: XY, pointerId: number }} Drag
 */

/** How long a finger held still on a cell (Toggle tool) inspects it instead of toggling it, ms. */
export const LONG_PRESS_MS = 450;

/**
 * What a finger does on a map, said where the page shows its hints.
 * @param {boolean} edits whether touch edits the map (the Map & walls panel is shown)
 */
export function touchHint(edits) {
  return edits
    ? "Tap a cell to toggle a wall (Map & walls is shown), touch and hold it to inspect it; hide Map & walls and a tap inspects."
    : "Tap a cell to inspect it; to draw walls, show Map & walls.";
}

/** @type {Record<string, [number, number]>} */
const MOVES = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

export class Editor {
  /**
   * @param {MapModel} model
   * @param {() => string} tool "auto" | "draw" | "erase"
   * @param {(cell: XY | null, e?: PointerEvent) => void} onHover
   * @param {() => boolean} touchEdits whether a finger edits the map (else it only inspects)
   */
  constructor(model, tool, onHover, touchEdits) {
    this.model = model;
    this.tool = tool;
    this.onHover = onHover;
    this.touchEdits = touchEdits;
    /** @type {Drag | null} */
    this.drag = null;
    /** @type {XY | null} the keyboard cursor */
    this.cursor = null;
  }

  /**
   * Starts listening on a pane's canvas.
   * @param {HTMLCanvasElement} canvas
   * @param {Renderer} renderer
   */
  attach(canvas, renderer) {
    canvas.addEventListener("pointerdown", (e) => this.down(e, canvas, renderer));
    canvas.addEventListener("pointermove", (e) => this.move(e, renderer));
    canvas.addEventListener("pointerup", (e) => this.up(e, renderer));
    canvas.addEventListener("pointercancel", (e) => {
      if (this.drag && e.pointerId !== this.drag.pointerId) return;
      // The page took the finger (a swipe scrolls): the cell it crossed is not being inspected.
      const d = this.drag;
      const inspecting = !!d && d.mode === "wall" && !!d.inspect;
      this.endDrag();
      if (inspecting) this.onHover(null);
    });
    // A finger held on the map inspects the cell: no context menu on top (a mouse's right
    // button starts no drag, so its menu stays).
    canvas.addEventListener("contextmenu", (e) => {
      if (this.drag) e.preventDefault();
    });
    // A finger lifted leaves the canvas at once: what it tapped stays inspected.
    canvas.addEventListener("pointerleave", (e) => { if (!this.drag && e.pointerType !== "touch") this.onHover(null); });
    canvas.addEventListener("keydown", (e) => this.key(e));
    canvas.addEventListener("blur", () => { if (!this.drag) this.onHover(null); });
  }

  /**
   * Keyboard editing; keys it does not use (Space, Home, End) keep their playback meaning.
   * @param {KeyboardEvent} e
   */
  key(e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const m = this.model;
    const at = this.cursor && m.contains(this.cursor.x, this.cursor.y) ? this.cursor : { x: m.start.x, y: m.start.y };
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (MOVES[key]) {
      const [dx, dy] = MOVES[key], n = e.shiftKey ? 5 : 1;
      /** @param {number} v @param {number} hi */
      const clamp = (v, hi) => Math.max(0, Math.min(hi, v));
      this.cursor = { x: clamp(at.x + dx * n, m.width - 1), y: clamp(at.y + dy * n, m.height - 1) };
    } else if (key === "Enter") {
      this.cursor = at;
      if (m.isStart(at.x, at.y) || m.isGoal(at.x, at.y)) {
        message("Start and goal cells cannot become walls; press S or E on another cell to move them.", "warning", "endpoint");
      } else m.setWall(at.x, at.y, !m.g.isBlocked(at.x, at.y));
    } else if (key === "s" || key === "e" || key === "g") {
      this.cursor = at;
      const which = key === "s" ? "start" : "goal";
      try {
        m.moveEndpoint(which, at.x, at.y);
        clearMessage("endpoint");
      } catch (err) {
        message(m.stays(which, errText(err)), "error", "endpoint");
      }
    } else return;
    e.preventDefault();
    e.stopPropagation();
    this.onHover(this.cursor);
  }

  /** Ends the drag (lifted, cancelled, or a new one), and its hold timer. */
  endDrag() {
    const d = this.drag;
    if (d && d.mode === "wall") clearTimeout(d.timer);
    this.drag = null;
  }

  /**
   * @param {PointerEvent} e
   * @param {HTMLCanvasElement} canvas
   * @param {Renderer} r
   */
  down(e, canvas, r) {
    if (e.button !== 0 && e.pointerType === "mouse") return;
    // One pointer at a time: a second finger neither ends the first one's tap or drag nor starts its own.
    if (this.drag && e.pointerId !== this.drag.pointerId) return;
    const c = r.cellAt(e.clientX, e.clientY);
    if (!c) return;
    e.preventDefault();
    canvas.setPointerCapture(e.pointerId);
    const m = this.model;
    this.endDrag();
    if (e.pointerType === "touch" && !this.touchEdits()) {
      // Looking, not editing: the finger inspects the cell and the cells it moves over.
      this.drag = { mode: "wall", blocked: false, last: c, pointerId: e.pointerId, inspect: true };
      this.onHover(c, e);
    } else if (m.isStart(c.x, c.y) || m.isGoal(c.x, c.y)) {
      this.drag = { mode: m.isStart(c.x, c.y) ? "start" : "goal", last: c, pointerId: e.pointerId };
      // A finger has no hover: touching S or E inspects it too (a drag moves it).
      if (e.pointerType === "touch") this.onHover(c, e);
    } else {
      const tool = this.tool();
      const blocked = tool === "draw" ? true : tool === "erase" ? false : !m.g.isBlocked(c.x, c.y);
      // Touch with the Toggle tool, as in the tour: a tap toggles the cell, a drag draws
      // (from its first cell), and a finger held still on it inspects it (a finger has no hover).
      const pending = e.pointerType === "touch" && tool === "auto";
      /** @type {Drag} */
      const d = { mode: "wall", blocked, last: c, pointerId: e.pointerId, pending };
      this.drag = d;
      if (pending) {
        // Where the finger is, for the hover card (the event's currentTarget is gone by then).
        const at = /** @type {PointerEvent} */ (/** @type {unknown} */ ({ currentTarget: canvas, clientX: e.clientX, clientY: e.clientY }));
        d.timer = setTimeout(() => {
          if (this.drag !== d || !d.pending) return;
          d.pending = false;
          d.inspect = true;
          this.onHover(d.last, at);
        }, LONG_PRESS_MS);
      } else m.setWall(c.x, c.y, blocked);
    }
    canvas.classList.toggle("dragging-endpoint", this.drag.mode !== "wall");
  }

  /**
   * @param {PointerEvent} e
   * @param {Renderer} r
   */
  move(e, r) {
    const c = r.cellAt(e.clientX, e.clientY);
    if (!this.drag) {
      this.onHover(c, e);
      return;
    }
    if (!c || e.pointerId !== this.drag.pointerId) return;
    const d = this.drag, m = this.model;
    if (c.x === d.last.x && c.y === d.last.y) return;
    if (d.mode === "wall" && d.inspect) {
      // Held, then moved: the finger inspects the cells it passes, it draws nothing.
    } else if (d.mode === "wall") {
      if (d.pending) {
        d.pending = false;
        clearTimeout(d.timer);
        m.setWall(d.last.x, d.last.y, d.blocked);
      }
      for (const p of lineCells(d.last, c)) m.setWall(p.x, p.y, d.blocked);
    } else if (!m.g.isBlocked(c.x, c.y) && !(d.mode === "start" ? m.isGoal(c.x, c.y) : m.isStart(c.x, c.y))) {
      // Endpoints follow the pointer over free cells and wait at the last free one.
      m.moveEndpoint(d.mode, c.x, c.y);
    }
    d.last = c;
    this.onHover(c, e);
  }

  /**
   * @param {PointerEvent} e
   * @param {Renderer} r
   */
  up(e, r) {
    const d = this.drag;
    // Another finger's lift leaves this pointer's tap or drag alone.
    if (d && e.pointerId !== d.pointerId) return;
    this.endDrag();
    if (e.target instanceof Element) e.target.classList.remove("dragging-endpoint");
    // A tap (lifted before the hold inspects, without moving to another cell) toggles it.
    if (d && d.mode === "wall" && d.pending && e.pointerId === d.pointerId) this.model.setWall(d.last.x, d.last.y, d.blocked);
    if (!d || d.mode === "wall") return;
    const c = r.cellAt(e.clientX, e.clientY);
    const problem = c && this.model.endpointProblem(d.mode, c);
    if (problem) message(this.model.stays(d.mode, problem), "error", "endpoint");
  }
}

/**
 * Cells on the line from a to b (Bresenham), b included, a excluded.
 * @param {XY} a
 * @param {XY} b
 * @returns {XY[]}
 */
export function lineCells(a, b) {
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
