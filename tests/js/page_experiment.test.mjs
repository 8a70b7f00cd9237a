// The Experiment panel: a small experiment run in the page gives the CLI's numbers for the
// same seed (all but the times), for both start/goal placements; the page keeps painting
// while it runs; cancel stops it with partial rows; the CSV download; bad settings.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { join } from "node:path";
import { launchBrowser, ROOT_DIR } from "./helpers/browser.mjs";
import { PAGE_FILE_URL, requirePkg, openPage, screenshot } from "./page_helpers.mjs";

let browser, cli;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
  cli = cliBinary();
});
after(async () => {
  await browser?.close();
});

/**
 * The CLI binary of this checkout: cargo's target directory (CARGO_TARGET_DIR may move it)
 * from `cargo metadata`, built first if needed (a no-op after `cargo test --all-targets`).
 */
function cliBinary() {
  const meta = JSON.parse(execFileSync("cargo", ["metadata", "--format-version", "1", "--no-deps"], { cwd: ROOT_DIR, encoding: "utf8", maxBuffer: 64 << 20 }));
  execFileSync("cargo", ["build", "--quiet", "--bin", "cosine-astar"], { cwd: ROOT_DIR, stdio: ["ignore", "ignore", "inherit"] });
  return join(meta.target_directory, "debug", "cosine-astar");
}

const SETTINGS = { size: 24, rates: [0.2, 0.35], maps: 5, seed: 3, algos: ["bfs", "astar", "cp-astar", "improved-strict", "improved-deferred", "aco"] };

function cliRows(pairs) {
  const args = ["experiment", "--format", "json", "--size", String(SETTINGS.size), "--rates", SETTINGS.rates.join(","), "--maps", String(SETTINGS.maps),
    "--seed", String(SETTINGS.seed), "--pairs", pairs, "--algos", SETTINGS.algos.join(","), "--tie", "fifo", "--omega", "1", "--min-cos", "0.5",
    "--min-batch-us", "0", "--batches", "1"];
  return JSON.parse(execFileSync(cli, args, { encoding: "utf8" }));
}

/** Fills the panel's form with SETTINGS and `pairs`. */
async function fill(page, pairs, over = {}) {
  const s = { ...SETTINGS, ...over };
  await page.fill("#exp-size", String(s.size));
  await page.fill("#exp-rates", s.rates.join(", "));
  await page.fill("#exp-maps", String(s.maps));
  await page.fill("#exp-seed", String(s.seed));
  await page.selectOption("#exp-pairs", pairs);
  for (const box of await page.$$('input[name="exp-algo"]')) {
    const v = await box.getAttribute("value");
    await box.setChecked(s.algos.includes(v));
  }
}

async function runAndWait(page) {
  await page.click("#exp-run");
  await page.waitForFunction(() => ["done", "error", "cancelled"].includes(CA.app.experiment.status), null, { timeout: 120000 });
  return page.evaluate(() => ({ status: CA.app.experiment.status, report: CA.app.experiment.report, text: document.getElementById("exp-progress-text").textContent }));
}

const UNTIMED = ["rate", "algorithm", "maps", "success_rate", "mean_expanded", "max_expanded", "mean_deviation", "max_deviation", "mean_filtered"];

