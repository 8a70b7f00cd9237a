// What the two wasm benchmarks share (wasm_vs_pathfindingjs.mjs in Node, browser_vs_pathfindingjs.mjs
// in Chromium), written once so that both time the same searches, natively with the same statistic;
// not a benchmark itself (tasks.sh bench runs benches/*.mjs only). `pfLength` and `randomProblems`
// run in the browser page too: they use nothing outside themselves, and the page gets their source.
import { execFileSync } from 'node:child_process';

/** The tie-breaks timed, with the label printed. */
export const VARIANTS = [['fifo', 'A* fifo (default)'], ['lifo', 'A* lifo']];

/** The 80×80 maps' obstacle rates. */
export const RATES = [0.10, 0.15, 0.20, 0.25, 0.30, 0.35];

/**
 * The maps (80×80 at every rate 4-connected, 512² 8-connected; start and goal in opposite
 * corners) and the cases, one per map and tie-break, `k * VARIANTS.length + v` for map k. `reps`
 * is the repetitions of a Node or native timing, `batches` the browser's batches.
 * @param {boolean} quick
 */
export function benchCases(quick) {
  const maps = [];
  for (const rate of RATES) {
    for (let i = 0; i < (quick ? 4 : 20); i++) {
      maps.push({ group: `80×80 ${Math.round(rate * 100)} % 4-conn`, width: 80, height: 80, rate, seed: 1000 + i,
        start: [0, 0], goal: [79, 79], neighborhood: 4, reps: quick ? 5 : 50, batches: quick ? 4 : 10 });
    }
  }
  for (let i = 0; i < (quick ? 1 : 3); i++) {
    maps.push({ group: '512×512 20 % 8-conn', width: 512, height: 512, rate: 0.2, seed: 7 + i,
      start: [0, 0], goal: [511, 511], neighborhood: 8, reps: quick ? 2 : 5, batches: quick ? 2 : 4 });
  }
  const cases = maps.flatMap((m) => VARIANTS.map(([tie, name]) => ({ ...m, variant: name,
    options: { algorithm: 'astar', neighborhood: m.neighborhood, tie } })));
  return { maps, cases };
}

/**
 * The native side of `cases` (`cargo run --release --example native_timings`: plan + run to the
 * end, the fastest of `reps` repetitions): one JSON object a case, in order.
 * @param {string} root the repository
 * @param {object[]} cases
 */
export function runNative(root, cases) {
  return execFileSync('cargo', ['run', '--quiet', '--release', '--example', 'native_timings'], {
    cwd: root, input: JSON.stringify(cases), maxBuffer: 1 << 26, stdio: ['pipe', 'pipe', 'inherit'],
  }).toString().trim().split('\n').map((l) => JSON.parse(l));
}

/**
 * The length of a PathFinding.js path ([x, y] pairs; a diagonal move costs √2), null for none.
 * @param {number[][]} path
 */
export function pfLength(path) {
  let len = 0;
  for (let i = 1; i < path.length; i++) {
    const dx = Math.abs(path[i][0] - path[i - 1][0]), dy = Math.abs(path[i][1] - path[i - 1][1]);
    len += dx && dy ? Math.SQRT2 : 1;
  }
  return path.length ? len : null;
}

/**
 * `n` problems [start, goal] between the free cells `free` ([x, y]), the same sequence for every
 * caller (a fixed linear congruential generator).
 * @param {number[][]} free
 * @param {number} n
 */
export function randomProblems(free, n) {
  let seed = 12345;
  const pick = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return free[seed % free.length]; };
  return Array.from({ length: n }, () => [pick(), pick()]);
}
