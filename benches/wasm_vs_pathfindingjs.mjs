// Our wasm A* against PathFinding.js's AStarFinder and against our native build, all in
// one run, on the same maps; and a search driven by step() one event at a time against run().
//
//   ./tasks.sh build && node benches/wasm_vs_pathfindingjs.mjs [--quick]
//
// Loads the page's build (www/pkg: wasm-pack --release --target no-modules, through wasm-opt),
// so it times the very .wasm the page ships. The native side is
// `cargo run --release --example native_timings`, fed the same cases on stdin.
//
// Maps: Grid.random (ChaCha8, identical natively and in wasm), start and goal in opposite
// corners kept free. 80×80 at obstacle rates 10–35 % 4-connected, and 512×512 8-connected
// (no corner cutting: PathFinding.js DiagonalMovement.OnlyWhenNoObstacles, octile H).
// Timing: each search is repeated after a warm-up and the fastest repetition is kept (the
// machine is shared, so slower repetitions measure other processes): 50 repetitions on 80×80
// (15 until 2026-12-15, too few for the fastest to settle: one case up to 40 % apart between runs), 5 on
// 512²; native runs before and after the JS side, a case keeping its faster run. A category's
// time is the sum over its maps. Ours = new Search + run() + free() as called from JS (the JS ↔ wasm
// crossing and the result object included). PathFinding.js = grid.clone() + findPath (it marks
// the grid, so a reused grid must be cloned; that is its documented use).
// Ours runs twice: with the default tie-break (fifo: the paper's stable OPEN, which on open
// maps expands the whole plateau of equal F) and with lifo (the newest of equal F first, which
// dives like PathFinding.js's heap does). Expansions are counted for every implementation
// (PathFinding.js: nodes it marked closed), so throughput can be read next to work done.
// Native = plan + run_to_end in Rust. Equal path lengths are checked for every map.

import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import vm from 'node:vm';
import { benchCases, pfLength, randomProblems, RATES, runNative, VARIANTS } from './lib/cases.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(join(root, 'package.json'));
const PF = require('pathfinding');
const quick = process.argv.includes('--quick');

// ---- our wasm, as the page loads it (classic script defining `wasm_bindgen`)
// COSINE_ASTAR_PKG=dir times another build (e.g. a copy of an older www/pkg) the same way.
const pkg = process.env.COSINE_ASTAR_PKG || join(root, 'www', 'pkg');
let glue;
try {
  glue = readFileSync(join(pkg, 'cosine_astar.js'), 'utf8');
} catch {
  console.error(`no ${pkg}/cosine_astar.js: run ./tasks.sh build first`);
  process.exit(1);
}
vm.runInThisContext(`${glue}\n;globalThis.wasm_bindgen = wasm_bindgen;`, { filename: 'cosine_astar.js' });
const wasmBytes = readFileSync(join(pkg, 'cosine_astar_bg.wasm'));
globalThis.wasm_bindgen.initSync({ module: wasmBytes });
const { Grid, Search, EventKind, StepInfo } = globalThis.wasm_bindgen;
const hasStepOne = typeof Search.prototype.stepOne === 'function';
let stepSink = 0; // keeps the stepping loops' reads alive

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
const min = (xs) => Math.min(...xs);
const sum = (xs) => xs.reduce((a, b) => a + b, 0);
const close = (a, b) => (a === null && b === null) || (a !== null && b !== null && Math.abs(a - b) < 1e-6);

function timeIt(reps, f) {
  f(); // warm-up
  const t = [];
  for (let r = 0; r < reps; r++) {
    const t0 = performance.now();
    f();
    t.push((performance.now() - t0) * 1000);
  }
  return min(t);
}

// ---- the cases: one per map and tie-break (benches/lib/cases.mjs, shared with the browser's)
const variants = VARIANTS, rates = RATES;
const { maps, cases } = benchCases(quick);

// ---- native, same cases, same statistic. It runs once before the JS side and once after it,
// and each case keeps the faster of the two, so that a change of the machine's load between
// the native run and the JS run does not land on one side only.
const native = runNative(root, cases);

