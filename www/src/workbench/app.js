// The workbench: the map model, two panes on a shared timeline, the editor, the "why"
// panels, the Exact and Experiment panels. Everything heavy happens in wasm; this class
// decides what to rebuild and when to redraw (at most once per animation frame). The Map
// panel, playback and keyboard, and start-up/persistence are modules of their own.
import { byId, el, inputById, selectById, touchFirst } from "../core/dom.js";
import { comparePercent, count, errText, fmt, int } from "../core/format.js";
import { clearMessage, guard, message, reserveMessageRoom } from "../core/messages.js";
import { wasm } from "../core/wasm.js";
import { Editor, touchHint } from "../map/editor.js";
import { MapModel } from "../map/model.js";
import { buildLegend } from "../palette.js";
import { defaultOptions, plannerSpec, referenceOptions } from "../planners.js";
import { Inspector } from "../view/inspector.js";
import { Pane } from "../view/pane.js";
import { narrate, Pseudocode } from "../view/pseudocode.js";
import { timeRedraw } from "../view/redraw-timing.js";
import { Timeline } from "../view/timeline.js";
import { PlannerControls } from "./controls.js";
import { ExactPanel } from "./exact.js";
import { ExperimentPanel } from "./experiment.js";
import { Disclosure } from "./disclosure.js";
import { Guide } from "./guide.js";
import { MapPanel } from "./map-panel.js";
import { Playback } from "./playback.js";
import { ViewsPanel } from "./views.js";
import { currentTool, followHash, keepUsersMap, mapOnScreen, markLesson, newHistoryEntry, persist, restore, setLarge, updateHash, wireShareLink } from "./restore.js";

/** @typedef {import("../planners.js").PaneOptions} PaneOptions */
/** @typedef {import("../view/pane.js").Reference} Reference */
/** @typedef {import("./lessons.js").Lesson} Lesson */
/** @typedef {import("../core/format.js").XY} XY */
/** @typedef {import("../map/model.js").ChangeKind} ChangeKind */

/** Main-thread time a frame may spend bringing searches up to date after edits (ms). */
const SLICE_MS = 12;

export class App {
  constructor() {
    this.model = new MapModel();
    this.panes = [new Pane(0, byId("pane-0")), new Pane(1, byId("pane-1"))];
    // A row of an OPEN list under the pointer marks its cell on both maps, as the map does.
    for (const p of this.panes) p.openView.onHover = (c) => this.setHover(c);
    this.controls = this.panes.map((_, i) => new PlannerControls(byId(`planner-${i}`), i, (opts) => this.setPaneOptions(i, opts)));
    this.compare = true;
    this.showCone = true;
    /** @type {XY | null} the cell under the pointer (or the keyboard cursor) */
    this.hover = null;
    /** @type {{ pane: number, x: number, y: number, w: number } | null} where the hover card goes */
    this.tipAt = null;
    /** @type {Record<number, Reference>} the optimum per neighbourhood (see refFor) */
    this.refs = {};
    /** @type {Record<number, wasm_bindgen.Search>} the searches that found it, kept for edits in place */
    this.refSearches = {};
    /** @type {Record<number, boolean>} a kept search that was edited and must be run again */
    this.refStale = {};
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.settleTimer = undefined;
    /** The timeline was at its end when an edit started a catch-up: it goes to the new end. */
    this.followEnd = false;
    /** Runs were completed in slices after a drag (the timeline is clamped to them after). */
    this.jobsRan = false;
    /** Main-thread ms spent editing walls since the last frame. */
    this.editMs = 0;
    /** Whether the last frame showed the panes as they were before edits being caught up with. */
    this.frozen = false;
    /** Main-thread ms a frame may spend catching up with edits, and the most events it may
     * do (tests make it small to watch a catch-up over many frames). */
    this.sliceMs = SLICE_MS;
    this.sliceMax = Infinity;
    /** Events per ms of the optimum's search in its last slice. */
    this.refRate = 1000;
    this.drawPending = false;
    this.rebuildPending = false;
    this.layoutPending = false;
    /** When the OPEN lists were last refreshed (ms, performance.now). */
    this.openShownAt = 0;
    /** @type {number | undefined} */
    this.rebuildMs = undefined;
    /** @type {{ median: number, max: number, runs: number } | undefined} */
    this.bench = undefined;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.persistTimer = undefined;
    /** @type {{ id: string, title: string, hash: string } | null} the lesson on screen, as its link names it */
    this.lessonMark = null;
    this.timeline = new Timeline(() => this.activePanes(), () => this.requestDraw(), () => this.completeRuns());
    // A finger edits the map only while its panel is shown: else a tap inspects (editor.js).
    const touchEdits = () => this.disclosure.open.has("map");
    this.editor = new Editor(this.model, currentTool, (c, e) => this.setHover(c, e), touchEdits);
    for (const p of this.panes) this.editor.attach(p.canvas, p.renderer);
    this.inspector = new Inspector(byId("inspector-body"), touchEdits);
    this.pseudo = new Pseudocode(byId("pseudo-code"), byId("pseudo-note"));
    buildLegend(byId("legend"));
    this.guide = new Guide(byId("lesson-bar"), (l) => this.applyLesson(l));
    this.timeline.stopBetween = (from, to) => this.guide.stopBetween(from, to);
    byId("version").textContent = "v" + wasm.version();

    this.exact = new ExactPanel(byId("exact"), this);
    this.experiment = new ExperimentPanel(byId("experiment"));
    this.experiment.onOpenMap = (f, config) => this.openFailure(f, config);
    this.mapPanel = new MapPanel(this.model);
    this.disclosure = new Disclosure(byId("more-bar"), () => {
      this.showTouchKeys();
      this.requestDraw(); // the inspector's hint says what a tap does now
      this.layoutSoon();
      this.persistSoon();
    });
    this.playback = new Playback(this);
    this.views = new ViewsPanel(byId("views"), byId("views-line"), this);
    this.model.onChange((kind, wall) => this.mapChanged(kind, wall));
    this.wireSettings();
    wireShareLink(this);
    reserveMessageRoom();
    const ro = new ResizeObserver(() => this.layoutSoon());
    ro.observe(byId("panes"));
    window.addEventListener("resize", () => this.layoutSoon());
    restore(this);
    followHash(this);
    this.showTouchKeys();
  }

