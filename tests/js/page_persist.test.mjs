// End-to-end tests of the page's handling of the user's work and of bad input: a malformed
// .map file, an invalid parameter and a start on a wall are reported in the page with the
// current map kept; a drawn map survives a reload; a link reproduces a random-map view;
// Save writes the map as a Moving AI file.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, mkdtempSync, cpSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { launchBrowser, fileUrl, WWW_DIR } from "./helpers/browser.mjs";
import {
  PAGE_FILE_URL, requirePkg, openPage, settle, shownCounters, pageState, loadMapText,
  cellPoint, screenshot, mapText, wasmInNode,
} from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

test("loading a malformed .map file shows an error and keeps the map", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const before = await pageState(page);
  const bad = "type octile\nheight 3\nwidth 4\nmap\n....\n..\n....\n";
  await page.setInputFiles("#load-map", { name: "broken.map", mimeType: "text/plain", buffer: Buffer.from(bad) });
  await page.waitForSelector(".msg.error");
  const msg = await page.textContent(".msg.error");
  assert.match(msg, /Could not load broken\.map/);
  assert.match(msg, /line \d+/);
  assert.match(msg, /current map is kept/);
  await settle(page);
  const after = await pageState(page);
  assert.equal(after.mapText, before.mapText);
  assert.deepEqual(after.start, before.start);
  assert.ok((await shownCounters(page, 0)).expanded !== "—", "the panes still show the search");
  await screenshot(page, "page-error-malformed-map.png");
  // A well-formed file then loads.
  await loadMapText(page, mapText(["....", ".@@.", "...."]), "ok.map");
  assert.equal((await pageState(page)).mapText, "type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n");
  assert.deepEqual(errors, []);
  await context.close();
});

