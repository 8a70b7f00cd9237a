// Keeping the user's work: the map (as .map text), start, goal and every setting in local
// storage, and a URL hash that reproduces the view (a lesson by name; a random map by its
// recipe; a drawn or loaded map packed into the link; endpoints, planners and their options)
// so a link can be shared. Everything read back (storage or link) is checked field by field:
// names are looked up as own properties only, numbers against the ranges the page states.
import { parseXY } from "../core/format.js";
import { MAX_PAGE_SIDE } from "../map/model.js";
import { defaultOptions, OPTIONS, optionKey, plannerSpec } from "../planners.js";
import { PANEL_IDS } from "./disclosure.js";

/** @typedef {import("../core/format.js").XY} XY */
/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("../map/model.js").MapModel} MapModel */
/** @typedef {import("../map/model.js").MapSource} MapSource */
/**
 * What is kept in local storage (every field may be missing in what is read back).
 * @typedef {object} SavedState
 * @property {{ text: string, start: XY | null, goal: XY | null, source: MapSource | null } | null} [map] endpoints: null when not valid
 * @property {{ width: number, height: number, rate: number, seed: number }} [random]
 * @property {Partial<PaneOptions>[]} [panes]
 * @property {boolean} [compare]
 * @property {number} [speed]
 * @property {boolean} [showCone]
 * @property {boolean} [largeType]
 * @property {string} [tool]
 * @property {string} [stepUnit]
 * @property {string[]} [panels] the sections shown (disclosure.js PANEL_IDS)
 */
/**
 * What a link holds.
 * @typedef {object} LinkState
 * @property {{ width: number, height: number, rate: number, seed: number, start: XY | null, goal: XY | null, keep: { start: XY, goal: XY } | null }} [random]
 * @property {{ text: string, width: number, height: number, start: XY | null, goal: XY | null, name?: string }} [map] a drawn or loaded map (`name`: the file it came from)
 * @property {string} [lesson] a lesson's id or number, as written
 * @property {(PaneOptions | null)[]} panes
 * @property {boolean} [compare]
 * @property {string[]} [panels] the sections shown (`show=`)
 */

const KEY = "cosine-astar.page.v1";
export const STORAGE_KEY = KEY;
/** Where the user's own map goes when a link replaces it (restorable from the page). */
const PREVIOUS_KEY = "cosine-astar.page.previous.v1";
export const PREVIOUS_KEY_NAME = PREVIOUS_KEY;

/** The drawing tools (the values of the Map panel's radio buttons). */
export const TOOLS = ["auto", "draw", "erase"];
/** Random maps: the ranges the Map panel states. */
export const RATE_MAX = 0.9;

/** @param {unknown} v @returns {v is Record<string, unknown>} */
const isObject = (v) => typeof v === "object" && v !== null && !Array.isArray(v);
/** @param {Record<string, unknown>} o @param {string} k */
const own = (o, k) => Object.prototype.hasOwnProperty.call(o, k);
/** @param {unknown} v @returns {v is number} */
const isInt = (v) => typeof v === "number" && Number.isInteger(v);
/** @param {unknown} v @returns {v is number} */
const isSide = (v) => isInt(v) && v >= 2 && v <= MAX_PAGE_SIDE;
/** @param {unknown} v @returns {v is XY} */
const isXY = (v) => isObject(v) && isInt(v.x) && isInt(v.y) && v.x >= 0 && v.y >= 0 && v.x < MAX_PAGE_SIDE && v.y < MAX_PAGE_SIDE;
/** @param {unknown} v @returns {v is number} */
const isRate = (v) => typeof v === "number" && Number.isFinite(v) && v >= 0 && v <= RATE_MAX;
/** @param {unknown} v @returns {v is number} */
const isSeed = (v) => isInt(v) && v >= 0 && v <= Number.MAX_SAFE_INTEGER;
/** A value for a message: short, no control characters. @param {unknown} v */
export function shown(v) {
  let t;
  try {
    t = typeof v === "string" ? JSON.stringify(v) : v === undefined ? "nothing" : JSON.stringify(v);
  } catch (e) {
    t = String(v);
  }
  t = String(t).replace(/[\u0000-\u001f\u007f]/g, "?");
  return t.length > 40 ? t.slice(0, 39) + "…" : t;
}