  /** On a touch screen the keys line says what fingers do instead (no keyboard, no hover). */
  showTouchKeys() {
    if (!touchFirst()) return;
    byId("keys").textContent = `Tap Play, or Step for one event at a time. ${touchHint(this.disclosure.open.has("map"))}`;
  }

  activePanes() { return this.compare ? this.panes : [this.panes[0]]; }

  /**
   * @param {ChangeKind} kind
   * @param {import("../map/model.js").WallChange} [wall] the cell, for one wall edited
   */
  mapChanged(kind, wall) {
    // A cell under the pointer may not exist on the new map (a smaller size): forget it
    // until the pointer moves again.
    if (this.hover && !this.model.contains(this.hover.x, this.hover.y)) {
      this.hover = null;
      this.tipAt = null;
    }
    this.exact.mapChanged();
    // The lesson's stops were found on the map as it was (a lesson putting its own map on
    // screen starts them again after this).
    this.guide.leave();
    if (!(kind === "walls" && wall && this.editWall(wall))) this.requestRebuild();
    this.mapPanel.mapChanged(kind);
    if (kind === "grid") this.layoutSoon();
    this.persistSoon();
  }

  /**
   * One wall edited, incrementally: each pane's search takes it in place when it has not
   * looked at that cell yet (Search.setBlocked: the state is then exactly that of a new
   * search on the edited map); one that has is started over on the edited map and brought
   * back to the timeline's event (the new end, if it was at the end) in slices between
   * frames (Pane.catchUp, runJobs), the panes showing their last picture with the new walls
   * meanwhile; ACO is built again. The optimum is kept when its search never looked at the
   * cell, else found again (in slices too) when a finished pane needs it. What only the end
   * of a run gives (the timeline's length, the verdict) is brought up to date once the
   * edits stop (settle). Returns false when everything must be rebuilt.
   * @param {import("../map/model.js").WallChange} wall
   */
  editWall(wall) {
    const t0 = performance.now();
    try {
      return this.editWallNow(wall);
    } finally {
      this.editMs += performance.now() - t0; // taken off the next frame's catch-up slice
    }
  }

