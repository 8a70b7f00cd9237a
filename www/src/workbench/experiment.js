// The Experiment panel: the paper's §V experiment run in wasm (the same core runner as
// `cosine-astar experiment`) in a background worker (core/worker.js, as the MILP pane), so the
// page keeps painting however long one map takes (a 1024² map: seconds), with progress per map,
// cancel (the worker is stopped, the rows so far are kept), charts like the paper's Fig. 3 and
// 4, a table and a CSV download. Where a worker cannot start, it runs on the page's thread a
// map at a time between frames, and the panel says that a large map pauses the page.
import { catalog } from "../catalog.js";
import { download, el, find } from "../core/dom.js";
import { errText, fmt, int } from "../core/format.js";
import { clearMessage, message } from "../core/messages.js";
import { wasm } from "../core/wasm.js";
import { WorkerSlot } from "../core/worker.js";
import { chartLegend, lineChart, SERIES } from "./charts.js";
import { DEFERRED_NOTE } from "./reasons.js";

/**
 * The panel's settings, as sent to `new Experiment(...)`.
 * @typedef {{ size: number, rates: number[], maps: number, seed: number, pairs: string, algorithms: string[], options: { tie: string, omega: number, minCos: number } }} PanelConfig
 */

/**
 * The algorithms offered (the catalog's), the default line-up (the paper's) first, checked.
 * @returns {[string, boolean][]}
 */
function algorithms() {
  const all = catalog().experiment.algorithms;
  return [...all.filter((a) => a.default), ...all.filter((a) => !a.default)].map((a) => [a.name, a.default]);
}

/** The placements of start and goal, in words. @type {Record<string, string>} */
const PAIRS = { corners: "corners (0,0) → (N−1,N−1)", random: "random, ≥ half the map apart" };

/**
 * A number input for planner option `key`, with the catalog's range, step and default.
 * @param {string} id
 * @param {string} key
 */
function optionInput(id, key) {
  const o = catalog().options.find((x) => x.key === key);
  if (!o) throw new Error(`the catalog has no option ${key}`);
  return el("input", { type: "number", id, min: o.min, max: o.max, step: o.step, value: String(o.default) });
}
/**
 * The numeric columns of a report row.
 * @typedef {"success_rate" | "mean_expanded" | "mean_time_us" | "mean_deviation" | "mean_filtered"} NumericKey
 */

/** Time budget of one chunk (ms) on the page's thread: at least one map, more while the budget lasts. */
const CHUNK_MS = 16;
/** The worker reports at most this often (ms), and after the last map. */
const REPORT_MS = 50;

/**
 * What the worker reports of a run: the state after a map (throttled to REPORT_MS, always after
 * the last), or the error that stopped it.
 * @typedef {{ type: "progress", id: number, done: number, total: number, finished: boolean, report: wasm_bindgen.ExperimentReport, csv: string, failures: wasm_bindgen.ExperimentFailure[] }
 *   | { type: "error", id: number, message: string }} RunMessage
 */

/**
 * Runs one experiment in the worker (its source is this function's text, with the glue's
 * `wasm_bindgen` as `api`): so it names nothing outside itself.
 * @param {typeof wasm_bindgen} api
 * @param {{ type: "run", id: number, config: wasm_bindgen.ExperimentConfig, reportMs: number }} m
 * @param {(msg: RunMessage) => void} post
 */
function runExperiment(api, m, post) {
  if (m.type !== "run") return;
  let exp = null;
  try {
    exp = new api.Experiment(m.config);
    let last = performance.now();
    for (;;) {
      const more = exp.step();
      const now = performance.now();
      if (!more || exp.finished || now - last >= m.reportMs) {
        last = now;
        post({ type: "progress", id: m.id, done: exp.done, total: exp.total, finished: exp.finished, report: exp.report(), csv: exp.csv(), failures: exp.failures() });
      }
      if (!more || exp.finished) break;
    }
  } catch (err) {
    post({ type: "error", id: m.id, message: String((err && /** @type {Error} */ (err).message) || err) });
  } finally {
    if (exp) exp.free();
  }
}

