// Issue 9: every result says whether a shortest path is guaranteed for that planner on that
// map (the core's admissibility check), next to the result.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser } from "./helpers/browser.mjs";
import { openPage, settle, PAGE_FILE_URL, requirePkg, screenshot } from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

const notice = (page, i) => page.$eval(`#pane-${i} .pane-optimality`, (e) => ({ admissible: e.dataset.admissible, text: e.textContent }));

test("each pane says whether its path is guaranteed shortest, and why", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  // The "gap" lesson: plain A* against strict improved A*, whose filter can drop the way.
  await page.click("#lesson-gap");
  await settle(page);
  const a = await notice(page, 0);
  const b = await notice(page, 1);
  assert.equal(a.admissible, "true", `pane A: ${a.text}`);
  assert.match(a.text, /^Shortest path guaranteed: \S/);
  assert.equal(b.admissible, "false", `pane B: ${b.text}`);
  assert.match(b.text, /^Not guaranteed to be shortest: \S/);
  assert.match(b.text, /filter/i, "the reason names the filter");
  // The notice agrees with the wasm check for the same options.
  const same = await page.evaluate(() => {
    const pane = CA.app.panes[1];
    return pane.search.admissibility().admissible;
  });
  assert.equal(same, false);
  await screenshot(page, "optimality-notice.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("the optimality notes write weights in plain decimals and the CP-A* note as one clear sentence", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#lesson=open");
  // Strict improved A* on lesson 1's open field: the weight offered is 1, not 1e0.
  const b = await notice(page, 1);
  // In words first, then the CLI's options (the wording of 286d77e).
  assert.match(b.text, /Instead: filter “off” with ω at most 1 keeps improved A\* optimal on this grid; plain A\* is optimal\. \(CLI: --filter off --omega 1, --algo astar\)$/, b.text);
  assert.doesNotMatch(b.text, /\de-?\d/, b.text);
  // CP-A* on a 20×20 open field: the term's reach, then the gap it stays under.
  await page.fill("#map-width", "20");
  await page.fill("#map-height", "20");
  await page.fill("#map-rate", "0");
  await page.click("#new-map");
  await settle(page);
  await page.selectOption("#p0-algorithm", "cp-astar");
  await settle(page);
  const a = await notice(page, 0);
  assert.match(a.text, /^Shortest path guaranteed: the cross-product term 0\.001·\|cross\| is at most [0-9.]+ on this grid, below 2 \(the least difference between two path lengths to one cell on a 4-connected grid\), so it only breaks ties\.$/, a.text);
  assert.deepEqual(errors, []);
  await context.close();
});
