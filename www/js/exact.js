// The "Exact (MILP)" pane: the paper's §III-B model solved by microlp in wasm, in a worker so
// the page keeps painting through a solve of seconds. The worker is started from a Blob made
// of wasm-bindgen's glue source (carried as text by pkg/cosine_astar_wasm.js) and this file's
// worker function, and is handed the wasm bytes: no URL to fetch, so it works on file:// too.
// If a worker cannot start, the solve runs on the page's thread after the "solving" state has
// been painted, and the pane says that the page pauses.
(function () {
  "use strict";
  const CA = window.CA;

  /** Runs inside the worker (its source is sent as text): solve requests → results. */
  function workerMain() {
    /* global wasm_bindgen */
    self.onmessage = function (e) {
      const m = e.data;
      if (m.type === "init") {
        try {
          wasm_bindgen.initSync({ module: m.bytes });
          self.postMessage({ type: "ready" });
        } catch (err) {
          self.postMessage({ type: "fatal", message: String((err && err.message) || err) });
        }
        return;
      }
      if (m.type !== "solve") return;
      let grid = null, s = null;
      try {
        grid = wasm_bindgen.Grid.fromMap(m.map);
        s = new wasm_bindgen.Search(grid, m.start[0], m.start[1], m.goal[0], m.goal[1], { algorithm: "milp", neighborhood: m.neighborhood });
        self.postMessage({ type: "model", id: m.id, info: s.milp() });
        const t0 = performance.now();
        const r = s.run();
        const ms = performance.now() - t0;
        self.postMessage({ type: "done", id: m.id, found: r.found, length: r.length, path: Array.from(s.path()), info: s.milp(), ms });
      } catch (err) {
        self.postMessage({ type: "error", id: m.id, message: String((err && err.message) || err) });
      } finally {
        if (s) s.free();
        if (grid) grid.free();
      }
    };
  }

  /** Solves one request on this thread (the fallback), with the same messages as the worker. */
  function solveHere(m, post) {
    let grid = null, s = null;
    try {
      grid = CA.wasm.Grid.fromMap(m.map);
      s = new CA.wasm.Search(grid, m.start[0], m.start[1], m.goal[0], m.goal[1], { algorithm: "milp", neighborhood: m.neighborhood });
      post({ type: "model", id: m.id, info: s.milp() });
      const t0 = performance.now();
      const r = s.run();
      const ms = performance.now() - t0;
      post({ type: "done", id: m.id, found: r.found, length: r.length, path: Array.from(s.path()), info: s.milp(), ms });
    } catch (err) {
      post({ type: "error", id: m.id, message: CA.errText(err) });
    } finally {
      if (s) s.free();
      if (grid) grid.free();
    }
  }

  CA.ExactPanel = class {
    /** root: the panel element; app: for the map, the panes and the optimum. */
    constructor(root, app) {
      this.root = root;
      this.app = app;
      this.worker = null;
      this.mode = null; // "worker" | "main thread"
      this.nextId = 1;
      this.job = null; // { id, t0, key, neighborhood }
      this.result = null; // { key, neighborhood, found, length, path, info, ms }
      this.state = "idle"; // idle | solving | done | error | stale
      this.build();
    }

    build() {
      this.root.append(
        CA.el("h2", { id: "exact-h", text: "Exact (MILP)" }),
        CA.el("p", { class: "help", text: "The paper's exact model (§III-B): one 0/1 variable per move between adjacent free cells, flow conservation at every free cell, minimise the path cost. Solved by the microlp simplex in WebAssembly; up to 80 × 80 cells." }),
        CA.el("label", { class: "field inline" }, [CA.el("span", { text: "Neighbourhood" }),
          CA.el("select", { id: "exact-nb" }, [CA.el("option", { value: 4, text: "4-connected" }), CA.el("option", { value: 8, text: "8-connected" })])]),
        CA.el("div", { class: "button-row" }, [
          CA.el("button", { type: "button", id: "exact-solve", class: "primary", text: "Solve exactly" }),
          CA.el("button", { type: "button", id: "exact-cancel", text: "Cancel", disabled: true }),
        ]),
        CA.el("label", { class: "toggle" }, [CA.el("input", { type: "checkbox", id: "exact-show", checked: true }), " Draw its path on the maps (dashed)"]),
        CA.el("p", { class: "exact-status", id: "exact-status", "aria-live": "polite", text: "Not solved yet." }),
        CA.el("dl", { class: "exact-facts", id: "exact-facts" }),
        CA.el("p", { class: "help", id: "exact-mode" }),
      );
      this.$("exact-solve").addEventListener("click", () => this.solve());
      this.$("exact-cancel").addEventListener("click", () => this.cancel());
      this.$("exact-show").addEventListener("change", () => this.app.requestDraw());
    }

    $(id) { return this.root.querySelector("#" + id); }

    /** Starts the worker once; false (and the fallback mode) if this browser refuses. */
    ensureWorker() {
      if (this.mode === "main thread") return false;
      if (this.worker) return true;
      try {
        if (typeof Worker === "undefined" || typeof window.COSINE_ASTAR_GLUE_JS !== "string") throw new Error("no worker source");
        const src = window.COSINE_ASTAR_GLUE_JS + "\n;(" + workerMain.toString() + ")();\n";
        const url = URL.createObjectURL(new Blob([src], { type: "text/javascript" }));
        this.worker = new Worker(url);
        URL.revokeObjectURL(url);
        const bytes = window.cosineAstarWasmBytes();
        this.worker.postMessage({ type: "init", bytes }, [bytes.buffer]);
        this.worker.onmessage = (e) => this.onMessage(e.data);
        this.worker.onerror = (e) => {
          e.preventDefault();
          this.workerFailed("the worker stopped: " + (e.message || "error"));
        };
        this.mode = "worker";
        this.$("exact-mode").textContent = "Solved in a background worker: the page stays responsive while microlp works.";
        return true;
      } catch (e) {
        this.workerFailed(CA.errText(e));
        return false;
      }
    }

    workerFailed(why) {
      if (this.worker) this.worker.terminate();
      this.worker = null;
      this.mode = "main thread";
      this.workerError = why;
      this.$("exact-mode").textContent = `No background worker here (${why}): the solve runs on the page's thread, so the page pauses until it ends.`;
      // A job the worker did not finish is redone here.
      if (this.job && this.state === "solving") {
        const m = this.job.request;
        this.runHere(m);
      }
    }

    /** A key for the map as it is now: a result is only shown for the map it was solved on. */
    mapKey(nb) {
      const m = this.app.model;
      return `${nb}|${m.start.x},${m.start.y}|${m.goal.x},${m.goal.y}|${m.toText()}`;
    }

    solve() {
      const m = this.app.model;
      if (!m.grid) return;
      const nb = Number(this.$("exact-nb").value);
      // The model is built here first (cheap): its size, and any error such as a map too big.
      let info;
      try {
        const s = new CA.wasm.Search(m.grid, m.start.x, m.start.y, m.goal.x, m.goal.y, { algorithm: "milp", neighborhood: nb });
        info = s.milp();
        s.free();
      } catch (e) {
        this.cancel(true);
        this.result = null;
        this.setState("error", "Cannot solve exactly: " + CA.errText(e) + (m.width * m.height > 6400 ? ". Make the map smaller (Map panel), e.g. 80 × 80." : ""));
        this.$("exact-facts").replaceChildren();
        this.app.requestDraw();
        return;
      }
      this.cancel(true);
      const request = { type: "solve", id: this.nextId++, map: m.toText(), start: [m.start.x, m.start.y], goal: [m.goal.x, m.goal.y], neighborhood: nb };
      this.job = { id: request.id, t0: performance.now(), key: this.mapKey(nb), neighborhood: nb, request, info };
      this.result = null;
      this.showFacts(info, null);
      this.setState("solving", `Solving… (${CA.int(info.variables)} variables, ${CA.int(info.constraints)} constraints)`);
      this.$("exact-cancel").disabled = false;
      this.tick();
      if (this.ensureWorker()) this.worker.postMessage(request);
      else this.runHere(request);
      this.app.requestDraw();
    }

    /** The fallback: paint the solving state first (two frames), then block for the solve. */
    runHere(request) {
      requestAnimationFrame(() => requestAnimationFrame(() => {
        if (!this.job || this.job.id !== request.id) return;
        solveHere(request, (msg) => this.onMessage(msg));
      }));
    }

    /** Elapsed time while solving, repainted every frame (also shows the page is alive). */
    tick() {
      if (this.state !== "solving" || !this.job) return;
      const s = (performance.now() - this.job.t0) / 1000;
      const el = this.$("exact-status");
      el.dataset.elapsed = s.toFixed(1);
      el.textContent = `Solving… ${s.toFixed(1)} s (${CA.int(this.job.info.variables)} variables, ${CA.int(this.job.info.constraints)} constraints)`;
      requestAnimationFrame(() => this.tick());
    }

    cancel(silent) {
      if (this.state !== "solving") return;
      this.job = null;
      // A solve cannot be interrupted inside microlp: stop the worker, start a fresh one next time.
      if (this.worker) {
        this.worker.terminate();
        this.worker = null;
        this.mode = null;
      }
      this.$("exact-cancel").disabled = true;
      if (!silent) this.setState("idle", "Cancelled.");
    }

    onMessage(msg) {
      if (msg.type === "ready") return;
      if (msg.type === "fatal") {
        this.workerFailed(msg.message);
        return;
      }
      if (!this.job || msg.id !== this.job.id) return; // an old request
      if (msg.type === "model") {
        this.showFacts(msg.info, null);
        return;
      }
      const job = this.job;
      this.job = null;
      this.$("exact-cancel").disabled = true;
      if (msg.type === "error") {
        this.setState("error", "The exact solve failed: " + msg.message);
        return;
      }
      this.result = { key: job.key, neighborhood: job.neighborhood, found: msg.found, length: msg.length, path: msg.path, info: msg.info, ms: msg.ms, wallMs: performance.now() - job.t0 };
      this.showFacts(msg.info, this.result);
      const st = msg.info.status;
      const text = msg.found
        ? `Optimal path: length ${CA.fmt(msg.length, 3)}, solved in ${(msg.ms / 1000).toFixed(2)} s.`
        : st === "infeasible"
          ? `No path: the model is infeasible (solved in ${(msg.ms / 1000).toFixed(2)} s).`
          : `The solver failed: ${msg.info.message || st}. This is not a proof that no path exists.`;
      this.setState("done", text);
      this.app.requestDraw();
    }

    setState(state, text) {
      this.state = state;
      this.root.dataset.state = state;
      const el = this.$("exact-status");
      el.textContent = text;
      el.classList.toggle("bad", state === "error");
    }

    showFacts(info, r) {
      const rows = [
        ["variables", CA.int(info.variables), "p_ij: ordered pairs of adjacent free cells"],
        ["constraints", CA.int(info.constraints), "flow conservation: one per free cell"],
      ];
      if (r) {
        rows.push(["solve time", `${(r.ms / 1000).toFixed(2)} s`, `in the ${this.mode === "worker" ? "worker" : "page"}, performance.now()`]);
        rows.push(["simplex pivots", CA.int(info.lpIterations), `branch & bound nodes: ${info.nodes} (the LP is integral)`]);
        rows.push(["length", r.found ? CA.fmt(r.length, 3) : "no path", this.compareText(r)]);
      }
      this.$("exact-facts").replaceChildren(...rows.flatMap(([k, v, note]) => [
        CA.el("dt", { text: k }),
        CA.el("dd", { "data-fact": k }, [v, note ? CA.el("small", { class: "help", text: " " + note }) : null]),
      ]));
    }

    /** How the exact length compares with the optimum and with what each pane found. */
    compareText(r) {
      if (!r.found) return "";
      const parts = [];
      const ref = this.app.refs && this.app.refs[r.neighborhood];
      if (ref && ref.found) parts.push(Math.abs(ref.length - r.length) < 1e-9 ? `= ${ref.name} ${CA.fmt(ref.length, 3)}` : `${ref.name}: ${CA.fmt(ref.length, 3)}`);
      for (const p of this.app.activePanes()) {
        if (p.finished && p.finalFound && Number(p.opts.neighborhood) === r.neighborhood) {
          const d = p.finalLength - r.length;
          parts.push(`pane ${p.letter}: ${CA.fmt(p.finalLength, 3)}${Math.abs(d) < 1e-9 ? "" : ` (+${((100 * d) / r.length).toFixed(1)} %)`}`);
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
        this.$("exact-facts").replaceChildren();
      }
    }

    /** The exact path (cell ids) to draw over the panes, or null. */
    overlayPath() {
      const r = this.result;
      if (!r || !r.found || !this.$("exact-show").checked) return null;
      return r.path;
    }
  };
})();