export class ExperimentPanel {
  /** @param {HTMLElement} root */
  constructor(root) {
    this.root = root;
    /** @type {wasm_bindgen.Experiment | null} */
    this.exp = null;
    this.running = false;
    /** @type {wasm_bindgen.ExperimentReport | null} */
    this.report = null;
    this.t0 = 0;
    this.busyMs = 0;
    this.chunks = 0;
    this.maxChunkMs = 0;
    this.lastPaint = 0;
    this.lastTick = 0;
    this.lastDone = 0;
    this.elapsedMs = 0;
    this.csvText = "";
    this.status = "idle"; // idle | running | done | cancelled | error
    /** Maps done and in all, and whether the run ended (from the worker, or the page's Experiment). */
    this.done = 0;
    this.total = 0;
    this.finished = false;
    /** The CSV rows of the last report (the worker's; on the page's thread, exp.csv()). */
    this.csvBody = "";
    /** The maps where a search found no path (BFS found one on each), as the run reported. @type {wasm_bindgen.ExperimentFailure[]} */
    this.failures = [];
    /** Opens a failing map in the panes (set by the app). @type {(f: wasm_bindgen.ExperimentFailure, config: PanelConfig) => void} */
    this.onOpenMap = () => {};
    this.slot = new WorkerSlot(runExperiment, (msg) => this.onMessage(msg), (why) => this.workerFailed(why));
    this.runId = 0;
    /** @type {PanelConfig | null} */
    this.runConfig = null;
    this.channel = new MessageChannel(); // a task per chunk, not throttled like setTimeout
    this.channel.port1.onmessage = () => this.chunk();
    this.build();
  }

  /**
   * An element of the panel.
   * @param {string} id
   */
  q(id) { return find(this.root, "#" + id, HTMLElement); }

  /**
   * An input or select of the panel.
   * @param {string} id
   * @returns {HTMLInputElement | HTMLSelectElement}
   */
  input(id) {
    const node = this.q(id);
    if (!(node instanceof HTMLInputElement || node instanceof HTMLSelectElement)) throw new Error(`#${id} is not a field`);
    return node;
  }

  build() {
    /** @param {string} sel */
    const $ = (sel) => this.q(sel.slice(1));
    const algoBoxes = algorithms().map(([a, on]) => el("label", { class: "algo" }, [
      el("input", { type: "checkbox", name: "exp-algo", value: a, checked: on }),
      " " + SERIES[a].label,
    ]));
    this.root.append(
      el("h2", { id: "exp-h", text: "Experiment (the paper's §V), run in this page" }),
      el("p", { class: "help" }, [
        "Seeded random maps; every algorithm searches every map; BFS is the reference (a map BFS cannot solve is drawn again). ",
        "The same settings and seed give the same expansions, deviations and success rates as ",
        el("code", { id: "exp-cli", text: "cosine-astar experiment" }),
        "; only the times differ (another machine, another clock).",
      ]),
      el("form", { class: "exp-form", id: "exp-form", novalidate: true }, [
        field("Map side", el("input", { type: "number", id: "exp-size", min: 2, max: 1024, step: 1, value: 80, inputmode: "numeric" }), "cells (the paper: 80)"),
        field("Obstacle rates", el("input", { type: "text", id: "exp-rates", value: "0.10, 0.15, 0.20, 0.25, 0.30, 0.35" }), "comma-separated, each in [0, 1)"),
        field("Maps per rate", el("input", { type: "number", id: "exp-maps", min: 1, max: 100000, step: 1, value: 10, inputmode: "numeric" }), "the paper: 100"),
        field("Seed", el("input", { type: "number", id: "exp-seed", min: 0, step: 1, value: 1, inputmode: "numeric" })),
        field("Start / goal", select("exp-pairs", catalog().experiment.pairs.map((p) => [p, PAIRS[p] || p])), ""),
        field("Tie-break", select("exp-tie", catalog().tieBreaks.map((t) => [String(t.value), t.label])), "among equal F, for every A* variant"),
        field("ω", optionInput("exp-omega", "omega"), "H₁ = H − ω·cos θ"),
        field("c_min", optionInput("exp-mincos", "minCos"), "0.5 = the paper's 60°"),
        el("fieldset", { class: "exp-algos" }, [el("legend", { text: "Algorithms" }), ...algoBoxes, el("p", { class: "help deferred-note", text: DEFERRED_NOTE })]),
        el("div", { class: "button-row exp-buttons" }, [
          el("button", { type: "submit", id: "exp-run", class: "primary", text: "Run experiment" }),
          el("button", { type: "button", id: "exp-cancel", text: "Cancel", disabled: true }),
          el("button", { type: "button", id: "exp-csv", text: "Download CSV", disabled: true }),
        ]),
      ]),
      el("div", { class: "exp-progress", id: "exp-progress-box" }, [
        el("progress", { id: "exp-progress", max: 1, value: 0, "aria-describedby": "exp-progress-text" }),
        el("output", { id: "exp-progress-text", "aria-live": "polite", text: "Not run yet." }),
      ]),
      el("p", { class: "help exp-mode", id: "exp-mode" }),
      el("p", { class: "exp-desc", id: "exp-desc" }),
      el("div", { class: "exp-headline", id: "exp-headline", "aria-live": "polite" }),
      el("div", { class: "exp-charts", id: "exp-charts" }),
      el("div", { class: "exp-table-wrap", id: "exp-table" }),
      el("div", { class: "exp-failures", id: "exp-failures" }),
    );
    $("#exp-form").addEventListener("submit", (e) => { e.preventDefault(); this.start(); });
    $("#exp-cancel").addEventListener("click", () => this.cancel());
    $("#exp-csv").addEventListener("click", () => this.downloadCsv());
    this.root.addEventListener("input", () => this.updateCli());
    this.updateCli();

    /**
     * @param {string} label
     * @param {HTMLElement} input
     * @param {string} [help]
     */
    function field(label, input, help) {
      return el("label", { class: "field" }, [el("span", { text: label }), input, help ? el("small", { class: "help", text: help }) : null]);
    }
    /**
     * @param {string} id
     * @param {[string, string][]} options
     */
    function select(id, options) {
      return el("select", { id }, options.map(([v, t]) => el("option", { value: v, text: t })));
    }
  }

