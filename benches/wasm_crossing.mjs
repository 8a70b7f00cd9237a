// What crossing the JS ↔ wasm boundary costs, for two builds side by side in one process:
// the page's www/pkg and a baseline build (e.g. a copy of www/pkg made before a change).
//
//   ./tasks.sh build && COSINE_ASTAR_BASELINE=/path/to/old/pkg node benches/wasm_crossing.mjs [--quick]
//
// Without a baseline it times www/pkg alone. Each build is loaded as the page loads it (the
// classic no-modules glue, here in a vm context of its own). The calls timed are those whose
// arguments or results cross as objects: new Search with an options object (read and checked
// on the Rust side) + free() on a 2×2 grid, run() of a finished 80×80 search (the result
// object with its path and counters, no search work), inspect(x, y), counters(), and step(1)
// with `last` read (one event object). Times are process CPU time (process.cpuUsage), which a
// shared machine disturbs far less than wall time; the calls alternate between the builds over
// several rounds and each keeps its fastest round. The ratio new / baseline is per call.

import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import vm from 'node:vm';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const quick = process.argv.includes('--quick');

function load(dir) {
  const ctx = vm.createContext({ TextDecoder, TextEncoder, WebAssembly, console, performance, FinalizationRegistry, WeakRef });
  vm.runInContext(`${readFileSync(join(dir, 'cosine_astar.js'), 'utf8')}\n;globalThis.wasm_bindgen = wasm_bindgen;`, ctx,
    { filename: join(dir, 'cosine_astar.js') });
  const bytes = readFileSync(join(dir, 'cosine_astar_bg.wasm'));
  ctx.wasmModule = new WebAssembly.Module(bytes);
  // The argument object is made inside the context: the glue checks its prototype.
  vm.runInContext('wasm_bindgen.initSync({ module: wasmModule })', ctx);
  const api = ctx.wasm_bindgen;
  const grid = api.Grid.random(80, 80, 0.2, 3, 0, 0, 79, 79);
  const finished = new api.Search(grid, 0, 0, 79, 79);
  finished.run();
  const stepping = new api.Search(api.Grid.empty(400, 400), 0, 0, 399, 399, { algorithm: 'improved', filter: 'deferred' });
  return { dir, size: bytes.length, api, small: api.Grid.empty(2, 2), finished, stepping };
}

const scale = quick ? 0.2 : 1;
const calls = {
  'new Search(grid, …, { algorithm, tie }) + free()': [5000, (b) => new b.api.Search(b.small, 0, 0, 1, 1, { algorithm: 'astar', tie: 'lifo' }).free()],
  'run() of a finished 80×80 search (result object)': [3000, (b) => b.finished.run()],
  'inspect(x, y)': [20000, (b, i) => b.finished.inspect(i % 80, 3)],
  'counters()': [20000, (b) => b.finished.counters()],
  'step(1).last': [20000, (b) => b.stepping.step(1).last],
};

const builds = [load(join(root, 'www', 'pkg'))];
if (process.env.COSINE_ASTAR_BASELINE) builds.push(load(process.env.COSINE_ASTAR_BASELINE));
const cpu = () => { const u = process.cpuUsage(); return u.user + u.system; };
const best = builds.map(() => ({}));
const rounds = quick ? 3 : 9;
for (let r = 0; r < rounds; r++) {
  for (const [name, [n0, f]] of Object.entries(calls)) {
    const n = Math.max(1, Math.round(n0 * scale));
    const order = r % 2 ? [...builds.keys()].reverse() : [...builds.keys()];
    for (const i of order) {
      const t0 = cpu();
      for (let k = 0; k < n; k++) f(builds[i], k);
      best[i][name] = Math.min(best[i][name] ?? Infinity, (cpu() - t0) / n);
    }
  }
}

console.log(`wasm crossing: µs of CPU per call, fastest of ${rounds} alternating rounds; node ${process.version}, load average ${loadavg().map((x) => x.toFixed(1)).join(' ')}`);
console.log(`new:      ${builds[0].dir} (${builds[0].size} B .wasm)`);
if (builds[1]) console.log(`baseline: ${builds[1].dir} (${builds[1].size} B .wasm)`);
console.log(['call', 'new', ...(builds[1] ? ['baseline', 'new / baseline'] : [])].join(' | '));
for (const name of Object.keys(calls)) {
  const cells = [name, best[0][name].toFixed(2)];
  if (builds[1]) cells.push(best[1][name].toFixed(2), (best[0][name] / best[1][name]).toFixed(2));
  console.log(cells.join(' | '));
}
