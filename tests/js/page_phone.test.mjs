// Phones and tablets (issue 11): at 390×844 nothing scrolls sideways, the panes are stacked
// at full width, text is at least 14 px, and a tap inspects a cell (a drag draws); at
// 1024×768 the panes sit side by side.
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

const box = (page, sel) => page.$eval(sel, (e) => { const r = e.getBoundingClientRect(); return { left: r.left, right: r.right, top: r.top, bottom: r.bottom, width: r.width }; });

test("390×844: no horizontal overflow, stacked panes, text ≥ 14 px, every lesson", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  for (const id of ["open", "gap", "deferred", "tie", "corners"]) {
    await page.click(`#lesson-${id}`);
    await settle(page);
    await page.evaluate(() => document.activeElement && document.activeElement.blur());
    await page.keyboard.press("End");
    await settle(page);
    const [sw, iw] = await page.evaluate(() => [document.documentElement.scrollWidth, innerWidth]);
    assert.ok(sw <= iw, `lesson ${id}: page is ${sw} px wide in a ${iw} px window`);
    const a = await box(page, "#pane-0"), b = await box(page, "#pane-1");
    assert.ok(b.top >= a.bottom - 1, `lesson ${id}: panes stacked`);
    assert.ok(a.width > 0.9 * iw, `lesson ${id}: pane A is ${a.width} px of ${iw}`);
  }
  await screenshot(page, "class-phone-390.png");
  // Text people read is at least 14 px (pseudo-code, notes, help, counters, OPEN list).
  const small = await page.evaluate(() => {
    const out = [];
    for (const sel of [".help", "ol.code li code", "ol.code .note", ".counter dt", ".counter dd", ".open-table td", ".pane-desc", ".compare-line", "#event-line", ".legend"]) {
      for (const e of document.querySelectorAll(sel)) {
        if (!e.getClientRects().length) continue;
        const px = parseFloat(getComputedStyle(e).fontSize);
        if (px < 14) out.push(`${sel}: ${px}px`);
      }
    }
    return [...new Set(out)];
  });
  assert.deepEqual(small, []);
  assert.deepEqual(errors, []);
  await context.close();
});

test("with the Toggle tool a tap toggles a wall (as in the tour), a touch held still inspects, a touch drag draws; the hints say so", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  assert.match(await page.textContent("#tool-help"), /^Tap a cell to toggle a wall .*touch and hold a cell to inspect it/);
  assert.match(await page.textContent("#inspector"), /Tap a cell to toggle a wall \(Map & walls is shown\), touch and hold it to inspect it/);
  await page.$eval("#pane-0 canvas", (c) => c.scrollIntoView({ block: "center" }));
  const p = await cellPoint(page, 0, 6, 7);
  await page.touchscreen.tap(p.x, p.y);
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.model.grid.isBlocked(6, 7)), true, "a tap draws a wall");
  await page.touchscreen.tap(p.x, p.y);
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.model.grid.isBlocked(6, 7)), false, "a second tap takes it off");
  const cdp = await context.newCDPSession(page);
  // Held still past LONG_PRESS_MS: inspected (inspector and hover card), not toggled.
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x: p.x, y: p.y }] });
  await page.waitForFunction(() => CA.app.hover && CA.app.hover.x === 6 && CA.app.hover.y === 7, null, { timeout: 5000 });
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.model.grid.isBlocked(6, 7)), false, "a hold does not draw");
  assert.match(await page.textContent("#inspector"), /\(6, 7\)/);
  assert.match(await page.$eval("#pane-0 .tip", (t) => t.textContent), /\(6, 7\)/);
  // A tap on E inspects it (and moves nothing).
  const goal = await page.evaluate(() => CA.app.model.goal);
  const gp = await cellPoint(page, 0, goal.x, goal.y);
  await page.touchscreen.tap(gp.x, gp.y);
  await settle(page);
  assert.deepEqual(await page.evaluate(() => CA.app.hover), goal);
  assert.deepEqual(await page.evaluate(() => CA.app.model.goal), goal);
  // A drag draws (CDP touch events: down, move across cells, up).
  const q = await cellPoint(page, 0, 10, 7);
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x: p.x, y: p.y }] });
  for (let k = 1; k <= 6; k++) await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: [{ x: p.x + ((q.x - p.x) * k) / 6, y: p.y }] });
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await settle(page);
  const walls = await page.evaluate(() => [6, 7, 8, 9, 10].map((x) => CA.app.model.grid.isBlocked(x, 7)));
  assert.deepEqual(walls, [true, true, true, true, true]);
  assert.deepEqual(errors, []);
  await context.close();
});

