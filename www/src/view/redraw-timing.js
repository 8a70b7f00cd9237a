// The debug panel's redraw timing (and benches/page_redraw.mjs): a pane's redraw of a big map,
// measured in a detached canvas.
import { wasm } from "../core/wasm.js";
import { Renderer } from "./render.js";

/**
 * Times redraws of a w×h map in a detached canvas of `size`×`size` device pixels, each
 * finished by a 1-pixel read-back so the time includes rasterising: returns
 * { median, max } in ms over `runs` redraws of a pattern of all states.
 * @param {number} w
 * @param {number} h
 * @param {number} size
 * @param {number} runs
 * @returns {{ median: number, max: number, runs: number }}
 */
export function timeRedraw(w, h, size, runs) {
  const canvas = document.createElement("canvas");
  canvas.width = size;
  canvas.height = size;
  const r = new Renderer(canvas);
  r.setMapSize(w, h);
  // A search half-way through on a random map: every state is on the map, painted in Rust
  // as the panes are; one more event per frame, as in playback.
  const grid = wasm.Grid.random(w, h, 0.2, 1, 0, 0, w - 1, h - 1);
  const search = new wasm.Search(grid, 0, 0, w - 1, h - 1, { algorithm: "astar" });
  const total = search.run().counters.events;
  search.seek(Math.floor(total / 2));
  const times = [];
  for (let k = 0; k < runs; k++) {
    search.step(1);
    const t0 = performance.now();
    r.drawSearch(search);
    r.ctx.getImageData(0, 0, 1, 1); // a read-back makes chromium finish rasterising
    times.push(performance.now() - t0);
  }
  search.free();
  grid.free();
  times.sort((a, b) => a - b);
  return { median: times[times.length >> 1], max: times[times.length - 1], runs };
}