  /** @param {import("../map/model.js").WallChange} wall */
  editWallNow(wall) {
    if (this.rebuildPending || this.activePanes().some((p) => !p.search)) return false;
    const t = this.timeline.t, atEnd = t >= this.timeline.total;
    const results = this.activePanes().map((p) => ({ p, r: p.editWall(wall) }));
    const id = wall.y * this.model.width + wall.x;
    for (const k of Object.keys(this.refSearches)) {
      const nb = Number(k), s = this.refSearches[nb];
      const r = s.setBlocked(wall.x, wall.y, wall.blocked);
      if (r === "same") continue;
      if (r === "rebuild") {
        s.free();
        delete this.refSearches[nb];
      } else this.refStale[nb] = true; // on the edited map, to be run again (refFor)
      // A wall added off a shortest path leaves the optimum's length as it is (that path
      // still exists and walls make nothing shorter); anything else finds it again.
      const ref = this.refs[nb];
      if (!(ref && wall.blocked && ref.onPath && !ref.onPath.has(id))) delete this.refs[nb];
    }
    for (const { p, r } of results) {
      if (r === false) {
        // ACO is planned anew (and run to its end), then put where the timeline is.
        const err = p.build(this.model);
        if (err) message(`Pane ${p.letter} (${plannerSpec(p.opts.algorithm)?.label ?? p.opts.algorithm}) cannot run: ${err}`, "error", "pane-" + p.index);
        else clearMessage("pane-" + p.index);
        if (!atEnd) p.goTo(t);
        this.followEnd = this.followEnd || atEnd;
      } else if (r === "restarted") {
        // Back to where the timeline is (the end: the new end) a slice a frame (runJobs).
        p.catchUp(atEnd ? null : t);
        this.followEnd = this.followEnd || atEnd;
      }
    }
    // No pane left catching up (an ACO pane is planned anew at once): the timeline goes
    // where runJobs would put it, or nothing else would (runJobs runs only for a catch-up).
    if (!this.activePanes().some((p) => p.job)) {
      this.timeline.t = this.followEnd ? this.timeline.total : Math.min(this.timeline.t, this.timeline.total);
      this.followEnd = false;
    }
    this.requestDraw();
    clearTimeout(this.settleTimer);
    this.settleTimer = setTimeout(() => this.settle(), 200);
    return true;
  }

  /** Whether searches are being brought up to date after edits (the panes wait, drawn as they were). */
  get catchingUp() {
    return this.activePanes().some((p) => p.job) || this.refsToRun().length > 0;
  }

  /** The optima that a finished pane needs and an edit made stale: run again in slices too. */
  refsToRun() {
    if (this.activePanes().some((p) => p.job)) return [];
    return Object.keys(this.refSearches).map(Number).filter((nb) => !this.refs[nb] && this.activePanes().some((p) => p.finished && Number(p.opts.neighborhood) === nb));
  }

  /**
   * Slices of the searches' catch-up after edits, for at most SLICE_MS of this frame (each
   * slice sized by the events per ms its search did last); when the last one ends, the
   * timeline is put back (at the new end if it was at the end). Returns whether work is left.
   */
  runJobs() {
    // The edits since the last frame (the pointer handlers) count against this frame's share.
    const t0 = performance.now() - Math.min(this.editMs, this.sliceMs * 0.75);
    this.editMs = 0;
    let events = this.sliceMax;
    for (let slices = 0; ; slices++) {
      const left = this.sliceMs - (performance.now() - t0);
      const pane = this.activePanes().find((p) => p.job);
      const nb = pane ? null : this.refsToRun()[0];
      if (!pane && nb === undefined) break;
      if ((left <= 0.5 || events <= 0) && slices > 0) return true;
      const s = pane ? pane.search : this.refSearches[Number(nb)];
      if (!s) break;
      const rate = pane ? pane.rate : this.refRate;
      const n = Math.min(events, Math.max(200, Math.floor(rate * left)));
      const from = s.eventIndex, ts = performance.now();
      if (pane) pane.work(n);
      else {
        const want = from + n;
        if (s.seek(want) < want) this.refs[Number(nb)] = this.reference(Number(nb));
      }
      const dt = performance.now() - ts, did = Math.abs(s.eventIndex - from);
      events -= Math.max(1, did);
      if (dt > 0.3 && did > 100) {
        if (pane) pane.rate = did / dt;
        else this.refRate = did / dt;
      }
    }
    if (this.followEnd || this.jobsRan) {
      this.timeline.t = this.followEnd ? this.timeline.total : Math.min(this.timeline.t, this.timeline.total);
      this.followEnd = false;
    }
    // Done: the panes are drawn afresh (two full paints, the lists, the sentences) in the next
    // frame when this one has spent its share already, so no frame does both.
    return performance.now() - t0 > this.sliceMs / 3;
  }