test("the page's experiment gives the CLI's expansions, deviations and success rates for the same seed", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  for (const pairs of ["corners", "random"]) {
    await fill(page, pairs);
    const cliCmd = await page.textContent("#exp-cli");
    assert.match(cliCmd, new RegExp(`--pairs ${pairs} `));
    const { status, report } = await runAndWait(page);
    assert.equal(status, "done");
    const expected = cliRows(pairs);
    assert.equal(report.rows.length, expected.length);
    assert.equal(report.rows.length, SETTINGS.rates.length * SETTINGS.algos.length);
    report.rows.forEach((row, i) => {
      for (const k of UNTIMED) assert.deepEqual(row[k], expected[i][k], `${pairs}, row ${i} (${row.algorithm} at ${row.rate}), ${k}`);
      assert.ok(row.mean_time_us > 0, "the page times every search");
    });
    // What the page shows is the report: the table cells and the headline.
    const shown = await page.$$eval("#exp-table tbody tr", (trs) => trs.map((tr) => [tr.dataset.algorithm, tr.querySelector('[data-key="mean_expanded"]').textContent]));
    assert.deepEqual(shown, report.rows.map((r) => [r.algorithm, Number.isInteger(r.mean_expanded) ? String(r.mean_expanded) : r.mean_expanded.toFixed(1)]));
    const strict = report.rows.map((r, i) => [r, report.details[i]]).filter(([r]) => r.algorithm === "improved-strict");
    const fired = strict.reduce((s, [, d]) => s + d.filterFiredMaps, 0);
    assert.equal(Number(await page.getAttribute(".exp-fired", "data-fired")), fired);
    assert.match(await page.textContent("#exp-headline"), /The cosine filter fired on \d+ of 10 maps/);
    assert.match(await page.textContent("#exp-headline"), /Success: strict improved A\* [\d.]+ %, A\* 100\.0 %/);
    // The tie-break and the clock are named.
    assert.match(await page.textContent("#exp-desc"), /^tie-break fifo;.*performance\.now\(\)/);
    assert.equal(await page.$$eval("#exp-charts figure", (f) => f.length), 4);
    if (pairs === "corners") assert.equal(fired, 0, "corner to corner on a square map, the 60° filter never fires");
  }
  await page.evaluate(() => document.getElementById("experiment").scrollIntoView());
  await screenshot(page, "experiment-1366x768.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("the page keeps painting while an experiment runs, and cancel keeps the partial rows", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await fill(page, "random", { size: 60, rates: [0.1, 0.2, 0.3], maps: 200, algos: ["bfs", "astar", "improved-strict"] });
  await page.click("#exp-run");
  // Frames painted and a click handled during the run.
  const during = await page.evaluate(() => new Promise((ok) => {
    let frames = 0;
    const t0 = performance.now();
    const tick = () => {
      frames++;
      if (performance.now() - t0 < 1000) requestAnimationFrame(tick);
      else ok({ frames, status: CA.app.experiment.status, done: CA.app.experiment.done });
    };
    requestAnimationFrame(tick);
  }));
  assert.equal(during.status, "running");
  // Unchunked, the run would hold the main thread for its whole length (1 frame); chunks of ≤ 16 ms
  // let it paint. The bound is low because a loaded 2-core machine paints few frames anyway.
  assert.ok(during.frames >= 4, `frames painted in 1 s of running: ${during.frames}`);
  assert.ok(during.done > 0);
  const before = await page.evaluate(() => CA.app.showCone);
  await page.click("#show-cone");
  assert.equal(await page.evaluate(() => CA.app.showCone), !before, "a click is handled while the experiment runs");
  await page.evaluate(() => document.getElementById("experiment").scrollIntoView());
  await screenshot(page, "experiment-running.png");
  await page.click("#exp-cancel");
  const st = await page.evaluate(() => ({ status: CA.app.experiment.status, done: CA.app.experiment.done, total: CA.app.experiment.total, text: document.getElementById("exp-progress-text").textContent, run: document.getElementById("exp-run").disabled }));
  assert.equal(st.status, "cancelled");
  assert.ok(st.done < st.total);
  assert.match(st.text, /Cancelled after \d+ of 600 maps/);
  assert.equal(st.run, false, "Run is enabled again");
  // The CSV download carries the description and the CLI's columns, partial rows flagged.
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#exp-csv")]);
  assert.equal(download.suggestedFilename(), "cosine-astar-experiment.csv");
  const csv = await page.evaluate(() => CA.app.experiment.csvText);
  assert.match(csv, /^# tie-break fifo;/);
  assert.match(csv, /# partial: \d+ of 600 maps/);
  assert.match(csv, /\nrate,algorithm,maps,success_rate,mean_expanded,max_expanded,mean_time_us,mean_deviation,max_deviation,time_ratio_vs_astar,mean_filtered\n/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a 1024 × 1024 map runs in a background worker: the page paints and handles clicks, and Cancel stops it", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  // BFS alone does one 1024² map in about 2 s here, too short to look at the running panel and
  // then cancel: so 12 maps, with the A* variants too (4 were done before the cancel once the
  // 4-connected searches got faster).
  await fill(page, "corners", { size: 1024, rates: [0.2], maps: 12, algos: ["bfs", "astar", "cp-astar", "improved-strict", "improved-deferred"] });
  await page.click("#exp-run");
  // One map of 1024² takes seconds in wasm; on the page's thread it would hold it that long
  // (no frame painted). Here it runs in the worker, the page paints and handles a click.
  const during = await page.evaluate(() => new Promise((ok) => {
    let frames = 0;
    const t0 = performance.now();
    const tick = () => {
      frames++;
      if (performance.now() - t0 < 1000) requestAnimationFrame(tick);
      else ok({ frames, status: CA.app.experiment.status, mode: CA.app.experiment.mode });
    };
    requestAnimationFrame(tick);
  }));
  assert.equal(during.status, "running", "the 1024² map takes more than a second");
  assert.equal(during.mode, "worker");
  assert.ok(during.frames >= 3, `frames painted in 1 s of running: ${during.frames}`);
  assert.match(await page.textContent("#exp-mode"), /background worker/);
  const before = await page.evaluate(() => CA.app.showCone);
  await page.click("#show-cone", { timeout: 2000 });
  assert.equal(await page.evaluate(() => CA.app.showCone), !before, "a click is handled while the 1024² map runs");
  for (const [w, h] of [[1440, 900], [390, 844]]) {
    await page.setViewportSize({ width: w, height: h });
    await page.evaluate(() => document.getElementById("exp-progress-box").scrollIntoView({ block: "center" }));
    await screenshot(page, `experiment-worker-running-${w}x${h}.png`);
  }
  assert.equal(await page.evaluate(() => CA.app.experiment.status), "running");
  await page.click("#exp-cancel", { timeout: 2000 });
  const st = await page.evaluate(() => ({ status: CA.app.experiment.status, worker: CA.app.experiment.worker, text: document.getElementById("exp-progress-text").textContent, run: document.getElementById("exp-run").disabled }));
  assert.equal(st.status, "cancelled");
  assert.equal(st.worker, null, "the worker is stopped");
  assert.match(st.text, /Cancelled after (?:[0-9]|1[01]) of 12 maps/);
  assert.equal(st.run, false, "Run is enabled again");
  const shown = await page.$$eval("#exp-table tbody tr", (trs) => trs.length);
  assert.equal(shown, st.text.startsWith("Cancelled after 0 ") ? 0 : 5, "the maps done before the cancel are kept as rows");
  // A run after the cancel starts a fresh worker and finishes.
  await fill(page, "corners", { size: 24, rates: [0.2], maps: 2, algos: ["bfs", "astar"] });
  const { status } = await runAndWait(page);
  assert.equal(status, "done");
  assert.deepEqual(errors, []);
  await context.close();
});

test("without a Worker the experiment runs on the page's thread, says so, and gives the same rows", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL);
  await fill(page, "random");
  const inWorker = await runAndWait(page);
  assert.equal(await page.evaluate(() => CA.app.experiment.mode), "worker");
  await page.evaluate(() => {
    window.Worker = undefined;
    const x = CA.app.experiment;
    if (x.worker) x.worker.terminate();
    x.worker = null;
    x.mode = null;
  });
  const here = await runAndWait(page);
  assert.equal(here.status, "done");
  assert.equal(await page.evaluate(() => CA.app.experiment.mode), "main thread");
  assert.match(await page.textContent("#exp-mode"), /No background worker here .*page's thread/);
  assert.match(here.text, /chunks, longest/);
  here.report.rows.forEach((row, i) => {
    for (const k of UNTIMED) assert.deepEqual(row[k], inWorker.report.rows[i][k], `row ${i}, ${k}`);
  });
  assert.deepEqual(errors, []);
  await context.close();
});

test("bad experiment settings give a clear message, not a blank panel", async () => {
  const { page, context } = await openPage(browser, PAGE_FILE_URL);
  await fill(page, "corners", { rates: [0.2, 1.5] });
  await page.click("#exp-run");
  assert.equal(await page.evaluate(() => CA.app.experiment.status), "error");
  assert.match(await page.textContent("#exp-progress-text"), /obstacle rates must be in \[0, 1\), got 1\.5/);
  assert.match(await page.textContent("#messages"), /Experiment: obstacle rates must be in/);
  await fill(page, "corners", { algos: [] });
  await page.click("#exp-run");
  assert.match(await page.textContent("#exp-progress-text"), /give at least one algorithm/);
  await context.close();
});
