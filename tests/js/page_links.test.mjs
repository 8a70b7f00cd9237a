// Links and stored state under attack (issue 9) and links that reproduce what is on screen
// (issue 11, defect 5): crafted hashes naming inherited properties, corrupted local storage
// field by field, the limits the page states, a saved map whose start is on a wall, a link
// that must not silently replace the user's own map, errors shown with their real message on
// file://, lessons by name, drawn maps packed into the link.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser, serveDir, WWW_DIR } from "./helpers/browser.mjs";
import { PAGE_FILE_URL, requirePkg, openPage, settle, pageState, loadMapText, mapText, screenshot, toEnd, wasmInNode, ALL_PANELS } from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

/** The page is alive: a map, both panes searched, something drawn. */
/** The user's own map, drawn: a random 20 × 12 map (20 %, seed 9) with a wall put in by hand. */
async function drawOwnMap(page) {
  await page.fill("#map-width", "20");
  await page.fill("#map-height", "12");
  await page.fill("#map-rate", "0.2");
  await page.fill("#map-seed", "9");
  await page.click("#new-map");
  await settle(page);
  for (let y = 2; y < 10; y++) await page.evaluate((y) => CA.app.model.setWall(10, y, true), y);
  await settle(page);
  return pageState(page);
}

/** The text of the map kept as “Your previous map” in storage (undefined when none). */
const keptMapText = (page) => page.evaluate(() => JSON.parse(localStorage.getItem("cosine-astar.page.previous.v1") || "{}").text);

async function assertAlive(page, what) {
  const st = await page.evaluate(() => ({
    grid: !!CA.app.model.grid,
    searches: CA.app.activePanes().map((p) => !!p.search || !!p.error),
    events: CA.app.activePanes().map((p) => p.total),
  }));
  assert.ok(st.grid, `${what}: there is a map`);
  assert.ok(st.searches.every(Boolean), `${what}: every pane has a search or names its error`);
}

/** Texts of the messages shown, by kind. */
const messages = (page) => page.$$eval(".msg", (ms) => ms.map((m) => ({ kind: [...m.classList].find((c) => c !== "msg"), text: m.querySelector(".msg-text").textContent })));

test("hashes naming inherited properties do not kill start-up", async () => {
  const cases = [
    ["#a=constructor", /unknown planner “constructor”/],
    ["#b=__proto__", /unknown planner “__proto__”/],
    ["#a=toString&b=astar", /unknown planner “toString”/],
    ["#b=hasOwnProperty", /unknown planner “hasOwnProperty”/],
    ["#a=astar&a.tie=constructor", /a\.tie=constructor” is not one of/],
    ["#a=improved&a.f=__proto__", /a\.f=__proto__” is not one of/],
    ["#lesson=constructor", /no lesson “constructor”/],
    ["#lesson=__proto__", /no lesson “__proto__”/],
    ["#lesson=0", /no lesson “0”/],
    ["#map=3x3b__&s=0,0&g=1,1", /the packed map is 3×3|bytes/],
    ["#map=40x40rAAAA", /runs cover/],
  ];
  for (const [hash, msg] of cases) {
    const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + hash);
    await assertAlive(page, hash);
    const ms = await messages(page);
    assert.ok(ms.some((m) => m.kind === "error" && msg.test(m.text)), `${hash}: ${JSON.stringify(ms)}`);
    assert.ok(!ms.some((m) => /Unexpected|Script error/.test(m.text)), `${hash}: ${JSON.stringify(ms)}`);
    assert.deepEqual(errors, [], hash);
    await context.close();
  }
});

/** Opens the page with `saved` (an object, or a string as is) in local storage. */
async function openWithStorage(saved, hash = "") {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const text = typeof saved === "string" ? saved : JSON.stringify(saved);
  await context.addInitScript(([t]) => {
    if (!sessionStorage.getItem("seeded")) {
      localStorage.setItem("cosine-astar.page.v1", t);
      sessionStorage.setItem("seeded", "1");
    }
  }, [text]);
  return openPage(browser, PAGE_FILE_URL + hash, { context });
}

const GOOD_MAP = mapText(["........", ".@@@@...", "........", "...@@...", "........"]);

