// The planners the page offers and the options each one reads, with a label and a one-line
// explanation for every control. New planners of the core (ACO, MILP) are added here.
/**
 * @typedef {object} OptionSpec
 * @property {string} label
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
 */

/** Every option, as the controls show it. @type {Record<OptionKey, OptionSpec>} */
export const OPTIONS = {
  neighborhood: {
    label: "Neighbourhood",
    explain: "4: up/down/left/right (the paper's). 8: diagonals too, cost √2, no corner cutting.",
    type: "select",
    values: [[4, "4-connected"], [8, "8-connected"]],
    def: 4,
  },
  heuristic: {
    label: "Heuristic H",
    explain: "Estimate of the distance to the goal E. Auto: Manhattan for 4, octile for 8 (both exact on an empty grid).",
    type: "select",
    values: [["", "auto"], ["manhattan", "Manhattan"], ["octile", "octile"], ["euclidean", "Euclidean"]],
    def: "",
  },
  tie: {
    label: "Tie-break",
    explain: "Which of several cells with equal F leaves OPEN first. It changes what is expanded — and, with H₁, the path.",
    type: "select",
    values: [["fifo", "FIFO (first in)"], ["lifo", "LIFO (last in)"], ["high-g", "high G first"], ["low-g", "low G first"]],
    def: "fifo",
  },
  cosine: {
    label: "Cosine term",
    explain: "H₁ = H − ω·cos θ (Eq. 7): cells near the line S→E get a smaller F.",
    type: "checkbox",
    def: true,
  },
  omega: {
    label: "ω (weight)",
    explain: "Weight of the cosine term. On a 4-grid, 1 only reorders ties while the filter never fires (e.g. corner to corner); larger trades optimality for speed.",
    type: "number",
    min: 0,
    max: 1000,
    step: 0.1,
    def: 1,
  },
  minCos: {
    label: "c_min",
    explain: "Keep a neighbour only if cos θ ≥ c_min. 0.5 = the paper's 60°; −1 keeps everything.",
    type: "number",
    min: -1,
    max: 1,
    step: 0.05,
    def: 0.5,
  },
  filter: {
    label: "Filter",
    explain: "strict: a filtered cell is gone (the paper; may miss paths). deferred: it waits until OPEN is empty (complete). off: no filter.",
    type: "select",
    values: [["strict", "strict (paper)"], ["deferred", "deferred (complete)"], ["off", "off"]],
    def: "strict",
  },
  // ACO (the paper's other control). Sent to wasm nested as { aco: { ants, ... } }.
  ants: { label: "Ants", explain: "Ants per iteration; each walks from S until it reaches E or gets stuck.", type: "number", min: 1, max: 10000, step: 1, def: 10, aco: "ants", int: true },
  iterations: { label: "Iterations", explain: "Rounds of ants; pheromone evaporates and is laid after each round.", type: "number", min: 1, max: 100000, step: 1, def: 20, aco: "iterations", int: true },
  alpha: { label: "α (pheromone)", explain: "Weight of the pheromone τ in an ant's choice τ^α · η^β.", type: "number", min: 0, max: 20, step: 0.5, def: 1, aco: "alpha" },
  beta: { label: "β (heuristic)", explain: "Weight of η = 1 / (1 + H): how strongly ants head for G.", type: "number", min: 0, max: 20, step: 0.5, def: 3, aco: "beta" },
  rho: { label: "ρ (evaporation)", explain: "Share of pheromone that evaporates after each iteration (0–1).", type: "number", min: 0, max: 1, step: 0.05, def: 0.1, aco: "rho" },
  acoSeed: { label: "Ant seed", explain: "Seed of the ants' random choices: the same seed gives the same run here and in the CLI.", type: "number", min: 0, step: 1, def: 1, aco: "seed", int: true },
};

/** The planners, in menu order. @type {Record<string, PlannerSpec>} */
export const PLANNERS = {
  bfs: {
    label: "BFS",
    name: "Breadth-first search",
    explain: "Expands cells in the order they were found. Fewest steps on a 4-grid: the paper's reference.",
    uses: ["neighborhood"],
  },
  dijkstra: {
    label: "Dijkstra",
    name: "Dijkstra's algorithm",
    explain: "A* with H = 0: expands by cost from S. The reference for 8-connected grids.",
    uses: ["neighborhood", "tie"],
  },
  astar: {
    label: "A*",
    name: "A* (F = G + H)",
    explain: "Expands the OPEN cell with the lowest F = G + H. Optimal with an admissible H.",
    uses: ["neighborhood", "heuristic", "tie"],
  },
  "cp-astar": {
    label: "CP-A*",
    name: "A* with the cross-product tie-breaker",
    explain: "Adds 0.001·|cross(P−E, S−E)| to H to prefer cells near the line S→E. Only a tie-breaker while the term stays below 2 (corner to corner: 4-grids up to 45×45); on larger maps it can return a longer path.",
    uses: ["neighborhood", "heuristic", "tie"],
  },
  improved: {
    label: "Improved A*",
    name: "The paper's improved A*",
    explain: "F = G + H − ω·cos θ, and neighbours with cos θ < c_min are filtered (§IV-B).",
    uses: ["neighborhood", "heuristic", "tie", "cosine", "omega", "minCos", "filter"],
  },
  aco: {
    label: "ACO",
    name: "Ant colony optimisation",
    explain: "Ants walk at random, biased by pheromone and by distance to E; the best path of all ants wins. No optimality guarantee.",
    uses: ["neighborhood", "ants", "iterations", "alpha", "beta", "rho", "acoSeed"],
    // ACO counts work in ant moves and has no OPEN list.
    counters: { expanded: "ant moves", openSize: null },
  },
};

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
  if (opts.algorithm === "aco") return "none (random, seeded)";
  const p = plannerSpec(opts.algorithm);
  if (!p || !p.uses.includes("tie")) return "FIFO queue";
  const v = (OPTIONS.tie.values || []).find((v) => v[0] === opts.tie);
  return v ? v[1] : opts.tie;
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
    if (!Number.isFinite(opts.omega) || opts.omega < 0) return `ω must be a number ≥ 0 (got ${opts.omega})`;
    if (!Number.isFinite(opts.minCos) || opts.minCos < -1 || opts.minCos > 1)
      return `c_min must be a number between −1 and 1 (got ${opts.minCos})`;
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
    if (!ok) return `${spec.label} must be ${spec.int ? "a whole number" : "a number"}${spec.min !== undefined ? " from " + spec.min : ""}${spec.max !== undefined ? " to " + spec.max : ""} (got ${v})`;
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