// ---- wasm and PathFinding.js
// ---- warm-up: V8 compiles wasm with its baseline compiler (Liftoff) first and optimises hot
// functions with TurboFan in the background, which here takes seconds of searching: a search
// measured early runs partly on baseline code (in one process the same 80×80 search took 578
// µs the first hundred times, about 90 µs after 500, 62 µs after 2,300). The native side is
// compiled ahead of time, so every side is warmed first: ours (run and the stepping loop, 4-
// and 8-connected) and PathFinding.js, in turn, for WARM_MS of wall time each
// (COSINE_ASTAR_WARM_MS=0 times without the warm-up, as this benchmark did before).
const WARM_MS = process.env.COSINE_ASTAR_WARM_MS !== undefined ? Number(process.env.COSINE_ASTAR_WARM_MS) : quick ? 1500 : 3000;
const coldMicros = (() => {
  const g = Grid.random(80, 80, 0.2, 1, 0, 0, 79, 79);
  const s = new Search(g, 0, 0, 79, 79);
  const micros = s.run().micros;
  s.free();
  g.free();
  return micros;
})();
{
  const warmMaps = rates.map((rate) => Grid.random(80, 80, rate, 1000, 0, 0, 79, 79));
  const pfMaps = warmMaps.map((g) => new PF.Grid(80, 80, Array.from({ length: 80 }, (_, y) => Array.from({ length: 80 }, (_, x) => (g.isBlocked(x, y) ? 1 : 0)))));
  const pf4 = new PF.AStarFinder({ heuristic: PF.Heuristic.manhattan });
  const pf8 = new PF.AStarFinder({ diagonalMovement: PF.DiagonalMovement.OnlyWhenNoObstacles, heuristic: PF.Heuristic.octile });
  const ours = variants.flatMap(([tie]) => [4, 8].map((neighborhood) => ({ algorithm: 'astar', neighborhood, tie })));
  for (const side of ['ours', 'pf']) {
    const until = performance.now() + WARM_MS;
    while (performance.now() < until) {
      warmMaps.forEach((g, i) => {
        if (side === 'pf') {
          pf4.findPath(0, 0, 79, 79, pfMaps[i].clone());
          pf8.findPath(0, 0, 79, 79, pfMaps[i].clone());
          return;
        }
        for (const o of ours) {
          const s = new Search(g, 0, 0, 79, 79, o);
          s.run();
          s.reset();
          if (hasStepOne) while (s.stepOne() !== EventKind.None) { /* one event */ }
          else while (!s.step(1).finished) { /* one event */ }
          s.free();
        }
      });
    }
  }
  warmMaps.forEach((g) => g.free());
}

const rows = [];
let mismatches = 0;
maps.forEach((m, k) => {
  const grid = Grid.random(m.width, m.height, m.rate, m.seed, m.start[0], m.start[1], m.goal[0], m.goal[1]);
  const matrix = [];
  for (let y = 0; y < m.height; y++) {
    const row = new Array(m.width);
    for (let x = 0; x < m.width; x++) row[x] = grid.isBlocked(x, y) ? 1 : 0;
    matrix.push(row);
  }
  const pfGrid = new PF.Grid(m.width, m.height, matrix);
  const finder = m.neighborhood === 8
    ? new PF.AStarFinder({ diagonalMovement: PF.DiagonalMovement.OnlyWhenNoObstacles, heuristic: PF.Heuristic.octile })
    : new PF.AStarFinder({ heuristic: PF.Heuristic.manhattan });
  let pfPath, pfMarked;
  const pf = timeIt(m.reps, () => {
    pfMarked = pfGrid.clone();
    pfPath = finder.findPath(m.start[0], m.start[1], m.goal[0], m.goal[1], pfMarked);
  });
  let pfExpanded = 0;
  for (const row of pfMarked.nodes) for (const n of row) if (n.closed) pfExpanded++;
  const pfLen = pfLength(pfPath);
  variants.forEach((_, v) => {
    const c = cases[k * variants.length + v];
    const nat = native[k * variants.length + v];
    let ours;
    const inside = [];
    const wasm = timeIt(m.reps, () => {
      const s = new Search(grid, c.start[0], c.start[1], c.goal[0], c.goal[1], c.options);
      ours = s.run();
      inside.push(ours.micros);
      s.free();
    });
    const row = { group: m.group, variant: c.variant, small: m.width === 80, pf, wasm, inside: min(inside),
      native: nat.micros, expanded: ours.counters.expanded, pfExpanded };
    if (row.small) {
      // The same search driven one event at a time as the page does it (tour/stepper.js,
      // workbench/guide.js): stepOne() returns the event's kind, the cell of each expansion
      // is read from the stepInfo() view. A build without stepOne() (an older www/pkg via
      // COSINE_ASTAR_PKG) is timed as this benchmark did before: step(1) reading `finished`.
      row.step = timeIt(m.reps, () => {
        const s = new Search(grid, c.start[0], c.start[1], c.goal[0], c.goal[1], c.options);
        let cells = 0;
        if (hasStepOne) {
          let info = s.stepInfo();
          for (let kind; (kind = s.stepOne()) !== EventKind.None;) {
            if (!info.length) info = s.stepInfo();
            if (kind === EventKind.Expand) cells += info[StepInfo.Cell];
          }
        } else {
          while (!s.step(1).finished) { /* one event */ }
          cells = 1;
        }
        stepSink += cells;
        s.free();
      });
    }
    if (!close(ours.length, pfLen) || !close(ours.length, nat.length)) {
      mismatches++;
      console.error(`path length mismatch, ${m.group} seed ${m.seed} ${c.variant}: wasm ${ours.length}, PathFinding.js ${pfLen}, native ${nat.length}`);
    }
    rows.push(row);
  });
  grid.free();
});

