// One pane: a planner searching the shared map, drawn on its own canvas, with live counters
// and a plain-language verdict when it ends. Panes are moved along the shared timeline by
// event index; step back is Search.seek (reset + replay in wasm), so it is exact.
import { el } from "../core/dom.js";
import { count, degrees, errText, fmt, int, optionsInWords } from "../core/format.js";
import { wasm } from "../core/wasm.js";
import { colors } from "../palette.js";
import { checkOptions, defaultOptions, describe, filters, knownPlanner, tieName, toWasmOptions } from "../planners.js";
import { stateWord, whyText } from "./inspector.js";
import * as layers from "./layers.js";
import * as overlay from "./overlay.js";
import { OpenListView } from "./open-list.js";
import { Renderer } from "./render.js";

/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("../map/model.js").MapModel} MapModel */
/** @typedef {import("../core/format.js").XY} XY */
/** The optimum a pane is compared with (`onPath`: the cells of a shortest path). @typedef {{ found: boolean, length: number | null, name: string, error?: string, onPath?: Set<number> | null }} Reference */
/** What a pane draws besides its search (`layers`: the Overlays panel's choice for a pane). @typedef {{ model: MapModel, showCone: boolean, hover: XY | null, exact?: ArrayLike<number> | null, layers?: (p: Pane) => import("../workbench/views.js").Layers | null }} View */
/** A catch-up after an edit (see Pane.job). @typedef {{ phase: "to", t: number } | { phase: "end", back: number | null }} Job */

const LETTERS = ["A", "B"];

export class Pane {
  /**
   * @param {number} index 0 (A) or 1 (B)
   * @param {HTMLElement} root the pane's section
   */
  constructor(index, root) {
    this.index = index;
    this.letter = LETTERS[index];
    this.root = root;
    this.opts = defaultOptions(index === 0 ? "astar" : "improved");
    /** @type {wasm_bindgen.Search | null} */
    this.search = null;
    this.total = 0; // events of the whole search
    /** Whether a wall edited in place changed the rest of the run: total, the result and
     * the final counters are those of before until completeRun(). */
    this.runStale = false;
    /** After an edit that started the search over on a large map: where it must get back to,
     * done a slice at a time between frames (work) while the pane shows its last picture with
     * the new walls on it. "to": event t; "end": the end of the run (its length and result),
     * then back to event `back` when that is before the end. @type {Job | null} */
    this.job = null;
    /** Events per ms this search did in its last slice (sizes the next one). */
    this.rate = 1000;
    /** @type {wasm_bindgen.Difference | null} what "Where A and B differ" drew last */
    this.diffShown = null;
    /** Whether numbers were drawn on the cells last time (they are not on small cells). */
    this.numbersShown = false;
    /** @type {wasm_bindgen.SearchCounters | null} counters at the end */
    this.final = null;
    /** @type {boolean | null} */
    this.finalFound = null;
    /** @type {number | null} */
    this.finalLength = null;
    /** @type {string | null} */
    this.error = null;
    /** @type {wasm_bindgen.SearchEvent | null} the last event done */
    this.last = null;
    /** @type {number | null} the node being expanded (wasm's StepChanges.current) */
    this.current = null;
    this.drawMs = 0;
    this.runMicros = 0;
    this.calloutHidden = false;
    this.calloutHtml = "";
    this.tipHtml = "";
    /** @type {MapModel | null} the map of the last build (the strict failure's note asks it whether it has walls) */
    this.model = null;
    /** @type {Record<string, HTMLElement>} */
    this.counterEls = {};
    const id = `pane-${index}`;
    this.title = el("h2", { id: id + "-h", class: "pane-title" });
    this.desc = el("p", { class: "pane-desc" });
    this.tieBadge = el("span", { class: "badge tie", title: "How OPEN orders cells of equal F" });
    this.canvas = el("canvas", {
      class: "map",
      tabindex: "0",
      role: "img",
      "aria-label": `Map of pane ${this.letter}`,
      "aria-keyshortcuts": "ArrowLeft ArrowRight ArrowUp ArrowDown Enter S G",
      "data-pane": index,
    });
    // The verdict sits right under the map (never over it: S, E and the cells under it stay
    // visible and reachable), so a failure is seen at a glance.
    this.calloutText = el("div", { class: "callout-text" });
    this.callout = el("div", { class: "callout", hidden: true, role: "status" }, [
      this.calloutText,
      el("button", { type: "button", class: "callout-close", "aria-label": "Hide this note", text: "×", onclick: () => { this.calloutHidden = true; this.callout.hidden = true; } }),
    ]);
    // The hover card: the numbers of the cell under the pointer, next to it.
    this.tip = el("div", { class: "tip", hidden: true, "aria-hidden": "true" });
    this.canvasWrap = el("div", { class: "canvas-wrap" }, [this.canvas, this.tip]);
    this.counters = el("dl", { class: "counters" });
    this.progress = el("p", { class: "pane-progress" });
    /** Whether this planner, on this map, is guaranteed to return a shortest path (Rust's
     * admissibility check), said next to the result. */
    this.optimality = el("p", { class: "pane-optimality", "data-admissible": "" });
    /** The live OPEN list beside the map. */
    this.openView = new OpenListView();
    this.buildDom();
    this.renderer = new Renderer(this.canvas);
  }