/**
 * One option value checked against its spec; the value, or undefined when it is not valid.
 * @param {import("../planners.js").OptionKey} key
 * @param {unknown} v
 * @returns {string | number | boolean | undefined}
 */
export function checkOption(key, v) {
  const spec = OPTIONS[key];
  if (spec.type === "checkbox") return typeof v === "boolean" ? v : undefined;
  if (spec.type === "select") {
    const hit = (spec.values || []).find((x) => x[0] === v);
    return hit ? hit[0] : undefined;
  }
  if (typeof v !== "number" || !Number.isFinite(v)) return undefined;
  if (spec.int && !Number.isInteger(v)) return undefined;
  if ((spec.min !== undefined && v < spec.min) || (spec.max !== undefined && v > spec.max)) return undefined;
  return v;
}

/**
 * Saved pane options, checked: an unknown planner drops the pane, a bad option falls back to
 * its default. Notes go to `dropped`.
 * @param {unknown} raw
 * @param {string} where e.g. "pane A"
 * @param {string[]} dropped
 * @returns {PaneOptions | null}
 */
function checkPane(raw, where, dropped) {
  if (!isObject(raw)) {
    dropped.push(`${where} (not a set of options)`);
    return null;
  }
  if (!plannerSpec(raw.algorithm)) {
    dropped.push(`${where}'s planner ${shown(raw.algorithm)}`);
    return null;
  }
  const opts = defaultOptions(/** @type {string} */ (raw.algorithm));
  /** @type {Record<string, unknown>} */
  const out = opts;
  for (const [k, v] of Object.entries(raw)) {
    if (k === "algorithm") continue;
    const key = optionKey(k);
    if (!key) continue; // an option of an older page: ignored
    const ok = checkOption(key, v);
    if (ok === undefined) dropped.push(`${where}'s ${OPTIONS[key].label} ${shown(v)}`);
    else out[key] = ok;
  }
  return opts;
}

/**
 * A saved map source, checked; null when it is not valid.
 * @param {unknown} v
 * @returns {MapSource | null}
 */
function checkSource(v) {
  if (!isObject(v)) return null;
  if (v.kind === "edited") return { kind: "edited" };
  if (v.kind === "file") return typeof v.name === "string" && v.name.length > 0 && v.name.length <= 255 ? { kind: "file", name: v.name } : null;
  if (v.kind === "random") {
    const keep = v.keep;
    if (!isSide(v.width) || !isSide(v.height) || !isRate(v.rate) || !isSeed(v.seed) || !isObject(keep) || !isXY(keep.start) || !isXY(keep.goal)) return null;
    return { kind: "random", width: v.width, height: v.height, rate: v.rate, seed: v.seed, keep: { start: { x: keep.start.x, y: keep.start.y }, goal: { x: keep.goal.x, y: keep.goal.y } } };
  }
  return null;
}

/**
 * Saved state as read back (anything: another version, another program, a hand edit),
 * checked field by field: what is valid is kept, what is not is left out and named in
 * `dropped` (for a message).
 * @param {unknown} raw
 * @returns {{ state: SavedState, dropped: string[] }}
 */