test("390×844, Map & walls hidden (a first visit): a tap on pane B during a lesson inspects the cell, draws nothing, and the lesson goes on; the hints are a finger's", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, `${PAGE_FILE_URL}#lesson=2`, { context, firstVisit: true });
  assert.match(await page.textContent("#lesson-say"), /^Tap Play/);
  assert.doesNotMatch(await page.textContent("#lesson-say"), /Space|→/);
  const keys = await page.textContent("#keys");
  assert.match(keys, /Tap a cell to inspect it; to draw walls, show Map & walls/);
  assert.doesNotMatch(keys, /hover|Space/i);
  assert.match(await page.textContent("#inspector"), /Tap a cell to inspect it/);
  assert.match(await page.textContent("#event-line"), /Tap Step or Play\./);
  await page.tap("#pb-step");
  await settle(page);
  await page.$eval("#pane-1 canvas", (c) => c.scrollIntoView({ block: "center" }));
  const p = await cellPoint(page, 1, 20, 20);
  await page.touchscreen.tap(p.x, p.y);
  await settle(page);
  const r = await page.evaluate(() => ({ wall: CA.app.model.grid.isBlocked(20, 20), hover: CA.app.hover, intact: CA.app.guide.intact, source: CA.app.model.source.kind }));
  assert.deepEqual(r, { wall: false, hover: { x: 20, y: 20 }, intact: true, source: "file" });
  assert.match(await page.$eval("#pane-1 .tip", (t) => t.textContent), /\(20, 20\)/);
  assert.doesNotMatch(await page.textContent("#lesson-say"), /no longer pauses/);
  // The rule's other half: with Map & walls shown, the same tap draws.
  await page.tap("#show-map");
  assert.match(await page.textContent("#keys"), /Tap a cell to toggle a wall/);
  await page.$eval("#pane-1 canvas", (c) => c.scrollIntoView({ block: "center" }));
  const q = await cellPoint(page, 1, 20, 20);
  await page.touchscreen.tap(q.x, q.y);
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.model.grid.isBlocked(20, 20)), true);
  await screenshot(page, "phone-tap-inspects.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("390×844: while pane B's map is in view, Play and Step stay on screen (a compact bar stuck at the top), and the bar leaves with the panes", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, `${PAGE_FILE_URL}#lesson=2`, { context, firstVisit: true });
  const reachable = (id) => page.evaluate((id) => {
    const e = document.getElementById(id), r = e.getBoundingClientRect();
    if (r.top < 0 || r.bottom > innerHeight) return false;
    const at = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
    return !!at && (at === e || e.contains(at));
  }, id);
  await page.$eval("#pane-1 canvas", (c) => c.scrollIntoView({ block: "end" }));
  await page.waitForTimeout(100);
  for (const id of ["pb-play", "pb-step", "pb-back", "pb-scrub"]) assert.ok(await reachable(id), `${id} on screen with pane B's map`);
  const bar = await box(page, "#playback"), map = await box(page, "#pane-1 canvas");
  // Stuck, the bar shows its buttons and timeline; step unit, speed and position scroll away above.
  assert.ok(bar.bottom - Math.max(0, bar.top) <= 70, `the bar takes ${bar.bottom - Math.max(0, bar.top)} px of the screen`);
  assert.ok(map.top >= bar.bottom - 1, "the whole map is below the bar");
  await screenshot(page, "phone-playback-with-pane-b.png");
  await page.tap("#pb-step");
  await settle(page);
  assert.equal(await page.evaluate(() => CA.app.timeline.t), 1);
  // Past the panes (the pseudo-code) the bar has gone: it covers nothing there.
  await page.$eval("#pseudo", (e) => e.scrollIntoView({ block: "start" }));
  await page.waitForTimeout(100);
  assert.ok(await page.evaluate(() => { const h = document.getElementById("pseudo-h").getBoundingClientRect(); const at = document.elementFromPoint(h.left + 5, h.top + h.height / 2); return !!at && document.getElementById("pseudo").contains(at); }), "the pseudo-code's heading is not under the bar");
  assert.deepEqual(errors, []);
  await context.close();
});