  buildDom() {
    /** @param {string} key @param {string} label @param {string} title */
    const counter = (key, label, title) => {
      const dd = el("dd", { "data-counter": key, text: "—" });
      this.counterEls[key] = dd;
      return el("div", { class: "counter c-" + key, title }, [el("dt", { text: label }), dd]);
    };
    this.counters.replaceChildren(
      counter("expanded", "expanded", "Cells moved to CLOSED so far"),
      counter("openSize", "OPEN", "Cells waiting in OPEN now"),
      counter("filtered", "filtered", "Neighbours rejected by the cosine filter so far"),
      counter("length", "path length", "Cost of the path found (steps; √2 per diagonal)"),
      counter("deviation", "vs optimum", "(L − L_opt) / L_opt, against BFS (4-conn) or Dijkstra (8-conn) on the same map"),
      counter("result", "result", "Whether this planner found a path"),
    );
    this.root.replaceChildren(
      el("header", { class: "pane-head" }, [el("div", { class: "pane-head-row" }, [this.title, this.tieBadge]), this.desc]),
      this.canvasWrap,
      this.callout,
      this.counters,
      this.optimality,
      this.progress,
      this.openView.root,
    );
  }

  /**
   * Options changed: update the header (the search is rebuilt by the caller).
   * @param {PaneOptions} opts
   */
  setOptions(opts) {
    this.opts = { ...opts };
    this.updateHead();
  }

  updateHead() {
    const p = knownPlanner(this.opts.algorithm);
    // Two improved A* panes differ in their filter: the title says which (lesson 3).
    const filter = this.opts.algorithm === "improved" ? ` (${this.opts.filter === "off" ? "no filter" : this.opts.filter + " filter"})` : "";
    this.title.textContent = `${this.letter} · ${p.label}${filter}`;
    this.desc.textContent = describe(this.opts);
    this.desc.title = describe(this.opts);
    this.tieBadge.textContent = "tie-break: " + tieName(this.opts);
    this.root.classList.toggle("is-improved", this.opts.algorithm === "improved");
    // Counter names that depend on the planner (ACO counts ant moves).
    const names = (knownPlanner(this.opts.algorithm).counters) || {};
    const dt = this.counterEls.expanded.previousElementSibling;
    if (dt) dt.textContent = names.expanded || "expanded";
  }

  /**
   * Says whether a found path is guaranteed to be a shortest one, and why (or what would be).
   * @param {wasm_bindgen.Admissibility | null} a
   */
  showOptimality(a) {
    const p = this.optimality;
    if (!a) {
      p.replaceChildren();
      p.dataset.admissible = "";
      return;
    }
    p.dataset.admissible = a.admissible ? "true" : "false";
    p.replaceChildren(
      el("b", { text: a.admissible ? "Shortest path guaranteed: " : "Not guaranteed to be shortest: " }),
      a.reason.replace(/\.?$/, "."),
      a.alternative ? this.alternative(a.alternative) : "",
    );
  }