// ---- native again: each case keeps its faster run
runNative(root, cases).forEach((again, i) => {
  rows[i].native = Math.min(rows[i].native, again.micros);
});

// ---- report
const f1 = (x) => x.toFixed(1), f2 = (x) => x.toFixed(2);
const t = (rs, k) => sum(rs.map((r) => r[k]));
console.log(`cosine-astar wasm (${wasmBytes.length} B .wasm from www/pkg, wasm-opt) vs PathFinding.js ${require('pathfinding/package.json').version} AStarFinder vs native (cargo --release), node ${process.version}, load average ${loadavg().map(f1).join(' ')}`);
console.log(`µs per search (fastest of the repetitions, averaged over maps); expansions per search; ratios: PF/wasm ≥ 10, wasm/native ≤ 1.3, step/run ≤ 3 are the goals; step = one event per call, ${hasStepOne ? 'stepOne() + stepInfo() as the page steps' : 'step(1).finished (this build has no stepOne())'} (${stepSink ? 'read' : 'none'})`);
console.log(['category', 'ours', 'maps', 'PF µs', 'wasm µs', 'native µs', 'PF exp', 'our exp', 'PF/wasm', 'PF/wasm per exp', 'wasm/native', 'inside/native', 'step/run'].join(' | '));
const groups = [...new Set(rows.map((r) => r.group))];
const line = (label, variant, rs) => {
  const n = rs.length;
  console.log([label, variant, n, f1(t(rs, 'pf') / n), f1(t(rs, 'wasm') / n), f1(t(rs, 'native') / n),
    Math.round(t(rs, 'pfExpanded') / n), Math.round(t(rs, 'expanded') / n),
    f2(t(rs, 'pf') / t(rs, 'wasm')),
    f2((t(rs, 'pf') / t(rs, 'pfExpanded')) / (t(rs, 'wasm') / t(rs, 'expanded'))),
    f2(t(rs, 'wasm') / t(rs, 'native')), f2(t(rs, 'inside') / t(rs, 'native')), rs[0].small ? f2(t(rs, 'step') / t(rs, 'wasm')) : '-'].join(' | '));
};
for (const [, variant] of variants) {
  for (const g of groups) line(g, variant, rows.filter((r) => r.group === g && r.variant === variant));
  line('all 80×80', variant, rows.filter((r) => r.small && r.variant === variant));
}
console.log(`path lengths: ${mismatches === 0 ? 'equal' : `${mismatches} MISMATCHES`} (wasm = PathFinding.js = native on ${rows.length} searches)`);
const small = rows.filter((r) => r.small);
console.log(`inside wasm (run().micros: no JS crossing, no result object) / native on 80×80: ${f2(t(small, 'inside') / t(small, 'native'))}`);
console.log(`every side warmed ${WARM_MS / 1000} s first; the very first search of this process (80×80 20 %, fifo, before the warm-up) took ${f1(coldMicros)} µs inside wasm`);
process.exitCode = mismatches ? 1 : 0;

