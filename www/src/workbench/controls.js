// The planner controls of one pane, built from the registry in planners.js: a labelled
// control and a one-line explanation for each option; only the options the chosen planner
// reads are shown. An invalid value is reported and not applied.
import { el } from "../core/dom.js";
import { UNREADABLE } from "../core/format.js";
import { clearMessage, message } from "../core/messages.js";
import { checkOptions, defaultOptions, options, planners, knownPlanner } from "../planners.js";
import { DEFERRED_NOTE, OMEGA_TIES, reason } from "./reasons.js";

/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("../planners.js").OptionKey} OptionKey */

export class PlannerControls {
  /**
   * @param {HTMLElement} root the panel
   * @param {number} index pane index
   * @param {(opts: PaneOptions) => void} onChange called with valid options
   */
  constructor(root, index, onChange) {
    this.root = root;
    this.index = index;
    this.letter = "AB"[index];
    this.onChange = onChange;
    /** @type {PaneOptions} */
    this.opts = defaultOptions("astar");
    /** @type {Record<string, HTMLInputElement | HTMLSelectElement>} */
    this.inputs = {};
    /** @type {Record<string, HTMLElement>} */
    this.rows = {};
    /** @param {string} k */
    const id = (k) => `p${this.index}-${k}`;
    this.algo = el("select", { id: id("algorithm"), "aria-describedby": id("algorithm-help") },
      Object.entries(planners()).map(([k, p]) => el("option", { value: k, text: p.label })));
    this.algoHelp = el("p", { class: "help", id: id("algorithm-help") });
    this.build();
  }

  build() {
    /** @param {string} k */
    const id = (k) => `p${this.index}-${k}`;
    const heading = el("h2", { id: `planner-${this.index}-h` }, [
      el("span", { class: "pane-letter", text: this.letter }),
      this.index === 0 ? " Left pane" : " Right pane",
    ]);
    const fields = [
      el("label", { class: "field wide" }, [el("span", { text: "Planner" }), this.algo]),
      this.algoHelp,
    ];
    for (const [k, spec] of Object.entries(options())) {
      let input;
      if (spec.type === "select") {
        input = el("select", { id: id(k) }, (spec.values || []).map(([v, t]) => el("option", { value: String(v), text: t })));
      } else if (spec.type === "checkbox") {
        input = el("input", { type: "checkbox", id: id(k) });
      } else {
        input = el("input", { type: "number", id: id(k), min: spec.min, max: spec.max, step: spec.step, inputmode: "decimal" });
      }
      input.setAttribute("aria-describedby", id(k) + "-help");
      this.inputs[k] = input;
      const label = spec.type === "checkbox"
        ? el("label", { class: "field check" }, [input, el("span", { text: spec.label })])
        : el("label", { class: "field" }, [el("span", { text: spec.label }), input]);
      // Next to a claim, its reason (ω on a 4-grid); where deferred is offered, what it costs.
      const extra = k === "omega" ? reason(OMEGA_TIES, id(k) + "-why") : k === "filter" ? el("p", { class: "help deferred-note", text: DEFERRED_NOTE }) : null;
      const row = el("div", { class: "opt opt-" + k }, [label, el("p", { class: "help", id: id(k) + "-help", text: spec.explain }), extra]);
      this.rows[k] = row;
      fields.push(row);
      input.addEventListener("change", () => this.changed(k));
    }
    this.algo.addEventListener("change", () => this.changed("algorithm"));
    this.root.replaceChildren(heading, el("div", { class: "fields" }, fields));
  }

  /**
   * Shows `opts` in the controls.
   * @param {PaneOptions} opts
   */
  set(opts) {
    this.opts = { ...opts };
    this.algo.value = opts.algorithm;
    for (const [k, spec] of Object.entries(options())) {
      const input = this.inputs[k];
      if (input instanceof HTMLInputElement && spec.type === "checkbox") input.checked = !!opts[/** @type {OptionKey} */ (k)];
      else input.value = String(opts[/** @type {OptionKey} */ (k)]);
      input.removeAttribute("aria-invalid");
    }
    this.showRelevant();
  }

  showRelevant() {
    const p = knownPlanner(this.opts.algorithm);
    this.algoHelp.textContent = p.name + ". " + p.explain;
    for (const k of /** @type {OptionKey[]} */ (Object.keys(options()))) this.rows[k].hidden = !p.uses.includes(k);
    // ω means nothing without the cosine term.
    this.inputs.omega.disabled = !this.opts.cosine;
    this.root.classList.toggle("aco", this.opts.algorithm === "aco");
  }

  /**
   * After a refusal, the field shows the value in force again (it stays marked invalid, and
   * the message stays, until a value is taken).
   * @param {string} key "algorithm" or an option
   */
  showKept(key) {
    if (key === "algorithm") {
      this.algo.value = this.opts.algorithm;
      return;
    }
    const input = this.inputs[key], v = this.opts[/** @type {OptionKey} */ (key)];
    if (!input) return;
    if (input instanceof HTMLInputElement && input.type === "checkbox") input.checked = !!v;
    else input.value = String(v);
  }

  /**
   * Reads the controls; an invalid field is reported and the previous options stay.
   * @param {string} key "algorithm" or an option
   */
  changed(key) {
    const next = { ...this.opts };
    /** @type {Record<string, unknown>} the same object, written by key */
    const fields = next;
    if (key === "algorithm") next.algorithm = this.algo.value;
    else {
      const spec = options()[/** @type {OptionKey} */ (key)], input = this.inputs[key];
      if (spec.type === "checkbox") fields[key] = /** @type {HTMLInputElement} */ (input).checked;
      else if (spec.type === "number") fields[key] = input.value.trim() === "" ? NaN : Number(input.value);
      else if (key === "neighborhood") fields[key] = Number(input.value);
      else fields[key] = input.value;
    }
    // A number field the browser cannot read (1e400 is beyond a double, "1e" is no number)
    // has the value "" and badInput: it is not empty, so not "got nothing".
    const unreadable = key !== "algorithm" && this.inputs[key] instanceof HTMLInputElement && /** @type {HTMLInputElement} */ (this.inputs[key]).validity.badInput;
    let problem = checkOptions(next);
    if (problem && unreadable) problem = problem.replace("(got nothing)", `(got ${UNREADABLE})`);
    const msgKey = `opt-${this.index}`;
    if (problem) {
      if (this.inputs[key]) this.inputs[key].setAttribute("aria-invalid", "true");
      message(`Pane ${this.letter}: ${problem}. The previous value is kept.`, "error", msgKey);
      this.showKept(key);
      return;
    }
    if (this.inputs[key]) this.inputs[key].removeAttribute("aria-invalid");
    clearMessage(msgKey);
    this.opts = next;
    this.showRelevant();
    this.onChange({ ...next });
  }
}
