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

/**
 * A count and its noun, singular for 1: "1 cell", "644 cells" (thousands separated).
 * @param {number} n
 * @param {string} one the singular
 * @param {string} [many] the plural (one + "s")
 */
export const count = (n, one, many) => `${int(n)} ${Number(n) === 1 ? one : many || one + "s"}`;

/**
 * How B's count compares with A's, in words a student reads correctly: "the same" only when
 * the counts are equal; "+0.5 %" (one decimal) under 1 %, "under 0.1 % more" below that;
 * a whole percent up to ten times apart; "644 times fewer" / "12 times as many" beyond.
 * Null when A's count is 0 or B's is 0 (nothing to divide by, or B did nothing: the counts say it).
 * @param {number} b
 * @param {number} a
 * @returns {string | null}
 */
export function comparePercent(b, a) {
  if (!(a > 0) || !(b > 0)) return null;
  if (b === a) return "the same";
  if (a >= 10 * b) return `${Math.round(a / b).toLocaleString("en-US")} times fewer`;
  if (b >= 10 * a) return `${Math.round(b / a).toLocaleString("en-US")} times as many`;
  const d = (100 * (b - a)) / a;
  const sign = d < 0 ? "−" : "+";
  const m = Math.abs(d);
  if (m < 0.05) return `under 0.1 % ${d < 0 ? "fewer" : "more"}`;
  if (m < 1) return `${sign}${m.toFixed(1)} %`;
  return `${sign}${Math.round(m)} %`;
}

/** What a refusal calls a number field the browser cannot read (validity.badInput: "1e400", "1e"). */
export const UNREADABLE = "something that is not a number it can hold: too large, or not a number";

/**
 * A number field's text as a refusal quotes it: "nothing" when empty, {@link UNREADABLE} when
 * the browser could not read it (its value is "" then too), else the text typed. A number
 * field drops letters as they are typed ("abc" leaves it empty): what {@link trackTyped}
 * saw typed is quoted then.
 * @param {HTMLInputElement} input
 */
export const fieldText = (input) => {
  if (input.value.trim() !== "") return input.value.trim();
  if (input.validity.badInput) return UNREADABLE;
  const typed = (input.dataset.typed || "").trim();
  return typed ? `“${typed}”, which is no number: the field keeps none of it` : "nothing";
};

/**
 * Keeps in `data-typed` what was typed into a number field, the characters the browser
 * dropped included (see {@link fieldText}); it follows the value on every input.
 * @param {HTMLInputElement} input
 */
export function trackTyped(input) {
  input.addEventListener("keydown", (e) => {
    if (e.key.length === 1 && !e.ctrlKey && !e.metaKey && !e.altKey) input.dataset.typed = (input.dataset.typed || "") + e.key;
    // An empty field fires no input event for these: what was typed goes as it would.
    else if (e.key === "Backspace" && input.value === "") input.dataset.typed = (input.dataset.typed || "").slice(0, -1);
    else if (e.key === "Delete" && input.value === "") input.dataset.typed = "";
  });
  input.addEventListener("input", () => {
    input.dataset.typed = input.value;
  });
}

/** The CLI options an optimality note names, in the page's words (see {@link optionsInWords}). */
const OPTION_WORDS = /** @type {[RegExp, string][]} */ ([
  [/--filter off\b/g, "filter “off”"],
  [/--omega (\S+) or less\b/g, "ω at most $1"],
  [/--omega (\S+)/g, "ω = $1"],
  [/--algo dijkstra \(or astar\)/g, "Dijkstra (or plain A*)"],
  [/--algo astar\b/g, "plain A*"],
  [/--algo dijkstra\b/g, "Dijkstra"],
  [/--heuristic octile\b/g, "the octile heuristic"],
  [/--cross-weight auto\b/g, "cross weight “auto”"],
]);

/**
 * An alternative the wasm states as CLI options ("--filter off with --omega 0.5 or less
 * keeps …; --algo astar is optimal"), for a student: the sentence in words, and each
 * clause's options as one command-line fragment ("--filter off --omega 0.5", "--algo astar").
 * @param {string} alt
 * @returns {{ words: string, flags: string[] }}
 */
export function optionsInWords(alt) {
  let words = alt;
  for (const [re, to] of OPTION_WORDS) words = words.replace(re, to);
  const flags = alt
    .split(";")
    .map((clause) => (clause.match(/--[a-z-]+ [^\s;,()]+/g) || []).join(" "))
    .filter((f) => f !== "");
  return { words: words.replace(/\.?$/, "."), flags };
}
