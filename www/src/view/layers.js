// What the "Overlays" panel draws on a pane, over its cells: where the two searches differ,
// the path BFS finds through a failing strict pane with the filtered cells that cut it, cos θ
// as a heat map with the c_min contour, and numbers on cells. The per-cell work is done in
// Rust (paintDifference, paintCosHeat, cosContour, cellNumbers); this module scales it up.
import { colors } from "../palette.js";
import { wasm } from "../core/wasm.js";

/** @typedef {import("./render.js").Renderer} Renderer */

/**
 * Paints the cells only `a` expanded and only `b` expanded over r's cells (Rust's
 * paintDifference into the renderer's layer image) and returns the counts.
 * @param {Renderer} r
 * @param {wasm_bindgen.Search} a
 * @param {wasm_bindgen.Search} b
 * @returns {wasm_bindgen.Difference}
 */
export function difference(r, a, b) {
  const d = wasm.paintDifference(a, b, r.layerImage);
  r.drawLayer(1);
  return d;
}

/**
 * cos θ as a heat map over the cells, and the c_min contour on the grid.
 * @param {Renderer} r
 * @param {wasm_bindgen.Search} s
 * @param {number} minCos
 */
export function heat(r, s, minCos) {
  s.paintCosHeat(r.layerImage, minCos);
  r.drawLayer(0.85);
  const seg = s.cosContour(minCos);
  const ctx = r.ctx, c = r.cell;
  ctx.save();
  ctx.beginPath();
  for (let i = 0; i < seg.length; i += 4) {
    ctx.moveTo(r.ox + seg[i] * c, r.oy + seg[i + 1] * c);
    ctx.lineTo(r.ox + seg[i + 2] * c, r.oy + seg[i + 3] * c);
  }
  ctx.lineCap = "square";
  ctx.strokeStyle = "rgba(255,255,255,0.95)";
  ctx.lineWidth = Math.max(3 * r.dpr, c * 0.16);
  ctx.stroke();
  ctx.strokeStyle = "#000";
  ctx.lineWidth = Math.max(1.5 * r.dpr, c * 0.08);
  ctx.stroke();
  ctx.restore();
}

/**
 * The path that exists (BFS's, found by the wasm core), drawn faintly, and rings on the
 * filtered cells that cut it (on the path or next to it).
 * @param {Renderer} r
 * @param {ArrayLike<number>} path
 * @param {number[]} cut
 * @param {number} width
 */