  /**
   * What would be optimal instead: in the page's words first, then as the CLI's options.
   * @param {string} alt the wasm's alternative, in CLI options
   */
  alternative(alt) {
    const { words, flags } = optionsInWords(alt);
    /** @type {(Node | string)[]} */
    const cli = [];
    flags.forEach((f, i) => cli.push(i ? ", " : "", el("code", { text: f })));
    return el("span", { class: "alt" }, [" Instead: " + words, ...(flags.length ? [" (CLI: ", ...cli, ")"] : [])]);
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
   * @param {MapModel} model
   * @returns {string | null} the error, if it cannot run
   */
  build(model) {
    this.dispose();
    this.error = null;
    this.last = null;
    this.total = 0;
    this.final = null;
    this.current = null;
    this.job = null;
    this.model = model;
    const problem = checkOptions(this.opts, model);
    try {
      if (problem) throw new Error(problem);
      const s = new wasm.Search(model.g, model.start.x, model.start.y, model.goal.x, model.goal.y, toWasmOptions(this.opts));
      this.search = s;
      this.finishRun();
      this.showOptimality(s.admissibility());
    } catch (e) {
      this.dispose();
      this.error = errText(e);
      this.showOptimality(null);
    }
    this.updateHead();
    return this.error;
  }

  /**
   * Runs the search to its end to learn its length (for the timeline), result and final
   * counters; the search is left at its end (goTo takes it back where the timeline is).
   */
  finishRun() {
    const s = this.search;
    if (!s) return;
    const res = s.run();
    this.final = s.counters();
    this.total = this.final.events;
    this.finalFound = !!res.found;
    this.finalLength = res.length === undefined ? null : res.length;
    this.runMicros = res.micros;
    this.runStale = false;
    const r = s.step(0);
    this.last = r.last;
    this.current = r.current;
  }

  /**
   * After walls were edited in place in a way that changes the rest of the run: runs it to
   * the end again and comes back to the event shown.
   */
  completeRun() {
    const s = this.search;
    if (!s || !this.runStale) return;
    const t = s.eventIndex;
    this.finishRun();
    this.goTo(t);
  }

  /**
   * A wall set or taken off on the map, in this pane's search (Search.setBlocked): done in
   * place when the search has not looked at the cell yet (its state is then that of a new
   * search on the edited map at the same event), else the search starts over on the edited
   * map and the caller takes it back to the timeline's event (goTo). The rest of the run
   * is run again later (runStale, completeRun). Returns false when a new search must be
   * built (ACO).
   * @param {{ x: number, y: number, blocked: boolean }} wall
   * @returns {"same" | "changed" | "restarted" | false}
   */
  editWall(wall) {
    const s = this.search;
    if (!s) return false;
    const r = s.setBlocked(wall.x, wall.y, wall.blocked);
    if (r === "rebuild") return false;
    if (r !== "same") this.runStale = true;
    if (r === "restarted") {
      this.last = null;
      this.current = null;
      this.renderer.painted = null; // the whole picture changes (once the search is back)
    }
    this.renderer.invalidateCell(wall.y * s.width + wall.x);
    return r;
  }

  /**
   * Brings the search (started over by an edit, or with a stale run) back to event `t`, or
   * to the end of its run when `t` is null (then back to `back`), in slices (work).
   * @param {number | null} t
   * @param {number | null} [back]
   */
  catchUp(t, back = null) {
    this.job = t === null ? { phase: "end", back } : { phase: "to", t };
  }

  /**
   * Up to about `n` events of the job (Search.seek in wasm); returns true when it is done,
   * the search then exactly where the timeline wants it and the pane drawn afresh.
   * @param {number} n
   */
  work(n) {
    const s = this.search, j = this.job;
    if (!s || !j) {
      this.job = null;
      return true;
    }
    const from = s.eventIndex;
    const want = Math.min(j.phase === "to" ? Math.max(j.t, from) : Infinity, from + Math.max(1, Math.floor(n)), 4294967295);
    const at = s.seek(want);
    const ended = at < want; // the run ended before `want`
    if (ended) {
      this.finishRun(); // cheap at the end: the length, result and final counters
      if (j.phase === "end" && j.back !== null && j.back < this.total) {
        s.reset();
        this.last = null;
        this.current = null;
        this.job = { phase: "to", t: j.back };
        return false;
      }
    } else if (j.phase === "end" || at < j.t) return false;
    if (!ended) {
      const r = s.step(0);
      this.last = r.last;
      this.current = r.current;
    }
    this.job = null;
    this.renderer.painted = null;
    return true;
  }

  /** Does what is left of the job at once. */
  finishJob() {
    while (this.job) this.work(Infinity);
  }

  /**
   * While the job runs: the last picture with the walls edited since painted on it, the cone
   * and the endpoints (what depends on the run, the path and the rings, waits for it).
   * @param {View} view
   */
  drawFrozen(view) {
    const m = view.model, r = this.renderer;
    if (!this.search || r.w !== m.width || r.h !== m.height) return;
    r.patch(this.search);
    r.dirty.length = 0;
    r.blit(performance.now());
    if (view.showCone) {
      if (filters(this.opts)) overlay.cone(r, m.start, m.goal, this.opts.minCos);
      overlay.vector(r, m.start, m.goal);
    }
    if (view.hover) overlay.ring(r, view.hover, "#444", 6);
    overlay.endpoint(r, m.start, colors().start, "S");
    overlay.endpoint(r, m.goal, colors().goal, "E");
    this.progress.textContent = "updating after the edit …";
  }

  /**
   * Moves to the state after event `t` (clamped to this search's length).
   * @param {number} t
   */
  goTo(t) {
    const s = this.search;
    if (!s) return;
    this.finishJob();
    const k = Math.max(0, Math.min(t, this.total));
    const cur = s.eventIndex;
    if (k === cur && (k === 0 || this.last)) return;
    if (k > cur + 1000) {
      // A jump: no per-event change lists.
      s.seek(k);
      const r = s.step(0);
      this.last = r.last;
      this.current = r.current;
    } else if (k > cur) {
      const r = s.step(k - cur);
      this.last = r.last || this.last;
      this.current = r.current;
    } else if (k === 0) {
      s.reset();
      this.last = null;
      this.current = null;
    } else {
      // Going back is a replay in wasm; step(0) then reports the last event reached.
      s.seek(k);
      const r = s.step(0);
      this.last = r.last;
      this.current = r.current;
    }
  }

  get eventIndex() { return this.search ? this.search.eventIndex : 0; }
  get finished() { return !!this.search && !this.job && this.search.eventIndex >= this.total; }

  /**
   * The node being expanded at this moment (id): the cell expanded last (an ant's cell for
   * ACO), as the wasm session reports it.
   * @returns {number | null}
   */
  currentCell() {
    return this.search ? this.current : null;
  }

  /**
   * Redraws the pane.
   * @param {View} view
   */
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
    const L = view.layers ? view.layers(this) : null;
    this.diffShown = null;
    this.numbersShown = false;
    r.numbersDrawn = [];
    if (L && L.heat !== null) layers.heat(r, this.search, L.heat);
    if (L && L.diff) this.diffShown = layers.difference(r, L.diff.a, L.diff.b);
    if (view.showCone) {
      if (filters(this.opts)) overlay.cone(r, m.start, m.goal, this.opts.minCos);
      overlay.vector(r, m.start, m.goal);
    }
    if (L && L.numbers !== "off") this.numbersShown = layers.numbers(r, this.search, L.numbers, this.opts.algorithm === "improved" && !!this.opts.cosine && Number(this.opts.omega) !== 0);
    if (this.finished && this.finalFound) overlay.path(r, this.search.path(), m.width);
    if (L && L.cut) layers.cutPath(r, L.cut.path, L.cut.cells, m.width);
    if (view.exact) overlay.exactPath(r, view.exact, m.width);
    const cur = this.finished ? null : this.currentCell();
    if (cur !== null && cur !== undefined) {
      overlay.ring(r, { x: cur % m.width, y: Math.floor(cur / m.width) }, colors().current, 8);
    }
    // The cell the last event was about (a neighbour being opened, updated or filtered).
    const e = this.last;
    const about = e && (e.kind === "open" || e.kind === "update" || e.kind === "filter") ? e.cell : null;
    if (!this.finished && e && about !== null && about !== cur) {
      const color = e.kind === "filter" ? colors().filtered : colors().open;
      overlay.ring(r, { x: about % m.width, y: Math.floor(about / m.width) }, color, 6);
    }
    if (view.hover) {
      const info = this.search.inspect(view.hover.x, view.hover.y);
      overlay.parentLink(r, view.hover, info.parent);
      overlay.ring(r, view.hover, "#444", 6);
    }
    overlay.endpoint(r, m.start, colors().start, "S");
    overlay.endpoint(r, m.goal, colors().goal, "E");
  }