export function checkSaved(raw) {
  /** @type {string[]} */
  const dropped = [];
  /** @type {SavedState} */
  const state = {};
  if (!isObject(raw)) return { state, dropped: raw === null || raw === undefined ? [] : ["everything (not a saved state)"] };
  /** @param {string} k @param {(v: unknown) => boolean} ok @param {string} name */
  const flag = (k, ok, name) => {
    if (!own(raw, k) || raw[k] === undefined) return false;
    if (ok(raw[k])) return true;
    dropped.push(`${name} ${shown(raw[k])}`);
    return false;
  };
  const isBool = (/** @type {unknown} */ v) => typeof v === "boolean";
  if (flag("compare", isBool, "side by side")) state.compare = /** @type {boolean} */ (raw.compare);
  if (flag("showCone", isBool, "show cone")) state.showCone = /** @type {boolean} */ (raw.showCone);
  if (flag("largeType", isBool, "large type")) state.largeType = /** @type {boolean} */ (raw.largeType);
  if (flag("speed", (v) => typeof v === "number" && Number.isFinite(v) && v >= 1 && v <= 20000, "speed")) state.speed = /** @type {number} */ (raw.speed);
  if (flag("tool", (v) => typeof v === "string" && TOOLS.includes(v), "drawing tool")) state.tool = /** @type {string} */ (raw.tool);
  if (flag("stepUnit", (v) => v === "expand" || v === "event", "step unit")) state.stepUnit = /** @type {string} */ (raw.stepUnit);
  if (flag("panels", (v) => Array.isArray(v) && v.length <= PANEL_IDS.length && v.every((x) => typeof x === "string" && PANEL_IDS.includes(x)), "shown sections")) state.panels = /** @type {string[]} */ (raw.panels);
  if (own(raw, "random") && raw.random !== undefined) {
    const r = raw.random;
    if (isObject(r) && isSide(r.width) && isSide(r.height) && isRate(r.rate) && isSeed(r.seed)) state.random = { width: r.width, height: r.height, rate: r.rate, seed: r.seed };
    else {
      const o = isObject(r) ? r : {};
      const bad = !isObject(r) ? shown(r) : !isSide(o.width) ? `width ${shown(o.width)}` : !isSide(o.height) ? `height ${shown(o.height)}` : !isRate(o.rate) ? `rate ${shown(o.rate)}` : `seed ${shown(o.seed)}`;
      dropped.push(`the random-map settings (${bad}; sides go from 2 to ${MAX_PAGE_SIDE}, the rate from 0 to ${RATE_MAX}, the seed from 0)`);
    }
  }
  if (own(raw, "panes") && raw.panes !== undefined) {
    if (!Array.isArray(raw.panes)) dropped.push(`the planners ${shown(raw.panes)}`);
    else {
      state.panes = [];
      raw.panes.slice(0, 2).forEach((p, i) => {
        const opts = checkPane(p, "pane " + "AB"[i], dropped);
        /** @type {Partial<PaneOptions>[]} */ (state.panes)[i] = opts || {};
      });
    }
  }
  if (own(raw, "map") && raw.map !== undefined && raw.map !== null) {
    const m = raw.map;
    if (!isObject(m) || typeof m.text !== "string" || !m.text) dropped.push("the saved map (no map text)");
    else {
      const start = isXY(m.start) ? { x: m.start.x, y: m.start.y } : null;
      const goal = isXY(m.goal) ? { x: m.goal.x, y: m.goal.y } : null;
      if (!start && m.start !== undefined) dropped.push(`the map's start ${shown(m.start)}`);
      if (!goal && m.goal !== undefined) dropped.push(`the map's goal ${shown(m.goal)}`);
      let source = checkSource(m.source);
      if (!source && m.source !== undefined && m.source !== null) dropped.push(`where the map came from (${isObject(m.source) && m.source.kind === "file" ? `file name ${shown(m.source.name)}` : shown(m.source)})`);
      state.map = { text: m.text, start, goal, source };
    }
  }
  return { state, dropped };
}

/** Whether anything was saved by an earlier visit (valid or not). */
export function hasSaved() {
  try {
    return !!window.localStorage.getItem(KEY);
  } catch (e) {
    return false;
  }
}

/**
 * Reads the saved state, checked (also when storage is unavailable or the data is not JSON).
 * @returns {{ state: SavedState, dropped: string[] }}
 */
export function loadSaved() {
  /** @type {string | null} */
  let raw = null;
  try {
    raw = window.localStorage.getItem(KEY);
  } catch (e) {
    return { state: {}, dropped: [] }; // storage is off
  }
  if (!raw) return { state: {}, dropped: [] };
  let s;
  try {
    s = JSON.parse(raw);
  } catch (e) {
    return { state: {}, dropped: ["everything (the saved data is not JSON)"] };
  }
  if (isObject(s) && s.v !== 1) return { state: {}, dropped: [`everything (saved by another version: ${shown(s.v)})`] };
  return checkSaved(s);
}

/**
 * The user's own map, kept aside when a link replaced it; null when there is none.
 * @returns {{ text: string, start: XY | null, goal: XY | null, source: MapSource | null } | null}
 */
export function loadPrevious() {
  try {
    const raw = window.localStorage.getItem(PREVIOUS_KEY);
    if (!raw) return null;
    const { state } = checkSaved({ v: 1, map: JSON.parse(raw) });
    return state.map || null;
  } catch (e) {
    return null;
  }
}

/**
 * Keeps `map` aside (the user's own map, before a link replaced it); false when the browser
 * refuses.
 * @param {{ text: string, start: XY | null, goal: XY | null, source: MapSource | null }} map
 */