  /** Everything the edits left to do, at once (before the clock moves, an export). */
  completeRuns() {
    let any = false;
    for (const p of this.activePanes()) {
      if (p.job || p.runStale) any = true;
      p.finishJob();
      if (p.runStale) p.completeRun();
    }
    if (this.followEnd) {
      this.timeline.t = this.timeline.total;
      this.followEnd = false;
    }
    if (any) this.requestDraw();
  }

  /** The edits have stopped (no drag going on): complete the runs in slices, update the link. */
  settle() {
    if (this.editor.drag) {
      this.settleTimer = setTimeout(() => this.settle(), 200);
      return;
    }
    const t = this.timeline.t;
    for (const p of this.activePanes()) {
      if (!p.runStale) continue;
      if (!p.job) p.catchUp(null, t);
      else if (p.job.phase === "to") p.catchUp(null, p.job.t);
    }
    this.jobsRan = true;
    this.requestDraw();
    updateHash(this);
  }

  /**
   * Puts a lesson on screen: its map, its planners, side by side, at event 0. The user's own
   * map it replaces is kept retrievable, as a link does.
   * @param {Lesson} l
   * @param {"button" | "link" | "start"} [by] what opened it, for the message and the history
   *   (a lesson picked by its button is a history entry of its own)
   */
  applyLesson(l, by = "button") {
    const before = mapOnScreen(this);
    const pushed = by === "button" && newHistoryEntry(this, l);
    const ok = guard(`Lesson “${l.title}”`, () => {
      this.compare = true;
      inputById("compare").checked = true;
      this.applyCompare();
      this.panes.forEach((p, i) => {
        const opts = /** @type {PaneOptions} */ ({ ...defaultOptions(l.panes[i].algorithm), ...l.panes[i] });
        p.setOptions(opts);
        this.controls[i].set(opts);
      });
      if (l.random) {
        const r = l.random;
        const ep = l.start && l.goal ? { start: l.start, goal: l.goal } : undefined;
        this.model.random(r.width, r.height, r.rate, r.seed, ep);
      } else if (l.map) {
        this.model.loadText(l.map(), `lesson-${l.id}.map`);
        this.model.setEndpoints(l.start, l.goal);
      }
      this.timeline.pause();
      this.timeline.t = 0;
      this.rebuildNow();
      markLesson(this, l);
      // The stops: where playing pauses by itself, with what to notice (the lesson bar).
      this.guide.start(l, this.activePanes());
      this.timeline.seek(0);
      this.persistSoon();
      return true;
    }, "lesson");
    // A lesson that could not be put on screen leaves no entry of its own: Back would do
    // nothing (the entry pushed holds what is still on screen).
    if (!ok && pushed) history.back();
    if (ok) {
      keepUsersMap(this, before, by === "link" ? `This link opened the lesson “${l.title}”` : `The lesson “${l.title}” replaced your map`);
      this.guide.update(0, this.activePanes(), false);
      requestAnimationFrame(() => this.scrollToPlayback());
    }
  }