export function cutPath(r, path, cut, width) {
  const ctx = r.ctx;
  ctx.save();
  ctx.beginPath();
  for (let i = 0; i < path.length; i++) {
    const [x, y] = r.center(path[i] % width, Math.floor(path[i] / width));
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  ctx.globalAlpha = 0.55;
  ctx.strokeStyle = "#000";
  ctx.lineWidth = Math.max(1.5 * r.dpr, r.cell * 0.12);
  ctx.setLineDash([Math.max(2 * r.dpr, r.cell * 0.2), Math.max(3 * r.dpr, r.cell * 0.3)]);
  ctx.stroke();
  ctx.restore();
  const c = r.cell, pad = Math.max((8 * r.dpr - c) / 2, 0);
  ctx.save();
  for (const id of cut) {
    const x = r.ox + (id % width) * c - pad, y = r.oy + Math.floor(id / width) * c - pad, s = c + 2 * pad;
    ctx.lineWidth = Math.max(2 * r.dpr, c * 0.14);
    ctx.strokeStyle = "#000";
    ctx.strokeRect(x, y, s, s);
    ctx.lineWidth = Math.max(1 * r.dpr, c * 0.07);
    ctx.strokeStyle = colors().filtered;
    ctx.strokeRect(x + ctx.lineWidth, y + ctx.lineWidth, s - 2 * ctx.lineWidth, s - 2 * ctx.lineWidth);
  }
  ctx.restore();
}

/**
 * The filtered cells of `states` on the path or next to one of its cells (4 or 8 around).
 * @param {ArrayLike<number>} path
 * @param {Uint8Array} states
 * @param {number} width
 * @param {number} height
 * @param {number} neighborhood 4 or 8
 * @returns {number[]}
 */
export function cutCells(path, states, width, height, neighborhood) {
  const FILTERED = 4;
  const out = new Set();
  const around = neighborhood === 8 ? [[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1], [1, 1], [1, -1], [-1, 1], [-1, -1]] : [[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1]];
  for (let i = 0; i < path.length; i++) {
    const x = path[i] % width, y = Math.floor(path[i] / width);
    for (const [dx, dy] of around) {
      const nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
      const id = ny * width + nx;
      if (states[id] === FILTERED) out.add(id);
    }
  }
  return [...out];
}

/** What the numbers on cells can show. */
export const NUMBER_KINDS = {
  off: "off",
  g: "G (cost from S)",
  h: "H (estimate to E)",
  h1: "H₁ = H − ω·cos θ",
  f: "F (the planner's priority)",
  ghf: "G, H (H₁), F",
  cos: "cos θ",
};
/** @typedef {keyof typeof NUMBER_KINDS} NumberKind */

/** Smallest cell, in CSS pixels, that gets one number (three for "ghf"). */
export const MIN_CELL_PX = { one: 22, three: 40 };

/**
 * A number as short as it can be told apart in a cell.
 * @param {number} v
 * @param {number} digits
 */
function short(v, digits) {
  if (Number.isInteger(v)) return String(v);
  return v.toFixed(digits).replace(/0+$/, "").replace(/\.$/, "");
}

/**
 * Numbers on the cells, when they are large enough (else nothing, and false).
 * @param {Renderer} r
 * @param {wasm_bindgen.Search} s
 * @param {NumberKind} kind
 * @param {boolean} improved whether this pane's H is H₁ (improved A* with ω ≠ 0)
 * @returns {boolean} whether they were drawn
 */
export function numbers(r, s, kind, improved) {
  if (kind === "off") return false;
  const three = kind === "ghf";
  const css = r.cell / r.dpr;
  if (css < (three ? MIN_CELL_PX.three : MIN_CELL_PX.one)) return false;
  const w = r.w, h = r.h;
  /** @type {[string, Float64Array][]} */
  const rows = three
    ? [["G", s.cellNumbers("g", 0, 0, w, h)], [improved ? "H₁" : "H", s.cellNumbers(improved ? "h1" : "h", 0, 0, w, h)], ["F", s.cellNumbers("f", 0, 0, w, h)]]
    : [["", s.cellNumbers(kind, 0, 0, w, h)]];
  const ctx = r.ctx, c = r.cell;
  const size = three ? Math.min(c * 0.26, 14 * r.dpr) : Math.min(c * 0.34, 16 * r.dpr);
  ctx.save();
  ctx.font = `600 ${Math.round(size)}px system-ui, sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  const digits = kind === "cos" ? 2 : c / r.dpr >= 34 ? 2 : 1;
  // G and F exist once a cell was reached; H is shown there too (everywhere it would fill
  // the map), cos θ on every free cell.
  const reach = kind === "h" || kind === "h1" ? s.cellNumbers("g", 0, 0, w, h) : rows[0][1];
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = y * w + x;
      if (Number.isNaN(reach[i])) continue;
      const rgba = s.cellRgba(x, y);
      const lum = 0.2126 * (rgba >>> 24) + 0.7152 * ((rgba >>> 16) & 255) + 0.0722 * ((rgba >>> 8) & 255);
      const color = lum < 140 ? "#ffffff" : "#111111";
      ctx.fillStyle = color;
      const cx = r.ox + (x + 0.5) * c;
      rows.forEach(([label, vals], k) => {
        const v = vals[i];
        if (Number.isNaN(v)) return;
        const text = (three ? label + " " : "") + short(v, digits);
        const cy = r.oy + y * c + (three ? (k + 0.5) * (c / 3) + c * 0.02 : c / 2);
        ctx.fillText(text, cx, cy, c * 0.94);
        r.numbersDrawn.push([i, text, color]);
      });
    }
  }
  ctx.restore();
  return true;
}
