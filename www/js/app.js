// Wiring: the map model, two panes, the shared timeline, the editor, the "why" panels,
// persistence and the keyboard. Everything heavy happens in wasm; this file only decides
// what to rebuild and when to redraw (at most once per animation frame).
(function () {
  "use strict";
  const CA = window.CA;
  const $ = (id) => document.getElementById(id);

  /** Large type (projector mode): rem-based sizes follow the root font size. */
  function setLarge(on) {
    document.documentElement.classList.toggle("large", on);
    document.body.classList.toggle("large", on);
  }

  const DEFAULT_MAP = { width: 48, height: 48, rate: 0.2, seed: 1 };

  function start() {
    try {
      CA.loadWasm();
    } catch (e) {
      CA.message("The planner could not start: " + CA.errText(e), "error", "wasm");
      document.body.classList.add("no-wasm");
      return;
    }
    CA.app = new App();
  }

  class App {
    constructor() {
      this.model = new CA.MapModel();
      this.panes = [new CA.Pane(0, $("pane-0")), new CA.Pane(1, $("pane-1"))];
      this.controls = this.panes.map((p, i) => new CA.PlannerControls($(`planner-${i}`), i, (opts) => this.setPaneOptions(i, opts)));
      this.compare = true;
      this.showCone = true;
      this.hover = null;
      this.refs = {};
      this.drawPending = false;
      this.rebuildPending = false;
      this.timeline = new CA.Timeline(() => this.activePanes(), () => this.requestDraw());
      this.editor = new CA.Editor(this.model, () => document.querySelector('input[name="tool"]:checked').value, (c, e) => this.setHover(c, e));
      for (const p of this.panes) this.editor.attach(p.canvas, p.renderer);
      this.inspector = new CA.Inspector($("inspector-body"));
      this.pseudo = new CA.Pseudocode($("pseudo-code"), $("pseudo-note"));
      CA.buildLegend($("legend"));
      CA.buildLessons($("lessons-panel"), (l) => this.applyLesson(l));
      $("version").textContent = "v" + CA.wasm.version();

      this.exact = new CA.ExactPanel($("exact"), this);
      this.experiment = new CA.ExperimentPanel($("experiment"));
      this.model.onChange((kind) => this.mapChanged(kind));
      this.wireMapPanel();
      this.wirePlayback();
      this.wireWhy();
      this.wireKeyboard();
      this.wireLayout();
      this.restore();
    }

    activePanes() { return this.compare ? this.panes : [this.panes[0]]; }

    // --- start-up: link > saved > default --------------------------------------------------
    restore() {
      const saved = CA.loadSaved();
      let link = { panes: [null, null] };
      try {
        link = CA.decodeHash(location.hash);
      } catch (e) {
        CA.message(CA.errText(e) + " — the rest of the link is ignored.", "error", "hash");
      }
      const s = saved || {};
      this.compare = link.compare !== undefined ? link.compare : s.compare !== undefined ? !!s.compare : true;
      this.showCone = s.showCone !== undefined ? !!s.showCone : true;
      $("compare").checked = this.compare;
      $("show-cone").checked = this.showCone;
      $("large-type").checked = !!s.largeType;
      setLarge(!!s.largeType);
      if (s.tool) {
        const r = document.querySelector(`input[name="tool"][value="${s.tool}"]`);
        if (r) r.checked = true;
      }
      if (s.stepUnit === "expand" || s.stepUnit === "event") $("pb-unit").value = s.stepUnit;
      const speed = Number.isFinite(s.speed) ? s.speed : CA.sliderToSpeed(Number($("pb-speed").value));
      this.timeline.speed = speed;
      $("pb-speed").value = CA.speedToSlider(speed);
      this.panes.forEach((p, i) => {
        const opts = link.panes[i] || (s.panes && s.panes[i] && CA.PLANNERS[s.panes[i].algorithm] ? { ...CA.defaultOptions(s.panes[i].algorithm), ...s.panes[i] } : p.opts);
        p.setOptions(opts);
        this.controls[i].set(opts);
      });
      this.applyCompare();

      this.timeline.t = Infinity; // open at the end of the search: both areas visible at once
      let done = false;
      if (link.random) {
        const r = link.random;
        done = !!CA.guard("Link", () => {
          this.model.random(r.width, r.height, r.rate, r.seed, r.keep || undefined);
          if (r.start && !this.model.isStart(r.start.x, r.start.y)) this.model.moveEndpoint("start", r.start.x, r.start.y);
          if (r.goal && !this.model.isGoal(r.goal.x, r.goal.y)) this.model.moveEndpoint("goal", r.goal.x, r.goal.y);
          return true;
        }, "hash");
      }
      if (!done && s.map && s.map.text) {
        done = !!CA.guard("Saved map", () => {
          this.model.loadText(s.map.text, s.map.source && s.map.source.name);
          const st = s.map.start, go = s.map.goal;
          if (st && go) {
            // Goal first if the saved start sits where the current goal is, and so on.
            const order = this.model.isGoal(st.x, st.y) ? ["goal", "start"] : ["start", "goal"];
            for (const w of order) {
              const p = w === "start" ? st : go;
              if (!(w === "start" ? this.model.isStart(p.x, p.y) : this.model.isGoal(p.x, p.y))) this.model.moveEndpoint(w, p.x, p.y);
            }
          }
          if (s.map.source) this.model.source = s.map.source;
          return true;
        }, "saved");
      }
      if (!done) {
        const d = s.random || DEFAULT_MAP;
        CA.guard("Default map", () => this.model.random(d.width, d.height, d.rate, d.seed));
      }
      this.fillMapForm();
      this.rebuildNow();
    }

    // --- the map ---------------------------------------------------------------------------
    mapChanged(kind) {
      this.exact.mapChanged();
      this.requestRebuild();
      this.fillEndpointFields();
      this.showMapInfo();
      if (kind === "grid") {
        this.fillMapForm();
        this.layoutSoon();
      }
      this.persistSoon();
    }

    fillMapForm() {
      const src = this.model.source;
      $("map-width").value = this.model.width;
      $("map-height").value = this.model.height;
      if (src && src.kind === "random") {
        $("map-rate").value = src.rate;
        $("map-seed").value = src.seed;
      }
    }

    fillEndpointFields() {
      const m = this.model;
      $("start-xy").value = `${m.start.x}, ${m.start.y}`;
      $("goal-xy").value = `${m.goal.x}, ${m.goal.y}`;
      $("start-xy").removeAttribute("aria-invalid");
      $("goal-xy").removeAttribute("aria-invalid");
    }

    showMapInfo() {
      const m = this.model, g = m.grid;
      if (!g) return;
      const walls = g.blockedCount();
      const src = m.source || {};
      const from = src.kind === "random" ? `random, seed ${src.seed}` : src.kind === "file" ? `from ${src.name}` : "edited";
      $("map-info").textContent = `${m.width} × ${m.height} · ${CA.int(walls)} walls (${((100 * walls) / (m.width * m.height)).toFixed(1)} %) · ${from}`;
    }

    wireMapPanel() {
      const fields = ["map-width", "map-height", "map-rate", "map-seed"];
      const newMap = () => {
        for (const f of fields) $(f).removeAttribute("aria-invalid");
        const w = Number($("map-width").value), h = Number($("map-height").value);
        const rate = Number($("map-rate").value), seed = Number($("map-seed").value);
        const bad = (id, text) => {
          $(id).setAttribute("aria-invalid", "true");
          CA.message(text + " The current map is kept.", "error", "random");
        };
        if ($("map-width").value === "" || !Number.isInteger(w) || w < 2 || w > CA.MAX_PAGE_SIDE) return bad("map-width", `Width must be a whole number from 2 to ${CA.MAX_PAGE_SIDE}.`);
        if ($("map-height").value === "" || !Number.isInteger(h) || h < 2 || h > CA.MAX_PAGE_SIDE) return bad("map-height", `Height must be a whole number from 2 to ${CA.MAX_PAGE_SIDE}.`);
        if ($("map-rate").value === "" || !(rate >= 0 && rate <= 0.9)) return bad("map-rate", "The obstacle rate must be a number from 0 to 0.9.");
        if ($("map-seed").value === "" || !Number.isInteger(seed) || seed < 0) return bad("map-seed", "The seed must be a whole number ≥ 0.");
        CA.guard("New map", () => this.model.random(w, h, rate, seed), "random");
      };
      $("random-form").addEventListener("submit", (e) => {
        e.preventDefault();
        newMap();
      });
      $("next-seed").addEventListener("click", () => {
        $("map-seed").value = (Number($("map-seed").value) || 0) + 1;
        newMap();
      });
      $("clear-walls").addEventListener("click", () => CA.guard("Clear", () => this.model.clearWalls()));
      for (const which of ["start", "goal"]) {
        const input = $(which + "-xy");
        const apply = () => {
          const p = CA.parseXY(input.value);
          const cur = this.model[which];
          if (p && p.x === cur.x && p.y === cur.y) return;
          if (!p) {
            input.setAttribute("aria-invalid", "true");
            CA.message(`${which === "start" ? "Start" : "Goal"}: write the cell as “x, y” (e.g. 3, 7). It stays at (${cur.x}, ${cur.y}).`, "error", "endpoint");
            return;
          }
          try {
            this.model.moveEndpoint(which, p.x, p.y);
            CA.clearMessage("endpoint");
          } catch (e) {
            input.setAttribute("aria-invalid", "true");
            CA.message(`${CA.errText(e)}; it stays at (${cur.x}, ${cur.y}).`, "error", "endpoint");
          }
        };
        input.addEventListener("change", apply);
        input.addEventListener("keydown", (e) => { if (e.key === "Enter") { e.preventDefault(); apply(); } });
      }
      // Load: FileReader works on file:// too.
      const file = $("load-map");
      $("load-map-label").addEventListener("keydown", (e) => {
        if (e.key === "Enter" || e.key === " ") { e.preventDefault(); file.click(); }
      });
      file.addEventListener("change", () => {
        const f = file.files && file.files[0];
        file.value = "";
        if (f) this.loadFile(f);
      });
      $("save-map").addEventListener("click", () => this.saveFile());
    }

    /** Reads a .map file; a malformed one is reported and the current map stays. */
    loadFile(f) {
      if (f.size > 20 * 1024 * 1024) {
        CA.message(`Could not load ${f.name}: the file is ${(f.size / 1048576).toFixed(1)} MB; maps up to ${CA.MAX_PAGE_SIDE}×${CA.MAX_PAGE_SIDE} are a few MB at most. The current map is kept.`, "error", "load");
        return;
      }
      const reader = new FileReader();
      reader.onerror = () => CA.message(`Could not read ${f.name}: ${reader.error}. The current map is kept.`, "error", "load");
      reader.onload = () => {
        try {
          const note = this.model.loadText(String(reader.result), f.name);
          CA.clearMessage("load");
          CA.message(`Loaded ${f.name} (${this.model.width} × ${this.model.height})${note ? "; " + note : ""}.`, note ? "warning" : "info", "load");
        } catch (e) {
          CA.message(`Could not load ${f.name}: ${CA.errText(e)}. The current map is kept.`, "error", "load");
        }
      };
      reader.readAsText(f);
    }

    saveFile() {
      const text = this.model.toText();
      const src = this.model.source || {};
      const name = src.kind === "random" ? `random-${src.width}x${src.height}-${src.rate}-seed${src.seed}.map` : src.kind === "file" ? src.name.replace(/(\.map)?$/, ".map") : "drawn.map";
      const url = URL.createObjectURL(new Blob([text], { type: "text/plain" }));
      const a = CA.el("a", { href: url, download: name });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 5000);
      CA.message(`Saved ${name} (start and goal are not part of the .map format: they are ${this.model.start.x},${this.model.start.y} and ${this.model.goal.x},${this.model.goal.y}).`, "info", "save");
    }

    /** Puts a lesson on screen: its map, its planners, side by side, at event 0. */
    applyLesson(l) {
      CA.guard(`Lesson “${l.title}”`, () => {
        this.compare = true;
        $("compare").checked = true;
        this.applyCompare();
        this.panes.forEach((p, i) => {
          const opts = { ...CA.defaultOptions(l.panes[i].algorithm), ...l.panes[i] };
          p.setOptions(opts);
          this.controls[i].set(opts);
        });
        if (l.random) {
          const r = l.random;
          const ep = l.start && l.goal ? { start: l.start, goal: l.goal } : undefined;
          this.model.random(r.width, r.height, r.rate, r.seed, ep);
        } else {
          this.model.loadText(l.map(), `lesson-${l.id}.map`);
          for (const w of this.model.isGoal(l.start.x, l.start.y) ? ["goal", "start"] : ["start", "goal"]) {
            const p = l[w];
            if (!(this.model[w].x === p.x && this.model[w].y === p.y)) this.model.moveEndpoint(w, p.x, p.y);
          }
        }
        this.timeline.pause();
        this.timeline.t = 0;
        this.rebuildNow();
        this.persistSoon();
        CA.message(`${l.title}: ${l.explain} Press Play (Space).`, "info", "lesson");
      }, "lesson");
    }

    // --- planners --------------------------------------------------------------------------
    setPaneOptions(i, opts) {
      this.panes[i].setOptions(opts);
      this.requestRebuild();
      this.persistSoon();
    }

    applyCompare() {
      document.body.classList.toggle("single", !this.compare);
      $("pane-1").hidden = !this.compare;
      $("planner-1").hidden = !this.compare;
      const sel = $("pseudo-pane");
      const keep = sel.value;
      sel.replaceChildren(...this.activePanes().map((p) => CA.el("option", { value: p.index, text: `pane ${p.letter}` })));
      sel.value = this.compare ? keep || "1" : "0";
      if (!sel.value) sel.value = this.compare ? "1" : "0";
      this.layoutSoon();
    }

    requestRebuild() {
      if (this.rebuildPending) return;
      this.rebuildPending = true;
      requestAnimationFrame(() => { if (this.rebuildPending) this.rebuildNow(); });
    }

    /** Rebuilds every active search (and the optimum) on the current map; keeps the time. */
    rebuildNow() {
      this.rebuildPending = false;
      if (!this.model.grid) return;
      const t0 = performance.now();
      const wasAtEnd = this.timeline.t >= this.timeline.total;
      this.refs = {};
      for (const p of this.activePanes()) {
        const nb = Number(p.opts.neighborhood);
        if (!this.refs[nb]) this.refs[nb] = this.reference(nb);
        const err = p.build(this.model);
        if (err) CA.message(`Pane ${p.letter} (${CA.PLANNERS[p.opts.algorithm].label}) cannot run: ${err}`, "error", "pane-" + p.index);
        else CA.clearMessage("pane-" + p.index);
      }
      if (!this.compare) this.panes[1].dispose();
      this.rebuildMs = performance.now() - t0;
      if (wasAtEnd) this.timeline.t = this.timeline.total;
      this.timeline.rebuilt();
      this.updateHash();
    }

    /** The optimum for a neighbourhood: BFS on 4-grids, Dijkstra on 8-grids. */
    reference(nb) {
      const opts = CA.referenceOptions(nb);
      const name = opts.algorithm === "bfs" ? "BFS" : "Dijkstra";
      try {
        const s = new CA.wasm.Search(this.model.grid, this.model.start.x, this.model.start.y, this.model.goal.x, this.model.goal.y, opts);
        const r = s.run();
        s.free();
        return { found: !!r.found, length: r.found ? r.length : null, name };
      } catch (e) {
        return { found: false, length: null, name, error: CA.errText(e) };
      }
    }

    // --- drawing ---------------------------------------------------------------------------
    requestDraw() {
      if (this.drawPending) return;
      this.drawPending = true;
      requestAnimationFrame(() => this.drawNow());
    }

    drawNow() {
      this.drawPending = false;
      const m = this.model;
      if (!m.grid) return;
      const view = { model: m, showCone: this.showCone, hover: this.hover, exact: this.exact.overlayPath() };
      for (const p of this.activePanes()) {
        p.draw(view);
        p.updateCounters(this.refs[Number(p.opts.neighborhood)]);
      }
      this.placeTips();
      this.updateCompareLine();
      this.updatePlayback();
      this.updateWhy();
      this.updateDebug();
    }

    updatePlayback() {
      const tl = this.timeline;
      const total = tl.total;
      const scrub = $("pb-scrub");
      scrub.max = total;
      scrub.value = tl.t;
      scrub.setAttribute("aria-valuetext", `event ${tl.t} of ${total}`);
      $("pb-pos").textContent = `event ${CA.int(tl.t)} / ${CA.int(total)}`;
      const play = $("pb-play");
      const mode = tl.playing ? "pause" : tl.atEnd ? "replay" : "play";
      if (play.dataset.mode !== mode) {
        play.dataset.mode = mode;
        const d = mode === "pause" ? "M3 2h4v12H3z M9 2h4v12H9z" : "M4 2v12l10-6z";
        play.innerHTML = `<svg class="icon" viewBox="0 0 16 16" aria-hidden="true" focusable="false"><path d="${d}"/></svg><span>${mode === "pause" ? "Pause" : mode === "replay" ? "Replay" : "Play"}</span>`;
      }
      play.setAttribute("aria-label", tl.playing ? "Pause" : "Play");
      play.setAttribute("aria-pressed", tl.playing ? "true" : "false");
      $("pb-back").disabled = tl.t === 0;
      $("pb-reset").disabled = tl.t === 0;
      $("pb-step").disabled = tl.atEnd;
      $("pb-end").disabled = tl.atEnd;
    }

    /** One sentence comparing B with A at this moment of the timeline. */
    updateCompareLine() {
      const el = $("compare-line");
      const [a, b] = this.panes;
      if (!this.compare || !a.search || !b.search) {
        el.textContent = "";
        el.hidden = true;
        return;
      }
      el.hidden = false;
      const ca = a.search.counters(), cb = b.search.counters();
      const pct = (x, y) => (y > 0 ? Math.round((100 * (x - y)) / y) : 0);
      const d = pct(cb.expanded, ca.expanded);
      const done = a.finished && b.finished;
      const parts = [`${done ? "" : "So far "}B expanded <strong>${CA.int(cb.expanded)}</strong> cells, A <strong>${CA.int(ca.expanded)}</strong>` +
        (ca.expanded ? ` (${d === 0 ? "the same" : (d < 0 ? "−" : "+") + Math.abs(d) + " %"})` : "")];
      if (done) {
        if (a.finalFound && b.finalFound) {
          const dl = b.finalLength - a.finalLength;
          parts.push(Math.abs(dl) < 1e-9 ? "same path length" : `B's path is ${dl > 0 ? "longer" : "shorter"} by ${CA.fmt(Math.abs(dl), 2)}`);
        } else if (a.finalFound !== b.finalFound) {
          parts.push(`<strong class="bad">only ${a.finalFound ? "A" : "B"} found a path</strong>`);
        } else parts.push("neither found a path");
      }
      el.innerHTML = parts.join(" · ") + ".";
    }

    followedPane() {
      const i = Number($("pseudo-pane").value);
      return this.activePanes().find((p) => p.index === i) || this.panes[0];
    }

    updateWhy() {
      const fp = this.followedPane();
      let cell = this.hover, src = "hover";
      if (!cell && fp.search && !fp.finished) {
        const c = fp.currentCell();
        if (c !== null && c !== undefined) {
          cell = { x: c % this.model.width, y: Math.floor(c / this.model.width) };
          src = "current";
        }
      }
      if (cell && !this.model.contains(cell.x, cell.y)) cell = null;
      this.inspector.show(cell, src, this.activePanes(), this.model);
      this.pseudo.show(fp.last, fp.opts, fp.finished, fp.finalFound);
      const line = `${fp.letter}: ` + CA.narrate(fp, this.model.width);
      if ($("event-line").textContent !== line) $("event-line").textContent = line;
    }

    updateDebug() {
      const rows = [["map", `${this.model.width} × ${this.model.height}`]];
      for (const p of this.activePanes()) rows.push([`cells→canvas ${p.letter}`, `${p.drawMs.toFixed(2)} ms (last frame)`]);
      for (const p of this.activePanes()) if (p.search) rows.push([`search ${p.letter}`, `${CA.int(p.total)} events, ${CA.fmt((p.runMicros || 0) / 1000, 2)} ms to run`]);
      if (this.rebuildMs !== undefined) rows.push(["rebuild", `${this.rebuildMs.toFixed(1)} ms`]);
      if (this.bench) rows.push(["512² redraw", `rasterised: median ${this.bench.median.toFixed(2)} ms, max ${this.bench.max.toFixed(2)} ms (${this.bench.runs} runs)`]);
      $("debug-out").replaceChildren(...rows.flatMap(([k, v]) => [CA.el("dt", { text: k }), CA.el("dd", { text: v })]));
    }

    /** The cell under the pointer (null when it left the map) and where the pointer is. */
    setHover(c, e) {
      if (e && c) {
        const pane = this.panes[Number(e.currentTarget && e.currentTarget.dataset ? e.currentTarget.dataset.pane : 0)] || this.panes[0];
        const wrap = pane.canvasWrap.getBoundingClientRect();
        this.tipAt = { pane: pane.index, x: e.clientX - wrap.left, y: e.clientY - wrap.top, w: wrap.width };
      } else if (!c || !e) this.tipAt = null; // no pointer (keyboard cursor): no card by the pointer
      const same = (a, b) => (a === b) || (a && b && a.x === b.x && a.y === b.y);
      if (same(c, this.hover)) {
        this.placeTips();
        return;
      }
      this.hover = c;
      this.requestDraw();
    }

    /** The hover card of the pane under the pointer; the other panes show none. */
    placeTips() {
      for (const p of this.panes) {
        const on = this.hover && this.tipAt && this.tipAt.pane === p.index && p.search;
        p.tip.hidden = !on;
        if (!on) continue;
        p.fillTip(this.hover, this.model);
        const t = this.tipAt;
        const right = t.x + 18 + p.tip.offsetWidth < t.w;
        p.tip.style.left = (right ? t.x + 18 : Math.max(0, t.x - 18 - p.tip.offsetWidth)) + "px";
        p.tip.style.top = Math.max(0, t.y + 14) + "px";
      }
    }

    // --- playback, why, keyboard -----------------------------------------------------------
    wirePlayback() {
      const tl = this.timeline;
      $("pb-play").addEventListener("click", () => tl.toggle());
      $("pb-step").addEventListener("click", () => this.stepForward(1));
      $("pb-back").addEventListener("click", () => this.stepBack(1));
      $("pb-unit").addEventListener("change", () => this.persistSoon());
      $("pb-reset").addEventListener("click", () => tl.toStart());
      $("pb-end").addEventListener("click", () => tl.toEnd());
      $("pb-scrub").addEventListener("input", (e) => { tl.pause(); tl.seek(Number(e.target.value)); });
      const speed = $("pb-speed");
      const showSpeed = () => { $("pb-speed-out").textContent = `${CA.int(tl.speed)} / s`; };
      speed.addEventListener("input", () => {
        tl.speed = CA.sliderToSpeed(Number(speed.value));
        speed.setAttribute("aria-valuetext", `${tl.speed} events per second`);
        showSpeed();
        this.persistSoon();
      });
      tl.speed = CA.sliderToSpeed(Number(speed.value));
      showSpeed();
      $("compare").addEventListener("change", (e) => {
        this.compare = e.target.checked;
        this.applyCompare();
        this.rebuildNow();
        this.persistSoon();
      });
    }

    /** Step unit: "event" (all panes one event) or "expand" (to the followed pane's next expansion). */
    get stepUnit() { return $("pb-unit").value; }

    stepForward(n) {
      const tl = this.timeline;
      tl.pause();
      const p = this.followedPane();
      if (this.stepUnit !== "expand" || !p.search || p.finished) return tl.step(n);
      for (let k = 0; k < n && !p.finished; k++) {
        do p.goTo(p.eventIndex + 1);
        while (!p.finished && !(p.last && p.last.kind === "expand"));
      }
      tl.seek(p.eventIndex);
    }

    stepBack(n) {
      const tl = this.timeline;
      tl.pause();
      const p = this.followedPane();
      if (this.stepUnit !== "expand" || !p.search || tl.t > p.total) return tl.back(n);
      // Walk back to the n-th expansion before now (each goTo back is a replay in wasm).
      let t = tl.t;
      for (let k = 0; k < n && t > 0; k++) {
        do p.goTo(--t);
        while (t > 0 && !(p.last && p.last.kind === "expand"));
      }
      tl.seek(t);
    }

    wireWhy() {
      $("show-cone").addEventListener("change", (e) => {
        this.showCone = e.target.checked;
        this.requestDraw();
        this.persistSoon();
      });
      $("pseudo-pane").addEventListener("change", () => this.requestDraw());
      $("large-type").addEventListener("change", (e) => {
        setLarge(e.target.checked);
        this.layoutSoon();
        this.persistSoon();
      });
      $("bench-draw").addEventListener("click", () => {
        this.bench = CA.timeRedraw(512, 512, 512, 60);
        this.updateDebug();
      });
      document.querySelectorAll('input[name="tool"]').forEach((r) => r.addEventListener("change", () => this.persistSoon()));
      $("share-link").addEventListener("click", () => {
        this.updateHash();
        const link = location.href;
        const done = () => CA.message(this.model.source && this.model.source.kind === "random"
          ? "Link copied: it reproduces this random map, its start and goal, and both planners."
          : "Link copied. It holds the planners only: a drawn or loaded map is not in links (save it as a .map file).", "info", "share");
        if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(link).then(done, () => CA.message("The link is in the address bar (copying was not allowed here).", "info", "share"));
        else CA.message("The link is in the address bar.", "info", "share");
      });
    }

    wireKeyboard() {
      const tl = this.timeline;
      document.addEventListener("keydown", (e) => {
        if (e.ctrlKey || e.metaKey || e.altKey) return;
        const t = e.target;
        const tag = t && t.tagName;
        const typing = tag === "INPUT" || tag === "SELECT" || tag === "TEXTAREA";
        // Range sliders and text fields keep their own keys; buttons keep Space/Enter.
        if (typing && !(tag === "INPUT" && (t.type === "checkbox" || t.type === "radio") && e.key !== " ")) return;
        const n = e.shiftKey ? 10 : 1;
        switch (e.key) {
          case " ":
            if (tag === "BUTTON" || (t && t.getAttribute && t.getAttribute("role") === "button") || typing) return;
            e.preventDefault();
            tl.toggle();
            break;
          case "ArrowRight":
            e.preventDefault();
            this.stepForward(n);
            break;
          case "ArrowLeft":
            e.preventDefault();
            this.stepBack(n);
            break;
          case "Home":
            e.preventDefault();
            tl.toStart();
            break;
          case "End":
            e.preventDefault();
            tl.toEnd();
            break;
          default:
        }
      });
    }

    wireLayout() {
      const ro = new ResizeObserver(() => this.layoutSoon());
      ro.observe($("panes"));
      window.addEventListener("resize", () => this.layoutSoon());
    }

    layoutSoon() {
      if (this.layoutPending) return;
      this.layoutPending = true;
      requestAnimationFrame(() => {
        this.layoutPending = false;
        this.layout();
      });
    }

    /** Sizes the canvases: as large as the column allows, within the window's height. */
    layout() {
      const m = this.model;
      const w = m.width || 1, h = m.height || 1;
      for (const p of this.activePanes()) {
        const boxW = p.canvasWrap.clientWidth;
        const top = p.canvasWrap.getBoundingClientRect().top + window.scrollY;
        // Leave room below for the counters (and keep a sensible minimum).
        const below = p.counters.offsetHeight + p.progress.offsetHeight + 28;
        const boxH = Math.max(200, window.innerHeight - Math.max(top, 0) - below);
        // Whole device pixels per cell once cells are a few pixels wide, and a canvas that is
        // exactly the map: no margins, even grid lines.
        const dpr = window.devicePixelRatio || 1;
        let cell = Math.min(boxW / w, boxH / h) * dpr;
        if (cell >= 3) cell = Math.floor(cell);
        p.renderer.resize(Math.max(40, (w * cell) / dpr), Math.max(40, (h * cell) / dpr));
      }
      this.requestDraw();
    }

    // --- persistence -----------------------------------------------------------------------
    persistSoon() {
      clearTimeout(this.persistTimer);
      this.persistTimer = setTimeout(() => this.persistNow(), 250);
    }

    persistNow() {
      const m = this.model;
      if (!m.grid) return;
      const err = CA.save({
        map: { text: m.toText(), start: m.start, goal: m.goal, source: m.source },
        panes: this.panes.map((p) => p.opts),
        compare: this.compare,
        speed: this.timeline.speed,
        showCone: this.showCone,
        largeType: document.body.classList.contains("large"),
        tool: document.querySelector('input[name="tool"]:checked').value,
        stepUnit: this.stepUnit,
      });
      if (err) CA.message("Not kept for the next visit: " + err + ".", "warning", "storage");
      else CA.clearMessage("storage");
      this.updateHash();
    }

    updateHash() {
      const hash = CA.encodeHash(this.model, this.activePanes().map((p) => p.opts), this.compare);
      if (hash !== location.hash) history.replaceState(null, "", hash);
    }
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
