// End-to-end tests of the teaching page (www/index.html) in headless chromium: it loads from
// file:// and HTTP without console errors, its counters equal the wasm API's own run, step
// back is exact, editing walls changes the search, and the side-by-side view shows what the
// cosine filter does (and when strict improved A* fails). Screenshots go to test-artifacts/.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser, serveDir, WWW_DIR } from "./helpers/browser.mjs";
import {
  PAGE_FILE_URL, requirePkg, openPage, settle, shownCounters, num, pageState, loadMapText,
  setEndpoints, cellPoint, toEnd, screenshot, mapText, wasmInNode,
} from "./page_helpers.mjs";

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

test("the page loads from file:// with no console errors and draws both panes", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  assert.match(page.url(), /^file:\/\//);
  const st = await pageState(page);
  assert.equal(st.panes.length, 2);
  assert.deepEqual(st.panes.map((p) => p.opts.algorithm), ["astar", "improved"]);
  // Opens at the end of both searches: counters are numbers and a verdict is shown.
  for (const i of [0, 1]) {
    const c = await shownCounters(page, i);
    assert.ok(num(c.expanded) > 0, `pane ${i} expanded: ${c.expanded}`);
    assert.match(c.result, /path found|no path/);
  }
  // The tie-break of each pane is always on screen.
  assert.match(await page.textContent("#pane-0 .badge.tie"), /tie-break: FIFO/);
  assert.match(await page.textContent("#pane-1 .badge.tie"), /tie-break: FIFO/);
  assert.equal(await page.$$eval("#legend .legend-item", (l) => l.length) >= 9, true);
  await screenshot(page, "page-file-1366x768.png");
  // The debug readout measures redraws (the numbers themselves are benchmarked, not tested).
  await page.click("#debug summary");
  await page.click("#bench-draw");
  assert.match(await page.textContent("#debug-out"), /512² redraw.*median \d+\.\d+ ms/);
  assert.match(await page.textContent("#debug-out"), /cells→canvas A.*\d+\.\d+ ms/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("the page loads over HTTP with no console errors", async () => {
  const { page, context, errors } = await openPage(browser, server.url + "index.html");
  assert.match(page.url(), /^http:\/\/127\.0\.0\.1/);
  const c = await shownCounters(page, 0);
  assert.ok(num(c.expanded) > 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a search's counters in the page equal the wasm API's own run on the same map", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  // A 40×40 random map, 25 % obstacles, seed 7, via the form.
  await page.fill("#map-width", "40");
  await page.fill("#map-height", "40");
  await page.fill("#map-rate", "0.25");
  await page.fill("#map-seed", "7");
  await page.click("#new-map");
  await settle(page);
  await toEnd(page);
  const st = await pageState(page);
  const { Grid, Search } = wasmInNode();
  // The page's map is exactly Grid.random with the same recipe.
  const g = Grid.random(40, 40, 0.25, 7, st.start.x, st.start.y, st.goal.x, st.goal.y);
  assert.equal(g.toMap(), st.mapText);
  for (const i of [0, 1]) {
    const opts = st.panes[i].opts;
    const wasmOpts = { algorithm: opts.algorithm, neighborhood: opts.neighborhood, tie: opts.tie };
    if (opts.algorithm === "improved") Object.assign(wasmOpts, { omega: opts.omega, minCos: opts.minCos, cosine: opts.cosine, filter: opts.filter });
    const s = new Search(g, st.start.x, st.start.y, st.goal.x, st.goal.y, wasmOpts);
    const r = s.run();
    const shown = await shownCounters(page, i);
    assert.equal(num(shown.expanded), r.counters.expanded, `pane ${i} expanded`);
    assert.equal(num(shown.openSize), r.counters.openSize, `pane ${i} OPEN`);
    if (opts.algorithm === "improved") assert.equal(num(shown.filtered), r.counters.filtered, `pane ${i} filtered`);
    assert.equal(shown.result, r.found ? "path found" : "no path");
    if (r.found) assert.equal(num(shown.length), Math.round(r.length * 100) / 100);
    assert.equal(st.panes[i].total, r.counters.events, `pane ${i} events`);
    s.free();
  }
  g.free();
  assert.deepEqual(errors, []);
  await context.close();
});

test("every planner's counters in the page equal the wasm API's run with default options", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const { Grid, Search } = wasmInNode();
  const st0 = await pageState(page);
  const g = Grid.fromMap(st0.mapText);
  for (const algorithm of ["bfs", "dijkstra", "astar", "cp-astar", "improved", "aco"]) {
    await page.selectOption("#p0-algorithm", algorithm);
    await settle(page);
    await toEnd(page);
    // The page's defaults are the core's defaults: only the planner is named here.
    const s = new Search(g, st0.start.x, st0.start.y, st0.goal.x, st0.goal.y, { algorithm });
    const r = s.run();
    s.free();
    const shown = await shownCounters(page, 0);
    assert.equal(num(shown.expanded), r.counters.expanded, `${algorithm}: expanded`);
    assert.equal(shown.result, r.found ? "path found" : "no path", `${algorithm}: result`);
    if (r.found) assert.equal(num(shown.length), Math.round(r.length * 100) / 100, `${algorithm}: length`);
    assert.equal((await pageState(page)).panes[0].total, r.counters.events, `${algorithm}: events`);
  }
  assert.equal(await page.textContent("#pane-0 .c-expanded dt"), "ant moves");
  g.free();
  assert.deepEqual(errors, []);
  await context.close();
});

test("step back restores the previous counters and cell states exactly", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.click("#pb-reset");
  await settle(page);
  const snapshot = async () => ({
    t: await page.evaluate(() => CA.app.timeline.t),
    c0: await shownCounters(page, 0),
    c1: await shownCounters(page, 1),
    states: await page.evaluate(() => CA.app.panes.map((p) => Array.from(p.search.states()).join(""))),
    pseudo: await page.$$eval("#pseudo-code li.hl .ln", (l) => l.map((x) => x.textContent).join(",")),
    narration: await page.textContent("#event-line"),
    current: await page.evaluate(() => CA.app.panes.map((p) => p.currentCell())),
  });
  // Forward 37 events with the keyboard (Shift+→ is ten).
  await page.focus("body");
  for (let k = 0; k < 3; k++) await page.keyboard.press("Shift+ArrowRight");
  for (let k = 0; k < 7; k++) await page.keyboard.press("ArrowRight");
  await settle(page);
  const before = await snapshot();
  assert.equal(before.t, 37);
  await page.keyboard.press("ArrowRight");
  await settle(page);
  const ahead = await snapshot();
  assert.equal(ahead.t, 38);
  assert.notDeepEqual(ahead.states, before.states, "one event changes some cell");
  await page.keyboard.press("ArrowLeft");
  await settle(page);
  assert.deepEqual(await snapshot(), before);
  // The button and the scrubber agree with the keyboard.
  await page.click("#pb-step");
  await page.click("#pb-back");
  await settle(page);
  assert.deepEqual(await snapshot(), before);
  await page.$eval("#pb-scrub", (s) => { s.value = "37"; s.dispatchEvent(new Event("input")); });
  await settle(page);
  assert.deepEqual(await snapshot(), before);
  assert.deepEqual(errors, []);
  await context.close();
});

test("stepping by expansion lands on the followed pane's expansions, forwards and back", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.click("#pb-reset");
  await page.selectOption("#pb-unit", "expand");
  await page.focus("body");
  const at = () => page.evaluate(() => ({ t: CA.app.timeline.t, kind: CA.app.panes[1].last && CA.app.panes[1].last.kind, expanded: CA.app.panes[1].search.counters().expanded }));
  const seen = [];
  for (let k = 0; k < 5; k++) {
    await page.keyboard.press("ArrowRight");
    seen.push(await at());
  }
  assert.deepEqual(seen.map((s) => s.kind), ["expand", "expand", "expand", "expand", "expand"]);
  assert.deepEqual(seen.map((s) => s.expanded), [1, 2, 3, 4, 5]);
  // The sentence is written by the redraw that follows the key (an animation frame later).
  await settle(page);
  assert.match(await page.textContent("#event-line"), /^B: Event \d+: \(\d+, \d+\) has the lowest F in OPEN \([0-9.]+\)/);
  await page.keyboard.press("ArrowLeft");
  assert.deepEqual(await at(), seen[3]);
  await page.keyboard.press("ArrowLeft");
  assert.deepEqual(await at(), seen[2]);
  assert.deepEqual(errors, []);
  await context.close();
});

test("playing advances the search; space pauses it", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.click("#pb-reset");
  await page.$eval("#pb-speed", (s) => { s.value = "80"; s.dispatchEvent(new Event("input")); });
  await page.focus("body");
  await page.keyboard.press("Space");
  await page.waitForFunction(() => CA.app.timeline.t > 20);
  await page.keyboard.press("Space");
  // The key event may reach the page's handler after press() returns (a loaded machine):
  // wait for the pause itself, then read the time it stopped at.
  await page.waitForFunction(() => !CA.app.timeline.playing, null, { timeout: 5000 });
  const t = await page.evaluate(() => CA.app.timeline.t);
  await page.waitForTimeout(150);
  assert.equal(await page.evaluate(() => CA.app.timeline.t), t, "paused: time stands still");
  assert.deepEqual(errors, []);
  await context.close();
});

