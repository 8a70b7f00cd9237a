// The page builds its menus, inputs and checks from the wasm catalog (src/wasm/catalog.rs):
// what the controls offer and accept equals catalog(), read independently in Node from the
// same pkg files, and the catalog agrees with what the wasm planner itself accepts.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { launchBrowser, PKG_DIR } from "./helpers/browser.mjs";
import { PAGE_FILE_URL, requirePkg, openPage, settle, wasmInNode } from "./page_helpers.mjs";

let browser, raw, cat, api;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
  api = wasmInNode();
  raw = api.catalog();
  // The wasm runs in a vm context (another realm): compare a JSON copy.
  cat = JSON.parse(JSON.stringify(raw));
});
after(async () => {
  await browser?.close();
});

test("catalog() is plain data: every option, planner, palette entry and limit", () => {
  // Plain objects and arrays only (no Map, no undefined), so JSON carries all of it.
  const kinds = new Set();
  const walk = (v) => {
    kinds.add(v === null ? "null" : Object.prototype.toString.call(v));
    if (v && typeof v === "object") for (const x of Object.values(v)) walk(x);
  };
  walk(raw);
  assert.deepEqual([...kinds].sort(), ["[object Array]", "[object Boolean]", "[object Number]", "[object Object]", "[object String]", "null"]);
  assert.deepEqual(cat.algorithms.map((a) => a.name), ["bfs", "dijkstra", "astar", "cp-astar", "improved", "aco", "milp"]);
  assert.deepEqual(cat.palette.states.map((s) => s.name), ["free", "blocked", "open", "closed", "filtered", "path"]);
  assert.equal(cat.limits.milpMaxCells, 6400);
  assert.equal(cat.limits.maxSide, 4096);
  const keys = cat.options.map((o) => o.key);
  for (const a of cat.algorithms) for (const k of a.options) assert.ok(keys.includes(k), `${a.name} reads ${k}`);
  assert.deepEqual(cat.tieBreaks.map((t) => t.value), ["fifo", "lifo", "high-g", "low-g"]);
  assert.deepEqual(cat.filterModes.map((t) => t.value).sort(), ["deferred", "off", "strict"]);
});

/** The keys an interface of the .d.ts declares (its doc comments skipped), sorted. */
function declaredKeys(dts, name) {
  const m = dts.match(new RegExp(`export interface ${name} \\{([\\s\\S]*?)\\n\\s*\\}`));
  assert.ok(m, `no interface ${name} in the .d.ts`);
  const body = m[1].replace(/\/\*\*[\s\S]*?\*\//g, "");
  return [...body.matchAll(/^\s*(\w+)\??:/gm)].map((k) => k[1]).sort();
}

test("the .d.ts types catalog() with exactly the keys it returns (generated from catalog.rs)", () => {
  const dts = readFileSync(join(PKG_DIR, "cosine_astar.d.ts"), "utf8");
  assert.match(dts, /function catalog\(\): Catalog;/);
  const keys = (o) => Object.keys(o).sort();
  assert.deepEqual(keys(cat), declaredKeys(dts, "Catalog"));
  for (const o of cat.options) assert.deepEqual(keys(o), declaredKeys(dts, "CatalogOption"), o.key);
  for (const a of cat.algorithms) assert.deepEqual(keys(a), declaredKeys(dts, "CatalogAlgorithm"), a.name);
  for (const c of [...cat.tieBreaks, ...cat.filterModes, ...cat.heuristics]) assert.deepEqual(keys(c), declaredKeys(dts, "CatalogChoice"));
  assert.deepEqual(keys(cat.palette), declaredKeys(dts, "CatalogPalette"));
  assert.deepEqual(keys(cat.palette.states[0]), declaredKeys(dts, "CatalogStateColor"));
  assert.deepEqual(keys(cat.limits), declaredKeys(dts, "CatalogLimits"));
  assert.deepEqual(keys(cat.experiment), declaredKeys(dts, "CatalogExperiment"));
  assert.deepEqual(keys(cat.experiment.algorithms[0]), declaredKeys(dts, "CatalogExperimentAlgorithm"));
});

/** SearchOptions with one option set, as the page sends it. */
function withOption(o, value) {
  const opts = { algorithm: o.path[0] === "aco" ? "aco" : "improved" };
  if (o.path.length === 2) opts[o.path[0]] = { [o.path[1]]: value };
  else opts[o.path[0]] = value;
  return opts;
}

test("the wasm planner accepts every default and both ends of every range", () => {
  const grid = api.Grid.empty(8, 8);
  const accepts = (opts) => {
    try {
      new api.Search(grid, 0, 0, 7, 7, opts).free();
      return true;
    } catch {
      return false;
    }
  };
  for (const o of cat.options) {
    if (o.key === "heuristic" && o.default === "") continue; // "" is the page's "auto": no field
    assert.ok(accepts(withOption(o, o.default)), `${o.key} default ${o.default}`);
    if (o.kind === "number") {
      assert.ok(accepts(withOption(o, o.min)), `${o.key} min ${o.min}`);
      if (o.max !== null) assert.ok(accepts(withOption(o, o.max)), `${o.key} max ${o.max}`);
    }
    for (const c of o.choices || []) if (c.value !== "") assert.ok(accepts(withOption(o, c.value)), `${o.key} = ${c.value}`);
  }
  // Below the core's bounds the planner refuses.
  for (const [key, below] of [["omega", -0.1], ["minCos", -1.1], ["ants", 0], ["rho", -0.1]]) {
    assert.ok(!accepts(withOption(cat.options.find((o) => o.key === key), below)), `${key} ${below}`);
  }
  grid.free();
});

test("the planner controls are built from the catalog: menus, ranges, defaults, help", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  for (const i of [0, 1]) {
    const shown = await page.evaluate((i) => {
      const root = document.getElementById(`planner-${i}`);
      const algo = root.querySelector(`#p${i}-algorithm`);
      const inputs = {};
      for (const row of root.querySelectorAll(".opt")) {
        const key = [...row.classList].find((c) => c.startsWith("opt-")).slice(4);
        const input = row.querySelector("input, select");
        inputs[key] = {
          tag: input.tagName.toLowerCase(),
          type: input.type,
          min: input.getAttribute("min"),
          max: input.getAttribute("max"),
          step: input.getAttribute("step"),
          choices: input.tagName === "SELECT" ? [...input.options].map((o) => [o.value, o.textContent]) : null,
          label: row.querySelector("label span").textContent,
          help: row.querySelector(".help").textContent,
        };
      }
      return { planners: [...algo.options].map((o) => [o.value, o.textContent]), inputs };
    }, i);
    assert.deepEqual(shown.planners, cat.algorithms.filter((a) => a.inPanes).map((a) => [a.name, a.label]));
    assert.deepEqual(Object.keys(shown.inputs), cat.options.map((o) => o.key));
    for (const o of cat.options) {
      const s = shown.inputs[o.key];
      assert.equal(s.label, o.label, o.key);
      assert.equal(s.help, o.help, o.key);
      if (o.kind === "number") {
        assert.equal(s.type, "number", o.key);
        assert.equal(s.min, o.min === null ? null : String(o.min), `${o.key} min`);
        assert.equal(s.max, o.max === null ? null : String(o.max), `${o.key} max`);
        assert.equal(s.step, String(o.step), `${o.key} step`);
      } else if (o.kind === "select") {
        assert.deepEqual(s.choices, o.choices.map((c) => [String(c.value), c.label]), o.key);
      } else assert.equal(s.type, "checkbox", o.key);
    }
  }
  // A fresh page's options are the catalog's defaults (pane A: A*, pane B: improved A*).
  const opts = await page.evaluate(() => CA.app.panes.map((p) => p.opts));
  for (const o of cat.options) for (const p of opts) assert.equal(p[o.key], o.default, o.key);
  assert.deepEqual(errors, []);
  await context.close();
});

