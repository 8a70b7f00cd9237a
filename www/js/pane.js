// One pane: a planner searching the shared map, drawn on its own canvas, with live counters
// and a plain-language verdict when it ends. Panes are moved along the shared timeline by
// event index; step back is Search.seek (reset + replay in wasm), so it is exact.
(function () {
  "use strict";
  const CA = window.CA;

  const LETTERS = ["A", "B"];

  CA.Pane = class Pane {
    constructor(index, root) {
      this.index = index;
      this.letter = LETTERS[index];
      this.root = root;
      this.opts = CA.defaultOptions(index === 0 ? "astar" : "improved");
      this.search = null;
      this.total = 0; // events of the whole search
      this.final = null; // counters at the end
      this.finalFound = null;
      this.finalLength = null;
      this.error = null;
      this.last = null; // the last event done
      this.drawMs = 0;
      this.buildDom();
      this.renderer = new CA.Renderer(this.canvas);
    }

    buildDom() {
      const id = `pane-${this.index}`;
      this.title = CA.el("h2", { id: id + "-h", class: "pane-title" });
      this.desc = CA.el("p", { class: "pane-desc" });
      this.tieBadge = CA.el("span", { class: "badge tie", title: "How OPEN orders cells of equal F" });
      this.canvas = CA.el("canvas", {
        class: "map",
        tabindex: "0",
        role: "img",
        "aria-label": `Map of pane ${this.letter}`,
        "aria-keyshortcuts": "ArrowLeft ArrowRight ArrowUp ArrowDown Enter S G",
        "data-pane": this.index,
      });
      // The verdict sits over the map, so a failure is seen at a glance without moving anything.
      this.calloutText = CA.el("div", { class: "callout-text" });
      this.callout = CA.el("div", { class: "callout", hidden: true, role: "status" }, [
        this.calloutText,
        CA.el("button", { type: "button", class: "callout-close", "aria-label": "Hide this note", text: "×", onclick: () => { this.calloutHidden = true; this.callout.hidden = true; } }),
      ]);
      // The hover card: the numbers of the cell under the pointer, next to it.
      this.tip = CA.el("div", { class: "tip", hidden: true, "aria-hidden": "true" });
      this.canvasWrap = CA.el("div", { class: "canvas-wrap" }, [this.canvas, this.callout, this.tip]);
      this.counterEls = {};
      const counter = (key, label, title) => {
        const dd = CA.el("dd", { "data-counter": key, text: "—" });
        this.counterEls[key] = dd;
        return CA.el("div", { class: "counter c-" + key, title }, [CA.el("dt", { text: label }), dd]);
      };
      this.counters = CA.el("dl", { class: "counters" }, [
        counter("expanded", "expanded", "Cells moved to CLOSED so far"),
        counter("openSize", "OPEN", "Cells waiting in OPEN now"),
        counter("filtered", "filtered", "Neighbours rejected by the cosine filter so far"),
        counter("length", "path length", "Cost of the path found (steps; √2 per diagonal)"),
        counter("deviation", "vs optimum", "(L − L_opt) / L_opt, against BFS (4-conn) or Dijkstra (8-conn) on the same map"),
        counter("result", "result", "Whether this planner found a path"),
      ]);
      this.progress = CA.el("p", { class: "pane-progress" });
      this.root.replaceChildren(
        CA.el("header", { class: "pane-head" }, [CA.el("div", { class: "pane-head-row" }, [this.title, this.tieBadge]), this.desc]),
        this.canvasWrap,
        this.counters,
        this.progress,
      );
    }

    /** Options changed: update the header (the search is rebuilt by the caller). */
    setOptions(opts) {
      this.opts = { ...opts };
      this.updateHead();
    }

    updateHead() {
      const p = CA.PLANNERS[this.opts.algorithm];
      this.title.textContent = `${this.letter} · ${p.label}`;
      this.desc.textContent = CA.describe(this.opts);
      this.desc.title = CA.describe(this.opts);
      this.tieBadge.textContent = "tie-break: " + CA.tieName(this.opts);
      this.root.classList.toggle("is-improved", this.opts.algorithm === "improved");
      // Counter names that depend on the planner (ACO counts ant moves).
      const names = (CA.PLANNERS[this.opts.algorithm].counters) || {};
      this.counterEls.expanded.previousSibling.textContent = names.expanded || "expanded";
    }

    /** Frees the wasm search. */
    dispose() {
      if (this.search) this.search.free();
      this.search = null;
    }

    /**
     * A new search on the model's map. Runs it once to the end to learn its length (for the
     * timeline) and outcome, then resets it. Errors (e.g. start on a wall, a bad parameter)
     * are kept and shown; the map stays.
     */
    build(model) {
      this.dispose();
      this.error = null;
      this.last = null;
      this.total = 0;
      this.final = null;
      this.mapWidth = model.width;
      const problem = CA.checkOptions(this.opts);
      try {
        if (problem) throw new Error(problem);
        const s = new CA.wasm.Search(model.grid, model.start.x, model.start.y, model.goal.x, model.goal.y, CA.toWasmOptions(this.opts));
        this.search = s;
        const res = s.run();
        this.final = s.counters();
        this.total = this.final.events;
        this.finalFound = !!res.found;
        this.finalLength = res.length === undefined ? null : res.length;
        this.runMicros = res.micros;
        s.reset();
      } catch (e) {
        this.dispose();
        this.error = CA.errText(e);
      }
      this.updateHead();
      return this.error;
    }

    /** Moves to the state after event `t` (clamped to this search's length). */
    goTo(t) {
      const s = this.search;
      if (!s) return;
      const k = Math.max(0, Math.min(t, this.total));
      const cur = s.eventIndex;
      if (k === cur && (k === 0 || this.last)) return;
      if (k > cur) {
        const r = s.step(k - cur);
        this.last = r.last || this.last;
      } else if (k === 0) {
        s.reset();
        this.last = null;
      } else {
        // Going back is a replay in wasm; step(0) then reports the last event reached.
        s.seek(k);
        this.last = s.step(0).last;
      }
    }

    get eventIndex() { return this.search ? this.search.eventIndex : 0; }
    get finished() { return !!this.search && this.search.eventIndex >= this.total; }

    /** The node being expanded at this moment (id), derived from the last event. */
    currentCell() {
      const e = this.last;
      if (!e || !this.search) return null;
      switch (e.kind) {
        case "expand":
        case "release":
        case "ant-move":
          return e.cell;
        case "open":
        case "update":
        case "filter": {
          // These are about a neighbour of the node being expanded: its parent.
          const w = this.mapWidth;
          const info = this.search.inspect(e.cell % w, Math.floor(e.cell / w));
          return info.parent ? info.parent[1] * w + info.parent[0] : e.cell;
        }
        default:
          return null;
      }
    }

    /** Redraws the pane. `view`: {model, showCone, hover: {x, y} | null}. */
    draw(view) {
      const m = view.model;
      const r = this.renderer;
      r.setMapSize(m.width, m.height);
      if (!this.search) {
        r.drawMessage(this.error ? "Cannot run: " + this.error : "");
        this.drawMs = 0;
        return;
      }
      this.drawMs = r.drawSearch(this.search);
      if (view.showCone) {
        if (CA.filters(this.opts)) CA.overlay.cone(r, m.start, m.goal, this.opts.minCos);
        CA.overlay.vector(r, m.start, m.goal);
      }
      if (this.finished && this.finalFound) CA.overlay.path(r, this.search.path(), m.width);
      if (view.exact) CA.overlay.exactPath(r, view.exact, m.width);
      const cur = this.finished ? null : this.currentCell();
      if (cur !== null && cur !== undefined) {
        CA.overlay.ring(r, { x: cur % m.width, y: Math.floor(cur / m.width) }, CA.COLORS.current, 8);
      }
      // The cell the last event was about (a neighbour being opened, updated or filtered).
      const e = this.last;
      if (!this.finished && e && (e.kind === "open" || e.kind === "update" || e.kind === "filter") && e.cell !== cur) {
        const color = e.kind === "filter" ? CA.COLORS.filtered : CA.COLORS.open;
        CA.overlay.ring(r, { x: e.cell % m.width, y: Math.floor(e.cell / m.width) }, color, 6);
      }
      if (view.hover) {
        const info = this.search.inspect(view.hover.x, view.hover.y);
        CA.overlay.parentLink(r, view.hover, info.parent);
        CA.overlay.ring(r, view.hover, "#444", 6);
      }
      CA.overlay.endpoint(r, m.start, CA.COLORS.start, "S");
      CA.overlay.endpoint(r, m.goal, CA.COLORS.goal, "G");
    }

    /** Fills the hover card for cell {x, y}. */
    fillTip(cell, model) {
      const i = this.search.inspect(cell.x, cell.y);
      const deg = (Math.acos(Math.max(-1, Math.min(1, i.cos))) * 180) / Math.PI;
      const where = model.isStart(cell.x, cell.y) ? " · S" : model.isGoal(cell.x, cell.y) ? " · G" : "";
      const rows = [
        `<b>(${cell.x}, ${cell.y})${where}</b> ${CA.STATE_WORDS[i.state] || i.state}`,
        `G ${CA.fmt(i.g, 2)} · H ${CA.fmt(i.h, 2)} · F ${CA.fmt(i.f, 2)}`,
        `cos θ ${i.cos.toFixed(3)} (${deg.toFixed(1)}°)` + (this.opts.algorithm === "improved" ? ` · ω·cos θ ${i.cosTerm.toFixed(3)}` : ""),
      ];
      if (i.parent) rows.push(`parent (${i.parent[0]}, ${i.parent[1]})`);
      if (this.opts.algorithm === "improved" && i.state !== "blocked") rows.push(`<span class="tip-why">${CA.whyText(i, this.opts, model.isGoal(cell.x, cell.y))}</span>`);
      const html = rows.join("<br>");
      if (html !== this.tipHtml) {
        this.tipHtml = html;
        this.tip.innerHTML = html;
      }
    }

    /** Live counters and, once finished, the verdict. `ref`: the optimum {found, length}. */
    updateCounters(ref) {
      const set = (k, v, cls) => {
        this.counterEls[k].textContent = v;
        this.counterEls[k].className = cls || "";
      };
      this.callout.hidden = true;
      this.root.classList.remove("failed", "succeeded");
      if (!this.search) {
        for (const k of Object.keys(this.counterEls)) set(k, "—");
        this.progress.textContent = this.error ? "Error: " + this.error : "";
        return;
      }
      const c = this.search.counters();
      const planner = CA.PLANNERS[this.opts.algorithm];
      set("expanded", CA.int(c.expanded));
      const hasOpen = !(planner.counters && planner.counters.openSize === null);
      set("openSize", hasOpen ? CA.int(c.openSize) : "n/a", hasOpen ? "" : "na");
      set("filtered", CA.filters(this.opts) ? CA.int(c.filtered) : "n/a", CA.filters(this.opts) ? "" : "na");
      const done = this.finished;
      // What the canvas shows, for screen readers.
      this.canvas.setAttribute("aria-label", `Map of pane ${this.letter}, ${CA.PLANNERS[this.opts.algorithm].label}: event ${this.eventIndex} of ${this.total}, ` +
        `${c.expanded} expanded, ${c.openSize} in OPEN` + (CA.filters(this.opts) ? `, ${c.filtered} filtered` : "") +
        (done ? (this.finalFound ? `, path found, length ${CA.fmt(this.finalLength, 2)}` : ", no path found") : ""));
      this.progress.textContent = `event ${CA.int(this.eventIndex)} of ${CA.int(this.total)}` + (done ? " · finished" : "");
      if (!done) {
        set("length", "…");
        set("deviation", "…");
        set("result", "searching", "running");
        return;
      }
      if (this.finalFound) {
        set("length", CA.fmt(this.finalLength, 2));
        set("result", "path found", "ok");
        this.root.classList.add("succeeded");
      } else {
        set("length", "none");
        set("result", "no path", "bad");
        this.root.classList.add("failed");
      }
      let dev = null;
      if (this.finalFound && ref && ref.found && ref.length > 0) dev = (this.finalLength - ref.length) / ref.length;
      set("deviation", dev === null ? "—" : dev < 1e-12 ? "optimal" : "+" + (dev * 100).toFixed(2) + " %", dev !== null && dev >= 1e-12 ? "warn" : "");
      this.showVerdict(c, ref, dev);
    }

    showVerdict(c, ref, dev) {
      const say = (cls, html) => {
        this.callout.className = "callout " + cls;
        if (this.calloutHtml !== html) {
          this.calloutHtml = html;
          this.calloutText.innerHTML = html;
          this.calloutHidden = false;
        }
        this.callout.hidden = !!this.calloutHidden;
      };
      const refName = ref && ref.name ? ref.name : "BFS";
      if (!this.finalFound && ref && ref.found) {
        if (this.opts.algorithm === "improved" && this.opts.filter === "strict") {
          say("fail", `<strong>No path found — but one exists</strong> (${refName}: length ${CA.fmt(ref.length, 2)}). ` +
            `The strict filter dropped ${CA.int(c.filtered)} neighbours, every way around the walls among them: ` +
            `the paper's filter makes A* <em>incomplete</em>. Try filter “deferred”.`);
        } else if (this.opts.algorithm === "aco") {
          say("fail", `<strong>No ant reached G</strong>, but ${refName} finds a path of length ${CA.fmt(ref.length, 2)}. More ants or iterations, or a larger β, help.`);
        } else {
          say("fail", `<strong>No path found, but ${refName} finds one</strong> (length ${CA.fmt(ref.length, 2)}).`);
        }
      } else if (!this.finalFound) {
        say("info", `No path exists on this map: ${refName} finds none either.`);
      } else if (dev !== null && dev >= 1e-12) {
        say("warn", `<strong>The path is ${(dev * 100).toFixed(2)} % longer than the optimum</strong> (${CA.fmt(this.finalLength, 2)} vs ${CA.fmt(ref.length, 2)}). ` +
          (this.opts.algorithm === "aco" ? "ACO keeps the best path its ants walked; nothing guarantees it is the shortest." : "") +
          (this.opts.algorithm === "improved" ? "H₁ = H − ω·cos θ is not consistent, so the first path to reach G need not be the shortest; how often depends on ω and the tie-break." : ""));
      } else if (this.opts.algorithm === "improved" && this.opts.filter !== "off" && c.filtered === 0) {
        say("info", "The filter never fired: every cell reached lies inside the cone. (With S and G at opposite corners the whole map is inside the 60° cone.)");
      } else if (this.opts.algorithm === "improved" && this.opts.filter === "deferred" && c.released > 0) {
        say("info", `OPEN ran empty ${CA.int(c.released)} times; the deferred queue handed filtered cells back, so the search stayed complete.`);
      }
    }
  };
})();
