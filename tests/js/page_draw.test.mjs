// Drawing walls on the map is incremental (issue 11, "drawing walls on a 1024² map"): a
// wall the searches have not looked at yet is set in place in each pane's search
// (Search.setBlocked), a search that has looked at it starts over on the edited map, and
// what only the end of a run gives is brought up to date when the drag ends. These tests
// check that whatever the page did, it shows exactly what a full rebuild on the edited map
// shows: the panes' pixels, the cell states, the counters, the timeline.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser } from "./helpers/browser.mjs";
import { openPage, settle, PAGE_FILE_URL, requirePkg, cellPoint } from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

/** What the page shows, everything a full rebuild must reproduce. */
function snapshot() {
  const a = CA.app;
  return {
    t: a.timeline.t,
    total: a.timeline.total,
    panes: a.activePanes().map((p) => ({
      pixels: p.canvas.toDataURL(),
      states: Array.from(p.search.states()).join(""),
      counters: JSON.stringify(p.search.counters()),
      shown: [...p.root.querySelectorAll("[data-counter]")].map((d) => d.textContent).join("|"),
      progress: p.progress.textContent,
      callout: p.callout.hidden ? "" : p.callout.textContent,
      total: p.total,
      found: p.finalFound,
      length: p.finalLength,
    })),
  };
}

/** The same after rebuilding every search from scratch on the map as it is now. */
async function rebuiltSnapshot(page) {
  return page.evaluate(async (snap) => {
    CA.app.rebuildNow();
    CA.app.drawNow();
    return (0, eval)(`(${snap})`)();
  }, snapshot.toString());
}

/** Drags pane A's mouse over cells (x0..x1, y) with the Draw tool; returns whether each pane's search object was kept. */
async function drag(page, x0, x1, y, { release = true } = {}) {
  await page.evaluate(() => document.querySelector('input[name="tool"][value="draw"]').click());
  const before = await page.evaluate(() => { window.__kept = CA.app.panes.map((p) => p.search); });
  void before;
  let p = await cellPoint(page, 0, x0, y);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  for (let x = x0 + 1; x <= x1; x++) {
    p = await cellPoint(page, 0, x, y);
    await page.mouse.move(p.x, p.y);
  }
  if (release) await page.mouse.up();
  return page.evaluate(() => CA.app.panes.map((p, i) => p.search === window.__kept[i]));
}

/** Asserts two snapshots equal, naming the fields that differ (pixels and states are long). */
function same(a, b, what) {
  const diffs = [];
  if (a.t !== b.t || a.total !== b.total) diffs.push(`timeline ${a.t}/${a.total} vs ${b.t}/${b.total}`);
  a.panes.forEach((p, i) => {
    for (const k of Object.keys(p)) {
      if (JSON.stringify(p[k]) !== JSON.stringify(b.panes[i][k])) diffs.push(`pane ${i} ${k}` + (k === "pixels" || k === "states" ? "" : `: ${JSON.stringify(p[k])} vs ${JSON.stringify(b.panes[i][k])}`));
    }
  });
  assert.deepEqual(diffs, [], `${what}: incremental vs full rebuild`);
}

const open = async (hash) => {
  const r = await openPage(browser, PAGE_FILE_URL + hash, { viewport: { width: 1440, height: 900 } });
  await settle(r.page);
  return r;
};

test("a wall drawn at event 0 is set in place in both searches and gives what a full rebuild gives", async () => {
  const { page, context, errors } = await open("#w=64&h=64&rate=0.2&seed=3&cmp=1");
  await page.evaluate(() => CA.app.timeline.toStart());
  await settle(page);
  // While the pointer is still down (before the runs are brought up to date): the pixels
  // and states already equal those of a rebuild at this event.
  const kept = await drag(page, 20, 40, 30, { release: false });
  assert.deepEqual(kept, [true, true], "both searches were edited in place, not built again");
  await settle(page);
  const during = await page.evaluate((s) => (0, eval)(`(${s})`)(), snapshot.toString());
  assert.match(during.panes[0].progress, /…/, "the run's length waits for the end of the drag, and says so");
  await page.mouse.up();
  await page.waitForTimeout(400);
  await settle(page);
  const inc = await page.evaluate((s) => (0, eval)(`(${s})`)(), snapshot.toString());
  const full = await rebuiltSnapshot(page);
  for (const i of [0, 1]) {
    assert.equal(during.panes[i].pixels, full.panes[i].pixels, `pane ${i}: pixels while drawing`);
    assert.equal(during.panes[i].states, full.panes[i].states, `pane ${i}: states while drawing`);
  }
  same(inc, full, "drawn at event 0");
  assert.equal(inc.t, 0);
  assert.deepEqual(errors, []);
  await context.close();
});

