// What the workbench opens with and keeps: at start-up a link wins over what was saved, which
// wins over the default map; every change is saved (local storage) and mirrored in the URL
// hash. The storage and hash formats live in persist.js.
import { byId, inputById, selectById } from "../core/dom.js";
import { errText } from "../core/format.js";
import { clearMessage, guard, message } from "../core/messages.js";
import { defaultOptions, PLANNERS } from "../planners.js";
import { sliderToSpeed, speedToSlider } from "../view/timeline.js";
import { decodeHash, encodeHash, loadSaved, save } from "./persist.js";

/** @typedef {import("./app.js").App} App */
/** @typedef {import("./persist.js").LinkState} LinkState */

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
  return r instanceof HTMLInputElement ? r.value : "auto";
}

/**
 * Start-up: the settings, the planners and the map from the link, else from the last visit,
 * else the defaults; then the first build. A bad link or saved map is reported and skipped.
 * @param {App} app
 */
export function restore(app) {
  const s = loadSaved() || {};
  /** @type {LinkState} */
  let link = { panes: [null, null] };
  try {
    link = decodeHash(location.hash);
  } catch (e) {
    message(errText(e) + " — the rest of the link is ignored.", "error", "hash");
  }
  app.compare = link.compare !== undefined ? link.compare : s.compare !== undefined ? !!s.compare : true;
  app.showCone = s.showCone !== undefined ? !!s.showCone : true;
  inputById("compare").checked = app.compare;
  inputById("show-cone").checked = app.showCone;
  inputById("large-type").checked = !!s.largeType;
  setLarge(!!s.largeType);
  if (s.tool) {
    const r = document.querySelector(`input[name="tool"][value="${s.tool}"]`);
    if (r instanceof HTMLInputElement) r.checked = true;
  }
  if (s.stepUnit === "expand" || s.stepUnit === "event") selectById("pb-unit").value = s.stepUnit;
  const speedInput = inputById("pb-speed");
  const speed = Number.isFinite(s.speed) ? Number(s.speed) : sliderToSpeed(Number(speedInput.value));
  app.timeline.speed = speed;
  speedInput.value = String(speedToSlider(speed));
  app.panes.forEach((p, i) => {
    const saved = s.panes && s.panes[i];
    const opts = link.panes[i] || (saved && saved.algorithm && PLANNERS[saved.algorithm] ? { ...defaultOptions(saved.algorithm), ...saved } : p.opts);
    p.setOptions(opts);
    app.controls[i].set(opts);
  });
  app.applyCompare();

  app.timeline.t = Infinity; // open at the end of the search: both areas visible at once
  const m = app.model;
  let done = false;
  if (link.random) {
    const r = link.random;
    done = !!guard("Link", () => {
      m.random(r.width, r.height, r.rate, r.seed, r.keep || undefined);
      m.setEndpoints(r.start, r.goal);
      return true;
    }, "hash");
  }
  const map = s.map;
  if (!done && map && map.text) {
    done = !!guard("Saved map", () => {
      m.loadText(map.text, map.source && map.source.kind === "file" ? map.source.name : undefined);
      if (map.start && map.goal) m.setEndpoints(map.start, map.goal);
      if (map.source) m.source = map.source;
      return true;
    }, "saved");
  }
  if (!done) {
    const d = s.random || DEFAULT_MAP;
    guard("Default map", () => m.random(d.width, d.height, d.rate, d.seed));
  }
  app.mapPanel.fillMapForm();
  app.rebuildNow();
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
  });
  if (err) message("Not kept for the next visit: " + err + ".", "warning", "storage");
  else clearMessage("storage");
  updateHash(app);
}

/**
 * The URL hash for what is on screen (replaced, so the history does not fill up).
 * @param {App} app
 */
export function updateHash(app) {
  const hash = encodeHash(app.model, app.activePanes().map((p) => p.opts), app.compare);
  if (hash !== location.hash) history.replaceState(null, "", hash);
}

/** The "Copy link" button. @param {App} app */
export function wireShareLink(app) {
  byId("share-link").addEventListener("click", () => {
    updateHash(app);
    const link = location.href;
    const src = app.model.source;
    const done = () => message(src && src.kind === "random"
      ? "Link copied: it reproduces this random map, its start and goal, and both planners."
      : "Link copied. It holds the planners only: a drawn or loaded map is not in links (save it as a .map file).", "info", "share");
    if (navigator.clipboard && navigator.clipboard.writeText) navigator.clipboard.writeText(link).then(done, () => message("The link is in the address bar (copying was not allowed here).", "info", "share"));
    else message("The link is in the address bar.", "info", "share");
  });
}
