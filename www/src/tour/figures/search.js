// §2 Searching: BFS, Dijkstra and A* on the same map, an expansion at a time, with G, H or F
// on the cells; OPEN (the frontier) and CLOSED (the visited cells) named where they are seen.
import { el } from "../../core/dom.js";
import { live, legend, workbenchLink } from "../common.js";
import { MAPS } from "../maps.js";
import { SearchFigure } from "../search-figure.js";
import { Stepper } from "../stepper.js";

/** @type {[string, string][]} */
const ALGOS = [["bfs", "BFS"], ["dijkstra", "Dijkstra"], ["astar", "A*"]];

export class SearchSection extends SearchFigure {
  /** @param {HTMLElement} root */
  constructor(root) {
    super(root, MAPS.search, "BFS, Dijkstra or A* searching a 20 by 12 map", { predict: true, numbers: "g" });
    this.algo = "bfs";
    this.select("planner", ALGOS, this.algo, (v) => {
      this.algo = v;
      this.use({ algorithm: /** @type {any} */ (v), tie: "fifo" });
    }, "algo");
    this.select("numbers", [["g", "G (steps from S)"], ["h", "H (estimate to E)"], ["f", "F = G + H"], ["none", "none"]], "g", (v) => {
      this.numbers = /** @type {import("../search-figure.js").NumberKind} */ (v);
      this.redraw();
    }, "numbers");
    this.side.prepend(legend([["open", "OPEN: found, waiting"], ["closed", "CLOSED: expanded"], ["current", "expanded last"], ["path", "path"], ["blocked", "wall"]]));
    // The three planners once to the end, for the numbers in the text.
    for (const [a] of ALGOS) {
      const s = new Stepper(this.grid, this.start, this.goal, { algorithm: /** @type {any} */ (a), tie: "fifo" });
      live(`s2-${a}-expanded`, s.steps);
      if (a === "bfs") live("s2-length", s.length);
      s.free();
    }
    this.use({ algorithm: "bfs" });
    this.side.append(el("p", {}, [workbenchLink(this.spec, [{ algorithm: "bfs" }, { algorithm: "astar", tie: "fifo" }])]));
  }
}
