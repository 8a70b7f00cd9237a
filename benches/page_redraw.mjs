#!/usr/bin/env node
// Benchmark: how long the teaching page takes to redraw a 512×512 map (the target: under
// 5 ms), measured in headless chromium on the real page: the state-to-pixel pass of one
// pane (pixels painted in Rust + putImageData + scaled drawImage), the pane with its overlays,
// and a whole frame of both panes with counters. Also the rebuild after an edit on that map.
//
//   ./tasks.sh build && node benches/page_redraw.mjs
import { launchBrowser, fileUrl, WWW_DIR } from "../tests/js/helpers/browser.mjs";

const SIDE = 512;
const RUNS = 60;
const browser = await launchBrowser();
try {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  await page.goto(fileUrl(WWW_DIR, "index.html") + `#w=${SIDE}&h=${SIDE}&rate=0.2&seed=1&cmp=1`);
  await page.waitForFunction(() => window.CA && CA.app && CA.app.model.width === 512 && !CA.app.rebuildPending, null, { timeout: 60000 });
  const r = await page.evaluate(async ([runs]) => {
    const a = CA.app, p = a.panes[1];
    // Half-way through the search, so every state is on the map.
    a.timeline.seek(Math.floor(a.timeline.total / 2));
    await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    const stat = (xs) => { xs.sort((x, y) => x - y); return { median: xs[xs.length >> 1], p90: xs[Math.floor(xs.length * 0.9)], max: xs[xs.length - 1] }; };
    const rust = [], flushed = [], pane = [], frame = [];
    const view = { model: a.model, showCone: true, hover: null };
    for (let i = 0; i < runs; i++) {
      // What the panes do: the pixels made in Rust (search.paint), then the blit.
      const tr = performance.now();
      p.renderer.drawSearch(p.search);
      rust.push(performance.now() - tr);
      // The same, plus a 1-pixel read-back that forces chromium to finish rasterising.
      const tf = performance.now();
      p.renderer.drawSearch(p.search);
      p.renderer.ctx.getImageData(0, 0, 1, 1);
      flushed.push(performance.now() - tf);
      const t1 = performance.now();
      p.draw(view);
      pane.push(performance.now() - t1);
      const t2 = performance.now();
      a.drawNow();
      frame.push(performance.now() - t2);
    }
    const t3 = performance.now();
    a.rebuildNow();
    const rebuild = performance.now() - t3;
    return {
      canvas: [p.canvas.width, p.canvas.height],
      events: a.timeline.total,
      rust: stat(rust), flushed: stat(flushed), pane: stat(pane), frame: stat(frame), rebuild,
      detached: CA.timeRedraw(512, 512, 512, runs),
    };
  }, [RUNS]);
  const f = (s) => `median ${s.median.toFixed(2)} ms, p90 ${s.p90.toFixed(2)} ms, max ${s.max.toFixed(2)} ms`;
  console.log(`page redraw, ${SIDE}×${SIDE} map, canvas ${r.canvas.join("×")} device px, ${RUNS} runs (headless chromium, --disable-gpu)`);
  console.log(`  pixels painted in Rust (the panes):  ${f(r.rust)}`);
  console.log(`  Rust path, rasterised (read-back):   ${f(r.flushed)}`);
  console.log(`  one pane with overlays:            ${f(r.pane)}`);
  console.log(`  whole frame (2 panes + counters):  ${f(r.frame)}`);
  console.log(`  detached 512×512 canvas (the debug panel's button): median ${r.detached.median.toFixed(2)} ms, max ${r.detached.max.toFixed(2)} ms`);
  console.log(`  rebuild after an edit (both searches run to the end, optimum, seek): ${r.rebuild.toFixed(1)} ms (${r.events} events on the timeline)`);
} finally {
  await browser.close();
}