  /**
   * Opens a map of the Experiment where a search failed, exactly as the run drew it: A* in
   * pane A, the search that failed in pane B (the run's tie-break, ω, c_min), at the end, so
   * the failure is on screen.
   * @param {wasm_bindgen.ExperimentFailure} f
   * @param {import("./experiment.js").PanelConfig} config
   */
  openFailure(f, config) {
    const ok = guard(`Experiment map (${Math.round(f.rate * 1000) / 10} %, map ${f.mapIndex})`, () => {
      const drawn = this.experiment.drawFailure(f, config);
      const o = config.options;
      /** @type {Record<string, Partial<PaneOptions>>} */
      const as = {
        "improved-strict": { algorithm: "improved", filter: "strict" },
        "improved-deferred": { algorithm: "improved", filter: "deferred" },
        "improved-off": { algorithm: "improved", filter: "off" },
      };
      // (ACO is never listed: its ants back up out of dead ends, so on a map where BFS finds a
      // path some ant always reaches E; tests/js/page_lessons.test.mjs checks it.)
      const b = as[f.algorithm] || { algorithm: f.algorithm };
      const opts = [{ algorithm: "astar" }, b].map((x) => /** @type {PaneOptions} */ ({ ...defaultOptions(String(x.algorithm)), tie: o.tie, omega: o.omega, minCos: o.minCos, ...x }));
      this.compare = true;
      inputById("compare").checked = true;
      this.applyCompare();
      this.panes.forEach((p, i) => {
        p.setOptions(opts[i]);
        this.controls[i].set(opts[i]);
      });
      this.model.loadText(drawn.text, `experiment-${Math.round(f.rate * 100)}pct-map${f.mapIndex}.map`);
      this.model.setEndpoints(drawn.start, drawn.goal);
      this.lessonMark = null;
      this.timeline.pause();
      this.timeline.t = 0;
      this.rebuildNow();
      this.timeline.toEnd();
      this.guide.other(`Experiment map ${f.mapIndex} at ${Math.round(f.rate * 1000) / 10} % obstacles: pane B (${f.algorithm}) found no path where A* found one.`, "Press Play to watch both searches from the start, or pick a lesson.");
      this.mapPanel.fillMapForm();
      this.persistSoon();
      return true;
    }, "experiment-map");
    if (ok) {
      message(`Experiment map ${f.mapIndex} at ${Math.round(f.rate * 1000) / 10} % obstacles (seed ${config.seed}, ${config.pairs} placement) is in the panes: ` +
        `pane B is the ${f.algorithm} search that found no path there.`, "info", "experiment-map");
      byId("playback").scrollIntoView({ block: "start" });
    }
  }

  /**
   * @param {number} i
   * @param {PaneOptions} opts
   */
  setPaneOptions(i, opts) {
    this.panes[i].setOptions(opts);
    this.requestRebuild();
    this.persistSoon();
  }

  applyCompare() {
    document.body.classList.toggle("single", !this.compare);
    byId("pane-1").hidden = !this.compare;
    byId("planner-1").hidden = !this.compare;
    const sel = selectById("pseudo-pane");
    const keep = sel.value;
    sel.replaceChildren(...this.activePanes().map((p) => el("option", { value: p.index, text: `pane ${p.letter}` })));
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
    // The rebuild puts the time itself: a catch-up it cuts short must not move it later.
    this.followEnd = false;
    this.dropRefs();
    for (const p of this.activePanes()) {
      const err = p.build(this.model);
      if (err) message(`Pane ${p.letter} (${plannerSpec(p.opts.algorithm)?.label ?? p.opts.algorithm}) cannot run: ${err}`, "error", "pane-" + p.index);
      else clearMessage("pane-" + p.index);
    }
    if (!this.compare) this.panes[1].dispose();
    this.rebuildMs = performance.now() - t0;
    if (wasAtEnd) this.timeline.t = this.timeline.total;
    this.timeline.rebuilt();
    // Anything but the lesson's own set-up turns its stops off.
    if (!updateHash(this).lesson) this.guide.leave();
  }

  /** Forgets the optimum (the map or the endpoints changed). */
  dropRefs() {
    for (const s of Object.values(this.refSearches)) s.free();
    this.refSearches = {};
    this.refStale = {};
    this.refs = {};
  }

  /**
   * The optimum for a neighbourhood (BFS on 4-grids, Dijkstra on 8-grids), found when
   * first needed on this map.
   * @param {number} nb
   * @returns {Reference}
   */
  refFor(nb) {
    if (!this.refs[nb]) this.refs[nb] = this.reference(nb);
    return this.refs[nb];
  }

  /**
   * The search behind the optimum, run to its end on the current map (for its path).
   * @param {number} nb
   * @returns {wasm_bindgen.Search | null}
   */
  refSearch(nb) {
    if (this.refStale[nb]) delete this.refs[nb];
    this.refFor(nb);
    return this.refSearches[nb] || null;
  }

