// What the workbench opens with and keeps: at start-up a link wins over what was saved, which
// wins over the default map; every change is saved (local storage) and mirrored in the URL
// hash. The storage and hash formats live in persist.js. What was saved is checked field by
// field; a link that replaces the user's own map keeps that map retrievable.
import { byId, inputById, selectById } from "../core/dom.js";
import { count, errText } from "../core/format.js";
import { clearMessage, guard, message } from "../core/messages.js";
import { defaultOptions, plannerSpec } from "../planners.js";
import { sliderToSpeed, speedToSlider } from "../view/timeline.js";
import { LESSONS, lessonByName, lessonNames } from "./lessons.js";
import { decodeHash, dropPrevious, encodeHash, hasSaved, loadPrevious, loadSaved, MAX_LINK_MAP_CHARS, save, savePrevious, TOOLS } from "./persist.js";

/** @typedef {import("./app.js").App} App */
/** @typedef {import("./persist.js").LinkState} LinkState */
/** @typedef {import("./persist.js").SavedState} SavedState */
/** @typedef {import("./lessons.js").Lesson} Lesson */
/** @typedef {NonNullable<SavedState["map"]>} SavedMap */

/** The map of a first visit. */
export const DEFAULT_MAP = { width: 48, height: 48, rate: 0.2, seed: 1 };

/**
 * Large type (projector mode): rem-based sizes follow the root font size.
 * @param {boolean} on
 */
export function setLarge(on) {
  document.documentElement.classList.toggle("large", on);
  document.body.classList.toggle("large", on);
}

/** The drawing tool chosen in the Map panel. */
export function currentTool() {
  const r = document.querySelector('input[name="tool"]:checked');
  return r instanceof HTMLInputElement && TOOLS.includes(r.value) ? r.value : "auto";
}

/**
 * Whether a saved map is the user's own work (drawn, edited or loaded), not one the page
 * makes again from a recipe (a random map, a lesson's map).
 * @param {SavedMap} map
 */
const isUsersOwn = (map) => !map.source || map.source.kind === "edited" || (map.source.kind === "file" && !/^lesson-/.test(map.source.name));

/**
 * Puts a saved map (text, endpoints, where it came from) on screen. An endpoint on a wall or
 * outside moves to the nearest free cell; the returned note says so.
 * @param {App} app
 * @param {SavedMap} map
 * @returns {string}
 */
function putMap(app, map) {
  const m = app.model;
  m.loadText(map.text, map.source && map.source.kind === "file" ? map.source.name : undefined);
  const note = m.placeEndpoints(map.start, map.goal);
  m.source = map.source || { kind: "edited" };
  return note;
}

/**
 * The map on screen, as it is saved (null before the first map).
 * @param {App} app
 * @returns {SavedMap | null}
 */
export function mapOnScreen(app) {
  const m = app.model;
  return m.grid ? { text: m.toText(), start: { ...m.start }, goal: { ...m.goal }, source: m.source } : null;
}

/**
 * Another map replaced `before` (a link, a lesson): when that was the user's own map, keep it
 * retrievable (“Your previous map”, kept across visits) and say so.
 * @param {App} app
 * @param {SavedMap | null} before
 * @param {string} opened what put the new map on screen, as a sentence ("This link opened …")
 */
export function keepUsersMap(app, before, opened) {
  const m = app.model;
  if (!before || !isUsersOwn(before) || !m.grid || before.text === m.toText()) return;
  // One map is kept aside: an older one, different, is replaced, and the message says so.
  const older = previousMap();
  const replaced = older && older.text !== before.text ? ` It takes the place of the map kept before (${mapSize(older.text)}).` : "";
  // Where the browser refuses to store it (a huge map, storage off), it is kept for this visit.
  keptInMemory = savePrevious(before) ? null : before;
  const mine = [before.source && before.source.kind === "file" ? before.source.name : "", mapSize(before.text)].filter(Boolean).join(", ");
  const until = keptInMemory ? " until you leave this page (the browser refused to store it: save it as a .map file to keep it)" : "";
  message(`${opened}. Your own map${mine ? ` (${mine})` : ""} is kept${until}: “Your previous map” in the Map panel puts it back.${replaced}`, "warning", "link-replaced",
    { label: "Restore my map", run: () => restorePrevious(app) });
  showPreviousButton(app);
}

