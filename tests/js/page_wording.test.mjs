// What the workbench says, read as a student reads it (the tester's report of 2026-12-15):
// the strict failure's note fits the map (no walls, every neighbour of S dropped), counts
// take the singular for 1, the comparison line says "the same" only for equal counts and
// no "−100 %" for 1 against 644, and a lesson's pause does not say "Press Play" twice.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser } from "./helpers/browser.mjs";
import { openPage, settle, PAGE_FILE_URL, requirePkg, toEnd, cellPoint, loadMapText, mapText, setEndpoints, wasmInNode } from "./page_helpers.mjs";
import { comparePercent, count, optionsInWords } from "../../www/src/core/format.js";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

/** Plays (Space, nothing focused) until the timeline pauses. */
async function playToPause(page) {
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.keyboard.press("Space");
  await page.waitForFunction(() => !CA.app.timeline.playing, null, { timeout: 30000 });
  await settle(page);
  return page.evaluate(() => ({ stop: document.getElementById("lesson-say").dataset.stop, say: document.getElementById("lesson-say").textContent }));
}

test("comparePercent: 'the same' only for equal counts, one decimal under 1 %, 'times' beyond ten", () => {
  assert.equal(comparePercent(432, 432), "the same");
  assert.equal(comparePercent(434, 432), "+0.5 %");
  assert.equal(comparePercent(430, 432), "−0.5 %");
  assert.equal(comparePercent(100001, 100000), "under 0.1 % more");
  assert.equal(comparePercent(99999, 100000), "under 0.1 % fewer");
  assert.equal(comparePercent(1, 644), "644 times fewer");
  assert.equal(comparePercent(644, 10), "64 times as many");
  assert.equal(comparePercent(300, 644), "−53 %");
  assert.equal(comparePercent(700, 644), "+9 %");
  assert.equal(comparePercent(5, 0), null);
  assert.equal(comparePercent(0, 5), null);
  assert.equal(count(1, "cell"), "1 cell");
  assert.equal(count(1234, "cell"), "1,234 cells");
  assert.equal(count(0, "neighbour"), "0 neighbours");
});

test("lesson 1 with c_min = 1 in pane B: the note says the filter dropped every neighbour of S, not walls; the comparison reads '1 cell' and 'times fewer'", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open", { viewport: { width: 1440, height: 900 } });
  assert.equal(await page.evaluate(() => CA.app.model.g.blockedCount()), 0, "lesson 1 has no walls");
  await page.fill("#p1-minCos", "1");
  await page.press("#p1-minCos", "Tab");
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.panes[1].opts.minCos), 1);
  await toEnd(page);
  const note = await page.textContent("#pane-1 .callout-text");
  assert.doesNotMatch(note, /wall/, note);
  assert.match(note, /dropped every neighbour of S \(4 neighbours\), so OPEN ran empty after S/, note);
  const a = await page.evaluate(() => CA.app.panes[0].search.counters().expanded);
  const line = await page.textContent("#compare-line");
  assert.equal(line, `B expanded 1 cell, A ${a.toLocaleString("en-US")} (${a} times fewer) · only A found a path.`);
  assert.deepEqual(errors, []);
  await context.close();
});

test("lesson 2 at its second pause: B and A differ by two cells and the line says +0.5 %, not 'the same'", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=gap", { firstVisit: true });
  await page.$eval("#pb-speed", (s) => { s.value = "100"; s.dispatchEvent(new Event("input", { bubbles: true })); });
  await playToPause(page);
  const at = await playToPause(page);
  assert.equal(at.stop, "b-empty");
  const [ea, eb] = await page.evaluate(() => CA.app.panes.map((p) => p.search.counters().expanded));
  assert.notEqual(ea, eb);
  const line = await page.textContent("#compare-line");
  assert.doesNotMatch(line, /the same/, line);
  assert.equal(line, `So far B expanded ${eb} cells, A ${ea} (${comparePercent(eb, ea)}).`);
  assert.match(line, /\(\+0\.5 %\)/, line);
  assert.deepEqual(errors, []);
  await context.close();
});

test("lesson 1's second pause says 'Press Play' once, and what the maps show", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open", { firstVisit: true });
  await page.$eval("#pb-speed", (s) => { s.value = "100"; s.dispatchEvent(new Event("input", { bubbles: true })); });
  await playToPause(page);
  const at = await playToPause(page);
  assert.match(at.say, /Press Play to let A finish\.$/, at.say);
  assert.equal(at.say.match(/Press Play/g).length, 1, at.say);
  // It says what the maps show: the counts on screen, and B filled the rectangle as A did
  // (not "A is still filling" when B closed nearly as many cells).
  const shown = await page.evaluate(() => [0, 1].map((i) => Number(document.querySelector(`#pane-${i} [data-counter=expanded]`).textContent.replace(/\D/g, ""))));
  const said = /after ([\d,]+) expansions .*A has expanded ([\d,]+)/.exec(at.say).slice(1).map((x) => Number(x.replace(/,/g, "")));
  assert.deepEqual(said, [shown[1], shown[0]], at.say);
  assert.ok(shown[1] >= 0.75 * shown[0], `B ${shown[1]} against A ${shown[0]}: the case this sentence is about`);
  assert.match(at.say, /B too has filled most of the S–E rectangle/, at.say);
  assert.doesNotMatch(at.say, /still filling/, at.say);
  assert.deepEqual(errors, []);
  await context.close();
});

