// Shared by the page tests (tests/js/page*.test.mjs): open www/index.html in headless
// chromium, wait until the page has drawn, read its state, and load the wasm in Node as an
// independent oracle (the same pkg files, no page code involved).
import { readFileSync, mkdirSync, existsSync } from "node:fs";
import { join } from "node:path";
import vm from "node:vm";
import { WWW_DIR, PKG_DIR, ROOT_DIR, fileUrl } from "./helpers/browser.mjs";

export const ARTIFACTS = join(ROOT_DIR, "test-artifacts");
export const PAGE_FILE_URL = fileUrl(WWW_DIR, "index.html");

/** Fails early with the build command when the wasm bundle is missing. */
export function requirePkg() {
  for (const f of ["cosine_astar.js", "cosine_astar_wasm.js"]) {
    if (!existsSync(join(PKG_DIR, f))) throw new Error(`${join(PKG_DIR, f)} is missing: run ./tasks.sh build first`);
  }
}

/** Every section the page shows on demand (www/src/workbench/disclosure.js PANEL_IDS). */
export const ALL_PANELS = ["planners", "map", "exact", "experiment"];
const withPanels = new WeakSet();

/**
 * Opens the page in a fresh context. Unless `firstVisit` is set, the context's local storage
 * starts as a returning user's who opened every settings section ({ panels: ALL_PANELS }, if
 * nothing else was kept), so the tests can reach the map, planner, Exact and Experiment
 * controls; such a visit opens on the default random map, not on the first lesson. With
 * `firstVisit`, the storage is left empty (unless `context` is given) and the page opens as a
 * first visit does.
 * Returns { page, context, errors } where errors collects console errors and page errors.
 */
export async function openPage(browser, url, { context, viewport = { width: 1366, height: 768 }, firstVisit = false } = {}) {
  const ctx = context || (await browser.newContext({ viewport }));
  if (!firstVisit && !withPanels.has(ctx)) {
    withPanels.add(ctx);
    await ctx.addInitScript(([key, panels]) => {
      try {
        if (!localStorage.getItem(key)) localStorage.setItem(key, JSON.stringify({ v: 1, panels }));
      } catch {
        // storage is off in this test: the page shows its defaults
      }
    }, ["cosine-astar.page.v1", ALL_PANELS]);
  }
  const page = await ctx.newPage();
  const errors = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push("console: " + m.text());
  });
  page.on("pageerror", (e) => errors.push("pageerror: " + String(e)));
  await page.goto(url);
  await settle(page);
  return { page, context: ctx, errors };
}

/**
 * Waits until the page has started, has no rebuild or redraw pending, and no search is
 * catching up with an edit. (waitForFunction does not wait for a promise the predicate
 * returns: the catch-up is polled a frame at a time.)
 */
export async function settle(page) {
  await page.waitForFunction(() => window.CA && window.CA.app && window.CA.app.model.grid, null, { timeout: 20000 });
  await page.waitForFunction(() => !CA.app.catchingUp && !CA.app.frozen, null, { timeout: 60000, polling: "raf" });
  await page.evaluate(
    () => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => ok(!CA.app.drawPending && !CA.app.rebuildPending && !CA.app.layoutPending)))),
  );
}

/** The counters shown in pane i, as text, keyed by counter name. */
export async function shownCounters(page, i) {
  return page.$$eval(`#pane-${i} [data-counter]`, (dds) => Object.fromEntries(dds.map((d) => [d.dataset.counter, d.textContent])));
}

/** A number out of a counter text ("1,234" → 1234). */
export const num = (s) => Number(String(s).replace(/[^0-9.\-]/g, ""));

/** The app's view of the map and panes, for checks. */
export async function pageState(page) {
  return page.evaluate(() => {
    const a = CA.app;
    return {
      mapText: a.model.toText(),
      start: a.model.start,
      goal: a.model.goal,
      t: a.timeline.t,
      total: a.timeline.total,
      panes: a.activePanes().map((p) => ({ opts: p.opts, events: p.eventIndex, total: p.total, counters: p.search ? p.search.counters() : null })),
    };
  });
}

/** Puts the page on a given map text (as if loaded from a file) and waits. */
export async function loadMapText(page, text, name = "test.map") {
  await page.setInputFiles("#load-map", { name, mimeType: "text/plain", buffer: Buffer.from(text) });
  await page.waitForFunction((n) => CA.app.model.source && CA.app.model.source.name === n, name);
  await settle(page);
}

/** Runs every pane to the end with the End key (whatever has the focus). */
export async function toEnd(page) {
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.keyboard.press("End");
  await settle(page);
}

/** Moves start and goal via their text fields. */
export async function setEndpoints(page, start, goal) {
  for (const [id, p] of [["#start-xy", start], ["#goal-xy", goal]]) {
    await page.fill(id, `${p.x}, ${p.y}`);
    await page.press(id, "Enter");
  }
  await settle(page);
}

/** Client (CSS pixel) coordinates of the centre of cell (x, y) on pane i's canvas. */
export async function cellPoint(page, i, x, y) {
  return page.evaluate(([i, x, y]) => {
    const r = CA.app.panes[i].renderer;
    const rect = r.canvas.getBoundingClientRect();
    const [px, py] = r.center(x, y);
    return { x: rect.left + (px * rect.width) / r.canvas.width, y: rect.top + (py * rect.height) / r.canvas.height };
  }, [i, x, y]);
}

/** Saves a screenshot into test-artifacts/. */
export async function screenshot(page, name) {
  mkdirSync(ARTIFACTS, { recursive: true });
  const path = join(ARTIFACTS, name);
  await page.screenshot({ path });
  return path;
}

/** Moving AI .map text from rows of "." and "@". */
export function mapText(rows) {
  return `type octile\nheight ${rows.length}\nwidth ${rows[0].length}\nmap\n${rows.join("\n")}\n`;
}

let oracle = null;
/**
 * The wasm API loaded in Node from www/pkg (the no-modules glue and the base64 bytes, run as
 * classic scripts in a vm context): { Grid, Search, version }.
 */
export function wasmInNode() {
  if (oracle) return oracle;
  requirePkg();
  const ctx = vm.createContext({ atob, TextDecoder, TextEncoder, WebAssembly, console, performance, Uint8Array, Uint8ClampedArray, FinalizationRegistry, WeakRef });
  ctx.self = ctx;
  ctx.globalThis = ctx;
  vm.runInContext(readFileSync(join(PKG_DIR, "cosine_astar.js"), "utf8") + "\n;globalThis.wasm_bindgen = wasm_bindgen;", ctx, { filename: "cosine_astar.js" });
  vm.runInContext(readFileSync(join(PKG_DIR, "cosine_astar_wasm.js"), "utf8"), ctx, { filename: "cosine_astar_wasm.js" });
  vm.runInContext("wasm_bindgen.initSync({ module: cosineAstarWasmBytes() })", ctx);
  oracle = ctx.wasm_bindgen;
  return oracle;
}
