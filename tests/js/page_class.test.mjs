// The workbench in class (issue 11): the defects a teacher hit, each checked by what the page
// shows (DOM text, geometry, pixels, page errors), not by how the code is built.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser } from "./helpers/browser.mjs";
import { openPage, settle, PAGE_FILE_URL, requirePkg, cellPoint, screenshot } from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

async function lesson(page, id) {
  await page.click(`#lesson-${id}`);
  await settle(page);
}

async function toEnd(page) {
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  await page.keyboard.press("End");
  await settle(page);
}

/** Steps with → (nothing focused) until `pred` (run in the page) holds; returns the steps taken. */
async function stepUntil(page, pred, arg, max = 400) {
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  for (let k = 0; k < max; k++) {
    if (await page.evaluate(pred, arg)) return k;
    await page.keyboard.press("ArrowRight");
    await settle(page);
  }
  throw new Error("condition never met");
}

const rect = (page, sel) => page.$eval(sel, (e) => { const r = e.getBoundingClientRect(); return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height }; });
const overlaps = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

async function resize(page, w, h) {
  await page.fill("#map-width", String(w));
  await page.fill("#map-height", String(h));
  await page.press("#map-height", "Enter");
  await settle(page);
}

test("defect 1: resizing the map while the pointer rests on a pane throws nothing", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  for (const [from, to] of [[1024, 48], [512, 1024], [1024, 48]]) {
    await resize(page, from, from);
    const c = await rect(page, "#pane-0 canvas");
    await page.mouse.move(c.left + c.width / 2, c.top + c.height / 2);
    await page.mouse.move(c.left + c.width / 2 + 3, c.top + c.height / 2 + 3);
    await settle(page);
    await resize(page, to, to);
    // The pointer moves on the resized map, as a hand on the mouse would.
    await page.mouse.move(c.left + c.width / 2 + 6, c.top + c.height / 2 + 6);
    await settle(page);
    assert.deepEqual(errors, [], `${from} → ${to}`);
    const shown = await page.$eval("#messages", (m) => m.textContent);
    assert.doesNotMatch(shown, /Unexpected error|outside the|paint needs/, `${from} → ${to}`);
    const after = await rect(page, "#pane-0 canvas");
    // Whole pixels per cell may take a few pixels off; the reported defect left it at half.
    assert.ok(after.width > 0.85 * c.width, `pane size kept: ${c.width} → ${after.width}`);
  }
  await context.close();
});

