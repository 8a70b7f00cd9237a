// The paper's Algorithm 1, line by line, with the line of the current event highlighted.
// Where the paper's text cannot be run as written, the line says how we read it.
import { el } from "../core/dom.js";
import { degrees, fmt, int } from "../core/format.js";

/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("./pane.js").Pane} Pane */

// [line number as in the paper (or a mark for lines we add), indent, code, our note, events]
/** @type {[string, number, string, string, string[], string?][]} */
const LINES = [
  ["1", 0, "OPEN ← ∅, CLOSED ← ∅", "", []],
  ["2", 0, "put S into OPEN", "", ["start"]],
  ["3", 0, "repeat", "", []],
  ["4", 1, "q ← the node with the lowest F in OPEN", "the paper does not say which of equal F: see the pane's tie-break", ["expand"]],
  ["5", 1, "remove q from OPEN", "", ["expand"]],
  ["6", 1, "put q into CLOSED", "", ["expand"]],
  ["7", 1, "if q is the target node E then", "", ["found"]],
  ["8", 2, "break", "", ["found"]],
  ["9", 1, "foreach neighbor of q do", "", []],
  ["10", 2, "compute F by Eq. (7): G + H − ω·cos θ", "", ["open", "update", "filter"]],
  ["f", 2, "if cos θ < c_min then drop neighbor", "§IV-B step 2, not in Algorithm 1; the text says “more than 0.5”, we keep cos θ ≥ c_min", ["filter"], "cos"],
  ["11", 2, "if neighbor is in CLOSED then", "", []],
  ["12", 3, "break", "read: skip this neighbour (continue)", []],
  ["14", 2, "if neighbor in OPEN and this F is lower then", "", ["update"]],
  ["15", 3, "update neighbor with the lower F", "", ["update"]],
  ["17", 3, "change neighbor's parent to q", "", ["update"]],
  ["18", 2, "if neighbor is in neither list then", "", ["open"]],
  ["20", 3, "put neighbor into OPEN", "", ["open"]],
  ["d", 1, "if OPEN = ∅: move the best filtered cell back into OPEN", "ours: the “deferred” filter, which keeps the search complete", ["release"], "deferred"],
  ["23", 0, "until OPEN ≠ ∅", "read: until OPEN = ∅ — then there is no path", ["exhausted"]],
];

/**
 * The last event of a pane in one sentence (what just happened, with its numbers).
 * @param {Pane} pane
 * @param {number} width the map's
 */
export function narrate(pane, width) {
  const e = pane.last;
  if (!pane.search) return "";
  if (!e) return "Event 0: nothing has happened yet. Step forward (→) or press Play.";
  /** @param {number | null | undefined} id */
  const at = (id) => (id === null || id === undefined ? "?" : `(${id % width}, ${Math.floor(id / width)})`);
  const n = `Event ${int(pane.eventIndex)}: `;
  /** @param {number | null | undefined} x */
  const f2 = (x) => fmt(x, 2);
  switch (e.kind) {
    case "open":
      return e.parent === null || e.parent === undefined
        ? n + `S ${at(e.cell)} goes into OPEN (G 0, F ${f2(e.f)}).`
        : n + `${at(e.cell)} is reached from ${at(e.parent)} and goes into OPEN: G ${f2(e.g)}, H ${f2(e.h)}, F ${f2(e.f)}.`;
    case "expand":
      return n + `${at(e.cell)} has the lowest F (${f2(e.f)}) in OPEN: it moves to CLOSED and its neighbours are looked at.`;
    case "update":
      return n + `${at(e.cell)} is cheaper through ${at(e.parent)}: G ${f2(e.g)}, F ${f2(e.f)}; its parent changes.`;
    case "filter": {
      const cos = e.cos ?? NaN, deg = degrees(cos);
      return n + `${at(e.cell)} is filtered: cos θ = ${cos.toFixed(3)} (θ = ${deg.toFixed(1)}°) < c_min = ${pane.opts.minCos}` +
        (pane.opts.filter === "deferred" ? "; it waits in the deferred queue." : "; it is dropped for good.");
    }
    case "release":
      return n + `OPEN is empty: the best deferred cell ${at(e.cell)} (F ${f2(e.f)}) goes back into OPEN.`;
    case "found":
      return n + `G was taken out of OPEN: the path (length ${f2(e.length)}, ${e.cells} cells) is read back along the parents.`;
    case "exhausted":
      return n + "OPEN is empty and G was never reached: the search reports “no path”.";
    case "ant-move":
      return n + `ant ${(e.ant ?? 0) + 1} steps to ${at(e.cell)}.`;
    case "ant-done":
      return n + `ant ${(e.ant ?? 0) + 1} ` + (e.length === null || e.length === undefined ? "got stuck." : `reached G, path length ${f2(e.length)}.`);
    case "iteration":
      return n + `iteration ${(e.index ?? 0) + 1} done: pheromone evaporates and is laid on the ants' paths; best so far ${e.best === null || e.best === undefined ? "none" : f2(e.best)}.`;
    default:
      return n + e.kind;
  }
}

