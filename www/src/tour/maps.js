// The tour's maps: seeded random maps (Grid.random, the same cells as the CLI's
// `plan --random WxH --rate R --seed N`), so every figure can be reproduced on the command line
// and opened in the workbench by a link. Each was picked with the CLI for what its section
// shows; tests/js/tour.test.mjs checks every claim again on the live figure.
import { wasm } from "../core/wasm.js";

/**
 * @typedef {{ x: number, y: number }} XY
 * @typedef {{ width: number, height: number, rate: number, seed: number, start: XY, goal: XY }} MapSpec
 */

/** @type {Record<string, MapSpec>} */
export const MAPS = {
  // §1: a small field to draw on.
  grid: { width: 12, height: 7, rate: 0.15, seed: 3, start: { x: 1, y: 3 }, goal: { x: 10, y: 3 } },
  // §2: BFS 172 expansions, A* 83 (fifo), path 22 (cosine-astar plan --random 20x12 --rate 0.2 --seed 1 --start 1,6 --goal 18,5).
  search: { width: 20, height: 12, rate: 0.2, seed: 1, start: { x: 1, y: 6 }, goal: { x: 18, y: 5 } },
  // §3 and §5: few walls, S and E on a diagonal: many ties (A*: fifo 82, lifo 51, high-g 26 expansions).
  ties: { width: 20, height: 12, rate: 0.1, seed: 2, start: { x: 1, y: 9 }, goal: { x: 18, y: 2 } },
  // §4: S and E movable; ω = 1 expands 62 cells against A*'s 71, ω = 64 gives a longer path (21 vs 19).
  cosine: { width: 20, height: 12, rate: 0.15, seed: 5, start: { x: 2, y: 8 }, goal: { x: 16, y: 3 } },
  // §6: strict improved A* filters one cell, the only way in, and reports no path; BFS and deferred find length 30.
  fail: { width: 20, height: 12, rate: 0.25, seed: 44, start: { x: 1, y: 6 }, goal: { x: 18, y: 5 } },
  // §7: opposite corners of a square map: the 60° filter never fires.
  corner: { width: 16, height: 16, rate: 0.2, seed: 1, start: { x: 0, y: 0 }, goal: { x: 15, y: 15 } },
  // §8: the exact model on a tiny map (BFS length 12).
  milp: { width: 8, height: 6, rate: 0.2, seed: 4, start: { x: 0, y: 1 }, goal: { x: 7, y: 4 } },
};

/**
 * The map of a spec, as a wasm Grid (the caller frees it).
 * @param {MapSpec} spec
 * @returns {wasm_bindgen.Grid}
 */
export function makeGrid(spec) {
  return wasm.Grid.random(spec.width, spec.height, spec.rate, spec.seed, spec.start.x, spec.start.y, spec.goal.x, spec.goal.y);
}

/**
 * The CLI command that plans on a spec's map.
 * @param {MapSpec} spec
 * @param {string} algo e.g. "improved --filter strict"
 */
export function cliCommand(spec, algo) {
  const { width, height, rate, seed, start, goal } = spec;
  return `cosine-astar plan --random ${width}x${height} --rate ${rate} --seed ${seed} --start ${start.x},${start.y} --goal ${goal.x},${goal.y} --algo ${algo}`;
}
