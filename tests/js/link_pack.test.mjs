// The map packed into a link (issue 11, defect 5) straight from the grid's bits (wasm
// Grid.blockedBits), without the map's text form: the same value the text-form packer wrote
// (so every link written before still opens), exact cell by cell up to 1024², and the length a
// too-large map would take (the page's "without the map" message) still exact.
import { test } from "node:test";
import assert from "node:assert/strict";
import { wasmInNode } from "./page_helpers.mjs";
import { decodeHash, encodeHash, MAX_LINK_MAP_CHARS, packGrid, packMap, unpackMap } from "../../www/src/workbench/persist.js";

const wasm = wasmInNode();

/** The packer as it was (commit fe01048): through the map's .map text. */
function textPack(text) {
  const lines = text.split("\n");
  const rows = lines.slice(lines.indexOf("map") + 1).filter((l) => l.length > 0);
  const height = rows.length, width = rows[0].length;
  const cells = new Uint8Array(width * height);
  rows.forEach((r, y) => { for (let x = 0; x < width; x++) cells[y * width + x] = ".GS".includes(r[x]) ? 0 : 1; });
  const bits = new Uint8Array(Math.ceil(cells.length / 8));
  for (let i = 0; i < cells.length; i++) if (cells[i]) bits[i >> 3] |= 0x80 >> (i & 7);
  const runs = [];
  let cur = 0, n = 0;
  const push = (v) => { while (v >= 0x80) { runs.push((v & 0x7f) | 0x80); v >>>= 7; } runs.push(v); };
  for (let i = 0; i < cells.length; i++) {
    if (cells[i] === cur) n++;
    else { push(n); cur = cells[i]; n = 1; }
  }
  push(n);
  const b64 = (bytes) => Buffer.from(bytes).toString("base64url");
  return `${width}x${height}` + (runs.length < bits.length ? "r" + b64(Uint8Array.from(runs)) : "b" + b64(bits));
}

/** A seeded generator (mulberry32). */
function rng(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const cellsOf = (g) => {
  const out = [];
  for (let y = 0; y < g.height; y++) for (let x = 0; x < g.width; x++) out.push(g.isBlocked(x, y) ? 1 : 0);
  return out;
};

test("Grid.blockedBits is the cells row-major, high bit first, padded with 0", () => {
  const g = wasm.Grid.fromMap("type octile\nheight 3\nwidth 3\nmap\n.@.\n@..\n..@\n");
  assert.deepEqual([...g.blockedBits()], [0b0101_0000, 0b1000_0000]);
  g.free();
});

test("packing from the grid writes exactly what the text-form packer wrote, on every kind of map", () => {
  const r = rng(11);
  let seen = { r: 0, b: 0 };
  const sizes = [[2, 2], [3, 7], [8, 8], [9, 5], [17, 3], [31, 31], [64, 48], [100, 37], [255, 2]];
  for (const [w, h] of sizes) {
    for (const rate of [0, 0.001, 0.02, 0.2, 0.5, 0.95]) {
      const g = wasm.Grid.empty(w, h);
      for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) if (r() < rate) g.setBlocked(x, y, true);
      // Whole bytes of walls and of free cells, and runs of 127, 128 and 16384 (varint edges).
      if (rate === 0.95) for (let i = 0; i < Math.min(w * h, 300); i++) g.setBlocked(i % w, Math.floor(i / w), false);
      const want = textPack(g.toMap());
      const got = packGrid(g);
      assert.equal(got.value, want, `${w}×${h} at ${rate}`);
      assert.equal(got.length, want.length);
      assert.equal(packMap(g.toMap()), want);
      seen[want[want.indexOf("x") + String(h).length + 1]]++;
      // Decoded, cell by cell.
      const back = wasm.Grid.fromMap(unpackMap(got.value).text);
      assert.deepEqual(cellsOf(back), cellsOf(g), `${w}×${h} at ${rate}: cell by cell`);
      back.free();
      g.free();
    }
  }
  assert.ok(seen.r > 5 && seen.b > 5, `both forms were written: ${JSON.stringify(seen)}`);
  // Long runs: 127, 128, 16383, 16384 free cells before a wall.
  for (const at of [127, 128, 16383, 16384, 200 * 200 - 1]) {
    const g = wasm.Grid.empty(200, 200);
    g.setBlocked(at % 200, Math.floor(at / 200), true);
    assert.equal(packGrid(g).value, textPack(g.toMap()), `one wall after ${at} free cells`);
    g.free();
  }
});

