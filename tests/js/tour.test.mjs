// The tour (www/tour.html) in headless chromium, from file:// and over HTTP, at a desktop and a
// phone size: every figure draws its map, nothing logs an error, nothing scrolls sideways, the
// formulas are MathML, every number quoted in the text is filled in by the live figures, and
// each figure's claim holds when checked against a planner of our own in the same page
// (section 6: strict reports no path, BFS finds one, deferred the same length; section 7: the
// corner map filters nothing; section 8: the MILP's length is BFS's; predict mode accepts the
// planner's next expansion, for every tie-break, and nothing else). Screenshots of every
// section go to test-artifacts/.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { existsSync, mkdirSync } from "node:fs";
import { join } from "node:path";
import { launchBrowser, serveDir, fileUrl, ROOT_DIR, WWW_DIR } from "./helpers/browser.mjs";

const ARTIFACTS = join(ROOT_DIR, "test-artifacts");
const SIZES = [
  ["desktop", 1440, 900],
  ["phone", 390, 844],
];
const FIGURES = ["grid", "search", "open", "cosine", "filter", "fail", "corner", "experiment", "milp"];
const MAP_FIGURES = FIGURES.filter((f) => f !== "experiment");
const TIES = ["fifo", "lifo", "high-g", "low-g"];

let browser;
let server;
before(async () => {
  assert.ok(existsSync(join(WWW_DIR, "dist", "tour.js")), "www/dist/tour.js missing: run ./tasks.sh build");
  mkdirSync(ARTIFACTS, { recursive: true });
  browser = await launchBrowser();
  server = await serveDir(WWW_DIR);
});
after(async () => {
  await browser?.close();
  await server?.close();
});

/** Opens the tour; returns the page and the list of console errors / page errors seen. */
async function open(url, width, height) {
  const page = await browser.newPage({ viewport: { width, height } });
  const errors = [];
  page.on("console", (m) => {
    if (m.type() === "error") errors.push("console: " + m.text());
  });
  page.on("pageerror", (e) => errors.push("pageerror: " + e.message));
  await page.goto(url);
  await page.waitForFunction((n) => window.CA && window.CA.figures && Object.keys(window.CA.figures).length === n, FIGURES.length);
  // Each figure fits its canvas on the frame after layout.
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  return { page, errors };
}

/** The planner's own expansion order for a map of the tour and options (ids). */
async function expansions(page, map, options) {
  return page.evaluate(
    ([map, options]) => {
      const { wasm, MAPS } = window.CA;
      const m = MAPS[map];
      const grid = wasm.Grid.random(m.width, m.height, m.rate, m.seed, m.start.x, m.start.y, m.goal.x, m.goal.y);
      const s = new wasm.Search(grid, m.start.x, m.start.y, m.goal.x, m.goal.y, options);
      const out = [];
      let ch;
      do {
        ch = s.step(1);
        if (ch.events && ch.last && ch.last.kind === "expand") out.push(ch.last.cell);
      } while (!ch.finished);
      s.free();
      grid.free();
      return out;
    },
    [map, options],
  );
}

/** A planner of our own run to the end on a tour map: { found, length, expanded, filtered }. */
async function runOwn(page, map, options) {
  return page.evaluate(
    ([map, options]) => {
      const { wasm, MAPS } = window.CA;
      const m = MAPS[map];
      const grid = wasm.Grid.random(m.width, m.height, m.rate, m.seed, m.start.x, m.start.y, m.goal.x, m.goal.y);
      const s = new wasm.Search(grid, m.start.x, m.start.y, m.goal.x, m.goal.y, options);
      const r = s.run();
      const out = { found: r.found, length: r.length, expanded: r.counters.expanded, filtered: r.counters.filtered };
      s.free();
      grid.free();
      return out;
    },
    [map, options],
  );
}

/** Clicks cell (x, y) of a figure's canvas. */
async function clickCell(page, fig, x, y) {
  await page.evaluate((fig) => window.CA.figures[fig].canvas.scrollIntoView({ block: "center" }), fig);
  const [cx, cy] = await page.evaluate(
    ([fig, x, y]) => {
      const f = window.CA.figures[fig];
      const rect = f.canvas.getBoundingClientRect();
      const [px, py] = f.r.center(x, y);
      return [rect.left + (px * rect.width) / f.canvas.width, rect.top + (py * rect.height) / f.canvas.height];
    },
    [fig, x, y],
  );
  await page.mouse.click(cx, cy);
}

