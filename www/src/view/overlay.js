// What is drawn over the cells: the path as a line, start and goal markers, the current
// node, the hovered cell, and the "why" geometry — the vector S→G and the c_min cone.
import { colors } from "../palette.js";

/** @typedef {import("./render.js").Renderer} Renderer */
/** @typedef {import("../core/format.js").XY} XY */


/**
 * The c_min cone: improved A* keeps a neighbour A when the angle between A→E and S→E is at
 * most arccos(c_min), i.e. A lies in the cone with apex E, axis towards S and that
 * half-angle. Shades the outside (where neighbours are filtered) and draws the two edges.
 * @param {Renderer} r
 * @param {XY} start
 * @param {XY} goal
 * @param {number} minCos
 */
export function cone(r, start, goal, minCos) {
  if (minCos <= -1) return; // keeps everything
  const ctx = r.ctx;
  const [gx, gy] = r.center(goal.x, goal.y);
  const [sx, sy] = r.center(start.x, start.y);
  const axis = Math.atan2(sy - gy, sx - gx);
  const half = Math.acos(Math.max(-1, Math.min(1, minCos)));
  const far = (r.canvas.width + r.canvas.height) * 2;
  ctx.save();
  ctx.beginPath();
  // The map and its margin: where the cone covers the whole map (S and E at opposite
  // corners) its edges are seen leaving E outside the map.
  const m = r.margin;
  ctx.rect(r.ox - m, r.oy - m, r.cell * r.w + 2 * m, r.cell * r.h + 2 * m);
  ctx.clip();
  // The filtered region: everything outside the wedge.
  ctx.beginPath();
  ctx.moveTo(gx, gy);
  ctx.arc(gx, gy, far, axis + half, axis - half + 2 * Math.PI);
  ctx.closePath();
  ctx.fillStyle = "rgba(204,121,167,0.10)";
  ctx.fill();
  // The two edges.
  ctx.beginPath();
  for (const a of [axis - half, axis + half]) {
    ctx.moveTo(gx, gy);
    ctx.lineTo(gx + far * Math.cos(a), gy + far * Math.sin(a));
  }
  ctx.setLineDash([6 * r.dpr, 5 * r.dpr]);
  ctx.lineWidth = 1.5 * r.dpr * r.ui;
  ctx.strokeStyle = colors().cone;
  ctx.stroke();
  ctx.setLineDash([]);
  // The angle, labelled near the apex.
  const label = `${Math.round((half * 180) / Math.PI)}°`;
  const rad = Math.max(28 * r.dpr, r.cell * 3);
  ctx.beginPath();
  ctx.arc(gx, gy, rad, axis - half, axis);
  ctx.lineWidth = 1.2 * r.dpr;
  ctx.stroke();
  const la = axis - half / 2;
  textWithHalo(ctx, r, label, gx + (rad + 14 * r.dpr * r.ui) * Math.cos(la), gy + (rad + 14 * r.dpr * r.ui) * Math.sin(la), 12 * r.ui);
  ctx.restore();
}

/**
 * The vector S→E as an arrow.
 * @param {Renderer} r
 * @param {XY} start
 * @param {XY} goal
 */
export function vector(r, start, goal) {
  const ctx = r.ctx;
  const [sx, sy] = r.center(start.x, start.y);
  const [gx, gy] = r.center(goal.x, goal.y);
  const len = Math.hypot(gx - sx, gy - sy);
  if (len < 1) return;
  const ux = (gx - sx) / len, uy = (gy - sy) / len;
  const head = Math.min(14 * r.dpr, len / 3);
  ctx.save();
  ctx.strokeStyle = "rgba(0,0,0,0.55)";
  ctx.fillStyle = "rgba(0,0,0,0.55)";
  ctx.lineWidth = 2 * r.dpr;
  ctx.setLineDash([2 * r.dpr, 4 * r.dpr]);
  ctx.beginPath();
  ctx.moveTo(sx, sy);
  ctx.lineTo(gx - ux * head, gy - uy * head);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(gx, gy);
  ctx.lineTo(gx - ux * head - uy * head * 0.45, gy - uy * head + ux * head * 0.45);
  ctx.lineTo(gx - ux * head + uy * head * 0.45, gy - uy * head - ux * head * 0.45);
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}

/**
 * Starts a canvas path through the centres of the cells `path` (cell ids).
 * @param {Renderer} r
 * @param {ArrayLike<number>} path
 * @param {number} width
 */