export function savePrevious(map) {
  try {
    window.localStorage.setItem(PREVIOUS_KEY, JSON.stringify(map));
    return true;
  } catch (e) {
    return false;
  }
}

/** Forgets the kept-aside map. */
export function dropPrevious() {
  try {
    window.localStorage.removeItem(PREVIOUS_KEY);
  } catch (e) { /* storage is off */ }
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
  neighborhood: "nb", heuristic: "h", tie: "tie", cosine: "cos", omega: "w", minCos: "c", crossWeight: "cw", filter: "f",
  ants: "ants", iterations: "it", alpha: "al", beta: "be", rho: "rho", acoSeed: "as",
};

/** @param {XY} p */
const xy = (p) => `${p.x},${p.y}`;

/**
 * The longest packed map a link carries (characters of the `map=` value). Links far longer
 * than this are cut by mail programs, chat apps and some servers; a larger map goes into a
 * .map file instead.
 */
export const MAX_LINK_MAP_CHARS = 8000;

/** @param {Uint8Array} bytes */
function toBase64url(bytes) {
  let bin = "";
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

/** @param {string} s */
function fromBase64url(s) {
  if (!/^[A-Za-z0-9_-]*$/.test(s)) throw new Error("link: the packed map has characters outside base64url");
  const bin = atob(s.replace(/-/g, "+").replace(/_/g, "/") + "===".slice((s.length + 3) % 4));
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

/**
 * The blocked cells of Moving AI .map text (row-major), with its size. Only the page's own
 * toMap() text is read here, so the format is known to be well-formed.
 * @param {string} text
 */
function cellsOf(text) {
  const lines = text.split("\n");
  const at = lines.indexOf("map");
  const rows = lines.slice(at + 1).filter((l) => l.length > 0);
  const height = rows.length, width = height ? rows[0].length : 0;
  const cells = new Uint8Array(width * height);
  rows.forEach((r, y) => {
    for (let x = 0; x < width; x++) cells[y * width + x] = ".GS".includes(r[x]) ? 0 : 1;
  });
  return { width, height, cells };
}

/** Base64url characters for `n` bytes (no padding). @param {number} n */
const base64urlLength = (n) => Math.ceil((n * 4) / 3);

/**
 * A grid packed for a link: "b" + the cells as bits (1 = wall, row-major, high bit first) or
 * "r" + run lengths (free first, alternating, each a LEB128 varint), whichever is shorter,
 * in base64url. The value is "WxH" + that. Read from the grid's bits directly (wasm
 * `Grid.blockedBits`), never through the map's text: at 1024² the text form alone took
 * tens of milliseconds on the main thread.
 * @param {{ width: number, height: number, blockedBits(): Uint8Array }} grid
 * @param {number} [maxChars] above this length the value is not written (only its length)
 * @returns {{ value: string | null, length: number }}
 */
export function packGrid(grid, maxChars = Infinity) {
  const width = grid.width, height = grid.height, n = width * height;
  const bits = grid.blockedBits();
  if (bits.length !== Math.ceil(n / 8)) throw new Error(`link: the grid gave ${bits.length} bytes of cells for ${width}×${height}`);
  // The run lengths, given up as soon as they are no shorter than the bits (then "b" wins).
  const runs = new Uint8Array(bits.length);
  let len = 0, cur = 0, run = 0, fits = true;
  /** @param {number} v */
  const push = (v) => {
    while (v >= 0x80) {
      if (len >= runs.length) return false;
      runs[len++] = (v & 0x7f) | 0x80;
      v = Math.floor(v / 128);
    }
    if (len >= runs.length) return false;
    runs[len++] = v;
    return true;
  };
  const whole = n >> 3;
  for (let k = 0; k < whole && fits; k++) {
    const b = bits[k];
    if (b === (cur ? 0xff : 0)) { run += 8; continue; }
    for (let j = 7; j >= 0; j--) {
      const v = (b >> j) & 1;
      if (v === cur) run++;
      else if (!push(run)) { fits = false; break; } else { cur = v; run = 1; }
    }
  }
  for (let i = whole * 8; i < n && fits; i++) {
    const v = (bits[i >> 3] >> (7 - (i & 7))) & 1;
    if (v === cur) run++;
    else if (!push(run)) fits = false;
    else { cur = v; run = 1; }
  }
  if (fits) fits = push(run) && len < bits.length;
  const head = `${width}x${height}`;
  const bytes = fits ? runs.subarray(0, len) : bits;
  const length = head.length + 1 + base64urlLength(bytes.length);
  if (length > maxChars) return { value: null, length };
  return { value: head + (fits ? "r" : "b") + toBase64url(bytes), length };
}

/**
 * `packGrid` of Moving AI .map text (the page's own toMap() text): the same value.
 * @param {string} text the map's .map text
 */
export function packMap(text) {
  const { width, height, cells } = cellsOf(text);
  const bits = new Uint8Array(Math.ceil(cells.length / 8));
  for (let i = 0; i < cells.length; i++) if (cells[i]) bits[i >> 3] |= 0x80 >> (i & 7);
  return /** @type {string} */ (packGrid({ width, height, blockedBits: () => bits }).value);
}

/**
 * The .map text of a packed grid; throws with a readable message when it is malformed.
 * @param {string} value
 * @returns {{ text: string, width: number, height: number }}
 */
export function unpackMap(value) {
  const m = /^(\d{1,5})x(\d{1,5})([rb])(.*)$/.exec(value);
  if (!m) throw new Error(`link: “map=${shown(value).slice(1, -1)}” is not a packed map (WxH, then r or b, then base64url)`);
  const width = Number(m[1]), height = Number(m[2]);
  if (!isSide(width) || !isSide(height)) throw new Error(`link: the packed map is ${width}×${height}; sides go from 2 to ${MAX_PAGE_SIDE}`);
  const bytes = fromBase64url(m[4]);
  const n = width * height;
  const cells = new Uint8Array(n);
  if (m[3] === "b") {
    if (bytes.length !== Math.ceil(n / 8)) throw new Error(`link: the packed map has ${bytes.length} bytes, a ${width}×${height} map needs ${Math.ceil(n / 8)}`);
    for (let i = 0; i < n; i++) cells[i] = bytes[i >> 3] & (0x80 >> (i & 7)) ? 1 : 0;
  } else {
    let i = 0, at = 0, cur = 0;
    while (at < bytes.length) {
      let v = 0, shift = 0, b;
      do {
        if (at >= bytes.length || shift > 28) throw new Error("link: the packed map ends inside a run length");
        b = bytes[at++];
        v |= (b & 0x7f) << shift;
        shift += 7;
      } while (b & 0x80);
      if (i + v > n) throw new Error(`link: the packed map's runs cover more than the ${width}×${height} cells`);
      cells.fill(cur, i, i + v);
      i += v;
      cur ^= 1;
    }
    if (i !== n) throw new Error(`link: the packed map's runs cover ${i} of the ${width}×${height} = ${n} cells`);
  }
  const rows = [];
  for (let y = 0; y < height; y++) {
    let r = "";
    for (let x = 0; x < width; x++) r += cells[y * width + x] ? "@" : ".";
    rows.push(r);
  }
  return { text: `type octile\nheight ${height}\nwidth ${width}\nmap\n${rows.join("\n")}\n`, width, height };
}

/**
 * The hash for a view: a random map by its recipe, any other map packed (up to
 * MAX_LINK_MAP_CHARS; above that only the planners, and `tooLarge` says how long it was).
 * @param {MapModel} model
 * @param {PaneOptions[]} panes
 * @param {boolean} compare
 * @returns {{ hash: string, tooLarge: number }}
 */
export function encodeHash(model, panes, compare) {
  const q = new URLSearchParams();
  const src = model.source;
  let tooLarge = 0;
  let withEndpoints = false;
  if (src && src.kind === "random") {
    q.set("w", String(src.width));
    q.set("h", String(src.height));
    q.set("rate", String(src.rate));
    q.set("seed", String(src.seed));
    if (xy(src.keep.start) !== xy(model.start) || xy(src.keep.goal) !== xy(model.goal)) {
      q.set("ks", xy(src.keep.start));
      q.set("kg", xy(src.keep.goal));
    }
    withEndpoints = true;
  } else if (model.grid) {
    const packed = packGrid(model.grid, MAX_LINK_MAP_CHARS);
    if (packed.value !== null) {
      q.set("map", packed.value);
      if (src && src.kind === "file") q.set("name", src.name.slice(0, 100));
      withEndpoints = true;
    } else tooLarge = packed.length;
  }
  if (withEndpoints) {
    q.set("s", xy(model.start));
    q.set("g", xy(model.goal));
  }
  panes.forEach((opts, i) => {
    const k = "ab"[i];
    const spec = plannerSpec(opts.algorithm);
    if (!spec) return;
    q.set(k, opts.algorithm);
    for (const o of spec.uses) {
      const v = opts[o];
      if (o === "heuristic" && !v) continue;
      q.set(`${k}.${SHORT[o]}`, typeof v === "boolean" ? (v ? "1" : "0") : String(v));
    }
  });
  q.set("cmp", compare ? "1" : "0");
  return { hash: "#" + q.toString(), tooLarge };
}

/**
 * Reads a hash into {lesson?, random?, map?, panes: [opts?, opts?], compare?}. Throws with a
 * readable message when a value is malformed or out of the page's ranges.
 * @param {string} hash
 * @returns {LinkState}
 */
export function decodeHash(hash) {
  const q = new URLSearchParams((hash || "").replace(/^#/, ""));
  /** @type {LinkState} */
  const out = { panes: [null, null] };
  if (![...q.keys()].length) return out;
  /** @param {string} k */
  const val = (k) => shown(q.get(k) ?? "").slice(1, -1);
  /** @param {string} k @param {boolean} [int] */
  const num = (k, int) => {
    const v = Number(q.get(k));
    if (q.get(k) === "" || !Number.isFinite(v) || (int && !Number.isInteger(v))) throw new Error(`link: “${k}=${val(k)}” is not a ${int ? "whole " : ""}number`);
    return v;
  };
  /** @param {string} k */
  const point = (k) => {
    const p = parseXY(q.get(k));
    if (!p) throw new Error(`link: “${k}=${val(k)}” is not “x,y”`);
    return p;
  };
  if (q.has("show")) {
    const ids = (q.get("show") || "").split(",").filter((x) => x !== "");
    const bad = ids.find((x) => !PANEL_IDS.includes(x));
    if (bad !== undefined) throw new Error(`link: “show=${val("show")}” names no section “${shown(bad).slice(1, -1)}” (sections: ${PANEL_IDS.join(", ")})`);
    out.panels = ids;
  }
  if (q.has("lesson")) {
    out.lesson = q.get("lesson") || "";
    return out; // a lesson is its own map and planners
  }
  const start = q.has("s") ? point("s") : null;
  const goal = q.has("g") ? point("g") : null;
  if (q.has("map")) {
    // The file name the page wrote (a lesson's map keeps its name, so it is not taken for the
    // user's own when a Back or a link brings it again).
    const name = q.get("name") || "";
    out.map = { ...unpackMap(q.get("map") || ""), start, goal, ...(name && name.length <= 255 ? { name } : {}) };
  } else if (q.has("w") || q.has("seed")) {
    const keep = q.has("ks") ? { start: point("ks"), goal: point("kg") } : start && goal ? { start, goal } : null;
    out.random = { width: num("w", true), height: num("h", true), rate: num("rate"), seed: num("seed", true), start, goal, keep };
  }
  ["a", "b"].forEach((k, i) => {
    if (!q.has(k)) return;
    const algorithm = q.get(k) || "";
    if (!plannerSpec(algorithm)) throw new Error(`link: unknown planner “${val(k)}”`);
    const opts = defaultOptions(algorithm);
    for (const [o, s] of Object.entries(SHORT)) {
      const key = `${k}.${s}`;
      if (!q.has(key)) continue;
      const ok = optionKey(o);
      if (!ok) continue;
      const spec = OPTIONS[ok];
      const raw = q.get(key) || "";
      /** @type {unknown} */
      let v = raw;
      if (spec.type === "checkbox") v = raw === "1" || raw === "true";
      else if (spec.type === "number" || ok === "neighborhood") v = raw === "" ? NaN : Number(raw);
      const checked = checkOption(ok, v);
      if (checked === undefined) {
        const range = spec.type === "number" ? `a number${spec.int ? " (whole)" : ""} from ${spec.min}${spec.max !== undefined ? " to " + spec.max : ""}` : `one of ${(spec.values || []).map((x) => x[0] || "auto").join(", ")}`;
        throw new Error(`link: “${key}=${val(key)}” is not ${range}`);
      }
      /** @type {Record<string, unknown>} */ (opts)[ok] = checked;
    }
    out.panes[i] = opts;
  });
  if (q.has("cmp")) out.compare = q.get("cmp") !== "0";
  return out;
}
