// The lesson bar above the playback: the lessons as buttons, and one sentence that says what
// to do (at event 0) or what to notice (at a lesson's stops). Playing pauses by itself at each
// stop — the first filtered cell, OPEN running empty, the path found — and Play continues.
// The stops are event indices found by scanning each pane's search once when the lesson is put
// on screen; they hold while the panes are as the lesson put them (any change turns them off,
// and the sentence says so).
import { byId, el, touchFirst } from "../core/dom.js";
import { wasm } from "../core/wasm.js";
import { LESSONS } from "./lessons.js";

/** The bar's sentence when neither a lesson nor a link says what is on screen. */
const PICK_A_LESSON = "Pick a lesson: each puts a map and two planners on screen at event 0.";

/** @typedef {import("./lessons.js").Lesson} Lesson */
/** @typedef {import("./lessons.js").PaneScan} PaneScan */
/** @typedef {import("../view/pane.js").Pane} Pane */
/** @typedef {{ t: number, id: string, say: Lesson["stops"][number]["say"] }} Stop */

/**
 * A sentence in a touch screen's words: fingers tap buttons, and have no Space or → key.
 * @param {string} text
 */
export function forTouch(text) {
  return text
    .replace(/([Pp])ress Play \(Space\)/g, (_, p) => (p === "P" ? "Tap Play" : "tap Play"))
    .replace(/, or step with →/g, ", or tap Step")
    .replace(/([Pp])ress Play/g, (_, p) => (p === "P" ? "Tap Play" : "tap Play"))
    .replace(/\bclick it to start over/g, "tap it to start over");
}

/**
 * Every event of a pane's search, stepped once from the start (then reset): what the stops
 * need to know.
 * @param {Pane} pane
 * @returns {PaneScan}
 */
export function scanPane(pane) {
  /** @type {PaneScan} */
  const scan = { firstFilter: null, firstRelease: null, expansions: [], end: pane.total, found: !!pane.finalFound, length: pane.finalLength };
  const s = pane.search;
  if (!s) return scan;
  s.reset();
  const { EventKind } = wasm;
  for (let k = 1; k <= pane.total; k++) {
    // One event per call, its kind returned as a number (no object per event).
    const kind = s.stepOne();
    if (kind === EventKind.None) break;
    if (kind === EventKind.Expand) scan.expansions.push(k);
    else if (kind === EventKind.Filter && scan.firstFilter === null) scan.firstFilter = k;
    else if (kind === EventKind.Release && scan.firstRelease === null) scan.firstRelease = k;
  }
  s.reset();
  pane.last = null;
  pane.current = null;
  return scan;
}

export class Guide {
  /**
   * @param {HTMLElement} root the lesson bar
   * @param {(l: Lesson) => void} apply puts a lesson on screen
   */
  constructor(root, apply) {
    this.root = root;
    /** @type {Lesson | null} */
    this.lesson = null;
    /** @type {Stop[]} sorted by t */
    this.stops = [];
    /** @type {PaneScan[]} */
    this.scans = [];
    /** Whether the panes are still as the lesson put them. */
    this.intact = false;
    /** The stop playing paused at (its t), until the time moves. @type {number | null} */
    this.pausedAt = null;
    this.shown = "";
    /** What other() put on screen, and what to do there at event 0. */
    this.otherText = "";
    this.otherTodo = "";
    /** The sentence: under the playback, right above the maps. */
    this.say = byId("lesson-say");
    this.buttons = LESSONS.map((l, i) => el("button", {
      type: "button", id: "lesson-" + l.id, class: "lesson", title: `${l.title}: ${l.explain}`, "aria-pressed": "false",
      "aria-label": l.title, onclick: () => apply(l),
    }, [el("span", { class: "lesson-n", text: String(i + 1) }), " " + l.short]));
    // The row also takes the "Show" buttons (disclosure.js) when the page has them there.
    const more = root.querySelector(".more-bar");
    root.prepend(
      el("div", { class: "lesson-row" }, [
        el("h2", { class: "lesson-h", id: "lessons-h", text: "Lessons" }),
        el("div", { class: "lesson-list", role: "group", "aria-labelledby": "lessons-h" }, this.buttons),
        more,
      ]),
    );

    this.render(PICK_A_LESSON);
  }

  /**
   * A lesson was put on screen (its panes built, at event 0): scan the searches for its stops.
   * @param {Lesson} l
   * @param {Pane[]} panes
   */
  start(l, panes) {
    this.lesson = l;
    this.intact = true;
    this.pausedAt = null;
    this.scans = panes.map(scanPane);
    this.stops = l.stops
      .map((s) => ({ t: s.at(this.scans), id: s.id, say: s.say }))
      .filter((s) => s.t !== null && s.t > 0)
      .map((s) => /** @type {Stop} */ (s))
      .sort((a, b) => a.t - b.t)
      // Two moments at the same event are one stop, said in one go.
      .reduce((/** @type {Stop[]} */ out, s) => {
        const prev = out[out.length - 1];
        if (prev && prev.t === s.t) {
          const first = prev.say, second = s.say;
          out[out.length - 1] = { t: s.t, id: prev.id, say: (c) => first(c) + " " + second(c) };
        } else out.push(s);
        return out;
      }, []);
    this.buttons.forEach((b, i) => b.setAttribute("aria-pressed", LESSONS[i] === l ? "true" : "false"));
    this.root.dataset.lesson = l.id;
    this.say.style.minHeight = "";
  }