test("two fingers: the first finger's tap toggles its cell, a second finger touching and lifting meanwhile changes nothing", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  await page.$eval("#pane-0 canvas", (c) => c.scrollIntoView({ block: "center" }));
  const a = await cellPoint(page, 0, 6, 7), b = await cellPoint(page, 0, 12, 9);
  const blocked = () => page.evaluate(() => [CA.app.model.grid.isBlocked(6, 7), CA.app.model.grid.isBlocked(12, 9)]);
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send("Input.dispatchTouchEvent", { type, touchPoints: points });
  // A down, B down, B up, A up: A's tap.
  await touch("touchStart", [{ x: a.x, y: a.y, id: 1 }]);
  await touch("touchStart", [{ x: a.x, y: a.y, id: 1 }, { x: b.x, y: b.y, id: 2 }]);
  await touch("touchEnd", [{ x: a.x, y: a.y, id: 1 }]);
  await touch("touchEnd", []);
  await settle(page);
  assert.deepEqual(await blocked(), [true, false], "A toggled, B untouched");
  assert.deepEqual(errors, []);
  await context.close();
});

test("1024×768: the panes side by side, no horizontal overflow", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1024, height: 768 } });
  await page.click("#lesson-open");
  await settle(page);
  const a = await box(page, "#pane-0"), b = await box(page, "#pane-1");
  assert.ok(b.left >= a.right - 1 && Math.abs(a.top - b.top) < 2, "side by side");
  const [sw, iw] = await page.evaluate(() => [document.documentElement.scrollWidth, innerWidth]);
  assert.ok(sw <= iw, `${sw} > ${iw}`);
  await screenshot(page, "class-tablet-1024.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("390×844: pane B's OPEN table fits its pane with the tie column in view; H₁ and F cut to 3 decimals (“…”, full value in the title); 1440 keeps every digit", async () => {
  // Events where the deciding digits of F run to 12 decimals (lesson 1) and F passes 100 (lesson 5).
  const cases = [["open", 672], ["corners", 1063]];
  const phone = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const desk = await browser.newContext({ viewport: { width: 1440, height: 900 } });
  for (const [lesson, t] of cases) {
    for (const [ctx, narrow] of [[phone, true], [desk, false]]) {
      const { page, errors } = await openPage(browser, `${PAGE_FILE_URL}#lesson=${lesson}`, { context: ctx });
      await page.$eval("#pb-scrub", (s, t) => { s.value = String(t); s.dispatchEvent(new Event("input")); }, t);
      await settle(page);
      const r = await page.evaluate(() => {
        const sc = document.querySelector("#pane-1 .open-scroll"), tb = document.querySelector("#pane-1 .open-table");
        const box = sc.getBoundingClientRect();
        const tie = [...tb.querySelectorAll("tr > :last-child")].map((c) => c.getBoundingClientRect());
        const fCells = [...tb.querySelectorAll("tbody tr")].map((tr) => tr.children[tr.children.length - 2]);
        return {
          scrollW: sc.scrollWidth, clientW: sc.clientWidth, tieInside: tie.every((c) => c.left >= box.left - 0.5 && c.right <= box.right + 0.5),
          head: tb.querySelector("th:last-child").textContent,
          f: fCells.map((c) => ({ text: c.textContent, title: c.getAttribute("title") })),
        };
      });
      const where = `${lesson} at ${t}, ${narrow ? "390" : "1440"}`;
      assert.ok(r.scrollW <= r.clientW, `${where}: table ${r.scrollW} px in ${r.clientW} px`);
      assert.ok(r.tieInside, `${where}: the tie column is inside the pane`);
      assert.equal(r.head, "tie: oldest");
      const long = r.f.filter((c) => /\.\d{4,}/.test(c.title || c.text));
      assert.ok(long.length > 0, `${where}: F needs more than 3 decimals here`);
      for (const c of r.f) {
        const decimals = (c.text.split(".")[1] || "").replace("…", "").length;
        if (narrow) {
          assert.ok(decimals <= 3, `${where}: ${c.text}`);
          if (c.title) assert.ok(c.text.endsWith("…") && c.title.startsWith(c.text.slice(0, -1)), `${where}: ${c.text} / ${c.title}`);
        } else assert.equal(c.title, null, `${where}: ${c.text} is not cut`);
      }
      assert.deepEqual(errors, []);
      await page.close();
    }
  }
  await phone.close();
  await desk.close();
});

