// The Experiment panel: the paper's §V experiment run in wasm (the same core runner as
// `cosine-astar experiment`), a map at a time between frames so the page never freezes,
// with progress, cancel, charts like the paper's Fig. 3 and 4, a table and a CSV download.
(function () {
  "use strict";
  const CA = window.CA;

  /** The algorithms offered, in the order of the CLI's rows; checked = the paper's line-up. */
  const ALGOS = [
    ["bfs", true], ["astar", true], ["cp-astar", true], ["improved-strict", true],
    ["improved-deferred", true], ["aco", true], ["dijkstra", false], ["improved-off", false],
  ];
  /** Time budget of one chunk (ms): at least one map, more while the budget lasts. */
  const CHUNK_MS = 16;

  CA.ExperimentPanel = class {
    constructor(root) {
      this.root = root;
      this.exp = null;
      this.running = false;
      this.report = null;
      this.status = "idle"; // idle | running | done | cancelled | error
      this.channel = new MessageChannel(); // a task per chunk, not throttled like setTimeout
      this.channel.port1.onmessage = () => this.chunk();
      this.build();
    }

    build() {
      const $ = (sel) => this.root.querySelector(sel);
      const algoBoxes = ALGOS.map(([a, on]) => CA.el("label", { class: "algo" }, [
        CA.el("input", { type: "checkbox", name: "exp-algo", value: a, checked: on }),
        " " + CA.SERIES[a].label,
      ]));
      this.root.append(
        CA.el("h2", { id: "exp-h", text: "Experiment (the paper's §V), run in this page" }),
        CA.el("p", { class: "help" }, [
          "Seeded random maps; every algorithm searches every map; BFS is the reference (a map BFS cannot solve is drawn again). ",
          "The same settings and seed give the same expansions, deviations and success rates as ",
          CA.el("code", { id: "exp-cli", text: "cosine-astar experiment" }),
          "; only the times differ (another machine, another clock).",
        ]),
        CA.el("form", { class: "exp-form", id: "exp-form", novalidate: true }, [
          field("Map side", CA.el("input", { type: "number", id: "exp-size", min: 2, max: 1024, step: 1, value: 80, inputmode: "numeric" }), "cells (the paper: 80)"),
          field("Obstacle rates", CA.el("input", { type: "text", id: "exp-rates", value: "0.10, 0.15, 0.20, 0.25, 0.30, 0.35" }), "comma-separated, each in [0, 1)"),
          field("Maps per rate", CA.el("input", { type: "number", id: "exp-maps", min: 1, max: 100000, step: 1, value: 10, inputmode: "numeric" }), "the paper: 100"),
          field("Seed", CA.el("input", { type: "number", id: "exp-seed", min: 0, step: 1, value: 1, inputmode: "numeric" })),
          field("Start / goal", select("exp-pairs", [["corners", "corners (0,0) → (N−1,N−1)"], ["random", "random, ≥ half the map apart"]]), ""),
          field("Tie-break", select("exp-tie", [["fifo", "FIFO (first in)"], ["lifo", "LIFO (last in)"], ["high-g", "high G first"], ["low-g", "low G first"]]), "among equal F, for every A* variant"),
          field("ω", CA.el("input", { type: "number", id: "exp-omega", min: 0, max: 1000, step: 0.1, value: 1 }), "H₁ = H − ω·cos θ"),
          field("c_min", CA.el("input", { type: "number", id: "exp-mincos", min: -1, max: 1, step: 0.05, value: 0.5 }), "0.5 = the paper's 60°"),
          CA.el("fieldset", { class: "exp-algos" }, [CA.el("legend", { text: "Algorithms" }), ...algoBoxes]),
          CA.el("div", { class: "button-row exp-buttons" }, [
            CA.el("button", { type: "submit", id: "exp-run", class: "primary", text: "Run experiment" }),
            CA.el("button", { type: "button", id: "exp-cancel", text: "Cancel", disabled: true }),
            CA.el("button", { type: "button", id: "exp-csv", text: "Download CSV", disabled: true }),
          ]),
        ]),
        CA.el("div", { class: "exp-progress", id: "exp-progress-box" }, [
          CA.el("progress", { id: "exp-progress", max: 1, value: 0, "aria-describedby": "exp-progress-text" }),
          CA.el("output", { id: "exp-progress-text", "aria-live": "polite", text: "Not run yet." }),
        ]),
        CA.el("p", { class: "exp-desc", id: "exp-desc" }),
        CA.el("div", { class: "exp-headline", id: "exp-headline", "aria-live": "polite" }),
        CA.el("div", { class: "exp-charts", id: "exp-charts" }),
        CA.el("div", { class: "exp-table-wrap", id: "exp-table" }),
      );
      $("#exp-form").addEventListener("submit", (e) => { e.preventDefault(); this.start(); });
      $("#exp-cancel").addEventListener("click", () => this.cancel());
      $("#exp-csv").addEventListener("click", () => this.downloadCsv());
      this.root.addEventListener("input", () => this.updateCli());
      this.updateCli();

      function field(label, input, help) {
        return CA.el("label", { class: "field" }, [CA.el("span", { text: label }), input, help ? CA.el("small", { class: "help", text: help }) : null]);
      }
      function select(id, options) {
        return CA.el("select", { id }, options.map(([v, t]) => CA.el("option", { value: v, text: t })));
      }
    }

    /** The settings as the core's ExperimentConfig; throws a readable Error on bad input. */
    config() {
      const $ = (id) => this.root.querySelector("#" + id);
      const int = (id, name) => {
        const v = Number($(id).value);
        if (!Number.isInteger(v)) throw new Error(`${name} must be a whole number, got “${$(id).value}”`);
        return v;
      };
      const num = (id, name) => {
        const v = Number($(id).value);
        if ($(id).value.trim() === "" || !Number.isFinite(v)) throw new Error(`${name} must be a number, got “${$(id).value}”`);
        return v;
      };
      const rates = $("exp-rates").value.split(/[,\s]+/).filter((s) => s !== "").map((s) => {
        const v = Number(s);
        if (!Number.isFinite(v)) throw new Error(`obstacle rates must be numbers, got “${s}”`);
        return v;
      });
      const algorithms = [...this.root.querySelectorAll('input[name="exp-algo"]:checked')].map((b) => b.value);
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
      this.root.querySelector("#exp-cli").textContent =
        `cosine-astar experiment --size ${c.size} --rates ${c.rates.join(",")} --maps ${c.maps} --seed ${c.seed} --pairs ${c.pairs}` +
        ` --algos ${c.algorithms.join(",") || "…"} --tie ${c.options.tie} --omega ${c.options.omega} --min-cos ${c.options.minCos}`;
    }

    start() {
      if (this.running) return;
      let exp;
      try {
        exp = new CA.wasm.Experiment(this.config());
      } catch (e) {
        this.setStatus("error", "Cannot run: " + CA.errText(e));
        CA.message("Experiment: " + CA.errText(e), "error", "experiment");
        return;
      }
      CA.clearMessage("experiment");
      if (this.exp) this.exp.free();
      this.exp = exp;
      this.report = null;
      this.running = true;
      this.t0 = performance.now();
      this.busyMs = 0;
      this.chunks = 0;
      this.maxChunkMs = 0;
      this.lastPaint = 0;
      this.root.querySelector("#exp-desc").textContent = exp.describe();
      this.setButtons();
      this.setStatus("running", `Running: 0 / ${exp.total} maps…`);
      this.schedule();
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
        this.setStatus("error", "The experiment stopped: " + CA.errText(e));
        return;
      }
      const dt = performance.now() - t0;
      this.busyMs += dt;
      this.chunks += 1;
      this.maxChunkMs = Math.max(this.maxChunkMs, dt);
      const exp = this.exp;
      if (exp.finished) {
        this.running = false;
        this.report = exp.report();
        this.elapsedMs = performance.now() - this.t0;
        this.setButtons();
        this.setStatus("done", `Done: ${CA.int(exp.total)} maps in ${(this.elapsedMs / 1000).toFixed(1)} s (${this.chunks} chunks, longest ${this.maxChunkMs.toFixed(0)} ms).`);
        this.show(this.report, false);
        return;
      }
      const el = performance.now() - this.t0;
      const left = (el / exp.done) * (exp.total - exp.done);
      this.setStatus("running", `Running: ${CA.int(exp.done)} / ${CA.int(exp.total)} maps, ${(el / 1000).toFixed(1)} s, about ${Math.ceil(left / 1000)} s left…`);
      if (performance.now() - this.lastPaint > 400) {
        this.lastPaint = performance.now();
        this.show(exp.report(), true);
      }
      this.schedule();
    }

    cancel() {
      if (!this.running) return;
      this.running = false;
      const exp = this.exp;
      this.report = exp.report();
      this.setButtons();
      this.setStatus("cancelled", `Cancelled after ${CA.int(exp.done)} of ${CA.int(exp.total)} maps: the rows below are partial.`);
      this.show(this.report, true);
    }

    setButtons() {
      const $ = (id) => this.root.querySelector("#" + id);
      $("exp-run").disabled = this.running;
      $("exp-cancel").disabled = !this.running;
      $("exp-csv").disabled = this.running || !this.report;
      for (const i of this.root.querySelectorAll("#exp-form input, #exp-form select")) i.disabled = this.running;
    }

    setStatus(status, text) {
      this.status = status;
      this.root.dataset.status = status;
      const p = this.root.querySelector("#exp-progress");
      if (this.exp) {
        p.max = this.exp.total;
        p.value = this.exp.done;
      }
      this.root.querySelector("#exp-progress-text").textContent = text;
    }

    downloadCsv() {
      if (!this.exp || !this.report) return;
      const partial = this.exp.finished ? "" : `# partial: ${this.exp.done} of ${this.exp.total} maps\n`;
      const text = `# ${this.exp.describe()}\n${partial}${this.exp.csv()}`;
      const url = URL.createObjectURL(new Blob([text], { type: "text/csv" }));
      const a = CA.el("a", { href: url, download: "cosine-astar-experiment.csv" });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 10000);
      this.csvText = text;
    }

    /** Headline, charts and table for a report (partial while running or after cancel). */
    show(report, partial) {
      const rows = report.rows;
      const rates = report.rates.filter((r) => r.maps > 0).map((r) => r.rate);
      const algos = [...new Set(rows.map((r) => r.algorithm))];
      const by = (a, key, scale) => rates.map((rate) => {
        const r = rows.find((x) => x.algorithm === a && x.rate === rate);
        const v = r && r.maps > 0 ? r[key] : null;
        return [rate, v === null || v === undefined ? null : v * (scale || 1)];
      });
      this.showHeadline(report, partial);
      const charts = this.root.querySelector("#exp-charts");
      if (!rates.length) {
        charts.replaceChildren();
        return;
      }
      const series = (key, scale, only) => algos.filter((a) => !only || only(a)).map((a) => ({ key: a, points: by(a, key, scale) }));
      const times = series("mean_time_us");
      const tv = times.flatMap((s) => s.points.map((p) => p[1])).filter((v) => v > 0);
      const spread = tv.length ? Math.max(...tv) / Math.min(...tv) : 1;
      const fig = (n, title, chart, note) => CA.el("figure", { class: "exp-chart", "data-chart": n }, [chart, CA.el("figcaption", { text: title }), note ? CA.el("small", { class: "help", text: note }) : null]);
      charts.replaceChildren(
        fig("time", "Like the paper's Fig. 3: time per search", CA.lineChart({ title: "Mean time per search", yLabel: "µs", unit: "", series: times, rates, log: spread > 30 }),
          "Clock: performance.now() (wall clock; coarsened to 0.1 ms in most browsers), each search repeated until its batch lasts ≥ 1 ms, fastest of 3 batches."),
        fig("deviation", "Like the paper's Fig. 4: path length above the BFS optimum", CA.lineChart({ title: "Mean deviation (L − L_BFS) / L_BFS", yLabel: "%", unit: " %", series: series("mean_deviation", 100), rates }),
          "Over the maps where the algorithm found a path."),
        fig("expanded", "Cells expanded (ACO: ant moves)", CA.lineChart({ title: "Mean expanded nodes", yLabel: "cells", series: series("mean_expanded"), rates, log: algos.includes("aco") })),
        fig("success", "Share of maps where a path was found (every map has one)", CA.lineChart({ title: "Success rate", yLabel: "%", unit: " %", series: series("success_rate", 100), rates, yMin: 0, yMax: 100 })),
        CA.chartLegend(algos),
      );
      this.showTable(report);
    }

    /** What the filter did, said first: how often it fired and what strict cost in success. */
    showHeadline(report, partial) {
      const box = this.root.querySelector("#exp-headline");
      const rows = report.rows;
      const idx = (a) => rows.map((r, i) => [r, i]).filter(([r]) => r.algorithm === a);
      const strict = idx("improved-strict"), astar = idx("astar");
      const items = [];
      const filterRows = strict.length ? strict : idx("improved-deferred");
      if (filterRows.length) {
        const maps = filterRows.reduce((s, [r]) => s + r.maps, 0);
        const fired = filterRows.reduce((s, [, i]) => s + report.details[i].filterFiredMaps, 0);
        const name = CA.SERIES[filterRows[0][0].algorithm].label;
        const perRate = filterRows.filter(([r]) => r.maps > 0).map(([r, i]) => `${Math.round(r.rate * 100)} %: ${report.details[i].filterFiredMaps}/${r.maps}`).join(", ");
        items.push(CA.el("p", { class: "exp-fired", "data-fired": fired, "data-maps": maps }, [
          CA.el("strong", { text: `The cosine filter fired on ${CA.int(fired)} of ${CA.int(maps)} maps (${maps ? Math.round((100 * fired) / maps) : 0} %)` }),
          ` for ${name} (${perRate}).` + (fired === 0 ? " It never rejected a cell: here improved A* differs from A* only through H₁ and its tie-breaking." : ""),
        ]));
      }
      if (strict.length && astar.length) {
        const sMaps = strict.reduce((s, [r]) => s + r.maps, 0);
        const sFound = strict.reduce((s, [, i]) => s + report.details[i].found, 0);
        const aMaps = astar.reduce((s, [r]) => s + r.maps, 0);
        const aFound = astar.reduce((s, [, i]) => s + report.details[i].found, 0);
        const pct = (f, m) => (m ? ((100 * f) / m).toFixed(1) : "—");
        const lost = aFound - sFound;
        items.push(CA.el("p", { class: "exp-success" + (lost > 0 ? " bad" : "") }, [
          CA.el("strong", { text: `Success: strict improved A* ${pct(sFound, sMaps)} %, A* ${pct(aFound, aMaps)} %` }),
          lost > 0
            ? ` — the strict filter missed the path on ${CA.int(lost)} map${lost === 1 ? "" : "s"} where one exists (the paper's filter makes the search incomplete; “deferred” does not).`
            : " — strict lost no path on these maps.",
        ]));
      }
      const redraws = report.rates.filter((r) => r.maps > 0).map((r) => `${Math.round(r.rate * 100)} %: ${r.redraws}`).join(", ");
      if (redraws) items.push(CA.el("p", { class: "help", text: `Maps drawn again because BFS could not reach the goal — ${redraws}.` + (partial ? " (Partial results.)" : "") }));
      box.replaceChildren(...items);
    }

    showTable(report) {
      const cols = [
        ["rate", "rate", (v) => `${Math.round(v * 1000) / 10} %`],
        ["algorithm", "algorithm", (v) => v],
        ["maps", "maps", CA.int],
        ["success_rate", "success", (v) => `${(v * 100).toFixed(1)} %`],
        ["mean_expanded", "mean expanded", (v) => CA.fmt(v, 1)],
        ["max_expanded", "max expanded", CA.int],
        ["mean_time_us", "mean µs", (v) => CA.fmt(v, 1)],
        ["time_ratio_vs_astar", "time vs A*", (v) => CA.fmt(v, 3)],
        ["mean_deviation", "mean dev %", (v) => (v === null ? "—" : (v * 100).toFixed(4))],
        ["max_deviation", "max dev %", (v) => (v === null ? "—" : (v * 100).toFixed(3))],
        ["mean_filtered", "filtered", (v) => CA.fmt(v, 1)],
        ["fired", "filter fired", null],
      ];
      const head = CA.el("tr", {}, cols.map(([, t]) => CA.el("th", { scope: "col", text: t })));
      const body = report.rows.filter((r) => r.maps > 0).map((r) => {
        const i = report.rows.indexOf(r);
        return CA.el("tr", { "data-rate": r.rate, "data-algorithm": r.algorithm }, cols.map(([k, , f]) =>
          k === "fired"
            ? CA.el("td", { text: `${report.details[i].filterFiredMaps} / ${r.maps}` })
            : CA.el("td", { "data-key": k, text: f(r[k]) })));
      });
      const table = CA.el("table", { class: "exp-table" }, [
        CA.el("caption", { text: "Per rate and algorithm (the CLI's JSON keys; deviations in percent)" }),
        CA.el("thead", {}, head), CA.el("tbody", {}, body),
      ]);
      this.root.querySelector("#exp-table").replaceChildren(table);
    }
  };
})();