  /**
   * The settings as the core's ExperimentConfig; throws a readable Error on bad input (the
   * names of pairs, algorithms and tie-breaks are checked by wasm).
   * @returns {PanelConfig}
   */
  config() {
    /** @param {string} id */
    const $ = (id) => this.input(id);
    /** @param {string} id @param {string} name */
    const int = (id, name) => {
      const v = Number($(id).value);
      if ($(id).value.trim() === "" || !Number.isInteger(v)) throw new Error(`${name} must be a whole number, got “${$(id).value}”`);
      return inRange(id, name, v);
    };
    /** The limits the input itself states (min, max), enforced. @param {string} id @param {string} name @param {number} v */
    const inRange = (id, name, v) => {
      const input = /** @type {HTMLInputElement} */ ($(id));
      const lo = input.min === "" ? -Infinity : Number(input.min), hi = input.max === "" ? Infinity : Number(input.max);
      if (v < lo || v > hi) throw new Error(`${name} must be ${Number.isFinite(hi) ? `from ${lo} to ${hi}` : `at least ${lo}`} (got ${v})`);
      return v;
    };
    /** @param {string} id @param {string} name */
    const num = (id, name) => {
      const v = Number($(id).value);
      if ($(id).value.trim() === "" || !Number.isFinite(v)) throw new Error(`${name} must be a number, got “${$(id).value}”`);
      return inRange(id, name, v);
    };
    const rates = $("exp-rates").value.split(/[,\s]+/).filter((s) => s !== "").map((s) => {
      const v = Number(s);
      if (!Number.isFinite(v)) throw new Error(`obstacle rates must be numbers, got “${s}”`);
      return v;
    });
    const algorithms = [...this.root.querySelectorAll('input[name="exp-algo"]:checked')].map((b) => /** @type {HTMLInputElement} */ (b).value);
    return {
      size: int("exp-size", "map side"),
      rates,
      maps: int("exp-maps", "maps per rate"),
      seed: int("exp-seed", "seed"),
      pairs: $("exp-pairs").value,
      algorithms,
      options: { tie: $("exp-tie").value, omega: num("exp-omega", "ω"), minCos: num("exp-mincos", "c_min") },
    };
  }

  /** The CLI command that runs the same experiment, shown so a reader can check the page. */
  updateCli() {
    let c;
    try {
      c = this.config();
    } catch {
      return;
    }
    this.q("exp-cli").textContent =
      `cosine-astar experiment --size ${c.size} --rates ${c.rates.join(",")} --maps ${c.maps} --seed ${c.seed} --pairs ${c.pairs}` +
      ` --algos ${c.algorithms.join(",") || "…"} --tie ${c.options.tie} --omega ${c.options.omega} --min-cos ${c.options.minCos}`;
  }

