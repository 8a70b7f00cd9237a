// The planners the page offers and the options each one reads, with a label and a one-line
// explanation for every control, read from the wasm catalog (src/wasm/catalog.rs): a new
// planner, option or range is changed there only.
import { catalog } from "./catalog.js";
/**
 * @typedef {object} OptionSpec
 * @property {string} label
 * @property {string} short the name in messages
 * @property {string} explain
 * @property {"select" | "checkbox" | "number"} type
 * @property {[string | number, string][]} [values] select: value and its label
 * @property {number} [min]
 * @property {number} [max]
 * @property {number} [step]
 * @property {string | number | boolean} def
 * @property {string} [aco] the field of the nested `aco` options it is sent as
 * @property {boolean} [int] whole numbers only
 */

/**
 * The options of a pane as the controls hold them: every option present, so switching planners
 * keeps values.
 * @typedef {object} PaneOptions
 * @property {string} algorithm
 * @property {number} neighborhood
 * @property {string} heuristic "" = auto
 * @property {string} tie
 * @property {boolean} cosine
 * @property {number} omega
 * @property {number} minCos
 * @property {number} crossWeight
 * @property {string} filter
 * @property {number} ants
 * @property {number} iterations
 * @property {number} alpha
 * @property {number} beta
 * @property {number} rho
 * @property {number} acoSeed
 */
/** @typedef {keyof Omit<PaneOptions, "algorithm">} OptionKey */

/**
 * @typedef {object} PlannerSpec
 * @property {string} label
 * @property {string} name
 * @property {string} explain
 * @property {OptionKey[]} uses the options the planner reads
 * @property {{ expanded?: string, openSize?: null }} [counters] counter names that differ
 * @property {string | null} fixedTie its tie-break in words when it has no tie option
 */

/**
 * Every option, as the controls show it, in their order: filled from the wasm catalog
 * (src/wasm/catalog.rs) by loadPlanners(), which the page entries call once the wasm started.
 * @type {Record<OptionKey, OptionSpec>}
 */
export const OPTIONS = /** @type {Record<OptionKey, OptionSpec>} */ ({});

/** The planners a pane offers, in menu order (from the catalog, as OPTIONS). @type {Record<string, PlannerSpec>} */
export const PLANNERS = {};

/** Fills OPTIONS and PLANNERS from the catalog (once). */
export function loadPlanners() {
  if (Object.keys(PLANNERS).length) return;
  for (const o of catalog().options) {
    /** @type {Record<string, OptionSpec>} */ (OPTIONS)[o.key] = {
      label: o.label,
      short: o.short,
      explain: o.help,
      type: o.kind,
      values: o.choices ? o.choices.map((c) => /** @type {[string | number, string]} */ ([c.value, c.label])) : undefined,
      min: o.min ?? undefined,
      max: o.max ?? undefined,
      step: o.step ?? undefined,
      def: o.default,
      aco: o.path.length === 2 && o.path[0] === "aco" ? o.path[1] : undefined,
      int: o.integer,
    };
  }
  for (const a of catalog().algorithms) {
    if (!a.inPanes) continue;
    PLANNERS[a.name] = {
      label: a.label,
      name: a.title,
      explain: a.explain,
      uses: /** @type {OptionKey[]} */ (a.options),
      counters: a.work === "cells" && a.hasOpen ? undefined : { expanded: a.work === "cells" ? undefined : a.work, openSize: a.hasOpen ? undefined : null },
      fixedTie: a.fixedTieBreak,
    };
  }
}

/**
 * The planner called `name`; throws for one the page does not offer (for names the page itself
 * set; names from outside go through plannerSpec).
 * @param {string} name
 * @returns {PlannerSpec}
 */
export function knownPlanner(name) {
  const p = planner(name);
  if (!p) throw new Error(`unknown planner "${name}"`);
  return p;
}

