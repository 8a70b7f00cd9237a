// A refused field shows the value in force again, the error staying on screen (the tester's
// report of 2026-12-15): Start and Goal (not "x, y", empty, equal to the other), width, rate,
// seed, ω and c_min. A refusal names what it got in plain words ("nothing", not NaN), and the
// seed's range is the one the page takes (0 to 2⁵³ − 1), in the message and the field's help.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser } from "./helpers/browser.mjs";
import { openPage, settle, PAGE_FILE_URL, requirePkg, cellPoint, loadMapText, mapText } from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

const messages = (page) => page.textContent("#messages");

test("a refused Start or Goal: the field shows where it stays, the message stays", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const { start, goal } = await page.evaluate(() => ({ start: CA.app.model.start, goal: CA.app.model.goal }));
  const here = `${start.x}, ${start.y}`;
  for (const typed of ["-1,3", ""]) {
    await page.fill("#start-xy", typed);
    await page.press("#start-xy", "Enter");
    await settle(page);
    assert.match(await messages(page), new RegExp(`It stays at \\(${start.x}, ${start.y}\\)`));
    assert.equal(await page.inputValue("#start-xy"), here, `after "${typed}"`);
    assert.equal(await page.getAttribute("#start-xy", "aria-invalid"), "true");
  }
  await page.fill("#goal-xy", here);
  await page.press("#goal-xy", "Enter");
  await settle(page);
  assert.match(await messages(page), /stays at/);
  assert.equal(await page.inputValue("#goal-xy"), `${goal.x}, ${goal.y}`, "a goal equal to the start is refused and not shown");
  assert.deepEqual(await page.evaluate(() => CA.app.model.goal), goal);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a refused width, rate or seed: the field shows the value in force, the message says what it got and the seed's real range", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  const before = await page.evaluate(() => ({ w: CA.app.model.width, src: CA.app.model.source }));
  for (const [id, typed, want, shown] of [
    ["#map-width", "5000", /Width must be a whole number from 2 to 1024 \(got 5000\)\. The current map is kept\./, String(before.w)],
    ["#map-rate", "", /obstacle rate must be a number from 0 to 0\.9 \(got nothing\)/, String(before.src.rate)],
    ["#map-seed", "99999999999999999999", /The seed must be a whole number from 0 to 9,007,199,254,740,991 \(got 99999999999999999999\)/, String(before.src.seed)],
    ["#map-seed", "1.5", /seed must be a whole number from 0 to 9,007,199,254,740,991 \(got 1\.5\)/, String(before.src.seed)],
  ]) {
    await page.fill(id, typed);
    await page.click("#new-map");
    await settle(page);
    assert.match(await messages(page), want, `${id} = "${typed}"`);
    assert.equal(await page.inputValue(id), shown, `${id} shows the value in force`);
    assert.equal(await page.getAttribute(id, "aria-invalid"), "true");
  }
  assert.match(await page.textContent("#rate-help"), /seed \(a whole number from 0 to 9,007,199,254,740,991\)/);
  assert.deepEqual(await page.evaluate(() => CA.app.model.source), before.src, "the map is kept");
  assert.deepEqual(errors, []);
  await context.close();
});