  /**
   * Runs the optimum's search (the kept one when there is one: it follows the edits).
   * @param {number} nb
   * @returns {Reference}
   */
  reference(nb) {
    const opts = referenceOptions(nb);
    const name = opts.algorithm === "bfs" ? "BFS" : "Dijkstra";
    const m = this.model;
    try {
      const s = this.refSearches[nb] || new wasm.Search(m.g, m.start.x, m.start.y, m.goal.x, m.goal.y, opts);
      this.refSearches[nb] = s;
      delete this.refStale[nb];
      const r = s.run();
      const found = !!r.found;
      return { found, length: found ? r.length : null, name, onPath: found ? new Set(s.path()) : null };
    } catch (e) {
      return { found: false, length: null, name, error: errText(e) };
    }
  }

  // --- drawing -----------------------------------------------------------------------------
  requestDraw() {
    if (this.drawPending) return;
    this.drawPending = true;
    requestAnimationFrame(() => this.drawNow());
  }

  drawNow() {
    this.drawPending = false;
    const m = this.model;
    if (!m.grid) return;
    // Searches built on the previous map are never drawn over the new one (sizes differ).
    if (this.rebuildPending) this.rebuildNow();
    if (this.hover && !m.contains(this.hover.x, this.hover.y)) this.hover = null;
    const view = this.currentView();
    if (this.catchingUp && this.runJobs()) {
      // Edits are being caught up with: the panes show their last picture with the new walls
      // (the counters, lists and sentences wait for the searches); again next frame.
      for (const p of this.activePanes()) p.drawFrozen(view);
      this.frozen = true;
      this.placeTips();
      this.playback.update();
      this.requestDraw();
      return;
    }
    this.jobsRan = false;
    this.frozen = false;
    const now = performance.now();
    for (const p of this.activePanes()) {
      p.draw(view);
      p.updateCounters(p.finished ? this.refFor(Number(p.opts.neighborhood)) : undefined);
      // While playing, the lists follow at most 5 times a second (they cost a queue copy and
      // a table each); stepped or paused, every frame.
      if (!this.timeline.playing || now - (this.openShownAt || 0) > 200) p.openView.update(p.search, p.opts, this.hover);
    }
    if (!this.timeline.playing || now - (this.openShownAt || 0) > 200) this.openShownAt = now;
    this.views.describe();
    this.placeTips();
    this.guide.update(this.timeline.t, this.activePanes(), this.timeline.atEnd);
    this.updateCompareLine();
    this.playback.update();
    this.updateWhy();
    this.updateDebug();
  }

  /** What the panes draw besides their searches, now. @returns {import("../view/pane.js").View} */
  currentView() {
    return { model: this.model, showCone: this.showCone, hover: this.hover, exact: this.exact.overlayPath(), layers: (/** @type {Pane} */ p) => this.views.layersFor(p) };
  }

  /** One sentence comparing B with A at this moment of the timeline. */
  updateCompareLine() {
    const line = byId("compare-line");
    const [a, b] = this.panes;
    if (!this.compare || !a.search || !b.search) {
      line.textContent = "";
      line.hidden = true;
      return;
    }
    line.hidden = false;
    const ca = a.search.counters(), cb = b.search.counters();
    const d = comparePercent(cb.expanded, ca.expanded);
    const done = a.finished && b.finished;
    // ACO's ants move, they expand nothing: each pane counts in its own words, and moves
    // are not compared with expansions.
    const antsA = a.opts.algorithm === "aco", antsB = b.opts.algorithm === "aco";
    /** "<strong>1</strong> cell": the number in bold, the noun after it. @param {string} t */
    const strong = (t) => t.replace(/^(\S+)/, "<strong>$1</strong>");
    /** @param {string} who @param {number} k @param {boolean} ants */
    const did = (who, k, ants) => (ants ? `${who}'s ants made ${strong(count(k, "move"))}` : `${who} expanded ${strong(count(k, "cell"))}`);
    const parts = [antsA || antsB
      ? `${done ? "" : "So far "}${did("B", cb.expanded, antsB)}, ${did("A", ca.expanded, antsA)}`
      : `${done ? "" : "So far "}${did("B", cb.expanded, false)}, A <strong>${int(ca.expanded)}</strong>` +
        (d ? ` (${d})` : "")];
    if (done) {
      if (a.finalFound && b.finalFound) {
        const dl = Number(b.finalLength) - Number(a.finalLength);
        parts.push(Math.abs(dl) < 1e-9 ? "same path length" : `B's path is ${dl > 0 ? "longer" : "shorter"} by ${fmt(Math.abs(dl), 2)}`);
      } else if (a.finalFound !== b.finalFound) {
        parts.push(`<strong class="bad">only ${a.finalFound ? "A" : "B"} found a path</strong>`);
      } else parts.push("neither found a path");
    }
    line.innerHTML = parts.join(" · ") + ".";
  }

