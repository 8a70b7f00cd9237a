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
// Timing: each search is repeated; per map the median time is taken, and a category's time
// is the sum of its maps' medians. Ours = new Search + run() + free() as called from JS
// (the JS ↔ wasm crossing and the result object included). PathFinding.js = grid.clone()
// + findPath (it marks the grid, so a reused grid must be cloned; that is its documented use).
// Native = plan + run_to_end in Rust. Equal path lengths are checked for every map.

import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import vm from 'node:vm';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(join(root, 'package.json'));
const PF = require('pathfinding');
const quick = process.argv.includes('--quick');

// ---- our wasm, as the page loads it (classic script defining `wasm_bindgen`)
const pkg = join(root, 'www', 'pkg');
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
const { Grid, Search } = globalThis.wasm_bindgen;

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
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
  return median(t);
}

// ---- the cases
const cases = [];
const rates = [0.10, 0.15, 0.20, 0.25, 0.30, 0.35];
const mapsPerRate = quick ? 4 : 20;
for (const rate of rates) {
  for (let i = 0; i < mapsPerRate; i++) {
    cases.push({ group: `80×80 ${Math.round(rate * 100)} % 4-conn`, width: 80, height: 80, rate, seed: 1000 + i,
      start: [0, 0], goal: [79, 79], options: { algorithm: 'astar', neighborhood: 4 }, reps: quick ? 5 : 15 });
  }
}
for (let i = 0; i < (quick ? 1 : 3); i++) {
  cases.push({ group: '512×512 20 % 8-conn', width: 512, height: 512, rate: 0.2, seed: 7 + i,
    start: [0, 0], goal: [511, 511], options: { algorithm: 'astar', neighborhood: 8 }, reps: quick ? 2 : 5 });
}

// ---- native, same cases, same statistic
const native = execFileSync('cargo', ['run', '--quiet', '--release', '--example', 'native_timings'], {
  cwd: root, input: JSON.stringify(cases), maxBuffer: 1 << 26, stdio: ['pipe', 'pipe', 'inherit'],
}).toString().trim().split('\n').map((l) => JSON.parse(l));

// ---- wasm and PathFinding.js
function pfLength(path) {
  let len = 0;
  for (let i = 1; i < path.length; i++) {
    const dx = Math.abs(path[i][0] - path[i - 1][0]), dy = Math.abs(path[i][1] - path[i - 1][1]);
    len += dx && dy ? Math.SQRT2 : 1;
  }
  return path.length ? len : null;
}

const rows = [];
let mismatches = 0;
cases.forEach((c, k) => {
  const grid = Grid.random(c.width, c.height, c.rate, c.seed, c.start[0], c.start[1], c.goal[0], c.goal[1]);
  const matrix = [];
  for (let y = 0; y < c.height; y++) {
    const row = new Array(c.width);
    for (let x = 0; x < c.width; x++) row[x] = grid.isBlocked(x, y) ? 1 : 0;
    matrix.push(row);
  }
  const pfGrid = new PF.Grid(c.width, c.height, matrix);
  const finder = c.options.neighborhood === 8
    ? new PF.AStarFinder({ diagonalMovement: PF.DiagonalMovement.OnlyWhenNoObstacles, heuristic: PF.Heuristic.octile })
    : new PF.AStarFinder({ heuristic: PF.Heuristic.manhattan });
  let ours, pfPath, inside = [];
  const wasmMicros = timeIt(c.reps, () => {
    const s = new Search(grid, c.start[0], c.start[1], c.goal[0], c.goal[1], c.options);
    ours = s.run();
    inside.push(ours.micros);
    s.free();
  });
  const pfMicros = timeIt(c.reps, () => {
    pfPath = finder.findPath(c.start[0], c.start[1], c.goal[0], c.goal[1], pfGrid.clone());
  });
  const row = { group: c.group, wasm: wasmMicros, inside: median(inside), pf: pfMicros, native: native[k].micros,
    events: ours.counters.events };
  if (c.width === 80) {
    // Driving the same search with step() one event at a time, reading `finished` each time.
    row.run = wasmMicros;
    row.step = timeIt(c.reps, () => {
      const s = new Search(grid, c.start[0], c.start[1], c.goal[0], c.goal[1], c.options);
      while (!s.step(1).finished) { /* one event */ }
      s.free();
    });
  }
  const lengths = [ours.length, pfLength(pfPath), native[k].length];
  if (!close(lengths[0], lengths[1]) || !close(lengths[0], lengths[2])) {
    mismatches++;
    console.error(`path length mismatch on ${c.group} seed ${c.seed}: wasm ${lengths[0]}, PathFinding.js ${lengths[1]}, native ${lengths[2]}`);
  }
  grid.free();
  rows.push(row);
});

// ---- report
const groups = [...new Set(rows.map((r) => r.group))];
const f1 = (x) => x.toFixed(1), f2 = (x) => x.toFixed(2);
console.log(`cosine-astar wasm (${wasmBytes.length} B .wasm from www/pkg) vs PathFinding.js ${require('pathfinding/package.json').version} vs native, node ${process.version}, load average ${loadavg().map(f1).join(' ')}`);
console.log('time per search in µs (sum over maps of per-map medians / maps); ratios > 1 mean ours is faster / the goal is met');
console.log(['category', 'maps', 'PF.js', 'wasm', 'native', 'PF/wasm (≥10)', 'wasm/native (≤1.5)', 'step/run (≤3)'].join(' | '));
const all = { pf: 0, wasm: 0, native: 0, run: 0, step: 0 };
for (const g of groups) {
  const rs = rows.filter((r) => r.group === g);
  const t = (k) => sum(rs.map((r) => r[k] ?? 0));
  for (const k of Object.keys(all)) all[k] += t(k);
  const n = rs.length;
  console.log([g, n, f1(t('pf') / n), f1(t('wasm') / n), f1(t('native') / n), f2(t('pf') / t('wasm')),
    f2(t('wasm') / t('native')), rs[0].step === undefined ? '-' : f2(t('step') / t('run'))].join(' | '));
}
const small = rows.filter((r) => r.width !== 512 && r.step !== undefined);
console.log(['all 80×80 (4-conn)', small.length, '', '', '',
  f2(sum(small.map((r) => r.pf)) / sum(small.map((r) => r.wasm))),
  f2(sum(small.map((r) => r.wasm)) / sum(small.map((r) => r.native))),
  f2(sum(small.map((r) => r.step)) / sum(small.map((r) => r.run)))].join(' | '));
console.log(`path lengths: ${mismatches === 0 ? 'equal on every map' : `${mismatches} MISMATCHES`} (${rows.length} maps)`);
console.log(`inside wasm (run().micros, no JS crossing) vs native on 80×80: ${f2(sum(small.map((r) => r.inside)) / sum(small.map((r) => r.native)))}×`);
process.exitCode = mismatches ? 1 : 0;