test("390×844, lesson 2 with Map & walls shown: the first wall tapped does not move the map (the lesson bar's sentence keeps its room)", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context });
  await page.click("#lesson-gap");
  await settle(page);
  if ((await page.getAttribute("#show-map", "aria-expanded")) !== "true") await page.click("#show-map");
  await settle(page);
  await page.$eval("#pane-0 canvas", (c) => c.scrollIntoView({ block: "center" }));
  const top = () => page.$eval("#pane-0 canvas", (c) => c.getBoundingClientRect().top + scrollY);
  const before = await top();
  for (const [x, y] of [[4, 6], [5, 6]]) {
    const p = await cellPoint(page, 0, x, y);
    await page.touchscreen.tap(p.x, p.y);
    await settle(page);
    assert.equal(await page.evaluate(([x, y]) => CA.app.model.grid.isBlocked(x, y), [x, y]), true, `a tap drew (${x}, ${y})`);
    assert.equal(await top(), before, `the map stays put after the tap on (${x}, ${y})`);
  }
  assert.match(await page.textContent("#lesson-say"), /no longer pauses by itself; tap it to start over/);
  // A lesson put on screen again gives the sentence its own height back.
  await page.click("#lesson-gap");
  await settle(page);
  assert.equal(await page.$eval("#lesson-say", (e) => e.style.minHeight), "");
  assert.deepEqual(errors, []);
  await context.close();
});

/** The controls a finger works that are under `min` px either way (a checkbox by its label). */
const smallTargets = (page, min) => page.evaluate((min) => {
  const out = [];
  for (const e of document.querySelectorAll("a, button, input, select, label.button, summary, [role=button]")) {
    const r = e.getBoundingClientRect();
    if (!r.width && !r.height) continue;
    if (e.type === "file" || e.classList.contains("visually-hidden") || e.classList.contains("skip-link")) continue;
    let { width: w, height: h } = r;
    if ((e.type === "checkbox" || e.type === "radio") && e.closest("label")) ({ width: w, height: h } = e.closest("label").getBoundingClientRect());
    if (w < min || h < min) out.push(`${e.tagName.toLowerCase()}${e.id ? "#" + e.id : ""} "${(e.textContent || e.getAttribute("aria-label") || "").trim().slice(0, 24)}" ${Math.round(w)}×${Math.round(h)}`);
  }
  return out;
}, min);

