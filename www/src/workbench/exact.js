// The "Exact (MILP)" pane: the paper's §III-B model solved by microlp in wasm, in a worker so
// the page keeps painting through a solve of seconds. The worker (core/worker.js) is started
// from a Blob of wasm-bindgen's glue source and this file's solveRequest, and is handed the
// wasm bytes: no URL to fetch, so it works on file:// too.
// If a worker cannot start, the solve runs on the page's thread after the "solving" state has
// been painted, and the pane says that the page pauses.
import { catalog } from "../catalog.js";
import { el } from "../core/dom.js";
import { errText, fmt, int } from "../core/format.js";
import { wasm } from "../core/wasm.js";
import { WorkerSlot } from "../core/worker.js";
import { LP_INTEGRAL, reason } from "./reasons.js";

/** @typedef {import("./app.js").App} App */
/** @typedef {{ type: "solve", id: number, map: string, start: [number, number], goal: [number, number], neighborhood: number }} SolveRequest */
/**
 * What a solve reports: the model's size first, then the result (or an error). The worker also
 * says "ready" after it started, or "fatal" when it could not.
 * @typedef {{ type: "ready" } | { type: "fatal", message: string }
 *   | { type: "model", id: number, info: wasm_bindgen.MilpInfo }
 *   | { type: "done", id: number, found: boolean, length: number | null, path: number[], info: wasm_bindgen.MilpInfo, ms: number }
 *   | { type: "error", id: number, message: string }} SolveMessage
 */

/**
 * Solves one request with the wasm API `api` and reports through `post`. It runs in the worker
 * (whose source is this function's text, with the glue's global `wasm_bindgen` as `api`) and,
 * as the fallback, on the page's thread: so it names nothing outside itself.
 * @param {typeof wasm_bindgen} api
 * @param {SolveRequest} m
 * @param {(msg: SolveMessage) => void} post
 */
function solveRequest(api, m, post) {
  /** @type {wasm_bindgen.Grid | null} */
  let grid = null;
  /** @type {wasm_bindgen.Search | null} */
  let s = null;
  try {
    grid = api.Grid.fromMap(m.map);
    s = new api.Search(grid, m.start[0], m.start[1], m.goal[0], m.goal[1], { algorithm: "milp", neighborhood: m.neighborhood === 8 ? 8 : 4 });
    const info = () => {
      const i = s && s.milp();
      if (!i) throw new Error("the search is not a MILP");
      return i;
    };
    post({ type: "model", id: m.id, info: info() });
    const t0 = performance.now();
    const r = s.run();
    const ms = performance.now() - t0;
    post({ type: "done", id: m.id, found: r.found, length: r.length, path: Array.from(s.path()), info: info(), ms });
  } catch (err) {
    post({ type: "error", id: m.id, message: String((err && /** @type {Error} */ (err).message) || err) });
  } finally {
    if (s) s.free();
    if (grid) grid.free();
  }
}

/** The side of the largest square map the MILP planner takes (80 for 6,400 cells). */
const milpSide = () => Math.floor(Math.sqrt(catalog().limits.milpMaxCells));

export class ExactPanel {
  /**
   * @param {HTMLElement} root the panel element
   * @param {App} app for the map, the panes and the optimum
   */
  constructor(root, app) {
    this.root = root;
    this.app = app;
    this.slot = new WorkerSlot(solveRequest, (msg) => this.onMessage(msg), (why) => this.workerFailed(why));
    this.workerError = "";
    this.nextId = 1;
    /** @type {{ id: number, t0: number, key: string, neighborhood: number, request: SolveRequest, info: wasm_bindgen.MilpInfo } | null} */
    this.job = null;
    /** @type {{ key: string, neighborhood: number, found: boolean, length: number | null, path: number[], info: wasm_bindgen.MilpInfo, ms: number, wallMs: number } | null} */
    this.result = null;
    /** @type {"idle" | "solving" | "done" | "error" | "stale"} */
    this.state = "idle";
    this.nb = el("select", { id: "exact-nb" }, [el("option", { value: 4, text: "4-connected" }), el("option", { value: 8, text: "8-connected" })]);
    this.solveButton = el("button", { type: "button", id: "exact-solve", class: "primary", text: "Solve exactly" });
    this.cancelButton = el("button", { type: "button", id: "exact-cancel", text: "Cancel", disabled: true });
    this.show = el("input", { type: "checkbox", id: "exact-show", checked: true });
    this.status = el("p", { class: "exact-status", id: "exact-status", "aria-live": "polite", text: "Not solved yet." });
    this.facts = el("dl", { class: "exact-facts", id: "exact-facts" });
    this.modeNote = el("p", { class: "help", id: "exact-mode" });
    this.build();
  }