test("an invalid parameter is reported and the previous value kept", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const before = await shownCounters(page, 1);
  await page.fill("#p1-omega", "-2");
  await page.press("#p1-omega", "Tab");
  await page.waitForSelector(".msg.error");
  assert.match(await page.textContent(".msg.error"), /ω must be a number ≥ 0/);
  assert.equal(await page.getAttribute("#p1-omega", "aria-invalid"), "true");
  await settle(page);
  assert.equal((await pageState(page)).panes[1].opts.omega, 1);
  assert.deepEqual(await shownCounters(page, 1), before);
  // A bad random-map field: the map stays.
  const map = (await pageState(page)).mapText;
  await page.fill("#map-rate", "1.5");
  await page.click("#new-map");
  await page.waitForSelector('.msg.error >> text=obstacle rate');
  assert.equal((await pageState(page)).mapText, map);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a start on a wall is refused with a message; the map and start stay", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await loadMapText(page, mapText(["......", ".@@@..", "......", "......"]), "walls.map");
  const before = await pageState(page);
  await page.fill("#start-xy", "2, 1");
  await page.press("#start-xy", "Enter");
  await page.waitForSelector(".msg.error");
  assert.match(await page.textContent(".msg.error"), /start \(2, 1\) is on a wall/);
  await settle(page);
  const after = await pageState(page);
  assert.deepEqual(after.start, before.start);
  assert.equal(after.mapText, before.mapText);
  // Dragging the start onto a wall leaves it on the last free cell.
  const a = await cellPoint(page, 0, before.start.x, before.start.y);
  const b = await cellPoint(page, 0, 3, 1);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 3 });
  await page.mouse.up();
  await settle(page);
  const st = await pageState(page);
  assert.equal(await page.evaluate(([x, y]) => CA.app.model.grid.isBlocked(x, y), [st.start.x, st.start.y]), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test("reload keeps a drawn map, its start and goal, and the settings", async () => {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  // Draw three walls by clicking, move the goal, change a planner option.
  for (const [x, y] of [[20, 20], [21, 20], [22, 20]]) {
    const p = await cellPoint(page, 0, x, y);
    await page.mouse.click(p.x, p.y);
  }
  await page.fill("#goal-xy", "40, 8");
  await page.press("#goal-xy", "Enter");
  await page.selectOption("#p0-tie", "lifo");
  await settle(page);
  const before = await pageState(page);
  assert.equal(before.mapText.split("\n").filter((l) => l.includes("@")).length, 1);
  // The page saves a moment after the last change: wait until the saved map is this one.
  await page.waitForFunction((text) => {
    const s = JSON.parse(localStorage.getItem(CA.STORAGE_KEY) || "null");
    return s && s.map && s.map.text === text && s.map.goal.x === 40 && s.panes[0].tie === "lifo";
  }, before.mapText);
  assert.doesNotMatch(page.url(), /seed=/, "an edited map is not described by the link");
  await page.reload();
  await settle(page);
  const after = await pageState(page);
  assert.equal(after.mapText, before.mapText);
  assert.deepEqual(after.goal, { x: 40, y: 8 });
  assert.equal(after.panes[0].opts.tie, "lifo");
  assert.match(await page.textContent("#pane-0 .badge.tie"), /LIFO/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("the URL hash reproduces a random-map view", async () => {
  const hash = "#w=30&h=20&rate=0.3&seed=11&s=3,15&g=26,4&a=cp-astar&a.nb=8&a.tie=high-g&b=improved&b.nb=4&b.tie=fifo&b.cos=1&b.w=2&b.c=0.6&b.f=deferred&cmp=1";
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + hash);
  const st = await pageState(page);
  const { Grid } = wasmInNode();
  const g = Grid.random(30, 20, 0.3, 11, 3, 15, 26, 4);
  assert.equal(st.mapText, g.toMap());
  g.free();
  assert.deepEqual(st.start, { x: 3, y: 15 });
  assert.deepEqual(st.goal, { x: 26, y: 4 });
  assert.equal(st.panes[0].opts.algorithm, "cp-astar");
  assert.equal(st.panes[0].opts.neighborhood, 8);
  assert.equal(st.panes[0].opts.tie, "high-g");
  assert.deepEqual([st.panes[1].opts.omega, st.panes[1].opts.minCos, st.panes[1].opts.filter], [2, 0.6, "deferred"]);
  assert.equal(await page.inputValue("#map-seed"), "11");
  // The page writes the same kind of link back, so it can be shared.
  const url = new URL(page.url());
  const q = new URLSearchParams(url.hash.slice(1));
  assert.equal(q.get("seed"), "11");
  assert.equal(q.get("a"), "cp-astar");
  // A malformed link is reported, and the page still works.
  const bad = await openPage(browser, PAGE_FILE_URL + "#w=abc&seed=1");
  assert.match(await bad.page.textContent(".msg.error"), /link: “w=abc” is not a whole number/);
  assert.ok((await pageState(bad.page)).mapText.length > 0);
  await bad.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});

test("Save .map downloads the map as a Moving AI file", async () => {
  const context = await browser.newContext({ acceptDownloads: true, viewport: { width: 1366, height: 768 } });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  const st = await pageState(page);
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#save-map")]);
  assert.match(download.suggestedFilename(), /\.map$/);
  const path = await download.path();
  assert.equal(readFileSync(path, "utf8"), st.mapText);
  assert.deepEqual(errors, []);
  await context.close();
});

test("without the wasm build the page says how to build it instead of going blank", async () => {
  const dir = mkdtempSync(join(tmpdir(), "cosine-astar-nopkg-"));
  try {
    cpSync(WWW_DIR, dir, { recursive: true, filter: (src) => !src.includes(`${join(WWW_DIR, "pkg")}`) });
    const context = await browser.newContext();
    const page = await context.newPage();
    await page.goto(fileUrl(dir, "index.html"));
    await page.waitForSelector(".msg.error");
    assert.match(await page.textContent(".msg.error"), /WebAssembly build is missing.*run \.\/tasks\.sh build/);
    assert.equal(await page.evaluate(() => document.body.classList.contains("no-wasm")), true);
    assert.equal(await page.isVisible("#map-panel"), true, "the page itself is still there");
    await context.close();
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