/** The free neighbours of E in §1's figure, from the figure's own grid: [[x, y], …]. */
function goalNeighbours(page) {
  return page.evaluate(() => {
    const f = window.CA.figures.grid, { x, y } = f.spec.goal, out = [];
    for (const [dx, dy] of [[1, 0], [0, 1], [-1, 0], [0, -1]]) {
      const [nx, ny] = [x + dx, y + dy];
      if (nx >= 0 && ny >= 0 && nx < f.spec.width && ny < f.spec.height && !f.grid.isBlocked(nx, ny)) out.push([nx, ny]);
    }
    return out;
  });
}

/** Moves a figure's slider (data-role `role`) to `value`, as a drag does (an input event). */
function setSlider(page, fig, role, value) {
  return page.$eval(`figure[data-figure="${fig}"] input[data-role="${role}"]`, (input, value) => {
    input.value = String(value);
    input.dispatchEvent(new Event("input"));
  }, value);
}

/** Predict mode on figure `fig`: alternately the planner's next cell (accepted) and another one (refused). */
async function checkPredict(page, fig, order, width, steps) {
  const box = `figure[data-figure="${fig}"]`;
  await page.check(`${box} input[data-role="predict"]`);
  const k0 = await page.evaluate((fig) => window.CA.figures[fig].stepper.k, fig);
  assert.equal(k0, 0, `${fig}: predict starts at the first expansion`);
  const score = async () => (await page.textContent(`${box} [data-role="score"]`)).match(/^Score: (\d+) of (\d+)$/).slice(1).map(Number);
  const [right0, tries0] = await score();
  let right = 0;
  for (let i = 0; i < Math.min(steps, order.length); i++) {
    const next = order[i];
    const nx = next % width, ny = Math.floor(next / width);
    if (fig === "open") {
      // The OPEN list beside the map is in the planner's order: its first row is the next expansion.
      assert.equal(await page.getAttribute(`${box} .open-list li:first-child`, "data-cell"), `${nx},${ny}`, `§3: step ${i}: the list's first row is the planner's next cell`);
      assert.equal(await page.locator(`${box} .open-list li.next`).count(), 1);
    }
    if (i % 2 === 0) {
      await clickCell(page, fig, nx, ny);
      right++;
      assert.match(await page.textContent(`${box} .predict-feedback`), /^Right!/, `${fig}: step ${i}: the planner's next cell (${nx}, ${ny}) is accepted`);
    } else {
      // Another cell: an OPEN one with the same F when there is one (a tie), else any other.
      const other = await page.evaluate(
        ([fig, next]) => {
          const s = window.CA.figures[fig].stepper;
          const open = s.openList().entries;
          const it = open.find((c) => c.cell === next);
          const tied = open.find((c) => c.cell !== next && it && Math.abs(c.f - it.f) < 1e-9);
          const any = open.find((c) => c.cell !== next);
          const c = tied || any || { x: next % s.width === 0 ? 1 : 0, y: Math.floor(next / s.width) };
          return [c.x, c.y];
        },
        [fig, next],
      );
      await clickCell(page, fig, other[0], other[1]);
      assert.match(await page.textContent(`${box} .predict-feedback`), new RegExp(`^Not that one: the planner takes \\(${nx}, ${ny}\\)`), `${fig}: step ${i}: (${other}) is refused`);
    }
    const k = await page.evaluate((fig) => window.CA.figures[fig].stepper.k, fig);
    assert.equal(k, i + 1, `${fig}: the figure takes the planner's step after each pick`);
    assert.deepEqual(await score(), [right0 + right, tries0 + i + 1], `${fig}: the score counts the right picks`);
  }
  await page.uncheck(`${box} input[data-role="predict"]`);
}