test("on a map edited from a lesson's random map, a refused rate or seed shows that map's rate and seed again", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open");
  await settle(page);
  const src = await page.evaluate(() => CA.app.model.source);
  assert.equal(src.kind, "random");
  // Lesson 1's rate (0) differs from the page's default (0.2), which the fields held first.
  assert.equal(src.rate, 0);
  const p = await cellPoint(page, 0, 2, 2);
  await page.mouse.click(p.x, p.y);
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.model.source.kind), "edited");
  for (const [id, shown] of [["#map-rate", String(src.rate)], ["#map-seed", String(src.seed)]]) {
    await page.fill(id, "");
    await page.click("#new-map");
    await settle(page);
    assert.match(await messages(page), /got nothing/);
    assert.equal(await page.inputValue(id), shown, `${id} shows the last random map's value`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test("a refused ω or c_min: '(got nothing)' for an empty field, plain words for 1e400, and the field shows the value in force", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.evaluate(() => CA.app.setPaneOptions(1, { ...CA.app.panes[1].opts, algorithm: "improved" }));
  await settle(page);
  const kept = await page.evaluate(() => ({ omega: CA.app.panes[1].opts.omega, minCos: CA.app.panes[1].opts.minCos }));
  await page.fill("#p1-omega", "");
  await page.press("#p1-omega", "Tab");
  assert.match(await messages(page), /Pane B: ω must be a number ≥ 0 \(got nothing\)\. The previous value is kept\./);
  assert.equal(await page.inputValue("#p1-omega"), String(kept.omega));
  await page.fill("#p1-minCos", "2");
  await page.press("#p1-minCos", "Tab");
  assert.match(await messages(page), /c_min must be a number between −1 and 1 \(got 2\)/);
  assert.equal(await page.inputValue("#p1-minCos"), String(kept.minCos));
  assert.equal(await page.getAttribute("#p1-minCos", "aria-invalid"), "true");
  // 1e400 is beyond a double: the field reads as "" with badInput.
  await page.fill("#p1-minCos", "");
  await page.focus("#p1-minCos");
  await page.keyboard.type("1e400");
  await page.press("#p1-minCos", "Tab");
  const m = await messages(page);
  assert.doesNotMatch(m, /NaN|got nothing/, m);
  assert.match(m, /c_min must be a number between −1 and 1 \(got something that is not a number it can hold: too large, or not a number\)/);
  assert.equal(await page.inputValue("#p1-minCos"), String(kept.minCos));
  assert.deepEqual(await page.evaluate(() => ({ omega: CA.app.panes[1].opts.omega, minCos: CA.app.panes[1].opts.minCos })), kept);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a stale error goes once what it was about changed: a refused Start by a new map, a refused width by a loaded map, a failed load by a new random map", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  const good = mapText(["....", "....", "...."]);
  await page.fill("#start-xy", "abc");
  await page.press("#start-xy", "Enter");
  assert.match(await messages(page), /Start: write the cell as “x, y”/);
  await loadMapText(page, good, "good.map");
  let m = await messages(page);
  assert.match(m, /Loaded good\.map/, m);
  assert.doesNotMatch(m, /Start:/, m);
  assert.equal(await page.getAttribute("#start-xy", "aria-invalid"), null);
  // A refused width, then a map loaded: the width error and its mark go.
  await page.fill("#map-width", "5000");
  await page.click("#new-map");
  assert.match(await messages(page), /Width must be/);
  await loadMapText(page, mapText(["...", "..."]), "good2.map");
  m = await messages(page);
  assert.doesNotMatch(m, /Width must be/, m);
  assert.equal(await page.getAttribute("#map-width", "aria-invalid"), null);
  // A failed load, then a new random map: the load error goes.
  await page.setInputFiles("#load-map", { name: "bad.map", mimeType: "text/plain", buffer: Buffer.from("type octile\nheight x\n") });
  await page.waitForFunction(() => /Could not load bad\.map/.test(document.getElementById("messages").textContent));
  await page.fill("#map-width", "30");
  await page.click("#new-map");
  await settle(page);
  assert.doesNotMatch(await messages(page), /Could not load/);
  // A refused goal, then E moved by its field: gone too (as before).
  await page.fill("#goal-xy", "999, 999");
  await page.press("#goal-xy", "Enter");
  assert.match(await messages(page), /Goal|E/);
  await page.fill("#goal-xy", "5, 5");
  await page.press("#goal-xy", "Enter");
  await settle(page);
  assert.doesNotMatch(await messages(page), /999/);
  assert.deepEqual(errors, []);
  await context.close();
});
