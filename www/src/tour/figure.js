// What every figure of the tour shares: a canvas drawn by the workbench's Renderer and
// overlays, sized to the column (full width on a phone), cells picked by tap, click or the
// keyboard (arrows move a cursor, Enter or Space picks), and a row of controls. Each section's
// figure (figures/*.js) adds its own layers and controls; this file knows no planner.
import { el } from "../core/dom.js";
import { colors } from "../palette.js";
import { Renderer } from "../view/render.js";
import { ring } from "../view/overlay.js";

/** @typedef {import("./maps.js").XY} XY */

/** Largest cell size in CSS pixels: a small map does not grow into a poster. */
const MAX_CELL = 34;

export class Figure {
  /**
   * @param {HTMLElement} root the <figure> of the section (its caption stays)
   * @param {{ width: number, height: number, label: string }} size the map size, and what the canvas shows
   */
  constructor(root, size) {
    this.root = root;
    this.mapW = size.width;
    this.mapH = size.height;
    this.canvas = el("canvas", { class: "map", tabindex: "0", role: "img", "aria-label": size.label });
    this.wrap = el("div", { class: "fig-canvas" }, [this.canvas]);
    this.controls = el("div", { class: "fig-controls" });
    this.status = el("p", { class: "fig-status", "aria-live": "polite" });
    this.side = el("div", { class: "fig-side" });
    const caption = root.querySelector("figcaption");
    root.prepend(this.wrap, this.controls, this.status, this.side);
    if (caption) root.append(caption);
    this.r = new Renderer(this.canvas);
    /** @type {XY | null} the keyboard cursor */
    this.cursor = null;
    /** @type {((cell: XY, ev: PointerEvent | KeyboardEvent) => void) | null} */
    this.onPick = null;
    /** @type {((cell: XY) => void) | null} called while a pointer is dragged with a button down */
    this.onDrag = null;
    /** @type {((cell: XY | null) => void) | null} */
    this.onHover = null;
    this.wirePointer();
    this.wireKeys();
    this.lastWidth = 0;
    // Fitted on the next frame: resizing the canvas inside the observer's callback would
    // re-trigger it (a "ResizeObserver loop" error).
    let pending = false;
    new ResizeObserver(() => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(() => {
        pending = false;
        this.fit();
      });
    }).observe(this.wrap);
  }

  /** Sizes the canvas to the column and redraws. */
  fit() {
    const w = Math.floor(this.wrap.clientWidth);
    if (!w || w === this.lastWidth) return;
    this.lastWidth = w;
    const cell = Math.min(MAX_CELL, w / this.mapW);
    this.r.resize(Math.floor(cell * this.mapW), Math.floor(cell * this.mapH));
    this.r.setMapSize(this.mapW, this.mapH);
    this.redraw();
  }

  /** Draws everything again (the section's `draw`, then the cursor). */
  redraw() {
    if (!this.lastWidth) {
      this.fit();
      if (!this.lastWidth) return;
    }
    this.r.setMapSize(this.mapW, this.mapH);
    this.draw();
    if (this.cursor && document.activeElement === this.canvas) ring(this.r, this.cursor, colors().current, 8);
  }

  /** The section's drawing; overridden. */
  draw() {}

  wirePointer() {
    const c = this.canvas;
    let down = false;
    c.addEventListener("pointerdown", (ev) => {
      const cell = this.r.cellAt(ev.clientX, ev.clientY);
      if (!cell) return;
      down = true;
      this.cursor = cell;
      if (this.onPick) this.onPick(cell, ev);
      if (this.onDrag) c.setPointerCapture(ev.pointerId);
    });
    c.addEventListener("pointermove", (ev) => {
      const cell = this.r.cellAt(ev.clientX, ev.clientY);
      if (down && cell && this.onDrag) this.onDrag(cell);
      else if (!down && this.onHover && ev.pointerType === "mouse") this.onHover(cell);
    });
    const up = () => {
      down = false;
    };
    c.addEventListener("pointerup", up);
    c.addEventListener("pointercancel", up);
    c.addEventListener("pointerleave", () => {
      if (this.onHover && !down) this.onHover(null);
    });
  }

  wireKeys() {
    const c = this.canvas;
    c.addEventListener("focus", () => {
      if (!this.cursor) this.cursor = { x: Math.floor(this.mapW / 2), y: Math.floor(this.mapH / 2) };
      this.redraw();
    });
    c.addEventListener("blur", () => this.redraw());
    c.addEventListener("keydown", (ev) => {
      const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[ev.key];
      const cur = this.cursor || { x: 0, y: 0 };
      if (d) {
        ev.preventDefault();
        this.cursor = { x: Math.max(0, Math.min(this.mapW - 1, cur.x + d[0])), y: Math.max(0, Math.min(this.mapH - 1, cur.y + d[1])) };
        if (this.onHover) this.onHover(this.cursor);
        this.redraw();
      } else if (ev.key === "Enter" || ev.key === " ") {
        ev.preventDefault();
        if (this.onPick) this.onPick(cur, ev);
        this.redraw();
      }
    });
  }

  /**
   * A button in the controls row.
   * @param {string} label
   * @param {() => void} onClick
   * @param {string} [name] a data-role for tests and styling
   */
  button(label, onClick, name) {
    const b = el("button", { type: "button", "data-role": name || null, onclick: onClick, text: label });
    this.controls.append(b);
    return b;
  }

  /**
   * A labelled range input.
   * @param {string} label
   * @param {{ min: number, max: number, step?: number, value: number, name?: string }} o
   * @param {(v: number) => void} onInput
   */
  slider(label, o, onInput) {
    const input = el("input", { type: "range", min: o.min, max: o.max, step: o.step ?? 1, value: o.value, "data-role": o.name || null });
    const out = el("output", { class: "fig-out" });
    input.addEventListener("input", () => onInput(Number(input.value)));
    const lab = el("label", { class: "fig-slider" }, [el("span", { text: label }), input, out]);
    this.controls.append(lab);
    return { input, out };
  }

  /**
   * A labelled select.
   * @param {string} label
   * @param {[string, string][]} values [value, text]
   * @param {string} value
   * @param {(v: string) => void} onChange
   * @param {string} [name]
   */
  select(label, values, value, onChange, name) {
    const s = el("select", { "data-role": name || null }, values.map(([v, t]) => el("option", { value: v, text: t })));
    s.value = value;
    s.addEventListener("change", () => onChange(s.value));
    this.controls.append(el("label", { class: "fig-select" }, [el("span", { text: label }), s]));
    return s;
  }

  /**
   * Text centred in cells, e.g. F values (skipped when cells are too small to read).
   * @param {(x: number, y: number) => string | null} text
   * @param {(x: number, y: number) => string} [color]
   */
  cellText(text, color) {
    const r = this.r, ctx = r.ctx;
    const size = Math.min(r.cell * 0.42, 13 * r.dpr);
    if (size < 6 * r.dpr) return;
    ctx.save();
    ctx.font = `600 ${Math.round(size)}px system-ui, sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    for (let y = 0; y < this.mapH; y++) {
      for (let x = 0; x < this.mapW; x++) {
        const t = text(x, y);
        if (t === null) continue;
        const [cx, cy] = r.center(x, y);
        ctx.fillStyle = color ? color(x, y) : "#10263a";
        ctx.fillText(t, cx, cy + size * 0.05, r.cell * 0.96);
      }
    }
    ctx.restore();
  }

  /**
   * Fills cells with a colour (e.g. a heat map), over the base layer.
   * @param {(x: number, y: number) => string | null} color
   */
  fillCells(color) {
    const r = this.r, ctx = r.ctx;
    ctx.save();
    for (let y = 0; y < this.mapH; y++) {
      for (let x = 0; x < this.mapW; x++) {
        const c = color(x, y);
        if (!c) continue;
        ctx.fillStyle = c;
        ctx.fillRect(r.ox + x * r.cell, r.oy + y * r.cell, r.cell, r.cell);
      }
    }
    ctx.restore();
    if (r.cell >= 7) r.drawGridLines();
  }
}

/**
 * Plays a figure forward on a timer: `tick()` returns false when there is nothing more to do.
 * The button shows Play / Pause; nothing runs until it is pressed.
 */
export class Player {
  /**
   * @param {HTMLButtonElement} button
   * @param {() => boolean} tick
   * @param {number} perSecond
   */
  constructor(button, tick, perSecond) {
    this.button = button;
    this.tick = tick;
    this.ms = 1000 / perSecond;
    /** @type {number | null} */
    this.timer = null;
    button.addEventListener("click", () => (this.timer === null ? this.play() : this.pause()));
    button.textContent = "▶ Play";
    button.setAttribute("aria-pressed", "false");
  }

  play() {
    if (this.timer !== null) return;
    this.button.textContent = "⏸ Pause";
    this.button.setAttribute("aria-pressed", "true");
    this.timer = window.setInterval(() => {
      if (!this.tick()) this.pause();
    }, this.ms);
  }

  pause() {
    if (this.timer !== null) window.clearInterval(this.timer);
    this.timer = null;
    this.button.textContent = "▶ Play";
    this.button.setAttribute("aria-pressed", "false");
  }
}