/** @returns {Record<OptionKey, OptionSpec>} */
export const options = () => (loadPlanners(), OPTIONS);
/** @returns {Record<string, PlannerSpec>} */
export const planners = () => (loadPlanners(), PLANNERS);
/**
 * @param {unknown} name
 * @returns {PlannerSpec | undefined}
 */
export const planner = (name) => (loadPlanners(), plannerSpec(name));

/**
 * The planner called `name`, or undefined: an own property only, so a name from outside (a
 * link, saved state) such as "constructor" or "__proto__" is not a planner.
 * @param {unknown} name
 * @returns {PlannerSpec | undefined}
 */
export function plannerSpec(name) {
  return typeof name === "string" && Object.prototype.hasOwnProperty.call(PLANNERS, name) ? PLANNERS[name] : undefined;
}

/**
 * The option called `name`, or undefined (own properties only, as plannerSpec).
 * @param {unknown} name
 * @returns {OptionKey | undefined}
 */
export function optionKey(name) {
  return typeof name === "string" && Object.prototype.hasOwnProperty.call(OPTIONS, name) ? /** @type {OptionKey} */ (name) : undefined;
}

/**
 * The most ACO work the page runs, in ants × iterations × (width + height) (an ant walks up
 * to about width + height cells or more): a pane runs its search to the end before showing
 * it, and this is about a second on a shared 2-core machine (200 walks on 48², 10 ants × 20
 * iterations, take about 50 ms; 2,000 walks on 1024² about 2.8 s). The CLI has no such limit.
 */
export const MAX_ACO_WORK = 1000000;

/**
 * Default options of a planner (every option present, so switching keeps values).
 * @param {string} algorithm
 * @returns {PaneOptions}
 */
export function defaultOptions(algorithm) {
  /** @type {Record<string, unknown>} */
  const o = { algorithm };
  for (const [k, spec] of Object.entries(OPTIONS)) o[k] = spec.def;
  return /** @type {PaneOptions} */ (o);
}

/**
 * The options object for `new Search(...)`: only what the planner reads, typed.
 * @param {PaneOptions} opts
 * @returns {wasm_bindgen.SearchOptions}
 */
export function toWasmOptions(opts) {
  const p = plannerSpec(opts.algorithm);
  if (!p) throw new Error(`unknown planner "${opts.algorithm}"`);
  /** @type {Record<string, unknown>} */
  const out = { algorithm: opts.algorithm };
  /** @type {Record<string, unknown>} */
  const aco = {};
  for (const k of p.uses) {
    const v = opts[k];
    if (k === "heuristic" && !v) continue; // auto
    const spec = OPTIONS[k];
    if (spec.aco) out.aco = Object.assign(aco, { [spec.aco]: v });
    else out[k] = v;
  }
  return /** @type {wasm_bindgen.SearchOptions} */ (out);
}

/**
 * The heuristic in effect, named.
 * @param {PaneOptions} opts
 */
export function heuristicName(opts) {
  if (opts.heuristic) return opts.heuristic;
  return Number(opts.neighborhood) === 8 ? "octile" : "manhattan";
}

/** Whether the planner runs the cosine filter. @param {PaneOptions} opts */
export const filters = (opts) => opts.algorithm === "improved" && opts.filter !== "off";

/**
 * One line naming the planner and what it uses; the tie-break is always named.
 * @param {PaneOptions} opts
 */
export function describe(opts) {
  const p = plannerSpec(opts.algorithm);
  if (!p) return `unknown planner "${opts.algorithm}"`;
  const parts = [`${opts.neighborhood}-conn`];
  if (p.uses.includes("heuristic")) parts.push("H " + heuristicName(opts));
  if (p.uses.includes("crossWeight") && opts.crossWeight !== OPTIONS.crossWeight.def) parts.push(`w ${opts.crossWeight}`);
  if (opts.algorithm === "improved") {
    parts.push(opts.cosine ? `ω ${opts.omega}` : "no cos term");
    parts.push(opts.filter === "off" ? "filter off" : `c_min ${opts.minCos} ${opts.filter}`);
  }
  if (opts.algorithm === "aco") {
    parts.push(`${opts.ants} ants × ${opts.iterations}`, `α ${opts.alpha} β ${opts.beta} ρ ${opts.rho}`, `seed ${opts.acoSeed}`);
  }
  return parts.join(" · ");
}

