// Progressive disclosure: the workbench opens with the lessons, the two panes, playback and
// the comparison; the planners' parameters, the map editing, the Exact (MILP) pane and the
// Experiment are one click away (a toggle button each, aria-expanded, keyboard as any button).
// What is open is kept with the other settings (local storage).
import { byId, el } from "../core/dom.js";

/** The sections that can be shown or hidden, in the order of their buttons. */
export const PANELS = [
  { id: "planners", label: "Planners", title: "The two planners and their parameters (tie-break, ω, c_min, filter, …)", targets: ["planner-0", "planner-1"] },
  { id: "map", label: "Map & walls", title: "Map size, obstacles, seed; drawing walls, moving S and E; .map files", targets: ["map-panel"] },
  { id: "exact", label: "Exact", title: "The paper's §III-B model solved exactly for this map", targets: ["exact"] },
  { id: "experiment", label: "Experiment", title: "The paper's §V experiment run in this page", targets: ["experiment"] },
  { id: "views", label: "Overlays & slides", title: "Where A and B differ, numbers on cells, the cos θ heat map; the view as a PNG, the animation as a video", targets: ["views"] },
];
/** @type {string[]} */
export const PANEL_IDS = PANELS.map((p) => p.id);
/** The sections in the left column (when none is open, the column is not drawn). */
const SIDE = ["planners", "map", "exact"];

export class Disclosure {
  /**
   * @param {HTMLElement} root where the buttons go
   * @param {() => void} changed called after a section was shown or hidden (save, lay out)
   */
  constructor(root, changed) {
    this.root = root;
    this.changed = changed;
    /** @type {Set<string>} */
    this.open = new Set();
    /** @type {Record<string, HTMLButtonElement>} */
    this.buttons = {};
    root.append(el("span", { class: "more-h", id: "more-h", text: "Show" }));
    for (const p of PANELS) {
      const b = /** @type {HTMLButtonElement} */ (el("button", {
        type: "button", class: "more", id: "show-" + p.id, title: p.title,
        "aria-expanded": "false", "aria-controls": p.targets.join(" "),
        onclick: () => this.toggle(p.id, true),
      }, p.label));
      this.buttons[p.id] = b;
      root.append(b);
    }
    root.setAttribute("role", "group");
    root.setAttribute("aria-labelledby", "more-h");
    this.apply();
  }

  /**
   * Shows or hides a section; `reveal` brings it into view (a click on its button).
   * @param {string} id
   * @param {boolean} [reveal]
   */
  toggle(id, reveal) {
    if (this.open.has(id)) this.open.delete(id);
    else this.open.add(id);
    this.apply();
    if (reveal && this.open.has(id)) {
      const p = PANELS.find((x) => x.id === id);
      const first = p ? document.getElementById(p.targets[0]) : null;
      if (first) first.scrollIntoView({ block: "nearest" });
    }
    this.changed();
  }

  /**
   * The open sections (what was saved); unknown names are ignored.
   * @param {string[]} ids
   */
  set(ids) {
    this.open = new Set(ids.filter((i) => PANEL_IDS.includes(i)));
    this.apply();
  }

  /** The open sections, in button order. */
  get() { return PANEL_IDS.filter((i) => this.open.has(i)); }

  apply() {
    for (const p of PANELS) {
      const on = this.open.has(p.id);
      this.buttons[p.id].setAttribute("aria-expanded", on ? "true" : "false");
      for (const t of p.targets) byId(t).classList.toggle("collapsed", !on);
      // What else depends on a section being shown (a finger edits the map only with "map") reads this class.
      document.body.classList.toggle("show-" + p.id, on);
    }
    document.body.classList.toggle("no-side", !SIDE.some((i) => this.open.has(i)));
  }
}
