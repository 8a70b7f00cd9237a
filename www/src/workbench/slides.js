// "For slides": the current view as a PNG, and the animation as a WebM video recorded with
// MediaRecorder from a canvas, at a chosen speed. Both pictures are composed on a canvas of
// their own: the panes as drawn, each with its title and counters, the sentence comparing
// them, the overlays' caption, and the legend.
import { el } from "../core/dom.js";
import { errText } from "../core/format.js";
import { message } from "../core/messages.js";
import { colors, LEGEND } from "../palette.js";
import { Renderer } from "../view/render.js";

/** @typedef {import("./app.js").App} App */

/** The longer side of each map in the picture, CSS pixels: a slide's half for the PNG, less
 * for the video (the encoder is software in most browsers without a GPU: smaller frames
 * are dropped less on a busy machine). */
const MAP_SIDE = { png: 560, video: 360 };

/** Speeds offered for the video, events per second. */
const SPEEDS = [20, 100, 500, 2000, 10000];

/** The WebM type this browser records, or "". */
export function webmType() {
  if (typeof MediaRecorder === "undefined") return "";
  for (const t of ["video/webm;codecs=vp8", "video/webm;codecs=vp9", "video/webm"]) if (MediaRecorder.isTypeSupported(t)) return t;
  return "";
}

/**
 * Lines of `text` that fit in `width` at the context's font.
 * @param {CanvasRenderingContext2D} ctx
 * @param {string} text
 * @param {number} width
 */
function wrap(ctx, text, width) {
  const out = [];
  let line = "";
  for (const word of text.split(/\s+/)) {
    const next = line ? line + " " + word : word;
    if (line && ctx.measureText(next).width > width) {
      out.push(line);
      line = word;
    } else line = next;
  }
  if (line) out.push(line);
  return out;
}