  start() {
    if (this.running) return;
    let exp, config;
    try {
      config = this.config();
      // Built here too (cheap: no map yet): the settings are checked and described at once.
      exp = new wasm.Experiment(/** @type {wasm_bindgen.ExperimentConfig} */ (config));
    } catch (e) {
      this.setStatus("error", "Cannot run: " + errText(e));
      message("Experiment: " + errText(e), "error", "experiment");
      return;
    }
    clearMessage("experiment");
    if (this.exp) this.exp.free();
    this.exp = exp;
    this.report = null;
    this.running = true;
    this.t0 = performance.now();
    this.busyMs = 0;
    this.chunks = 0;
    this.maxChunkMs = 0;
    this.lastPaint = 0;
    this.lastTick = 0;
    this.lastDone = this.t0;
    this.done = 0;
    this.total = exp.total;
    this.finished = false;
    this.csvBody = "";
    this.failures = [];
    this.runConfig = config;
    this.runId += 1;
    this.q("exp-desc").textContent = exp.describe();
    this.setButtons();
    this.setStatus("running", `Running: 0 / ${int(exp.total)} maps…`);
    if (this.ensureWorker() && this.worker) {
      this.worker.postMessage({ type: "run", id: this.runId, config, reportMs: REPORT_MS });
      this.tick(this.runId);
    } else {
      this.schedule();
    }
  }

  /**
   * While the worker runs: the elapsed time, repainted a few times a second (a 1024² map takes
   * seconds between two progress reports; this also shows that the page is alive).
   * @param {number} id the run
   */
  tick(id) {
    if (!this.running || this.mode !== "worker" || id !== this.runId) return;
    const now = performance.now();
    if (now - this.lastTick >= 250) {
      this.lastTick = now;
      this.setStatus("running", this.runningText(now));
    }
    requestAnimationFrame(() => this.tick(id));
  }

  /** @param {number} now */
  runningText(now) {
    const el = now - this.t0;
    const left = this.done ? (el / this.done) * (this.total - this.done) : NaN;
    return `Running: ${int(this.done)} / ${int(this.total)} maps, ${(el / 1000).toFixed(1)} s` + (Number.isFinite(left) ? `, about ${Math.max(0, Math.ceil((left - (now - this.lastDone)) / 1000))} s left…` : "…");
  }

  /** Starts the worker once; false (and the page's-thread mode) if this browser refuses. */
  /** Where runs go: "worker", "main thread" (the fallback) or null (not started). */
  get mode() { return this.slot.mode; }
  set mode(m) { this.slot.mode = m; }
  get worker() { return this.slot.worker; }
  set worker(w) { this.slot.worker = w; }

  ensureWorker() {
    if (!this.slot.ensure()) return false;
    this.q("exp-mode").textContent = "Runs in a background worker: the page stays responsive, however long a map takes.";
    return true;
  }

  /** @param {string} why */
  workerFailed(why) {
    this.q("exp-mode").textContent = `No background worker here (${why}): the experiment runs on the page's thread a map at a time between frames, so a large map (e.g. 1024 × 1024) pauses the page while it runs.`;
    // A run the worker did not finish is redone here, from the start (same seed, same maps).
    if (this.running && this.runConfig) {
      try {
        if (this.exp) this.exp.free();
        this.exp = new wasm.Experiment(/** @type {wasm_bindgen.ExperimentConfig} */ (this.runConfig));
      } catch (e) {
        this.running = false;
        this.setButtons();
        this.setStatus("error", "The experiment stopped: " + errText(e));
        return;
      }
      this.done = 0;
      this.t0 = performance.now();
      this.schedule();
    }
  }

  /** @param {RunMessage} msg */
  onMessage(msg) {
    if (!this.running || msg.id !== this.runId) return; // an old run
    if (msg.type === "error") {
      this.running = false;
      this.setButtons();
      this.setStatus("error", "The experiment stopped: " + msg.message);
      return;
    }
    if (msg.done !== this.done) this.lastDone = performance.now();
    this.done = msg.done;
    this.total = msg.total;
    this.finished = msg.finished;
    this.report = msg.report;
    this.csvBody = msg.csv;
    this.failures = msg.failures;
    this.progress(msg.report);
  }

