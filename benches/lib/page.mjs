// What the page benchmarks (benches/page_*.mjs) share; not a benchmark itself (tasks.sh bench
// runs benches/*.mjs only).

/** In the page: until nothing is pending (no rebuild, redraw or catch-up), then one more frame. */
export const idle = () =>
  new Promise((ok) => {
    const check = () => {
      const a = CA.app;
      if (!a.drawPending && !a.rebuildPending && !a.layoutPending && !a.catchingUp && !a.frozen) ok(performance.now());
      else requestAnimationFrame(check);
    };
    requestAnimationFrame(check);
  });

/**
 * The page points of `moves + 1` neighbouring cells of one row of pane A's map, from 30 % of
 * its width; the row is at the fraction `row` of the height.
 * @returns {Promise<{x: number, y: number}[]>}
 */
export function rowPoints(page, moves, row) {
  return page.evaluate(([moves, row]) => {
    const a = CA.app, r = a.panes[0].renderer, rect = r.canvas.getBoundingClientRect();
    const k = r.canvas.width / rect.width, out = [];
    const y = Math.floor(a.model.height * row);
    for (let x = Math.floor(a.model.width * 0.3); out.length < moves + 1; x++) {
      const [cx, cy] = r.center(x, y);
      out.push({ x: rect.left + cx / k, y: rect.top + cy / k });
    }
    return out;
  }, [moves, row]);
}
