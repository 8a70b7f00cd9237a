// The wasm façade through its real JS glue (www/pkg, the page's no-modules build) in Node:
// thrown Errors, instances usable after them, the zero-copy view and when it must be re-taken,
// the StepChanges object, free(), and the typed .d.ts. The façade's logic is covered by
// tests/wasm.rs (wasm-pack test --node); this file covers what only the generated glue does.
import { test } from "node:test";
import assert from "node:assert/strict";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import vm from "node:vm";
import { fileUrl, launchBrowser, PKG_DIR } from "./helpers/browser.mjs";

// The page's classic script, run in this realm (node --test gives each file its own process).
function load() {
  vm.runInThisContext(`${readFileSync(join(PKG_DIR, "cosine_astar.js"), "utf8")}\n;globalThis.wasm_bindgen = wasm_bindgen;`,
    { filename: "cosine_astar.js" });
  globalThis.wasm_bindgen.initSync({ module: readFileSync(join(PKG_DIR, "cosine_astar_bg.wasm")) });
  return globalThis.wasm_bindgen;
}
const w = load();
const { Grid, Search } = w;

function throwsError(f, pattern) {
  assert.throws(f, (e) => e instanceof Error && pattern.test(e.message));
}

test("bad input throws a clear Error and leaves every instance usable", () => {
  const grid = Grid.random(20, 20, 0.2, 3, 0, 0, 19, 19);
  const s = new Search(grid, 0, 0, 19, 19);
  throwsError(() => Grid.empty(0, 4), /width must be an integer in 1\.\.=4096, got 0/);
  throwsError(() => Grid.empty("ten", 4), /width must be an integer.*NaN/);
  throwsError(() => Grid.fromMap("type octile\nheight 1\nwidth 2\nmap\n.x\n"), /^line 5: /);
  throwsError(() => new Search({}, 0, 0, 1, 1), /Grid/);
  throwsError(() => new Search(grid, 0, 0, 19, 19, { omega: NaN, algorithm: "improved" }), /`omega` must be a finite number, got NaN/);
  throwsError(() => new Search(grid, 0, 0, 19, 19, { tieBreak: "lifo" }), /unknown search option `tieBreak`/);
  throwsError(() => new Search(grid, 20, 0, 19, 19), /start \(20, 0\) is outside the 20×20 grid/);
  throwsError(() => s.step("many"), /step count must be an integer/);
  throwsError(() => s.step(-3), /step count/);
  throwsError(() => s.inspect(0, 20), /outside the 20×20 grid/);
  throwsError(() => s.image(), /browser only/);
  // Nothing above broke the instances.
  assert.equal(s.step().events, 1);
  assert.equal(s.run().found, true);
  assert.equal(grid.width, 20);
  s.free();
});

test("setEndpoints reuses a search: the same run as a new Search; bad endpoints throw and change nothing", () => {
  const grid = Grid.random(40, 30, 0.25, 9, 0, 0, 39, 29);
  grid.setBlocked(5, 20, false);
  grid.setBlocked(30, 3, false);
  const reused = new Search(grid, 0, 0, 39, 29);
  reused.run();
  const first = JSON.stringify(reused.path());
  throwsError(() => reused.setEndpoints(40, 0, 30, 3), /start \(40, 0\) is outside the 40×30 grid/);
  assert.equal(JSON.stringify(reused.path()), first);
  for (const [sx, sy, gx, gy] of [[5, 20, 30, 3], [30, 3, 5, 20], [0, 0, 39, 29]]) {
    reused.setEndpoints(sx, sy, gx, gy);
    assert.equal(reused.eventIndex, 0);
    const fresh = new Search(grid, sx, sy, gx, gy);
    const a = reused.run();
    const b = fresh.run();
    delete a.micros;
    delete b.micros;
    assert.deepEqual(a, b);
    assert.deepEqual([...reused.states()], [...fresh.states()]);
    assert.deepEqual([reused.start, reused.goal], [fresh.start, fresh.goal]);
    fresh.free();
  }
  reused.free();
});

test("a BigInt seed and the equal number give the same map", () => {
  assert.equal(Grid.random(30, 30, 0.3, 12n, 0, 0, 29, 29).toMap(), Grid.random(30, 30, 0.3, 12, 0, 0, 29, 29).toMap());
  throwsError(() => Grid.random(30, 30, 0.3, -1n, 0, 0, 29, 29), /seed/);
});