export class Slides {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    this.canvas = document.createElement("canvas");
    /** The panes drawn again at the picture's size, off screen. */
    this.renderers = [0, 1].map(() => new Renderer(document.createElement("canvas")));
    /** @type {Blob | null} the last picture or video made (for the tests) */
    this.lastBlob = null;
    /** @type {MediaRecorder | null} */
    this.recorder = null;
    /** @type {[number, number] | null} the picture's size while recording (it cannot change) */
    this.locked = null;
    /** Frames handed to the recorder by the last recording. */
    this.frames = 0;
    /** @type {"png" | "video"} what compose() draws for */
    this.mode = "png";
    /** @type {[number, number] | null} the size of the last video */
    this.recorded = null;
    this.speed = el("select", { id: "video-speed", "aria-label": "Video speed" }, SPEEDS.map((s) => el("option", { value: s, text: `${s.toLocaleString("en")} events/s` })));
    this.speed.value = "500";
    this.status = el("p", { class: "help", id: "slides-status", "aria-live": "polite" });
    this.pngButton = el("button", { type: "button", id: "export-png", text: "PNG of this view", onclick: () => this.png() });
    this.videoButton = el("button", { type: "button", id: "export-video", text: "Video (WebM)", onclick: () => (this.recorder ? this.stop() : this.video()) });
    this.root = el("div", { class: "slides" }, [
      el("h3", { text: "For slides" }),
      el("p", { class: "help", text: "The panes as shown, with their titles, counters, the comparison and the legend." }),
      el("div", { class: "button-row" }, [this.pngButton, this.videoButton, this.speed]),
      this.status,
    ]);
  }

  /**
   * Each pane drawn again as it is now, at the picture's size (off screen, without the
   * hover marks), and the overlays' caption for those drawings; returns their canvases.
   */
  drawPanes() {
    const app = this.app, m = app.model, view = { ...app.currentView(), hover: null };
    const k = MAP_SIDE[this.mode] / Math.max(m.width, m.height);
    const out = app.activePanes().map((p, i) => {
      const r = this.renderers[i], keep = p.renderer;
      r.resize(Math.round(m.width * k) + 24, Math.round(m.height * k) + 24);
      p.renderer = r;
      try {
        p.draw(view);
      } finally {
        p.renderer = keep;
      }
      return r.canvas;
    });
    app.views.describe();
    return out;
  }

  /** Draws the current view on this.canvas (the page's own drawing is redone after). */
  compose() {
    const app = this.app, panes = app.activePanes();
    app.completeRuns(); // searches still catching up with an edit: brought up to date first
    const maps = this.drawPanes();
    const dpr = window.devicePixelRatio || 1, pad = Math.round(16 * dpr), gap = Math.round(24 * dpr);
    /** @param {number} px @param {number} [w] */
    const font = (px, w = 400) => `${w} ${Math.round(px * dpr)}px system-ui, sans-serif`;
    const mapsW = maps.reduce((s, c) => s + c.width, 0) + gap * (panes.length - 1);
    const W = Math.max(mapsW + 2 * pad, Math.round(640 * dpr));
    const c = this.canvas, ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext("2d"));
    // Text blocks first, measured at the width they get.
    ctx.font = font(15);
    const textW = W - 2 * pad;
    const strip = (/** @type {string} */ s) => s.replace(/<[^>]*>/g, "").replace(/&amp;/g, "&").replace(/&lt;/g, "<").replace(/&gt;/g, ">");
    const compare = wrap(ctx, strip(document.getElementById("compare-line")?.innerHTML || ""), textW);
    const caption = wrap(ctx, strip(app.views.caption.hidden ? "" : app.views.caption.innerHTML), textW);
    const line = Math.round(20 * dpr);
    const counterLines = (/** @type {import("../view/pane.js").Pane} */ p) => {
      ctx.font = font(13);
      const items = [...p.counters.querySelectorAll(".counter")].map((d) => `${d.querySelector("dt")?.textContent}: ${d.querySelector("dd")?.textContent}`);
      return wrap(ctx, items.join(" · ") + " · " + p.progress.textContent, maps[p.index === panes[0].index ? 0 : 1].width);
    };
    const counters = panes.map(counterLines);
    const maxCounters = Math.max(...counters.map((l) => l.length));
    ctx.font = font(13);
    const legendItems = LEGEND.map(([k, label]) => ({ color: colors()[k], label }));
    let lx = pad, legendRows = 1;
    for (const it of legendItems) {
      const w = 18 * dpr + ctx.measureText(it.label).width + 16 * dpr;
      if (lx + w > W - pad) { legendRows++; lx = pad; }
      lx += w;
    }
    const mapsH = Math.max(...maps.map((m) => m.height));
    let H = Math.round(pad + line * 1.3 + mapsH + line * (1 + maxCounters) + line * (compare.length + caption.length) + legendRows * line + pad + line);
    let Wc = W;
    if (this.locked) [Wc, H] = this.locked;
    // Setting the size clears the canvas (and would disturb a recording): only on a change.
    if (c.width !== Wc) c.width = Wc;
    if (c.height !== H) c.height = H;
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, c.width, c.height);
    ctx.fillStyle = "#111";
    ctx.textBaseline = "top";
    let y = pad;
    let x = Math.round((W - mapsW) / 2);
    panes.forEach((p, i) => {
      ctx.font = font(16, 700);
      ctx.fillStyle = "#111";
      ctx.fillText(p.title.textContent || "", x, y, maps[i].width);
      ctx.drawImage(maps[i], x, y + line * 1.3);
      ctx.font = font(13);
      ctx.fillStyle = "#333";
      counters[i].forEach((l, k) => ctx.fillText(l, x, y + line * 1.3 + mapsH + line * (0.4 + k), maps[i].width));
      x += maps[i].width + gap;
    });
    y += line * 1.3 + mapsH + line * (1 + maxCounters);
    ctx.font = font(15);
    ctx.fillStyle = "#111";
    for (const l of [...compare, ...caption]) {
      ctx.fillText(l, pad, y, textW);
      y += line;
    }
    ctx.font = font(13);
    lx = pad;
    for (const it of legendItems) {
      const w = 18 * dpr + ctx.measureText(it.label).width + 16 * dpr;
      if (lx + w > W - pad) { y += line; lx = pad; }
      ctx.fillStyle = it.color;
      ctx.fillRect(lx, y + 2 * dpr, 14 * dpr, 14 * dpr);
      ctx.strokeStyle = "#888";
      ctx.lineWidth = dpr;
      ctx.strokeRect(lx + 0.5, y + 2 * dpr + 0.5, 14 * dpr - 1, 14 * dpr - 1);
      ctx.fillStyle = "#222";
      ctx.fillText(it.label, lx + 18 * dpr, y + 2 * dpr);
      lx += w;
    }
    y += line;
    ctx.font = font(11);
    ctx.fillStyle = "#666";
    ctx.fillText(`Cosine A* workbench · ${app.model.width} × ${app.model.height} · event ${app.timeline.t.toLocaleString("en")} of ${app.timeline.total.toLocaleString("en")}`, pad, y + 4 * dpr, textW);
    return c;
  }

  /** The current view as a PNG download. */
  png() {
    this.app.drawNow();
    const c = this.compose();
    this.app.drawNow();
    c.toBlob((blob) => {
      if (!blob) {
        message("This browser could not make the PNG.", "error", "slides");
        return;
      }
      this.lastBlob = blob;
      this.save(blob, `cosine-astar-event-${this.app.timeline.t}.png`);
      this.status.textContent = `PNG saved: ${c.width} × ${c.height} pixels, ${Math.round(blob.size / 1024)} kB.`;
    }, "image/png");
  }

  /**
   * @param {Blob} blob
   * @param {string} name
   */
  save(blob, name) {
    const url = URL.createObjectURL(blob);
    const a = el("a", { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 60000);
  }

  /** Records the animation from event 0 to the end at the chosen speed, as WebM. */
  video() {
    const type = webmType();
    if (!type || typeof this.canvas.captureStream !== "function") {
      this.status.textContent = "This browser cannot record video (no MediaRecorder with WebM): export PNGs instead.";
      return;
    }
    const app = this.app, tl = app.timeline;
    const speed = Number(this.speed.value) || 500;
    tl.pause();
    // The picture keeps the size of the end's frame (text lines come and go as it plays),
    // with a line to spare.
    this.locked = null;
    this.mode = "video";
    tl.toEnd();
    app.drawNow();
    this.compose();
    this.locked = [this.canvas.width, this.canvas.height + Math.round(20 * (window.devicePixelRatio || 1))];
    tl.seek(0);
    app.drawNow();
    this.compose();
    // A frame exactly when one is composed (requestFrame), the held last one included. The
    // canvas is in the document while recording (out of sight): detached, chromium hands
    // the recorder hardly any frames.
    this.canvas.className = "recording-canvas";
    document.body.append(this.canvas);
    const stream = this.canvas.captureStream(0);
    const track = /** @type {CanvasCaptureMediaStreamTrack} */ (stream.getVideoTracks()[0]);
    /** @type {Blob[]} */
    const chunks = [];
    let rec;
    try {
      rec = new MediaRecorder(stream, { mimeType: type });
    } catch (e) {
      this.status.textContent = "Recording failed: " + errText(e);
      this.mode = "png";
      this.locked = null;
      this.canvas.remove();
      return;
    }
    this.recorder = rec;
    rec.ondataavailable = (e) => { if (e.data.size) chunks.push(e.data); };
    rec.onstop = () => {
      this.recorder = null;
      this.canvas.remove();
      this.recorded = this.locked;
      this.locked = null;
      this.mode = "png";
      this.videoButton.textContent = "Video (WebM)";
      const blob = new Blob(chunks, { type: "video/webm" });
      this.lastBlob = blob;
      if (!blob.size) {
        this.status.textContent = "The recording came out empty.";
        return;
      }
      this.save(blob, `cosine-astar-${speed}-events-per-s.webm`);
      this.status.textContent = `Video saved: ${Math.round(blob.size / 1024)} kB, ${this.canvas.width} × ${this.canvas.height}, ${speed.toLocaleString("en")} events/s (${type}).`;
    };
    rec.start(250);
    this.videoButton.textContent = "Stop recording";
    let last = performance.now(), acc = 0, endedAt = 0, lastFrame = 0;
    this.frames = 0;
    const frame = (/** @type {number} */ now) => {
      if (this.recorder !== rec) return;
      acc += ((now - last) * speed) / 1000;
      last = now;
      const n = Math.floor(acc);
      if (n > 0 && !tl.atEnd) {
        acc -= n;
        tl.seek(tl.t + n);
      }
      // At most 20 frames a second: a software encoder on a busy machine drops frames
      // (and time) when handed more.
      if (now - lastFrame >= 49) {
        lastFrame = now;
        this.compose();
        if (track.requestFrame) track.requestFrame();
        this.frames++;
        app.drawNow();
      }
      this.status.textContent = `Recording… event ${tl.t.toLocaleString("en")} of ${tl.total.toLocaleString("en")}`;
      // The last frame stays a second and a half on screen.
      if (tl.atEnd && !endedAt) endedAt = now;
      if (endedAt && now - endedAt > 1500) rec.stop();
      else requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  stop() {
    if (this.recorder && this.recorder.state !== "inactive") this.recorder.stop();
  }
}