for (const mode of ["file", "http"]) {
  for (const [sizeName, width, height] of SIZES) {
    test(`tour over ${mode} at ${width}×${height}: figures, MathML, live numbers, no errors, no overflow`, async () => {
      const url = mode === "file" ? fileUrl(WWW_DIR, "tour.html") : server.url + "tour.html";
      const { page, errors } = await open(url, width, height);
      try {
        // No figure failed to start, every map figure drew a map (wall pixels and more).
        assert.equal(await page.locator(".fig-error").count(), 0, "no figure reports a start-up error");
        for (const fig of MAP_FIGURES) {
          await page.evaluate((fig) => document.querySelector(`figure[data-figure="${fig}"]`).scrollIntoView(), fig);
          const drawn = await page.evaluate((fig) => {
            const c = document.querySelector(`figure[data-figure="${fig}"] canvas.map`);
            if (!c || !c.width || !c.height) return { ok: false, why: "no canvas" };
            const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
            const colours = new Set();
            let wall = 0;
            for (let i = 0; i < d.length; i += 4 * 7) {
              colours.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
              if (d[i] === 0x3a && d[i + 1] === 0x3a && d[i + 2] === 0x3a) wall++;
            }
            return { ok: colours.size > 4 && wall > 0, colours: colours.size, wall, w: c.getBoundingClientRect().width };
          }, fig);
          assert.ok(drawn.ok, `${fig}: the canvas shows a map (${JSON.stringify(drawn)})`);
          assert.ok(drawn.w <= width, `${fig}: the canvas fits the viewport`);
        }
        // MathML, rendered (Chromium lays out <math> natively).
        const maths = await page.evaluate(() => [...document.querySelectorAll("math")].map((m) => m.getBoundingClientRect().width));
        assert.ok(maths.length >= 6, `MathML formulas present (${maths.length})`);
        assert.ok(maths.every((w) => w > 10), "every formula is laid out");
        // Every number quoted in the text came from a figure.
        const unfilled = await page.evaluate(() => [...document.querySelectorAll("[data-live]")].filter((n) => !n.textContent || n.textContent === "…").map((n) => n.dataset.live));
        assert.deepEqual(unfilled, [], "every live number is filled in");
        // No sideways scrolling.
        const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
        assert.ok(overflow <= 0, `no horizontal overflow (${overflow} px)`);
        // The numbers of the text against planners of our own.
        const num = (key) => page.evaluate((key) => document.querySelector(`[data-live="${key}"]`).textContent, key);
        for (const a of ["bfs", "dijkstra", "astar"]) {
          const own = await runOwn(page, "search", a === "bfs" ? { algorithm: a } : { algorithm: a, tie: "fifo" });
          assert.equal(await num(`s2-${a}-expanded`), String(own.expanded), `§2: ${a} expansions`);
        }
        for (const t of TIES) {
          const own = await runOwn(page, "ties", { algorithm: "astar", tie: t });
          assert.equal(await num(`s3-${t}-expanded`), String(own.expanded), `§3: A* ${t} expansions`);
        }
        if (sizeName === "desktop") {
          for (const id of ["s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8", "s9"]) {
            await page.locator("#" + id).screenshot({ path: join(ARTIFACTS, `tour-${mode}-${sizeName}-${id}.png`) });
          }
        } else {
          await page.screenshot({ path: join(ARTIFACTS, `tour-${mode}-${sizeName}.png`), fullPage: true });
        }
        assert.deepEqual(errors, [], "no console error or page error");
      } finally {
        await page.close();
      }
    });
  }
}

