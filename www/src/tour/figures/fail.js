// §6 When the filter fails: a map whose only way to E leaves the cone. Strict improved A*
// reports no path, BFS finds one, the deferred variant (filtered cells wait instead of
// vanishing) finds one of the same length. The reader can edit walls and try again.
import { el } from "../../core/dom.js";
import { fmt } from "../../core/format.js";
import { colors } from "../../palette.js";
import { cone, ring } from "../../view/overlay.js";
import { live, legend, question, workbenchLink } from "../common.js";
import { MAPS, makeGrid } from "../maps.js";
import { SearchFigure } from "../search-figure.js";
import { Stepper } from "../stepper.js";
import { cells } from "./filter.js";

/** @type {Record<string, wasm_bindgen.SearchOptions>} */
export const RUNS = {
  strict: { algorithm: "improved", filter: "strict", tie: "fifo" },
  bfs: { algorithm: "bfs" },
  deferred: { algorithm: "improved", filter: "deferred", tie: "fifo" },
};

export class FailSection extends SearchFigure {
  /** @param {HTMLElement} root */
  constructor(root) {
    super(root, MAPS.fail, "Strict improved A*, BFS or deferred improved A* on a map where the filter blocks the only way");
    this.run = "strict";
    this.select("planner", [["strict", "improved A*, strict (the paper)"], ["bfs", "BFS"], ["deferred", "improved A*, deferred"]], "strict", (v) => {
      this.run = v;
      this.use(RUNS[v]);
    }, "run");
    this.button("Reset map", () => {
      this.grid.free();
      this.grid = makeGrid(this.spec);
      this.edited = false;
      this.results();
      this.use(RUNS[this.run]);
    }, "reset-map");
    this.table = el("table", { class: "fail-table", "data-role": "results" });
    this.side.prepend(legend([["filtered", "filtered (dropped)"], ["open", "OPEN"], ["closed", "CLOSED"], ["path", "path"]], { shade: "shaded: outside the cone (strict and deferred)" }), this.table);
    this.qFix = question(this.side, "s6-fix", "Tap walls away (or add some) until strict improved A* finds a path.");
    this.link = workbenchLink(this.spec, [{ algorithm: "bfs" }, { algorithm: "improved", filter: "strict" }]);
    this.side.append(el("p", {}, [this.link]));
    this.edited = false;
    this.results();
    this.use(RUNS.strict);
  }

  /** Runs all three to the end and fills the table. */
  results() {
    /** @type {Record<string, Stepper>} */
    const r = {};
    for (const [k, o] of Object.entries(RUNS)) r[k] = new Stepper(this.grid, this.start, this.goal, o);
    const row = (/** @type {string} */ k, /** @type {string} */ name) =>
      el("tr", { "data-run": k, "data-found": String(r[k].found), "data-length": String(r[k].length) }, [
        el("th", { text: name }),
        el("td", { text: r[k].found ? `path ${fmt(r[k].length, 0)}` : "no path" }),
        el("td", { text: `${r[k].steps} expanded` }),
        el("td", { text: k === "bfs" ? "" : `${r[k].final.filtered} filtered` }),
      ]);
    // Edited walls go into the link as cells; the untouched map as its recipe.
    this.link.update({ start: this.start, goal: this.goal, grid: this.edited ? this.grid : null });
    this.table.replaceChildren(
      el("caption", { text: this.edited ? "On your map" : "On this map" }),
      row("strict", "strict (paper)"),
      row("bfs", "BFS"),
      row("deferred", "deferred"),
    );
    if (!this.edited) {
      live("s6-bfs-length", r.bfs.length);
      live("s6-deferred-length", r.deferred.length);
      live("s6-strict-filtered", cells(r.strict.final.filtered));
      live("s6-strict-expanded", r.strict.steps);
      // Where the strict search filtered: the cells it dropped, named in the text.
      const s = r.strict;
      s.goTo(s.steps);
      const st = s.search.states();
      const dropped = [];
      for (let i = 0; i < st.length; i++) if (st[i] === 4) dropped.push(`(${i % s.width}, ${Math.floor(i / s.width)})`);
      live("s6-filtered-cells", dropped.join(", "));
    } else {
      this.qFix.check(r.strict.found);
    }
    for (const s of Object.values(r)) s.free();
  }

  /** @param {import("../maps.js").XY} cell */
  picked(cell) {
    const same = (/** @type {import("../maps.js").XY} */ p) => p.x === cell.x && p.y === cell.y;
    if (same(this.start) || same(this.goal)) return;
    this.grid.setBlocked(cell.x, cell.y, !this.grid.isBlocked(cell.x, cell.y));
    this.edited = true;
    this.results();
    this.use(RUNS[this.run]);
  }

  layers() {
    if (this.run !== "bfs") cone(this.r, this.start, this.goal, 0.5);
    const s = this.stepper;
    if (!s) return;
    const st = s.search.states();
    for (let i = 0; i < st.length; i++) if (st[i] === 4) ring(this.r, s.xy(i), colors().filtered, 10);
  }
}
