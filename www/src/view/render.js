// Drawing the cell states: the panes' pixels are made in Rust (search.paint into this
// renderer's ImageData, one pixel a cell), put into a 1-pixel-per-cell canvas and scaled up
// without smoothing. Nothing allocates per frame.
import { colors } from "../palette.js";

/**
 * @param {CanvasRenderingContext2D | null} ctx
 * @returns {CanvasRenderingContext2D}
 */
function need2d(ctx) {
  if (!ctx) throw new Error("this browser gives no 2D canvas");
  return ctx;
}

export class Renderer {
  /** @param {HTMLCanvasElement} canvas the visible canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = need2d(canvas.getContext("2d", { alpha: false }));
    this.cells = document.createElement("canvas");
    this.cellsCtx = need2d(this.cells.getContext("2d"));
    /** The 1-pixel-per-cell image the cells are painted into. */
    this.image = this.cellsCtx.createImageData(1, 1);
    this.w = 0;
    this.h = 0;
    /** Layout in device pixels: cell size and the map's top-left corner. */
    this.cell = 1;
    this.ox = 0;
    this.oy = 0;
    this.dpr = 1;
    /** Size of markers and labels relative to normal (larger in large-type mode). */
    this.ui = 1;
    /** Device pixels kept free round the map (see layout). */
    this.margin = 0;
    /** @type {wasm_bindgen.Search | null} the search `image` shows, at event `paintedAt` */
    this.painted = null;
    this.paintedAt = -1;
    /** @type {number[]} cells changed in place since (walls edited without a new search) */
    this.dirty = [];
    /** A second 1-pixel-per-cell image for overlays (made when first used). */
    this.layer = document.createElement("canvas");
    this.layerCtx = need2d(this.layer.getContext("2d"));
    /** @type {ImageData | null} */
    this.layerData = null;
    /** @type {[number, string, string][]} the numbers drawn on cells last: cell, text, colour */
    this.numbersDrawn = [];
  }

  /** The overlay image, of the map's size. */
  get layerImage() {
    if (!this.layerData || this.layerData.width !== this.w || this.layerData.height !== this.h) {
      this.layer.width = this.w;
      this.layer.height = this.h;
      this.layerData = this.layerCtx.createImageData(this.w, this.h);
    }
    return this.layerData;
  }

  /**
   * The overlay image scaled over the cells (grid lines on top again).
   * @param {number} alpha
   */
  drawLayer(alpha) {
    this.layerCtx.putImageData(this.layerImage, 0, 0);
    const ctx = this.ctx;
    ctx.save();
    ctx.globalAlpha = alpha;
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.layer, this.ox, this.oy, this.cell * this.w, this.cell * this.h);
    ctx.restore();
    if (this.cell >= 7) this.drawGridLines();
  }

  /**
   * Sets the canvas to `cssW`×`cssH` CSS pixels (sharp on high-DPI screens).
   * @param {number} cssW
   * @param {number} cssH
   */
  resize(cssW, cssH) {
    const dpr = window.devicePixelRatio || 1;
    const W = Math.max(1, Math.round(cssW * dpr));
    const H = Math.max(1, Math.round(cssH * dpr));
    if (this.canvas.width !== W || this.canvas.height !== H) {
      this.canvas.width = W;
      this.canvas.height = H;
    }
    this.canvas.style.width = cssW + "px";
    this.canvas.style.height = cssH + "px";
    this.dpr = dpr;
    this.ui = document.documentElement.classList.contains("large") ? 1.5 : 1;
    this.layout();
  }

  /**
   * Fits a w×h map into the canvas, centred.
   * @param {number} w
   * @param {number} h
   */
  setMapSize(w, h) {
    if (w !== this.w || h !== this.h) {
      this.w = w;
      this.h = h;
      this.cells.width = w;
      this.cells.height = h;
      this.image = this.cellsCtx.createImageData(w, h);
      this.painted = null;
    }
    this.layout();
  }

  layout() {
    if (!this.w) return;
    const W = this.canvas.width, H = this.canvas.height;
    // A margin round the map, as wide as the S and E markers' smallest radius and a bit:
    // markers on edge cells stay whole, and the cone's edges can be seen leaving the map.
    this.margin = Math.min(Math.round(9 * this.dpr * this.ui), Math.floor(Math.min(W, H) / 8));
    const m = this.margin;
    this.cell = Math.min((W - 2 * m) / this.w, (H - 2 * m) / this.h);
    // Whole device pixels per cell when cells are big, so the grid lines are even.
    if (this.cell >= 3) this.cell = Math.floor(this.cell);
    this.ox = Math.floor((W - this.cell * this.w) / 2);
    this.oy = Math.floor((H - this.cell * this.h) / 2);
  }

  /**
   * Centre of cell (x, y) in device pixels.
   * @param {number} x
   * @param {number} y
   * @returns {[number, number]}
   */
  center(x, y) {
    return [this.ox + (x + 0.5) * this.cell, this.oy + (y + 0.5) * this.cell];
  }

  /**
   * The cell under a pointer event (CSS pixels relative to the canvas), or null.
   * @param {number} clientX
   * @param {number} clientY
   * @returns {{ x: number, y: number } | null}
   */
  cellAt(clientX, clientY) {
    const r = this.canvas.getBoundingClientRect();
    const px = (clientX - r.left) * (this.canvas.width / r.width);
    const py = (clientY - r.top) * (this.canvas.height / r.height);
    const x = Math.floor((px - this.ox) / this.cell);
    const y = Math.floor((py - this.oy) / this.cell);
    if (x < 0 || y < 0 || x >= this.w || y >= this.h) return null;
    return { x, y };
  }

  /**
   * Draws a wasm Search's cells as the base layer, the pixels made in Rust
   * (`search.paint(imageData)`, the legend's palette; S and E are painted too, under their
   * markers). Returns the time taken in ms (paint + putImageData + scaled drawImage).
   * @param {wasm_bindgen.Search} search
   */
  drawSearch(search) {
    const t0 = performance.now();
    const at = search.eventIndex;
    if (this.painted === search && this.paintedAt === at) {
      // The same search at the same event: only cells edited in place since have changed.
      this.patch(search);
    } else {
      search.paint(this.image);
      this.cellsCtx.putImageData(this.image, 0, 0);
      this.painted = search;
      this.paintedAt = at;
    }
    this.dirty.length = 0;
    return this.blit(t0);
  }

  /**
   * Cell `id` changed in place (a wall edited without a new search): the next drawSearch
   * of the same search at the same event repaints only such cells.
   * @param {number} id
   */
  invalidateCell(id) { this.dirty.push(id); }

  /**
   * Repaints the dirty cells (their colours as search.paint gives them) into the image and
   * the 1-px canvas.
   * @param {wasm_bindgen.Search} search
   */
  patch(search) {
    if (!this.dirty.length) return;
    const d = this.image.data, w = this.w;
    let x0 = w, y0 = this.h, x1 = -1, y1 = -1;
    for (const id of this.dirty) {
      const x = id % w, y = Math.floor(id / w);
      const c = search.cellRgba(x, y), i = id * 4;
      d[i] = c >>> 24;
      d[i + 1] = (c >>> 16) & 255;
      d[i + 2] = (c >>> 8) & 255;
      d[i + 3] = c & 255;
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    }
    this.cellsCtx.putImageData(this.image, 0, 0, x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  }

  /**
   * The 1-px canvas scaled onto the visible one; ms since t0.
   * @param {number} t0
   */
  blit(t0) {
    const ctx = this.ctx;
    ctx.fillStyle = "#e8e8e8";
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.cells, this.ox, this.oy, this.cell * this.w, this.cell * this.h);
    if (this.cell >= 7) this.drawGridLines();
    return performance.now() - t0;
  }

  /** Thin lines between cells (only when cells are big enough to see them). */
  drawGridLines() {
    const ctx = this.ctx, c = this.cell;
    ctx.beginPath();
    for (let x = 0; x <= this.w; x++) {
      const X = this.ox + x * c + 0.5;
      ctx.moveTo(X, this.oy);
      ctx.lineTo(X, this.oy + this.h * c);
    }
    for (let y = 0; y <= this.h; y++) {
      const Y = this.oy + y * c + 0.5;
      ctx.moveTo(this.ox, Y);
      ctx.lineTo(this.ox + this.w * c, Y);
    }
    ctx.strokeStyle = colors().grid;
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  /**
   * Draws a message across an empty canvas (e.g. a pane whose planner could not start).
   * @param {string} text
   */
  drawMessage(text) {
    const ctx = this.ctx;
    ctx.fillStyle = "#f3f3f3";
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.fillStyle = "#8a1c00";
    ctx.font = `${Math.round(14 * this.dpr)}px system-ui, sans-serif`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(text, this.canvas.width / 2, this.canvas.height / 2, this.canvas.width * 0.9);
  }
}
