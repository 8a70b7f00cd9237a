// Small pieces the tour's figures share: numbers quoted in the text (filled from the live
// figures, never typed in), a legend of the colours a figure uses, check-yourself questions,
// and the link that opens the workbench on a figure's map and planners.
import { el } from "../core/dom.js";
import { fmt } from "../core/format.js";
import { colors } from "../palette.js";
import { defaultOptions } from "../planners.js";
import { encodeHash } from "../workbench/persist.js";

/** @typedef {import("./maps.js").MapSpec} MapSpec */
/** @typedef {import("../planners.js").PaneOptions} PaneOptions */

/**
 * Writes a number (or text) into every `<span data-live="key">` of the page.
 * @param {string} key
 * @param {number | string | null} value
 * @param {number} [digits]
 */
export function live(key, value, digits) {
  const text = typeof value === "number" ? fmt(value, digits ?? 2) : value === null ? "—" : value;
  for (const node of document.querySelectorAll(`[data-live="${key}"]`)) node.textContent = text;
}

/** @typedef {import("../palette.js").ColorRole} ColorRole */

/**
 * A legend of the given colour roles.
 * @param {[ColorRole, string][]} items
 */
export function legend(items) {
  return el(
    "p",
    { class: "fig-legend" },
    items.map(([key, label]) => {
      const sw = el("span", { class: "swatch", "aria-hidden": "true" });
      sw.style.setProperty("--c", colors()[key]);
      return el("span", { class: "legend-item" }, [sw, label]);
    }),
  );
}

/**
 * A check-yourself question: its text and a state (open / answered) that the figure updates
 * by calling `check(answered)` whenever the reader changes something.
 * @param {HTMLElement} parent
 * @param {string} id
 * @param {string} text
 */
export function question(parent, id, text) {
  const mark = el("span", { class: "q-mark", text: "?" });
  const node = el("li", { class: "question", "data-question": id }, [mark, el("span", { text })]);
  let list = parent.querySelector(".questions");
  if (!list) {
    list = el("ol", { class: "questions", "aria-label": "Check yourself" });
    parent.append(el("h3", { class: "q-head", text: "Check yourself" }), list);
  }
  list.append(node);
  return {
    /** @param {boolean} ok */
    check(ok) {
      if (ok && !node.classList.contains("done")) {
        node.classList.add("done");
        mark.textContent = "✓";
        node.setAttribute("aria-label", "answered: " + text);
      }
    },
  };
}

/**
 * A command line as code whose lines break only between words: each word (an option, its
 * value) is kept whole, so that a command read off a projector or a phone is typed right.
 * The text copied is the command as is.
 * @param {string} text
 */
export function command(text) {
  const words = text.split(" ");
  return el("code", { class: "command" }, words.flatMap((w, i) => (i ? [" ", el("span", { text: w })] : [el("span", { text: w })])));
}

/**
 * A link to the workbench on a figure's map, with up to two planners.
 * @param {MapSpec} spec
 * @param {Partial<PaneOptions>[]} panes
 * @param {string} [text]
 */
export function workbenchLink(spec, panes, text) {
  const model = {
    source: { kind: "random", width: spec.width, height: spec.height, rate: spec.rate, seed: spec.seed, keep: { start: spec.start, goal: spec.goal } },
    start: spec.start,
    goal: spec.goal,
  };
  const full = panes.map((p) => ({ ...defaultOptions(p.algorithm || "astar"), ...p }));
  const { hash } = encodeHash(/** @type {any} */ (model), full, full.length > 1);
  return el("a", { class: "workbench-link", href: "index.html" + hash, text: text || "Open this map in the workbench →" });
}
