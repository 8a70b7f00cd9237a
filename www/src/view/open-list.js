// The live OPEN list of one pane: the cells in OPEN in the order the planner will take them
// (wasm Search.openList, read off the planner's own queue), with G, H, H₁, F and the
// tie-break, the next one marked. Rows and map cells are linked both ways on hover.
import { el } from "../core/dom.js";
import { fmt, int } from "../core/format.js";
import { digitsApart } from "./pseudocode.js";

/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("../core/format.js").XY} XY */

/** Rows shown (the rest is counted). */
export const OPEN_ROWS = 12;

/**
 * Decimals that print every pair of neighbouring values differently (at least 2), so the
 * difference that decides the order is visible.
 * @param {number[]} values in list order
 */
function digitsFor(values) {
  let d = 2;
  for (let i = 1; i < values.length; i++) d = Math.max(d, digitsApart(values[i - 1], values[i]));
  return d;
}

/** Decimals of H₁ and F at most on a narrow screen (phone): a longer value is cut, marked “…”. */
export const NARROW_DIGITS = 3;
/** What "narrow" is: the width under which the panes stack (www/css/page.css, 600 px). */
const NARROW = "(max-width: 600px)";

/**
 * A value of the H₁ or F column: `digits` decimals, at most `cap`; a value cut there (not
 * rounded) ends in “…” and keeps its full digits in its title, so the row says the digits go on.
 * @param {number} x
 * @param {number} digits
 * @param {number} cap
 */
function cell(x, digits, cap) {
  const full = fmt(x, digits);
  if (digits <= cap || !Number.isFinite(x) || Number.isInteger(x)) return `<td>${full}</td>`;
  // Cut, not rounded: the digits shown are the full value's first ones.
  return `<td title="${full}">${full.slice(0, full.indexOf(".") + 1 + cap)}…</td>`;
}

/** @param {number} k 0-based */
const ordinal = (k) => {
  const n = k + 1, s = n % 100 >= 11 && n % 100 <= 13 ? "th" : ["th", "st", "nd", "rd"][n % 10] || "th";
  return n + s;
};

export class OpenListView {
  constructor() {
    /** Called with the cell of the row under the pointer (null when it leaves). @type {(c: XY | null) => void} */
    this.onHover = () => {};
    this.summary = el("summary", { class: "open-list-head" });
    this.body = el("tbody");
    this.head = el("thead");
    this.table = el("table", { class: "open-table" }, [this.head, this.body]);
    this.more = el("p", { class: "open-more" });
    this.root = el("details", { class: "open-list", open: true }, [this.summary, el("div", { class: "open-scroll" }, [this.table]), this.more]);
    this.html = "";
    /** @type {number | null} */
    this.hoverCell = null;
    this.body.addEventListener("pointerover", (e) => {
      const tr = e.target instanceof Element ? e.target.closest("tr[data-cell]") : null;
      if (tr instanceof HTMLElement) this.onHover({ x: Number(tr.dataset.x), y: Number(tr.dataset.y) });
    });
    this.body.addEventListener("pointerleave", () => this.onHover(null));
  }

  /**
   * Shows the list of `search` now; `hover` is the map cell under the pointer, if any.
   * @param {wasm_bindgen.Search | null} search
   * @param {PaneOptions} opts
   * @param {XY | null} hover
   */
  update(search, opts, hover) {
    const list = search ? search.openList(OPEN_ROWS) : null;
    let html, head, summary, more = "";
    if (!list) {
      summary = opts.algorithm === "aco" ? "No OPEN list: ACO's ants walk, they keep no OPEN" : "No OPEN list";
      head = "";
      html = "";
    } else {
      const cosine = opts.algorithm === "improved" && opts.cosine && opts.omega !== 0;
      const e = list.entries;
      const df = digitsFor(e.map((r) => r.f));
      const dh = cosine ? digitsFor(e.map((r) => r.h1)) : 2;
      const byArrival = list.order === "arrival";
      const cap = typeof matchMedia === "function" && matchMedia(NARROW).matches ? NARROW_DIGITS : Infinity;
      const tieHead = byArrival ? "order" : list.tie === "high-g" ? "tie: G ↓" : list.tie === "low-g" ? "tie: G ↑" : list.tie === "lifo" ? "tie: newest" : "tie: oldest";
      head = `<tr><th scope="col">#</th><th scope="col">cell</th><th scope="col" title="Cost from S so far">G</th>` +
        (byArrival ? "" : `<th scope="col" title="Estimate of the cost to E">H</th>`) +
        (cosine ? `<th scope="col" title="H₁ = H − ω·cos θ">H₁</th>` : "") +
        (byArrival ? "" : `<th scope="col" title="${cosine ? "F = G + H₁" : "F = G + H"}: lowest first">F</th>`) +
        `<th scope="col" title="What decides among equal F">${tieHead}</th></tr>`;
      html = e.map((r, k) => {
        const tie = byArrival ? (k === 0 ? "oldest" : ordinal(k))
          : r.tied > 1 ? `${ordinal(r.tieRank)} of&nbsp;${r.tied}` : "—"; // wraps (narrow) as "2nd / of 4"
        return `<tr data-cell="${r.cell}" data-x="${r.x}" data-y="${r.y}" class="${k === 0 ? "next" : ""}">` +
          `<td>${k === 0 ? "▶" : k + 1}</td><td>(${r.x}, ${r.y})</td><td>${fmt(r.g, 2)}</td>` +
          (byArrival ? "" : `<td>${fmt(r.h, 2)}</td>`) +
          (cosine ? cell(r.h1, dh, cap) : "") +
          (byArrival ? "" : cell(r.f, df, cap)) +
          `<td>${tie}</td></tr>`;
      }).join("");
      summary = `OPEN: ${int(list.open)} cell${list.open === 1 ? "" : "s"}` + (list.open ? (byArrival ? " — first in, first out" : ` — lowest F first, ties: ${list.tie}`) : " — empty");
      if (search && search.eventIndex === 0 && !list.open) {
        // Before the first event nothing is in OPEN yet: say what comes, under the columns.
        summary = byArrival ? "OPEN: empty before the first event — first in, first out" : `OPEN: empty before the first event — lowest F first, ties: ${list.tie}`;
        const cols = 4 + (byArrival ? 0 : 2) + (cosine ? 1 : 0);
        html = `<tr class="pending"><td colspan="${cols}">The first event puts S into OPEN (line 2); the next takes it out.</td></tr>`;
      }
      if (list.open > e.length) more = `… and ${int(list.open - e.length)} more.`;
      if (list.waiting > 0) {
        const d = list.deferred[0];
        more += ` ${int(list.waiting)} waiting in the deferred queue` + (d ? `; next back into OPEN when it runs empty: (${d.x}, ${d.y}), F ${fmt(d.f, df)}.` : ".");
      }
    }
    const key = summary + head + html + more;
    if (key !== this.html) {
      this.html = key;
      this.summary.textContent = summary;
      this.head.innerHTML = head;
      this.body.innerHTML = html;
      this.more.textContent = more.trim();
      this.more.hidden = !more.trim();
      this.hoverCell = null;
    }
    // The row of the map cell under the pointer.
    const id = hover && search ? hover.y * search.width + hover.x : null;
    if (id !== this.hoverCell) {
      for (const tr of this.body.querySelectorAll("tr.hovered")) tr.classList.remove("hovered");
      if (id !== null) {
        const tr = this.body.querySelector(`tr[data-cell="${id}"]`);
        if (tr) tr.classList.add("hovered");
      }
      this.hoverCell = id;
    }
  }
}