test("the page's checks use the catalog's ranges", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  // Pane A as ACO: one past the top of each bounded range is refused with the range named.
  await page.selectOption("#p0-algorithm", "aco");
  await settle(page);
  for (const key of ["ants", "iterations", "rho"]) {
    const o = cat.options.find((x) => x.key === key);
    await page.fill(`#p0-${key}`, String(o.max + (o.integer ? 1 : 0.5)));
    await page.dispatchEvent(`#p0-${key}`, "change");
    const msg = await page.textContent(".msg.error");
    assert.ok(msg.includes(`${o.short} must be`) && msg.includes(`to ${o.max}`), `${key}: ${msg}`);
    assert.equal(await page.getAttribute(`#p0-${key}`, "aria-invalid"), "true");
    await page.fill(`#p0-${key}`, String(o.default));
    await page.dispatchEvent(`#p0-${key}`, "change");
  }
  // The Exact pane's size limit is the catalog's: a map one cell over it is refused.
  const side = Math.floor(Math.sqrt(cat.limits.milpMaxCells));
  await page.fill("#map-width", String(side + 1));
  await page.fill("#map-height", String(side));
  await page.click("#new-map");
  await settle(page);
  await page.click("#exact-solve");
  await page.waitForFunction(() => document.getElementById("exact").dataset.state === "error");
  assert.match(await page.textContent("#exact-status"), new RegExp(`at most ${cat.limits.milpMaxCells} cells`));
  assert.match(await page.textContent("#exact-status"), new RegExp(`${side} × ${side}`));
  // The tie-breaks of the Experiment panel are the catalog's.
  const ties = await page.$$eval("#exp-tie option", (os) => os.map((o) => [o.value, o.textContent]));
  assert.deepEqual(ties, cat.tieBreaks.map((t) => [t.value, t.label]));
  const algos = await page.$$eval('input[name="exp-algo"]', (bs) => bs.map((b) => [b.value, b.checked]));
  assert.deepEqual(algos.map((a) => a[0]).sort(), cat.experiment.algorithms.map((a) => a.name).sort());
  for (const a of cat.experiment.algorithms) assert.equal(algos.find((x) => x[0] === a.name)[1], a.default, a.name);
  assert.deepEqual(errors, []);
  await context.close();
});