  /**
   * Fills the hover card for cell {x, y}.
   * @param {XY} cell
   * @param {MapModel} model
   */
  fillTip(cell, model) {
    if (!this.search) return;
    const i = this.search.inspect(cell.x, cell.y);
    const deg = degrees(i.cos);
    const where = model.isStart(cell.x, cell.y) ? " · S" : model.isGoal(cell.x, cell.y) ? " · E (goal)" : "";
    const rows = [
      `<b>(${cell.x}, ${cell.y})${where}</b> ${stateWord(i.state, this.opts.algorithm)}`,
      this.opts.algorithm === "improved" && this.opts.cosine
        ? `G ${fmt(i.g, 2)} · H ${fmt(i.h, 2)} · H₁ ${fmt(i.h - i.cosTerm, 3)} · F ${fmt(i.f, 3)}`
        : `G ${fmt(i.g, 2)} · H ${fmt(i.h, 2)} · F ${fmt(i.f, 2)}`,
      `cos θ ${i.cos.toFixed(3)} (${deg.toFixed(1)}°)` + (this.opts.algorithm === "improved" ? ` · ω·cos θ ${i.cosTerm.toFixed(3)}` : ""),
    ];
    if (i.parent) rows.push(`parent (${i.parent[0]}, ${i.parent[1]})`);
    if (this.opts.algorithm === "improved" && i.state !== "blocked") rows.push(`<span class="tip-why">${whyText(i, this.opts, model.isGoal(cell.x, cell.y))}</span>`);
    const html = rows.join("<br>");
    if (html !== this.tipHtml) {
      this.tipHtml = html;
      this.tip.innerHTML = html;
    }
  }