  /** The pane the pseudo-code and the event line follow. */
  followedPane() {
    const i = Number(selectById("pseudo-pane").value);
    return this.activePanes().find((p) => p.index === i) || this.panes[0];
  }

  updateWhy() {
    const fp = this.followedPane();
    /** @type {XY | null} */
    let cell = this.hover;
    /** @type {"hover" | "current"} */
    let src = "hover";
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
    this.pseudo.keepInView();
    const line = `${fp.letter}: ` + narrate(fp, this.model.width);
    const eventLine = byId("event-line");
    if (eventLine.textContent !== line) eventLine.textContent = line;
  }

  updateDebug() {
    const rows = [["map", `${this.model.width} × ${this.model.height}`]];
    for (const p of this.activePanes()) rows.push([`cells→canvas ${p.letter}`, `${p.drawMs.toFixed(2)} ms (last frame)`]);
    for (const p of this.activePanes()) if (p.search) rows.push([`search ${p.letter}`, `${int(p.total)} events, ${fmt((p.runMicros || 0) / 1000, 2)} ms to run`]);
    if (this.rebuildMs !== undefined) rows.push(["rebuild", `${this.rebuildMs.toFixed(1)} ms`]);
    if (this.bench) rows.push(["512² redraw", `rasterised: median ${this.bench.median.toFixed(2)} ms, max ${this.bench.max.toFixed(2)} ms (${this.bench.runs} runs)`]);
    byId("debug-out").replaceChildren(...rows.flatMap(([k, v]) => [el("dt", { text: k }), el("dd", { text: v })]));
  }

  /**
   * The cell under the pointer (null when it left the map) and where the pointer is.
   * @param {XY | null} c
   * @param {PointerEvent} [e] none for the keyboard cursor
   */
  setHover(c, e) {
    if (e && c) {
      const target = e.currentTarget instanceof HTMLElement ? e.currentTarget : null;
      const pane = this.panes[Number(target ? target.dataset.pane : 0)] || this.panes[0];
      const wrap = pane.canvasWrap.getBoundingClientRect();
      this.tipAt = { pane: pane.index, x: e.clientX - wrap.left, y: e.clientY - wrap.top, w: wrap.width };
    } else this.tipAt = null; // no pointer (keyboard cursor): no card by the pointer
    /** @param {XY | null} a @param {XY | null} b */
    const same = (a, b) => a === b || (!!a && !!b && a.x === b.x && a.y === b.y);
    if (same(c, this.hover)) {
      this.placeTips();
      return;
    }
    this.hover = c;
    this.requestDraw();
  }

  /** The hover card of the pane under the pointer; the other panes show none (nor while edits are caught up with). */
  placeTips() {
    const busy = this.catchingUp;
    for (const p of this.panes) {
      const t = this.tipAt, hover = this.hover;
      const on = !!(hover && t && t.pane === p.index && p.search && !busy);
      p.tip.hidden = !on;
      if (!on || !hover || !t) continue;
      p.fillTip(hover, this.model);
      const right = t.x + 18 + p.tip.offsetWidth < t.w;
      p.tip.style.left = (right ? t.x + 18 : Math.max(0, t.x - 18 - p.tip.offsetWidth)) + "px";
      p.tip.style.top = Math.max(0, t.y + 14) + "px";
    }
  }

