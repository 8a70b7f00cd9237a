// The stepping loop against run() alone, quicker than benches/wasm_vs_pathfindingjs.mjs: on
// 80×80 maps at 10–35 % obstacles (MAPS per rate, corner to corner, 4-connected A*), fifo and
// lifo ties, new Search + run() + free() against new Search + a stepOne() loop (reading the
// cell of each expansion from stepInfo(), as the page does) + free(), fastest of REPS each,
// after WARM_MS of warm-up. For builds side by side, run it once per build, in turn:
//
//   node benches/wasm_step.mjs [PKG_DIR]        (default www/pkg; env MAPS, REPS, WARM_MS)
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import vm from 'node:vm';
const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const pkgs = process.argv.length > 2 ? process.argv.slice(2, 3) : [join(root, 'www', 'pkg')];
const builds = pkgs.map((pkg) => {
  // One build per process, loaded as the page and benches/wasm_vs_pathfindingjs.mjs load it.
  const glue = readFileSync(join(pkg, 'cosine_astar.js'), 'utf8');
  vm.runInThisContext(`${glue}\n;globalThis.wasm_bindgen = wasm_bindgen;`, { filename: 'cosine_astar.js' });
  globalThis.wasm_bindgen.initSync({ module: readFileSync(join(pkg, 'cosine_astar_bg.wasm')) });
  return { pkg, w: globalThis.wasm_bindgen };
});
const rates = [0.10, 0.15, 0.20, 0.25, 0.30, 0.35];
const MAPS = Number(process.env.MAPS || 5), REPS = Number(process.env.REPS || 7);
const min = (xs) => Math.min(...xs);
function timeIt(reps, f) { f(); const t = []; for (let r = 0; r < reps; r++) { const t0 = performance.now(); f(); t.push((performance.now() - t0) * 1000); } return min(t); }
let sink = 0;
function runOnce(w, grid, o) { const s = new w.Search(grid, 0, 0, 79, 79, o); const r = s.run(); s.free(); return r; }
function stepOnce(w, grid, o) {
  const s = new w.Search(grid, 0, 0, 79, 79, o); let info = s.stepInfo(); let cells = 0;
  for (let kind; (kind = s.stepOne()) !== w.EventKind.None;) { if (!info.length) info = s.stepInfo(); if (kind === w.EventKind.Expand) cells += info[w.StepInfo.Cell]; }
  sink += cells; s.free();
}
// warm-up
for (const b of builds) {
  const g = b.w.Grid.random(80, 80, 0.2, 1000, 0, 0, 79, 79);
  const until = performance.now() + Number(process.env.WARM_MS || 3000);
  while (performance.now() < until) for (const tie of ['fifo', 'lifo']) { runOnce(b.w, g, { tie }); stepOnce(b.w, g, { tie }); }
  g.free();
}
for (const tie of ['fifo', 'lifo']) {
  const tot = builds.map(() => ({ run: 0, step: 0, inside: 0 }));
  for (const rate of rates) for (let i = 0; i < MAPS; i++) {
    builds.forEach((b, k) => {
      const g = b.w.Grid.random(80, 80, rate, 1000 + i, 0, 0, 79, 79);
      const o = { algorithm: 'astar', tie };
      const ins = [];
      tot[k].run += timeIt(REPS, () => { ins.push(runOnce(b.w, g, o).micros); });
      tot[k].inside += min(ins);
      tot[k].step += timeIt(REPS, () => stepOnce(b.w, g, o));
      g.free();
    });
  }
  builds.forEach((b, k) => console.log(`${tie} ${b.pkg}: run ${(tot[k].run / rates.length / MAPS).toFixed(1)} µs (inside ${(tot[k].inside / rates.length / MAPS).toFixed(1)}), step loop ${(tot[k].step / rates.length / MAPS).toFixed(1)} µs, step/run ${(tot[k].step / tot[k].run).toFixed(2)}`));
}
if (!(sink > 0)) throw new Error('the stepping loop read no cell');
