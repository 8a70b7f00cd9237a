// "For slides": the current view as a PNG, and the animation as a WebM video at a chosen
// speed: each frame composed, encoded with WebCodecs (VideoEncoder, VP8 or VP9) and given
// its exact timestamp, put into a WebM file by webm-muxer (bundled into the page's script),
// faster than real time and never dropping a frame; where a browser has no VideoEncoder,
// recorded with MediaRecorder in real time instead (it drops frames under load, the page
// says so). Both pictures are composed on a canvas of their own: the panes as drawn, each
// with its title and counters, the sentence comparing them, the overlays' caption, and the
// legend.
import { ArrayBufferTarget, Muxer } from "webm-muxer";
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

/** Frames a second of an encoded video, and how long its last frame stays (s). */
export const VIDEO_FPS = 30;
export const VIDEO_HOLD_S = 1.5;

/** Whether this browser encodes video itself (WebCodecs). */
export function hasVideoEncoder() {
  return typeof VideoEncoder === "function" && typeof VideoFrame === "function";
}

/**
 * The first of VP8 and VP9 this browser's VideoEncoder takes at this size, with the codec's
 * WebM name, or null.
 * @param {number} width
 * @param {number} height
 * @returns {Promise<{ config: VideoEncoderConfig, mux: string, name: string } | null>}
 */
async function encoderConfig(width, height) {
  for (const [codec, mux, name] of [["vp8", "V_VP8", "VP8"], ["vp09.00.10.08", "V_VP9", "VP9"]]) {
    /** @type {VideoEncoderConfig} */
    const config = { codec, width, height, bitrate: 4_000_000, framerate: VIDEO_FPS, latencyMode: "quality" };
    try {
      const s = await VideoEncoder.isConfigSupported(config);
      if (s.supported) return { config, mux, name };
    } catch {
      // not this one
    }
  }
  return null;
}

/**
 * The frames of a video of `total` events at `speed` events/s: frame k shows event
 * min(total, round(k · speed / fps)) at time k / fps; the end stays VIDEO_HOLD_S, and a last
 * frame at the very end makes the file's duration exactly frames / fps.
 * @param {number} total
 * @param {number} speed
 */
