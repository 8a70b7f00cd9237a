// Ready-made set-ups for a class: each puts a map and two planners on screen, at the first
// event, so the teacher presses Play and talks. They show what we measure, including where
// the paper's method does not help or fails.
/** @typedef {import("../core/format.js").XY} XY */
/**
 * What the guide knows of one pane's whole search (workbench/guide.js scans it once): the
 * event index (1-based: the state after that many events) of the first filtered cell, the
 * first release from the deferred queue, the k-th expansion, and the end.
 * @typedef {object} PaneScan
 * @property {number | null} firstFilter
 * @property {number | null} firstRelease
 * @property {number[]} expansions event index of each expansion, in order
 * @property {number} end the last event (found or OPEN empty)
 * @property {boolean} found
 * @property {number | null} length
 */
/**
 * What a stop's sentence may use: the panes' scans and their counters at the stop.
 * @typedef {{ scans: PaneScan[], counters: wasm_bindgen.SearchCounters[] }} StopContext
 */
/**
 * A moment a lesson is about: playing pauses there by itself and the sentence says what to
 * notice; Play continues. `at` gives the event index (null: this lesson's search never has it).
 * @typedef {object} LessonStop
 * @property {string} id
 * @property {(scans: PaneScan[]) => number | null} at
 * @property {(c: StopContext) => string} say
 */
/**
 * A lesson: a map (a random recipe, or .map text) with start and goal, and each pane's planner
 * and the options that differ from its defaults; the sentence that says what to do at event 0
 * and the stops.
 * @typedef {object} Lesson
 * @property {string} id
 * @property {string} title
 * @property {string} short the button's label
 * @property {string} explain
 * @property {string} intro what to do first (one sentence)
 * @property {LessonStop[]} stops
 * @property {{ width: number, height: number, rate: number, seed: number }} [random]
 * @property {() => string} [map]
 * @property {XY} [start]
 * @property {XY} [goal]
 * @property {({ algorithm: string } & Record<string, string | number | boolean>)[]} panes
 */

/** A 31×31 map with a wall at x = 15 whose only gap is at the top, far outside the cone. */
function gapMap() {
  const rows = [];
  for (let y = 0; y < 31; y++) {
    let r = "";
    for (let x = 0; x < 31; x++) r += x === 15 && y > 0 ? "@" : ".";
    rows.push(r);
  }
  return `type octile\nheight 31\nwidth 31\nmap\n${rows.join("\n")}\n`;
}

/** @param {number | null | undefined} v */
const n0 = (v) => (v === null || v === undefined ? "—" : v.toLocaleString("en"));
/** @param {number | null} v */
const len = (v) => (v === null ? "none" : Number.isInteger(v) ? String(v) : v.toFixed(2));
/** The k-th expansion of pane i (1-based k), if it has that many. @param {number} i @param {number} k */
const nthExpansion = (i, k) => (/** @type {PaneScan[]} */ s) => s[i].expansions[k - 1] ?? null;
/** The end of pane i when it found a path (or did not). @param {number} i @param {boolean} found */
const endOf = (i, found) => (/** @type {PaneScan[]} */ s) => (s[i].found === found ? s[i].end : null);

