#!/usr/bin/env node
// Benchmark: what the page does on the main thread once a drag of walls ends on a large map
// (issue 11, defect 5: the map packed into the link). 200 ms after the pointer is released the
// page completes the stale runs and updates the address (settle: the link, the map packed into
// it); 250 ms after the last edit it saves the state for the next visit (the map as .map text in
// local storage) and updates the address again. Each is one task, timed here by wrapping the
// page's setTimeout callbacks; inside them, the time in Grid.toMap (the text form) and
// Grid.blockedBits (the bits the link is packed from) is timed too.
//
// Headless chromium drags the mouse over pane A with the Draw tool on a SIDE² map (A* and
// improved A*, side by side), a move every 16 ms, then releases it, DRAGS times per page: on a
// random map at 20 % (its packed link is too long: the link holds the planners only) and on an
// empty one (the drawn walls fit in the link).
//
//   ./tasks.sh build && node benches/page_link.mjs [side] [drags] [www dir...]
// (another checkout's www/, built, gives the before/after comparison in one run).
import { launchBrowser, fileUrl, WWW_DIR } from "../tests/js/helpers/browser.mjs";
import { idle, rowPoints } from "./lib/page.mjs";

const SIDE = Number(process.argv[2]) || 1024;
const DRAGS = Number(process.argv[3]) || 5;
const DIRS = process.argv.length > 4 ? process.argv.slice(4) : [WWW_DIR];
const MOVES = 12;

/** In the page: times every setTimeout callback by its delay, and the Grid calls inside them. */
function instrument() {
  const m = { tasks: [], inner: { toMap: 0, blockedBits: 0 } };
  window.__linkBench = m;
  const set = window.setTimeout.bind(window);
  // @ts-ignore
  window.setTimeout = (fn, ms, ...args) => set(() => {
    m.inner = { toMap: 0, blockedBits: 0 };
    const t = performance.now();
    try { fn(...args); } finally { m.tasks.push({ ms: ms || 0, took: performance.now() - t, ...m.inner }); }
  }, ms);
  const P = wasm_bindgen.Grid.prototype;
  for (const k of ["toMap", "blockedBits"]) {
    const f = P[k];
    if (!f) continue;
    P[k] = function (...a) { const t = performance.now(); try { return f.apply(this, a); } finally { m.inner[k] += performance.now() - t; } };
  }
}

const median = (xs) => { const s = [...xs].sort((x, y) => x - y); return s.length ? s[s.length >> 1] : NaN; };
const stat = (xs) => (xs.length ? `${median(xs).toFixed(1)} (max ${Math.max(...xs).toFixed(1)})` : "—");

const browser = await launchBrowser();
try {
  console.log(`after a drag of walls on a ${SIDE}×${SIDE} map (both panes), ${DRAGS} drags of ${MOVES} moves each; ms of one main-thread task, median (max) (headless chromium, --disable-gpu)`);
  console.log(`  "address" = the task 200 ms after the release (settle: the stale runs' first step and the link); "save" = the task 250 ms after the last edit (local storage, then the link again)`);
  for (const rate of [0.2, 0]) {
    for (const dir of DIRS) {
      const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
      await page.goto(fileUrl(dir, "index.html") + `#w=${SIDE}&h=${SIDE}&rate=${rate}&seed=1&cmp=1`);
      await page.waitForFunction((s) => window.CA && CA.app && CA.app.model.width === s && !CA.app.rebuildPending, SIDE, { timeout: 120000 });
      await page.evaluate(idle);
      await page.evaluate(instrument);
      await page.evaluate(() => { document.querySelector('input[name="tool"][value="draw"]').click(); CA.app.timeline.toEnd(); });
      await page.evaluate(idle);
      const address = [], save = [], inAddress = [], inSave = [];
      let linkLen = "";
      for (let d = 0; d < DRAGS; d++) {
        const pts = await rowPoints(page, MOVES, 0.3 + 0.05 * d);
        await page.mouse.move(pts[0].x, pts[0].y);
        await page.mouse.down();
        for (let i = 1; i < pts.length; i++) {
          await page.mouse.move(pts[i].x, pts[i].y);
          await page.waitForTimeout(16);
        }
        await page.evaluate(() => { __linkBench.tasks = []; });
        await page.mouse.up();
        await page.waitForTimeout(700);
        await page.evaluate(idle);
        const tasks = await page.evaluate(() => __linkBench.tasks.splice(0));
        const a = tasks.filter((t) => t.ms === 200), s = tasks.filter((t) => t.ms === 250);
        if (a.length) { address.push(a[a.length - 1].took); inAddress.push(a[a.length - 1].toMap + a[a.length - 1].blockedBits); }
        if (s.length) { save.push(s[s.length - 1].took); inSave.push(s[s.length - 1].toMap + s[s.length - 1].blockedBits); }
        linkLen = await page.evaluate(() => { const v = new URLSearchParams(location.hash.slice(1)).get("map"); return v ? `map= of ${v.length} characters in the link` : "no map in the link (too long)"; });
      }
      console.log(`  ${rate ? "20 % walls" : "no walls  "} ${dir}: address ${stat(address)} [Grid.toMap + blockedBits in it ${stat(inAddress)}] · save ${stat(save)} [in it ${stat(inSave)}] · ${linkLen}`);
      await page.close();
    }
  }
} finally {
  await browser.close();
}
