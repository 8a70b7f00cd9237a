// The paper's Algorithm 1, line by line, with the line of the current event highlighted.
// Where the paper's text cannot be run as written, the line says how we read it.
import { el, touchFirst } from "../core/dom.js";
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
 * The lines that differ between planners, as each planner runs them (the paper's text is
 * improved A*'s). Keyed by line number; `null` keeps the paper's text.
 * @param {PaneOptions | null} opts
 * @returns {Record<string, string | null>}
 */
export function plannerLines(opts) {
  const a = opts ? opts.algorithm : "";
  if (a === "bfs") {
    return {
      "4": "q ← the oldest node in OPEN (first in, first out)",
      "10": "(no F: BFS takes nodes in the order they arrive)",
      "14": "(BFS never updates a node already reached)",
    };
  }
  /** @type {Record<string, string>} */
  const f = {
    dijkstra: "compute F = G (H = 0)",
    astar: "compute F by Eq. (5): G + H",
    "cp-astar": "compute F = G + H + w·|cross product|",
  };
  if (f[a]) return { "10": f[a] };
  if (a === "improved" && opts && !opts.cosine) return { "10": "compute F = G + H (cosine term off)" };
  return { "10": null };
}

/**
 * The fewest decimals (at least `min`, at most 12) that print `a` and `b` differently;
 * `min` when they are equal.
 * @param {number} a
 * @param {number} b
 * @param {number} [min]
 */
export function digitsApart(a, b, min = 2) {
  if (!Number.isFinite(a) || !Number.isFinite(b) || a === b) return min;
  let d = min;
  while (d < 12 && a.toFixed(d) === b.toFixed(d)) d++;
  return d;
}

/** F of the expansions narrated so far, per search (event index → F), for the digits. */
const expandF = new WeakMap();

/**
 * The last event of a pane in one sentence (what just happened, with its numbers). The
 * goal cell is E, as in the paper, so that G is only the cost from S; H₁ = H − ω·cos θ is
 * named apart from H; F shows the decimals it takes to tell it from the values it was
 * compared with.
 * @param {Pane} pane
 * @param {number} width the map's
 */
export function narrate(pane, width) {
  const e = pane.last;
  const search = pane.search;
  if (!search) return "";
  if (!e) return `Event 0: nothing has happened yet. ${touchFirst() ? "Tap Step or Play." : "Step forward (→) or press Play."}`;
  /** @param {number | null | undefined} id */
  const at = (id) => (id === null || id === undefined ? "?" : `(${id % width}, ${Math.floor(id / width)})`);
  const n = `Event ${int(pane.eventIndex)}: `;
  /** @param {number | null | undefined} x @param {number} [d] */
  const fd = (x, d = 2) => fmt(x, d);
  const o = pane.opts;
  const cosine = o.algorithm === "improved" && o.cosine && o.omega !== 0;
  /** G, H (and H₁) and F of an opened or updated cell, H read from the cell. */
  const numbers = (/** @type {{ cell: number, g: number, h: number, f: number }} */ ev) => {
    if (ev.cell === undefined || ev.g === undefined || ev.f === undefined) return "";
    if (!cosine) return `G ${fd(ev.g)}, H ${fd(ev.h)}, F ${fd(ev.f)}`;
    const i = search.inspect(ev.cell % width, Math.floor(ev.cell / width));
    return `G ${fd(ev.g)}, H ${fd(i.h)}, H₁ = H − ω·cos θ = ${fd(ev.h, 3)}, F = G + H₁ = ${fd(ev.f, 3)}`;
  };
  switch (e.kind) {
    case "open":
      if (o.algorithm === "aco") return n + `an ant starts at S ${at(e.cell)}.`;
      return e.parent === null || e.parent === undefined
        ? n + `S ${at(e.cell)} goes into OPEN (G 0, F ${fd(e.f)}).`
        : n + `${at(e.cell)} is reached from ${at(e.parent)} and goes into OPEN: ${numbers(e)}.`;
    case "expand": {
      const f = e.f ?? NaN;
      // The cell taken ties with, or beat, the best one left in OPEN.
      const list = search.openList(1);
      const next = list && list.entries.length ? list.entries[0] : null;
      let hist = expandF.get(search);
      if (!hist) expandF.set(search, (hist = new Map()));
      hist.set(pane.eventIndex, f);
      let prev = null;
      for (const [k, v] of hist) if (k < pane.eventIndex && (prev === null || k > prev[0])) prev = [k, v];
      let d = next ? digitsApart(f, next.f) : 2;
      if (prev) d = Math.max(d, digitsApart(f, prev[1]));
      const fs = fd(f, d);
      if (o.algorithm === "bfs") return n + `${at(e.cell)} is the oldest cell in OPEN (BFS: first in, first out): it moves to CLOSED and its neighbours are looked at.`;
      const cmp = !next ? "; OPEN is now empty"
        : next.f === f ? `, tied with ${at(next.cell)} (the tie-break, ${list ? list.tie : ""}, took this one first)`
          : `; next lowest: ${fd(next.f, d)} at ${at(next.cell)}`;
      return n + `${at(e.cell)} has the lowest F in OPEN (${fs})${cmp}. It moves to CLOSED and its neighbours are looked at.`;
    }
    case "update":
      return n + `${at(e.cell)} is cheaper through ${at(e.parent)}: ${numbers(e)}; its parent changes.`;
    case "filter": {
      const cos = e.cos ?? NaN, deg = degrees(cos);
      return n + `${at(e.cell)} is filtered: cos θ = ${cos.toFixed(3)} (θ = ${deg.toFixed(1)}°) < c_min = ${o.minCos}` +
        (o.filter === "deferred" ? "; it waits in the deferred queue." : "; it is dropped for good.");
    }
    case "release":
      return n + `OPEN is empty: the best deferred cell ${at(e.cell)} (F ${fd(e.f)}) goes back into OPEN.`;
    case "found":
      if (o.algorithm === "aco") return n + `the colony is done: its result is the shortest path an ant walked (length ${fd(e.length)}, ${e.cells} cells).`;
      return n + `E was taken out of OPEN: the path (length ${fd(e.length)}, ${e.cells} cells) is read back along the parents.`;
    case "exhausted":
      if (o.algorithm === "aco") return n + "the colony is done and no ant reached E: it reports “no path”.";
      return n + "OPEN is empty and E was never reached: the search reports “no path”.";
    case "ant-move":
      return n + `ant ${(e.ant ?? 0) + 1} steps to ${at(e.cell)}.`;
    case "ant-done":
      return n + `ant ${(e.ant ?? 0) + 1} ` + (e.length === null || e.length === undefined ? "got stuck." : `reached E, path length ${fd(e.length)}.`);
    case "iteration":
      return n + `iteration ${(e.index ?? 0) + 1} done: pheromone evaporates and is laid on the ants' paths; best so far ${e.best === null || e.best === undefined ? "none" : fd(e.best)}.`;
    default:
      // Every kind is handled above (SearchEvent is a union generated from the Rust enum).
      return n + /** @type {{ kind: string }} */ (e).kind;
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
      const codeEl = /** @type {HTMLElement} */ (li.querySelector("code"));
      return { li, events, only, num, code, codeEl };
    });
  }

  /**
   * Scrolls the list (only the list, never the page) so that the highlighted lines are in
   * view, all of them when they fit (a filtered cell lights "compute F" and the filter's line
   * under it), else the last one, the most specific. Called after every draw: the list's
   * height changes with the layout (Large type, the window) while the lines stay the same.
   */
  keepInView() {
    const list = this.list;
    const lit = this.items.filter((it) => it.li.classList.contains("hl"));
    if (!lit.length || list.scrollHeight <= list.clientHeight) return;
    const box = list.getBoundingClientRect(), st = list.scrollTop, view = list.clientHeight;
    const top = lit[0].li.getBoundingClientRect().top - box.top - list.clientTop + st - 4;
    const bottom = lit[lit.length - 1].li.getBoundingClientRect().bottom - box.top - list.clientTop + st + 4;
    let want = st;
    if (bottom - top > view || bottom > st + view) want = bottom - view;
    else if (top < st) want = top;
    if (Math.abs(want - st) >= 1) list.scrollTop = Math.max(0, want);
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
    if (last && last.kind === "open" && (last.parent === null || last.parent === undefined)) kind = "start";
    // Nothing to do when the same kind of event follows itself (most frames while playing).
    const key = [kind, opts && opts.algorithm, opts && opts.filter, opts && opts.cosine, opts && opts.omega, finished, found].join("|");
    if (key === this.key) return;
    this.key = key;
    const improved = opts && opts.algorithm === "improved";
    const a0 = opts ? opts.algorithm : "";
    const own = plannerLines(opts);
    for (const it of this.items) {
      const text = own[it.num] || it.code;
      if (it.codeEl.textContent !== text) it.codeEl.textContent = text;
      const on = kind !== null && it.events.includes(kind);
      it.li.classList.toggle("hl", on);
      const off = a0 === "aco" || (it.only === "cos" && !(improved && opts.filter !== "off")) || (it.only === "deferred" && !(improved && opts.filter === "deferred"));
      it.li.classList.toggle("unused", off);
      it.li.setAttribute("aria-current", on ? "step" : "false");
    }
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
