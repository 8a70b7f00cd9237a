// The planner controls of one pane, built from the registry in planners.js: a labelled
// control and a one-line explanation for each option; only the options the chosen planner
// reads are shown. An invalid value is reported and not applied.
(function () {
  "use strict";
  const CA = window.CA;

  CA.PlannerControls = class PlannerControls {
    /**
     * @param {HTMLElement} root the panel
     * @param {number} index pane index
     * @param {(opts) => void} onChange called with valid options
     */
    constructor(root, index, onChange) {
      this.root = root;
      this.index = index;
      this.letter = "AB"[index];
      this.onChange = onChange;
      this.opts = null;
      this.inputs = {};
      this.rows = {};
      this.build();
    }

    build() {
      const id = (k) => `p${this.index}-${k}`;
      const heading = CA.el("h2", { id: `planner-${this.index}-h` }, [
        CA.el("span", { class: "pane-letter", text: this.letter }),
        this.index === 0 ? " Left pane" : " Right pane",
      ]);
      this.algo = CA.el("select", { id: id("algorithm"), "aria-describedby": id("algorithm-help") },
        Object.entries(CA.PLANNERS).map(([k, p]) => CA.el("option", { value: k, text: p.label })));
      this.algoHelp = CA.el("p", { class: "help", id: id("algorithm-help") });
      const fields = [
        CA.el("label", { class: "field wide" }, [CA.el("span", { text: "Planner" }), this.algo]),
        this.algoHelp,
      ];
      for (const [k, spec] of Object.entries(CA.OPTIONS)) {
        let input;
        if (spec.type === "select") {
          input = CA.el("select", { id: id(k) }, spec.values.map(([v, t]) => CA.el("option", { value: String(v), text: t })));
        } else if (spec.type === "checkbox") {
          input = CA.el("input", { type: "checkbox", id: id(k) });
        } else {
          input = CA.el("input", { type: "number", id: id(k), min: spec.min, max: spec.max, step: spec.step, inputmode: "decimal" });
        }
        input.setAttribute("aria-describedby", id(k) + "-help");
        this.inputs[k] = input;
        const label = spec.type === "checkbox"
          ? CA.el("label", { class: "field check" }, [input, CA.el("span", { text: spec.label })])
          : CA.el("label", { class: "field" }, [CA.el("span", { text: spec.label }), input]);
        const row = CA.el("div", { class: "opt opt-" + k }, [label, CA.el("p", { class: "help", id: id(k) + "-help", text: spec.explain })]);
        this.rows[k] = row;
        fields.push(row);
        input.addEventListener("change", () => this.changed(k));
      }
      this.algo.addEventListener("change", () => this.changed("algorithm"));
      this.root.replaceChildren(heading, CA.el("div", { class: "fields" }, fields));
    }

    /** Shows `opts` in the controls. */
    set(opts) {
      this.opts = { ...opts };
      this.algo.value = opts.algorithm;
      for (const [k, spec] of Object.entries(CA.OPTIONS)) {
        const input = this.inputs[k];
        if (spec.type === "checkbox") input.checked = !!opts[k];
        else input.value = String(opts[k]);
        input.removeAttribute("aria-invalid");
      }
      this.showRelevant();
    }

    showRelevant() {
      const p = CA.PLANNERS[this.opts.algorithm];
      this.algoHelp.textContent = p.name + ". " + p.explain;
      for (const k of Object.keys(CA.OPTIONS)) this.rows[k].hidden = !p.uses.includes(k);
      // ω means nothing without the cosine term.
      this.inputs.omega.disabled = !this.opts.cosine;
      this.root.classList.toggle("aco", this.opts.algorithm === "aco");
    }

    /** Reads the controls; an invalid field is reported and the previous options stay. */
    changed(key) {
      const next = { ...this.opts };
      if (key === "algorithm") next.algorithm = this.algo.value;
      else {
        const spec = CA.OPTIONS[key], input = this.inputs[key];
        if (spec.type === "checkbox") next[key] = input.checked;
        else if (spec.type === "number") next[key] = input.value.trim() === "" ? NaN : Number(input.value);
        else if (key === "neighborhood") next[key] = Number(input.value);
        else next[key] = input.value;
      }
      const problem = CA.checkOptions(next);
      const msgKey = `opt-${this.index}`;
      if (problem) {
        if (this.inputs[key]) this.inputs[key].setAttribute("aria-invalid", "true");
        CA.message(`Pane ${this.letter}: ${problem}. The previous value is kept.`, "error", msgKey);
        return;
      }
      if (this.inputs[key]) this.inputs[key].removeAttribute("aria-invalid");
      CA.clearMessage(msgKey);
      this.opts = next;
      this.showRelevant();
      this.onChange({ ...next });
    }
  };
})();