test("step() hands back one StepChanges object; JSON gives plain arrays", () => {
  const s = new Search(Grid.empty(6, 6), 0, 0, 5, 5, { algorithm: "astar", tie: "lifo" });
  const a = s.step();
  const b = s.step(2);
  assert.equal(a, b);
  assert.equal(b.events, 2);
  assert.deepEqual([...b.closed], [0]);
  const snap = JSON.parse(JSON.stringify(b));
  assert.ok(Array.isArray(snap.opened));
  assert.equal(snap.last.kind, "open");
  assert.equal(typeof s.describe(), "string");
  assert.match(s.describe(), /tie-break lifo/);
  s.free();
});

test("the states view is live, and must be re-taken after memory growth and reset", () => {
  const s = new Search(Grid.empty(64, 64), 0, 0, 63, 63, { algorithm: "bfs" });
  const view = s.states();
  assert.equal(view.length, 64 * 64);
  s.step(50);
  assert.equal(view[0], 3, "the start shows as closed without re-taking the view");
  // Allocating 16 MB in wasm grows its memory: the old view is detached (length 0).
  const big = Grid.empty(4096, 4096);
  assert.equal(view.length, 0);
  const again = s.states();
  assert.equal(again.length, 64 * 64);
  assert.equal(again[0], 3);
  const at50 = [...again];
  big.free();
  s.reset(); // rebuilds the planner: views taken before now point at freed memory
  const fresh = s.states();
  assert.equal(fresh[0], 0, "after reset() a re-taken view shows the start free again");
  assert.equal(s.seek(50), 50);
  assert.deepEqual([...s.states()], at50);
  s.free();
});

test("stepOne() returns the event's kind as a number; the stepInfo view is live and re-taken after memory growth", () => {
  const { EventKind, StepInfo } = w;
  assert.equal(EventKind.Expand, 2);
  assert.equal(EventKind[EventKind.Expand], "Expand");
  const grid = Grid.empty(6, 6);
  const s = new Search(grid, 0, 0, 5, 5, { algorithm: "astar", tie: "lifo" });
  const t = new Search(grid, 0, 0, 5, 5, { algorithm: "astar", tie: "lifo" });
  const info = s.stepInfo();
  assert.equal(info.length, StepInfo.Len);
  assert.deepEqual([...info], [0, EventKind.None, 0xFFFFFFFF, 0xFFFFFFFF, 0, 0]);
  // The same events as step(1), told through the number and the view.
  const names = Object.fromEntries(Object.entries(EventKind).filter(([, v]) => typeof v === "number")
    .map(([k, v]) => [v, k.replace(/[A-Z]/g, (c, i) => (i ? "-" : "") + c.toLowerCase())]));
  for (;;) {
    const ch = t.step(1);
    const kind = s.stepOne();
    if (!ch.events) { assert.equal(kind, EventKind.None); break; }
    assert.equal(names[kind], ch.last.kind);
    assert.equal(info[StepInfo.Kind], kind, "the view is live");
    assert.equal(info[StepInfo.Events], 1);
    assert.equal(info[StepInfo.Cell], ch.last.cell ?? 0xFFFFFFFF);
    assert.equal(info[StepInfo.Current], ch.current ?? 0xFFFFFFFF);
    assert.equal(info[StepInfo.Finished], ch.finished ? 1 : 0);
  }
  assert.equal(info[StepInfo.Finished], 1);
  assert.equal(info[StepInfo.Found], 2);
  assert.equal(info[StepInfo.Events], 0, "a call past the end does nothing");
  assert.deepEqual([...s.path()], [...t.path()]);
  // Extra arguments are ignored: stepOne() always does one event.
  s.reset();
  assert.equal(info[StepInfo.Kind], EventKind.None);
  assert.equal(s.stepOne(5), EventKind.Open);
  assert.equal(s.eventIndex, 1);
  // Allocating 16 MB grids in wasm grows its memory (once those freed by earlier tests are
  // used up): the old view is detached (length 0), a new one reads the same numbers.
  const bigs = [];
  while (info.length && bigs.length < 8) bigs.push(Grid.empty(4096, 4096));
  assert.equal(info.length, 0);
  assert.equal(s.stepInfo()[StepInfo.Kind], EventKind.Open);
  for (const b of bigs) b.free();
  s.free();
  t.free();
});

