#!/usr/bin/env node
// Benchmark: drawing walls with the mouse on a large map in the workbench (the issue's
// target: at most 30 ms a pointer move on 1024×1024). Headless chromium drags the mouse over
// pane A with the Draw tool, one cell further each move, and after each move waits until the
// page has drawn the frame that shows it. Two numbers a move, measured inside the page:
//   work     the main thread's time for the move: the pointer handler (the edit, in wasm),
//            a rebuild if one runs, and the redraw of both panes;
//   latency  from the pointer event to the end of the redraw that shows it (work plus the
//            wait for the next animation frame).
// Once the pointer is released (and 200 ms later), the page runs to the end the searches an edit changed
// (the timeline's length, the verdict): "settle" is that time, once per drag.
// Measured with the timeline at event 0 (a lesson's start) and at the end (after End), on a
// random map at 20 % (S and E as the page places them) and on an empty one.
//
//   ./tasks.sh build && node benches/page_draw.mjs [side] [moves] [www dir, default www/]
// (another checkout's www/ gives the before/after comparison in one run).
import { launchBrowser, fileUrl, WWW_DIR } from "../tests/js/helpers/browser.mjs";
import { idle, rowPoints } from "./lib/page.mjs";

const SIDE = Number(process.argv[2]) || 1024;
const MOVES = Number(process.argv[3]) || 20;
const DIRS = process.argv.length > 4 ? process.argv.slice(4) : [WWW_DIR];

/**
 * In the page: hooks that time the main thread. Per pointer move (`rows`, the panes shown
 * before the next move): handler = the pointermove handlers (the edit in wasm); first = the
 * handler plus the frame that follows it (rebuild, catch-up slice, redraw): what one move
 * costs the main thread before the page can take the next; maxFrame = the longest frame
 * until the result is shown; work = all of it until then; latency = from the pointer event
 * to the end of the frame that shows the updated result; frames = how many frames that took.
 * `frames` (for the continuous drag): the main thread's time per frame, handlers included.
 */
function instrument() {
  const a = CA.app, m = { handler: 0, pending: 0, input: -1, cur: null, rows: [], settle: [], frameLog: [] };
  window.__drawBench = m;
  for (const c of a.panes.map((p) => p.canvas)) {
    c.addEventListener("pointermove", (e) => { m.input = m.input < 0 ? e.timeStamp : m.input; m.t = performance.now(); }, { capture: true });
    c.addEventListener("pointermove", () => { const d = performance.now() - m.t; m.handler += d; m.pending += d; });
  }
  const rebuild = a.rebuildNow.bind(a);
  a.rebuildNow = (...args) => { const t = performance.now(); try { return rebuild(...args); } finally { m.pending += performance.now() - t; } };
  const draw = a.drawNow.bind(a);
  a.drawNow = (...args) => {
    const t = performance.now();
    try { return draw(...args); } finally {
      const d = performance.now() - t + m.pending;
      m.pending = 0;
      m.frameLog.push(d);
      if (m.input >= 0) {
        if (!m.cur) m.cur = { handler: m.handler, first: d, maxFrame: 0, work: 0, frames: 0 };
        m.cur.maxFrame = Math.max(m.cur.maxFrame, d);
        m.cur.work += d;
        m.cur.frames++;
        if (!a.catchingUp && !a.frozen) {
          m.rows.push({ ...m.cur, latency: performance.now() - m.input });
          m.cur = null;
          m.input = -1;
          m.handler = 0;
        }
      }
    }
  };
  if (a.settle) {
    const settle = a.settle.bind(a);
    a.settle = () => { const t = performance.now(); settle(); m.settle.push(performance.now() - t); };
  }
}

