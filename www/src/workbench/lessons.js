// Ready-made set-ups for a class: each puts a map and two planners on screen, at the first
// event, so the teacher presses Play and talks. They show what we measure, including where
// the paper's method does not help or fails.
import { el } from "../core/dom.js";

/** @typedef {import("../core/format.js").XY} XY */
/**
 * A lesson: a map (a random recipe, or .map text) with start and goal, and each pane's planner
 * and the options that differ from its defaults.
 * @typedef {object} Lesson
 * @property {string} id
 * @property {string} title
 * @property {string} explain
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

/** @type {Lesson[]} */
export const LESSONS = [
  {
    id: "open",
    title: "1 · Open field",
    explain: "No walls. FIFO A* fills the whole S–E rectangle (all F tie); the cosine term pulls improved A* along S→E.",
    random: { width: 48, height: 48, rate: 0, seed: 1 },
    panes: [{ algorithm: "astar" }, { algorithm: "improved" }],
  },
  {
    id: "gap",
    title: "2 · A wall with a gap: strict fails",
    explain: "The only way round is outside the 60° cone. BFS and A* find it; strict improved A* reports “no path”.",
    map: gapMap,
    start: { x: 5, y: 28 },
    goal: { x: 25, y: 28 },
    panes: [{ algorithm: "astar" }, { algorithm: "improved", filter: "strict" }],
  },
  {
    id: "deferred",
    title: "3 · Same wall, deferred filter",
    explain: "Filtered cells wait instead of vanishing: when OPEN runs dry they come back, and the path is found.",
    map: gapMap,
    start: { x: 5, y: 28 },
    goal: { x: 25, y: 28 },
    panes: [{ algorithm: "improved", filter: "strict" }, { algorithm: "improved", filter: "deferred" }],
  },
  {
    id: "tie",
    title: "4 · Tie-breaking decides",
    explain: "Same open field, both with “high G first”. Plain A* now walks almost straight to E and expands far fewer cells than improved A*.",
    random: { width: 48, height: 48, rate: 0, seed: 1 },
    panes: [{ algorithm: "astar", tie: "high-g" }, { algorithm: "improved", tie: "high-g" }],
  },
  {
    id: "corners",
    title: "5 · Corner to corner: the filter never fires",
    explain: "The paper's set-up, S and E at opposite corners of 80×80: every cell is inside the 60° cone, so nothing is filtered.",
    random: { width: 80, height: 80, rate: 0.2, seed: 1 },
    start: { x: 0, y: 0 },
    goal: { x: 79, y: 79 },
    panes: [{ algorithm: "astar" }, { algorithm: "improved" }],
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

/**
 * Fills the lessons panel; `apply(lesson)` is called when one is chosen.
 * @param {HTMLElement} root
 * @param {(lesson: Lesson) => void} apply
 */
export function buildLessons(root, apply) {
  const list = el("ol", { class: "lessons" });
  for (const l of LESSONS) {
    const id = "lesson-" + l.id;
    list.append(el("li", {}, [
      el("button", { type: "button", id, class: "lesson", "aria-describedby": id + "-help", onclick: () => apply(l) }, l.title),
      el("p", { class: "help", id: id + "-help", text: l.explain }),
    ]));
  }
  root.append(list);
}