test("a freed object throws instead of crashing", () => {
  const grid = Grid.empty(4, 4);
  const s = new Search(grid, 0, 0, 3, 3);
  s.free();
  assert.throws(() => s.step());
  grid.free();
  assert.throws(() => new Search(grid, 0, 0, 3, 3));
  // The module still works.
  assert.equal(new Search(Grid.empty(4, 4), 0, 0, 3, 3).run().length, 6);
});

test("the .d.ts is typed", () => {
  const dts = readFileSync(join(PKG_DIR, "cosine_astar.d.ts"), "utf8");
  for (const sig of [
    "step(n?: number | null): StepChanges;",
    "run(): RunResult;",
    "inspect(x: number, y: number): CellInspection;",
    "counters(): SearchCounters;",
    "states(): Uint8Array;",
    "options?: SearchOptions | null",
    "export type SearchOptions = PlannerOptions;",
    "export interface PlannerOptions",
    "readonly last: SearchEvent | null;",
    "setBlocked(x: number, y: number, blocked: boolean | 0 | 1): void;",
  ]) {
    assert.ok(dts.includes(sig), `missing in the .d.ts: ${sig}`);
  }
});

// The keys an interface of the .d.ts declares (generated from the Rust types by tsify).
function declaredKeys(dts, name) {
  const m = dts.match(new RegExp(`export interface ${name} \\{([\\s\\S]*?)\\n\\s*\\}`));
  assert.ok(m, `no interface ${name} in the .d.ts`);
  const body = m[1].replace(/\/\*\*[\s\S]*?\*\//g, "");
  return [...body.matchAll(/^\s*(\w+)\??:/gm)].map((k) => k[1]).sort();
}

test("the .d.ts declares exactly the keys the results have", () => {
  const dts = readFileSync(join(PKG_DIR, "cosine_astar.d.ts"), "utf8");
  const s = new Search(Grid.empty(5, 5), 0, 0, 4, 4, { algorithm: "astar" });
  const changes = s.step(3);
  assert.deepEqual(Object.keys(changes.toJSON()).sort(), declaredKeys(dts, "StepRecord"));
  const run = s.run();
  assert.deepEqual(Object.keys(run).sort(), declaredKeys(dts, "RunResult"));
  assert.deepEqual(Object.keys(s.counters()).sort(), declaredKeys(dts, "SearchCounters"));
  assert.deepEqual(Object.keys(s.inspect(1, 1)).sort(), declaredKeys(dts, "CellInspection"));
  assert.deepEqual(Object.keys(s.options()).sort(), declaredKeys(dts, "PlannerOptions"));
  assert.deepEqual(Object.keys(s.options().aco).sort(), declaredKeys(dts, "AcoOptions"));
  assert.deepEqual(Object.keys(s.admissibility()).sort(), declaredKeys(dts, "Admissibility"));
  assert.equal(run.admissible, true);
  const aco = new Search(Grid.empty(5, 5), 0, 0, 4, 4, { algorithm: "aco" });
  assert.equal(aco.run().admissible, false);
  assert.match(aco.admissibility().reason, /no optimality guarantee/);
  aco.free();
  const milp = new Search(Grid.empty(3, 3), 0, 0, 2, 2, { algorithm: "milp" });
  assert.deepEqual(Object.keys(milp.milp()).sort(), declaredKeys(dts, "MilpSummary"));
  s.free();
  milp.free();
});

test("the hand-written experiment types have the keys the experiment gives", () => {
  const dts = readFileSync(join(PKG_DIR, "cosine_astar.d.ts"), "utf8");
  const exp = new w.Experiment({ size: 12, rates: [0.2], maps: 1, algorithms: ["bfs", "improved-strict"],
    sweep: { param: "omega", values: [1] }, minBatchUs: 0, batches: 1 });
  const config = exp.config();
  assert.deepEqual(Object.keys(config).sort(), declaredKeys(dts, "ExperimentConfig"));
  assert.deepEqual(Object.keys(config.sweep).sort(), declaredKeys(dts, "ExperimentSweep"));
  while (exp.step());
  const report = exp.report();
  assert.deepEqual(Object.keys(report).sort(), declaredKeys(dts, "ExperimentReport"));
  const row = report.rows.find((r) => r.omega !== undefined);
  assert.ok(row, "a sweep row has omega");
  assert.deepEqual([...Object.keys(row), "min_cos"].sort(), declaredKeys(dts, "ExperimentRow"));
  assert.deepEqual(Object.keys(report.details[0]).sort(), declaredKeys(dts, "ExperimentRowDetail"));
  assert.deepEqual(Object.keys(report.rates[0]).sort(), declaredKeys(dts, "ExperimentRateSummary"));
  // Every algorithm name the type lists is one the experiment takes.
  const names = dts.match(/algorithms\?: \(([^)]*)\)\[\]/)[1].match(/'[^']+'/g).map((n) => n.slice(1, -1));
  assert.ok(names.length >= 8);
  for (const name of names) new w.Experiment({ size: 12, rates: [0.2], maps: 1, algorithms: [name] }).free();
  exp.free();
});