  build() {
    this.root.append(
      el("h2", { id: "exact-h", text: "Exact (MILP)" }),
      el("p", { class: "help", text: `The paper's exact model (§III-B): one 0/1 variable per move between adjacent free cells, flow conservation at every free cell, minimise the path cost. Solved by the microlp simplex in WebAssembly; up to ${milpSide()} × ${milpSide()} cells.` }),
      el("label", { class: "field inline" }, [el("span", { text: "Neighbourhood" }), this.nb]),
      el("div", { class: "button-row" }, [this.solveButton, this.cancelButton]),
      el("label", { class: "toggle" }, [this.show, " Draw its path on the maps (dashed)"]),
      this.status,
      this.facts,
      reason(LP_INTEGRAL, "exact-why"),
      this.modeNote,
    );
    this.solveButton.addEventListener("click", () => this.solve());
    this.cancelButton.addEventListener("click", () => this.cancel());
    this.show.addEventListener("change", () => this.app.requestDraw());
  }


  /** Starts the worker once; false (and the fallback mode) if this browser refuses. */
  /** Where solves run: "worker", "main thread" (the fallback) or null (not started). */
  get mode() { return this.slot.mode; }

  ensureWorker() {
    if (!this.slot.ensure()) return false;
    this.modeNote.textContent = "Solved in a background worker: the page stays responsive while microlp works.";
    return true;
  }

  /** @param {string} why */
  workerFailed(why) {
    this.workerError = why;
    this.modeNote.textContent = `No background worker here (${why}): the solve runs on the page's thread, so the page pauses until it ends.`;
    // A job the worker did not finish is redone here.
    if (this.job && this.state === "solving") {
      const m = this.job.request;
      this.runHere(m);
    }
  }

  /** A key for the map as it is now: a result is only shown for the map it was solved on. */
  /** @param {number} nb */
  mapKey(nb) {
    const m = this.app.model;
    return `${nb}|${m.start.x},${m.start.y}|${m.goal.x},${m.goal.y}|${m.toText()}`;
  }

  solve() {
    const m = this.app.model;
    if (!m.grid) return;
    const nb = this.nb.value === "8" ? 8 : 4;
    // The model is built here first (cheap): its size, and any error such as a map too big.
    let info;
    try {
      const s = new wasm.Search(m.grid, m.start.x, m.start.y, m.goal.x, m.goal.y, { algorithm: "milp", neighborhood: nb });
      info = s.milp();
      s.free();
      if (!info) throw new Error("the search is not a MILP");
    } catch (e) {
      this.cancel(true);
      this.result = null;
      this.setState("error", "Cannot solve exactly: " + errText(e) + (m.width * m.height > catalog().limits.milpMaxCells ? `. Make the map smaller (Map panel), e.g. ${milpSide()} × ${milpSide()}.` : ""));
      this.facts.replaceChildren();
      this.app.requestDraw();
      return;
    }
    this.cancel(true);
    /** @type {SolveRequest} */
    const request = { type: "solve", id: this.nextId++, map: m.toText(), start: [m.start.x, m.start.y], goal: [m.goal.x, m.goal.y], neighborhood: nb };
    this.job = { id: request.id, t0: performance.now(), key: this.mapKey(nb), neighborhood: nb, request, info };
    this.result = null;
    this.showFacts(info, null);
    this.setState("solving", `Solving… (${int(info.variables)} variables, ${int(info.constraints)} constraints)`);
    this.cancelButton.disabled = false;
    this.tick();
    if (this.ensureWorker() && this.slot.worker) this.slot.worker.postMessage(request);
    else this.runHere(request);
    this.app.requestDraw();
  }

  /** The fallback: paint the solving state first (two frames), then block for the solve. */
  /** @param {SolveRequest} request */
  runHere(request) {
    requestAnimationFrame(() => requestAnimationFrame(() => {
      if (!this.job || this.job.id !== request.id) return;
      solveRequest(wasm, request, (msg) => this.onMessage(msg));
    }));
  }

  /** Elapsed time while solving, repainted every frame (also shows the page is alive). */
  tick() {
    if (this.state !== "solving" || !this.job) return;
    const s = (performance.now() - this.job.t0) / 1000;
    const el = this.status;
    el.dataset.elapsed = s.toFixed(1);
    el.textContent = `Solving… ${s.toFixed(1)} s (${int(this.job.info.variables)} variables, ${int(this.job.info.constraints)} constraints)`;
    requestAnimationFrame(() => this.tick());
  }