function tracePath(r, path, width) {
  const ctx = r.ctx;
  ctx.beginPath();
  for (let i = 0; i < path.length; i++) {
    const id = path[i];
    const [x, y] = r.center(id % width, Math.floor(id / width));
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
}

/**
 * The found path as a line through cell centres (the cells are coloured already).
 * @param {Renderer} r
 * @param {ArrayLike<number> | null} path
 * @param {number} width
 */
export function path(r, path, width) {
  if (!path || path.length < 2) return;
  const ctx = r.ctx;
  ctx.save();
  tracePath(r, path, width);
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  ctx.strokeStyle = "#5a3b00";
  ctx.lineWidth = Math.max(1.5 * r.dpr, r.cell * 0.18);
  ctx.stroke();
  ctx.restore();
}

/**
 * The exact (MILP) path as a dashed line with a white halo, drawn over the pane's own path
 * so both can be compared on one map.
 * @param {Renderer} r
 * @param {ArrayLike<number> | null} path
 * @param {number} width
 */
export function exactPath(r, path, width) {
  if (!path || path.length < 2) return;
  const ctx = r.ctx;
  ctx.save();
  tracePath(r, path, width);
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  const w = Math.max(1.5 * r.dpr, r.cell * 0.14);
  ctx.strokeStyle = "rgba(255,255,255,0.9)";
  ctx.lineWidth = w + 2 * r.dpr;
  ctx.stroke();
  ctx.setLineDash([Math.max(4 * r.dpr, r.cell * 0.5), Math.max(3 * r.dpr, r.cell * 0.35)]);
  ctx.strokeStyle = colors().exact;
  ctx.lineWidth = w;
  ctx.stroke();
  ctx.restore();
}

/**
 * A round marker with a letter: visible even when cells are 1 pixel wide.
 * @param {Renderer} r
 * @param {XY} p
 * @param {string} color
 * @param {string} letter
 */
export function endpoint(r, p, color, letter) {
  const ctx = r.ctx;
  const [x, y] = r.center(p.x, p.y);
  const rad = Math.min(Math.max(r.cell * 0.48, 7 * r.dpr * r.ui), r.cell * 0.48 + r.margin);
  ctx.save();
  ctx.beginPath();
  ctx.arc(x, y, rad, 0, 2 * Math.PI);
  ctx.fillStyle = color;
  ctx.fill();
  ctx.lineWidth = Math.max(1.5 * r.dpr, rad * 0.14);
  ctx.strokeStyle = "#ffffff";
  ctx.stroke();
  ctx.fillStyle = "#ffffff";
  ctx.font = `bold ${Math.round(rad * 1.2)}px system-ui, sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillText(letter, x, y + rad * 0.06);
  ctx.restore();
}

/**
 * A square ring around a cell (black inside white, readable on every colour).
 * @param {Renderer} r
 * @param {XY} p
 * @param {string} color
 * @param {number} minPx
 */
export function ring(r, p, color, minPx) {
  const ctx = r.ctx;
  const c = r.cell;
  const pad = Math.max((minPx * r.dpr * r.ui - c) / 2, 0);
  const x = r.ox + p.x * c - pad, y = r.oy + p.y * c - pad, s = c + 2 * pad;
  ctx.save();
  ctx.lineWidth = Math.max(2 * r.dpr, c * 0.12);
  ctx.strokeStyle = "#ffffff";
  ctx.strokeRect(x - ctx.lineWidth, y - ctx.lineWidth, s + 2 * ctx.lineWidth, s + 2 * ctx.lineWidth);
  ctx.strokeStyle = color;
  ctx.strokeRect(x, y, s, s);
  ctx.restore();
}

/**
 * The line from a cell to its parent: where it was reached from.
 * @param {Renderer} r
 * @param {XY} p
 * @param {[number, number] | null} parent
 */
export function parentLink(r, p, parent) {
  if (!parent) return;
  const ctx = r.ctx;
  const [x, y] = r.center(p.x, p.y);
  const [px, py] = r.center(parent[0], parent[1]);
  ctx.save();
  ctx.strokeStyle = "#000";
  ctx.lineWidth = Math.max(1.5 * r.dpr, r.cell * 0.1);
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(px, py);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(px, py, Math.max(2 * r.dpr, r.cell * 0.12), 0, 2 * Math.PI);
  ctx.fillStyle = "#000";
  ctx.fill();
  ctx.restore();
}

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {Renderer} r
 * @param {string} text
 * @param {number} x
 * @param {number} y
 * @param {number} size
 */
function textWithHalo(ctx, r, text, x, y, size) {
  ctx.font = `600 ${Math.round(size * r.dpr)}px system-ui, sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.lineWidth = 3 * r.dpr;
  ctx.strokeStyle = "rgba(255,255,255,0.9)";
  ctx.strokeText(text, x, y);
  ctx.fillStyle = "#222";
  ctx.fillText(text, x, y);
}