/**
 * The tie-break a pane uses, in words (BFS has none: its queue is first in, first out).
 * @param {PaneOptions} opts
 */
export function tieName(opts) {
  const p = plannerSpec(opts.algorithm);
  if (!p) return "FIFO queue";
  if (p.fixedTie) return p.fixedTie;
  const v = (OPTIONS.tie.values || []).find((v) => v[0] === opts.tie);
  return v ? v[1] : opts.tie;
}

/**
 * A number as a refusal quotes it, in plain words where the digits say nothing: NaN (an empty
 * field) is "nothing", ±Infinity (e.g. 1e400) "a number too large".
 * @param {number} v
 */
export function shownNumber(v) {
  if (Number.isNaN(v)) return "nothing";
  if (v === Infinity || v === -Infinity) return `a number too ${v > 0 ? "large" : "small"} (${v > 0 ? "" : "−"}∞)`;
  return String(v);
}

/**
 * Checks options as the controls hold them; returns an error text or null. The wasm checks
 * again (and its message is shown if it disagrees), but this names the field.
 * @param {PaneOptions} opts
 * @param {{ width: number, height: number }} [map] the map it will run on (for ACO's work limit)
 */
export function checkOptions(opts, map) {
  const planner = plannerSpec(opts.algorithm);
  if (!planner) return `unknown planner "${opts.algorithm}"`;
  if (opts.algorithm === "improved") {
    if (!Number.isFinite(opts.omega) || opts.omega < 0) return `ω must be a number ≥ 0 (got ${shownNumber(opts.omega)})`;
    if (!Number.isFinite(opts.minCos) || opts.minCos < -1 || opts.minCos > 1)
      return `c_min must be a number between −1 and 1 (got ${shownNumber(opts.minCos)})`;
  }
  for (const k of planner.uses) {
    const spec = OPTIONS[k];
    if (spec.type === "select") {
      if (k === "neighborhood" ? Number(opts[k]) !== 4 && Number(opts[k]) !== 8 : !(spec.values || []).some((x) => x[0] === opts[k]))
        return `${spec.label} must be one of ${(spec.values || []).map((x) => x[0] === "" ? "auto" : x[0]).join(", ")} (got ${JSON.stringify(opts[k])})`;
      continue;
    }
    if (spec.type !== "number" || k === "omega" || k === "minCos") continue;
    const v = Number(opts[k]);
    const ok = Number.isFinite(v) && (!spec.int || Number.isInteger(v)) && (spec.min === undefined || v >= spec.min) && (spec.max === undefined || v <= spec.max);
    if (!ok) return `${spec.label} must be ${spec.int ? "a whole number" : "a number"}${spec.min !== undefined ? " from " + spec.min : ""}${spec.max !== undefined ? " to " + spec.max : ""} (got ${shownNumber(v)})`;
  }
  if (opts.algorithm === "aco" && map) {
    const walks = opts.ants * opts.iterations, most = Math.floor(MAX_ACO_WORK / (map.width + map.height));
    if (walks > most)
      return `${opts.ants.toLocaleString("en")} ants × ${opts.iterations.toLocaleString("en")} iterations is more than the page runs on a ${map.width} × ${map.height} map: at most ${most.toLocaleString("en")} ant walks here (the CLI has no limit)`;
  }
  return null;
}

/**
 * The reference planner of a neighbourhood: BFS (steps) for 4, Dijkstra (√2 diagonals) for 8.
 * @param {number | string} neighborhood
 * @returns {wasm_bindgen.SearchOptions}
 */
export const referenceOptions = (neighborhood) =>
  Number(neighborhood) === 8 ? { algorithm: "dijkstra", neighborhood: 8 } : { algorithm: "bfs", neighborhood: 4 };