  /**
   * Live counters and, once finished, the verdict.
   * @param {Reference | undefined} ref the optimum
   */
  updateCounters(ref) {
    /** @param {string} k @param {string} v @param {string} [cls] */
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
    const planner = knownPlanner(this.opts.algorithm);
    set("expanded", int(c.expanded));
    const hasOpen = !(planner.counters && planner.counters.openSize === null);
    set("openSize", hasOpen ? int(c.openSize) : "n/a", hasOpen ? "" : "na");
    set("filtered", filters(this.opts) ? int(c.filtered) : "n/a", filters(this.opts) ? "" : "na");
    const done = this.finished;
    // What the canvas shows, for screen readers.
    this.canvas.setAttribute("aria-label", `Map of pane ${this.letter}, ${knownPlanner(this.opts.algorithm).label}: event ${this.eventIndex} of ${this.total}, ` +
      `${c.expanded} expanded, ${c.openSize} in OPEN` + (filters(this.opts) ? `, ${c.filtered} filtered` : "") +
      (done ? (this.finalFound ? `, path found, length ${fmt(this.finalLength, 2)}` : ", no path found") : ""));
    this.progress.textContent = `event ${int(this.eventIndex)} of ${this.runStale ? "… (the map changed: counted when you stop drawing)" : int(this.total)}` + (done ? " · finished" : "");
    if (!done) {
      set("length", "…");
      set("deviation", "…");
      set("result", "searching", "running");
      return;
    }
    if (this.finalFound) {
      set("length", fmt(this.finalLength, 2));
      set("result", "path found", "ok");
      this.root.classList.add("succeeded");
    } else {
      set("length", "none");
      set("result", "no path", "bad");
      this.root.classList.add("failed");
    }
    let dev = null;
    if (this.finalFound && this.finalLength !== null && ref && ref.found && ref.length !== null && ref.length > 0) dev = (this.finalLength - ref.length) / ref.length;
    set("deviation", dev === null ? "—" : dev < 1e-12 ? "optimal" : "+" + (dev * 100).toFixed(2) + " %", dev !== null && dev >= 1e-12 ? "warn" : "");
    this.showVerdict(c, ref, dev);
  }

