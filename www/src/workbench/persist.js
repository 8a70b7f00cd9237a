// Keeping the user's work: the map (as .map text), start, goal and every setting in local
// storage, and a URL hash that reproduces a random-map view (size, rate, seed, endpoints,
// planners and their options) so a link can be shared.
import { parseXY } from "../core/format.js";
import { defaultOptions, OPTIONS, PLANNERS } from "../planners.js";

/** @typedef {import("../core/format.js").XY} XY */
/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("../map/model.js").MapModel} MapModel */
/** @typedef {import("../map/model.js").MapSource} MapSource */
/**
 * What is kept in local storage (every field may be missing in what is read back).
 * @typedef {object} SavedState
 * @property {{ text: string, start: XY, goal: XY, source: MapSource | null } | null} [map]
 * @property {{ width: number, height: number, rate: number, seed: number }} [random]
 * @property {Partial<PaneOptions>[]} [panes]
 * @property {boolean} [compare]
 * @property {number} [speed]
 * @property {boolean} [showCone]
 * @property {boolean} [largeType]
 * @property {string} [tool]
 * @property {string} [stepUnit]
 */
/**
 * What a link holds.
 * @typedef {object} LinkState
 * @property {{ width: number, height: number, rate: number, seed: number, start: XY | null, goal: XY | null, keep: { start: XY, goal: XY } | null }} [random]
 * @property {(PaneOptions | null)[]} panes
 * @property {boolean} [compare]
 */

const KEY = "cosine-astar.page.v1";
export const STORAGE_KEY = KEY;

/**
 * Reads the saved state, or null (also when storage is unavailable or the data is bad).
 * @returns {SavedState | null}
 */
export function loadSaved() {
  try {
    const raw = window.localStorage.getItem(KEY);
    if (!raw) return null;
    const s = JSON.parse(raw);
    return s && s.v === 1 ? s : null;
  } catch (e) {
    return null;
  }
}

/**
 * Saves `state`; returns an error text when the browser refuses (e.g. a huge map).
 * @param {SavedState} state
 * @returns {string | null}
 */
export function save(state) {
  try {
    window.localStorage.setItem(KEY, JSON.stringify({ v: 1, ...state }));
    return null;
  } catch (e) {
    // Keep the settings at least.
    try {
      window.localStorage.setItem(KEY, JSON.stringify({ v: 1, ...state, map: null }));
    } catch (e2) { /* storage is off */ }
    return "the map is too large to keep in this browser's local storage; save it as a .map file";
  }
}

/** Short names of the options in the hash. @type {Record<import("../planners.js").OptionKey, string>} */
const SHORT = {
  neighborhood: "nb", heuristic: "h", tie: "tie", cosine: "cos", omega: "w", minCos: "c", filter: "f",
  ants: "ants", iterations: "it", alpha: "al", beta: "be", rho: "rho", acoSeed: "as",
};

/** @param {XY} p */
const xy = (p) => `${p.x},${p.y}`;

/**
 * The hash for a view: the map only when it is a random one (else just the planners).
 * @param {MapModel} model
 * @param {PaneOptions[]} panes
 * @param {boolean} compare
 */
export function encodeHash(model, panes, compare) {
  const q = new URLSearchParams();
  const src = model.source;
  if (src && src.kind === "random") {
    q.set("w", String(src.width));
    q.set("h", String(src.height));
    q.set("rate", String(src.rate));
    q.set("seed", String(src.seed));
    if (xy(src.keep.start) !== xy(model.start) || xy(src.keep.goal) !== xy(model.goal)) {
      q.set("ks", xy(src.keep.start));
      q.set("kg", xy(src.keep.goal));
    }
    q.set("s", xy(model.start));
    q.set("g", xy(model.goal));
  }
  panes.forEach((opts, i) => {
    const k = "ab"[i];
    q.set(k, opts.algorithm);
    for (const o of PLANNERS[opts.algorithm].uses) {
      const v = opts[o];
      if (o === "heuristic" && !v) continue;
      q.set(`${k}.${SHORT[o]}`, typeof v === "boolean" ? (v ? "1" : "0") : String(v));
    }
  });
  q.set("cmp", compare ? "1" : "0");
  return "#" + q.toString();
}

/**
 * Reads a hash into {random?: {width, height, rate, seed, keep, start, goal}, panes: [opts?, opts?], compare?}.
 * Throws with a readable message when a value is malformed.
 * @param {string} hash
 * @returns {LinkState}
 */
export function decodeHash(hash) {
  const q = new URLSearchParams((hash || "").replace(/^#/, ""));
  /** @type {LinkState} */
  const out = { panes: [null, null] };
  if (![...q.keys()].length) return out;
  /** @param {string} k @param {boolean} [int] */
  const num = (k, int) => {
    const v = Number(q.get(k));
    if (q.get(k) === "" || !Number.isFinite(v) || (int && !Number.isInteger(v))) throw new Error(`link: “${k}=${q.get(k)}” is not a ${int ? "whole " : ""}number`);
    return v;
  };
  /** @param {string} k */
  const point = (k) => {
    const p = parseXY(q.get(k));
    if (!p) throw new Error(`link: “${k}=${q.get(k)}” is not “x,y”`);
    return p;
  };
  if (q.has("w") || q.has("seed")) {
    const start = q.has("s") ? point("s") : null;
    const goal = q.has("g") ? point("g") : null;
    const keep = q.has("ks") ? { start: point("ks"), goal: point("kg") } : start && goal ? { start, goal } : null;
    out.random = { width: num("w", true), height: num("h", true), rate: num("rate"), seed: num("seed", true), start, goal, keep };
  }
  ["a", "b"].forEach((k, i) => {
    if (!q.has(k)) return;
    const algorithm = q.get(k) || "";
    if (!PLANNERS[algorithm]) throw new Error(`link: unknown planner “${algorithm}”`);
    const opts = defaultOptions(algorithm);
    for (const [o, s] of Object.entries(SHORT)) {
      const key = `${k}.${s}`;
      if (!q.has(key)) continue;
      const spec = OPTIONS[o];
      const raw = q.get(key);
      if (spec.type === "checkbox") opts[o] = raw === "1" || raw === "true";
      else if (spec.type === "number" || o === "neighborhood") {
        const v = Number(raw);
        if (raw === "" || !Number.isFinite(v)) throw new Error(`link: “${key}=${raw}” is not a number`);
        opts[o] = v;
      } else {
        if (!spec.values.some((x) => String(x[0]) === raw)) throw new Error(`link: “${key}=${raw}” is not one of ${spec.values.map((x) => x[0] || "auto").join(", ")}`);
        opts[o] = raw;
      }
    }
    if (opts.neighborhood !== 4 && opts.neighborhood !== 8) throw new Error(`link: neighbourhood must be 4 or 8 (got ${opts.neighborhood})`);
    out.panes[i] = opts;
  });
  if (q.has("cmp")) out.compare = q.get("cmp") !== "0";
  return out;
}