/** The map kept aside when the browser refused to store it (null otherwise). @type {SavedMap | null} */
let keptInMemory = null;

/** The map kept aside: stored, or for this visit only. */
function previousMap() {
  return keptInMemory || loadPrevious();
}

/** Forgets the map kept aside, wherever it is. */
function forgetPrevious() {
  keptInMemory = null;
  dropPrevious();
}

/**
 * "W × H" of a map's text ("" when its header is not the usual one).
 * @param {string} text
 */
function mapSize(text) {
  const g = /^type .*\nheight (\d+)\nwidth (\d+)/.exec(text);
  return g ? `${g[2]} × ${g[1]}` : "";
}

/**
 * The "Your previous map" button of the Map panel: shown while a map the user made is kept
 * aside (a link replaced it); a click puts it back.
 * @param {App} app
 */
export function showPreviousButton(app) {
  let b = document.getElementById("previous-map");
  const prev = previousMap();
  if (!prev) {
    if (b) b.hidden = true;
    return;
  }
  if (!(b instanceof HTMLButtonElement)) {
    const saveButton = document.getElementById("save-map");
    if (!saveButton || !saveButton.parentElement) return;
    const nb = document.createElement("button");
    nb.type = "button";
    nb.id = "previous-map";
    nb.title = "Your own map from before you opened a link: click to put it back";
    nb.addEventListener("click", () => restorePrevious(app));
    saveButton.parentElement.append(nb);
    b = nb;
  }
  const size = mapSize(prev.text);
  b.textContent = "Your previous map" + (size ? ` (${size})` : "");
  b.hidden = false;
}

/**
 * Puts back the map kept aside when a link replaced it.
 * @param {App} app
 */
export function restorePrevious(app) {
  const prev = previousMap();
  if (!prev) {
    message("There is no previous map to restore.", "info", "previous");
    showPreviousButton(app);
    return;
  }
  const note = guard("Your previous map", () => putMap(app, prev), "previous");
  if (note === undefined) return;
  forgetPrevious();
  app.lessonMark = null;
  app.mapPanel.fillMapForm();
  app.rebuildNow();
  app.persistSoon();
  showPreviousButton(app);
  clearMessage("link-replaced");
  message("Your previous map is back" + (note ? ` (${note})` : "") + ".", note ? "warning" : "info", "previous");
}

/**
 * Start-up: the settings, the planners and the map from the link, else from the last visit,
 * else the defaults; then the first build. Whatever is bad in the link or in what was saved
 * is reported and skipped, the rest is used, and the page always ends with a drawn map.
 * @param {App} app
 */