test("walls drawn in the middle of the search and at its end give what a full rebuild gives", async () => {
  const { page, context, errors } = await open("#w=64&h=64&rate=0.15&seed=5&cmp=1");
  const total = await page.evaluate(() => CA.app.timeline.total);
  // Rows the search has reached and rows it has not, at three moments.
  for (const [t, y] of [[Math.floor(total / 3), 10], [Math.floor(total / 3), 40], [total, 25], [total, 52]]) {
    await page.evaluate((t) => CA.app.timeline.seek(t), t);
    await settle(page);
    await drag(page, 8, 50, y);
    await page.waitForTimeout(400);
    await settle(page);
    const inc = await page.evaluate((s) => (0, eval)(`(${s})`)(), snapshot.toString());
    const full = await rebuiltSnapshot(page);
    same(inc, full, `walls on row ${y} at event ${t}`);
    // Erasing them again, with the Erase tool.
    await page.evaluate(() => document.querySelector('input[name="tool"][value="erase"]').click());
    let p = await cellPoint(page, 0, 8, y);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    for (let x = 9; x <= 50; x += 3) {
      p = await cellPoint(page, 0, x, y);
      await page.mouse.move(p.x, p.y);
    }
    await page.mouse.up();
    await page.waitForTimeout(400);
    await settle(page);
    const inc2 = await page.evaluate((s) => (0, eval)(`(${s})`)(), snapshot.toString());
    const full2 = await rebuiltSnapshot(page);
    same(inc2, full2, `erased on row ${y} at event ${t}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test("the optimum follows the edits: the verdict after drawing equals a fresh page's", async () => {
  const { page, context, errors } = await open("#w=40&h=30&rate=0&seed=1&cmp=1");
  await page.evaluate(() => CA.app.timeline.toEnd());
  await settle(page);
  // A wall across the map with one gap: both the panes' lengths and the optimum change.
  await drag(page, 0, 38, 15);
  await page.waitForTimeout(400);
  await settle(page);
  const inc = await page.evaluate((s) => (0, eval)(`(${s})`)(), snapshot.toString());
  const ref = await page.evaluate(() => CA.app.refFor(4).length);
  const full = await rebuiltSnapshot(page);
  same(inc, full, "a wall across the map");
  const fresh = await page.evaluate(() => CA.app.refFor(4).length);
  assert.equal(ref, fresh);
  assert.deepEqual(errors, []);
  await context.close();
});

test("searches started over by an edit catch up a slice a frame, the wall shown at once, and end as a full rebuild", async () => {
  const { page, context, errors } = await open("#w=64&h=64&rate=0.15&seed=5&cmp=1");
  // Slices of at most 40 events: a catch-up on this map takes many frames, as one on a
  // 1024² map does with the page's time budget.
  await page.evaluate(() => { CA.app.sliceMax = 40; });
  const total = await page.evaluate(() => CA.app.timeline.total);
  const used = [];
  for (const when of ["end", "middle", "end"]) {
    const t = await page.evaluate((w) => (w === "end" ? CA.app.timeline.total : Math.floor(CA.app.timeline.total / 2)), when);
    await page.evaluate((t) => CA.app.timeline.seek(t), t);
    await settle(page);
    // The row with the most cells both searches have expanded (a wall there starts them over).
    const y = await page.evaluate((used) => {
      let best = -1, bestN = -1;
      const st = CA.app.panes.map((p) => p.search.states()), w = CA.app.model.width;
      for (let y = 3; y < CA.app.model.height - 3; y++) {
        if (used.some((u) => Math.abs(u - y) < 3)) continue;
        let n = 0;
        for (let x = 7; x <= 40; x++) n += Math.min(...st.map((s) => (s[y * w + x] === 3 ? 1 : 0)));
        if (n > bestN) { best = y; bestN = n; }
      }
      return best;
    }, used);
    used.push(y);
    await page.evaluate(() => document.querySelector('input[name="tool"][value="draw"]').click());
    // A drag that does not wait: each move lands on searches part-way through catching up
    // (taken in place when they have not read the cell yet, else started over again).
    let p = await cellPoint(page, 0, 6, y);
    await page.mouse.move(p.x, p.y);
    await page.mouse.down();
    const seen = [];
    for (let x = 7; x <= 40; x++) {
      p = await cellPoint(page, 0, x, y);
      await page.mouse.move(p.x, p.y);
      if (x % 6 === 0) {
        seen.push(await page.evaluate(([x, y]) => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(() => {
          // The colour pane i's canvas shows at the centre of cell (x - 3, y) (x has the
          // pointer's ring on it), as #rrggbb.
          const pixelAt = (i) => {
            const r = CA.app.panes[i].renderer, [px, py] = r.center(x - 3, y);
            const d = r.ctx.getImageData(Math.floor(px), Math.floor(py), 1, 1).data;
            return "#" + [d[0], d[1], d[2]].map((v) => v.toString(16).padStart(2, "0")).join("");
          };
          ok({ busy: CA.app.catchingUp, frozen: CA.app.frozen, wall: [pixelAt(0), pixelAt(1)], progress: CA.app.panes[0].progress.textContent });
        }))), [x, y]));
      }
    }
    // While catching up, the panes show the new walls at once and say they are updating.
    const busy = seen.filter((s) => s.frozen);
    assert.ok(busy.length > 0, `row ${y} at event ${t}: some frames were drawn while catching up (${JSON.stringify(seen)})`);
    for (const s of busy) {
      assert.deepEqual(s.wall, ["#3a3a3a", "#3a3a3a"], `row ${y} at event ${t}: the wall just drawn is on both panes`);
      assert.match(s.progress, /updating/);
    }
    await page.mouse.up();
    await page.waitForTimeout(300);
    await settle(page);
    const inc = await page.evaluate((s) => (0, eval)(`(${s})`)(), snapshot.toString());
    const full = await rebuiltSnapshot(page);
    same(inc, full, `walls on row ${y} at event ${t}, caught up in slices`);
    if (when === "end") assert.equal(inc.t, inc.total, "at the end before, at the (new) end after");
    else assert.equal(inc.t, t, "the timeline stays where it was");
  }
  // Pressing Play (or stepping) while searches catch up finishes them first: exact at once.
  await page.evaluate(() => CA.app.timeline.seek(100));
  await settle(page);
  await drag(page, 3, 50, 20, { release: false });
  const now = await page.evaluate((s) => { CA.app.timeline.step(1); CA.app.drawNow(); return { busy: CA.app.catchingUp, snap: (0, eval)(`(${s})`)() }; }, snapshot.toString());
  assert.equal(now.busy, false, "a step brings the searches up to date first");
  await page.mouse.up();
  const full = await rebuiltSnapshot(page);
  assert.equal(now.snap.t, 101);
  for (const i of [0, 1]) assert.equal(now.snap.panes[i].states, full.panes[i].states, `pane ${i}: states after a step during the catch-up`);
  assert.deepEqual(errors, []);
  await context.close();
});

test("an ACO pane at the end stays at the end after an edit: it is planned anew at once, so the timeline is put there without a catch-up", async () => {
  const { page, context, errors } = await open("#w=40&h=30&rate=0.1&seed=3&a=aco&cmp=0");
  await page.evaluate(() => CA.app.timeline.seek(CA.app.timeline.total));
  await settle(page);
  const before = await page.evaluate(() => ({ t: CA.app.timeline.t, total: CA.app.timeline.total }));
  assert.equal(before.t, before.total);
  // A wall across the middle rows, which the ants' path must go round.
  let changed = false;
  for (const y of [15, 10, 20]) {
    await drag(page, 2, 37, y);
    // Read at once, before the page settles (200 ms after the edits) and rebuilds.
    const now = await page.evaluate(() => ({ t: CA.app.timeline.t, total: CA.app.timeline.total, catching: CA.app.catchingUp }));
    assert.equal(now.catching, false, "ACO alone leaves nothing to catch up");
    assert.equal(now.t, now.total, `row ${y}: the timeline is at the new end (was ${before.total})`);
    changed = changed || now.total !== before.total;
  }
  assert.ok(changed, "the edits changed the colony's run, so the end moved");
  await settle(page);
  const after = await page.evaluate(() => ({ t: CA.app.timeline.t, total: CA.app.timeline.total }));
  assert.equal(after.t, after.total);
  assert.deepEqual(errors, []);
  await context.close();
});

test("the keyboard's S and E on a wall are refused with the sentence the fields give: what is wrong and where it stays", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=2");
  const shown = () => page.$$eval(".msg[data-key=endpoint]", (ms) => ms.map((m) => [[...m.classList].find((c) => c !== "msg"), m.querySelector(".msg-text").textContent]));
  await page.focus("#pane-1 canvas");
  for (let i = 0; i < 10; i++) await page.keyboard.press("ArrowRight"); // from S (5, 28) to the wall at x = 15
  assert.equal(await page.evaluate(() => CA.app.model.grid.isBlocked(15, 28)), true);
  await page.keyboard.press("e");
  const byKey = await shown();
  assert.deepEqual(byKey, [["error", "goal (15, 28) is on a wall; it stays at (25, 28)."]]);
  await page.keyboard.press("s");
  assert.deepEqual(await shown(), [["error", "start (15, 28) is on a wall; it stays at (5, 28)."]]);
  assert.deepEqual(await page.evaluate(() => [CA.app.model.start, CA.app.model.goal]), [{ x: 5, y: 28 }, { x: 25, y: 28 }]);
  await page.fill("#goal-xy", "15, 28");
  await page.press("#goal-xy", "Enter");
  assert.deepEqual(await shown(), byKey, "the field says the same");
  assert.deepEqual(errors, []);
  await context.close();
});