const browser = await launchBrowser();
try {
  const stat = (xs) => {
    if (!xs.length) return "—";
    const s = [...xs].sort((x, y) => x - y);
    return `${s[s.length >> 1].toFixed(1)} (max ${s[s.length - 1].toFixed(1)})`;
  };
  console.log(`drawing walls on a ${SIDE}×${SIDE} map, both panes (A* and improved A*, strict), ${MOVES} pointer moves of one cell each (headless chromium, --disable-gpu); ms, median (max)`);
  console.log(`  step by step (each move waits for the updated result): per move: "move" = its handler + the next frame, the main thread's cost before it takes the next move;`);
  console.log(`  "frame" = longest frame until the result shows; "work" = all main-thread time until then; "result" = pointer event to the frame showing the updated panes.`);
  console.log(`  drag (a move every 16 ms, not waiting): "frame" = main-thread time per frame during the drag; "result" = last move to the updated panes.`);
  for (const [dir, rate] of DIRS.flatMap((d) => [[d, 0.2], [d, 0]])) {
    if (DIRS.length > 1 && rate) console.log(` ${dir}:`);
    const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
    await page.goto(fileUrl(dir, "index.html") + `#w=${SIDE}&h=${SIDE}&rate=${rate}&seed=1&cmp=1`);
    await page.waitForFunction((s) => window.CA && CA.app && CA.app.model.width === s && !CA.app.rebuildPending, SIDE, { timeout: 120000 });
    await page.evaluate(idle);
    await page.evaluate(instrument);
    await page.evaluate(() => { document.querySelector('input[name="tool"][value="draw"]').click(); });
    for (const where of ["event 0", "end"]) {
      for (const mode of ["step", "drag"]) {
        await page.evaluate((w) => { if (w === "end") CA.app.timeline.toEnd(); else CA.app.timeline.toStart(); }, where);
        await page.evaluate(idle);
        // Cells in a row through the map, in pane A's canvas (a fresh row each time).
        const row = { "event 0 step": 0.4, "event 0 drag": 0.45, "end step": 0.55, "end drag": 0.6 }[`${where} ${mode}`];
        const pts = await rowPoints(page, MOVES, row);
        await page.mouse.move(pts[0].x, pts[0].y);
        await page.mouse.down();
        await page.evaluate(idle);
        await page.evaluate(() => { Object.assign(__drawBench, { rows: [], settle: [], frameLog: [], cur: null, input: -1, handler: 0, pending: 0 }); });
        let lastMove = 0;
        for (let i = 1; i < pts.length; i++) {
          await page.mouse.move(pts[i].x, pts[i].y);
          if (mode === "step") await page.evaluate(idle);
          else {
            lastMove = await page.evaluate(() => performance.now());
            await page.waitForTimeout(16);
          }
        }
        const resultAt = mode === "drag" ? await page.evaluate(idle) : 0;
        const frames = await page.evaluate(() => __drawBench.frameLog.splice(0));
        // Released: 200 ms later the page completes the runs the edits left stale (settle).
        const upAt = await page.evaluate(() => performance.now());
        await page.mouse.up();
        await page.waitForFunction(() => !CA.app.settle || __drawBench.settle.length > 0, null, { timeout: 120000 });
        const settledAt = await page.evaluate(idle);
        const after = await page.evaluate(() => __drawBench.frameLog.splice(0));
        const r = await page.evaluate(() => ({ rows: __drawBench.rows, settle: __drawBench.settle, t: CA.app.timeline.t, total: CA.app.timeline.total }));
        const released = `released: up to date after ${(settledAt - upAt).toFixed(0)} ms, longest frame ${stat(after).replace(/.*max /, "").replace(")", "")}, settle() ${stat(r.settle)}`;
        const label = `  ${rate ? "20 % walls" : "no walls  "}, at ${where.padEnd(7)}, ${mode}:`;
        const tail = `(ends at event ${r.t} of ${r.total})`;
        if (mode === "step") {
          const col = (k) => stat(r.rows.map((x) => x[k]));
          console.log(`${label} move ${col("first")} · frame ${col("maxFrame")} · work ${col("work")} · result ${col("latency")} · frames ${col("frames")} (${r.rows.length} moves) · ${released} ${tail}`);
        } else {
          console.log(`${label} frame ${stat(frames)} over ${frames.length} frames · result ${(resultAt - lastMove).toFixed(1)} after the last move · ${released} ${tail}`);
        }
      }
    }
    await page.close();
  }
} finally {
  await browser.close();
}
