// §3 OPEN is a priority queue: A* with the OPEN list beside the map, sorted as the planner
// will take it; what a tie is, and how each tie-break changes the order and the work.
import { el } from "../../core/dom.js";
import { fmt } from "../../core/format.js";
import { live, legend, workbenchLink } from "../common.js";
import { MAPS } from "../maps.js";
import { SearchFigure } from "../search-figure.js";
import { Stepper } from "../stepper.js";

/** @type {[string, string][]} */
export const TIES = [["fifo", "FIFO: first in first"], ["lifo", "LIFO: last in first"], ["high-g", "high G first"], ["low-g", "low G first"]];

/** Rows of the OPEN list shown. */
const ROWS = 8;

export class OpenSection extends SearchFigure {
  /** @param {HTMLElement} root */
  constructor(root) {
    super(root, MAPS.ties, "A* on a 20 by 12 map with few walls, with its OPEN list", { predict: true });
    this.tie = "fifo";
    this.select("tie-break", TIES, this.tie, (v) => {
      this.tie = v;
      this.use({ algorithm: "astar", tie: /** @type {any} */ (v) });
    }, "tie");
    this.numbers = "f";
    this.list = el("ol", { class: "open-list", "aria-label": "OPEN, lowest F first" });
    this.listNote = el("p", { class: "open-note" });
    this.side.prepend(
      legend([["open", "OPEN"], ["closed", "CLOSED"], ["current", "expanded last"]]),
      el("div", { class: "open-box" }, [el("h4", { text: "OPEN, lowest F first" }), this.list, this.listNote]),
    );
    const counts = el("table", { class: "tie-table" }, [el("caption", { text: "Cells expanded to reach G, by tie-break" })]);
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
    const open = s.openCells();
    const next = s.next();
    const minF = open.length ? open[0].f : null;
    const ties = open.filter((c) => c.f === minF).length;
    this.list.replaceChildren(
      ...open.slice(0, ROWS).map((c) =>
        el("li", { class: (c.cell === next ? "next " : "") + (c.f === minF ? "tied" : ""), "data-cell": `${c.x},${c.y}` }, [
          `(${c.x}, ${c.y})  F ${fmt(c.f, 2)}  G ${fmt(c.g, 0)}`,
          c.cell === next ? " ← next" : "",
        ]),
      ),
    );
    this.listNote.textContent = open.length > ROWS ? `… and ${open.length - ROWS} more.` : "";
    if (next !== null && ties > 1) {
      this.listNote.textContent += ` ${ties} cells share the lowest F = ${fmt(minF, 0)}: a tie. The tie-break decides which goes next.`;
    }
  }
}
