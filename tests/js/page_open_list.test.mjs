// The live OPEN list beside each pane (issue 11): its rows are OPEN in the planner's order
// (checked against a separate wasm search at the same event), the first row is the next
// cell expanded, the decimals tell the deciding values apart, and rows and cells are
// linked on hover both ways.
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

/** The rows of pane i's OPEN list: cell id and the texts of its cells. */
const rows = (page, i) => page.$$eval(`#pane-${i} .open-table tbody tr`, (trs) => trs.map((tr) => ({
  cell: Number(tr.dataset.cell), next: tr.classList.contains("next"), cells: [...tr.children].map((td) => td.textContent),
})));

/** The list a separate search (same map and options, not the pane's) has at pane i's event. */
const oracle = (page, i) => page.evaluate((i) => {
  const p = CA.app.panes[i], m = CA.app.model;
  const s = new CA.wasm.Search(m.g, m.start.x, m.start.y, m.goal.x, m.goal.y, p.search.options());
  s.seek(p.search.eventIndex);
  const list = s.openList(12);
  s.free();
  return list;
}, i);

async function step(page, n) {
  await page.evaluate(() => document.activeElement && document.activeElement.blur());
  for (let k = 0; k < n; k++) await page.keyboard.press("ArrowRight");
  await settle(page);
}

test("each pane's OPEN list is the planner's order, and its first row is expanded next", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  for (const lesson of ["open", "tie", "deferred"]) {
    await page.click(`#lesson-${lesson}`);
    await settle(page);
    let checked = 0;
    for (const n of [3, 20, 45, 90]) {
      await step(page, n);
      for (const i of [0, 1]) {
        const shown = await rows(page, i);
        const want = await oracle(page, i);
        assert.deepEqual(shown.map((r) => r.cell), want.entries.map((e) => e.cell), `lesson ${lesson}, pane ${i}`);
        if (!shown.length) continue;
        assert.equal(shown[0].next, true);
        assert.ok(shown.slice(1).every((r) => !r.next));
        // The F column prints neighbouring different F differently.
        const fCol = (await page.$$eval(`#pane-${i} .open-table thead th`, (ths) => ths.map((t) => t.textContent))).indexOf("F");
        for (let k = 1; k < shown.length; k++) {
          if (want.entries[k].f !== want.entries[k - 1].f) assert.notEqual(shown[k].cells[fCol], shown[k - 1].cells[fCol], `F ${want.entries[k - 1].f} vs ${want.entries[k].f}`);
        }
        checked++;
      }
    }
    assert.ok(checked >= 6, `lesson ${lesson}: ${checked} lists checked`);
    // Whenever A's next event is an expansion, it takes the first row (cells that enter OPEN
    // before it may go ahead of the row, as the planner's order says).
    let expansions = 0;
    for (let k = 0; k < 25; k++) {
      const first = (await rows(page, 0))[0];
      await step(page, 1);
      const last = await page.evaluate(() => CA.app.panes[0].last);
      if (last && last.kind === "expand") {
        assert.equal(last.cell, first.cell, `lesson ${lesson}`);
        expansions++;
      }
    }
    assert.ok(expansions >= 3, `lesson ${lesson}: ${expansions} expansions`);
  }
  await screenshot(page, "class-open-list-1440.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("hovering a row marks its cell; hovering a cell marks its row", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: { width: 1440, height: 900 } });
  await page.click("#lesson-open");
  await settle(page);
  await step(page, 30);
  const [first, second] = await rows(page, 1);
  assert.ok(second, "two rows at least");
  // Row → cell: the inspector (the "why" panel) shows the row's cell.
  await page.hover(`#pane-1 .open-table tr[data-cell="${second.cell}"]`);
  await settle(page);
  const hover = await page.evaluate(() => CA.app.hover);
  const w = await page.evaluate(() => CA.app.model.width);
  assert.deepEqual(hover, { x: second.cell % w, y: Math.floor(second.cell / w) });
  // Cell → row: the pointer on the first row's cell in the map marks that row in both lists.
  const p = await cellPoint(page, 1, first.cell % w, Math.floor(first.cell / w));
  await page.mouse.move(p.x, p.y);
  await settle(page);
  const marked = await page.$$eval("#pane-1 .open-table tr.hovered", (t) => t.map((r) => Number(r.dataset.cell)));
  assert.deepEqual(marked, [first.cell]);
  assert.deepEqual(errors, []);
  await context.close();
});

test("ACO says it has no OPEN list", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await page.selectOption("#planner-1 select >> nth=0", "aco");
  await settle(page);
  const head = await page.$eval("#pane-1 .open-list-head", (h) => h.textContent);
  assert.match(head, /ACO/);
  assert.equal((await rows(page, 1)).length, 0);
  assert.deepEqual(errors, []);
  await context.close();
});
