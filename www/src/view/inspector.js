// The cell inspector: for the hovered cell (or, when not hovering, the node being expanded)
// every number the planners use — G, H, cos θ, ω·cos θ, F, parent, state — one column per
// pane, and in words why a cell was filtered.
import { el, touchFirst } from "../core/dom.js";
import { touchHint } from "../map/editor.js";
import { degrees as deg, fmt } from "../core/format.js";
import { filters, knownPlanner } from "../planners.js";

/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("./pane.js").Pane} Pane */
/** @typedef {import("../map/model.js").MapModel} MapModel */
/** @typedef {import("../core/format.js").XY} XY */

/** A cell state in words. @type {Record<wasm_bindgen.CellStateName, string>} */
export const STATE_WORDS = {
  free: "free (not reached)",
  blocked: "wall",
  open: "in OPEN",
  closed: "in CLOSED",
  filtered: "filtered",
  path: "on the path",
};

/** The same states in an ant colony's words (ACO has no OPEN or CLOSED). */
const ANT_WORDS = {
  free: "not walked",
  blocked: "wall",
  open: "on the current ant's walk",
  closed: "walked by an ant",
  filtered: "filtered",
  path: "on the best ant path",
};

/**
 * A cell state in the words of a planner.
 * @param {string} state
 * @param {string} algorithm
 */
export function stateWord(state, algorithm) {
  /** @type {Record<string, string>} */
  const words = algorithm === "aco" ? ANT_WORDS : STATE_WORDS;
  return words[state] || state;
}

/**
 * Why a cell is (or would be) kept or filtered by a pane's cosine filter, in words.
 * @param {wasm_bindgen.CellInspection} info
 * @param {PaneOptions} opts
 * @param {boolean} isGoal
 */
export function whyText(info, opts, isGoal) {
  const atGoal = isGoal && opts.algorithm === "improved"
    ? ` At E the angle θ is undefined (A→E has length 0); the planner takes cos θ = 1 there, so H₁ = H − ω = ${fmt(info.h - info.cosTerm, 3)}.`
    : "";
  if (!filters(opts)) return (opts.algorithm === "improved" ? "Filter off: every neighbour is kept." : "This planner has no cosine filter.") + atGoal;
  if (isGoal) return "The goal is never filtered." + atGoal;
  if (info.state === "blocked") return "A wall: never a neighbour.";
  const c = info.cos, cmin = opts.minCos;
  const angle = `θ = ${deg(c).toFixed(1)}°`;
  if (c < cmin) {
    const what = info.state === "filtered"
      ? (opts.filter === "strict"
        ? "Strict: dropped for good, even if it was the only way on."
        : "Deferred: waits in a second queue, used only when OPEN runs empty.")
      : "Would be filtered when reached.";
    return `cos θ = ${c.toFixed(3)} < c_min = ${cmin} (${angle} > ${deg(cmin).toFixed(0)}°): outside the cone. ${what}`;
  }
  return `cos θ = ${c.toFixed(3)} ≥ c_min = ${cmin} (${angle}): inside the cone, kept.`;
}

export class Inspector {
  /**
   * @param {HTMLElement} root
   * @param {() => boolean} touchEdits whether a finger edits the map (the hint says what a tap does)
   */
  constructor(root, touchEdits) {
    this.root = root;
    this.touchEdits = touchEdits;
    /** @type {string | undefined} what is shown (the cell's numbers, or which hint) */
    this.key = undefined;
  }

  /**
   * Shows cell `cell` for `panes`; the hint when cell is null.
   * @param {XY | null} cell
   * @param {"hover" | "current"} source
   * @param {Pane[]} panes
   * @param {MapModel} model
   */
  show(cell, source, panes, model) {
    if (!cell) {
      const hint = touchFirst() ? `${touchHint(this.touchEdits())} Or step the search: the current node is shown.` : "Hover a cell (or step the search: the current node is shown).";
      if (this.key === "hint|" + hint) return;
      this.key = "hint|" + hint;
      this.root.replaceChildren(el("p", { class: "help", text: hint }));
      return;
    }
    const live = panes.filter((p) => p.search);
    const infos = panes.flatMap((p) => (p.search ? [p.search.inspect(cell.x, cell.y)] : []));
    // Rebuild the table only when something in it changed.
    const key = JSON.stringify([cell, source, infos, live.map((p) => p.opts)]);
    if (key === this.key) return;
    this.key = key;
    const isGoal = model.isGoal(cell.x, cell.y), isStart = model.isStart(cell.x, cell.y);
    const head = el("p", { class: "insp-cell" }, [
      el("strong", { text: `(${cell.x}, ${cell.y})` }),
      isStart ? " start S" : isGoal ? " goal E" : "",
      el("span", { class: "insp-src", text: source === "current" ? " · current node" : " · under the pointer" }),
    ]);
    if (!live.length) {
      this.root.replaceChildren(head);
      return;
    }
    /**
     * @param {string} label
     * @param {(i: wasm_bindgen.CellInspection, o: PaneOptions) => string} f
     * @param {string} [title]
     */
    const row = (label, f, title) => el("tr", { title }, [el("th", { scope: "row", text: label }), ...infos.map((inf, i) => el("td", { text: f(inf, live[i].opts) }))]);
    /** @param {PaneOptions} o */
    const improved = (o) => o.algorithm === "improved";
    const table = el("table", { class: "insp" }, [
      el("thead", {}, el("tr", {}, [el("th", { text: "" }), ...live.map((p) => el("th", { scope: "col", text: `${p.letter} · ${knownPlanner(p.opts.algorithm).label}` }))])),
      el("tbody", {}, [
        row("state", (i, o) => stateWord(i.state, o.algorithm)),
        row("G", (i) => fmt(i.g, 3), "G: the cost from S to this cell so far, along its parent links (G is never the goal: that is E)"),
        row("H", (i) => fmt(i.h, 3), "The base estimate of the distance to the goal E"),
        // At E the vector A→E is 0: θ is undefined. The core takes cos θ = 1 there (so E is
        // never filtered), and that 1 is what ω·cos θ, H₁ and F below use.
        row("cos θ", (i) => (isGoal ? "θ undefined (1 used)" : `${fmt(i.cos, 3)} (${deg(i.cos).toFixed(1)}°)`),
          isGoal ? "At E the vector A→E has length 0, so θ is undefined; the planner takes cos θ = 1 there" : "Cosine of the angle between A→E and S→E (Eq. 6)"),
        row("ω·cos θ", (i, o) => (improved(o) ? fmt(i.cosTerm, 3) : "not used"), "Subtracted from H by improved A* (Eq. 7)"),
        row("H₁", (i, o) => (improved(o) ? fmt(i.h - i.cosTerm, 3) : "not used"), "H₁ = H − ω·cos θ: improved A*'s estimate (Eq. 7)"),
        row("F", (i) => fmt(i.f, 3), "The priority in OPEN: G + H (improved A*: G + H₁)"),
        row("parent", (i) => (i.parent ? `(${i.parent[0]}, ${i.parent[1]})` : "—"), "The cell it was reached from (drawn as a line)"),
      ]),
    ]);
    const whys = live
      .filter((p) => p.opts.algorithm === "improved")
      .map((p) => el("p", { class: "why-line" }, [el("strong", { text: `${p.letter}: ` }), whyText(infos[live.indexOf(p)], p.opts, isGoal)]));
    this.root.replaceChildren(head, table, ...whys);
  }
}
