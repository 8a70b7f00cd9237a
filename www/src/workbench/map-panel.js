// The Map panel: the random-map form (size, obstacle rate, seed), start and goal as text,
// clear, load and save Moving AI .map files, and the line saying what the map is. It works on
// the map model alone; the panes follow the model's change events.
import { byId, download, inputById, touchFirst } from "../core/dom.js";
import { count, errText, fieldText, parseXY, trackTyped } from "../core/format.js";
import { clearMessage, guard, message } from "../core/messages.js";
import { catalog } from "../catalog.js";
import { MAX_PAGE_SIDE, MIN_SIDE } from "../map/model.js";

/** @typedef {import("../map/model.js").MapModel} MapModel */
/** @typedef {import("../map/model.js").ChangeKind} ChangeKind */

/** The largest seed the page takes, 2⁵³ − 1 (the largest whole number a JS number holds exactly), for people. */
const SEED_MAX_TEXT = Number.MAX_SAFE_INTEGER.toLocaleString("en-US");

/** The largest .map file read (a 1024×1024 map is about 1 MB). */
const MAX_FILE_BYTES = 20 * 1024 * 1024;

export class MapPanel {
  /** @param {MapModel} model */
  constructor(model) {
    this.model = model;
    // The page's side limit, within the core's.
    if (MAX_PAGE_SIDE > catalog().limits.maxSide) throw new Error(`the page's maps (${MAX_PAGE_SIDE}) are larger than the core allows (${catalog().limits.maxSide})`);
    for (const id of ["map-width", "map-height"]) {
      inputById(id).min = String(MIN_SIDE);
      inputById(id).max = String(MAX_PAGE_SIDE);
    }
    byId("size-help").textContent = `Cells per side (${MIN_SIDE}–${MAX_PAGE_SIDE}). The paper uses 80 × 80.`;
    if (touchFirst()) byId("tool-help").textContent = "Tap a cell to toggle a wall (as in the tour), drag to draw a line of them (Toggle: start on a wall to erase); touch and hold a cell to inspect it; drag S and E to move them. Hide this panel and a tap only inspects.";
    inputById("map-seed").max = String(Number.MAX_SAFE_INTEGER);
    byId("rate-help").textContent = `Share of blocked cells (0–0.9) and the random seed (a whole number from 0 to ${SEED_MAX_TEXT}): the same three numbers give the same map in the page and the CLI.`;
    /** rate and seed of the last random map (the form's values when the map is not random) */
    this.lastRandom = { rate: Number(inputById("map-rate").value), seed: Number(inputById("map-seed").value) };
    this.wire();
  }

  /**
   * The map changed: show it in the fields.
   * @param {ChangeKind} kind
   */
  mapChanged(kind) {
    this.fillEndpointFields();
    this.showMapInfo();
    // An error about what has now changed is stale: a refused start or goal once S or E moved
    // (or a new map came), a refused random-map field or a failed load once a map came.
    if (kind !== "walls") clearMessage("endpoint");
    if (kind === "grid") {
      clearMessage("random");
      clearMessage("load");
      for (const id of ["map-width", "map-height", "map-rate", "map-seed"]) inputById(id).removeAttribute("aria-invalid");
      this.fillMapForm();
    }
  }

  fillMapForm() {
    const src = this.model.source;
    inputById("map-width").value = String(this.model.width);
    inputById("map-height").value = String(this.model.height);
    if (src && src.kind === "random") {
      inputById("map-rate").value = String(src.rate);
      inputById("map-seed").value = String(src.seed);
      // The last random map's recipe: what a refused field shows again once the map is edited.
      this.lastRandom = { rate: src.rate, seed: src.seed };
    }
  }

  fillEndpointFields() {
    const m = this.model;
    for (const which of /** @type {const} */ (["start", "goal"])) {
      const input = inputById(which + "-xy");
      input.value = `${m[which].x}, ${m[which].y}`;
      input.removeAttribute("aria-invalid");
    }
  }

  showMapInfo() {
    const m = this.model, g = m.grid;
    if (!g) return;
    const walls = g.blockedCount();
    const src = m.source;
    const from = src && src.kind === "random" ? `random, seed ${src.seed}` : src && src.kind === "file" ? `from ${src.name}` : "edited";
    byId("map-info").textContent = `${m.width} × ${m.height} · ${count(walls, "wall")} (${((100 * walls) / (m.width * m.height)).toFixed(1)} %) · ${from}`;
  }