test("390×844 (touch): every control a finger works is at least 44 px either way; at 1440×900 with a mouse the bar keeps its size", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context, firstVisit: true });
  assert.deepEqual(await smallTargets(page, 44), [], "first visit: lessons, Show, playback, the banner's ×");
  for (const id of ["planners", "map", "views"]) {
    if ((await page.getAttribute(`#show-${id}`, "aria-expanded")) !== "true") await page.click(`#show-${id}`);
  }
  await settle(page);
  assert.deepEqual(await smallTargets(page, 44), [], "with the planners, the map and the overlays shown");
  const [sw, iw] = await page.evaluate(() => [document.documentElement.scrollWidth, innerWidth]);
  assert.ok(sw <= iw, `page is ${sw} px wide in a ${iw} px window`);
  assert.deepEqual(errors, []);
  await context.close();
  const desk = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 }, firstVisit: true });
  const h = await desk.page.$eval("#lesson-open", (b) => b.getBoundingClientRect().height);
  assert.ok(h < 36, `a lesson button is ${h} px tall at 1440×900`);
  assert.ok((await box(desk.page, "#playback")).bottom - (await box(desk.page, "#playback")).top < 60, "the desktop bar is one row");
  await desk.context.close();
});

test("390×844, lesson 2 playing: what is scrolled into view (pane B's map, by script or by focus) lands below the stuck bar, and the bar is one row of buttons and timeline", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, `${PAGE_FILE_URL}#lesson=2`, { context, firstVisit: true });
  await page.tap("#pb-play");
  await page.waitForFunction(() => CA.app.timeline.t > 5);
  const under = async (what) => {
    await page.waitForTimeout(100);
    const bar = await box(page, "#playback"), map = await box(page, "#pane-1 canvas");
    assert.ok(bar.top < 0, `${what}: the bar is stuck (its top row scrolled away)`);
    assert.ok(bar.bottom <= 64, `${what}: the bar reaches ${bar.bottom} px down the screen`);
    assert.ok(map.top >= bar.bottom, `${what}: pane B's map starts at ${map.top}, under the bar ending at ${bar.bottom}`);
  };
  await page.$eval("#pane-1 canvas", (c) => c.scrollIntoView({ block: "start" }));
  await under("scrollIntoView");
  await page.evaluate(() => scrollTo(0, document.getElementById("pane-1").getBoundingClientRect().bottom + scrollY));
  await page.$eval("#pane-1 canvas", (c) => c.focus());
  await under("focused");
  await page.$eval("#pane-1 .pane-head", (c) => c.scrollIntoView({ block: "start" }));
  const head = await box(page, "#pane-1 .pane-head"), bar = await box(page, "#playback");
  assert.ok(head.top >= bar.bottom, "pane B's title lands below the bar");
  assert.ok(await page.evaluate(() => CA.app.timeline.playing), "still playing");
  assert.deepEqual(errors, []);
  await context.close();
});

test("Large type: no sideways scroll on a phone; on a laptop the switch leaves the header in view, the pane titles grow and the maps stay level", async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL, { context, firstVisit: true });
  await page.tap("#large-type");
  await settle(page);
  const sw = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(sw <= 390, `the page is ${sw} px wide on a 390 px phone`);
  assert.deepEqual(errors, []);
  await context.close();
  for (const viewport of [{ width: 1440, height: 900 }, { width: 1024, height: 768 }]) {
    const desk = await openPage(browser, PAGE_FILE_URL, { viewport, firstVisit: true });
    const normal = await desk.page.$eval(".pane-title", (e) => parseFloat(getComputedStyle(e).fontSize));
    await desk.page.check("#large-type");
    await settle(desk.page);
    await desk.page.waitForTimeout(100);
    const at = `${viewport.width}×${viewport.height}`;
    assert.equal(await desk.page.evaluate(() => scrollY), 0, `${at}: the switch does not scroll the header away`);
    const large = await desk.page.$eval(".pane-title", (e) => parseFloat(getComputedStyle(e).fontSize));
    assert.ok(large >= normal * 1.25, `${at}: a pane title is ${large} px in Large type, ${normal} px without`);
    const [a, b] = await desk.page.evaluate(() => [0, 1].map((i) => document.querySelector(`#pane-${i} canvas`).getBoundingClientRect().top));
    assert.ok(Math.abs(a - b) < 1, `${at}: map A at ${a}, map B at ${b}`);
    assert.deepEqual(desk.errors, []);
    await desk.context.close();
  }
});