  /**
   * After maps were done (in the worker or here): the status, and the rows now and then.
   * @param {wasm_bindgen.ExperimentReport | null} report the report now, if at hand
   */
  progress(report) {
    const now = performance.now();
    if (this.finished) {
      this.running = false;
      this.elapsedMs = now - this.t0;
      this.setButtons();
      const how = this.mode === "worker" ? "in a background worker" : `${this.chunks} chunks, longest ${this.maxChunkMs.toFixed(0)} ms`;
      this.setStatus("done", `Done: ${int(this.total)} maps in ${(this.elapsedMs / 1000).toFixed(1)} s (${how}).`);
      if (this.report) this.show(this.report, false);
      return;
    }
    this.setStatus("running", this.runningText(now));
    if (now - this.lastPaint > 400) {
      this.lastPaint = now;
      const r = report || (this.exp && this.exp.report());
      if (r) this.show(r, true);
    }
  }

  schedule() { this.channel.port2.postMessage(0); }

  /** One chunk: maps until CHUNK_MS is spent (at least one), then give the page back. */
  chunk() {
    if (!this.running || !this.exp) return;
    const t0 = performance.now();
    try {
      do {
        if (!this.exp.step()) break;
      } while (performance.now() - t0 < CHUNK_MS);
    } catch (e) {
      this.running = false;
      this.setButtons();
      this.setStatus("error", "The experiment stopped: " + errText(e));
      return;
    }
    const dt = performance.now() - t0;
    this.busyMs += dt;
    this.chunks += 1;
    this.maxChunkMs = Math.max(this.maxChunkMs, dt);
    const exp = this.exp;
    if (exp.done !== this.done) this.lastDone = performance.now();
    this.done = exp.done;
    this.total = exp.total;
    this.finished = exp.finished;
    this.failures = exp.failures();
    if (exp.finished) {
      this.report = exp.report();
      this.csvBody = exp.csv();
    }
    this.progress(null);
    if (!exp.finished) this.schedule();
  }

  cancel() {
    const exp = this.exp;
    if (!this.running || !exp) return;
    this.running = false;
    if (this.mode === "worker") {
      // A map cannot be interrupted inside wasm: stop the worker (a fresh one starts next
      // time) and keep the rows of the maps it reported.
      this.slot.stop();
    } else {
      this.report = exp.report();
      this.csvBody = exp.csv();
      this.failures = exp.failures();
      this.done = exp.done;
    }
    this.setButtons();
    this.setStatus("cancelled", `Cancelled after ${int(this.done)} of ${int(this.total)} maps: the rows below are partial.`);
    if (this.report) this.show(this.report, true);
    else for (const id of ["exp-headline", "exp-charts", "exp-table", "exp-failures"]) this.q(id).replaceChildren();
  }

  setButtons() {
    /** @param {string} id */
    const $ = (id) => /** @type {HTMLButtonElement} */ (this.q(id));
    $("exp-run").disabled = this.running;
    $("exp-cancel").disabled = !this.running;
    $("exp-csv").disabled = this.running || !this.report;
    for (const i of this.root.querySelectorAll("#exp-form input, #exp-form select")) /** @type {HTMLInputElement} */ (i).disabled = this.running;
  }

  /**
   * @param {string} status
   * @param {string} text
   */
  setStatus(status, text) {
    this.status = status;
    this.root.dataset.status = status;
    const p = find(this.root, "#exp-progress", HTMLProgressElement);
    if (this.exp) {
      p.max = this.total;
      p.value = this.done;
    }
    this.q("exp-progress-text").textContent = text;
  }

  downloadCsv() {
    if (!this.exp || !this.report) return;
    const partial = this.finished ? "" : `# partial: ${this.done} of ${this.total} maps\n`;
    const text = `# ${this.exp.describe()}\n${partial}${this.csvBody}`;
    download(text, "cosine-astar-experiment.csv", "text/csv");
    this.csvText = text;
  }

