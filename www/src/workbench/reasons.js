// The one-paragraph reasons behind claims the page makes, each shown next to its claim (a
// "Why?" disclosure), and the measured numbers the page quotes (docs/experiment.md).
import { el } from "../core/dom.js";

/** Why ω = 1 only reorders ties on a 4-connected grid (the planner settings, ω). */
export const OMEGA_TIES =
  "Why: on a 4-connected grid every move costs 1 and changes the Manhattan H by exactly 1, so G + H changes by 0 or 2 " +
  "from a cell to its neighbour: every F of a search has the parity of H(S), and two F values that differ, differ by at " +
  "least 2. The cosine term shifts F by −ω·cos θ, between −ω and ω; with ω = 1 two cells' shifts differ by at most 2, so " +
  "a cell of higher F can never overtake one of lower F (at most tie with it): only cells of equal F change order. That " +
  "is a tie-break: it changes which cells are expanded, never the path length. A larger ω can reorder cells of different " +
  "F, and the path can get longer (the Experiment's ω sweep in docs/experiment.md).";

/** Why the MILP's LP relaxation is integral (the Exact pane). */
export const LP_INTEGRAL =
  "Why: the model has one constraint per free cell (flow out − flow in = 1 at S, −1 at E, 0 elsewhere), and each " +
  "variable p_ij (the move i → j) appears in exactly two of them, with +1 at i and −1 at j. Its constraint matrix is the " +
  "node–arc incidence matrix of the grid's directed graph, which is totally unimodular: every square submatrix has " +
  "determinant 0, 1 or −1. With integer right-hand sides and bounds 0 ≤ p_ij ≤ 1, every vertex of the LP's polytope is " +
  "then integral (Cramer's rule), so the simplex method ends on a 0/1 path and branch and bound has nothing to branch on.";

/** The deferred filter's deviation, as measured (docs/experiment.md, random pairs, 80 × 80, 100 maps a rate). */
export const DEFERRED_DEVIATION = { rate: 0.35, mean: 0.0032, max: 0.193 };

/** Said wherever the deferred filter is offered. */
export const DEFERRED_NOTE =
  `Deferred is complete (a filtered cell waits and comes back when OPEN runs empty) but not always optimal: ` +
  `${(DEFERRED_DEVIATION.mean * 100).toFixed(2)} % mean deviation from the shortest path at ${DEFERRED_DEVIATION.rate * 100} % obstacles with random pairs ` +
  `(max ${(DEFERRED_DEVIATION.max * 100).toFixed(1)} %; docs/experiment.md).`;

/**
 * A "Why?" disclosure holding a reason paragraph.
 * @param {string} text
 * @param {string} [id]
 */
export function reason(text, id) {
  return el("details", { class: "reason", id }, [el("summary", { text: "Why?" }), el("p", { class: "help", text: text.replace(/^Why: /, "") })]);
}