export function videoPlan(total, speed) {
  const moving = Math.ceil((total * VIDEO_FPS) / speed); // frames until the end is reached
  const hold = Math.round(VIDEO_HOLD_S * VIDEO_FPS);
  const last = moving + hold; // the index of the last frame
  return { moving, hold, frames: last + 1, duration: last / VIDEO_FPS, eventAt: (/** @type {number} */ k) => Math.min(total, Math.round((k * speed) / VIDEO_FPS)) };
}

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
    /** @type {{ stop: boolean } | null} an encoding under way (WebCodecs) */
    this.encoding = null;
    /** What the last video was made with, and what its duration must be. @type {{ via: string, frames: number, duration: number | null } | null} */
    this.made = null;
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
    this.videoButton = el("button", { type: "button", id: "export-video", text: "Video (WebM)", onclick: () => (this.recorder || this.encoding ? this.stop() : this.video()) });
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

  /**
   * The animation from event 0 to the end at the chosen speed, as WebM: encoded frame by
   * frame with WebCodecs where the browser has it, else recorded with MediaRecorder.
   */
  video() {
    if (hasVideoEncoder()) {
      this.encode().catch((e) => {
        this.status.textContent = "The video could not be made: " + errText(e);
        this.finishVideo();
      });
    } else this.record("This browser has no WebCodecs VideoEncoder: the video is recorded with MediaRecorder in real time, which drops frames when the machine is busy, so its length may not match the speed exactly. ");
  }

  /**
   * Puts the picture's size for a video (that of the end's frame, with a line to spare, even
   * sides for the encoder) and the timeline at event 0.
   */
  prepareVideo() {
    const app = this.app, tl = app.timeline;
    tl.pause();
    this.locked = null;
    this.mode = "video";
    tl.toEnd();
    app.drawNow();
    this.compose();
    const even = (/** @type {number} */ v) => v + (v % 2);
    this.locked = [even(this.canvas.width), even(this.canvas.height + Math.round(20 * (window.devicePixelRatio || 1)))];
    tl.seek(0);
    app.drawNow();
    this.compose();
  }

  /** Back to the page after a video (made, stopped or failed). */
  finishVideo() {
    this.recorder = null;
    this.encoding = null;
    this.recorded = this.locked;
    this.locked = null;
    this.mode = "png";
    this.videoButton.textContent = "Video (WebM)";
    this.app.requestDraw();
  }

  /**
   * WebCodecs: every frame composed at its event (videoPlan), encoded with its exact
   * timestamp and muxed into WebM; as fast as the encoder goes, a few frames queued at most.
   */
  async encode() {
    const app = this.app, tl = app.timeline;
    const speed = Number(this.speed.value) || 500;
    this.prepareVideo();
    const [W, H] = /** @type {[number, number]} */ (this.locked);
    // Marked before the first await, so that a second click meanwhile stops this video
    // instead of starting another.
    const job = { stop: false };
    this.encoding = job;
    const codec = await encoderConfig(W, H);
    if (job.stop) {
      this.finishVideo();
      return;
    }
    if (!codec) {
      this.encoding = null;
      this.mode = "png";
      this.locked = null;
      this.record("This browser's VideoEncoder takes neither VP8 nor VP9 at this size: the video is recorded with MediaRecorder in real time, which drops frames when the machine is busy, so its length may not match the speed exactly. ");
      return;
    }
    const plan = videoPlan(tl.total, speed);
    this.videoButton.textContent = "Stop the video";
    const muxer = new Muxer({ target: new ArrayBufferTarget(), video: { codec: codec.mux, width: W, height: H, frameRate: VIDEO_FPS }, firstTimestampBehavior: "strict" });
    /** @type {unknown} */
    let failed = null;
    const encoder = new VideoEncoder({ output: (chunk, meta) => muxer.addVideoChunk(chunk, meta), error: (e) => { failed = e; } });
    encoder.configure(codec.config);
    const us = (/** @type {number} */ k) => Math.round((k * 1e6) / VIDEO_FPS);
    let shown = -1;
    try {
      for (let k = 0; k < plan.frames; k++) {
        if (job.stop || failed) break;
        const t = plan.eventAt(k);
        if (t !== shown) {
          tl.moveTo(t);
          this.compose();
          shown = t;
        }
        const frame = new VideoFrame(this.canvas, { timestamp: us(k), duration: us(k + 1) - us(k) });
        encoder.encode(frame, { keyFrame: k % (2 * VIDEO_FPS) === 0 });
        frame.close();
        this.frames = k + 1;
        // A few frames in the encoder at most; the page is drawn and says how far it got.
        while (encoder.encodeQueueSize > 3 && !failed) await new Promise((ok) => setTimeout(ok, 1));
        if (k % 10 === 0) {
          this.status.textContent = `Encoding the video… frame ${(k + 1).toLocaleString("en")} of ${plan.frames.toLocaleString("en")} (event ${t.toLocaleString("en")} of ${tl.total.toLocaleString("en")})`;
          await new Promise((ok) => setTimeout(ok, 0));
        }
      }
      if (!failed) await encoder.flush();
    } finally {
      if (encoder.state !== "closed") encoder.close();
    }
    if (failed) throw failed;
    if (job.stop) {
      this.status.textContent = "Video stopped: nothing saved.";
      this.finishVideo();
      return;
    }
    muxer.finalize();
    const blob = new Blob([muxer.target.buffer], { type: "video/webm" });
    this.lastBlob = blob;
    this.made = { via: "webcodecs " + codec.name, frames: plan.frames, duration: plan.duration };
    this.finishVideo();
    this.save(blob, `cosine-astar-${speed}-events-per-s.webm`);
    this.status.textContent = `Video saved: ${Math.round(blob.size / 1024)} kB, ${W} × ${H}, ${speed.toLocaleString("en")} events/s: ${plan.frames.toLocaleString("en")} frames at ${VIDEO_FPS} frames/s, ${plan.duration.toFixed(2)} s (the end held ${VIDEO_HOLD_S} s; WebM, ${codec.name}, every frame at its exact time).`;
  }

  /**
   * MediaRecorder (where there is no VideoEncoder): the animation played in real time at the
   * chosen speed, a frame composed at most 20 times a second.
   * @param {string} why what the page says about this way of recording
   */
  record(why) {
    const type = webmType();
    if (!type || typeof this.canvas.captureStream !== "function") {
      this.status.textContent = why + "This browser cannot record video either (no MediaRecorder with WebM): export PNGs instead.";
      return;
    }
    const app = this.app, tl = app.timeline;
    const speed = Number(this.speed.value) || 500;
    this.prepareVideo();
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
      this.status.textContent = why + "Recording failed: " + errText(e);
      this.mode = "png";
      this.locked = null;
      this.canvas.remove();
      return;
    }
    this.recorder = rec;
    this.status.textContent = why;
    rec.ondataavailable = (e) => { if (e.data.size) chunks.push(e.data); };
    rec.onstop = () => {
      this.canvas.remove();
      this.finishVideo();
      const blob = new Blob(chunks, { type: "video/webm" });
      this.lastBlob = blob;
      this.made = { via: "mediarecorder", frames: this.frames, duration: null };
      if (!blob.size) {
        this.status.textContent = why + "The recording came out empty.";
        return;
      }
      this.save(blob, `cosine-astar-${speed}-events-per-s.webm`);
      this.status.textContent = why + `Video saved: ${Math.round(blob.size / 1024)} kB, ${this.canvas.width} × ${this.canvas.height}, ${speed.toLocaleString("en")} events/s (${type}, recorded in real time).`;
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
      this.status.textContent = why + `Recording… event ${tl.t.toLocaleString("en")} of ${tl.total.toLocaleString("en")}`;
      // The last frame stays a second and a half on screen.
      if (tl.atEnd && !endedAt) endedAt = now;
      if (endedAt && now - endedAt > 1500) rec.stop();
      else requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  stop() {
    if (this.encoding) this.encoding.stop = true;
    if (this.recorder && this.recorder.state !== "inactive") this.recorder.stop();
  }
}