test("the inspector at E: θ is undefined (cos θ = 1 used), and H₁ is the −ω the planner uses there", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open", { viewport: { width: 1440, height: 900 } });
  await toEnd(page);
  const goal = await page.evaluate(() => CA.app.model.goal);
  const p = await cellPoint(page, 1, goal.x, goal.y);
  await page.mouse.move(p.x, p.y);
  await settle(page);
  const rows = await page.$$eval("#inspector table.insp tbody tr", (trs) => Object.fromEntries(trs.map((tr) => [tr.querySelector("th").textContent, [...tr.querySelectorAll("td")].map((td) => td.textContent)])));
  assert.deepEqual(rows["cos θ"], ["θ undefined (1 used)", "θ undefined (1 used)"]);
  // What the core computes at E (cos θ = 1 where the angle is undefined): H₁ = 0 − ω·1.
  const core = await page.evaluate(([x, y]) => { const i = CA.app.panes[1].search.inspect(x, y); return { h: i.h, cosTerm: i.cosTerm, omega: CA.app.panes[1].opts.omega }; }, [goal.x, goal.y]);
  assert.equal(core.h, 0);
  assert.equal(core.cosTerm, core.omega);
  assert.equal(rows["H₁"][1], String(-core.omega));
  const why = await page.textContent("#inspector .why-line");
  assert.match(why, /The goal is never filtered\. At E the angle θ is undefined \(A→E has length 0\); the planner takes cos θ = 1 there, so H₁ = H − ω = -1\./, why);
  assert.doesNotMatch(await page.textContent("#inspector"), /0\.0°/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("lesson 1 with c_min = 0.9 in pane B: no walls, many cells expanded: the note says the dropped neighbours cut every way to E", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open", { viewport: { width: 1440, height: 900 } });
  await page.fill("#p1-minCos", "0.9");
  await page.press("#p1-minCos", "Tab");
  await settle(page);
  await toEnd(page);
  const c = await page.evaluate(() => CA.app.panes[1].search.counters());
  assert.equal(c.found, false);
  assert.ok(c.expanded > 1);
  const note = await page.textContent("#pane-1 .callout-text");
  assert.match(note, new RegExp(`The strict filter dropped ${c.filtered} neighbours and with them every way to E: the paper's filter makes A\\* incomplete`), note);
  assert.doesNotMatch(note, /wall/, note);
  assert.deepEqual(errors, []);
  await context.close();
});

// The tester's report of 2026-12-24: the goal is E (G is the cost from S), counts agree with
// their nouns, the lesson button and its title use one name, the optimality note says what to
// do in words before the CLI's options, the filter that is off is said to be off, a dropped
// letter is quoted, and a binary file is called one.

test("optionsInWords: the wasm's CLI options in words, each clause's options as one fragment", () => {
  assert.deepEqual(optionsInWords("--filter off with --omega 0.5 or less keeps improved A* optimal on this grid; --algo astar is optimal"), {
    words: "filter “off” with ω at most 0.5 keeps improved A* optimal on this grid; plain A* is optimal.",
    flags: ["--filter off --omega 0.5", "--algo astar"],
  });
  assert.deepEqual(optionsInWords("--algo dijkstra (or astar) is optimal there"), { words: "Dijkstra (or plain A*) is optimal there.", flags: ["--algo dijkstra"] });
  assert.deepEqual(optionsInWords("--omega 2 or less keeps it optimal on this grid; --algo astar is optimal").flags, ["--omega 2", "--algo astar"]);
  assert.doesNotMatch(optionsInWords("--cross-weight auto (3.2 on this grid) keeps the cross product a pure tie-breaker (CP-A* as a tie-breaker); --algo astar is optimal").words, /--/);
});

test("a path improved A* finds longer than the optimum: the note calls the goal E, not G", async () => {
  // Found with the wasm in Node: improved A* (filter off, ω 3) is 2 longer than Dijkstra here.
  const { Grid, Search } = wasmInNode();
  const g = Grid.random(20, 20, 0.2, 203, 0, 0, 10, 10);
  const rows = [];
  for (let y = 0; y < 20; y++) rows.push(Array.from({ length: 20 }, (_, x) => (g.isBlocked(x, y) ? "@" : ".")).join(""));
  const opts = { algorithm: "improved", filter: "off", omega: 3 };
  assert.ok(new Search(g, 0, 0, 10, 10, opts).run().length > new Search(g, 0, 0, 10, 10, { algorithm: "dijkstra" }).run().length);
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  await loadMapText(page, mapText(rows), "longer.map");
  await setEndpoints(page, { x: 0, y: 0 }, { x: 10, y: 10 });
  await page.selectOption("#p1-filter", "off");
  await page.fill("#p1-omega", "3");
  await page.press("#p1-omega", "Tab");
  await settle(page);
  await toEnd(page);
  const note = await page.textContent("#pane-1 .callout-text");
  assert.match(note, /longer than the optimum/, note);
  assert.match(note, /the first path to reach E need not be the shortest/, note);
  assert.doesNotMatch(note, /reach G\b/, note);
  assert.deepEqual(errors, []);
  await context.close();
});

test("1 wall, 1 dropped neighbour: singular nouns in the map line and the strict failure's note", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  // The only way from S (0, 1) to E (3, 1) passes (3, 2), below E: cos θ = 0 < 0.5, dropped.
  await loadMapText(page, mapText(["@@@@@", "..@.@", "@...@"]), "one.map");
  await setEndpoints(page, { x: 0, y: 1 }, { x: 3, y: 1 });
  await page.selectOption("#p1-filter", "strict");
  await settle(page);
  await toEnd(page);
  assert.equal(await page.evaluate(() => CA.app.panes[1].search.counters().filtered), 1);
  const note = await page.textContent("#pane-1 .callout-text");
  assert.match(note, /The strict filter dropped 1 neighbour and with it every way around the walls/, note);
  await loadMapText(page, mapText(["@...", "....", "...."]), "wall.map");
  assert.match(await page.textContent("#map-info"), /^4 × 3 · 1 wall \(8\.3 %\)/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("lesson 4 is 'Tie-breaking' on its button and in its title; the optimality note says it in words, the options as code", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=gap", { viewport: { width: 1440, height: 900 } });
  assert.match(await page.textContent("#lesson-tie"), /Tie-breaking$/);
  const p = "#pane-1 .pane-optimality";
  const text = await page.textContent(p);
  assert.match(text, /Instead: filter “off” with ω at most 0\.5 keeps improved A\* optimal on this grid; plain A\* is optimal\. \(CLI: --filter off --omega 0\.5, --algo astar\)$/, text);
  assert.deepEqual(await page.$$eval(`${p} code`, (cs) => cs.map((c) => c.textContent)), ["--filter off --omega 0.5", "--algo astar"]);
  await page.click("#lesson-tie");
  await settle(page);
  assert.match(await page.textContent("#lesson-say"), /./);
  assert.equal(await page.$eval("#lesson-tie", (b) => b.getAttribute("aria-label")), "4 · Tie-breaking decides");
  // The filter off (ω 0.5 keeps improved A* optimal here): said to be off, not "never fires".
  await page.click("#lesson-gap");
  await settle(page);
  await page.selectOption("#p1-filter", "off");
  await page.fill("#p1-omega", "0.5");
  await page.press("#p1-omega", "Tab");
  await settle(page);
  const off = await page.textContent(p);
  assert.match(off, /^Shortest path guaranteed: the filter is off and/, off);
  assert.doesNotMatch(off, /never fires/, off);
  assert.deepEqual(errors, []);
  await context.close();
});

test("width “abc” (dropped by the number field) is quoted; a binary .map file is called one, with no escape codes", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  await page.fill("#map-width", "");
  await page.locator("#map-width").pressSequentially("abc");
  assert.equal(await page.inputValue("#map-width"), "", "the browser keeps no letter in a number field");
  await page.click("#new-map");
  const m = await page.textContent("#messages");
  assert.match(m, /Width must be a whole number from 2 to 1024 \(got “abc”, which is no number/, m);
  assert.doesNotMatch(m, /got nothing/, m);
  // Letters typed and deleted again (no input event in an empty number field) are not quoted.
  await page.locator("#map-width").pressSequentially("xyz");
  for (let i = 0; i < 3; i++) await page.press("#map-width", "Backspace");
  await page.click("#new-map");
  assert.match(await page.textContent("#messages"), /\(got nothing\)/, "typed and deleted: nothing");
  await page.fill("#map-width", "");
  await page.click("#new-map");
  assert.match(await page.textContent("#messages"), /\(got nothing\)/, "an empty field is still 'nothing'");
  await page.setInputFiles("#load-map", { name: "binary.map", mimeType: "application/octet-stream", buffer: Buffer.from([0, 1, 2, 3, 0xff, 0xfe, 0, 10, 13]) });
  await page.waitForFunction(() => /binary\.map/.test(document.getElementById("messages").textContent));
  const b = await page.textContent("#messages");
  assert.match(b, /binary file, not a text \.map file/, b);
  assert.doesNotMatch(b, /\\u\{|\\0/, b);
  assert.deepEqual(errors, []);
  await context.close();
});