for (const viewport of [{ width: 1440, height: 900 }, { width: 390, height: 844 }]) {
  test(`defect 2: the result box never covers the map (${viewport.width}×${viewport.height})`, async () => {
    const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport });
    for (const id of ["gap", "deferred", "corners"]) {
      await lesson(page, id);
      await toEnd(page);
      for (const i of [0, 1]) {
        const shown = await page.$$eval(`#pane-${i} .callout`, (cs) => cs.filter((c) => !c.hidden && c.getBoundingClientRect().height > 0).length);
        if (!shown) continue;
        const box = await rect(page, `#pane-${i} .callout`);
        const map = await rect(page, `#pane-${i} canvas`);
        assert.ok(!overlaps(box, map), `lesson ${id}, pane ${i}: result box ${JSON.stringify(box)} over the map ${JSON.stringify(map)}`);
      }
    }
    await screenshot(page, `class-result-box-${viewport.width}.png`);
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test("defect 3: the sentence names H and H₁ apart, and F shows the digits that decide", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await lesson(page, "open");
  await page.selectOption("#pseudo-pane", "1"); // follow B, improved A*
  // An open event of improved A*: the sentence's H₁ is H − ω·cos θ of the inspector's H.
  await stepUntil(page, () => / is reached from /.test(document.querySelector("#event-line").textContent));
  const line = await page.$eval("#event-line", (e) => e.textContent);
  // H is the inspector's H (Manhattan: a whole number here), H₁ = H − ω·cos θ is below it.
  const m = line.match(/H (\d+(?:\.\d+)?), H₁ = H − ω·cos θ = (-?[0-9.]+)/);
  assert.ok(m, `H and H₁ named apart: ${line}`);
  const cell = line.match(/: \((\d+), (\d+)\) is reached/);
  const h = await page.evaluate(([x, y]) => CA.app.panes[1].search.inspect(x, y).h, [Number(cell[1]), Number(cell[2])]);
  assert.equal(Number(m[1]), h);
  assert.ok(Number(m[2]) < h, line);
  // Consecutive expansions whose F differ must read differently.
  const seen = [];
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  for (let k = 0; k < 120 && seen.length < 12; k++) {
    await page.keyboard.press("ArrowRight");
    await settle(page);
    const s = await page.$eval("#event-line", (e) => e.textContent);
    const f = await page.evaluate(() => { const p = CA.app.panes[1]; return p.last && p.last.kind === "expand" ? p.last.f : null; });
    if (f !== null) seen.push({ f, s });
  }
  assert.ok(seen.length >= 6, `${seen.length} expansions seen`);
  for (let k = 1; k < seen.length; k++) {
    const fa = seen[k - 1].s.match(/F[^0-9]*([0-9.]+)/)[1], fb = seen[k].s.match(/F[^0-9]*([0-9.]+)/)[1];
    if (seen[k - 1].f !== seen[k].f) assert.notEqual(fa, fb, `F ${seen[k - 1].f} and ${seen[k].f} both read ${fa}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test("defect 4: a lesson's announcement stays on screen", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await lesson(page, "gap");
  await page.waitForTimeout(500);
  // The lesson's sentence stays above the maps (the lesson bar, workbench/guide.js).
  const text = await page.$eval("#lesson-say", (m) => m.innerText);
  assert.match(text, /Press Play/, `lesson sentence: "${text}"`);
  assert.ok(await page.isVisible("#lesson-say"));
  assert.deepEqual(errors, []);
  await context.close();
});

test("defect 6: ACO speaks of ants, not of OPEN", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await lesson(page, "open");
  await page.selectOption("#planner-1 select[name=algorithm], #planner-1 select", "aco").catch(async () => {
    await page.selectOption("#planner-1 select >> nth=0", "aco");
  });
  await settle(page);
  await page.selectOption("#pseudo-pane", "1");
  await toEnd(page);
  const line = await page.$eval("#event-line", (e) => e.textContent);
  assert.doesNotMatch(line, /OPEN|parents/, `last event of ACO: ${line}`);
  const cmp = await page.$eval("#compare-line", (e) => e.textContent);
  assert.doesNotMatch(cmp, /B expanded/, `comparison: ${cmp}`);
  // The inspector on a cell an ant walked does not say "in OPEN".
  const p = await cellPoint(page, 1, 3, 3);
  await page.mouse.move(p.x, p.y);
  await settle(page);
  const tip = await page.$eval("#pane-1 .tip", (t) => t.textContent);
  assert.doesNotMatch(tip, /in OPEN|in CLOSED/, `ACO hover card: ${tip}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test("defect 7: each planner lights its own pseudo-code lines", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await lesson(page, "open");
  await page.selectOption("#pseudo-pane", "0"); // A: plain A*
  await stepUntil(page, () => / is reached from /.test(document.querySelector("#event-line").textContent));
  const lit = await page.$$eval("#pseudo-code li.hl", (ls) => ls.map((l) => l.textContent));
  assert.ok(lit.length > 0);
  for (const l of lit) assert.doesNotMatch(l, /ω|cos θ|Eq\. \(7\)/, `A* lights "${l}"`);
  assert.deepEqual(errors, []);
  await context.close();
});

test("defect 8: lesson 3's panes are told apart by their titles; lesson 5's S, G and cone are inside the map", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  await lesson(page, "deferred");
  const titles = await page.$$eval(".pane-title", (t) => t.map((x) => x.textContent));
  assert.notEqual(titles[0], titles[1], `titles: ${titles}`);
  assert.match(titles[0], /strict/i);
  assert.match(titles[1], /deferred/i);
  await lesson(page, "corners");
  // The S and G markers are whole: their colour never touches the canvas edge.
  const edge = await page.evaluate(() => {
    const c = document.querySelector("#pane-1 canvas");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const is = (i, rgb) => Math.abs(d[i] - rgb[0]) < 8 && Math.abs(d[i + 1] - rgb[1]) < 8 && Math.abs(d[i + 2] - rgb[2]) < 8;
    const S = [0x00, 0x9e, 0x73], G = [0xd5, 0x5e, 0x00];
    let touching = 0, found = 0;
    for (let y = 0; y < c.height; y++) for (let x = 0; x < c.width; x++) {
      const i = 4 * (y * c.width + x);
      if (is(i, S) || is(i, G)) {
        found++;
        if (x === 0 || y === 0 || x === c.width - 1 || y === c.height - 1) touching++;
      }
    }
    return { touching, found };
  });
  assert.ok(edge.found > 0);
  assert.equal(edge.touching, 0, "a marker is cut by the canvas edge");
  assert.deepEqual(errors, []);
  await context.close();
});

/** The playback controls another element covers (the element at each one's centre is not it). */
const coveredControls = (page) => page.evaluate(() => ["pb-reset", "pb-back", "pb-play", "pb-step", "pb-end", "pb-scrub"].filter((id) => {
  const e = document.getElementById(id), r = e.getBoundingClientRect();
  if (r.bottom <= 0 || r.top >= innerHeight) return false; // scrolled away: covered by nothing
  const at = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
  return !(at && (at === e || e.contains(at)));
}));

test("1024×768, Large type: the messages (“Link copied”, the lesson's note keeping a map) never cover the playback controls", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=1", { viewport: { width: 1024, height: 768 }, firstVisit: true });
  await page.click("#share-link");
  await page.waitForSelector(".msg[data-key=share]");
  await page.check("#large-type");
  await page.waitForTimeout(300);
  assert.deepEqual(await coveredControls(page), []);
  await page.$eval("#playback", (p) => p.scrollIntoView({ block: "start" }));
  assert.equal(await page.isVisible(".msg[data-key=share]"), true, "the note is still there");
  assert.deepEqual(await coveredControls(page), [], "scrolled to the playback, the note does not sit on it");
  await screenshot(page, "class-copied-1024-large.png");
  // A note that stays (a warning: the lesson kept the user's map) and the lesson's scroll to the playback.
  await page.evaluate(() => { CA.app.model.setWall(3, 3, true); });
  await settle(page);
  await page.click("#lesson-gap");
  await settle(page);
  await page.waitForSelector(".msg.warning >> text=replaced your map");
  await page.waitForTimeout(200);
  assert.deepEqual(await coveredControls(page), []);
  assert.deepEqual(errors, []);
  await context.close();
});

test("1024×768, Large type, lesson 2's first pause: every highlighted pseudo-code line is inside its box, the page not scrolled by it", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=2", { viewport: { width: 1024, height: 768 }, firstVisit: true });
  await page.check("#large-type");
  await settle(page);
  const t = await page.evaluate(() => CA.app.guide.stops[0].t);
  await page.$eval("#pb-scrub", (s, t) => { s.value = String(t); s.dispatchEvent(new Event("input")); }, t);
  await settle(page);
  const y = await page.evaluate(() => scrollY);
  await page.evaluate(() => CA.app.requestDraw());
  await settle(page);
  const r = await page.evaluate(() => {
    const list = document.getElementById("pseudo-code"), box = list.getBoundingClientRect();
    const lit = [...list.querySelectorAll("li.hl")];
    return {
      scrolls: list.scrollHeight > list.clientHeight,
      lines: lit.map((li) => li.textContent.slice(0, 40)),
      outside: lit.filter((li) => { const b = li.getBoundingClientRect(); return b.top < box.top - 0.5 || b.bottom > box.bottom + 0.5; }).map((li) => li.textContent.slice(0, 40)),
    };
  });
  assert.ok(r.scrolls, "the box is shorter than the code here (the case at hand)");
  assert.ok(r.lines.some((l) => /if cos θ < c_min then drop neighbor/.test(l)), JSON.stringify(r.lines));
  assert.deepEqual(r.outside, []);
  assert.equal(await page.evaluate(() => scrollY), y, "the page stays where it is");
  await screenshot(page, "class-pseudo-1024-large.png");
  assert.deepEqual(errors, []);
  await context.close();
});