/** @type {Lesson[]} */
export const LESSONS = [
  {
    id: "open",
    short: "Open field",
    title: "1 · Open field",
    explain: "No walls. FIFO A* fills the whole S–E rectangle (all F tie); the cosine term first pulls improved A* along S→E, then it fills most of the rectangle too.",
    random: { width: 48, height: 48, rate: 0, seed: 1 },
    panes: [{ algorithm: "astar" }, { algorithm: "improved" }],
    intro: "Press Play (Space), or step with →: both planners start from S; watch which cells each one takes out of OPEN.",
    stops: [
      { id: "spread", at: nthExpansion(1, 60),
        say: ({ counters: c }) => `After ${n0(c[1].expanded)} expansions B (improved A*) has run along the line S→E while A grows from S into the S–E rectangle: in A's OPEN list the cells towards E all have the same F, so FIFO takes the oldest; in B's, H₁ = H − ω·cos θ tells them apart.` },
      { id: "b-found", at: endOf(1, true),
        say: ({ counters: c, scans: s }) => `B reached E after ${n0(c[1].expanded)} expansions (path length ${len(s[1].length)}); A has expanded ${n0(c[0].expanded)} so far` +
          // Said from the numbers on screen: on this field B ends up filling most of the rectangle too.
          (c[1].expanded >= 0.75 * c[0].expanded
            ? `: B too has filled most of the S–E rectangle. Its run along the line S→E was only the start — every cell of the rectangle ties on G + H, and the cosine term only orders them. Press Play to let A finish.`
            : ` and is still filling the rectangle. Press Play to let A finish.`) },
      { id: "a-found", at: endOf(0, true),
        say: ({ counters: c, scans: s }) => `A found E too, with the same length ${len(s[0].length)}: A expanded ${n0(c[0].expanded)} cells, B ${n0(c[1].expanded)}. On an open field the cosine term is a tie-breaker — lesson 4 gives A a better one.` },
    ],
  },
  {
    id: "gap",
    short: "Strict fails",
    title: "2 · A wall with a gap: strict fails",
    explain: "The only way round is outside the 60° cone. BFS and A* find it; strict improved A* reports “no path”.",
    map: gapMap,
    start: { x: 5, y: 28 },
    goal: { x: 25, y: 28 },
    panes: [{ algorithm: "astar" }, { algorithm: "improved", filter: "strict" }],
    intro: "Press Play (Space): the wall's only gap is at the top, outside B's dashed 60° cone.",
    stops: [
      { id: "first-filter", at: (s) => s[1].firstFilter,
        say: () => "The first filtered cell (ringed): seen from E it lies outside the cone (cos θ < c_min = 0.5), so strict improved A* drops it for good; the “filtered” counter counts such cells." },
      { id: "b-empty", at: endOf(1, false),
        say: ({ counters: c }) => `B's OPEN ran empty: strict improved A* stops with no path after ${n0(c[1].expanded)} expansions, though one exists — every way round the wall passes cells it filtered (${n0(c[1].filtered)}). A is still searching.` },
      { id: "a-found", at: endOf(0, true),
        say: ({ scans: s }) => `A found the way through the gap (length ${len(s[0].length)}). The strict filter makes the search incomplete; lesson 3 keeps the filtered cells instead.` },
    ],
  },
  {
    id: "deferred",
    short: "Deferred",
    title: "3 · Same wall, deferred filter",
    explain: "Filtered cells wait instead of vanishing: when OPEN runs dry they come back, and the path is found.",
    map: gapMap,
    start: { x: 5, y: 28 },
    goal: { x: 25, y: 28 },
    panes: [{ algorithm: "improved", filter: "strict" }, { algorithm: "improved", filter: "deferred" }],
    intro: "Press Play (Space): the same wall; A drops filtered cells (strict), B keeps them in a deferred queue.",
    stops: [
      { id: "first-filter", at: (s) => s[1].firstFilter,
        say: () => "B filtered its first cell (ringed). Strict A drops such a cell; deferred B puts it in a queue, counted under B's OPEN list." },
      { id: "release", at: (s) => s[1].firstRelease,
        say: ({ counters: c }) => `OPEN ran empty in both panes (the two searches are the same until now). Strict A stops with no path; deferred B takes its best waiting cell back into OPEN (${n0(c[1].released)} so far) and goes on — this is what makes deferred complete.` },
      { id: "b-found", at: endOf(1, true),
        say: ({ counters: c, scans: s }) => `B found the path (length ${len(s[1].length)}), after ${n0(c[1].released)} release${c[1].released === 1 ? "" : "s"}. Deferred is complete, but not always optimal: 0.32 % mean deviation at 35 % obstacles with random pairs (docs/experiment.md).` },
    ],
  },
  {
    id: "tie",
    short: "Tie-breaking",
    title: "4 · Tie-breaking decides",
    explain: "Same open field, both with “high G first”. Plain A* now walks almost straight to E and expands far fewer cells than improved A*.",
    random: { width: 48, height: 48, rate: 0, seed: 1 },
    panes: [{ algorithm: "astar", tie: "high-g" }, { algorithm: "improved", tie: "high-g" }],
    intro: "Press Play (Space): lesson 1's field, but both planners take the highest G first among equal F (the tie column of the OPEN lists).",
    stops: [
      { id: "a-found", at: endOf(0, true),
        say: ({ counters: c }) => `A reached E after only ${n0(c[0].expanded)} expansions: with high G first plain A* walks straight to E. B has expanded ${n0(c[1].expanded)} so far.` },
      { id: "b-found", at: endOf(1, true),
        say: ({ counters: c }) => `B found E after ${n0(c[1].expanded)} expansions, ${c[0].expanded ? (c[1].expanded / c[0].expanded).toFixed(1) : "—"} × A's ${n0(c[0].expanded)}: the paper's gain depends on a tie-break it does not state.` },
    ],
  },
  {
    id: "corners",
    short: "Corners",
    title: "5 · Corner to corner: the filter never fires",
    explain: "The paper's set-up, S and E at opposite corners of 80×80: every cell is inside the 60° cone, so nothing is filtered.",
    random: { width: 80, height: 80, rate: 0.2, seed: 1 },
    start: { x: 0, y: 0 },
    goal: { x: 79, y: 79 },
    panes: [{ algorithm: "astar" }, { algorithm: "improved" }],
    intro: "Press Play (Space) and keep an eye on B's “filtered” counter; the speed slider goes up to 20,000 events a second.",
    stops: [
      { id: "none-filtered", at: nthExpansion(1, 500),
        say: ({ counters: c }) => `${n0(c[1].expanded)} cells expanded and B's “filtered” is ${n0(c[1].filtered)}: seen from E in the corner, every cell is within 45° of E→S, inside the 60° cone.` },
      { id: "first-found", at: (s) => (s[0].found && s[1].found ? Math.min(s[0].end, s[1].end) : null),
        say: ({ counters: c }) => `The first path is found: filtered ${n0(c[1].filtered)}. With S and E at opposite corners improved A* is A* whose H₁ only reorders ties (A ${n0(c[0].expanded)}, B ${n0(c[1].expanded)} expanded).` },
      { id: "both", at: (s) => (s[0].found && s[1].found && s[0].end !== s[1].end ? Math.max(s[0].end, s[1].end) : null),
        say: ({ counters: c, scans: s }) => `Both found E, lengths ${len(s[0].length)} and ${len(s[1].length)}; A expanded ${n0(c[0].expanded)}, B ${n0(c[1].expanded)}. The filter never fired.` },
    ],
  },
];

/**
 * The lesson a link names: by its number (1–5) or its id ("gap"); undefined when there is no
 * such lesson. Only the page's own lessons match (no inherited names).
 * @param {string} name
 * @returns {Lesson | undefined}
 */
export function lessonByName(name) {
  const n = /^\d{1,3}$/.test(name) ? Number(name) : NaN;
  if (Number.isInteger(n)) return n >= 1 && n <= LESSONS.length ? LESSONS[n - 1] : undefined;
  return LESSONS.find((l) => l.id === name);
}

/** The lessons, said for a message. */
export const lessonNames = () => LESSONS.map((l, i) => `${i + 1} or ${l.id}`).join(", ");
