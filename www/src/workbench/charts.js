// Small line charts as inline SVG (no library): one line per algorithm over the obstacle
// rates, each with an Okabe–Ito colour, its own marker shape and dash pattern, so the series
// stay apart without colour (colour-blind readers, grey-scale print).
import { el } from "../core/dom.js";

const NS = "http://www.w3.org/2000/svg";

/** @typedef {{ color: string, marker: string, dash: string, label: string }} SeriesStyle */

/** How each algorithm is drawn: colour, marker, dash, and its name for people. @type {Record<string, SeriesStyle>} */
export const SERIES = {
  bfs: { color: "#000000", marker: "circle", dash: "", label: "BFS (optimum)" },
  dijkstra: { color: "#E69F00", marker: "plus", dash: "2 3", label: "Dijkstra" },
  astar: { color: "#0072B2", marker: "square", dash: "", label: "A*" },
  "cp-astar": { color: "#56B4E9", marker: "diamond", dash: "6 3", label: "CP-A*" },
  "improved-strict": { color: "#D55E00", marker: "triangle", dash: "", label: "improved A*, strict (paper)" },
  "improved-deferred": { color: "#009E73", marker: "down", dash: "6 3", label: "improved A*, deferred" },
  "improved-off": { color: "#7a7a7a", marker: "circle-open", dash: "1 3", label: "improved A*, no filter" },
  aco: { color: "#CC79A7", marker: "cross", dash: "8 3 2 3", label: "ACO" },
};

/**
 * An SVG element with attributes and children.
 * @param {string} tag
 * @param {Record<string, string | number | null | undefined>} [attrs]
 * @param {Node | null | (Node | null)[]} [children]
 * @returns {SVGElement}
 */
function svg(tag, attrs, children) {
  const n = /** @type {SVGElement} */ (document.createElementNS(NS, tag));
  for (const [k, v] of Object.entries(attrs || {})) if (v !== undefined && v !== null) n.setAttribute(k, String(v));
  for (const c of /** @type {(Node | null)[]} */ ([]).concat(children || [])) if (c) n.append(c);
  return n;
}

/**
 * A marker of `shape` centred on (x, y).
 * @param {string} shape
 * @param {number} x
 * @param {number} y
 * @param {string} color
 */
function marker(shape, x, y, color) {
  const s = 4.2;
  const filled = { fill: color, stroke: "#fff", "stroke-width": 1 };
  switch (shape) {
    case "square": return svg("rect", { x: x - s, y: y - s, width: 2 * s, height: 2 * s, ...filled });
    case "diamond": return svg("path", { d: `M${x} ${y - s * 1.3}L${x + s * 1.3} ${y}L${x} ${y + s * 1.3}L${x - s * 1.3} ${y}Z`, ...filled });
    case "triangle": return svg("path", { d: `M${x} ${y - s * 1.3}L${x + s * 1.2} ${y + s}L${x - s * 1.2} ${y + s}Z`, ...filled });
    case "down": return svg("path", { d: `M${x} ${y + s * 1.3}L${x + s * 1.2} ${y - s}L${x - s * 1.2} ${y - s}Z`, ...filled });
    case "cross": return svg("path", { d: `M${x - s} ${y - s}L${x + s} ${y + s}M${x + s} ${y - s}L${x - s} ${y + s}`, stroke: color, "stroke-width": 2.2, fill: "none" });
    case "plus": return svg("path", { d: `M${x - s} ${y}L${x + s} ${y}M${x} ${y - s}L${x} ${y + s}`, stroke: color, "stroke-width": 2.2, fill: "none" });
    case "circle-open": return svg("circle", { cx: x, cy: y, r: s, fill: "#fff", stroke: color, "stroke-width": 1.8 });
    default: return svg("circle", { cx: x, cy: y, r: s, ...filled });
  }
}

/**
 * About five round tick values from lo to hi.
 * @param {number} lo
 * @param {number} hi
 */
function niceTicks(lo, hi) {
  if (!(hi > lo)) hi = lo + 1;
  const raw = (hi - lo) / 5;
  const mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) || 10 * mag;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Number(v.toPrecision(12)));
  return out;
}

/**
 * @param {number} v
 * @param {string} [unit]
 */
function tickLabel(v, unit) {
  const a = Math.abs(v);
  const s = a >= 1e6 ? Number((v / 1e6).toPrecision(3)) + "M" : a >= 1e4 ? Number((v / 1e3).toPrecision(3)) + "k" : a >= 100 ? String(Math.round(v)) : String(Number(v.toPrecision(3)));
  return s + (unit || "");
}

/**
 * A line chart. spec: { title, yLabel, unit, series: [{ key, points: [[rate, value|null]] }],
 * rates: [..], yMin, yMax, log }. Returns an <svg> with a <title> and <desc> for screen readers.
 * @param {{ title: string, yLabel: string, unit?: string, series: { key: string, points: [number, number | null][] }[], rates: number[], yMin?: number, yMax?: number, log?: boolean }} spec
 */
