// The cases of benches/wasm_vs_pathfindingjs.mjs timed where the page runs: in Chromium (the
// Debian build the browser tests drive), our wasm and PathFinding.js side by side in one page,
// with native (cargo --release) in the same run.
//
//   ./tasks.sh build && node benches/browser_vs_pathfindingjs.mjs [--quick]
//
// Node 20's V8 is older than the browser's; the wasm of the page is what users run, so this is
// the headline for the page, and wasm_vs_pathfindingjs.mjs the same comparison in Node.
// Timing: a page without cross-origin isolation rounds performance.now() to 0.1 ms, so each
// measurement is a batch of calls lasting about BATCH_MS, divided by its size; the fastest of
// the batches is kept (the machine is shared: slower batches measure other processes). Ours =
// new Search + run() + free(); PathFinding.js = grid.clone() + findPath; step = the same
// search driven by stepOne(), reading stepInfo()'s cell for each expansion, as the page steps.
// Native = plan + run_to_end (examples/native_timings.rs), the fastest of 50 repetitions on
// 80×80 and 5 on 512² as in wasm_vs_pathfindingjs.mjs, run before and after the browser, a case
// keeping its faster run. That is the fastest single call, where the browser's figures are the
// mean of the fastest batch, so wasm/native here leans against wasm.