  /**
   * Headline, charts and table for a report (partial while running or after cancel).
   * @param {wasm_bindgen.ExperimentReport} report
   * @param {boolean} partial
   */
  show(report, partial) {
    const rows = report.rows;
    const rates = report.rates.filter((r) => r.maps > 0).map((r) => r.rate);
    const algos = [...new Set(rows.map((r) => r.algorithm))];
    /**
     * One algorithm's values of `key` over the rates (× scale), null where it has none.
     * @param {string} a
     * @param {NumericKey} key
     * @param {number} [scale]
     * @returns {[number, number | null][]}
     */
    const by = (a, key, scale) => rates.map((rate) => {
      const r = rows.find((x) => x.algorithm === a && x.rate === rate);
      const v = r && r.maps > 0 ? r[key] : null;
      return [rate, v === null || v === undefined ? null : v * (scale || 1)];
    });
    this.showHeadline(report, partial);
    const charts = this.q("exp-charts");
    if (!rates.length) {
      charts.replaceChildren();
      return;
    }
    /** @param {NumericKey} key @param {number} [scale] */
    const series = (key, scale) => algos.map((a) => ({ key: a, points: by(a, key, scale) }));
    const times = series("mean_time_us");
    const tv = times.flatMap((s) => s.points.flatMap((p) => (p[1] !== null && p[1] > 0 ? [p[1]] : [])));
    const spread = tv.length ? Math.max(...tv) / Math.min(...tv) : 1;
    /** @param {string} n @param {string} title @param {SVGElement} chart @param {string} [note] */
    const fig = (n, title, chart, note) => el("figure", { class: "exp-chart", "data-chart": n }, [chart, el("figcaption", { text: title }), note ? el("small", { class: "help", text: note }) : null]);
    charts.replaceChildren(
      fig("time", "Like the paper's Fig. 3: time per search", lineChart({ title: "Mean time per search", yLabel: "µs", unit: "", series: times, rates, log: spread > 30 }),
        "Clock: performance.now() (wall clock; coarsened to 0.1 ms in most browsers), each search repeated until its batch lasts ≥ 1 ms, fastest of 3 batches."),
      fig("deviation", "Like the paper's Fig. 4: path length above the BFS optimum", lineChart({ title: "Mean deviation (L − L_BFS) / L_BFS", yLabel: "%", unit: " %", series: series("mean_deviation", 100), rates }),
        "Over the maps where the algorithm found a path."),
      fig("expanded", "Cells expanded (ACO: ant moves)", lineChart({ title: "Mean expanded nodes", yLabel: "cells", series: series("mean_expanded"), rates, log: algos.includes("aco") })),
      fig("success", "Share of maps where a path was found (every map has one)", lineChart({ title: "Success rate", yLabel: "%", unit: " %", series: series("success_rate", 100), rates, yMin: 0, yMax: 100 })),
      chartLegend(algos),
    );
    this.showTable(report);
    this.showFailures();
  }

  /** The maps where a search failed, each with a button that opens it in the panes. */
  showFailures() {
    const box = this.q("exp-failures");
    const config = this.runConfig;
    const fails = this.failures;
    if (!config || !fails.length) {
      box.replaceChildren(fails.length || !this.report ? "" : el("p", { class: "help", text: "Every search found a path on every map." }));
      return;
    }
    const shown = fails.slice(0, 50);
    box.replaceChildren(
      el("h3", { text: `Maps where a search found no path (${int(fails.length)}; BFS found one on each)` }),
      el("p", { class: "help", text: "Open one in the panes: the same map, start and goal as in the run, A* in pane A and the search that failed in pane B, at the end, with the experiment's tie-break, ω and c_min." }),
      el("ol", { class: "exp-fail-list" }, shown.map((f, k) => el("li", { "data-rate": f.rate, "data-map": f.mapIndex, "data-algorithm": f.algorithm }, [
        `${Math.round(f.rate * 1000) / 10} %, map ${f.mapIndex}: ${SERIES[f.algorithm] ? SERIES[f.algorithm].label : f.algorithm} — S (${f.start.x}, ${f.start.y}), E (${f.goal.x}, ${f.goal.y}) `,
        el("button", { type: "button", class: "exp-open", id: `exp-open-${k}`, text: "Open in the panes", "aria-label": `Open map ${f.mapIndex} at ${Math.round(f.rate * 1000) / 10} % in the panes`, onclick: () => this.onOpenMap(f, config) }),
      ]))),
      fails.length > shown.length ? el("p", { class: "help", text: `… and ${int(fails.length - shown.length)} more (the first 50 are listed).` }) : "",
    );
  }