export function restore(app) {
  const { state: s, dropped } = loadSaved();
  if (dropped.length) {
    message(`Some of what this browser kept from the last visit was not valid and is left out: ${dropped.join("; ")}. Everything else is restored.`, "warning", "saved-dropped");
  }
  /** @type {LinkState} */
  let link = { panes: [null, null] };
  try {
    link = decodeHash(location.hash);
  } catch (e) {
    message(errText(e) + " — the rest of the link is ignored.", "error", "hash");
  }
  /** @type {Lesson | undefined} */
  let lesson;
  if (link.lesson !== undefined) {
    lesson = lessonByName(link.lesson);
    if (!lesson) message(`link: there is no lesson “${link.lesson.slice(0, 40)}” (lessons: ${lessonNames()}) — the link is ignored.`, "error", "hash");
  } else if (!hasSaved() && !location.hash.replace(/^#/, "")) {
    // A first visit (nothing kept, nothing in the link) starts teaching: the first lesson at
    // event 0, with the sentence saying what to do.
    lesson = LESSONS[0];
  }
  app.showCone = s.showCone !== undefined ? s.showCone : true;
  inputById("show-cone").checked = app.showCone;
  inputById("large-type").checked = !!s.largeType;
  setLarge(!!s.largeType);
  if (s.tool) {
    for (const r of document.querySelectorAll('input[name="tool"]')) if (r instanceof HTMLInputElement && r.value === s.tool) r.checked = true;
  }
  if (s.stepUnit === "expand" || s.stepUnit === "event") selectById("pb-unit").value = s.stepUnit;
  app.disclosure.set(link.panels || s.panels || []);
  const speedInput = inputById("pb-speed");
  const speed = s.speed !== undefined ? s.speed : sliderToSpeed(Number(speedInput.value));
  app.timeline.speed = speed;
  speedInput.value = String(speedToSlider(speed));
  setPlanners(
    app,
    link.compare !== undefined ? link.compare : s.compare !== undefined ? s.compare : true,
    app.panes.map((p, i) => {
      const saved = s.panes && s.panes[i];
      return link.panes[i] || (saved && saved.algorithm && plannerSpec(saved.algorithm) ? { ...defaultOptions(saved.algorithm), ...saved } : p.opts);
    }),
  );

  app.timeline.t = Infinity; // open at the end of the search: both areas visible at once
  const m = app.model;
  const saved = s.map;
  let done = false;
  /** what replaced the saved map, for the message */
  let replacedBy = "";
  if (lesson) {
    const l = lesson;
    app.applyLesson(l, "start");
    app.timeline.seek(0); // the first build found an empty timeline "at its end"
    done = !!m.grid;
    replacedBy = `the lesson “${l.title}”`;
  } else {
    replacedBy = openLinkMap(app, link);
    done = replacedBy !== "";
  }
  if (done && saved) keepUsersMap(app, saved, `This link opened ${replacedBy}`);
  if (!done && saved) {
    const note = guard("Saved map", () => putMap(app, saved), "saved");
    done = note !== undefined;
    if (note) message(`Your saved map is kept, but its ${note}.`, "warning", "saved-endpoints");
  }
  if (!done) {
    const d = s.random || DEFAULT_MAP;
    done = !!guard("Default map", () => { m.random(d.width, d.height, d.rate, d.seed); return true; });
    if (!done) m.random(DEFAULT_MAP.width, DEFAULT_MAP.height, DEFAULT_MAP.rate, DEFAULT_MAP.seed);
  }
  showPreviousButton(app);
  app.mapPanel.fillMapForm();
  if (!lesson) app.rebuildNow();
  // A link followed opens at event 0 with a sentence; a reload, or a hash that is what was
  // saved (the page writes its state into its own address), opens as the page was left.
  const nav = navigationType();
  const own = nav === "reload" || (!!saved && !!m.grid && saved.text === m.toText() && samePoint(saved.start, m.start) && samePoint(saved.goal, m.goal));
  if (!lesson && replacedBy && !own) {
    const fromTour = nav === "navigate" && /(^|\/)tour\.html/.test(document.referrer.split(/[?#]/)[0]);
    openedAtStart(app, fromTour);
  }
}

/** How this page was reached ("navigate", "reload", "back_forward", …; "" when unknown). */
function navigationType() {
  const nav = /** @type {PerformanceNavigationTiming | undefined} */ (performance.getEntriesByType("navigation")[0]);
  return nav ? nav.type : "";
}

/**
 * @param {{ x: number, y: number } | null} a
 * @param {{ x: number, y: number } | null} b
 */
const samePoint = (a, b) => !!a && !!b && a.x === b.x && a.y === b.y;

/**
 * A link's map is on screen: it starts at event 0 (what the reader clicked is to be watched,
 * not its end), and the lesson bar says what it is.
 * @param {App} app
 * @param {boolean} fromTour the link was a tour figure's (the page was opened from the tour)
 */
function openedAtStart(app, fromTour) {
  app.timeline.seek(0);
  const active = app.activePanes().length;
  app.guide.other(linkSentence(app, fromTour), `It starts at event 0: press Play (Space) to watch ${active > 1 ? "both searches" : "the search"}, or pick a lesson.`);
}

/**
 * What a link (not a lesson) put on screen, for the lesson bar's sentence: the map and the
 * planners (openedAtStart adds that it starts at event 0). A link from the tour says so.
 * @param {App} app
 * @param {boolean} fromTour
 */
function linkSentence(app, fromTour) {
  const m = app.model, src = m.source;
  const map = src && src.kind === "random"
    ? `a random ${m.width} × ${m.height} map (${Math.round(src.rate * 1000) / 10} % walls, seed ${src.seed})`
    : `a ${m.width} × ${m.height} map with ${count(m.grid ? m.grid.blockedCount() : 0, "wall")}`;
  const active = app.activePanes();
  const panes = active.map((p) => `${p.letter}: ${p.title.textContent.replace(/^\S+ · /, "")}`).join(", ");
  const from = fromTour ? "The tour's figure, opened here: " : "This link opened ";
  return `${from}${map}, S (${m.start.x}, ${m.start.y}), E (${m.goal.x}, ${m.goal.y}), with ${panes}.`;
}

/**
 * Puts the map a link carries (packed, or a random recipe) on screen; returns what it is, for
 * the messages ("" when the link has no map or it could not be used: that is reported).
 * @param {App} app
 * @param {LinkState} link
 */
function openLinkMap(app, link) {
  const m = app.model;
  if (link.map) {
    const lm = link.map;
    const ok = guard("Link", () => {
      m.loadText(lm.text, lm.name || "link");
      const note = m.placeEndpoints(lm.start, lm.goal);
      m.source = lm.name ? { kind: "file", name: lm.name } : { kind: "edited" };
      if (note) message(`Link: ${note}.`, "warning", "link-endpoints");
      return true;
    }, "hash");
    return ok ? "the map it carries" : "";
  }
  if (link.random) {
    const r = link.random;
    const ok = guard("Link", () => {
      m.random(r.width, r.height, r.rate, r.seed, r.keep || undefined);
      const note = m.placeEndpoints(r.start, r.goal);
      if (note) message(`Link: ${note}.`, "warning", "link-endpoints");
      return true;
    }, "hash");
    return ok ? "a random map" : "";
  }
  return "";
}

/**
 * The page follows its address: a hash set by hand, by a script or by a link clicked in the
 * same tab is opened as a link opened fresh is, the user's own map kept retrievable. The page
 * writes its own hash with history.replaceState, which fires no hashchange; a hash that
 * already says what is on screen changes nothing.
 * @param {App} app
 */
export function followHash(app) {
  /** @param {string} hash */
  const follow = (hash) => {
    if (hash === currentLink(app).hash) return;
    /** @type {LinkState} */
    let link;
    try {
      link = decodeHash(hash);
    } catch (err) {
      message(errText(err) + " — the link is ignored.", "error", "hash");
      return;
    }
    if (carriesLink(link)) openLink(app, link);
  };
  // The hash as it was set (a save may have written the page's own since: it does not win).
  // Back and Forward between the entries a lesson pushed fire it too: those entries always
  // differ in their hash (the page pushes none that does not), so popstate is not listened to,
  // which would open each such hash twice.
  window.addEventListener("hashchange", (e) => follow(new URL(e.newURL).hash));
}

/**
 * Puts planners on screen: side by side or not (`undefined` keeps it), and each pane's options
 * where given (a pane without keeps its own), in the panes and their controls.
 * @param {App} app
 * @param {boolean | undefined} compare
 * @param {(import("../planners.js").PaneOptions | null | undefined)[]} opts per pane
 */
function setPlanners(app, compare, opts) {
  if (compare !== undefined) {
    app.compare = compare;
    inputById("compare").checked = compare;
  }
  app.panes.forEach((p, i) => {
    const o = opts[i];
    if (!o) return;
    p.setOptions(o);
    app.controls[i].set(o);
  });
  app.applyCompare();
}

/**
 * Whether a decoded hash says anything a link says (a lesson, a map, planners, sections): the
 * page's own anchors (the skip link's #playback) and a bare # do not, and leave the page alone.
 * @param {LinkState} l
 */
function carriesLink(l) {
  return l.lesson !== undefined || !!l.map || !!l.random || l.panes.some(Boolean) || l.compare !== undefined || !!l.panels;
}

/**
 * Opens a link followed in the same tab, as a link opened fresh is.
 * @param {App} app
 * @param {LinkState} link
 */
function openLink(app, link) {
  clearMessage("hash");
  // A link's sections are as it says, none named being the default view; a lesson's link
  // names none (it is the lesson's name alone), so it leaves them as they are.
  if (link.panels || link.lesson === undefined) app.disclosure.set(link.panels || []);
  if (link.lesson !== undefined) {
    const l = lessonByName(link.lesson);
    if (l) app.applyLesson(l, "link");
    else message(`link: there is no lesson “${link.lesson.slice(0, 40)}” (lessons: ${lessonNames()}) — the link is ignored.`, "error", "hash");
    return;
  }
  const before = mapOnScreen(app);
  setPlanners(app, link.compare, link.panes);
  app.lessonMark = null;
  app.timeline.pause();
  app.timeline.t = Infinity;
  const replacedBy = openLinkMap(app, link);
  app.mapPanel.fillMapForm();
  app.rebuildNow();
  if (replacedBy) {
    openedAtStart(app, false);
    keepUsersMap(app, before, `This link opened ${replacedBy}`);
  }
  app.persistSoon();
}

/**
 * Saves the map and every setting for the next visit, and updates the link.
 * @param {App} app
 */
export function persist(app) {
  const m = app.model;
  if (!m.grid) return;
  const err = save({
    map: { text: m.toText(), start: m.start, goal: m.goal, source: m.source },
    panes: app.panes.map((p) => p.opts),
    compare: app.compare,
    speed: app.timeline.speed,
    showCone: app.showCone,
    largeType: document.body.classList.contains("large"),
    tool: currentTool(),
    stepUnit: app.playback.stepUnit,
    panels: app.disclosure.get(),
  });
  if (err) message("Not kept for the next visit: " + err + ".", "warning", "storage");
  else clearMessage("storage");
  updateHash(app);
}

/**
 * The link for what is on screen: a lesson by name while it is as the lesson put it, else
 * the map and the planners.
 * @param {App} app
 * @returns {{ hash: string, tooLarge: number, lesson: string | null }}
 */
export function currentLink(app) {
  const full = encodeHash(app.model, app.activePanes().map((p) => p.opts), app.compare);
  const mark = app.lessonMark;
  if (mark && mark.hash === full.hash) return { hash: "#lesson=" + mark.id, tooLarge: 0, lesson: mark.title };
  // The sections shown travel too (a lesson's link stays its name alone).
  const shownPanels = app.disclosure.get();
  return { ...full, hash: full.hash + (shownPanels.length ? "&show=" + shownPanels.join(",") : ""), lesson: null };
}

/**
 * Remembers that a lesson is on screen as it put it, so the link names the lesson until
 * something changes.
 * @param {App} app
 * @param {Lesson} l
 */
export function markLesson(app, l) {
  const full = encodeHash(app.model, app.activePanes().map((p) => p.opts), app.compare);
  app.lessonMark = { id: l.id, title: l.title, hash: full.hash };
  updateHash(app);
}

/**
 * A lesson the user picks is a history entry of its own, so Back returns to what was on
 * screen before: that entry is brought up to date (the saved hash lags a moment) and a copy of
 * it pushed, which the lesson's set-up then rewrites (replaceState) to its own link. The
 * lesson already on screen, picked again, pushes nothing.
 * @param {App} app
 * @param {Lesson} l
 * @returns {boolean} whether an entry was pushed
 */
export function newHistoryEntry(app, l) {
  const here = updateHash(app);
  if (here.hash === "#lesson=" + l.id) return false;
  history.pushState(null, "", here.hash);
  return true;
}

/**
 * The URL hash for what is on screen (replaced, so the history does not fill up); returns the
 * link (its `lesson` is the lesson's title while the lesson is on screen as it put it).
 * @param {App} app
 */
export function updateHash(app) {
  const link = currentLink(app);
  if (link.hash !== location.hash) history.replaceState(null, "", link.hash);
  return link;
}

/** The "Copy link" button. @param {App} app */
export function wireShareLink(app) {
  byId("share-link").addEventListener("click", () => {
    updateHash(app);
    const link = location.href;
    const { tooLarge, lesson } = currentLink(app);
    const src = app.model.source;
    const what = lesson
      ? `Link copied: it opens the lesson “${lesson}” at its first event.`
      : tooLarge
        ? `Link copied, without the map: packed, this map takes ${tooLarge.toLocaleString("en")} characters and a link carries at most ${MAX_LINK_MAP_CHARS.toLocaleString("en")}. The link holds the planners only; save the map as a .map file to share it.`
        : src && src.kind === "random"
          ? "Link copied: it reproduces this random map, its start and goal, and both planners."
          : "Link copied: it holds this map (packed into the link), its start and goal, and both planners.";
    /** @type {"warning" | "info"} */
    const kind = tooLarge ? "warning" : "info";
    const done = () => message(what, kind, "share");
    const here = (/** @type {string} */ why) => message(what.replace(/^Link copied/, "The link is in the address bar" + why), kind, "share");
    if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(link).then(done, () => here(" (copying was not allowed here)"));
    else here("");
  });
}