test("an experiment names the maps where an algorithm failed, and draws any of them again exactly", () => {
  const dts = readFileSync(join(PKG_DIR, "cosine_astar.d.ts"), "utf8");
  // Random pairs at 35 %: the strict filter misses about half of the paths (docs/experiment.md).
  const exp = new w.Experiment({ size: 30, rates: [0.35], maps: 12, pairs: "random", seed: 3,
    algorithms: ["bfs", "improved-strict", "improved-deferred"], minBatchUs: 0, batches: 1 });
  while (exp.step());
  const failures = exp.failures();
  const report = exp.report();
  const k = report.rows.findIndex((r) => r.algorithm === "improved-strict");
  const strictFails = report.rows[k].maps - report.details[k].found;
  assert.ok(failures.length > 0, "some strict search failed");
  assert.equal(failures.length, strictFails, "one failure per map strict did not solve (BFS and deferred solve all)");
  assert.deepEqual(Object.keys(failures[0]).sort(), declaredKeys(dts, "ExperimentFailure"));
  for (const f of failures) {
    assert.equal(f.algorithm, "improved-strict");
    const m = exp.drawMap(f.rate, f.mapIndex);
    assert.deepEqual(Object.keys(m).sort(), declaredKeys(dts, "ExperimentMap"));
    assert.deepEqual([m.start, m.goal], [f.start, f.goal]);
    const g = Grid.fromMap(m.text);
    const run = (opts) => { const s = new Search(g, m.start.x, m.start.y, m.goal.x, m.goal.y, opts); const r = s.run(); s.free(); return r; };
    assert.equal(run({ algorithm: "bfs" }).length, m.bfsLength);
    assert.equal(run({ algorithm: "improved", filter: "strict" }).found, false, `map ${f.mapIndex}: strict fails again`);
    g.free();
  }
  throwsError(() => exp.drawMap(0.2, 0), /rate 0.2 is not one of this experiment's/);
  throwsError(() => exp.drawMap(0.35, 12), /map 12 is out of range/);
  exp.free();
});

test("setBlocked takes only booleans (or 0 and 1)", () => {
  const g = Grid.empty(4, 4);
  for (const bad of ["yes", {}, [], 2, undefined, null, "true"]) {
    throwsError(() => g.setBlocked(1, 1, bad), /setBlocked needs true or false \(or 1 or 0\)/);
    assert.equal(g.isBlocked(1, 1), false, `${JSON.stringify(bad)} changed the cell`);
  }
  g.setBlocked(1, 1, 1);
  assert.equal(g.isBlocked(1, 1), true);
  g.setBlocked(1, 1, false);
  g.setBlocked(2, 2, true);
  assert.equal(g.blockedCount(), 1);
  g.free();
});

test("options that are not a plain object of JSON data are refused, naming the key", () => {
  const g = Grid.empty(8, 8);
  class Options { constructor() { this.algorithm = "bfs"; } }
  for (const [opts, says] of [
    [new Map([["algorithm", "bfs"]]), /got a Map/],
    [new Date(), /got a Date/],
    [/astar/, /got a RegExp/],
    [new Options(), /got a Options/],
    [{ aco: [] }, /`aco`/],
    [{ aco: new Map() }, /`aco` must be a plain object/],
    [{ omega: () => 1 }, /`omega`/],
    [{ omega: undefined }, /search option `omega` is undefined: it needs a number \(default 1\)/],
    [{ algorithm: undefined }, /`algorithm` is undefined: it needs one of `bfs`/],
    [{ aco: { ants: "10" } }, /bad search option `aco.ants`/],
  ]) {
    throwsError(() => new Search(g, 0, 0, 7, 7, opts), says);
  }
  const s = new Search(g, 0, 0, 7, 7, Object.assign(Object.create(null), { algorithm: "bfs" }));
  assert.equal(s.run().found, true);
  s.free();
  // A plain object from another realm (a vm context, a worker's message) is plain too.
  const foreign = vm.runInNewContext("({ algorithm: 'bfs', aco: { ants: 3 } })");
  assert.notEqual(Object.getPrototypeOf(foreign), Object.prototype);
  const t = new Search(g, 0, 0, 7, 7, foreign);
  assert.equal(t.options().aco.ants, 3);
  t.free();
  throwsError(() => new Search(g, 0, 0, 7, 7, vm.runInNewContext("new Map()")), /got a Map/);
  g.free();
});

test("running out of wasm memory throws a clear Error and leaves every object usable and freeable", () => {
  const grid = Grid.empty(4096, 4096);
  const alive = [];
  let error;
  while (!error) {
    try {
      alive.push(new Search(grid, 0, 0, 4095, 4095, { algorithm: "bfs" }));
    } catch (e) {
      error = e;
    }
    assert.ok(alive.length < 64, "4 GB of wasm memory should be exhausted long before");
  }
  assert.ok(error instanceof Error);
  assert.match(error.message, /^out of memory: \d+ MB needed for the search/);
  assert.ok(alive.length >= 2, `only ${alive.length} searches fitted`);
  const last = alive[alive.length - 1];
  assert.equal(last.step(10).events, 10);
  for (const s of alive) s.free();
  const s = new Search(grid, 0, 0, 4095, 4095, { algorithm: "bfs" });
  assert.equal(s.step(100).events, 100);
  s.free();
  grid.free();
});

test("in a browser, image() and paint() give the Okabe-Ito pixels that putImageData draws", async () => {
  const tmp = mkdtempSync(join(tmpdir(), "cosine-astar-wasm-api-"));
  const browser = await launchBrowser();
  try {
    const html = join(tmp, "image.html");
    writeFileSync(html, `<!doctype html><canvas id="c" width="3" height="2"></canvas>
      <script src="${fileUrl(join(PKG_DIR, "cosine_astar.js"))}"></script>
      <script src="${fileUrl(join(PKG_DIR, "cosine_astar_wasm.js"))}"></script>
      <script>
        wasm_bindgen.initSync({ module: cosineAstarWasmBytes() });
        const { Grid, Search } = wasm_bindgen;
        const grid = Grid.empty(3, 2);
        grid.setBlocked(1, 1, true);
        const s = new Search(grid, 0, 0, 2, 1, { algorithm: "bfs" });
        s.run();
        const img = s.image();
        const ctx = document.getElementById("c").getContext("2d");
        ctx.putImageData(img, 0, 0);
        const own = new ImageData(3, 2);
        s.paint(own);
        window.result = {
          isImageData: img instanceof ImageData, width: img.width, height: img.height,
          drawn: Array.from(ctx.getImageData(0, 0, 3, 2).data),
          own: Array.from(own.data),
        };
      </script>`);
    const page = await browser.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(fileUrl(html));
    const r = await page.evaluate(() => window.result);
    assert.deepEqual(errors, []);
    assert.ok(r.isImageData);
    assert.deepEqual([r.width, r.height], [3, 2]);
    const px = (data, i) => data.slice(i * 4, i * 4 + 4);
    // The page's legend (www/js/palette.js): start bluish green, goal vermillion.
    assert.deepEqual(px(r.drawn, 0), [0x00, 0x9e, 0x73, 0xff], "start: bluish green");
    assert.deepEqual(px(r.drawn, 5), [0xd5, 0x5e, 0x00, 0xff], "goal: vermillion");
    assert.deepEqual(px(r.drawn, 4), [0x3a, 0x3a, 0x3a, 0xff], "blocked: dark grey");
    assert.deepEqual(px(r.drawn, 1), [0xe6, 0x9f, 0x00, 0xff], "path: orange");
    assert.deepEqual(r.own, r.drawn, "paint(imageData) fills the caller's ImageData with the same pixels");
    await page.close();
  } finally {
    await browser.close();
    rmSync(tmp, { recursive: true, force: true });
  }
});