test("§6: strict reports no path, its BFS finds one, deferred finds the same length", async () => {
  const { page, errors } = await open(fileUrl(WWW_DIR, "tour.html"), 1440, 900);
  try {
    const row = (k) => page.evaluate((k) => {
      const tr = document.querySelector(`figure[data-figure="fail"] tr[data-run="${k}"]`);
      return { found: tr.dataset.found, length: tr.dataset.length };
    }, k);
    const strict = await row("strict"), bfs = await row("bfs"), deferred = await row("deferred");
    assert.equal(strict.found, "false", "strict improved A* reports no path");
    assert.equal(bfs.found, "true", "BFS finds a path");
    assert.equal(deferred.found, "true", "deferred finds a path");
    assert.equal(deferred.length, bfs.length, "of the same length");
    // The same on planners of our own.
    const own = {
      strict: await runOwn(page, "fail", { algorithm: "improved", filter: "strict", tie: "fifo" }),
      bfs: await runOwn(page, "fail", { algorithm: "bfs" }),
      deferred: await runOwn(page, "fail", { algorithm: "improved", filter: "deferred", tie: "fifo" }),
    };
    assert.equal(own.strict.found, false);
    assert.ok(own.strict.filtered > 0, "it filtered something");
    assert.equal(String(own.bfs.length), bfs.length);
    assert.equal(own.deferred.length, own.bfs.length);
    const text = await page.evaluate(() => ({
      bfs: document.querySelector('[data-live="s6-bfs-length"]').textContent,
      deferred: document.querySelector('[data-live="s6-deferred-length"]').textContent,
      filtered: document.querySelector('[data-live="s6-strict-filtered"]').textContent,
    }));
    assert.deepEqual(text, { bfs: String(own.bfs.length), deferred: String(own.deferred.length), filtered: `${own.strict.filtered} cell${own.strict.filtered === 1 ? "" : "s"}` });
    // Play starts the strict run; the slider's end shows the failure.
    await page.click('figure[data-figure="fail"] button[data-role="play"]');
    await page.waitForFunction(() => window.CA.figures.fail.stepper.k >= 2);
    await page.$eval('figure[data-figure="fail"] input[data-role="time"]', (input) => {
      input.value = input.max;
      input.dispatchEvent(new Event("input"));
    });
    assert.ok(await page.evaluate(() => window.CA.figures.fail.stepper.finished));
    assert.match(await page.textContent('figure[data-figure="fail"] .fig-status'), /no path found/);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("§7: the corner figure filters 0 cells, and the small experiment never fires the filter with corners", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const summary = await page.evaluate(() => document.querySelector('figure[data-figure="corner"] [data-role="summary"]').dataset);
    assert.equal(summary.filtered, "0");
    assert.ok(Number(summary.minCos) >= Math.SQRT1_2 - 1e-9, `every free cell within 45° (min cos ${summary.minCos})`);
    const own = await runOwn(page, "corner", { algorithm: "improved", filter: "strict", tie: "fifo" });
    assert.deepEqual([own.found, own.filtered], [true, 0]);
    await page.selectOption('figure[data-figure="experiment"] select[data-role="size"]', "20");
    await page.selectOption('figure[data-figure="experiment"] select[data-role="maps"]', "3");
    await page.click('figure[data-figure="experiment"] button[data-role="run"]');
    await page.waitForSelector('figure[data-figure="experiment"] [data-role="claims"]', { timeout: 120_000 });
    const fired = await page.$$eval('figure[data-figure="experiment"] td[data-key="fired-corners"]', (tds) => tds.map((t) => t.textContent));
    assert.equal(fired.length, 6);
    assert.ok(fired.every((t) => /^0 of 3$/.test(t)), `corners: 0 maps where the filter fired (${fired})`);
    const claims = await page.$$eval('figure[data-figure="experiment"] [data-claim]', (li) => li.map((l) => [l.dataset.claim, l.dataset.confirmed]));
    assert.equal(claims.length, 3);
    // The goal is E throughout the tour (G is the cost from S).
    const claimText = await page.textContent('figure[data-figure="experiment"] [data-role="claims"]');
    assert.match(claimText, /deferred variant (reaches E on every map|misses some maps)/);
    assert.doesNotMatch(claimText, /reaches G\b/);
    // The time claim puts the expansions beside the time ratio and names the real cause of
    // the gap (A*'s whole-number F runs a faster loop), not the cosine.
    const timeClaim = await page.textContent('figure[data-figure="experiment"] [data-claim="time"]');
    assert.match(timeClaim, /expands \d+ cells on average to A\*'s \d+/);
    assert.match(timeClaim, /Most of the time gap is this program, not the paper's idea/);
    assert.doesNotMatch(timeClaim, /computes a cosine/);
    // Its command line breaks between words only, here and at a phone's width.
    for (const width of [1440, 390]) {
      await page.setViewportSize({ width, height: 900 });
      const split = await page.$$eval("code.command span", (spans) => spans.filter((s) => s.getClientRects().length > 1).map((s) => s.textContent));
      assert.deepEqual(split, [], `no word of a command line broken across lines at ${width} px`);
      assert.ok((await page.locator("code.command").count()) >= 7, "the commands of §7 and §9");
      // Every column of the results, the time ratio last, is on screen (20×20 maps).
      const [inner, box] = await page.$eval('figure[data-figure="experiment"] .table-scroll', (e) => [e.scrollWidth, e.clientWidth]);
      assert.ok(inner <= box, `the results table fits at ${width} px (${inner} > ${box})`);
    }
    await page.setViewportSize({ width: 1440, height: 900 });
    assert.ok(await page.locator('figure[data-figure="experiment"] svg.chart').count() >= 4, "the charts are drawn");
    await page.locator("#s7").screenshot({ path: join(ARTIFACTS, "tour-experiment-run.png") });
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("§8: the MILP's length equals BFS's", async () => {
  const { page, errors } = await open(fileUrl(WWW_DIR, "tour.html"), 390, 844);
  try {
    await page.click('figure[data-figure="milp"] button[data-role="solve"]');
    const d = await page.evaluate(() => document.querySelector('figure[data-figure="milp"] [data-role="milp-result"]').dataset);
    const bfs = await runOwn(page, "milp", { algorithm: "bfs" });
    const milp = await runOwn(page, "milp", { algorithm: "milp" });
    assert.ok(bfs.found);
    assert.equal(d.length, String(bfs.length), "the figure's exact length is BFS's");
    assert.equal(milp.length, bfs.length);
    const vars = await page.evaluate(() => window.CA.figures.milp.arcs.length);
    assert.equal(await page.textContent('[data-live="s8-variables"]'), String(vars), "one variable per arrow drawn");
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("predict mode accepts exactly the planner's next expansion (§2, §3 with every tie-break, §5)", async () => {
  const { page, errors } = await open(fileUrl(WWW_DIR, "tour.html"), 1440, 900);
  try {
    const width = 20;
    // §2, BFS then A*.
    await checkPredict(page, "search", await expansions(page, "search", { algorithm: "bfs" }), width, 6);
    await page.selectOption('figure[data-figure="search"] select[data-role="algo"]', "astar");
    await checkPredict(page, "search", await expansions(page, "search", { algorithm: "astar", tie: "fifo" }), width, 6);
    // §3, every tie-break: the order differs, and the figure follows the planner's.
    const orders = {};
    for (const t of TIES) {
      await page.selectOption('figure[data-figure="open"] select[data-role="tie"]', t);
      orders[t] = await expansions(page, "ties", { algorithm: "astar", tie: t });
      await checkPredict(page, "open", orders[t], width, 10);
    }
    assert.notDeepEqual(orders.fifo.slice(0, 20), orders["high-g"].slice(0, 20), "the tie-breaks do expand in different orders");
    // §5: strict improved A*.
    await checkPredict(page, "filter", await expansions(page, "ties", { algorithm: "improved", filter: "strict", minCos: 0.5, omega: 1, tie: "fifo" }), width, 6);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("§1: walling E in says there is no path left, in words; a wall taken back gives the length again", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const caption = () => page.textContent('figure[data-figure="grid"] figcaption');
    assert.match(await caption(), /is now \d+ steps\./);
    // E's free neighbours, from the figure's own grid.
    const around = await goalNeighbours(page);
    assert.ok(around.length > 0, "E has a free neighbour");
    for (const [x, y] of around) await clickCell(page, "grid", x, y);
    const cut = await caption();
    assert.match(cut, /no path is left/);
    assert.doesNotMatch(cut, /none|steps\./, cut);
    await clickCell(page, "grid", around[0][0], around[0][1]);
    assert.match(await caption(), /is now \d+ steps\./);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("§3: the note under OPEN names what really decides between the cells at its head, for every tie-break", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const box = 'figure[data-figure="open"]';
    let sameG = 0;
    for (const t of TIES) {
      await page.selectOption(`${box} select[data-role="tie"]`, t);
      for (let step = 0; step < 40; step++) {
        const { note, head } = await page.evaluate(() => {
          const f = window.CA.figures.open, o = f.need().openList(8);
          return { note: f.listNote.textContent, head: o.entries.map((e) => ({ f: e.f, g: e.g, tied: e.tied })) };
        });
        const sameF = head.filter((e) => e.f === head[0]?.f);
        if (t === "high-g" || t === "low-g") {
          if (sameF.length > 1 && sameF.every((e) => e.g === head[0].g)) {
            // Equal F and equal G: G cannot decide.
            assert.match(note, /G cannot decide between them, so the order of entry \(first in, first out\) does/, `${t} step ${step}: ${note}`);
            sameG++;
          } else if (sameF.length > 1 && head[0].tied === 1) {
            assert.match(note, new RegExp(`share F = .*: the ${t === "high-g" ? "larger" : "smaller"} G decides`), `${t} step ${step}: ${note}`);
          }
        } else if (head[0]?.tied > 1) {
          assert.match(note, /order of entry/, `${t} step ${step}: ${note}`);
        }
        await page.click(`${box} button[data-role="step"]`);
      }
    }
    assert.ok(sameG > 0, "some step has cells of equal F and equal G at OPEN's head");
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("every link from the tour to the workbench opens it on the figure's map with the figure's planners", async () => {
  for (const base of [server.url, fileUrl(WWW_DIR) + "/"]) {
    const { page, errors } = await open(base + "tour.html", 1440, 900);
    try {
      const links = await page.$$eval("a.workbench-link", (as) => as.map((a) => ({ href: a.getAttribute("href"), text: a.textContent })));
      // Seven figures and the six rows of §9.
      assert.ok(links.length >= 13, `${links.length} links to the workbench`);
      for (const l of links) assert.match(l.href, /^index\.html#w=\d+&h=\d+&rate=[\d.]+&seed=\d+/, `“${l.text}” links to ${l.href}`);
      // §6's link: its map and both planners arrive in the workbench.
      const want = await page.evaluate(() => {
        const m = window.CA.figures.fail.spec;
        return { width: m.width, height: m.height, seed: m.seed };
      });
      await page.click('figure[data-figure="fail"] a.workbench-link');
      await page.waitForFunction(() => window.CA && window.CA.app && window.CA.app.activePanes().every((p) => p.search));
      const got = await page.evaluate(() => {
        const a = window.CA.app, src = a.model.source;
        return { width: src.width, height: src.height, seed: src.seed, algos: a.activePanes().map((p) => p.opts.algorithm), filter: a.activePanes()[1]?.opts.filter };
      });
      assert.deepEqual({ width: got.width, height: got.height, seed: got.seed }, want, "the figure's map");
      assert.deepEqual(got.algos, ["bfs", "improved"], "the figure's planners, side by side");
      assert.equal(got.filter, "strict");
      assert.deepEqual(errors, []);
    } finally {
      await page.close();
    }
  }
});

test("the workbench links to the tour from its header and offers it on a first visit only", async () => {
  const context = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  try {
    const page = await context.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(server.url + "index.html");
    await page.waitForFunction(() => window.CA && window.CA.app);
    assert.equal(await page.getAttribute("#tour-link", "href"), "tour.html");
    assert.ok(await page.isVisible("#tour-offer"), "a first visit is offered the tour");
    // Opening the tour ends the offer.
    await page.click("#tour-offer a");
    await page.waitForFunction(() => window.CA && window.CA.figures && Object.keys(window.CA.figures).length > 0);
    await page.goto(server.url + "index.html");
    await page.waitForFunction(() => window.CA && window.CA.app);
    assert.equal(await page.locator("#tour-offer").count(), 0, "no offer once the tour was opened");
    assert.ok(await page.isVisible("#tour-link"), "the header link stays");
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});

test("check yourself: the questions of §4, §5 and §7 are answered by using the figures", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const done = (id) => page.evaluate((id) => document.querySelector(`[data-question="${id}"]`).classList.contains("done"), id);
    const slide = (fig, role, value) => setSlider(page, fig, role, value);
    for (const id of ["s4-longer", "s4-more", "s5-none", "s5-fail", "s7-move"]) assert.equal(await done(id), false, `${id} starts open`);
    // §4's paragraph follows the slider: at ω = 1 the term is a tie-break (shift below 2,
    // equal paths); at ω = 64 it says the path got longer, with the table's lengths.
    const verdict = () => page.textContent('[data-live="s4-verdict"]');
    assert.match(await page.textContent('[data-live="s4-spread"]'), /^1\.\d{4}$/, "ω = 1: the shift is below 2");
    assert.match(await verdict(), /both paths have \d+ steps/);
    assert.doesNotMatch(await verdict(), /outweighs/);
    // §4: the largest ω (64) gives a longer path and more expansions than A* on this map.
    await slide("cosine", "omega", 8);
    const [aLen, bLen] = await page.$$eval('figure[data-figure="cosine"] tr[data-run] td:first-of-type', (tds) => tds.map((t) => t.textContent.replace("path ", "")));
    assert.match(await verdict(), new RegExp(`outweighs real distance, and improved A\\* returns a path of ${bLen} steps against A\\*'s ${aLen} steps`));
    const rows = await page.$$eval('figure[data-figure="cosine"] tr[data-run]', (trs) => trs.map((t) => t.textContent));
    assert.equal(await done("s4-longer"), true, `longer path at ω = 64 (${rows})`);
    assert.equal(await done("s4-more"), true, "more expansions at ω = 64");
    // §5: c_min −1 keeps everything; 0.95 loses the path.
    await slide("filter", "mincos", -1);
    assert.equal(await page.getAttribute('figure[data-figure="filter"] [data-role="summary"]', "data-filtered"), "0");
    assert.equal(await done("s5-none"), true);
    await slide("filter", "mincos", 0.95);
    assert.equal(await page.getAttribute('figure[data-figure="filter"] [data-role="summary"]', "data-found"), "false");
    assert.equal(await done("s5-fail"), true);
    // §7: drag S out of its corner: now the filter drops cells.
    const fig = "corner";
    await page.evaluate(() => window.CA.figures.corner.canvas.scrollIntoView({ block: "center" }));
    const at = (x, y) =>
      page.evaluate(([x, y]) => {
        const f = window.CA.figures.corner;
        const rect = f.canvas.getBoundingClientRect();
        const [px, py] = f.r.center(x, y);
        return [rect.left + (px * rect.width) / f.canvas.width, rect.top + (py * rect.height) / f.canvas.height];
      }, [x, y]);
    const target = await page.evaluate(() => {
      const f = window.CA.figures.corner;
      for (let y = f.mapH - 3; y > 4; y--) if (!f.grid.isBlocked(0, y)) return [0, y];
      return null;
    });
    assert.ok(target, "a free cell on the left edge");
    const [sx, sy] = await at(0, 0);
    const [tx, ty] = await at(target[0], target[1]);
    await page.mouse.move(sx, sy);
    await page.mouse.down();
    await page.mouse.move(tx, ty, { steps: 8 });
    await page.mouse.up();
    const moved = await page.evaluate((fig) => window.CA.figures[fig].start, fig);
    assert.deepEqual([moved.x, moved.y], target, "S followed the drag");
    const filtered = Number(await page.getAttribute('figure[data-figure="corner"] [data-role="summary"]', "data-filtered"));
    assert.ok(filtered > 0, `S out of its corner: the filter drops cells (${filtered})`);
    assert.equal(await done("s7-move"), true);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("check yourself §6: tapping a wall away so that strict finds a path answers the question, a useless tap does not", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const done = () => page.evaluate(() => document.querySelector('[data-question="s6-fix"]').classList.contains("done"));
    const strictRow = () => page.getAttribute('figure[data-figure="fail"] tr[data-run="strict"]', "data-found");
    assert.equal(await done(), false, "s6-fix starts open");
    assert.equal(await strictRow(), "false", "strict fails on the unedited map");
    // The test's own planner: which single wall, taken away, lets strict find a path, and which does not.
    const { fixing, useless } = await page.evaluate(() => {
      const { wasm, MAPS } = window.CA;
      const m = MAPS.fail;
      const strict = { algorithm: "improved", filter: "strict", tie: "fifo" };
      const grid = wasm.Grid.random(m.width, m.height, m.rate, m.seed, m.start.x, m.start.y, m.goal.x, m.goal.y);
      let fixing = null;
      let useless = null;
      for (let y = 0; y < m.height && !(fixing && useless); y++)
        for (let x = 0; x < m.width && !(fixing && useless); x++) {
          if (!grid.isBlocked(x, y)) continue;
          grid.setBlocked(x, y, false);
          const s = new wasm.Search(grid, m.start.x, m.start.y, m.goal.x, m.goal.y, strict);
          const found = s.run().found;
          s.free();
          grid.setBlocked(x, y, true);
          if (found && !fixing) fixing = [x, y];
          if (!found && !useless) useless = [x, y];
        }
      grid.free();
      return { fixing, useless };
    });
    assert.ok(fixing, "some wall, taken away, lets strict find a path");
    assert.ok(useless, "some wall does not");
    await clickCell(page, "fail", useless[0], useless[1]);
    assert.equal(await strictRow(), "false", `after taking (${useless}) away strict still fails`);
    assert.equal(await done(), false, "a tap that does not fix it leaves the question open");
    await clickCell(page, "fail", useless[0], useless[1]); // put it back
    await clickCell(page, "fail", fixing[0], fixing[1]);
    assert.equal(await strictRow(), "true", `after taking (${fixing}) away strict finds a path`);
    assert.match(await page.textContent('figure[data-figure="fail"] caption'), /your map/);
    assert.equal(await done(), true, "the question is answered");
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("a figure's link follows what the reader changed: §4 E and ω, §5 c_min, §6 walls; §8's opens the Exact panel", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const href = (fig) => page.getAttribute(`figure[data-figure="${fig}"] a.workbench-link`, "href");
    const slide = (fig, role, value) => setSlider(page, fig, role, value);
    // §4: ω = 64 (the slider's last stop), then E put on another free cell with the keyboard.
    assert.match(await href("cosine"), /&b\.w=1(&|$)/);
    await slide("cosine", "omega", 8);
    assert.match(await href("cosine"), /&b\.w=64(&|$)/, "the link carries the figure's ω");
    const cell = await page.evaluate(() => {
      const f = window.CA.figures.cosine;
      for (let x = f.mapW - 1; x > 0; x--) if (!f.grid.isBlocked(x, 1) && !(x === f.start.x && f.start.y === 1)) return [x, 1];
      return null;
    });
    assert.ok(cell, "a free cell in row 1");
    await page.focus('figure[data-figure="cosine"] canvas');
    await page.evaluate(([x, y]) => (window.CA.figures.cosine.cursor = { x, y }), cell);
    await page.keyboard.press("e");
    assert.deepEqual(await page.evaluate(() => window.CA.figures.cosine.goal), { x: cell[0], y: cell[1] });
    assert.match(await href("cosine"), new RegExp(`&g=${cell[0]}%2C${cell[1]}&`), "the link carries the moved E");
    // §5: c_min 0.75.
    assert.doesNotMatch(await href("filter"), /b\.c=0\.75/);
    await slide("filter", "mincos", 0.75);
    assert.match(await href("filter"), /&b\.c=0\.75(&|$)/, "the link carries the figure's c_min");
    // §8: the Exact panel is named.
    assert.match(await href("milp"), /&show=exact$/);
    // §6: a wall tapped away: the link carries the cells, and the workbench opens on them.
    const wall = await page.evaluate(() => {
      const f = window.CA.figures.fail;
      for (let y = 0; y < f.mapH; y++) for (let x = 0; x < f.mapW; x++) if (f.grid.isBlocked(x, y)) return [x, y];
      return null;
    });
    assert.match(await href("fail"), /seed=/);
    await clickCell(page, "fail", wall[0], wall[1]);
    const edited = await href("fail");
    assert.match(edited, /[#&]map=/, edited);
    assert.doesNotMatch(edited, /seed=/, "no longer the random map's recipe");
    assert.deepEqual(errors, []);
    await page.click('figure[data-figure="fail"] a.workbench-link');
    await page.waitForFunction(() => window.CA && window.CA.app && window.CA.app.activePanes().every((p) => p.search));
    assert.equal(await page.evaluate(([x, y]) => window.CA.app.model.grid.isBlocked(x, y), wall), false, `(${wall}) is free in the workbench too`);
  } finally {
    await page.close();
  }
});

test("§8's Clear takes the answer away with the solution; §4 explains the cell tapped, E included; the cone's shading has a legend", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const result = 'figure[data-figure="milp"] [data-role="milp-result"]';
    await page.click('figure[data-figure="milp"] button[data-role="solve"]');
    assert.match(await page.textContent(result), /The exact path has \d+ moves/);
    await page.click('figure[data-figure="milp"] button[data-role="clear"]');
    assert.equal(await page.textContent(result), "", "no answer is left once the solution is cleared");
    const goal = await page.evaluate(() => window.CA.figures.cosine.goal);
    await clickCell(page, "cosine", goal.x, goal.y);
    assert.match(await page.textContent('figure[data-figure="cosine"] .cos-detail'), /At E the angle is undefined/);
    for (const fig of ["filter", "fail", "corner"]) {
      assert.match(await page.textContent(`figure[data-figure="${fig}"] .fig-legend`), /shaded: outside the cone/, `§${fig}'s legend names the shading`);
    }
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});

test("the tour's wording: the filter quote's source, no claim of the paper's placement of S and E, §1 stops asking once E is cut off, §9 has a command for every figure with a map", async () => {
  const { page, errors } = await open(server.url + "tour.html", 1440, 900);
  try {
    const text = await page.textContent("main");
    assert.doesNotMatch(text, /Algorithm 1, step 2/, "the filter sentence is in §IV-B's list, not Algorithm 1");
    assert.match(text, /§IV-B, the second item of its list/);
    assert.doesNotMatch(text, /suggests S and E/);
    assert.match(text, /It does not say where S and E are/);
    assert.doesNotMatch(text, /first in first[^,]/, "FIFO/LIFO spelled out");
    const rows = await page.$$eval("#try-list li", (lis) => lis.map((li) => li.textContent));
    assert.ok(rows.some((r) => /^5 The 60° filter: .*--filter strict/.test(r)), rows.join("\n"));
    assert.ok(rows.some((r) => /ω = 64 .*--omega 64/.test(r)), "§4's command says why ω = 64");
    // §8's link in the list opens the Exact pane, as the figure's own link does.
    const exactHref = await page.getAttribute("#try-list li:has-text('8 The exact model') a", "href");
    const figureHref = await page.getAttribute('figure[data-figure="milp"] a.workbench-link', "href");
    assert.match(exactHref, /show=exact/);
    assert.equal(exactHref, figureHref);
    // The figure text says which figures have links (§1's and the experiment have none).
    for (const fig of ["grid", "experiment"]) assert.equal(await page.locator(`figure[data-figure="${fig}"] a.workbench-link`).count(), 0, fig);
    assert.match(text, /Every figure but §1's and the experiment has a link/);
    // §1: wall E in (as in the test above), then the caption no longer asks.
    const around = await goalNeighbours(page);
    const caption = () => page.textContent('figure[data-figure="grid"] figcaption');
    assert.match(await caption(), /Can you cut E off\?/);
    for (const [x, y] of around) await clickCell(page, "grid", x, y);
    assert.doesNotMatch(await caption(), /Can you cut E off\?/);
    assert.match(await caption(), /You cut E off/);
    assert.deepEqual(errors, []);
  } finally {
    await page.close();
  }
});
