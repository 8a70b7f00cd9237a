// The "Overlays" panel: what is drawn over the cells (where A and B differ, the cos θ heat
// map with its c_min contour, numbers on cells), a sentence saying what the overlays show,
// and "For slides": the current view as a PNG, the animation as a WebM video.
import { el, find } from "../core/dom.js";
import { fmt, int } from "../core/format.js";
import { catalog } from "../catalog.js";
import { filters, plannerSpec } from "../planners.js";
import { cutCells, MIN_CELL_PX, NUMBER_KINDS } from "../view/layers.js";
import { Slides } from "./slides.js";

/** @typedef {import("./app.js").App} App */
/** @typedef {import("../view/pane.js").Pane} Pane */
/** @typedef {import("../view/layers.js").NumberKind} NumberKind */
/** What a pane draws over its cells. @typedef {{ diff: { a: wasm_bindgen.Search, b: wasm_bindgen.Search } | null, cut: { path: Uint32Array, cells: number[] } | null, heat: number | null, numbers: NumberKind }} Layers */

export class ViewsPanel {
  /**
   * @param {HTMLElement} root the panel's section
   * @param {HTMLElement} caption where the sentence on the overlays goes
   * @param {App} app
   */
  constructor(root, caption, app) {
    this.app = app;
    this.caption = caption;
    this.diff = false;
    this.heat = false;
    /** @type {NumberKind} */
    this.numbers = "off";
    /** @param {string} id @param {string} label @param {string} title @param {() => void} on */
    const check = (id, label, title, on) => el("label", { class: "toggle", title }, [el("input", { type: "checkbox", id, onchange: on }), " " + label]);
    this.numberSelect = el("select", { id: "view-numbers", onchange: () => { this.numbers = /** @type {NumberKind} */ (this.numberSelect.value); app.requestDraw(); } },
      Object.entries(NUMBER_KINDS).map(([k, label]) => el("option", { value: k, text: label })));
    this.slides = new Slides(app);
    root.replaceChildren(
      el("h2", { id: "views-h", text: "Overlays" }),
      check("view-diff", "Where A and B differ", "The cells only A expanded and only B expanded at this event; on a failing strict pane, the path BFS finds and the filtered cells that cut it", () => { this.diff = find(root, "#view-diff", HTMLInputElement).checked; app.requestDraw(); }),
      check("view-heat", "cos θ heat map and the c_min contour", "cos θ of every cell (θ between A→E and S→E) and the line where it crosses c_min", () => { this.heat = find(root, "#view-heat", HTMLInputElement).checked; app.requestDraw(); }),
      el("label", { class: "field inline" }, [el("span", { text: "Numbers on cells" }), this.numberSelect]),
      el("p", { class: "help", text: `Numbers are drawn when cells are at least ${MIN_CELL_PX.one} px (${MIN_CELL_PX.three} px for three lines): on small maps, or with one pane.` }),
      this.slides.root,
    );
  }

  /**
   * What pane p draws over its cells now.
   * @param {Pane} p
   * @returns {Layers | null}
   */
  layersFor(p) {
    const app = this.app, [a, b] = app.panes;
    if (!p.search || (!this.diff && !this.heat && this.numbers === "off")) return null;
    /** @type {Layers} */
    const L = { diff: null, cut: null, heat: null, numbers: this.numbers };
    if (this.diff && app.compare && a.search && b.search) L.diff = { a: a.search, b: b.search };
    if (this.diff) L.cut = this.cutFor(p);
    if (this.heat) L.heat = this.minCos(p);
    return L;
  }

  /**
   * c_min for pane p's heat map: its own when it filters, else the other pane's, else 0.5.
   * @param {Pane} p
   */
  minCos(p) {
    const o = this.app.activePanes().find((q) => filters(q.opts));
    return filters(p.opts) ? Number(p.opts.minCos) : o ? Number(o.opts.minCos) : 0.5;
  }

  /**
   * A failing strict pane (finished, no path, BFS finds one): BFS's path and the filtered
   * cells on it or next to it.
   * @param {Pane} p
   */
  cutFor(p) {
    if (!p.search || !p.finished || p.finalFound || p.opts.algorithm !== "improved" || p.opts.filter !== "strict") return null;
    const nb = Number(p.opts.neighborhood);
    const ref = this.app.refFor(nb);
    if (!ref.found) return null;
    const s = this.app.refSearch(nb);
    if (!s) return null;
    const path = s.path();
    const m = this.app.model;
    return { path, cells: cutCells(path, p.search.states(), m.width, m.height, nb) };
  }

  /** After the panes were drawn: says what the overlays show. */
  describe() {
    const app = this.app, parts = [];
    const [a, b] = app.panes;
    if (this.diff) {
      const d = a.diffShown || b.diffShown;
      if (!app.compare) parts.push("“Where A and B differ” needs both panes (Side by side).");
      else if (d) {
        /** @param {Pane} p */
        const verb = (p) => (plannerSpec(p.opts.algorithm)?.counters?.expanded ? "walked by the ants of" : "expanded by");
        parts.push(`Where the searches differ at event ${int(app.timeline.t)}: <b class="k-only-a" style="color:${catalog().palette.onlyA}">blue</b>, ${int(d.onlyA)} cells ${verb(a)} A only; <b class="k-only-b" style="color:${catalog().palette.onlyB}">vermillion</b>, ${int(d.onlyB)} cells ${verb(b)} B only; ${int(d.both)} by both (under the white veil, with walls).`);
      }
      for (const p of app.activePanes()) {
        const cut = this.cutFor(p);
        if (cut) {
          const ref = app.refFor(Number(p.opts.neighborhood));
          parts.push(`${p.letter} found no path, but ${ref.name} does (length ${fmt(ref.length, 2)}): its path is drawn dotted on ${p.letter}, and the ${int(cut.cells.length)} ringed cells on it or next to it were filtered by ${p.letter}'s cosine filter — there the strict filter cut the way.`);
        }
      }
    }
    if (this.heat) {
      const shown = app.activePanes().map((p) => `${p.letter}: ${this.minCos(p)}` + (filters(p.opts) ? "" : " (does not filter; contour for comparison)"));
      parts.push(`cos θ heat map (θ between A→E and S→E, as the filter computes it): blue cells have cos θ ≥ c_min (kept by the filter), darker towards 1; purple cells are below c_min (filtered when reached), darker towards −1. The black line is the c_min contour on the grid (c_min ${shown.join(", ")}).`);
    }
    if (this.numbers !== "off") {
      const hidden = app.activePanes().filter((p) => !p.numbersShown).map((p) => p.letter);
      const what = this.numbers === "ghf" ? "G, H (H₁ = H − ω·cos θ for improved A*) and F" : NUMBER_KINDS[this.numbers];
      parts.push(`Numbers on cells: ${what}${this.numbers === "cos" ? " on every free cell" : " on the cells reached"}.` +
        (hidden.length ? ` Not drawn on ${hidden.join(" and ")}: the cells are smaller than ${this.numbers === "ghf" ? MIN_CELL_PX.three : MIN_CELL_PX.one} px (use a smaller map or one pane).` : ""));
    }
    const html = parts.join(" ");
    if (this.caption.innerHTML !== html) this.caption.innerHTML = html;
    this.caption.hidden = !html;
  }
}