  /**
   * What the strict filter did when it left no path, in words that fit the case: it dropped
   * every neighbour of S (OPEN ran empty after one expansion), or, on a map with no walls,
   * the cells every way to E passes, or the ways around the walls.
   * @param {wasm_bindgen.SearchCounters} c
   */
  strictFailure(c) {
    const n = count(c.filtered, "neighbour");
    if (c.expanded <= 1) return `The strict filter dropped every neighbour of S (${n}), so OPEN ran empty after S`;
    if (this.model && this.model.g.blockedCount() === 0) return `The strict filter dropped ${n} and with ${c.filtered === 1 ? "it" : "them"} every way to E`;
    return `The strict filter dropped ${n} and with ${c.filtered === 1 ? "it" : "them"} every way around the walls`;
  }

  /**
   * @param {wasm_bindgen.SearchCounters} c
   * @param {Reference | undefined} ref
   * @param {number | null} dev
   */
  showVerdict(c, ref, dev) {
    /** @param {string} cls @param {string} html */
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
        say("fail", `<strong>No path found — but one exists</strong> (${refName}: length ${fmt(ref.length, 2)}). ` +
          `${this.strictFailure(c)}: ` +
          `the paper's filter makes A* <em>incomplete</em>. Try filter “deferred”.`);
      } else if (this.opts.algorithm === "aco") {
        say("fail", `<strong>No ant reached E</strong>, but ${refName} finds a path of length ${fmt(ref.length, 2)}. More ants or iterations, or a larger β, help.`);
      } else {
        say("fail", `<strong>No path found, but ${refName} finds one</strong> (length ${fmt(ref.length, 2)}).`);
      }
    } else if (!this.finalFound) {
      say("info", `No path exists on this map: ${refName} finds none either.`);
    } else if (dev !== null && dev >= 1e-12) {
      say("warn", `<strong>The path is ${(dev * 100).toFixed(2)} % longer than the optimum</strong> (${fmt(this.finalLength, 2)} vs ${fmt(ref && ref.length, 2)}). ` +
        (this.opts.algorithm === "aco" ? "ACO keeps the best path its ants walked; nothing guarantees it is the shortest." : "") +
        (this.opts.algorithm === "improved" ? "H₁ = H − ω·cos θ is not consistent, so the first path to reach E need not be the shortest; how often depends on ω and the tie-break." : ""));
    } else if (this.opts.algorithm === "improved" && this.opts.filter !== "off" && c.filtered === 0) {
      say("info", "The filter never fired: every cell reached lies inside the cone. (With S and E at opposite corners the whole map is inside the 60° cone.)");
    } else if (this.opts.algorithm === "improved" && this.opts.filter === "deferred" && c.released > 0) {
      say("info", `OPEN ran empty ${int(c.released)} times; the deferred queue handed filtered cells back, so the search stayed complete.`);
    }
  }
}