export function lineChart(spec) {
  const W = 420, H = 260, L = 62, R = 12, T = 30, B = 46;
  const xs = spec.rates;
  const values = spec.series.flatMap((s) => s.points.flatMap((p) => (p[1] !== null && Number.isFinite(p[1]) ? [p[1]] : [])));
  const positive = values.filter((v) => v > 0);
  const log = !!spec.log && positive.length > 0;
  let lo = spec.yMin !== undefined ? spec.yMin : 0;
  // All values equal to the floor (e.g. every deviation 0): a unit range, not a sliver.
  let hi = spec.yMax !== undefined ? spec.yMax : Math.max(...values, lo);
  if (spec.yMax === undefined && !(hi > lo)) hi = lo + 1 / 1.08;
  let ticks;
  if (log) {
    lo = Math.pow(10, Math.floor(Math.log10(Math.min(...positive))));
    hi = Math.pow(10, Math.ceil(Math.log10(Math.max(...positive))));
    if (hi <= lo) hi = lo * 10;
    ticks = [];
    for (let v = lo; v <= hi * 1.0001; v *= 10) ticks.push(v);
  } else {
    if (spec.yMax === undefined) hi = hi > lo ? hi * 1.08 : lo + 1;
    ticks = niceTicks(lo, hi);
    hi = Math.max(hi, ticks[ticks.length - 1]);
  }
  const xMin = Math.min(...xs), xMax = Math.max(...xs);
  /** @param {number} r */
  const px = (r) => (xMax > xMin ? L + ((r - xMin) / (xMax - xMin)) * (W - L - R) : (L + W - R) / 2);
  /** @param {number} v */
  const py = (v) => {
    const t = log ? (Math.log10(Math.max(v, lo)) - Math.log10(lo)) / (Math.log10(hi) - Math.log10(lo)) : (v - lo) / (hi - lo);
    return H - B - t * (H - T - B);
  };
  const root = svg("svg", { viewBox: `0 0 ${W} ${H}`, class: "chart", role: "img" });
  const title = svg("title");
  title.textContent = spec.title;
  const desc = svg("desc");
  desc.textContent = spec.series.map((s) => `${SERIES[s.key].label}: ` + s.points.map((p) => `${Math.round(p[0] * 100)} % → ${p[1] === null ? "none" : tickLabel(p[1], spec.unit)}`).join(", ")).join("; ");
  root.append(title, desc);
  root.append(svg("text", { x: L, y: 17, class: "chart-title" }, [document.createTextNode(spec.title + (log ? " (log scale)" : ""))]));
  // Grid lines and y ticks.
  for (const v of ticks) {
    const y = py(v);
    root.append(svg("line", { x1: L, x2: W - R, y1: y, y2: y, class: "chart-grid" }));
    const t = svg("text", { x: L - 6, y: y + 4, class: "chart-tick", "text-anchor": "end" });
    t.textContent = tickLabel(v, spec.unit);
    root.append(t);
  }
  // x ticks: the rates run.
  for (const r of xs) {
    const x = px(r);
    root.append(svg("line", { x1: x, x2: x, y1: H - B, y2: H - B + 5, class: "chart-axis" }));
    const t = svg("text", { x, y: H - B + 18, class: "chart-tick", "text-anchor": "middle" });
    t.textContent = `${Math.round(r * 1000) / 10}`;
    root.append(t);
  }
  root.append(svg("line", { x1: L, x2: W - R, y1: H - B, y2: H - B, class: "chart-axis" }));
  root.append(svg("line", { x1: L, x2: L, y1: T - 4, y2: H - B, class: "chart-axis" }));
  const xl = svg("text", { x: (L + W - R) / 2, y: H - 8, class: "chart-label", "text-anchor": "middle" });
  xl.textContent = "obstacle rate (%)";
  const yl = svg("text", { x: 14, y: (T + H - B) / 2, class: "chart-label", "text-anchor": "middle", transform: `rotate(-90 14 ${(T + H - B) / 2})` });
  yl.textContent = spec.yLabel;
  root.append(xl, yl);
  // The series: a line through the rates that have a value, a marker on each.
  for (const s of spec.series) {
    const st = SERIES[s.key];
    const pts = s.points.flatMap((p) => (p[1] !== null && Number.isFinite(p[1]) ? [/** @type {[number, number]} */ ([p[0], p[1]])] : []));
    if (!pts.length) continue;
    const g = svg("g", { class: "series", "data-series": s.key });
    if (pts.length > 1) {
      g.append(svg("polyline", {
        points: pts.map((p) => `${px(p[0]).toFixed(1)},${py(p[1]).toFixed(1)}`).join(" "),
        fill: "none", stroke: st.color, "stroke-width": 2, "stroke-dasharray": st.dash || null, "stroke-linejoin": "round",
      }));
    }
    for (const p of pts) g.append(marker(st.marker, px(p[0]), py(p[1]), st.color));
    root.append(g);
  }
  return root;
}

/**
 * The legend shared by the charts: marker, line and name of each series shown.
 * @param {string[]} keys
 */
export function chartLegend(keys) {
  const box = el("ul", { class: "chart-legend", "aria-label": "Chart legend" });
  for (const k of keys) {
    const st = SERIES[k];
    const icon = svg("svg", { viewBox: "0 0 34 14", width: 34, height: 14, "aria-hidden": "true" }, [
      svg("line", { x1: 1, x2: 33, y1: 7, y2: 7, stroke: st.color, "stroke-width": 2, "stroke-dasharray": st.dash || null }),
      marker(st.marker, 17, 7, st.color),
    ]);
    box.append(el("li", {}, [icon, " " + st.label]));
  }
  return box;
}