test("drawing a wall with the mouse changes the search", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  const before = await pageState(page);
  const c0 = await shownCounters(page, 0);
  // Draw a vertical wall across the middle, between start and goal, leaving the top open.
  const midX = Math.round((before.start.x + before.goal.x) / 2);
  const from = await cellPoint(page, 0, midX, 10);
  const to = await cellPoint(page, 0, midX, 47);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 6 });
  await page.mouse.up();
  await settle(page);
  const after = await pageState(page);
  const walls = await page.evaluate((x) => { let n = 0; for (let y = 0; y < CA.app.model.height; y++) n += CA.app.model.grid.isBlocked(x, y) ? 1 : 0; return n; }, midX);
  assert.equal(walls, 38, "the drag left no gaps");
  assert.notEqual(after.mapText, before.mapText);
  const c1 = await shownCounters(page, 0);
  assert.notEqual(c1.expanded, c0.expanded, "A* expands a different number of cells");
  assert.ok(num(c1.length) > num(c0.length), "the path goes around the wall");
  assert.match(await page.textContent("#map-info"), /edited/);
  await screenshot(page, "page-drawn-wall.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("walls, start and goal can be edited from the keyboard on a focused map", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  const before = await pageState(page);
  const c0 = await shownCounters(page, 0);
  const s = before.start;
  const [w, h] = await page.evaluate(() => [CA.app.model.width, CA.app.model.height]);
  // The cursor starts on S; → → then Enter walls the cell two to the right of it.
  await page.focus('canvas[data-pane="0"]');
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("Enter");
  await settle(page);
  const wx = Math.min(s.x + 2, w - 1);
  assert.equal(await page.evaluate(([x, y]) => CA.app.model.grid.isBlocked(x, y), [wx, s.y]), true);
  // The arrows moved the cursor, not the timeline; Enter again clears the wall.
  await page.keyboard.press("Enter");
  await settle(page);
  assert.equal(await page.evaluate(([x, y]) => CA.app.model.grid.isBlocked(x, y), [wx, s.y]), false);
  // G moves the goal to the cursor: a much shorter search.
  await page.keyboard.press("ArrowDown");
  await page.keyboard.press("g");
  await settle(page);
  const after = await pageState(page);
  assert.deepEqual(after.goal, { x: wx, y: Math.min(s.y + 1, h - 1) });
  const c1 = await shownCounters(page, 0);
  assert.ok(num(c1.expanded) < num(c0.expanded), `${c1.expanded} < ${c0.expanded}`);
  // Enter on an endpoint is refused with a message, and the map is unchanged.
  await page.keyboard.press("Enter");
  assert.match(await page.textContent("#messages"), /cannot become walls/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a tap on a touch screen draws and erases a wall with the Draw and Erase tools", async () => {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 }, hasTouch: true });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  // (With the Toggle tool a tap inspects the cell: tests/js/page_phone.test.mjs.)
  await page.check('input[name="tool"][value="draw"]');
  const p = await cellPoint(page, 1, 5, 5);
  await page.touchscreen.tap(p.x, p.y);
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.model.grid.isBlocked(5, 5)), true);
  await page.check('input[name="tool"][value="erase"]');
  await page.touchscreen.tap(p.x, p.y);
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.model.grid.isBlocked(5, 5)), false);
  // The canvas describes itself for screen readers.
  assert.match(await page.getAttribute("#pane-1 canvas", "aria-label"), /Map of pane B, Improved A\*: event \d+ of \d+, \d+ expanded/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("dragging the start marker moves the start", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  const { start } = await pageState(page);
  const a = await cellPoint(page, 1, start.x, start.y);
  const b = await cellPoint(page, 1, start.x + 3, start.y - 2);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 4 });
  await page.mouse.up();
  await settle(page);
  const st = await pageState(page);
  assert.deepEqual(st.start, { x: start.x + 3, y: start.y - 2 });
  assert.equal(await page.inputValue("#start-xy"), `${start.x + 3}, ${start.y - 2}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test("side by side on an open map, improved A* expands fewer cells than plain A*", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.fill("#map-width", "48");
  await page.fill("#map-height", "48");
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  await toEnd(page);
  const st = await pageState(page);
  // Start and goal are not at opposite corners, so the 60° cone cuts the map.
  assert.ok(!(st.start.x === 0 && st.goal.x === 47));
  const a = await shownCounters(page, 0), b = await shownCounters(page, 1);
  assert.match(await page.textContent("#pane-0 .pane-title"), /A\*/);
  assert.match(await page.textContent("#pane-1 .pane-title"), /Improved A\*/);
  assert.ok(num(b.expanded) < num(a.expanded), `improved ${b.expanded} < plain ${a.expanded}`);
  assert.equal(a.deviation, "optimal");
  assert.equal(b.result, "path found");
  const pct = Math.round((100 * (num(b.expanded) - num(a.expanded))) / num(a.expanded));
  assert.equal(await page.textContent("#compare-line"), `B expanded ${b.expanded} cells, A ${a.expanded} (−${-pct} %) · same path length.`);
  await screenshot(page, "page-side-by-side-open.png");
  // Half-way through, the difference is visible too: fewer closed cells in B.
  await page.$eval("#pb-scrub", (s) => { s.value = String(Math.floor(Number(s.max) / 3)); s.dispatchEvent(new Event("input")); });
  await settle(page);
  const closed = await page.evaluate(() => CA.app.panes.map((p) => Array.from(p.search.states()).filter((v) => v === 3).length));
  assert.ok(closed[1] < closed[0], `closed ${closed}`);
  await screenshot(page, "page-side-by-side-midway.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("strict improved A* failing where BFS finds a path is shown prominently", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  // A wall between S and G whose only gap is far outside the 60° cone.
  const rows = [];
  for (let y = 0; y < 31; y++) {
    let r = "";
    for (let x = 0; x < 31; x++) r += x === 15 && y > 0 ? "@" : ".";
    rows.push(r);
  }
  await loadMapText(page, mapText(rows), "gap-at-top.map");
  await setEndpoints(page, { x: 5, y: 28 }, { x: 25, y: 28 });
  await toEnd(page);
  const b = await shownCounters(page, 1);
  assert.equal(b.result, "no path");
  const callout = page.locator("#pane-1 .callout.fail");
  assert.equal(await callout.isVisible(), true);
  assert.match(await callout.textContent(), /No path found — but one exists/);
  assert.match(await callout.textContent(), /incomplete/);
  const a = await shownCounters(page, 0);
  assert.equal(a.result, "path found");
  // Deferred keeps the search complete.
  await page.selectOption("#p1-filter", "deferred");
  await settle(page);
  await toEnd(page);
  assert.equal((await shownCounters(page, 1)).result, "path found");
  await page.selectOption("#p1-filter", "strict");
  await settle(page);
  await toEnd(page);
  await screenshot(page, "page-strict-failure.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("the lessons set up what they say", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const lesson = async (id) => {
    await page.click(`#lesson-${id}`);
    await settle(page);
    assert.equal(await page.evaluate(() => CA.app.timeline.t), 0, `${id} starts at event 0`);
    await toEnd(page);
    return [await shownCounters(page, 0), await shownCounters(page, 1)];
  };
  let [a, b] = await lesson("open");
  assert.ok(num(b.expanded) < num(a.expanded));
  [a, b] = await lesson("gap");
  assert.equal(a.result, "path found");
  assert.equal(b.result, "no path");
  assert.equal(await page.isVisible("#pane-1 .callout.fail"), true);
  [a, b] = await lesson("deferred");
  assert.equal(a.result, "no path");
  assert.equal(b.result, "path found");
  [a, b] = await lesson("tie");
  assert.match(await page.textContent("#pane-0 .badge.tie"), /high G first/);
  assert.ok(num(a.expanded) < num(b.expanded), `high-G A* ${a.expanded} < improved ${b.expanded}`);
  [a, b] = await lesson("corners");
  assert.equal(b.filtered, "0");
  assert.match(await page.textContent("#pane-1 .callout"), /The filter never fired/);
  await screenshot(page, "page-lesson-corners.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("hovering a filtered cell explains why it was filtered", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  await toEnd(page);
  const cell = await page.evaluate(() => {
    const s = CA.app.panes[1].search.states(), w = CA.app.model.width;
    const i = s.indexOf(4);
    return i < 0 ? null : { x: i % w, y: Math.floor(i / w) };
  });
  assert.ok(cell, "the filter fired on this placement");
  const p = await cellPoint(page, 1, cell.x, cell.y);
  await page.mouse.move(p.x, p.y);
  await settle(page);
  const text = await page.textContent("#inspector-body");
  assert.match(text, new RegExp(`\\(${cell.x}, ${cell.y}\\)`));
  assert.match(text, /cos θ = [-0-9.]+ < c_min = 0\.5/);
  assert.match(text, /outside the cone/);
  assert.match(text, /ω·cos θ/);
  await screenshot(page, "page-inspector.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("large-type mode for a projector", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.check("#large-type");
  await settle(page);
  const size = await page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
  assert.equal(size, 20);
  await page.$eval("#pb-scrub", (s) => { s.value = String(Math.floor(Number(s.max) / 2)); s.dispatchEvent(new Event("input")); });
  await settle(page);
  await screenshot(page, "page-large-type-1366x768.png");
  await page.setViewportSize({ width: 1920, height: 1080 });
  await settle(page);
  await screenshot(page, "page-large-type-1920x1080.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("the panes' pixels are painted in Rust with the legend's colours", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const r = await page.evaluate(() => {
    // The legend's swatch colour of each cell state, as the page shows it.
    const legend = {};
    for (const sw of document.querySelectorAll("#legend .swatch")) {
      const role = [...sw.classList].find((c) => c.startsWith("swatch-")).slice(7);
      legend[role] = sw.style.getPropertyValue("--c").trim().toLowerCase();
    }
    // One cell in each state: a search on a small map stopped half-way, painted in Rust.
    const grid = CA.wasm.Grid.random(16, 16, 0.25, 3, 0, 0, 15, 15);
    const s = new CA.wasm.Search(grid, 0, 0, 15, 15, { algorithm: "improved", filter: "strict" });
    s.seek(40);
    const img = new ImageData(16, 16);
    s.paint(img);
    const d = img.data;
    const hex = (i) => "#" + [d[4 * i], d[4 * i + 1], d[4 * i + 2]].map((c) => c.toString(16).padStart(2, "0")).join("");
    const names = ["free", "blocked", "open", "closed", "filtered", "path"];
    const states = s.states();
    const bad = [];
    for (let i = 0; i < states.length; i++) {
      if (i === 0 || i === 255) continue; // S and G: their own colours
      const want = legend[names[states[i]]];
      if (hex(i) !== want) bad.push([i, names[states[i]], hex(i), want]);
    }
    const seen = [...new Set(Array.from(states))].sort();
    const out = { bad, seen, start: hex(0), goal: hex(255), legendStart: legend.start, legendGoal: legend.goal };
    s.free();
    grid.free();
    return out;
  });
  // The panes draw through the Rust path: count its calls over one redraw.
  const calls = await page.evaluate(() => new Promise((ok) => {
    const R = CA.Renderer.prototype, n = { rust: 0 };
    const rust = R.drawSearch;
    R.drawSearch = function (...a) { n.rust++; return rust.apply(this, a); };
    CA.app.requestDraw();
    requestAnimationFrame(() => requestAnimationFrame(() => { R.drawSearch = rust; ok(n); }));
  }));
  assert.deepEqual(calls, { rust: 2 });
  assert.deepEqual(r.bad, []);
  assert.ok(r.seen.length >= 4, `states seen: ${r.seen}`);
  assert.equal(r.start.toUpperCase(), "#009E73");
  assert.equal(r.goal.toUpperCase(), "#D55E00");
  assert.equal(r.legendStart, r.start);
  assert.equal(r.legendGoal, r.goal);
  assert.deepEqual(errors, []);
  await context.close();
});