  /** @param {boolean} [silent] */
  cancel(silent) {
    if (this.state !== "solving") return;
    this.job = null;
    // A solve cannot be interrupted inside microlp: stop the worker, start a fresh one next time.
    this.slot.stop();
    this.cancelButton.disabled = true;
    if (!silent) this.setState("idle", "Cancelled.");
  }

  /** @param {SolveMessage} msg */
  onMessage(msg) {
    if (msg.type === "ready") return;
    if (msg.type === "fatal") {
      this.slot.fail(msg.message);
      return;
    }
    if (!this.job || msg.id !== this.job.id) return; // an old request
    if (msg.type === "model") {
      this.showFacts(msg.info, null);
      return;
    }
    const job = this.job;
    this.job = null;
    this.cancelButton.disabled = true;
    if (msg.type === "error") {
      this.setState("error", "The exact solve failed: " + msg.message);
      return;
    }
    this.result = { key: job.key, neighborhood: job.neighborhood, found: msg.found, length: msg.length, path: msg.path, info: msg.info, ms: msg.ms, wallMs: performance.now() - job.t0 };
    this.showFacts(msg.info, this.result);
    const st = msg.info.status;
    const text = msg.found
      ? `Optimal path: length ${fmt(msg.length, 3)}, solved in ${(msg.ms / 1000).toFixed(2)} s.`
      : st === "infeasible"
        ? `No path: the model is infeasible (solved in ${(msg.ms / 1000).toFixed(2)} s).`
        : `The solver failed: ${msg.info.message || st}. This is not a proof that no path exists.`;
    this.setState("done", text);
    this.app.requestDraw();
  }

  /**
   * @param {ExactPanel["state"]} state
   * @param {string} text
   */
  setState(state, text) {
    this.state = state;
    this.root.dataset.state = state;
    const el = this.status;
    el.textContent = text;
    el.classList.toggle("bad", state === "error");
  }

  /**
   * @param {wasm_bindgen.MilpInfo} info
   * @param {ExactPanel["result"]} r
   */
  showFacts(info, r) {
    const rows = [
      ["variables", int(info.variables), "p_ij: ordered pairs of adjacent free cells"],
      ["constraints", int(info.constraints), "flow conservation: one per free cell"],
    ];
    if (r) {
      rows.push(["solve time", `${(r.ms / 1000).toFixed(2)} s`, `in the ${this.mode === "worker" ? "worker" : "page"}, performance.now()`]);
      rows.push(["simplex pivots", int(info.lpIterations), `branch & bound nodes: ${info.nodes} (the LP is integral: see why below)`]);
      rows.push(["length", r.found ? fmt(r.length, 3) : "no path", this.compareText(r)]);
    }
    this.facts.replaceChildren(...rows.flatMap(([k, v, note]) => [
      el("dt", { text: k }),
      el("dd", { "data-fact": k }, [v, note ? el("small", { class: "help", text: " " + note }) : null]),
    ]));
  }

  /**
   * How the exact length compares with the optimum and with what each pane found.
   * @param {NonNullable<ExactPanel["result"]>} r
   */
  compareText(r) {
    if (!r.found || r.length === null) return "";
    const parts = [];
    const ref = this.app.refFor(r.neighborhood);
    if (ref && ref.found && ref.length !== null) parts.push(Math.abs(ref.length - r.length) < 1e-9 ? `= ${ref.name} ${fmt(ref.length, 3)}` : `${ref.name}: ${fmt(ref.length, 3)}`);
    for (const p of this.app.activePanes()) {
      if (p.finished && p.finalFound && p.finalLength !== null && Number(p.opts.neighborhood) === r.neighborhood) {
        const d = p.finalLength - r.length;
        parts.push(`pane ${p.letter}: ${fmt(p.finalLength, 3)}${Math.abs(d) < 1e-9 ? "" : ` (+${((100 * d) / r.length).toFixed(1)} %)`}`);
      }
    }
    return parts.join(" · ");
  }

  /** The map changed: a result (or a running solve) for the old map no longer applies. */
  mapChanged() {
    if (this.state === "solving") {
      this.cancel(true);
      this.setState("stale", "The map changed during the solve: press Solve exactly again.");
    } else if (this.result) {
      this.result = null;
      this.setState("stale", "The map changed: press Solve exactly again.");
      this.facts.replaceChildren();
    }
  }

  /** The exact path (cell ids) to draw over the panes, or null. */
  overlayPath() {
    const r = this.result;
    if (!r || !r.found || !this.show.checked) return null;
    return r.path;
  }
}