test("a 1024² drawn map round-trips through the link cell by cell", () => {
  const g = wasm.Grid.empty(1024, 1024);
  const r = rng(3);
  // Strokes as a mouse draws them (lines of walls, some diagonal, some crossing) and a block:
  // what fits in a link at this size (a diagonal costs a run pair a row).
  for (let y = 600; y < 700; y++) for (let x = 100; x < 900; x++) g.setBlocked(x, y, true);
  for (let x = 0; x < 1000; x++) g.setBlocked(x, 300, true);
  for (let s = 0; s < 6; s++) {
    let x = Math.floor(r() * 1024), y = Math.floor(r() * 1024);
    const dx = Math.floor(r() * 3) - 1, dy = Math.floor(r() * 3) - 1 || 1;
    for (let i = 0; i < 300 && x >= 0 && y >= 0 && x < 1024 && y < 1024; i++, x += dx, y += dy) g.setBlocked(x, y, true);
  }
  g.setBlocked(0, 0, false);
  g.setBlocked(1023, 1023, false);
  const model = { grid: g, source: { kind: "edited" }, start: { x: 0, y: 0 }, goal: { x: 1023, y: 1023 } };
  const { hash, tooLarge } = encodeHash(/** @type {any} */ (model), [], false);
  assert.equal(tooLarge, 0);
  const value = new URLSearchParams(hash.slice(1)).get("map");
  assert.ok(value.length <= MAX_LINK_MAP_CHARS, `${value.length} characters`);
  assert.equal(value, textPack(g.toMap()));
  const link = decodeHash(hash);
  assert.deepEqual([link.map.width, link.map.height, link.map.start, link.map.goal], [1024, 1024, { x: 0, y: 0 }, { x: 1023, y: 1023 }]);
  assert.equal(link.map.text, g.toMap());
  const back = wasm.Grid.fromMap(link.map.text);
  assert.deepEqual([...back.blockedBits()], [...g.blockedBits()]);
  assert.equal(back.blockedCount(), g.blockedCount());
  back.free();
  g.free();
});

test("links written by the text-form packer still open, to the same cells", () => {
  // Written by the page at commit fe01048 (before packing from the grid).
  const rows = [];
  for (let y = 0; y < 30; y++) rows.push(Array.from({ length: 40 }, (_, x) => ((y === 12 && x < 35) || (x === 20 && y > 15 && y < 28) ? "@" : ".")).join(""));
  const link = decodeHash("#map=40x30r4AMjkQEBJwEnAScBJwEnAScBJwEnAScBJwEnAWM&s=0%2C0&g=39%2C29&cmp=0");
  assert.equal(link.map.text, `type octile\nheight 30\nwidth 40\nmap\n${rows.join("\n")}\n`);
  assert.deepEqual([link.map.start, link.map.goal, link.compare], [{ x: 0, y: 0 }, { x: 39, y: 29 }, false]);
  const bits = unpackMap("12x5bAAf-BABA_8A");
  assert.equal(bits.text, "type octile\nheight 5\nwidth 12\nmap\n............\n.@@@@@@@@@@.\n.....@......\n.....@......\n@@@@@@@@@@..\n");
  // And packing those maps again writes the same links.
  for (const [text, value] of [[link.map.text, "40x30r4AMjkQEBJwEnAScBJwEnAScBJwEnAScBJwEnAWM"], [bits.text, "12x5bAAf-BABA_8A"]]) {
    const g = wasm.Grid.fromMap(text);
    assert.equal(packGrid(g).value, value);
    g.free();
  }
});

test("a map too large for a link: not written, its exact length given for the message", () => {
  const g = wasm.Grid.random(1024, 1024, 0.2, 5, 0, 0, 1023, 1023);
  g.setBlocked(5, 5, !g.isBlocked(5, 5));
  const want = textPack(g.toMap());
  const got = packGrid(g, MAX_LINK_MAP_CHARS);
  assert.deepEqual(got, { value: null, length: want.length });
  const { hash, tooLarge } = encodeHash(/** @type {any} */ ({ grid: g, source: { kind: "edited" }, start: { x: 0, y: 0 }, goal: { x: 1023, y: 1023 } }), [], true);
  assert.equal(tooLarge, want.length);
  assert.doesNotMatch(hash, /map=/);
  // Just at the limit and one under: written only when it fits.
  const small = wasm.Grid.random(90, 90, 0.3, 1, 0, 0, 89, 89);
  const v = textPack(small.toMap());
  assert.equal(packGrid(small, v.length).value, v);
  assert.deepEqual(packGrid(small, v.length - 1), { value: null, length: v.length });
  small.free();
  g.free();
});
