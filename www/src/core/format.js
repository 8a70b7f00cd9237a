// Numbers and coordinates for people, and the text of anything thrown.

/**
 * A number for people: null/NaN as "—", integers as they are, others with `digits`.
 * @param {number | null | undefined} x
 * @param {number} [digits] decimals for non-integers (3)
 */
export function fmt(x, digits) {
  if (x === null || x === undefined || Number.isNaN(x)) return "—";
  if (x === Infinity) return "∞";
  if (Number.isInteger(x)) return String(x);
  return x.toFixed(digits === undefined ? 3 : digits);
}

/**
 * An integer with thousands separators.
 * @param {number | null | undefined} x
 */
export const int = (x) => (x === null || x === undefined ? "—" : Number(x).toLocaleString("en-US"));

/** @typedef {{ x: number, y: number }} XY */

/**
 * "x, y" → {x, y}, or null when it is not two whole numbers.
 * @param {string | null | undefined} text
 * @returns {XY | null}
 */
export function parseXY(text) {
  const m = /^\s*(\d+)\s*[, ]\s*(\d+)\s*$/.exec(text || "");
  return m ? { x: Number(m[1]), y: Number(m[2]) } : null;
}

/**
 * The message text of anything thrown (wasm errors are JS Errors with a message).
 * @param {unknown} e
 */
export const errText = (e) => (e instanceof Error ? e.message : e && typeof e === "object" && "message" in e ? String(e.message) : String(e));

/**
 * The angle in degrees whose cosine is `c` (clamped to [−1, 1]).
 * @param {number} c
 */
export const degrees = (c) => (Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI;