test("corrupted local storage: every bad field is dropped and named, the rest kept, a map drawn", async () => {
  const base = () => ({
    v: 1,
    map: { text: GOOD_MAP, start: { x: 0, y: 0 }, goal: { x: 7, y: 4 }, source: { kind: "file", name: "mine.map" } },
    panes: [{ algorithm: "astar", tie: "lifo" }, { algorithm: "improved", omega: 2 }],
    compare: true, speed: 50, showCone: false, largeType: false, tool: "draw", stepUnit: "event", panels: ALL_PANELS,
  });
  const cases = [
    ["pane algorithm", (s) => { s.panes[0].algorithm = "constructor"; }, /pane A's planner "constructor"/, (st) => assert.equal(st.panes[1].opts.omega, 2)],
    ["pane __proto__", (s) => { s.panes[1].algorithm = "__proto__"; }, /pane B's planner "__proto__"/, (st) => assert.equal(st.panes[0].opts.tie, "lifo")],
    ["tie", (s) => { s.panes[0].tie = "bogus"; }, /pane A's Tie-break "bogus"/, (st) => assert.equal(st.panes[0].opts.tie, "fifo")],
    ["omega", (s) => { s.panes[1].omega = -5; }, /pane B's ω \(weight\) -5/, (st) => assert.equal(st.panes[1].opts.omega, 1)],
    ["ants", (s) => { s.panes[1] = { algorithm: "aco", ants: 1e9 }; }, /pane B's Ants 1000000000/, (st) => assert.equal(st.panes[1].opts.ants, 10)],
    ["tool", (s) => { s.tool = '"]'; }, /drawing tool "\\"]"/, null],
    ["source name", (s) => { s.map.source = { kind: "file", name: { evil: 1 } }; }, /where the map came from \(file name {"evil":1}\)/, null],
    ["random size", (s) => { s.random = { width: 1e9, height: 1e9, rate: 0.2, seed: 1 }; s.map = null; }, /the random-map settings \(width 1000000000; sides go from 2 to 1024/, (st) => assert.match(st.mapText, /height 48\nwidth 48/)],
    ["speed", (s) => { s.speed = "fast"; }, /speed "fast"/, null],
    ["step unit", (s) => { s.stepUnit = { x: 1 }; }, /step unit/, null],
    ["compare", (s) => { s.compare = "yes"; }, /side by side "yes"/, null],
    ["map text", (s) => { s.map.text = 42; }, /the saved map \(no map text\)/, null],
    ["start", (s) => { s.map.start = { x: "a", y: 1 }; }, /the map's start/, (st) => assert.equal(st.mapText, GOOD_MAP)],
  ];
  for (const [name, spoil, msg, check] of cases) {
    const s = base();
    spoil(s);
    const { page, context, errors } = await openWithStorage(s);
    await assertAlive(page, name);
    const ms = await messages(page);
    const warn = ms.find((m) => m.kind === "warning" && /left out/.test(m.text));
    assert.ok(warn && msg.test(warn.text), `${name}: ${JSON.stringify(ms)}`);
    const st = await pageState(page);
    if (check) check(st);
    // What was valid is kept: the cone setting and (unless spoilt) the map.
    assert.equal(await page.isChecked("#show-cone"), false, name);
    if (name !== "map text" && name !== "random size") assert.equal(st.mapText, GOOD_MAP, name);
    if (name === "tool") assert.equal(await page.evaluate(() => document.querySelector('input[name="tool"]:checked').value), "auto");
    else assert.equal(await page.evaluate(() => document.querySelector('input[name="tool"]:checked').value), "draw", name);
    if (name === "source name") {
      const [dl] = await Promise.all([page.waitForEvent("download"), page.click("#save-map")]);
      assert.match(dl.suggestedFilename(), /\.map$/);
    }
    if (name === "pane algorithm") await screenshot(page, "page-links-storage-dropped-1440.png");
    assert.deepEqual(errors, [], name);
    await context.close();
  }
  // Not JSON at all, and not an object: the defaults, said.
  for (const raw of ["{not json", "[1,2]", '"text"']) {
    const { page, context, errors } = await openWithStorage(raw);
    await assertAlive(page, raw);
    assert.ok((await messages(page)).some((m) => /left out: everything/.test(m.text)), raw);
    assert.deepEqual(errors, [], raw);
    await context.close();
  }
});

test("a saved map whose start or goal is on a wall or outside is kept; the endpoint moves to the nearest free cell", async () => {
  for (const [start, goal, expect] of [
    [{ x: 2, y: 1 }, { x: 7, y: 4 }, { start: { x: 1, y: 0 }, goal: { x: 7, y: 4 } }],
    [{ x: 0, y: 0 }, { x: 50, y: 3 }, { start: { x: 0, y: 0 }, goal: { x: 7, y: 3 } }],
    [{ x: 0, y: 0 }, { x: 0, y: 0 }, { start: { x: 0, y: 0 }, goal: { x: 1, y: 0 } }],
  ]) {
    const { page, context, errors } = await openWithStorage({ v: 1, map: { text: GOOD_MAP, start, goal, source: { kind: "edited" } } });
    const st = await pageState(page);
    assert.equal(st.mapText, GOOD_MAP);
    assert.deepEqual({ start: st.start, goal: st.goal }, expect);
    const ms = await messages(page);
    assert.ok(ms.some((m) => m.kind === "warning" && /Your saved map is kept, but its (start|goal) \(\d+, \d+\) (is on a wall|is outside the 8×5 map|is the start's cell): moved to the nearest free cell/.test(m.text)), JSON.stringify(ms));
    await assertAlive(page, JSON.stringify(start));
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test("the limits the page states are enforced: ACO from a link, the Experiment's map side", async () => {
  const t0 = Date.now();
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#a=aco&a.ants=10000&a.it=100000&b=astar");
  const ms = Date.now() - t0;
  assert.ok(ms < 15000, `the page started in ${ms} ms`);
  const st = await page.evaluate(() => CA.app.panes[0].error);
  assert.match(st, /10,000 ants × 100,000 iterations is more than the page runs on a 48 × 48 map: at most 10,416 ant walks here/);
  await assertAlive(page, "aco");
  // The Experiment panel: map side above its input's max is refused, with the limit named.
  await page.fill("#exp-size", "4096");
  await page.click("#exp-run");
  await page.waitForSelector('.msg.error >> text=map side must be from 2 to 1024');
  assert.equal(await page.evaluate(() => CA.app.experiment.running), false);
  await page.fill("#exp-size", "20");
  await page.fill("#exp-maps", "0");
  await page.click("#exp-run");
  await page.waitForSelector('.msg.error >> text=maps per rate must be from 1 to 100000');
  assert.deepEqual(errors, []);
  await context.close();
});

test("on file:// an error thrown by a handler is shown with its real message", async () => {
  const { page, context } = await openPage(browser, PAGE_FILE_URL);
  // Make the page's own code throw (a TypeError inside the bundle, not in test code): Save
  // .map with a model whose source is not what the page expects.
  await page.evaluate(() => {
    CA.app.model.source = { kind: "file", name: 42 };
  });
  await page.click("#save-map");
  await page.waitForSelector(".msg.error");
  const ms = await messages(page);
  // Save .map's own TypeError (map-panel.js), or the one of a save for the next visit still
  // pending from start-up, which reads the same name (persist.js): both real, from the bundle.
  assert.ok(ms.some((m) => /Unexpected error: .*(replace|slice) is not a function/.test(m.text)), JSON.stringify(ms));
  assert.ok(!ms.some((m) => /Script error/.test(m.text)), JSON.stringify(ms));
  await context.close();
});

test("a shared link does not silently replace the user's own map: it is kept and restorable", async () => {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  // What each document found in storage when it started (before the page's own code).
  await context.addInitScript((key) => {
    window.__storedAtStart = (JSON.parse(localStorage.getItem(key) || "{}").map || {}).text || null;
  }, "cosine-astar.page.v1");
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  assert.equal(await page.evaluate(() => CA.STORAGE_KEY), "cosine-astar.page.v1");
  // The link opens in the same tab (a reload with the link's hash). Headless Chromium
  // sometimes starts the reloaded file:// document with empty local storage (measured: 3 of
  // 20 reloads under load, 1 of 20 after waiting 1.5 s, the same through about:blank; the
  // writing document had read its write back). The test needs the user's map stored, so it
  // checks that precondition and tries again, at most 4 times.
  for (let attempt = 1; ; attempt++) {
    await loadMapText(page, GOOD_MAP, "mine.map");
    await page.waitForFunction((t) => (JSON.parse(localStorage.getItem(CA.STORAGE_KEY) || "{}").map || {}).text === t, GOOD_MAP);
    await page.goto(PAGE_FILE_URL + "#w=30&h=20&rate=0.3&seed=11&a=astar&b=improved");
    await page.reload();
    if ((await page.evaluate(() => window.__storedAtStart)) === GOOD_MAP) break;
    assert.ok(attempt < 4, "the reloaded page never found the user's map in storage");
    await settle(page);
    await page.goto(PAGE_FILE_URL);
    await settle(page);
  }
  await settle(page);
  const link = { page, errors };
  const st = await pageState(link.page);
  assert.match(st.mapText, /height 20\nwidth 30/);
  const ms = await messages(link.page);
  assert.ok(ms.some((m) => m.kind === "warning" && /This link opened a random map\. Your own map \(mine\.map, 8 × 5\) is kept/.test(m.text)), JSON.stringify(ms));
  assert.match(await link.page.textContent("#previous-map"), /Your previous map \(8 × 5\)/);
  await screenshot(link.page, "page-links-previous-map-1440.png");
  await link.page.setViewportSize({ width: 390, height: 844 });
  await settle(link.page);
  await screenshot(link.page, "page-links-previous-map-390.png");
  // Still there after a reload (the link's map is now the saved one).
  await link.page.click("#previous-map");
  await settle(link.page);
  const back = await pageState(link.page);
  assert.equal(back.mapText, GOOD_MAP);
  assert.equal(await link.page.isHidden("#previous-map"), true);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a lesson button keeps a drawn map as a link does: message, “Your previous map”, kept in storage, put back", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const mine = await drawOwnMap(page);
  assert.match(await page.textContent("#map-info"), /edited/);
  await page.click("#lesson-gap");
  await settle(page);
  assert.match((await pageState(page)).mapText, /height 31\nwidth 31/);
  const ms = await messages(page);
  assert.ok(ms.some((m) => m.kind === "warning" && /The lesson “2 · A wall with a gap: strict fails” replaced your map\. Your own map \(20 × 12\) is kept/.test(m.text)), JSON.stringify(ms));
  assert.equal(await page.isVisible(".msg >> text=Restore my map"), true);
  assert.match(await page.textContent("#previous-map"), /Your previous map \(20 × 12\)/);
  // Kept for the next visit where the link test above finds it after a reload (reloads of
  // file:// pages sometimes start with empty storage in headless Chromium: read it here).
  assert.equal(await keptMapText(page), mine.mapText);
  await page.click("#previous-map");
  await settle(page);
  const back = await pageState(page);
  assert.equal(back.mapText, mine.mapText);
  assert.deepEqual([back.start, back.goal], [mine.start, mine.goal]);
  // A lesson over a lesson's (or a random) map keeps nothing: there is nothing of the user's to lose.
  await page.click("#lesson-open");
  await settle(page);
  await page.click("#lesson-gap");
  await settle(page);
  assert.equal((await messages(page)).filter((m) => /replaced your map/.test(m.text)).length, 1, "only the drawn map was kept");
  assert.deepEqual(errors, []);
  await context.close();
});

test("the page follows its address: a hash set in the same tab opens that lesson or map, the user's map kept as a fresh link keeps it", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=1");
  assert.match((await pageState(page)).mapText, /height 48\nwidth 48/);
  await page.evaluate(() => { location.hash = "#lesson=2"; });
  await page.waitForFunction(() => CA.app.guide.lesson && CA.app.guide.lesson.id === "gap");
  await settle(page);
  let st = await pageState(page);
  assert.match(st.mapText, /height 31\nwidth 31/);
  assert.equal(st.t, 0);
  assert.equal(new URL(page.url()).hash, "#lesson=gap");
  // Edited, the lesson's map is the user's: a shared link pasted in the same tab keeps it.
  await page.evaluate(() => CA.app.model.setWall(3, 3, true));
  await settle(page);
  const mine = (await pageState(page)).mapText;
  await page.evaluate(() => { location.hash = "#w=30&h=20&rate=0.3&seed=11&a=bfs&b=improved"; });
  await page.waitForFunction(() => CA.app.model.width === 30);
  await settle(page);
  st = await pageState(page);
  assert.match(st.mapText, /height 20\nwidth 30/);
  assert.deepEqual(st.panes.map((p) => p.opts.algorithm), ["bfs", "improved"]);
  const ms = await messages(page);
  assert.ok(ms.some((m) => m.kind === "warning" && /This link opened a random map\. Your own map \(31 × 31\) is kept/.test(m.text)), JSON.stringify(ms));
  assert.equal(await keptMapText(page), mine);
  // The link names no sections: the default views (the planners' settings hidden).
  assert.equal(await page.getAttribute("#show-planners", "aria-expanded"), "false");
  await page.click("#show-planners");
  await settle(page);
  // The page's own writes (replaceState) and a hash naming what is on screen change nothing.
  const hash = new URL(page.url()).hash;
  await page.selectOption("#p0-algorithm", "astar");
  await settle(page);
  assert.notEqual(new URL(page.url()).hash, hash, "the page wrote its hash");
  assert.equal((await pageState(page)).panes[0].opts.algorithm, "astar");
  await page.evaluate(() => { location.hash = "#lesson=nine"; });
  await page.waitForSelector(".msg.error >> text=there is no lesson");
  assert.match((await pageState(page)).mapText, /height 20\nwidth 30/);
  assert.deepEqual(errors, []);
  await context.close();
});

/**
 * The tour served over HTTP at 1440×900, its first figure's link clicked: the workbench it
 * opened, settled, with the link's href and the page errors seen (close context and server).
 */
async function fromTourLink() {
  const server = await serveDir(WWW_DIR);
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(server.url + "tour.html");
  const link = page.locator("a.workbench-link").first();
  const href = await link.getAttribute("href");
  await link.click();
  await page.waitForURL(/index\.html/);
  await settle(page);
  return { server, context, page, errors, href };
}

test("a tour figure's link opens its map and planners at event 0, and the lesson bar says what they are", async () => {
  const { server, context, page: tour, errors, href } = await fromTourLink();
  const st = await pageState(tour);
  const q = new URLSearchParams(href.split("#")[1]);
  assert.match(st.mapText, new RegExp(`height ${q.get("h")}\nwidth ${q.get("w")}`));
  assert.equal(st.t, 0, "at event 0, not at the end");
  assert.ok(st.total > 0);
  assert.match(await tour.textContent("#pb-pos"), /^event 0 \//);
  const say = await tour.textContent("#lesson-say");
  assert.match(say, new RegExp(`^The tour's figure, opened here: a random ${q.get("w")} × ${q.get("h")} map .* with A: .*, B: .*\\. It starts at event 0: press Play`), say);
  assert.doesNotMatch(say, /Pick a lesson/);
  await screenshot(tour, "page-links-from-tour-1440.png");
  assert.deepEqual(errors, []);
  await context.close();
  await server.close();
});

test("a tour figure's link, then played or stepped: the lesson bar no longer says 'It starts at event 0: press Play'", async () => {
  const { server, context, page, errors } = await fromTourLink();
  const say = () => page.textContent("#lesson-say");
  assert.match(await say(), /It starts at event 0: press Play/);
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.keyboard.press("ArrowRight");
  await settle(page);
  let s = await say();
  assert.match(s, /^The tour's figure, opened here: .*\. Press Play \(Space\) to go on, or pick a lesson\.$/, s);
  await toEnd(page);
  s = await say();
  assert.doesNotMatch(s, /It starts at event 0|press Play/i, s);
  assert.match(s, /Both searches have finished: the note under each map says how\./, s);
  await page.keyboard.press("Home");
  await settle(page);
  assert.match(await say(), /It starts at event 0: press Play/);
  assert.deepEqual(errors, []);
  await context.close();
  await server.close();
});

test("a lesson link opens the lesson in a fresh browser; Copy link in a changed lesson carries its map", async () => {
  const { Grid } = wasmInNode();
  // By number and by name.
  for (const hash of ["#lesson=2", "#lesson=gap"]) {
    const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + hash);
    const st = await pageState(page);
    assert.match(st.mapText, /height 31\nwidth 31/);
    assert.deepEqual([st.start, st.goal], [{ x: 5, y: 28 }, { x: 25, y: 28 }]);
    assert.deepEqual(st.panes.map((p) => [p.opts.algorithm, p.opts.filter]), [["astar", "strict"], ["improved", "strict"]]);
    assert.equal(st.t, 0, "a lesson opens at event 0");
    assert.equal(new URL(page.url()).hash, "#lesson=gap");
    assert.deepEqual(errors, []);
    await context.close();
  }
  // In the lesson, change pane A to BFS, then copy the link: it carries the map.
  const a = await openPage(browser, PAGE_FILE_URL);
  await a.page.click("#lesson-gap");
  await settle(a.page);
  await a.page.click("#share-link");
  await a.page.waitForSelector('.msg >> text=opens the lesson');
  assert.equal(new URL(a.page.url()).hash, "#lesson=gap");
  await a.page.selectOption("#p0-algorithm", "bfs");
  await settle(a.page);
  await a.page.click("#share-link");
  await a.page.waitForSelector('.msg >> text=packed into the link');
  const href = a.page.url();
  assert.match(href, /[#&]map=31x31[rb]/);
  const want = await pageState(a.page);
  await toEnd(a.page);
  const wantEnd = await a.page.evaluate(() => CA.app.activePanes().map((p) => [p.finalFound, p.finalLength]));
  await screenshot(a.page, "page-links-lesson-copied-1440.png");
  await a.context.close();
  const b = await openPage(browser, href);
  const got = await pageState(b.page);
  assert.equal(got.mapText, want.mapText);
  assert.deepEqual([got.start, got.goal], [want.start, want.goal]);
  assert.deepEqual(got.panes.map((p) => p.opts), want.panes.map((p) => p.opts));
  const gotEnd = await b.page.evaluate(() => CA.app.activePanes().map((p) => [p.finalFound, p.finalLength]));
  assert.deepEqual(gotEnd, wantEnd);
  assert.deepEqual(gotEnd.map((r) => r[0]), [true, false], "BFS finds the way round, strict improved A* does not");
  assert.deepEqual(b.errors, []);
  await b.context.close();
  void Grid;
});

test("a drawn map travels in the link; above the size links carry, Copy link says so", async () => {
  const rows = [];
  for (let y = 0; y < 60; y++) rows.push(Array.from({ length: 90 }, (_, x) => ((x * 7 + y * 13) % 11 === 0 ? "@" : ".")).join(""));
  rows[0] = "." + rows[0].slice(1);
  const text = mapText(rows);
  const a = await openPage(browser, PAGE_FILE_URL);
  await loadMapText(a.page, text, "drawn.map");
  await a.page.click("#share-link");
  await a.page.waitForSelector('.msg >> text=packed into the link');
  const href = a.page.url();
  const want = await pageState(a.page);
  await a.context.close();
  const b = await openPage(browser, href);
  const got = await pageState(b.page);
  assert.equal(got.mapText, text);
  assert.deepEqual([got.start, got.goal], [want.start, want.goal]);
  assert.deepEqual(b.errors, []);
  // A 400×400 map with random walls does not fit: the message says how long and the limit.
  await b.page.fill("#map-width", "400");
  await b.page.fill("#map-height", "400");
  await b.page.fill("#map-rate", "0.3");
  await b.page.click("#new-map");
  await settle(b.page);
  await b.page.evaluate(() => CA.app.model.setWall(1, 1, !CA.app.model.grid.isBlocked(1, 1)) || CA.app.model.setWall(2, 1, !CA.app.model.grid.isBlocked(2, 1)));
  await settle(b.page);
  await b.page.click("#share-link");
  await b.page.waitForSelector(".msg.warning >> text=without the map");
  const msg = (await messages(b.page)).find((m) => /without the map/.test(m.text)).text;
  assert.match(msg, /takes [\d,]+ characters and a link carries at most 8,000/);
  assert.doesNotMatch(b.page.url(), /map=/);
  await screenshot(b.page, "page-links-too-large-1440.png");
  await b.page.setViewportSize({ width: 390, height: 844 });
  await screenshot(b.page, "page-links-too-large-390.png");
  await b.context.close();
});

test("the page's own anchors and a bare # are not links: the skip link during a lesson keeps its place and its pauses", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open");
  for (let i = 0; i < 30; i++) await page.keyboard.press("ArrowRight");
  await settle(page);
  const t = (await pageState(page)).t;
  assert.ok(t > 0, `stepped to ${t}`);
  await page.focus("a.skip-link");
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => location.hash === "#playback");
  await page.evaluate(() => new Promise((ok) => setTimeout(ok, 200)));
  await settle(page);
  assert.equal((await pageState(page)).t, t, "still at the same event");
  assert.doesNotMatch(await page.textContent("#lesson-say"), /no longer pauses/);
  await page.evaluate(() => { location.hash = "#"; });
  await page.evaluate(() => new Promise((ok) => setTimeout(ok, 200)));
  assert.equal((await pageState(page)).t, t, "a bare # changes nothing either");
  assert.doesNotMatch(await page.textContent("#lesson-say"), /no longer pauses/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a reload opens the page as it was left, not as a link followed; a hash set after the tour's link is not called the tour's", async () => {
  const { server, context, page, errors } = await fromTourLink();
  assert.match(await page.textContent("#lesson-say"), /^The tour's figure, opened here/);
  // The same tab, another link: not the tour's figure.
  await page.evaluate(() => { location.hash = "#w=30&h=20&rate=0.3&seed=11&a=bfs&b=improved"; });
  await page.waitForFunction(() => CA.app.model.width === 30);
  await settle(page);
  assert.match(await page.textContent("#lesson-say"), /^This link opened a random 30 × 20 map/);
  // Run it to its end, then reload: the page comes back where it was left.
  await page.keyboard.press("End");
  await settle(page);
  const left = await pageState(page);
  assert.ok(left.t > 0 && left.t === left.total, `at the end (${left.t} of ${left.total})`);
  await page.reload();
  await settle(page);
  const back = await pageState(page);
  assert.equal(back.mapText, left.mapText);
  assert.equal(back.t, back.total, "a reload opens at the end, as before links opened at event 0");
  assert.doesNotMatch(await page.textContent("#lesson-say"), /opened/);
  assert.deepEqual(errors, []);
  await context.close();
  await server.close();
});

test("storage refusing: a lesson still keeps the drawn map, for this visit, and says so; a link on a phone says tap, and 'the search' for one pane", async () => {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  await page.fill("#map-width", "20");
  await page.fill("#map-height", "12");
  await page.click("#new-map");
  await settle(page);
  await page.evaluate(() => CA.app.model.setWall(10, 5, true));
  await settle(page);
  const mine = (await pageState(page)).mapText;
  await page.evaluate(() => { Storage.prototype.setItem = () => { throw new Error("QuotaExceededError"); }; });
  await page.click("#lesson-gap");
  await settle(page);
  const ms = await messages(page);
  assert.ok(ms.some((m) => /Your own map \(20 × 12\) is kept until you leave this page/.test(m.text)), JSON.stringify(ms));
  await page.click("#previous-map");
  await settle(page);
  assert.equal((await pageState(page)).mapText, mine, "put back from memory");
  await context.close();
  // A phone: the link's sentence in a finger's words, one pane named as one.
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
  const p = await openPage(browser, PAGE_FILE_URL + "#w=20&h=12&rate=0.15&seed=5&s=2,8&g=16,3&a=astar&b=improved&b.f=off&b.w=64&cmp=0", { context: phone });
  const say = await p.page.textContent("#lesson-say");
  assert.match(say, /tap Play to watch the search/, say);
  assert.doesNotMatch(say, /Space|both searches/, say);
  assert.deepEqual([...errors, ...p.errors], []);
  await phone.close();
});

test("Back and Forward: a lesson picked is a history entry of its own (back to the previous lesson, then to the link); a hash without show= puts the default views back", async () => {
  const link = "#w=30&h=20&rate=0.3&seed=11&a=astar&b=improved";
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + link, { viewport: { width: 1440, height: 900 } });
  const at = async (hash) => {
    await page.waitForFunction((h) => location.hash === h, hash);
    await settle(page);
  };
  const lessonOn = () => page.$eval("#lesson-bar", (b) => b.dataset.lesson || "");
  const entries = await page.evaluate(() => history.length);
  await page.click("#lesson-gap");
  await at("#lesson=gap");
  await page.click("#lesson-tie");
  await at("#lesson=tie");
  assert.equal(await page.evaluate(() => history.length), entries + 2, "one entry per lesson picked");
  await page.evaluate(() => history.back());
  await at("#lesson=gap");
  assert.equal(await lessonOn(), "gap", "Back: the previous lesson");
  assert.match((await pageState(page)).mapText, /height 31\nwidth 31/);
  await page.evaluate(() => history.back());
  // The link's entry as the page wrote it back (its own encoding of the same map).
  await page.waitForFunction(() => /^#w=30&h=20&rate=0\.3&seed=11&/.test(location.hash));
  await settle(page);
  assert.equal(await lessonOn(), "", "Back again: the link's map, no lesson");
  assert.match((await pageState(page)).mapText, /height 20\nwidth 30/);
  await page.evaluate(() => history.forward());
  await at("#lesson=gap");
  assert.equal(await lessonOn(), "gap", "Forward: the lesson again");
  // The page's own replaceState still follows what is on screen (an edit): no new entry.
  const n = await page.evaluate(() => history.length);
  await page.selectOption("#p1-filter", "deferred");
  await page.waitForFunction(() => !location.hash.startsWith("#lesson="));
  assert.equal(await page.evaluate(() => history.length), n);
  // show= as the link says: Exact opened by one link, closed by the next that does not name it.
  await page.evaluate((h) => { location.hash = h; }, link + "&show=exact");
  await settle(page);
  assert.equal(await page.getAttribute("#show-exact", "aria-expanded"), "true");
  const next = "#w=30&h=20&rate=0.3&seed=12&a=astar&b=improved";
  await page.evaluate((h) => { location.hash = h; }, next);
  await settle(page);
  assert.equal(await page.getAttribute("#show-exact", "aria-expanded"), "false", "no show= in the link: the default views");
  await page.waitForTimeout(400); // the save that rewrites the hash
  assert.doesNotMatch(await page.evaluate(() => location.hash), /show=/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("Back into a changed lesson: its map is the lesson's, not the user's, so the user's kept map stays; each hash followed opens once", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  const mine = await drawOwnMap(page);
  const kept = () => keptMapText(page);
  await page.click("#lesson-gap");
  await settle(page);
  assert.equal(await kept(), mine.mapText, "the drawn map is kept");
  // The lesson changed (pane B's filter), so the entry left behind carries its map by name.
  await page.selectOption("#p1-filter", "deferred");
  await page.waitForFunction(() => !location.hash.startsWith("#lesson="));
  await page.waitForTimeout(400);
  // Count the rebuilds a hash followed does.
  await page.evaluate(() => {
    const app = CA.app, rebuild = app.rebuildNow.bind(app);
    window.rebuilds = 0;
    app.rebuildNow = () => { window.rebuilds++; rebuild(); };
  });
  await page.click("#lesson-tie");
  await page.waitForFunction(() => location.hash === "#lesson=tie");
  await settle(page);
  await page.evaluate(() => { window.rebuilds = 0; });
  await page.evaluate(() => history.back());
  await page.waitForFunction(() => /map=/.test(location.hash) && /name=lesson-/.test(location.hash));
  await settle(page);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.rebuilds), 1, "Back into the changed lesson opens its entry once (popstate and hashchange both came)");
  assert.match((await pageState(page)).mapText, /height 31\nwidth 31/);
  assert.match(await page.textContent("#map-info"), /lesson-/, "the map keeps its lesson name");
  await page.click("#lesson-tie");
  await settle(page);
  assert.equal(await kept(), mine.mapText, "the user's map is still the one kept, not the lesson's");
  const ms = await messages(page);
  assert.ok(!ms.some((m) => /Your own map \(31 × 31\)/.test(m.text)), JSON.stringify(ms));
  assert.deepEqual(errors, []);
  await context.close();
});

test("a link's sentence goes once the map on screen is another: a new map puts the lesson prompt back", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#w=30&h=20&rate=0.3&seed=11&a=astar&b=improved", { viewport: { width: 1440, height: 900 } });
  await settle(page);
  const bar = () => page.textContent("#lesson-say");
  assert.match(await bar(), /This link opened a random 30 × 20 map/);
  await page.fill("#map-width", "12");
  await page.fill("#map-height", "9");
  await page.click("#new-map");
  await settle(page);
  assert.doesNotMatch(await bar(), /This link opened/, "the link's sentence no longer describes the 12 × 9 map");
  assert.match(await bar(), /Pick a lesson/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a lesson whose set-up fails leaves no history entry of its own, and the map on screen stays", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  await settle(page);
  const before = await pageState(page);
  const index = () => page.evaluate(() => navigation.currentEntry.index);
  const at = await index();
  // The lesson's map cannot be read once (as a broken build or a refused allocation would).
  await page.evaluate(() => {
    const m = CA.app.model, load = m.loadText.bind(m);
    m.loadText = () => { m.loadText = load; throw new Error("out of memory (test)"); };
  });
  await page.click("#lesson-gap");
  await page.waitForFunction(() => /out of memory \(test\)/.test(document.getElementById("messages").textContent));
  await page.waitForTimeout(300);
  assert.equal(await index(), at, "back on the entry the click was made on (the one pushed is left)");
  assert.equal((await pageState(page)).mapText, before.mapText, "the map on screen stays");
  // Back from here leaves the page's entries (no entry repeats the current one).
  const hash = await page.evaluate(() => location.hash);
  assert.doesNotMatch(hash, /lesson=gap/);
  assert.deepEqual(errors.filter((e) => !/out of memory \(test\)/.test(e)), []);
  await context.close();
});
