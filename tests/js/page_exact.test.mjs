// The "Exact (MILP)" pane: solved in a worker on file:// and over HTTP, its length equals
// BFS's, the page keeps painting and handling clicks through an 80×80 solve, and a map too
// big for the MILP gets a clear message.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser, serveDir, WWW_DIR } from "./helpers/browser.mjs";
import { PAGE_FILE_URL, requirePkg, openPage, settle, loadMapText, setEndpoints, toEnd, screenshot, mapText, wasmInNode } from "./page_helpers.mjs";

let browser, server;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
  server = await serveDir(WWW_DIR);
});
after(async () => {
  await browser?.close();
  await server?.close();
});

const ROWS = [
  "............",
  ".@@@@@@@@@@.",
  ".@........@.",
  ".@.@@@@@@.@.",
  ".@.@....@...",
  ".@.@.@@.@@@.",
  "...@..@.....",
  "@@@@@.@@@@@.",
];

async function solve(page) {
  await page.click("#exact-solve");
  await page.waitForFunction(() => ["done", "error"].includes(CA.app.exact.state), null, { timeout: 60000 });
  return page.evaluate(() => ({ state: CA.app.exact.state, mode: CA.app.exact.mode, result: CA.app.exact.result, status: document.getElementById("exact-status").textContent }));
}

for (const where of ["file", "http"]) {
  test(`MILP path length equals BFS on a small map, solved in a worker (${where}://)`, async () => {
    const url = where === "file" ? PAGE_FILE_URL : server.url + "index.html";
    const { page, context, errors } = await openPage(browser, url);
    await loadMapText(page, mapText(ROWS));
    await setEndpoints(page, { x: 0, y: 0 }, { x: 6, y: 4 });
    await toEnd(page);
    const r = await solve(page);
    assert.equal(r.state, "done", r.status);
    assert.equal(r.mode, "worker", "a Blob worker starts from this page");
    // The oracle: BFS in Node on the same map.
    const w = wasmInNode();
    const grid = w.Grid.fromMap(mapText(ROWS));
    const bfs = new w.Search(grid, 0, 0, 6, 4, { algorithm: "bfs" }).run();
    assert.equal(r.result.found, true);
    assert.equal(r.result.length, bfs.length);
    assert.equal(r.result.path.length, bfs.path.length);
    assert.equal(r.result.path[0], 0);
    assert.equal(r.result.path.at(-1), 4 * 12 + 6);
    assert.match(r.status, new RegExp(`Optimal path: length ${bfs.length}, solved in \\d+\\.\\d\\d s`));
    const facts = await page.$$eval("#exact-facts dd", (dds) => Object.fromEntries(dds.map((d) => [d.dataset.fact, d.textContent])));
    const free = ROWS.join("").split("").filter((c) => c === ".").length;
    assert.match(facts.constraints, new RegExp(`^${free} `), "one flow constraint per free cell");
    assert.match(facts.length, new RegExp(`= BFS ${bfs.length}`));
    assert.match(facts["solve time"], /in the worker/);
    assert.ok(await page.evaluate(() => CA.app.exact.overlayPath().length > 1), "its path is drawn over the panes");
    await screenshot(page, `exact-small-${where}.png`);
    // Editing the map drops the result (it was solved for the old map).
    await page.evaluate(() => CA.app.model.moveEndpoint("goal", 11, 7));
    await settle(page);
    assert.equal(await page.evaluate(() => CA.app.exact.state), "stale");
    assert.equal(await page.evaluate(() => CA.app.exact.overlayPath()), null);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test("the page paints and handles clicks while an 80×80 MILP solves", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  for (const [id, v] of [["#map-width", "80"], ["#map-height", "80"], ["#map-rate", "0.2"], ["#map-seed", "1"]]) await page.fill(id, v);
  await page.click("#new-map");
  await settle(page);
  await page.click("#exact-solve");
  const during = await page.evaluate(() => new Promise((ok) => {
    let frames = 0;
    const t0 = performance.now();
    const tick = () => {
      frames++;
      if (performance.now() - t0 < 500) requestAnimationFrame(tick);
      else ok({ frames, state: CA.app.exact.state });
    };
    requestAnimationFrame(tick);
  }));
  assert.equal(during.state, "solving", "still solving after 0.5 s (an 80×80 solve takes seconds)");
  // A solve on the main thread would block for seconds (at most 1–2 frames); a worker leaves the
  // page painting. The bound is low because a loaded 2-core machine paints few frames anyway.
  assert.ok(during.frames >= 3, `frames painted in 0.5 s of solving: ${during.frames}`);
  const before = await page.evaluate(() => CA.app.showCone);
  await page.click("#show-cone");
  const after = await page.evaluate(() => ({ cone: CA.app.showCone, state: CA.app.exact.state, elapsed: document.getElementById("exact-status").dataset.elapsed }));
  assert.equal(after.cone, !before, "a click is handled during the solve");
  assert.equal(after.state, "solving");
  assert.ok(Number(after.elapsed) > 0, "the elapsed time ticks");
  await screenshot(page, "exact-solving-80.png");
  await page.waitForFunction(() => CA.app.exact.state === "done", null, { timeout: 60000 });
  const r = await page.evaluate(() => ({ result: CA.app.exact.result, ref: CA.app.refs[4] }));
  assert.equal(r.result.length, r.ref.length, "80×80: MILP = BFS");
  console.log(`# 80×80 at 20 %, seed 1: MILP solve ${(r.result.ms / 1000).toFixed(2)} s in the worker (${r.result.info.variables} variables, ${r.result.info.constraints} constraints)`);
  await screenshot(page, "exact-done-80.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("a map beyond 80×80 gets a clear message from the MILP pane", async () => {
  const { page, context } = await openPage(browser, PAGE_FILE_URL);
  for (const [id, v] of [["#map-width", "100"], ["#map-height", "90"]]) await page.fill(id, v);
  await page.click("#new-map");
  await settle(page);
  const r = await solve(page);
  assert.equal(r.state, "error");
  assert.match(r.status, /Cannot solve exactly: .*at most 6400 cells \(80×80\); this 100×90 grid has 9000.*Make the map smaller/);
  assert.equal(r.result, null);
  await context.close();
});

test("without workers the MILP pane solves on the page's thread after painting its state, and says so", async () => {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  await context.addInitScript(() => { window.Worker = undefined; });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  await loadMapText(page, mapText(ROWS));
  await setEndpoints(page, { x: 0, y: 0 }, { x: 6, y: 4 });
  // The "solving" state is on screen before the blocking solve starts.
  const painted = await page.evaluate(() => new Promise((ok) => {
    document.getElementById("exact-solve").click();
    const shown = { state: CA.app.exact.state, text: document.getElementById("exact-status").textContent };
    requestAnimationFrame(() => ok({ ...shown, stillSolving: CA.app.exact.state === "solving" }));
  }));
  assert.equal(painted.state, "solving");
  assert.match(painted.text, /^Solving…/);
  assert.equal(painted.stillSolving, true, "the first frame after the click shows the solving state");
  await page.waitForFunction(() => CA.app.exact.state === "done", null, { timeout: 60000 });
  const r = await page.evaluate(() => ({ mode: CA.app.exact.mode, length: CA.app.exact.result.length, note: document.getElementById("exact-mode").textContent, ref: CA.app.refs[4].length }));
  assert.equal(r.mode, "main thread");
  assert.equal(r.length, r.ref);
  assert.match(r.note, /runs on the page's thread, so the page pauses until it ends/);
  assert.deepEqual(errors, []);
  await context.close();
});