  /** The header and "why" toggles, the debug panel, the tools. */
  wireSettings() {
    inputById("compare").addEventListener("change", () => {
      this.compare = inputById("compare").checked;
      this.applyCompare();
      this.rebuildNow();
      this.persistSoon();
    });
    inputById("show-cone").addEventListener("change", () => {
      this.showCone = inputById("show-cone").checked;
      this.requestDraw();
      this.persistSoon();
    });
    byId("pseudo-pane").addEventListener("change", () => this.requestDraw());
    inputById("large-type").addEventListener("change", () => {
      setLarge(inputById("large-type").checked);
      // The page stays where it is (the header in view): a lesson put on screen scrolls to
      // the playback bar, the switch does not.
      this.layoutSoon();
      this.persistSoon();
    });
    byId("bench-draw").addEventListener("click", () => {
      this.bench = timeRedraw(512, 512, 512, 60);
      this.updateDebug();
    });
    document.querySelectorAll('input[name="tool"]').forEach((r) => r.addEventListener("change", () => this.persistSoon()));
  }

  // --- layout --------------------------------------------------------------------------------
  layoutSoon() {
    if (this.layoutPending) return;
    this.layoutPending = true;
    requestAnimationFrame(() => {
      this.layoutPending = false;
      this.layout();
    });
  }

  /** Whether the page sizes the maps for the view scrolled to the playback bar (Large type on a short screen). */
  scrollsToPlayback() {
    return document.documentElement.classList.contains("large") && window.innerWidth > 760 && window.innerHeight < 1100;
  }

  /** In that view: scrolls the playback bar to the top (a lesson put on screen, Large type turned on). */
  scrollToPlayback() {
    if (this.scrollsToPlayback()) byId("playback").scrollIntoView({ block: "start" });
  }

  /** Sizes the canvases: as large as the column allows, within the window's height. */
  layout() {
    const m = this.model;
    const w = m.width || 1, h = m.height || 1;
    /** @type {{ p: Pane, cell: number, margin: number, dpr: number }[]} */
    const sizes = [];
    for (const p of this.activePanes()) {
      const boxW = p.canvasWrap.clientWidth;
      const top = p.canvasWrap.getBoundingClientRect().top + window.scrollY;
      // Leave room below for the counters (and keep a sensible minimum).
      // ... and for the head and first rows of the OPEN list, so that it is seen with the map.
      // On a short screen (1024 × 768) only the list's head: the maps keep the height.
      const listRoom = p.openView.root.open ? Math.min(110, Math.max(24, window.innerHeight - 800)) : 24;
      const below = p.counters.offsetHeight + p.progress.offsetHeight + 28 + listRoom;
      let boxH = Math.max(200, window.innerHeight - Math.max(top, 0) - below);
      // Large type on a short screen: size the maps for the view scrolled to the playback bar
      // (the lesson buttons above it scroll away; the "why" column is sticky), so maps,
      // pseudo-code and inspector share one screen.
      if (this.scrollsToPlayback()) boxH = Math.max(boxH, window.innerHeight - (top - byId("playback").getBoundingClientRect().top - window.scrollY) - below);
      // Phones: the panes are stacked and scroll; the map takes the width.
      if (window.innerWidth <= 600) boxH = Math.max(boxH, boxW);
      // Whole device pixels per cell once cells are a few pixels wide, and a canvas that is
      // exactly the map: no margins, even grid lines.
      const dpr = window.devicePixelRatio || 1;
      // The renderer keeps a margin round the map for the S and E markers (Renderer.layout).
      const margin = Math.round(9 * dpr * (document.documentElement.classList.contains("large") ? 1.5 : 1));
      let cell = Math.min((boxW * dpr - 2 * margin) / w, (boxH * dpr - 2 * margin) / h);
      if (cell >= 3) cell = Math.floor(cell);
      sizes.push({ p, cell, margin, dpr });
    }
    // Side by side the two maps are drawn at the same scale (a title that wraps in one pane
    // must not make its map smaller than the other's).
    const cell = Math.min(...sizes.map((x) => x.cell));
    for (const { p, margin, dpr } of sizes) p.renderer.resize(Math.max(40, (w * cell + 2 * margin) / dpr), Math.max(40, (h * cell + 2 * margin) / dpr));
    this.requestDraw();
  }

  // --- persistence ---------------------------------------------------------------------------
  persistSoon() {
    clearTimeout(this.persistTimer);
    this.persistTimer = setTimeout(() => persist(this), 250);
  }
}