// ---- many problems on one map, as the issue measured it: 2,000 problems between random free
// cells of an 80×80 map (the same for everyone), default options, on one map per obstacle
// rate 10–35 %. Ours twice: a new Search per problem (new Search + run() + free()) and one
// Search reused (setEndpoints + run(): a restart that costs what the last search touched).
// PathFinding.js: grid.clone() + findPath. Each variant runs every problem once per round;
// the fastest of 7 rounds (3 with --quick) is kept, the variants taking turns.
{
  const [W, H, N] = [80, 80, quick ? 300 : 2000];
  console.log(`\none 80×80 map per obstacle rate, ${N} problems between random free cells, default options (µs per problem, fastest of ${quick ? 3 : 7} rounds, the variants in turn):`);
  console.log(['map', 'PF µs', 'new Search µs', 'PF/new', 'reused µs', 'PF/reused', 'our exp', 'path lengths'].join(' | '));
  const totals = { pf: 0, fresh: 0, reused: 0 };
  for (const rate of rates) {
    const grid = Grid.random(W, H, rate, 1, 0, 0, W - 1, H - 1);
    const free = [];
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) if (!grid.isBlocked(x, y)) free.push([x, y]);
    const problems = randomProblems(free, N);
    const matrix = [];
    for (let y = 0; y < H; y++) matrix.push(Array.from({ length: W }, (_, x) => (grid.isBlocked(x, y) ? 1 : 0)));
    const pfGrid = new PF.Grid(W, H, matrix);
    const finder = new PF.AStarFinder({ heuristic: PF.Heuristic.manhattan });
    const lengths = { pf: [], fresh: [], reused: [] };
    let expanded = 0;
    // The three variants take turns, round after round (fastest of ROUNDS kept for each), so
    // that a busy spell of the shared machine falls on all of them.
    const ROUNDS = quick ? 3 : 7;
    const best = { pf: Infinity, fresh: Infinity, reused: Infinity };
    const timed = (k, f) => { const t0 = performance.now(); f(); best[k] = Math.min(best[k], (performance.now() - t0) * 1000 / N); };
    const one = new Search(grid, 0, 0, W - 1, H - 1);
    for (let r = 0; r < ROUNDS; r++) {
      timed('pf', () => {
        lengths.pf = problems.map(([s, g]) => pfLength(finder.findPath(s[0], s[1], g[0], g[1], pfGrid.clone())));
      });
      timed('fresh', () => {
        expanded = 0;
        lengths.fresh = problems.map(([s, g]) => {
          const search = new Search(grid, s[0], s[1], g[0], g[1]);
          const r = search.run();
          search.free();
          expanded += r.counters.expanded;
          return r.length;
        });
      });
      timed('reused', () => {
        lengths.reused = problems.map(([s, g]) => {
          one.setEndpoints(s[0], s[1], g[0], g[1]);
          return one.run().length;
        });
      });
    }
    const { pf, fresh, reused } = best;
    one.free();
    grid.free();
    const bad = problems.filter((_, i) => !close(lengths.pf[i], lengths.fresh[i]) || !close(lengths.pf[i], lengths.reused[i])).length;
    if (bad) process.exitCode = 1;
    totals.pf += pf; totals.fresh += fresh; totals.reused += reused;
    console.log([`${Math.round(rate * 100)} %`, f1(pf), f1(fresh), f2(pf / fresh), f1(reused), f2(pf / reused), Math.round(expanded / N),
      bad === 0 ? 'equal' : `${bad} MISMATCHES`].join(' | '));
  }
  console.log(['all', f1(totals.pf / rates.length), f1(totals.fresh / rates.length), f2(totals.pf / totals.fresh),
    f1(totals.reused / rates.length), f2(totals.pf / totals.reused), '', ''].join(' | '));
}