import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { loadavg, tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { fileUrl, launchBrowser } from '../tests/js/helpers/browser.mjs';
import { benchCases, pfLength, randomProblems, runNative, VARIANTS } from './lib/cases.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const require = createRequire(join(root, 'package.json'));
const esbuild = require('esbuild');
const quick = process.argv.includes('--quick');
const pkg = process.env.COSINE_ASTAR_PKG || join(root, 'www', 'pkg');
const BATCH_MS = 6;
const WARM_MS = quick ? 1000 : 3000;

// ---- the cases and their native side (benches/lib/cases.mjs, shared with wasm_vs_pathfindingjs.mjs)
const variants = VARIANTS;
const { maps, cases } = benchCases(quick);
const native = runNative(root, cases);

// ---- the page: our build as the page loads it, PathFinding.js bundled for the browser
const dir = mkdtempSync(join(tmpdir(), 'cosine-astar-bench-'));
await esbuild.build({ entryPoints: [require.resolve('pathfinding')], bundle: true, format: 'iife',
  globalName: 'PF', outfile: join(dir, 'pathfinding.js'), logLevel: 'silent' });
writeFileSync(join(dir, 'bench.html'), `<!doctype html><meta charset="utf-8"><title>bench</title>
<script src="${fileUrl(pkg, 'cosine_astar.js')}"></script>
<script src="${fileUrl(pkg, 'cosine_astar_wasm.js')}"></script>
<script src="pathfinding.js"></script>`);
const browser = await launchBrowser();
const page = await browser.newPage();
page.on('pageerror', (e) => { console.error(`page error: ${e.message}`); process.exitCode = 1; });
await page.goto(fileUrl(dir, 'bench.html'));
// The helpers shared with the Node side, by their source (they use nothing outside themselves).
await page.addScriptTag({ content: `${pfLength}\n${randomProblems}` });
const version = await browser.version();
const pfVersion = JSON.parse(readFileSync(require.resolve('pathfinding/package.json'), 'utf8')).version;

// Everything the browser side does, defined once in the page.
await page.evaluate(({ BATCH_MS }) => {
  const bin = atob(COSINE_ASTAR_WASM_BASE64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  wasm_bindgen.initSync({ module: bytes });
  const { Grid, Search, EventKind, StepInfo } = wasm_bindgen;
  let sink = 0;
  // The fastest of `batches` batches of calls of `f`, in µs a call; a batch lasts about BATCH_MS.
  const fastest = (batches, f) => {
    let t0 = performance.now(), n = 0;
    do { f(); n++; } while (performance.now() - t0 < BATCH_MS / 3); // also the warm-up
    const size = Math.max(1, Math.round(n * 3));
    let best = Infinity;
    for (let b = 0; b < batches; b++) {
      t0 = performance.now();
      for (let k = 0; k < size; k++) f();
      best = Math.min(best, ((performance.now() - t0) * 1000) / size);
    }
    return best;
  };
  const finder = (nb) => nb === 8
    ? new PF.AStarFinder({ diagonalMovement: PF.DiagonalMovement.OnlyWhenNoObstacles, heuristic: PF.Heuristic.octile })
    : new PF.AStarFinder({ heuristic: PF.Heuristic.manhattan });
  const stepLoop = (grid, c) => {
    const s = new Search(grid, c.start[0], c.start[1], c.goal[0], c.goal[1], c.options);
    let info = s.stepInfo();
    for (let kind; (kind = s.stepOne()) !== EventKind.None;) {
      if (!info.length) info = s.stepInfo();
      if (kind === EventKind.Expand) sink += info[StepInfo.Cell];
    }
    s.free();
  };
  const searchOnce = (grid, c) => {
    const s = new Search(grid, c.start[0], c.start[1], c.goal[0], c.goal[1], c.options);
    const r = s.run();
    s.free();
    return r;
  };
  // Runs both sides for `ms` of wall time each, on one map of each kind, so that V8 has
  // optimised the hot functions before anything is timed.
  window.warm = (cases, ms) => {
    for (const c of cases) {
      const grid = Grid.random(c.width, c.height, c.rate, c.seed, c.start[0], c.start[1], c.goal[0], c.goal[1]);
      const pfGrid = new PF.Grid(c.width, c.height, Array.from({ length: c.height }, (_, y) =>
        Array.from({ length: c.width }, (_, x) => (grid.isBlocked(x, y) ? 1 : 0))));
      const f = finder(c.neighborhood);
      for (const side of ['ours', 'pf']) {
        const until = performance.now() + ms / cases.length / 2;
        while (performance.now() < until) {
          if (side === 'pf') f.findPath(c.start[0], c.start[1], c.goal[0], c.goal[1], pfGrid.clone());
          else { searchOnce(grid, c); if (c.width === 80) stepLoop(grid, c); }
        }
      }
      grid.free();
    }
  };
  // One map's cases (one per tie-break): PathFinding.js once, then each of ours.
  window.timeMap = (cs) => {
    const m = cs[0];
    const grid = Grid.random(m.width, m.height, m.rate, m.seed, m.start[0], m.start[1], m.goal[0], m.goal[1]);
    const pfGrid = new PF.Grid(m.width, m.height, Array.from({ length: m.height }, (_, y) =>
      Array.from({ length: m.width }, (_, x) => (grid.isBlocked(x, y) ? 1 : 0))));
    const f = finder(m.neighborhood);
    let pfPath = null;
    const pf = fastest(m.batches, () => { pfPath = f.findPath(m.start[0], m.start[1], m.goal[0], m.goal[1], pfGrid.clone()); });
    const rows = cs.map((c) => {
      const r = searchOnce(grid, c);
      const wasm = fastest(c.batches, () => searchOnce(grid, c));
      const step = c.width === 80 ? fastest(c.batches, () => stepLoop(grid, c)) : null;
      return { wasm, step, length: r.length, expanded: r.counters.expanded };
    });
    grid.free();
    return { pf, pfLength: pfLength(pfPath), rows, sink };
  };
  // As the last part of wasm_vs_pathfindingjs.mjs: `n` problems between random free cells of
  // one 80×80 map, default options; PathFinding.js, a new Search per problem and one Search
  // reused (setEndpoints), taking turns for `rounds` rounds, the fastest round of each kept.
  window.timeRandomProblems = (rate, n, rounds) => {
    const [W, H] = [80, 80];
    const grid = Grid.random(W, H, rate, 1, 0, 0, W - 1, H - 1);
    const free = [];
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) if (!grid.isBlocked(x, y)) free.push([x, y]);
    const problems = randomProblems(free, n);
    const pfGrid = new PF.Grid(W, H, Array.from({ length: H }, (_, y) => Array.from({ length: W }, (_, x) => (grid.isBlocked(x, y) ? 1 : 0))));
    const f = finder(4);
    const lengths = { pf: [], fresh: [], reused: [] };
    const best = { pf: Infinity, fresh: Infinity, reused: Infinity };
    const timed = (k, run) => { const t0 = performance.now(); run(); best[k] = Math.min(best[k], ((performance.now() - t0) * 1000) / n); };
    const one = new Search(grid, 0, 0, W - 1, H - 1);
    let expanded = 0;
    for (let r = 0; r < rounds; r++) {
      timed('pf', () => { lengths.pf = problems.map(([a, b]) => pfLength(f.findPath(a[0], a[1], b[0], b[1], pfGrid.clone()))); });
      timed('fresh', () => {
        expanded = 0;
        lengths.fresh = problems.map(([a, b]) => {
          const s = new Search(grid, a[0], a[1], b[0], b[1]);
          const x = s.run();
          s.free();
          expanded += x.counters.expanded;
          return x.length;
        });
      });
      timed('reused', () => {
        lengths.reused = problems.map(([a, b]) => { one.setEndpoints(a[0], a[1], b[0], b[1]); return one.run().length; });
      });
    }
    one.free();
    grid.free();
    const same = (a, b) => (a === null && b === null) || (a !== null && b !== null && Math.abs(a - b) < 1e-6);
    const bad = problems.filter((_, i) => !same(lengths.pf[i], lengths.fresh[i]) || !same(lengths.pf[i], lengths.reused[i])).length;
    return { ...best, expanded: expanded / n, bad };
  };
}, { BATCH_MS });

await page.evaluate(([cs, ms]) => window.warm(cs, ms), [[cases[0], cases[1], cases.at(-1)], WARM_MS]);
const rows = [];
let mismatches = 0;
const close = (a, b) => (a === null && b === null) || (a !== null && b !== null && Math.abs(a - b) < 1e-6);
for (let k = 0; k < maps.length; k++) {
  const cs = cases.slice(k * variants.length, (k + 1) * variants.length);
  const out = await page.evaluate((cs) => window.timeMap(cs), cs);
  out.rows.forEach((r, v) => {
    const c = cs[v], nat = native[k * variants.length + v];
    if (!close(r.length, out.pfLength) || !close(r.length, nat.length)) {
      mismatches++;
      console.error(`path length mismatch, ${c.group} seed ${c.seed} ${c.variant}: wasm ${r.length}, PathFinding.js ${out.pfLength}, native ${nat.length}`);
    }
    rows.push({ group: c.group, variant: c.variant, small: c.width === 80, pf: out.pf, wasm: r.wasm, step: r.step,
      native: nat.micros, expanded: r.expanded });
  });
}
const randomRows = [];
for (const rate of [0.10, 0.15, 0.20, 0.25, 0.30, 0.35]) {
  randomRows.push({ rate, ...(await page.evaluate(([rate, n, rounds]) => window.timeRandomProblems(rate, n, rounds), [rate, quick ? 300 : 2000, quick ? 3 : 7])) });
}
await browser.close();
rmSync(dir, { recursive: true, force: true });
runNative(root, cases).forEach((again, i) => { rows[i].native = Math.min(rows[i].native, again.micros); });

// ---- report
const sum = (xs) => xs.reduce((a, b) => a + b, 0);
const t = (rs, key) => sum(rs.map((r) => r[key]));
const f1 = (x) => x.toFixed(1), f2 = (x) => x.toFixed(2);
console.log(`cosine-astar wasm (www/pkg) vs PathFinding.js ${pfVersion} AStarFinder in ${version}, vs native (cargo --release); load average ${loadavg().map(f1).join(' ')}`);
console.log(`µs per search (fastest of the batches of calls, averaged over maps); ratios: PF/wasm ≥ 10, wasm/native ≤ 1.3, step/run ≤ 3 are the goals; step = stepOne() + stepInfo() as the page steps`);
console.log(['category', 'ours', 'maps', 'PF µs', 'wasm µs', 'native µs', 'our exp', 'PF/wasm', 'wasm/native', 'step/run'].join(' | '));
const groups = [...new Set(rows.map((r) => r.group))];
const line = (label, variant, rs) => {
  const n = rs.length;
  console.log([label, variant, n, f1(t(rs, 'pf') / n), f1(t(rs, 'wasm') / n), f1(t(rs, 'native') / n),
    Math.round(t(rs, 'expanded') / n), f2(t(rs, 'pf') / t(rs, 'wasm')), f2(t(rs, 'wasm') / t(rs, 'native')),
    rs[0].small ? f2(t(rs, 'step') / t(rs, 'wasm')) : '-'].join(' | '));
};
for (const [, variant] of variants) {
  for (const g of groups) line(g, variant, rows.filter((r) => r.group === g && r.variant === variant));
  line('all 80×80', variant, rows.filter((r) => r.small && r.variant === variant));
}
console.log(`path lengths: ${mismatches === 0 ? 'equal' : `${mismatches} MISMATCHES`} (wasm = PathFinding.js = native on ${rows.length} searches)`);
console.log(`\none 80×80 map per obstacle rate, ${quick ? 300 : 2000} problems between random free cells, default options, in the browser (µs per problem, fastest of ${quick ? 3 : 7} rounds, the variants in turn):`);
console.log(['map', 'PF µs', 'new Search µs', 'PF/new', 'reused µs', 'PF/reused', 'our exp', 'path lengths'].join(' | '));
for (const r of randomRows) {
  if (r.bad) mismatches++;
  console.log([`${Math.round(r.rate * 100)} %`, f1(r.pf), f1(r.fresh), f2(r.pf / r.fresh), f1(r.reused), f2(r.pf / r.reused),
    Math.round(r.expanded), r.bad === 0 ? 'equal' : `${r.bad} MISMATCHES`].join(' | '));
}
const all = (k) => sum(randomRows.map((r) => r[k]));
console.log(['all', f1(all('pf') / randomRows.length), f1(all('fresh') / randomRows.length), f2(all('pf') / all('fresh')),
  f1(all('reused') / randomRows.length), f2(all('pf') / all('reused')), '', ''].join(' | '));
if (mismatches) process.exitCode = 1;
