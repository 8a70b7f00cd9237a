// Search.openList through the page's real JS glue (www/pkg) in Node: the typed .d.ts, and
// the list's first entry is the cell the next expand event takes, for the page's planners.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import vm from "node:vm";
import { PKG_DIR } from "./helpers/browser.mjs";

vm.runInThisContext(`${readFileSync(join(PKG_DIR, "cosine_astar.js"), "utf8")}\n;globalThis.wasm_bindgen = wasm_bindgen;`,
  { filename: "cosine_astar.js" });
globalThis.wasm_bindgen.initSync({ module: readFileSync(join(PKG_DIR, "cosine_astar_bg.wasm")) });
const { Grid, Search } = globalThis.wasm_bindgen;

/** The keys an interface of the .d.ts declares, in order (its doc comments skipped). */
function declaredKeys(dts, name) {
  const body = dts.match(new RegExp(`export interface ${name} \\{([\\s\\S]*?)\\n    \\}`));
  assert.ok(body, `the .d.ts declares ${name}`);
  const code = body[1].replace(/\/\*\*[\s\S]*?\*\//g, "");
  return [...code.matchAll(/^\s*(\w+)\??:/gm)].map((m) => m[1]);
}

test("the .d.ts types openList and its entries with the keys the wasm sends", () => {
  const dts = readFileSync(join(PKG_DIR, "cosine_astar.d.ts"), "utf8");
  assert.match(dts, /openList\(limit\?: number \| null\): OpenList \| null;/);
  assert.match(dts, /export type OpenListEntry = OpenEntry;/);
  assert.match(dts, /tieKey: number \| null;/);
  // The types are generated from the Rust ones: what a call returns has exactly their keys.
  const grid = Grid.empty(6, 6);
  const s = new Search(grid, 0, 0, 5, 5, { algorithm: "improved", filter: "deferred", tie: "high-g" });
  s.step(3);
  const list = s.openList();
  assert.ok(list.entries.length > 0);
  assert.deepEqual(Object.keys(list), declaredKeys(dts, "OpenList"));
  assert.deepEqual(Object.keys(list.entries[0]), declaredKeys(dts, "OpenEntry"));
  s.free();
  grid.free();
});

test("openList's first entry is the next cell expanded, for every tie-break", () => {
  const grid = Grid.random(30, 20, 0.25, 4, 0, 0, 29, 19);
  for (const tie of ["fifo", "lifo", "high-g", "low-g"]) {
    for (const options of [{ algorithm: "improved", tie, filter: "deferred" }, { algorithm: "astar", tie, neighborhood: 8 }]) {
      const s = new Search(grid, 0, 0, 29, 19, options);
      let expansions = 0;
      for (;;) {
        const list = s.openList(5);
        assert.ok(list.entries.length <= 5);
        const { last, finished } = s.step(1);
        if (last.kind === "expand") {
          assert.equal(last.cell, list.entries[0].cell, JSON.stringify(options));
          assert.equal(last.f, list.entries[0].f);
          assert.equal(last.h, list.entries[0].h1);
          expansions++;
        }
        if (finished) break;
      }
      assert.ok(expansions > 10);
      s.free();
    }
  }
  const aco = new Search(grid, 0, 0, 29, 19, { algorithm: "aco" });
  assert.equal(aco.openList(), null);
});
