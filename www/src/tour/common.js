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
 * A legend of the given colour roles; `shade` names the light shading outside a cone when the
 * figure draws one (pale pink, like the filtered cells: the legend tells the two apart).
 * @param {[ColorRole, string][]} items
 * @param {{ shade?: string }} [opts]
 */
export function legend(items, opts = {}) {
  const entries = items.map(([key, label]) => legendItem(colors()[key], label));
  if (opts.shade) entries.push(el("span", { class: "legend-item" }, [el("span", { class: "swatch swatch-cone", "aria-hidden": "true" }), opts.shade]));
  return el("p", { class: "fig-legend" }, entries);
}

/**
 * One entry of a figure's legend: a swatch of `color` and its label.
 * @param {string} color
 * @param {string} label
 */
export function legendItem(color, label) {
  const sw = el("span", { class: "swatch", "aria-hidden": "true" });
  sw.style.setProperty("--c", color);
  return el("span", { class: "legend-item" }, [sw, label]);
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
 * @typedef {{ start: import("./maps.js").XY, goal: import("./maps.js").XY, panes?: Partial<PaneOptions>[], grid?: wasm_bindgen.Grid | null }} LinkState
 * what a figure shows now: its endpoints, its planners (kept from the last call when left out),
 * and its grid when the reader changed walls (the link then carries the cells themselves
 * instead of the random map's recipe)
 */

/**
 * A link to the workbench on a figure's map, with up to two planners, that follows what the
 * reader changes: call `update` with the figure's state whenever it moves (S, E, a weight, a
 * wall), so the workbench opens on what the figure shows, not on how it first appeared.
 * @param {MapSpec} spec
 * @param {Partial<PaneOptions>[]} panes
 * @param {{ text?: string, show?: string[] }} [opts] `show`: the workbench sections to open (`show=`)
 * @returns {HTMLAnchorElement & { update: (now: LinkState) => void }}
 */
export function workbenchLink(spec, panes, opts = {}) {
  const a = /** @type {HTMLAnchorElement & { update: (now: LinkState) => void }} */ (
    el("a", { class: "workbench-link", text: opts.text || "Open this map in the workbench →" })
  );
  let planners = panes;
  a.update = (now) => {
    if (now.panes) planners = now.panes;
    a.href = "index.html" + linkHash(spec, { ...now, panes: planners }, opts.show);
  };
  a.update({ start: spec.start, goal: spec.goal });
  return a;
}

/**
 * The workbench hash of a figure's state.
 * @param {MapSpec} spec
 * @param {LinkState} now
 * @param {string[]} [show]
 */
export function linkHash(spec, now, show) {
  const model = now.grid
    ? { source: null, grid: now.grid, start: now.start, goal: now.goal }
    : {
        source: { kind: "random", width: spec.width, height: spec.height, rate: spec.rate, seed: spec.seed, keep: { start: spec.start, goal: spec.goal } },
        start: now.start,
        goal: now.goal,
      };
  const full = (now.panes || []).map((p) => ({ ...defaultOptions(p.algorithm || "astar"), ...p }));
  const { hash } = encodeHash(/** @type {any} */ (model), full, full.length > 1);
  return show && show.length ? `${hash}&show=${show.join(",")}` : hash;
}