  /** A new random map from the form; a bad field is marked and reported, the map kept. */
  newMap() {
    const fields = ["map-width", "map-height", "map-rate", "map-seed"].map(inputById);
    for (const f of fields) f.removeAttribute("aria-invalid");
    const [width, height, rate, seed] = fields;
    const [w, h, r, s] = fields.map((f) => Number(f.value));
    /** @param {HTMLInputElement} input @param {string} text */
    const bad = (input, text) => {
      input.setAttribute("aria-invalid", "true");
      message(`${text.replace(/\.$/, "")} (got ${fieldText(input)}). The current map is kept.`, "error", "random");
      // The field shows the value in force again (still marked invalid).
      const kept = this.formInForce()[/** @type {"width" | "height" | "rate" | "seed"} */ (input.id.slice(4))];
      input.value = String(kept);
    };
    if (width.value === "" || !Number.isInteger(w) || w < MIN_SIDE || w > MAX_PAGE_SIDE) return bad(width, `Width must be a whole number from ${MIN_SIDE} to ${MAX_PAGE_SIDE}.`);
    if (height.value === "" || !Number.isInteger(h) || h < MIN_SIDE || h > MAX_PAGE_SIDE) return bad(height, `Height must be a whole number from ${MIN_SIDE} to ${MAX_PAGE_SIDE}.`);
    if (rate.value === "" || !(r >= 0 && r <= 0.9)) return bad(rate, "The obstacle rate must be a number from 0 to 0.9.");
    // Digits only, and no more than a double holds exactly (above, 2⁵³ + 1 would be read as 2⁵³).
    if (!/^\s*\d+\s*$/.test(seed.value) || !Number.isSafeInteger(s)) return bad(seed, `The seed must be a whole number from 0 to ${SEED_MAX_TEXT}.`);
    guard("New map", () => this.model.random(w, h, r, s), "random");
  }

  /**
   * What the random-map fields hold when no edit is pending: the map's size, and the rate
   * and seed of the current random map (or, on a loaded or edited map, the last ones used).
   */
  formInForce() {
    const src = this.model.source;
    if (src && src.kind === "random") this.lastRandom = { rate: src.rate, seed: src.seed };
    return { width: this.model.width, height: this.model.height, ...this.lastRandom };
  }

  wire() {
    for (const id of ["map-width", "map-height", "map-rate", "map-seed"]) trackTyped(inputById(id));
    byId("random-form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.newMap();
    });
    byId("next-seed").addEventListener("click", () => {
      const seed = inputById("map-seed");
      seed.value = String((Number(seed.value) || 0) + 1);
      this.newMap();
    });
    byId("clear-walls").addEventListener("click", () => guard("Clear", () => this.model.clearWalls()));
    for (const which of /** @type {const} */ (["start", "goal"])) {
      const input = inputById(which + "-xy");
      const apply = () => {
        const p = parseXY(input.value);
        const cur = this.model[which];
        if (p && p.x === cur.x && p.y === cur.y) return;
        if (!p) {
          input.setAttribute("aria-invalid", "true");
          message(`${which === "start" ? "Start" : "Goal"}: write the cell as “x, y” (e.g. 3, 7). It stays at (${cur.x}, ${cur.y}).`, "error", "endpoint");
          input.value = `${cur.x}, ${cur.y}`; // the field shows where it stays (still marked)
          return;
        }
        try {
          this.model.moveEndpoint(which, p.x, p.y);
          clearMessage("endpoint");
        } catch (e) {
          input.setAttribute("aria-invalid", "true");
          message(this.model.stays(which, errText(e)), "error", "endpoint");
          input.value = `${cur.x}, ${cur.y}`;
        }
      };
      input.addEventListener("change", apply);
      input.addEventListener("keydown", (e) => {
        if (e.key === "Enter") {
          e.preventDefault();
          apply();
        }
      });
    }
    // Load: FileReader works on file:// too.
    const file = inputById("load-map");
    byId("load-map-label").addEventListener("keydown", (e) => {
      if (e.key === "Enter" || e.key === " ") {
        e.preventDefault();
        file.click();
      }
    });
    file.addEventListener("change", () => {
      const f = file.files && file.files[0];
      file.value = "";
      if (f) this.loadFile(f);
    });
    byId("save-map").addEventListener("click", () => this.saveFile());
  }

  /**
   * Reads a .map file; a malformed one is reported and the current map stays.
   * @param {File} f
   */
  loadFile(f) {
    if (f.size > MAX_FILE_BYTES) {
      message(`Could not load ${f.name}: the file is ${(f.size / 1048576).toFixed(1)} MB; maps up to ${MAX_PAGE_SIDE}×${MAX_PAGE_SIDE} are a few MB at most. The current map is kept.`, "error", "load");
      return;
    }
    const reader = new FileReader();
    reader.onerror = () => message(`Could not read ${f.name}: ${reader.error}. The current map is kept.`, "error", "load");
    reader.onload = () => {
      try {
        const note = this.model.loadText(String(reader.result), f.name);
        clearMessage("load");
        message(`Loaded ${f.name} (${this.model.width} × ${this.model.height})${note ? "; " + note : ""}.`, note ? "warning" : "info", "load");
      } catch (e) {
        message(`Could not load ${f.name}: ${errText(e)}. The current map is kept.`, "error", "load");
      }
    };
    reader.readAsText(f);
  }

  saveFile() {
    const m = this.model;
    const src = m.source;
    const name = src && src.kind === "random" ? `random-${src.width}x${src.height}-${src.rate}-seed${src.seed}.map` : src && src.kind === "file" ? src.name.replace(/(\.map)?$/, ".map") : "drawn.map";
    download(m.toText(), name, "text/plain");
    message(`Saved ${name} (start and goal are not part of the .map format: they are ${m.start.x},${m.start.y} and ${m.goal.x},${m.goal.y}).`, "info", "save");
  }
}
