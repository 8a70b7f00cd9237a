// The workbench teaches (issue 11): a first visit opens the first lesson at event 0 with one
// sentence saying what to do; lessons pause by themselves at the moments they are about; the
// settings are one click away (progressive disclosure); at 1024×768, also with Large type, the
// maps, the highlighted pseudo-code line and the inspector share one screen; the reasons next
// to the page's claims, the paper's numbers in the Experiment, and a failing Experiment map
// opened in the panes. Each checks what the page shows, against an independent oracle (the
// same wasm in Node) where there is one.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser } from "./helpers/browser.mjs";
import { openPage, settle, PAGE_FILE_URL, requirePkg, screenshot, wasmInNode, ALL_PANELS } from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

const rect = (page, sel) => page.$eval(sel, (e) => { const r = e.getBoundingClientRect(); return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height }; });
/** Whether an element is drawn (display, size) and lies wholly inside the viewport. */
const inViewport = (page, sel) => page.$eval(sel, (e) => {
  const r = e.getBoundingClientRect();
  return r.width > 0 && r.height > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight + 0.5 && r.right <= innerWidth + 0.5;
});

/** Event index (1-based) of the first event of `kind` of a search, and its length, from the Node oracle. */
function oracleEvents(mapText, start, goal, opts) {
  const { Grid, Search } = wasmInNode();
  const g = Grid.fromMap(mapText);
  const s = new Search(g, start.x, start.y, goal.x, goal.y, opts);
  const first = {};
  const expansions = [];
  let k = 0, last = null;
  for (;;) {
    const r = s.step(1);
    if (!r.last || s.eventIndex === k) break;
    k = s.eventIndex;
    last = r.last;
    if (first[last.kind] === undefined) first[last.kind] = k;
    if (last.kind === "expand") expansions.push(k);
  }
  const out = { first, expansions, total: k, end: last && last.kind };
  s.free();
  g.free();
  return out;
}

/** Plays (Space, nothing focused) until the timeline pauses; returns where it stopped. */
async function playToPause(page) {
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.keyboard.press("Space");
  await page.waitForFunction(() => !CA.app.timeline.playing, null, { timeout: 30000 });
  await settle(page);
  return page.evaluate(() => ({
    t: CA.app.timeline.t, total: CA.app.timeline.total,
    say: document.getElementById("lesson-say").textContent,
    stop: document.getElementById("lesson-say").dataset.stop,
    kind: document.getElementById("lesson-say").dataset.kind,
  }));
}

/** Sets the playback speed (events per second) through the slider. */
async function setSpeed(page, value) {
  await page.$eval("#pb-speed", (s, v) => { s.value = String(v); s.dispatchEvent(new Event("input", { bubbles: true })); }, value);
}