  /**
   * Something else than a lesson was put on screen (an Experiment map): no lesson, and the
   * sentence says what it is, and (at event 0 only) what to do: once the user played or
   * stepped, that is replaced by where the search stands.
   * @param {string} text
   * @param {string} [todo] what to do at event 0 ("Press Play (Space) to watch …")
   */
  other(text, todo = "") {
    this.leave();
    this.lesson = null;
    this.otherText = text;
    this.otherTodo = todo;
    this.say.style.minHeight = "";
    this.render(todo ? `${text} ${todo}` : text);
  }

  /**
   * The panes changed (options, map): the lesson's stops no longer apply, and a link's (or an
   * Experiment map's) sentence no longer says what is on screen.
   */
  leave() {
    if (!this.lesson && this.otherText) {
      this.otherText = "";
      this.otherTodo = "";
      this.render(PICK_A_LESSON);
      return;
    }
    if (!this.lesson || !this.intact) return;
    this.intact = false;
    this.stops = [];
    this.pausedAt = null;
    this.buttons.forEach((b) => b.setAttribute("aria-pressed", "false"));
    this.root.dataset.lesson = "";
  }

  /**
   * While playing from event `from` to `to`: the first stop in (from, to], where playing must
   * pause; null when there is none.
   * @param {number} from
   * @param {number} to
   * @returns {number | null}
   */
  stopBetween(from, to) {
    if (!this.intact) return null;
    const s = this.stops.find((x) => x.t > from && x.t <= to);
    if (!s) return null;
    this.pausedAt = s.t;
    return s.t;
  }

  /**
   * The sentence for event t: what to do before the first stop, then what the last stop
   * reached is about.
   * @param {number} t
   * @param {Pane[]} panes
   * @param {boolean} atEnd
   */
  update(t, panes, atEnd) {
    if (this.pausedAt !== null && this.pausedAt !== t) this.pausedAt = null;
    const l = this.lesson;
    if (!l) {
      if (this.otherText) this.render(`${this.otherText} ${this.otherNow(t, panes.length, atEnd)}`);
      return;
    }
    if (!this.intact) {
      // Short, and in no more room than the sentence it replaces had: the maps under it stay
      // where they are while the user edits them (a line more moved the map under the finger).
      if (!this.say.style.minHeight) this.say.style.minHeight = `${this.say.getBoundingClientRect().height}px`;
      this.render(`Changed: lesson ${LESSONS.indexOf(l) + 1} no longer pauses by itself; click it to start over.`, "changed");
      return;
    }
    let k = -1;
    for (let i = 0; i < this.stops.length; i++) if (this.stops[i].t <= t) k = i;
    if (k < 0) {
      this.render(t === 0 ? l.intro : `${l.intro}`, "intro");
      return;
    }
    const s = this.stops[k];
    const counters = panes.map((p) => (p.search ? p.search.counters() : /** @type {wasm_bindgen.SearchCounters} */ ({})));
    const text = s.say({ scans: this.scans, counters });
    // A stop that already says what Play does next ("Press Play to let A finish") is not told it twice.
    const more = (k < this.stops.length - 1 || !atEnd) && !/Press Play/.test(text) ? " Press Play to go on." : "";
    this.render(text + (this.pausedAt === s.t ? more : ""), s.t !== t ? "after" : atEnd ? "end" : "stop", s.id);
  }

  /**
   * What other()'s sentence ends with at event t: what to do at 0, then where the search stands.
   * @param {number} t
   * @param {number} panes
   * @param {boolean} atEnd
   */
  otherNow(t, panes, atEnd) {
    if (t === 0) return this.otherTodo;
    const both = panes > 1 ? "Both searches have" : "The search has";
    return atEnd ? `${both} finished: the note under each map says how. Home goes back to event 0, or pick a lesson.` : "Press Play (Space) to go on, or pick a lesson.";
  }

  /**
   * @param {string} text
   * @param {string} [kind] "intro", "stop" (exactly at a stop), "end" (at the last event), "after",
   *   "changed" (the lesson was changed)
   * @param {string} [stop] the stop's id
   */
  render(text, kind = "", stop = "") {
    const key = kind + "|" + stop + "|" + text;
    if (key === this.shown) return;
    this.shown = key;
    this.say.textContent = touchFirst() ? forTouch(text) : text;
    this.say.dataset.kind = kind;
    this.say.dataset.stop = stop;
  }
}
