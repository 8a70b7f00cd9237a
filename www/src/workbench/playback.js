// Playback: the buttons, the scrubber, the speed slider and the step unit, and the page's
// keyboard (Space, ← →, Home, End). A step is one event of every pane, or, with the unit
// "1 expansion", up to the next expansion of the pane the pseudo-code follows.
import { byId, selectById, inputById } from "../core/dom.js";
import { int } from "../core/format.js";
import { sliderToSpeed } from "../view/timeline.js";

/** @typedef {import("./app.js").App} App */

const PLAY_ICON = "M4 2v12l10-6z";
const PAUSE_ICON = "M3 2h4v12H3z M9 2h4v12H9z";

/**
 * On a phone the playback sticks at the top with its step unit and speed (its first row there)
 * scrolled away above it: keeps --pb-hidden (that row's height) and --pb-stuck (what stays in
 * view) on the root, so that the bar sticks by its buttons and what the page or the browser
 * scrolls into view lands below it (css: scroll-padding-top). Both are 0 where the bar does
 * not stick.
 */
function reservePlaybackRoom() {
  const bar = byId("playback"), buttons = bar.querySelector(".pb-buttons");
  const root = document.documentElement.style;
  let last = "";
  const update = () => {
    let hidden = 0, stuck = 0;
    if (buttons instanceof HTMLElement && getComputedStyle(bar).position === "sticky") {
      // The rows above the buttons, less a sliver of the bar's own top edge.
      hidden = Math.max(0, buttons.offsetTop - 4);
      stuck = Math.ceil(bar.offsetHeight - hidden);
    }
    const key = hidden + "|" + stuck;
    if (key === last) return;
    last = key;
    root.setProperty("--pb-hidden", `${hidden}px`);
    root.setProperty("--pb-stuck", `${stuck}px`);
  };
  new ResizeObserver(update).observe(bar);
  window.addEventListener("resize", update);
  update();
}

export class Playback {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.wireButtons();
    this.wireKeyboard();
    reservePlaybackRoom();
  }

  /** Step unit: "event" (all panes one event) or "expand" (to the followed pane's next expansion). */
  get stepUnit() { return selectById("pb-unit").value; }

  wireButtons() {
    const app = this.app, tl = app.timeline;
    byId("pb-play").addEventListener("click", () => tl.toggle());
    byId("pb-step").addEventListener("click", () => this.stepForward(1));
    byId("pb-back").addEventListener("click", () => this.stepBack(1));
    byId("pb-unit").addEventListener("change", () => app.persistSoon());
    byId("pb-reset").addEventListener("click", () => tl.toStart());
    byId("pb-end").addEventListener("click", () => tl.toEnd());
    const scrub = inputById("pb-scrub");
    scrub.addEventListener("input", () => { tl.pause(); tl.seek(Number(scrub.value)); });
    const speed = inputById("pb-speed");
    speed.addEventListener("input", () => {
      tl.speed = sliderToSpeed(Number(speed.value));
      speed.setAttribute("aria-valuetext", `${tl.speed} events per second`);
      this.showSpeed();
      app.persistSoon();
    });
    tl.speed = sliderToSpeed(Number(speed.value));
    this.showSpeed();
  }

  showSpeed() { byId("pb-speed-out").textContent = `${int(this.app.timeline.speed)} / s`; }

  /** The buttons, scrubber and position as the timeline is now. */
  update() {
    const tl = this.app.timeline;
    const total = tl.total;
    const scrub = inputById("pb-scrub");
    scrub.max = String(total);
    scrub.value = String(tl.t);
    scrub.setAttribute("aria-valuetext", `event ${tl.t} of ${total}`);
    byId("pb-pos").textContent = `event ${int(tl.t)} / ${int(total)}`;
    const play = byId("pb-play");
    const mode = tl.playing ? "pause" : tl.atEnd ? "replay" : "play";
    if (play.dataset.mode !== mode) {
      play.dataset.mode = mode;
      const d = mode === "pause" ? PAUSE_ICON : PLAY_ICON;
      play.innerHTML = `<svg class="icon" viewBox="0 0 16 16" aria-hidden="true" focusable="false"><path d="${d}"/></svg><span>${mode === "pause" ? "Pause" : mode === "replay" ? "Replay" : "Play"}</span>`;
    }
    play.setAttribute("aria-label", tl.playing ? "Pause" : "Play");
    play.setAttribute("aria-pressed", tl.playing ? "true" : "false");
    for (const [id, off] of /** @type {[string, boolean][]} */ ([["pb-back", tl.t === 0], ["pb-reset", tl.t === 0], ["pb-step", tl.atEnd], ["pb-end", tl.atEnd]])) {
      /** @type {HTMLButtonElement} */ (byId(id)).disabled = off;
    }
  }

  /** @param {number} n steps */
  stepForward(n) {
    const tl = this.app.timeline;
    tl.pause();
    const p = this.app.followedPane();
    if (this.stepUnit !== "expand" || !p.search || p.finished) return tl.step(n);
    for (let k = 0; k < n && !p.finished; k++) {
      do p.goTo(p.eventIndex + 1);
      while (!p.finished && !(p.last && p.last.kind === "expand"));
    }
    tl.seek(p.eventIndex);
  }

  /** @param {number} n steps */
  stepBack(n) {
    const tl = this.app.timeline;
    tl.pause();
    const p = this.app.followedPane();
    if (this.stepUnit !== "expand" || !p.search || tl.t > p.total) return tl.back(n);
    // Walk back to the n-th expansion before now (each goTo back is a replay in wasm).
    let t = tl.t;
    for (let k = 0; k < n && t > 0; k++) {
      do p.goTo(--t);
      while (t > 0 && !(p.last && p.last.kind === "expand"));
    }
    tl.seek(t);
  }

  wireKeyboard() {
    const tl = this.app.timeline;
    document.addEventListener("keydown", (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      const t = e.target instanceof HTMLElement ? e.target : null;
      const tag = t && t.tagName;
      const typing = tag === "INPUT" || tag === "SELECT" || tag === "TEXTAREA";
      // Range sliders and text fields keep their own keys; buttons keep Space/Enter.
      if (typing && !(t instanceof HTMLInputElement && (t.type === "checkbox" || t.type === "radio") && e.key !== " ")) return;
      const n = e.shiftKey ? 10 : 1;
      switch (e.key) {
        case " ":
          if (tag === "BUTTON" || (t && t.getAttribute("role") === "button") || typing) return;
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
}
