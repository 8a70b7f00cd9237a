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

const SIDE = Number(process.argv[2]) || 1024;
const MOVES = Number(process.argv[3]) || 20;
const DIRS = process.argv.length > 4 ? process.argv.slice(4) : [WWW_DIR];

/** In the page: until nothing is pending, then one more frame. */
const idle = () =>
  new Promise((ok) => {
    const check = () => {
      const a = CA.app;
      if (!a.drawPending && !a.rebuildPending && !a.layoutPending) ok(performance.now());
      else requestAnimationFrame(check);
    };
    requestAnimationFrame(check);
  });

/** In the page: hooks that time each pointer move's work and latency. */
function instrument() {
  const a = CA.app, m = { work: 0, input: -1, rows: [], settle: [] };
  window.__drawBench = m;
  const timed = (obj, name, after) => {
    const f = obj[name].bind(obj);
    obj[name] = (...args) => {
      const t = performance.now();
      try { return f(...args); } finally { m.work += performance.now() - t; if (after) after(); }
    };
  };
  for (const c of a.panes.map((p) => p.canvas)) {
    c.addEventListener("pointermove", (e) => { m.input = e.timeStamp; m.t = performance.now(); }, { capture: true });
    c.addEventListener("pointermove", () => { m.work += performance.now() - m.t; });
  }
  timed(a, "rebuildNow");
  timed(a, "drawNow", () => {
    if (m.input < 0) return;
    m.rows.push({ work: m.work, latency: performance.now() - m.input });
    m.input = -1;
    m.work = 0;
  });
  if (a.settle) {
    const settle = a.settle.bind(a);
    a.settle = () => { const t = performance.now(); settle(); m.settle.push(performance.now() - t); };
  }
}

const browser = await launchBrowser();
try {
  const stat = (xs) => {
    const s = [...xs].sort((x, y) => x - y);
    return `median ${s[s.length >> 1].toFixed(1)}, max ${s[s.length - 1].toFixed(1)}`;
  };
  console.log(`drawing walls on a ${SIDE}×${SIDE} map, both panes (A* and improved A*, strict), ${MOVES} pointer moves of one cell each (headless chromium, --disable-gpu); ms per move`);
  for (const [dir, rate] of DIRS.flatMap((d) => [[d, 0.2], [d, 0]])) {
    if (DIRS.length > 1 && rate) console.log(` ${dir}:`);
    const page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
    await page.goto(fileUrl(dir, "index.html") + `#w=${SIDE}&h=${SIDE}&rate=${rate}&seed=1&cmp=1`);
    await page.waitForFunction((s) => window.CA && CA.app && CA.app.model.width === s && !CA.app.rebuildPending, SIDE, { timeout: 120000 });
    await page.evaluate(idle);
    await page.evaluate(instrument);
    await page.evaluate(() => { document.querySelector('input[name="tool"][value="draw"]').click(); });
    for (const where of ["event 0", "end"]) {
      await page.evaluate((w) => { if (w === "end") CA.app.timeline.toEnd(); else CA.app.timeline.toStart(); }, where);
      await page.evaluate(idle);
      // Cells in a row through the middle of the map, in pane A's canvas.
      const pts = await page.evaluate(([moves, row]) => {
        const a = CA.app, r = a.panes[0].renderer, rect = r.canvas.getBoundingClientRect();
        const k = r.canvas.width / rect.width, out = [];
        const y = Math.floor(a.model.height * row);
        for (let x = Math.floor(a.model.width * 0.3); out.length < moves + 1; x++) {
          const [cx, cy] = r.center(x, y);
          out.push({ x: rect.left + cx / k, y: rect.top + cy / k });
        }
        return out;
      }, [MOVES, where === "end" ? 0.55 : 0.45]);
      await page.mouse.move(pts[0].x, pts[0].y);
      await page.mouse.down();
      await page.evaluate(idle);
      await page.evaluate(() => { __drawBench.rows = []; __drawBench.settle = []; });
      for (let i = 1; i < pts.length; i++) {
        await page.mouse.move(pts[i].x, pts[i].y);
        await page.evaluate(idle);
      }
      await page.mouse.up();
      await page.waitForTimeout(400);
      await page.evaluate(idle);
      const r = await page.evaluate(() => ({ rows: __drawBench.rows, settle: __drawBench.settle, t: CA.app.timeline.t, total: CA.app.timeline.total }));
      const work = r.rows.map((x) => x.work), lat = r.rows.map((x) => x.latency);
      console.log(`  ${rate ? "20 % walls" : "no walls  "}, timeline at ${where.padEnd(7)}: work ${stat(work)} · latency ${stat(lat)} · settle ${r.settle.length ? stat(r.settle) : "—"} (${r.rows.length} moves drawn; ends at event ${r.t} of ${r.total})`);
    }
    await page.close();
  }
} finally {
  await browser.close();
}
