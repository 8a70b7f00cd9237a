// The wasm functions behind the page's overlays, in Node (no browser): paintDifference,
// Search.paintCosHeat, cosContour, cellNumbers, cellRgba, checked against inspect() and
// states() of the same searches.
import { test } from "node:test";
import assert from "node:assert/strict";
import { wasmInNode } from "./page_helpers.mjs";

const w = wasmInNode();
const image = (width, height) => ({ width, height, data: new Uint8ClampedArray(width * height * 4) });
const setup = () => {
  const g = w.Grid.random(30, 20, 0.2, 7, 3, 15, 25, 4);
  const a = new w.Search(g, 3, 15, 25, 4, { algorithm: "astar" });
  const b = new w.Search(g, 3, 15, 25, 4, { algorithm: "improved", filter: "strict" });
  return { g, a, b };
};

test("paintDifference paints and counts the cells only one search expanded", () => {
  const { g, a, b } = setup();
  a.seek(150);
  b.seek(150);
  const img = image(30, 20);
  const d = w.paintDifference(a, b, img);
  const sa = a.states(), sb = b.states(), exp = (v) => v === 3 || v === 5;
  let onlyA = 0, onlyB = 0, both = 0;
  for (let i = 0; i < sa.length; i++) {
    const px = [...img.data.slice(i * 4, i * 4 + 4)];
    if (exp(sa[i]) && !exp(sb[i])) { onlyA++; assert.deepEqual(px, [0x00, 0x72, 0xb2, 255]); }
    else if (!exp(sa[i]) && exp(sb[i])) { onlyB++; assert.deepEqual(px, [0xd5, 0x5e, 0x00, 255]); }
    else {
      if (exp(sa[i])) both++;
      assert.equal(px[3], sa[i] === 1 ? 0 : 0xc8, `cell ${i}: veil, walls clear`);
    }
  }
  assert.deepEqual({ ...d }, { onlyA, onlyB, both });
  assert.ok(onlyA > 0);
  assert.throws(() => w.paintDifference(a, b, image(3, 3)), /ImageData of the grid's size 30×20/);
  const other = new w.Search(w.Grid.empty(5, 5), 0, 0, 4, 4);
  assert.throws(() => w.paintDifference(a, other, img), /grids of one size/);
  g.free();
});

test("cellNumbers gives inspect()'s G, H, H₁, F and cos θ; NaN where there are none", () => {
  const { g, b } = setup();
  b.seek(90);
  const nums = Object.fromEntries(["g", "h", "h1", "f", "cos"].map((k) => [k, b.cellNumbers(k, 2, 3, 10, 8)]));
  for (let y = 3; y < 11; y++) {
    for (let x = 2; x < 12; x++) {
      const i = (y - 3) * 10 + (x - 2), c = b.inspect(x, y);
      const same = (v, e) => (e === null || e === undefined || c.state === "blocked" ? Number.isNaN(v) : Math.abs(v - e) < 1e-12);
      assert.ok(same(nums.g[i], c.g), `g at (${x}, ${y})`);
      assert.ok(same(nums.f[i], c.f), `f at (${x}, ${y})`);
      assert.ok(same(nums.h[i], c.h), `h at (${x}, ${y})`);
      assert.ok(same(nums.h1[i], c.h - c.cosTerm), `h1 at (${x}, ${y})`);
      assert.ok(same(nums.cos[i], c.cos), `cos at (${x}, ${y})`);
    }
  }
  assert.throws(() => b.cellNumbers("x", 0, 0, 1, 1), /kind must be/);
  assert.throws(() => b.cellNumbers("g", 25, 0, 10, 1), /leaves the 30×20 grid/);
  g.free();
});

test("the heat map and the c_min contour follow cos θ ≥ c_min", () => {
  const { g, b } = setup();
  const img = image(30, 20);
  b.paintCosHeat(img, 0.5);
  const seg = b.cosContour(0.5);
  const kept = (x, y) => b.inspect(x, y).cos >= 0.5;
  for (let y = 0; y < 20; y++) {
    for (let x = 0; x < 30; x++) {
      const i = (y * 30 + x) * 4, c = b.inspect(x, y);
      if (c.state === "blocked") { assert.equal(img.data[i + 3], 0); continue; }
      // Kept: blue above red; filtered: red above green.
      if (kept(x, y)) assert.ok(img.data[i + 2] > img.data[i], `(${x}, ${y}) kept is blue`);
      else assert.ok(img.data[i] > img.data[i + 1], `(${x}, ${y}) filtered is purple`);
    }
  }
  // Every edge between a kept and a filtered cell is a segment, and only those.
  const edges = new Set();
  for (let y = 0; y < 20; y++) for (let x = 0; x < 30; x++) {
    if (x + 1 < 30 && kept(x, y) !== kept(x + 1, y)) edges.add(`${x + 1},${y},${x + 1},${y + 1}`);
    if (y + 1 < 20 && kept(x, y) !== kept(x, y + 1)) edges.add(`${x},${y + 1},${x + 1},${y + 1}`);
  }
  const got = new Set();
  for (let i = 0; i < seg.length; i += 4) got.add([...seg.slice(i, i + 4)].join(","));
  assert.deepEqual(got, edges);
  assert.ok(edges.size > 5);
  g.free();
});

test("cellRgba is the colour paint gives the cell", () => {
  const { g, a } = setup();
  a.seek(60);
  const img = image(30, 20);
  a.paint(img);
  for (const [x, y] of [[3, 15], [25, 4], [4, 15], [10, 10], [0, 0]]) {
    const i = (y * 30 + x) * 4, c = a.cellRgba(x, y);
    assert.deepEqual([c >>> 24, (c >>> 16) & 255, (c >>> 8) & 255, c & 255], [...img.data.slice(i, i + 4)], `(${x}, ${y})`);
  }
  g.free();
});