  /**
   * The map of a failure, drawn again exactly as the run drew it (same seed and redraws).
   * @param {wasm_bindgen.ExperimentFailure} f
   * @param {PanelConfig} config
   * @returns {wasm_bindgen.ExperimentMap}
   */
  drawFailure(f, config) {
    const exp = new wasm.Experiment(/** @type {wasm_bindgen.ExperimentConfig} */ (config));
    try {
      return exp.drawMap(f.rate, f.mapIndex);
    } finally {
      exp.free();
    }
  }

  /**
   * What the filter did, said first: how often it fired and what strict cost in success.
   * @param {wasm_bindgen.ExperimentReport} report
   * @param {boolean} partial
   */
  showHeadline(report, partial) {
    const box = this.q("exp-headline");
    const rows = report.rows;
    /**
     * The rows of algorithm `a` with their indices (into `report.details`).
     * @param {string} a
     * @returns {[wasm_bindgen.ExperimentRow, number][]}
     */
    const idx = (a) => rows.flatMap((r, i) => (r.algorithm === a ? [/** @type {[wasm_bindgen.ExperimentRow, number]} */ ([r, i])] : []));
    const strict = idx("improved-strict"), astar = idx("astar");
    const items = [];
    const filterRows = strict.length ? strict : idx("improved-deferred");
    if (filterRows.length) {
      const maps = filterRows.reduce((s, [r]) => s + r.maps, 0);
      const fired = filterRows.reduce((s, [, i]) => s + report.details[i].filterFiredMaps, 0);
      const name = SERIES[filterRows[0][0].algorithm].label;
      const perRate = filterRows.filter(([r]) => r.maps > 0).map(([r, i]) => `${Math.round(r.rate * 100)} %: ${report.details[i].filterFiredMaps}/${r.maps}`).join(", ");
      items.push(el("p", { class: "exp-fired", "data-fired": fired, "data-maps": maps }, [
        el("strong", { text: `The cosine filter fired on ${int(fired)} of ${int(maps)} maps (${maps ? Math.round((100 * fired) / maps) : 0} %)` }),
        ` for ${name} (${perRate}).` + (fired === 0 ? " It never rejected a cell: here improved A* differs from A* only through H₁ and its tie-breaking." : ""),
      ]));
    }
    if (strict.length && astar.length) {
      const sMaps = strict.reduce((s, [r]) => s + r.maps, 0);
      const sFound = strict.reduce((s, [, i]) => s + report.details[i].found, 0);
      const aMaps = astar.reduce((s, [r]) => s + r.maps, 0);
      const aFound = astar.reduce((s, [, i]) => s + report.details[i].found, 0);
      /** @param {number} f @param {number} m */
      const pct = (f, m) => (m ? ((100 * f) / m).toFixed(1) : "—");
      const lost = aFound - sFound;
      items.push(el("p", { class: "exp-success" + (lost > 0 ? " bad" : "") }, [
        el("strong", { text: `Success: strict improved A* ${pct(sFound, sMaps)} %, A* ${pct(aFound, aMaps)} %` }),
        lost > 0
          ? ` — the strict filter missed the path on ${int(lost)} map${lost === 1 ? "" : "s"} where one exists (the paper's filter makes the search incomplete; “deferred” does not).`
          : " — strict lost no path on these maps.",
      ]));
    }
    items.push(...this.paperClaims(report));
    const redraws = report.rates.filter((r) => r.maps > 0).map((r) => `${Math.round(r.rate * 100)} %: ${r.redraws}`).join(", ");
    if (redraws) items.push(el("p", { class: "help", text: `Maps drawn again because BFS could not reach the goal — ${redraws}.` + (partial ? " (Partial results.)" : "") }));
    box.replaceChildren(...items);
  }