test("a first visit opens lesson 1 at event 0, says what to do, and shows the lessons, panes, playback and comparison only", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { firstVisit: true, viewport: { width: 1440, height: 900 } });
  const st = await page.evaluate(() => ({
    t: CA.app.timeline.t, total: CA.app.timeline.total, hash: location.hash,
    algos: CA.app.panes.map((p) => p.opts.algorithm), size: [CA.app.model.width, CA.app.model.height],
    walls: CA.app.model.toText().split("\n").slice(4).join("").replace(/[^@]/g, "").length,
  }));
  assert.equal(st.t, 0, "at event 0, not at the end of a search");
  assert.ok(st.total > 100);
  assert.equal(st.hash, "#lesson=open");
  assert.deepEqual(st.algos, ["astar", "improved"]);
  assert.deepEqual(st.size, [48, 48]);
  assert.equal(st.walls, 0, "lesson 1's open field");
  assert.equal(await page.getAttribute("#lesson-open", "aria-pressed"), "true");
  const say = await page.textContent("#lesson-say");
  assert.match(say, /^Press Play \(Space\)/, "one sentence saying what to do");
  assert.ok(await inViewport(page, "#lesson-say"), "the sentence is on screen");
  // The default view: lessons, both panes, playback, the comparison; nothing else.
  for (const sel of ["#lesson-bar", "#pane-0 canvas", "#pane-1 canvas", "#playback", "#compare-line"]) assert.ok(await page.isVisible(sel), sel);
  for (const sel of ["#map-panel", "#planner-0", "#planner-1", "#exact", "#experiment"]) assert.equal(await page.isVisible(sel), false, `${sel} is hidden until asked for`);
  assert.equal(await page.$eval(".sidebar", (e) => getComputedStyle(e).display), "none", "no empty settings column");
  const controls = await page.$$eval("input, select, button, [role=button]", (xs) => xs.filter((x) => x.getClientRects().length > 0 && getComputedStyle(x).visibility !== "hidden").length);
  console.log(`# visible controls on a first visit: ${controls}`);
  await screenshot(page, "page-lessons-first-visit-1440.png");
  assert.deepEqual(errors, []);
  // A returning visit (something kept) opens where it was, not on lesson 1.
  await page.evaluate(() => localStorage.setItem("cosine-astar.page.v1", JSON.stringify({ v: 1, compare: true })));
  await page.goto(PAGE_FILE_URL);
  await settle(page);
  assert.notEqual(await page.evaluate(() => location.hash), "#lesson=open");
  await context.close();
});

test("lesson 2 pauses by itself at the first filtered cell, when B's OPEN runs empty, and when A finds the path; Play continues", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=gap", { firstVisit: true });
  await setSpeed(page, 100); // 20 000 events a second: one frame would pass every stop
  const { mapText, start, goal } = await page.evaluate(() => ({ mapText: CA.app.model.toText(), start: CA.app.model.start, goal: CA.app.model.goal }));
  const a = oracleEvents(mapText, start, goal, { algorithm: "astar" });
  const b = oracleEvents(mapText, start, goal, { algorithm: "improved", filter: "strict" });
  assert.equal(b.end, "exhausted");
  assert.equal(a.end, "found");
  const want = [["first-filter", b.first.filter, /first filtered cell/], ["b-empty", b.total, /OPEN ran empty/], ["a-found", a.total, /found the way through the gap/]];
  for (const [id, t, text] of want) {
    const at = await playToPause(page);
    assert.equal(at.t, t, `${id}: paused at event ${t}`);
    assert.equal(at.stop, id);
    assert.match(at.say, text, id);
    if (id === "first-filter") {
      // The pane shows it: the filter counter is 1, the last event was a filter.
      assert.equal(await page.textContent('#pane-1 [data-counter="filtered"]'), "1");
      assert.equal(at.kind, "stop");
      assert.match(at.say, /Press Play to go on/);
      await screenshot(page, "page-lessons-gap-first-filter.png");
    }
  }
  assert.equal(await page.evaluate(() => CA.app.timeline.atEnd), true, "the last stop is the end");
  // Stepping back before the first stop shows the sentence of event 0 again.
  await page.keyboard.press("Home");
  await settle(page);
  assert.match(await page.textContent("#lesson-say"), /^Press Play/);
  // A changed lesson no longer pauses, and says so.
  await page.evaluate(() => CA.app.setPaneOptions(1, { ...CA.app.panes[1].opts, filter: "deferred" }));
  await settle(page);
  assert.match(await page.textContent("#lesson-say"), /no longer pauses by itself/);
  const end = await playToPause(page);
  assert.equal(end.t, end.total, "plays through to the end");
  // A wall drawn in the lesson (edited in place, no rebuild) turns the stops off too.
  await page.click("#lesson-gap");
  await settle(page);
  assert.match(await page.textContent("#lesson-say"), /^Press Play/);
  await page.focus("#pane-0 canvas");
  await page.keyboard.press("ArrowUp"); // the cursor starts on S
  await page.keyboard.press("Enter");
  assert.equal(await page.evaluate(() => CA.app.model.g.isBlocked(CA.app.model.start.x, CA.app.model.start.y - 1)), true, "a wall was drawn");
  await settle(page);
  assert.match(await page.textContent("#lesson-say"), /no longer pauses by itself/);
  assert.equal(await page.evaluate(() => CA.app.guide.stopBetween(0, 1e9)), null);
  assert.deepEqual(errors, []);
  await context.close();
});