export class Pseudocode {
  /**
   * @param {HTMLElement} list the <ol> to fill
   * @param {HTMLElement} note the line under it
   */
  constructor(list, note) {
    this.list = list;
    this.note = note;
    /** @type {string | undefined} */
    this.key = undefined;
    this.items = LINES.map(([num, indent, code, comment, events, only]) => {
      const li = el("li", { class: "line" + (comment ? " has-note" : ""), title: comment || null, "data-events": events.join(" "), "data-only": only || "" }, [
        el("span", { class: "ln", text: num, "aria-hidden": "true" }),
        el("code", { style: `--indent:${indent}`, text: code }),
        comment ? el("span", { class: "note", text: comment }) : null,
      ]);
      list.append(li);
      return { li, events, only };
    });
  }

  /**
   * Scrolls the list (only the list, never the page) so that `li` is visible.
   * @param {HTMLElement} li
   */
  reveal(li) {
    const lr = this.list.getBoundingClientRect(), r = li.getBoundingClientRect();
    if (r.top < lr.top) this.list.scrollTop -= lr.top - r.top;
    else if (r.bottom > lr.bottom) this.list.scrollTop += r.bottom - lr.bottom;
  }

  /**
   * Highlights the line(s) of event `last` of a pane with options `opts`.
   * @param {wasm_bindgen.SearchEvent | null} last
   * @param {PaneOptions} opts
   * @param {boolean} finished
   * @param {boolean | null} found
   */
  show(last, opts, finished, found) {
    /** @type {string | null} */
    let kind = last ? last.kind : null;
    if (last && kind === "open" && (last.parent === null || last.parent === undefined)) kind = "start";
    // Nothing to do when the same kind of event follows itself (most frames while playing).
    const key = [kind, opts && opts.algorithm, opts && opts.filter, opts && opts.cosine, opts && opts.omega, finished, found].join("|");
    if (key === this.key) return;
    this.key = key;
    const improved = opts && opts.algorithm === "improved";
    const a0 = opts ? opts.algorithm : "";
    let current = null;
    for (const it of this.items) {
      const on = kind !== null && it.events.includes(kind);
      it.li.classList.toggle("hl", on);
      if (on && !current) current = it.li;
      const off = a0 === "aco" || (it.only === "cos" && !(improved && opts.filter !== "off")) || (it.only === "deferred" && !(improved && opts.filter === "deferred"));
      it.li.classList.toggle("unused", off);
      it.li.setAttribute("aria-current", on ? "step" : "false");
    }
    if (current) this.reveal(current);
    const a = opts ? opts.algorithm : "";
    let n = "";
    if (a === "aco") n = "ACO does not follow Algorithm 1: ants walk from S choosing neighbours by τ^α·η^β; the shortest ant path wins.";
    else if (a === "bfs") n = "BFS uses a first-in first-out queue instead of the lowest F: the same loop, with F ignored.";
    else if (a === "dijkstra") n = "Dijkstra: H = 0, so F = G.";
    else if (a === "astar") n = "Plain A*: F = G + H (Eq. 5); no cosine term, no filter.";
    else if (a === "cp-astar") n = "CP-A*: F = G + H + 0.001·|cross product|; no filter.";
    else if (improved) n = opts.cosine ? `Improved A*: F = G + H − ${opts.omega}·cos θ.` : "Improved A* with the cosine term off: F = G + H.";
    if (finished) n += found ? " Finished: path found." : " Finished: no path.";
    this.note.textContent = n;
  }
}