  /**
   * The paper's own numbers next to what this run measured, with our verdict.
   * @param {wasm_bindgen.ExperimentReport} report
   * @returns {HTMLElement[]}
   */
  paperClaims(report) {
    /** @param {string} a @param {number} rate */
    const row = (a, rate) => report.rows.find((r) => r.algorithm === a && Math.abs(r.rate - rate) < 1e-9 && r.maps > 0);
    const pct = (/** @type {number} */ v, /** @type {number} */ d) => `${(v * 100).toFixed(d)} %`;
    const items = [];
    const t = row("improved-strict", 0.35);
    /** @type {[string, string, string]} claim, measured, verdict */
    let time;
    if (t && t.time_ratio_vs_astar !== null && row("astar", 0.35)) {
      const r = t.time_ratio_vs_astar;
      const measured = `strict improved A* took ${r <= 1 ? pct(1 - r, 0) + " less" : pct(r - 1, 0) + " more"} time than A* at 35 % (time ratio ${fmt(r, 2)}, ${int(t.maps)} maps; wall clock, so times vary between runs)`;
      time = ["77 % less time than A* at 35 % obstacles (Fig. 3)", measured, r <= 0.3 ? "confirmed" : r < 1 ? "not confirmed: faster, but far from 77 %" : "not confirmed: slower than A*"];
    } else time = ["77 % less time than A* at 35 % obstacles (Fig. 3)", "not measured: this run needs the rate 0.35 and both A* and improved strict", "—"];
    const d = row("improved-strict", 0.2);
    /** @type {[string, string, string]} */
    let dev;
    if (d && d.mean_deviation !== null) {
      const v = d.mean_deviation;
      const least = 2 / (0.000012 * d.maps);
      dev = ["deviation from the BFS optimum only 0.0012 % at 20 % (Fig. 4)", `mean deviation ${pct(v, 4)} at 20 % over the ${int(d.maps)} maps strict solved`,
        Math.abs(v - 0.000012) <= 0.000006 ? "confirmed" : v === 0
          ? `not confirmed: 0 here. On a 4-connected grid a longer path is at least 2 steps longer, so a mean of 0.0012 % over ${int(d.maps)} maps needs paths of about ${int(Math.round(least))} steps`
          : "not confirmed: a different deviation"];
    } else dev = ["deviation from the BFS optimum only 0.0012 % at 20 % (Fig. 4)", "not measured: this run needs the rate 0.2 and improved strict", "—"];
    const table = el("table", { class: "exp-claims", id: "exp-claims" }, [
      el("caption", { text: "The paper's numbers and this run" }),
      el("thead", {}, el("tr", {}, ["the paper says", "this run measured", "verdict"].map((h) => el("th", { scope: "col", text: h })))),
      el("tbody", {}, [time, dev].map(([c, m, v], i) => el("tr", { "data-claim": i === 0 ? "time" : "deviation" }, [el("td", { text: c }), el("td", { text: m }), el("td", { class: "verdict", text: v })]))),
    ]);
    items.push(table);
    return items;
  }

  /** @param {wasm_bindgen.ExperimentReport} report */
  showTable(report) {
    /** @type {[string, string, ((v: any) => string) | null][]} */
    const cols = [
      ["rate", "rate", (v) => `${Math.round(v * 1000) / 10} %`],
      ["algorithm", "algorithm", (v) => v],
      ["maps", "maps", int],
      ["success_rate", "success", (v) => `${(v * 100).toFixed(1)} %`],
      ["mean_expanded", "mean expanded", (v) => fmt(v, 1)],
      ["max_expanded", "max expanded", int],
      ["mean_time_us", "mean µs", (v) => fmt(v, 1)],
      ["time_ratio_vs_astar", "time vs A*", (v) => fmt(v, 3)],
      ["mean_deviation", "mean dev %", (v) => (v === null ? "—" : (v * 100).toFixed(4))],
      ["max_deviation", "max dev %", (v) => (v === null ? "—" : (v * 100).toFixed(3))],
      ["mean_filtered", "filtered", (v) => fmt(v, 1)],
      ["fired", "filter fired", null],
    ];
    const head = el("tr", {}, cols.map(([, t]) => el("th", { scope: "col", text: t })));
    const body = report.rows.filter((r) => r.maps > 0).map((r) => {
      const i = report.rows.indexOf(r);
      return el("tr", { "data-rate": r.rate, "data-algorithm": r.algorithm }, cols.map(([k, , f]) =>
        k === "fired"
          ? el("td", { text: `${report.details[i].filterFiredMaps} / ${r.maps}` })
          : el("td", { "data-key": k, text: f ? f(/** @type {Record<string, unknown>} */ (/** @type {unknown} */ (r))[k]) : "" })));
    });
    const table = el("table", { class: "exp-table" }, [
      el("caption", { text: "Per rate and algorithm (the CLI's JSON keys; deviations in percent)" }),
      el("thead", {}, head), el("tbody", {}, body),
    ]);
    this.q("exp-table").replaceChildren(table);
  }
}