test("lesson 3 pauses when the deferred queue hands a cell back, at the moment the oracle says OPEN ran empty", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=deferred", { firstVisit: true });
  await setSpeed(page, 100);
  const { mapText, start, goal } = await page.evaluate(() => ({ mapText: CA.app.model.toText(), start: CA.app.model.start, goal: CA.app.model.goal }));
  const strict = oracleEvents(mapText, start, goal, { algorithm: "improved", filter: "strict" });
  const deferred = oracleEvents(mapText, start, goal, { algorithm: "improved", filter: "deferred" });
  const seen = [];
  for (;;) {
    const at = await playToPause(page);
    seen.push([at.stop, at.t]);
    if (at.t >= at.total) break;
  }
  // Strict and deferred are the same search until OPEN runs empty: strict ends where deferred releases.
  assert.equal(strict.total, deferred.first.release);
  assert.deepEqual(seen, [["first-filter", deferred.first.filter], ["release", deferred.first.release], ["b-found", deferred.total]]);
  const say = await page.textContent("#lesson-say");
  assert.match(say, /complete, but not always optimal: 0\.32 % mean deviation at 35 %/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("every lesson has its stops in order, inside its timeline, each with a sentence", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open", { firstVisit: true });
  for (const id of ["open", "gap", "deferred", "tie", "corners"]) {
    await page.click(`#lesson-${id}`);
    await settle(page);
    const stops = await page.evaluate(() => CA.app.guide.stops.map((s) => s.t));
    const total = await page.evaluate(() => CA.app.timeline.total);
    assert.ok(stops.length >= 2, `${id}: ${stops.length} stops`);
    for (let k = 0; k < stops.length; k++) {
      assert.ok(stops[k] > 0 && stops[k] <= total && (k === 0 || stops[k] > stops[k - 1]), `${id}: stops ${stops}`);
      await page.evaluate((t) => CA.app.timeline.seek(t), stops[k]);
      await settle(page);
      const say = await page.textContent("#lesson-say");
      assert.ok(say.length > 40 && !/undefined|NaN/.test(say), `${id} stop ${k}: "${say}"`);
    }
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test("settings are one click away: each Show button opens its section, by mouse or keyboard, and the choice is kept", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { firstVisit: true, viewport: { width: 1440, height: 900 } });
  const sections = { planners: ["#planner-0", "#planner-1"], map: ["#map-panel"], exact: ["#exact"], experiment: ["#experiment"] };
  for (const [id, sels] of Object.entries(sections)) {
    assert.equal(await page.getAttribute(`#show-${id}`, "aria-expanded"), "false", id);
    for (const s of sels) assert.equal(await page.isVisible(s), false, s);
  }
  // Keyboard: Tab reaches the buttons; Enter and Space toggle.
  await page.focus("#show-map");
  await page.keyboard.press("Enter");
  assert.equal(await page.getAttribute("#show-map", "aria-expanded"), "true");
  assert.ok(await page.isVisible("#map-panel"));
  assert.ok(await page.isVisible("#map-width"), "the map fields can be used");
  await page.focus("#show-experiment");
  await page.keyboard.press(" ");
  assert.ok(await page.isVisible("#exp-run"));
  assert.equal(await page.evaluate(() => CA.app.timeline.playing), false, "Space on the button did not start playing");
  await page.click("#show-planners");
  assert.ok(await page.isVisible("#planner-0 select"));
  assert.ok(await page.isVisible("#planner-1 select"));
  // Kept: after a reload the same sections are open, the others closed.
  await page.waitForTimeout(400);
  await page.reload();
  await settle(page);
  const open = await page.$$eval(".more-bar button.more", (bs) => bs.filter((b) => b.getAttribute("aria-expanded") === "true").map((b) => b.id));
  assert.deepEqual(open.sort(), ["show-experiment", "show-map", "show-planners"]);
  assert.equal(await page.isVisible("#exact"), false);
  await page.click("#show-map");
  assert.equal(await page.isVisible("#map-panel"), false, "a second click hides it again");
  await screenshot(page, "page-lessons-disclosure-1440.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("a link carries the sections shown (show=), and a bad name is said", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#w=20&h=20&rate=0.1&seed=2&a=astar&b=improved&cmp=1&show=exact,map", { firstVisit: true });
  assert.ok(await page.isVisible("#exact"));
  assert.ok(await page.isVisible("#map-panel"));
  assert.equal(await page.isVisible("#planner-0"), false);
  assert.equal(await page.isVisible("#experiment"), false);
  assert.match(await page.evaluate(() => location.hash), /&show=map,exact$/);
  await page.click("#show-planners");
  await page.waitForFunction(() => /&show=planners,map,exact$/.test(location.hash));
  await page.click("#show-map");
  await page.click("#show-exact");
  await page.click("#show-planners");
  await page.waitForFunction(() => !/show=/.test(location.hash));
  assert.deepEqual(errors, []);
  await context.close();
  const bad = await openPage(browser, PAGE_FILE_URL + "#w=20&h=20&rate=0.1&seed=2&show=exact,nope", { firstVisit: true });
  const text = await bad.page.textContent("#messages");
  assert.match(text, /show=exact,nope” names no section “nope” \(sections: planners, map, exact, experiment, views\)/);
  assert.deepEqual(bad.errors, []);
  await bad.context.close();
});

for (const large of [false, true]) {
  test(`1024×768${large ? " with Large type" : ""}: both maps, the highlighted pseudo-code line and the inspector's numbers on one screen`, async () => {
    const context = await browser.newContext({ viewport: { width: 1024, height: 768 } });
    if (large) await context.addInitScript(() => { if (!localStorage.getItem("cosine-astar.page.v1")) localStorage.setItem("cosine-astar.page.v1", JSON.stringify({ v: 1, largeType: true })); });
    const { page, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=gap", { context, firstVisit: true });
    // Event 0: the OPEN lists say what comes instead of an empty table.
    for (const i of [0, 1]) assert.match(await page.textContent(`#pane-${i} .open-table tbody`), /first event puts S into OPEN/, `pane ${i} at event 0`);
    assert.match(await page.textContent("#pane-0 .open-list-head"), /before the first event/);
    await page.evaluate(() => CA.app.timeline.seek(400));
    await settle(page);
    await page.waitForTimeout(100);
    for (const sel of ["#pane-0 canvas", "#pane-1 canvas", "#pseudo-code li.hl", "#event-line", "#inspector table.insp tbody tr:nth-child(3)"]) {
      assert.ok(await inViewport(page, sel), `${sel} is on screen: ${JSON.stringify(await rect(page, sel))}`);
    }
    const c = await rect(page, "#pane-0 canvas");
    assert.ok(c.height >= (large ? 230 : 280), `the maps are large enough: ${c.height} px`);
    const c1 = await rect(page, "#pane-1 canvas");
    assert.ok(Math.abs(c1.width - c.width) < 1 && Math.abs(c1.height - c.height) < 1, `both maps at the same scale: ${c.width}×${c.height}, ${c1.width}×${c1.height}`);
    // Large type: no counter name is cut short.
    const cut = await page.$$eval(".pane .counter dt", (ds) => ds.filter((d) => d.scrollWidth > d.clientWidth + 1).map((d) => d.textContent));
    if (large) assert.deepEqual(cut, [], "counter names are whole");
    await screenshot(page, `page-lessons-1024x768${large ? "-large" : ""}.png`);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test("the reasons next to the claims, and deferred's cost where it is offered", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  // ω on a 4-grid: the parity of F.
  await page.click("#planner-1 .opt-omega details.reason summary");
  const omega = await page.textContent("#planner-1 .opt-omega details.reason");
  assert.match(omega, /parity/);
  assert.match(omega, /differ by at\s+least 2/);
  assert.ok(await page.isVisible("#planner-1 .opt-omega details.reason p"));
  // The MILP's LP: total unimodularity.
  const lp = await page.textContent("#exact-why");
  assert.match(lp, /node–arc incidence matrix/);
  assert.match(lp, /totally unimodular/);
  // Deferred: complete but not always optimal, with the measured number, in the planner and the Experiment.
  for (const sel of ["#planner-1 .deferred-note", "#experiment .deferred-note"]) {
    const t = await page.textContent(sel);
    assert.match(t, /complete .* but not always optimal: 0\.32 % mean deviation .* 35 % obstacles with random pairs/, sel);
  }
  assert.match(await page.$eval('#planner-1 select[id$="filter"] option[value="deferred"]', (o) => o.textContent), /not always optimal/);
  assert.deepEqual(errors, []);
  await context.close();
});

/** Fills the Experiment form and runs it to the end. */
async function runExperiment(page, { size, rates, maps, seed, pairs, algos }) {
  await page.fill("#exp-size", String(size));
  await page.fill("#exp-rates", rates.join(", "));
  await page.fill("#exp-maps", String(maps));
  await page.fill("#exp-seed", String(seed));
  await page.selectOption("#exp-pairs", pairs);
  for (const box of await page.$$('input[name="exp-algo"]')) {
    const v = await box.getAttribute("value");
    if ((await box.isChecked()) !== algos.includes(v)) await box.click();
  }
  await page.click("#exp-run");
  await page.waitForFunction(() => CA.app.experiment.status === "done", null, { timeout: 120000 });
}

test("the Experiment states the paper's numbers next to what the run measured, with a verdict", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await runExperiment(page, { size: 30, rates: [0.2, 0.35], maps: 6, seed: 1, pairs: "corners", algos: ["bfs", "astar", "improved-strict"] });
  const rows = await page.$$eval("#exp-claims tbody tr", (trs) => trs.map((tr) => ({ claim: tr.dataset.claim, cells: [...tr.cells].map((c) => c.textContent) })));
  const report = await page.evaluate(() => CA.app.experiment.report);
  const row = (a, r) => report.rows.find((x) => x.algorithm === a && x.rate === r);
  assert.equal(rows.length, 2);
  const [time, dev] = rows;
  assert.equal(time.claim, "time");
  assert.match(time.cells[0], /77 % less time than A\* at 35 %/);
  const ratio = row("improved-strict", 0.35).time_ratio_vs_astar;
  assert.match(time.cells[1], new RegExp(`time ratio ${ratio.toFixed(2).replace(".", "\\.")}`));
  assert.equal(time.cells[2], ratio <= 0.3 ? "confirmed" : ratio < 1 ? "not confirmed: faster, but far from 77 %" : "not confirmed: slower than A*");
  assert.match(dev.cells[0], /0\.0012 % at 20 %/);
  const d = row("improved-strict", 0.2).mean_deviation;
  assert.match(dev.cells[1], new RegExp(`mean deviation ${(d * 100).toFixed(4).replace(".", "\\.")} %`));
  if (d === 0) assert.match(dev.cells[2], /^not confirmed: 0 here/);
  await screenshot(page, "page-lessons-experiment-claims.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("a failing map of the Experiment opens in the panes with one click: the same map and endpoints, strict failing", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  const settings = { size: 30, rates: [0.35], maps: 8, seed: 3, pairs: "random", algos: ["bfs", "astar", "improved-strict"] };
  await runExperiment(page, settings);
  const items = await page.$$eval(".exp-fail-list li", (lis) => lis.map((li) => ({ rate: Number(li.dataset.rate), map: Number(li.dataset.map), algorithm: li.dataset.algorithm, text: li.textContent })));
  // The oracle: the same experiment in Node, its failures and their maps.
  const { Experiment, Grid, Search } = wasmInNode();
  const exp = new Experiment({ size: 30, rates: [0.35], maps: 8, seed: 3, pairs: "random", algorithms: ["bfs", "astar", "improved-strict"], minBatchUs: 0, batches: 1,
    options: { tie: "fifo", omega: 1, minCos: 0.5 } });
  while (exp.step());
  const want = JSON.parse(JSON.stringify(exp.failures())); // out of the Node vm's realm
  assert.ok(want.length > 0, "strict fails on some of these maps");
  assert.deepEqual(items.map((i) => [i.rate, i.map, i.algorithm]), want.map((f) => [f.rate, f.mapIndex, f.algorithm]));
  const f = want[0];
  const drawn = JSON.parse(JSON.stringify(exp.drawMap(f.rate, f.mapIndex)));
  exp.free();
  await page.click("#exp-open-0");
  await settle(page);
  const st = await page.evaluate(() => ({
    map: CA.app.model.toText(), start: CA.app.model.start, goal: CA.app.model.goal,
    algos: CA.app.panes.map((p) => [p.opts.algorithm, p.opts.filter]), atEnd: CA.app.timeline.atEnd,
    found: CA.app.panes.map((p) => p.finalFound),
  }));
  const norm = (t) => t.split("\n").slice(4).join("\n").trim();
  assert.equal(norm(st.map), norm(drawn.text), "the experiment's map, cell for cell");
  assert.deepEqual([st.start, st.goal], [drawn.start, drawn.goal]);
  assert.deepEqual(st.algos, [["astar", "strict"], ["improved", "strict"]]);
  assert.ok(st.atEnd, "at the end: the outcome is on screen");
  assert.deepEqual(st.found, [true, false]);
  // Pane B says it failed where a path exists; pane A's length is BFS's.
  assert.match(await page.textContent("#pane-1 .callout"), /No path found — but one exists/);
  assert.equal(await page.textContent('#pane-1 [data-counter="result"]'), "no path");
  const g = Grid.fromMap(drawn.text);
  const s = new Search(g, drawn.start.x, drawn.start.y, drawn.goal.x, drawn.goal.y, { algorithm: "improved", filter: "strict" });
  assert.equal(s.run().found, false, "the oracle's strict search fails on it too");
  s.free();
  g.free();
  assert.ok(await page.isVisible("#pane-1 canvas"));
  assert.match(await page.textContent("#lesson-say"), new RegExp(`Experiment map ${f.mapIndex} at 35 % obstacles: pane B \\(improved-strict\\) found no path`));
  await screenshot(page, "page-lessons-experiment-failure-opened.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("ACO never appears among the Experiment's failing maps: its ants back up out of dead ends, so on a map BFS solves one always reaches E", () => {
  // The hardest settings for the colony: one ant, one iteration, 35 % walls, random pairs,
  // 4- and 8-connected. Every map the experiment draws has a path (BFS found it), and ACO
  // finds one on each, so there is no ACO run to reproduce from the failure list (the
  // list names the strict filter's failures).
  const { Experiment } = wasmInNode();
  for (const neighborhood of [4, 8]) {
    const exp = new Experiment({ size: 30, rates: [0.35], maps: 20, seed: 5, pairs: "random", algorithms: ["bfs", "aco", "improved-strict"], minBatchUs: 0, batches: 1,
      options: { neighborhood, aco: { ants: 1, iterations: 1 } } });
    while (exp.step());
    const failures = JSON.parse(JSON.stringify(exp.failures()));
    const report = JSON.parse(JSON.stringify(exp.report()));
    exp.free();
    const aco = report.rows.find((r) => r.algorithm === "aco");
    assert.equal(aco.success_rate, 1, `${neighborhood}-connected: ACO solved every map`);
    assert.deepEqual(failures.filter((f) => f.algorithm === "aco"), []);
    if (neighborhood === 4) assert.ok(failures.some((f) => f.algorithm === "improved-strict"), "the list does name failures (strict's)");
  }
});
