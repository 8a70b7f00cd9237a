// §3 OPEN is a priority queue: A* with its OPEN list beside the map, in the order the planner
// will take the cells (Search.openList: F, the tie key, the rank among tied cells); what a
// tie is, and how each tie-break changes the order and the work.
import { el } from "../../core/dom.js";
import { fmt } from "../../core/format.js";
import { live, legend, workbenchLink } from "../common.js";
import { MAPS } from "../maps.js";
import { SearchFigure } from "../search-figure.js";
import { Stepper } from "../stepper.js";

/** @type {[string, string][]} */
export const TIES = [["fifo", "FIFO (first in, first out)"], ["lifo", "LIFO (last in, first out)"], ["high-g", "high G first"], ["low-g", "low G first"]];

/** @type {Record<string, string>} */
const TIE_NOTE = { fifo: "order of entry (first in, first out)", lifo: "order of entry (last in, first out)", "high-g": "larger G", "low-g": "smaller G" };

/** Rows of the OPEN list shown. */
const ROWS = 8;

export class OpenSection extends SearchFigure {
  /** @param {HTMLElement} root */
  constructor(root) {
    super(root, MAPS.ties, "A* on a 20 by 12 map with few walls, with its OPEN list", { predict: true, numbers: "f" });
    this.tie = "fifo";
    this.select("tie-break", TIES, this.tie, (v) => {
      this.tie = v;
      this.use({ algorithm: "astar", tie: /** @type {any} */ (v) });
    }, "tie");
    this.list = el("ol", { class: "open-list", "aria-label": "OPEN, in the order A* takes it" });
    this.listNote = el("p", { class: "open-note" });
    this.side.prepend(
      legend([["open", "OPEN"], ["closed", "CLOSED"], ["current", "expanded last"]]),
      el("div", { class: "open-box" }, [el("h4", { text: "OPEN, in the order A* takes it" }), this.list, this.listNote]),
    );
    const counts = el("table", { class: "tie-table" }, [el("caption", { text: "Cells expanded to reach E, by tie-break" })]);
    const body = el("tbody");
    for (const [t, name] of TIES) {
      const s = new Stepper(this.grid, this.start, this.goal, { algorithm: "astar", tie: /** @type {any} */ (t) });
      live(`s3-${t}-expanded`, s.steps);
      if (t === "fifo") live("s3-length", s.length);
      body.append(el("tr", { "data-tie": t }, [el("th", { text: name }), el("td", { text: String(s.steps) }), el("td", { text: `path ${fmt(s.length, 0)}` })]));
      s.free();
    }
    counts.append(body);
    this.side.append(counts, el("p", {}, [workbenchLink(this.spec, [{ algorithm: "astar", tie: "fifo" }, { algorithm: "astar", tie: "high-g" }])]));
    this.use({ algorithm: "astar", tie: "fifo" });
  }

  changed() {
    super.changed();
    if (!this.list) return;
    const s = this.need();
    const next = s.next();
    const ordered = s.openList(ROWS);
    if (!ordered) return;
    // The planner's own OPEN, in the order it will take the cells; the cells tied with the
    // first are shaded.
    const head = ordered.entries[0];
    this.list.replaceChildren(
      ...ordered.entries.map((c, i) =>
        el("li", { class: (i === 0 && next === c.cell ? "next " : "") + (c.tied > 1 && c.f === head.f && c.tieKey === head.tieKey ? "tied" : ""), "data-cell": `${c.x},${c.y}` }, [
          `(${c.x}, ${c.y})  F ${fmt(c.f, 2)}  G ${fmt(c.g, 0)}`,
          c.tied > 1 ? `  tie ${c.tieRank + 1}/${c.tied}` : "",
          i === 0 && next === c.cell ? " ← next" : "",
        ]),
      ),
    );
    const first = ordered.entries[0];
    this.listNote.textContent = (ordered.open > ROWS ? `… and ${ordered.open - ROWS} more. ` : "") + (first ? tieNote(this.tie, first, ordered.entries, ordered.open) : "");
  }
}

/**
 * What decides between the cells at the head of OPEN: with fifo or lifo the order of entry;
 * with high-g or low-g first G, and between cells of equal F and equal G the order of entry
 * (first in, first out), the planner's last key.
 * @param {string} tie
 * @param {{ f: number, tieKey: number | null, tied: number }} first
 * @param {{ f: number }[]} shown the rows shown, from the head
 * @param {number} open how many cells OPEN holds
 */
export function tieNote(tie, first, shown, open) {
  const f = fmt(first.f, 2);
  if (first.tieKey === null) return first.tied > 1 ? `${first.tied} cells share F = ${f}: the ${TIE_NOTE[tie]} decides.` : "";
  if (first.tied > 1) {
    return `${first.tied} cells share F = ${f} and G = ${fmt(first.tieKey, 0)}: G cannot decide between them, so the order of entry (first in, first out) does.`;
  }
  const sameF = shown.filter((c) => c.f === first.f).length;
  return sameF > 1 ? `${sameF === shown.length && open > shown.length ? "At least " + sameF : sameF} cells share F = ${f}: the ${TIE_NOTE[tie]} decides.` : "";
}
