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
