// A figure that steps one planner on one map an expansion at a time: play, step, a slider
// over the expansions, reset, the numbers G, H or F written on the cells, and predict mode.
// Sections 2, 3, 5 and 6 build on it.
import { fmt } from "../core/format.js";
import { colors } from "../palette.js";
import { endpoint, path as pathLine, ring } from "../view/overlay.js";
import { Figure, Player } from "./figure.js";
import { makeGrid } from "./maps.js";
import { Predict } from "./predict.js";
import { Stepper } from "./stepper.js";

/** @typedef {import("./maps.js").MapSpec} MapSpec */
/** @typedef {import("./maps.js").XY} XY */
/** @typedef {"g" | "h" | "f" | "none"} NumberKind */

const REACHED = new Set(["open", "closed", "path"]);

export class SearchFigure extends Figure {
  /**
   * @param {HTMLElement} root
   * @param {MapSpec} spec
   * @param {string} label what the canvas shows, for screen readers
   * @param {{ predict?: boolean, speed?: number, numbers?: NumberKind }} [opts]
   */
  constructor(root, spec, label, opts = {}) {
    super(root, { width: spec.width, height: spec.height, label });
    this.spec = spec;
    this.grid = makeGrid(spec);
    this.start = { ...spec.start };
    this.goal = { ...spec.goal };
    /** @type {NumberKind} */
    this.numbers = opts.numbers ?? "none";
    /** @type {Stepper | null} */
    this.stepper = null;
    const play = this.button("▶ Play", () => {}, "play");
    this.player = new Player(play, () => this.stepBy(1), opts.speed ?? 8);
    this.button("Step", () => this.stepBy(1), "step");
    this.button("Reset", () => {
      this.player.pause();
      this.goTo(0);
    }, "reset");
    this.time = this.slider("expansions", { min: 0, max: 1, value: 0, name: "time" }, (v) => {
      this.player.pause();
      this.goTo(v);
    });
    this.predict = opts.predict ? new Predict(this, () => this.need(), () => this.stepBy(1)) : null;
    this.onPick = (/** @type {import("./maps.js").XY} */ cell, /** @type {PointerEvent | KeyboardEvent} */ _ev) => {
      if (this.predict && this.predict.on) this.predict.pick(cell);
      else this.picked(cell);
    };
  }

  /** The current search (throws before `use`). */
  need() {
    if (!this.stepper) throw new Error("no search yet");
    return this.stepper;
  }

  /**
   * Runs a planner on the figure's map (from the first expansion).
   * @param {wasm_bindgen.SearchOptions} options
   */
  use(options) {
    this.player.pause();
    if (this.stepper) this.stepper.free();
    this.stepper = new Stepper(this.grid, this.start, this.goal, options);
    this.time.input.max = String(this.stepper.steps);
    this.goTo(0);
    return this.stepper;
  }

  /** @param {number} k expansions */
  goTo(k) {
    const s = this.need();
    s.goTo(k);
    this.time.input.value = String(s.k);
    this.time.out.textContent = `${s.k} / ${s.steps}`;
    this.changed();
    this.redraw();
  }

  /** @param {number} n */
  stepBy(n) {
    const s = this.need();
    if (s.finished) return false;
    this.goTo(s.k + n);
    return !s.finished;
  }

  /** A cell was picked outside predict mode (sections override). @param {XY} _cell */
  picked(_cell) {}

  /** The state moved (sections override to update their text). */
  changed() {
    const s = this.need();
    const c = s.search.counters();
    this.status.textContent = s.finished
      ? s.found
        ? `Done: path of length ${fmt(s.length, 2)} found after ${c.expanded} expansions.`
        : `Done: no path found after ${c.expanded} expansions.`
      : `${c.expanded} expanded (CLOSED) · ${c.openSize} waiting in OPEN`;
  }

  draw() {
    const s = this.stepper;
    if (!s) return;
    const r = this.r;
    r.drawSearch(s.search);
    this.layers();
    if (this.numbers !== "none") {
      const kind = this.numbers;
      const search = s.search;
      this.cellText((x, y) => {
        const i = search.inspect(x, y);
        if (!REACHED.has(i.state)) return null;
        const v = kind === "g" ? i.g : kind === "h" ? i.h : i.f;
        return v === null ? null : fmt(v, Number.isInteger(v) ? 0 : 1);
      }, (x, y) => (search.states()[y * s.width + x] === 2 ? "#ffffff" : "#10263a"));
    }
    if (s.finished && s.found) pathLine(r, s.path, s.width);
    const cur = s.current();
    if (cur !== null && !s.finished) ring(r, s.xy(cur), colors().current, 8);
    endpoint(r, this.start, colors().start, "S");
    endpoint(r, this.goal, colors().goal, "E");
  }

  /** Extra layers between the cells and the markers (sections override). */
  layers() {}
}
