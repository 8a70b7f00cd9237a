// run() and counters() build their results with a function made by `new Function`
// (src/wasm/built.rs). Where code generation from strings is refused (a Content-Security-Policy
// without 'unsafe-eval'), they must take the JSON route and give the very same objects, not
// throw EvalError. A vm context with `codeGeneration: { strings: false }` refuses `new Function`
// as such a policy does.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import vm from "node:vm";
import { PKG_DIR } from "./helpers/browser.mjs";

/** The page's classic script in a fresh realm; `evalAllowed` false refuses `new Function`. */
function load(evalAllowed) {
  const ctx = vm.createContext(
    { TextDecoder, TextEncoder, WebAssembly, console, performance, FinalizationRegistry, WeakRef },
    { codeGeneration: { strings: evalAllowed, wasm: true } },
  );
  ctx.globalThis = ctx;
  vm.runInContext(`${readFileSync(join(PKG_DIR, "cosine_astar.js"), "utf8")}\n;globalThis.wasm_bindgen = wasm_bindgen;`, ctx,
    { filename: "cosine_astar.js" });
  ctx.bytes = readFileSync(join(PKG_DIR, "cosine_astar_bg.wasm"));
  vm.runInContext("wasm_bindgen.initSync({ module: bytes })", ctx);
  return { ctx, w: ctx.wasm_bindgen };
}

/** A few searches through every result builder, as plain JSON-able data. */
function results(w) {
  const out = [];
  for (const [seed, algorithm, extra] of [[3, "astar", {}], [7, "improved", { filter: "strict" }], [11, "dijkstra", {}], [5, "improved", { filter: "deferred", neighborhood: 8 }]]) {
    const grid = w.Grid.random(40, 30, 0.3, seed, 0, 0, 39, 29);
    const s = new w.Search(grid, 0, 0, 39, 29, { algorithm, ...extra });
    s.step(25);
    const early = s.counters();
    const run = s.run();
    // The run's time is the one field two runs may not share.
    assert.equal(typeof run.micros, "number");
    delete run.micros;
    out.push(JSON.parse(JSON.stringify({ early, run, counters: s.counters() })));
    s.free();
    grid.free();
  }
  return out;
}

test("without `new Function` (as under a CSP without 'unsafe-eval') run() and counters() give the same objects by the JSON route", () => {
  const allowed = load(true);
  const refused = load(false);
  assert.throws(() => vm.runInContext("new Function('return 1')", refused.ctx), /Code generation from strings disallowed/);
  assert.equal(vm.runInContext("new Function('return 1')()", allowed.ctx), 1);
  const a = results(allowed.w);
  const b = results(refused.w);
  assert.deepEqual(b, a);
  // The runs did something: paths found, counters counted.
  // The runs did something: paths found (strict may fail: that is the point of it), counters counted.
  assert.ok(a.every((r) => r.run.counters.expanded > 0 && (r.early.events === 25 || r.early.finished)), JSON.stringify(a.map((r) => r.early)));
  assert.ok(a.filter((r) => r.run.found && r.run.path.length > 1).length >= 3, JSON.stringify(a.map((r) => r.run.found)));
});

test("without `new Function` the options are read by the Rust reader: the same options and the same refusals", () => {
  const allowed = load(true);
  const refused = load(false);
  // Each realm makes its own objects (a class, a Map, a Proxy of that realm).
  const cases = `[
    undefined, null, {}, { algorithm: "improved", omega: 2, tie: "lifo" }, { algorithm: "aco", aco: { ants: 3, seed: 5n } },
    { bogus: 1 }, { aco: { antz: 1 } }, { omega: NaN }, { omega: undefined }, { aco: [] }, { aco: new Map() },
    { omega: () => 1 }, { tie: 1 }, new (class Options {})(), "astar", [1],
    { s: "a\\ud800" }, { get tie() { throw new Error("no tie"); } },
    new Proxy({}, { ownKeys() { throw new TypeError("no keys"); } }),
    { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: { a: 1 } } } } } } } } } } } } } } } } },
    Object.assign(Object.create(null), { algorithm: "bfs" }),
  ]`;
  const read = ({ ctx, w }) => {
    const grid = w.Grid.empty(6, 6);
    const out = vm.runInContext(cases, ctx).map((o) => {
      try {
        const s = new w.Search(grid, 0, 0, 5, 5, o);
        const options = s.options();
        s.free();
        return { options };
      } catch (e) {
        return { error: e.message };
      }
    });
    grid.free();
    return JSON.parse(JSON.stringify(out, (_, v) => (typeof v === "bigint" ? `${v}n` : v)));
  };
  const a = read(allowed);
  assert.deepEqual(read(refused), a);
  assert.equal(a.filter((r) => r.error).length, 15, JSON.stringify(a));
});
