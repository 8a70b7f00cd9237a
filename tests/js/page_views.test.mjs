// The Overlays panel and "For slides" (issue 11): where the two searches differ, the path a
// failing strict pane missed, numbers on cells, the cos θ heat map with its c_min contour,
// and the PNG and WebM exports. Each test checks what the page shows (pixels, the caption's
// numbers, the texts drawn, decoded files) against the wasm core run in Node as an oracle.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launchBrowser } from "./helpers/browser.mjs";
import { openPage, settle, PAGE_FILE_URL, requirePkg, wasmInNode, screenshot } from "./page_helpers.mjs";

let browser;
before(async () => {
  requirePkg();
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

const VIEWPORTS = { desktop: { width: 1440, height: 900 }, laptop: { width: 1024, height: 768 } };

/** The map, endpoints and both panes' options as the page has them. */
const problem = (page) => page.evaluate(() => ({
  text: CA.app.model.toText(), start: CA.app.model.start, goal: CA.app.model.goal,
  t: CA.app.timeline.t, opts: CA.app.activePanes().map((p) => p.search.options()),
}));

/** The oracle: each pane's search in Node, stepped to event t (its own end if shorter). */
function oracle(pr) {
  const w = wasmInNode();
  const g = w.Grid.fromMap(pr.text);
  const s = pr.opts.map((o) => {
    const x = new w.Search(g, pr.start.x, pr.start.y, pr.goal.x, pr.goal.y, o);
    x.seek(pr.t);
    return x;
  });
  return { w, g, s };
}

/** RGB of the pixel at the centre of cell (x, y) of pane i. */
const cellPixel = (page, i, x, y) => page.evaluate(([i, x, y]) => {
  const r = CA.app.panes[i].renderer;
  const [cx, cy] = r.center(x, y);
  return [...r.ctx.getImageData(Math.floor(cx), Math.floor(cy), 1, 1).data].slice(0, 3);
}, [i, x, y]);

/** Opens the Overlays & slides panel (one click away, as the other panels). */
async function showViews(page) {
  if ((await page.getAttribute("#show-views", "aria-expanded")) !== "true") await page.click("#show-views");
  await settle(page);
}

const hex = (rgb) => "#" + rgb.map((v) => v.toString(16).padStart(2, "0")).join("");

test("“Where A and B differ” marks the cells only A and only B expanded at this event, and says how many", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: VIEWPORTS.desktop });
  await showViews(page);
  await page.click("#lesson-open");
  await settle(page);
  await page.evaluate(() => CA.app.timeline.seek(700));
  await settle(page);
  const before = await page.evaluate(() => CA.app.panes[0].canvas.toDataURL());
  await page.check("#view-diff");
  await settle(page);
  const pr = await problem(page);
  const { g, s } = oracle(pr);
  const st = s.map((x) => x.states());
  const exp = (v) => v === 3 || v === 5;
  let onlyA = 0, onlyB = 0, both = 0, a1 = -1, b1 = -1;
  for (let i = 0; i < st[0].length; i++) {
    if (exp(st[0][i]) && !exp(st[1][i])) { onlyA++; if (a1 < 0 && i !== g.width * pr.start.y + pr.start.x) a1 = i; }
    else if (!exp(st[0][i]) && exp(st[1][i])) { onlyB++; if (b1 < 0) b1 = i; }
    else if (exp(st[0][i])) both++;
  }
  assert.ok(onlyA > 0, "lesson 1 at event 700: plain A* has expanded cells improved A* has not");
  const caption = await page.textContent("#views-line");
  assert.match(caption, new RegExp(`blue, ${onlyA.toLocaleString("en")} cells expanded by A only`));
  assert.match(caption, new RegExp(`vermillion, ${onlyB.toLocaleString("en")} cells expanded by B only`));
  assert.match(caption, new RegExp(`${both.toLocaleString("en")} by both`));
  // The colours on both maps: the centres of the only-A cells are blue, of the only-B cells
  // vermillion (but for the few under the markers, rings and the S→E arrow).
  void a1; void b1;
  const share = await page.evaluate(([a, b]) => {
    const out = [];
    for (const p of CA.app.panes) {
      const r = p.renderer, d = r.ctx.getImageData(0, 0, r.canvas.width, r.canvas.height).data;
      const at = (id) => { const [x, y] = r.center(id % CA.app.model.width, Math.floor(id / CA.app.model.width)); const i = (Math.floor(y) * r.canvas.width + Math.floor(x)) * 4; return "#" + [d[i], d[i + 1], d[i + 2]].map((v) => v.toString(16).padStart(2, "0")).join(""); };
      out.push([a.filter((id) => at(id) === "#0072b2").length / a.length, b.length ? b.filter((id) => at(id) === "#d55e00").length / b.length : 1]);
    }
    return out;
  }, [[...Array(st[0].length).keys()].filter((i) => exp(st[0][i]) && !exp(st[1][i])), [...Array(st[0].length).keys()].filter((i) => !exp(st[0][i]) && exp(st[1][i]))]);
  for (const [i, [blue, red]] of share.entries()) {
    assert.ok(blue > 0.85, `pane ${i}: ${Math.round(blue * 100)} % of the only-A cells are blue`);
    assert.ok(red > 0.75, `pane ${i}: ${Math.round(red * 100)} % of the only-B cells are vermillion`);
  }
  const after = await page.evaluate(() => CA.app.panes[0].canvas.toDataURL());
  assert.notEqual(before, after);
  await screenshot(page, "views-diff-1440.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("a failing strict pane shows the path BFS finds and the filtered cells that cut it", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: VIEWPORTS.desktop });
  await showViews(page);
  await page.click("#lesson-gap");
  await settle(page);
  await page.evaluate(() => CA.app.timeline.toEnd());
  await page.check("#view-diff");
  await settle(page);
  const pr = await problem(page);
  const { w, g, s } = oracle(pr);
  assert.equal(s[1].step(0).found, false, "lesson 2: strict improved A* finds no path");
  const bfs = new w.Search(g, pr.start.x, pr.start.y, pr.goal.x, pr.goal.y, { algorithm: "bfs" });
  const res = bfs.run();
  const path = bfs.path(), st = s[1].states();
  const cut = new Set();
  for (const id of path) {
    const x = id % g.width, y = Math.floor(id / g.width);
    for (const [dx, dy] of [[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const nx = x + dx, ny = y + dy;
      if (nx >= 0 && ny >= 0 && nx < g.width && ny < g.height && st[ny * g.width + nx] === 4) cut.add(ny * g.width + nx);
    }
  }
  assert.ok(cut.size > 0);
  const caption = await page.textContent("#views-line");
  assert.match(caption, new RegExp(`B found no path, but BFS does \\(length ${res.length}\\)`));
  assert.match(caption, new RegExp(`the ${cut.size} ringed cells`));
  // The ring: black at the edge of a cut cell (the cell itself is filtered, reddish purple).
  const id = [...cut][0];
  const edge = await page.evaluate(([x, y]) => {
    const r = CA.app.panes[1].renderer, X = Math.floor(r.ox + x * r.cell), Y = Math.floor(r.oy + (y + 0.5) * r.cell);
    const d = r.ctx.getImageData(X - 4, Y, 9, 1).data;
    let min = 255;
    for (let i = 0; i < d.length; i += 4) min = Math.min(min, Math.max(d[i], d[i + 1], d[i + 2]));
    return min;
  }, [id % g.width, Math.floor(id / g.width)]);
  assert.ok(edge < 60, `a cut cell is ringed in black (darkest pixel at its edge: ${edge})`);
  // The dotted path: darker than the free cells along it, on B only.
  const mid = path[Math.floor(path.length / 2)];
  const onB = await cellPixel(page, 1, mid % g.width, Math.floor(mid / g.width));
  assert.ok(Math.max(...onB) < 250, `BFS's path is drawn on B (pixel ${onB})`);
  await screenshot(page, "views-cut-1440.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("numbers on cells: the values of the core, readable on every colour, not drawn on small cells", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#w=6&h=5&rate=0.1&seed=4&cmp=1", { viewport: VIEWPORTS.desktop });
  await showViews(page);
  await page.evaluate(() => CA.app.timeline.seek(14));
  await page.selectOption("#view-numbers", "f");
  await settle(page);
  const pr = await problem(page);
  const { g, s } = oracle(pr);
  for (const i of [0, 1]) {
    const drawn = await page.evaluate((i) => CA.app.panes[i].renderer.numbersDrawn, i);
    assert.ok(drawn.length > 5, `pane ${i} drew numbers`);
    for (const [id, text, color] of drawn) {
      const x = id % g.width, y = Math.floor(id / g.width);
      const c = s[i].inspect(x, y);
      assert.ok(c.f !== null && c.f !== undefined, "only reached cells");
      assert.ok(Math.abs(Number(text) - c.f) < 0.051, `cell ${id}: drawn ${text}, F is ${c.f}`);
      // Light text on the dark OPEN blue and on walls, dark text on light cells.
      const endpoint = (x === pr.start.x && y === pr.start.y) || (x === pr.goal.x && y === pr.goal.y);
      assert.equal(color, c.state === "open" || endpoint ? "#ffffff" : "#111111", `cell ${id} (${c.state})`);
    }
  }
  await page.selectOption("#view-numbers", "ghf");
  await settle(page);
  const three = await page.evaluate(() => CA.app.panes[1].renderer.numbersDrawn);
  assert.ok(three.some(([, t]) => t.startsWith("H₁ ")), "improved A*'s H is named H₁");
  await screenshot(page, "views-numbers-1440.png");
  // A large map: the cells are too small, nothing is drawn and the caption says why.
  await page.fill("#map-width", "200");
  await page.fill("#map-height", "200");
  await page.press("#map-height", "Enter");
  await settle(page);
  assert.deepEqual(await page.evaluate(() => CA.app.panes.map((p) => p.renderer.numbersDrawn.length)), [0, 0]);
  assert.match(await page.textContent("#views-line"), /Not drawn on A and B: the cells are smaller than 40 px/);
  assert.deepEqual(errors, []);
  await context.close();
});

test("the cos θ heat map colours kept and filtered cells as the filter decides, with the c_min contour", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: VIEWPORTS.desktop });
  await showViews(page);
  await page.click("#lesson-open");
  await settle(page);
  await page.check("#view-heat");
  await settle(page);
  const pr = await problem(page);
  const { s } = oracle(pr);
  const minCos = 0.5;
  let kept = null, cut = null;
  for (let y = 0; y < 48 && !(kept && cut); y += 3) {
    for (let x = 0; x < 48; x += 3) {
      const c = s[1].inspect(x, y);
      if (c.state !== "free") continue;
      if (!kept && c.cos > 0.9) kept = [x, y];
      if (!cut && c.cos < 0) cut = [x, y];
    }
  }
  const pk = await cellPixel(page, 0, ...kept), pc = await cellPixel(page, 0, ...cut);
  assert.ok(pk[2] > pk[0] + 40, `a cell with cos θ > 0.9 is blue (${pk})`);
  assert.ok(pc[0] > pc[1] + 30 && pc[2] > pc[1], `a cell with cos θ < 0 is purple (${pc})`);
  // The contour: on an edge between a kept and a filtered cell, black.
  const on = await page.evaluate((minCos) => {
    const p = CA.app.panes[0], seg = p.search.cosContour(minCos), r = p.renderer;
    const i = Math.floor(seg.length / 8) * 4; // a segment in the middle of the list
    const x = r.ox + ((seg[i] + seg[i + 2]) / 2) * r.cell, y = r.oy + ((seg[i + 1] + seg[i + 3]) / 2) * r.cell;
    return { n: seg.length / 4, px: [...r.ctx.getImageData(Math.round(x), Math.round(y), 1, 1).data].slice(0, 3) };
  }, minCos);
  assert.ok(on.n > 10);
  assert.ok(on.px.every((v) => v < 100), `the contour is drawn dark (${on.px})`);
  assert.match(await page.textContent("#views-line"), /cos θ heat map/);
  await screenshot(page, "views-heat-1440.png");
  assert.deepEqual(errors, []);
  await context.close();
});

test("the PNG export holds the panes, counters and legend and decodes", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL, { viewport: VIEWPORTS.desktop });
  await showViews(page);
  await page.click("#lesson-gap");
  await settle(page);
  await page.evaluate(() => CA.app.timeline.seek(60));
  await settle(page);
  const download = page.waitForEvent("download");
  await page.click("#export-png");
  const d = await download;
  assert.match(d.suggestedFilename(), /^cosine-astar-event-60\.png$/);
  const r = await page.evaluate(async () => {
    const blob = CA.app.views.slides.lastBlob;
    const bmp = await createImageBitmap(blob);
    const c = new OffscreenCanvas(bmp.width, bmp.height), ctx = c.getContext("2d");
    ctx.drawImage(bmp, 0, 0);
    const data = ctx.getImageData(0, 0, bmp.width, bmp.height).data;
    const colors = new Set();
    for (let i = 0; i < data.length; i += 4 * 7) colors.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
    const pane = CA.app.panes[0].canvas;
    return { type: blob.type, size: blob.size, w: bmp.width, h: bmp.height, colors: colors.size, paneW: pane.width, paneH: pane.height, composed: [CA.app.views.slides.canvas.width, CA.app.views.slides.canvas.height] };
  });
  assert.equal(r.type, "image/png");
  assert.ok(r.size > 2000);
  assert.deepEqual([r.w, r.h], r.composed);
  assert.ok(r.w >= 2 * r.paneW && r.h > r.paneH, "both panes and the text fit");
  assert.ok(r.colors > 12, "cells, legend swatches and text: many colours");
  assert.deepEqual(errors, []);
  await context.close();
});

/** In the page: the last video loaded in a <video>, its duration, and the colours of a frame decoded from it. */
async function decodeLastVideo() {
  const blob = CA.app.views.slides.lastBlob;
  const v = document.createElement("video");
  v.muted = true;
  v.src = URL.createObjectURL(blob);
  await new Promise((ok, fail) => { v.onloadedmetadata = ok; v.onerror = () => fail(new Error("the video does not load")); });
  // MediaRecorder writes no duration: seeking far makes the browser find it.
  v.currentTime = 1e6;
  await new Promise((ok) => { v.onseeked = ok; });
  const duration = v.duration;
  // A frame in the held end: the finished searches.
  v.currentTime = Math.max(0, duration - 0.5);
  await new Promise((ok) => { v.onseeked = ok; });
  const c = document.createElement("canvas");
  c.width = v.videoWidth; c.height = v.videoHeight;
  const ctx = c.getContext("2d");
  ctx.drawImage(v, 0, 0);
  const data = ctx.getImageData(0, 0, c.width, c.height).data;
  // Pixels near the palette's wall, CLOSED and path colours (VP8/VP9 are lossy).
  const near = (r, g, b) => { let n = 0; for (let i = 0; i < data.length; i += 4) if (Math.abs(data[i] - r) < 24 && Math.abs(data[i + 1] - g) < 24 && Math.abs(data[i + 2] - b) < 24) n++; return n; };
  let dark = 0;
  for (let i = 0; i < data.length; i += 4) if (data[i] < 100 && data[i + 1] < 100 && data[i + 2] < 100) dark++;
  const s = CA.app.views.slides;
  return { size: blob.size, type: blob.type, w: v.videoWidth, h: v.videoHeight, duration, dark, wall: near(0x3a, 0x3a, 0x3a), closed: near(0xa9, 0xd4, 0xef), path: near(0xe6, 0x9f, 0x00),
    composed: s.recorded, frames: s.frames, made: s.made, status: s.status.textContent, t: CA.app.timeline.t, total: CA.app.timeline.total };
}

test("the WebM export encodes every frame at its exact time (WebCodecs): duration and colours of a decoded frame", async () => {
  const { page, context, errors } = await openPage(browser, PAGE_FILE_URL + "#w=16&h=16&rate=0.1&seed=2&cmp=1", { viewport: VIEWPORTS.desktop });
  await showViews(page);
  assert.ok(await page.evaluate(() => typeof VideoEncoder === "function"), "this chromium has WebCodecs");
  await page.selectOption("#video-speed", "100");
  const download = page.waitForEvent("download", { timeout: 60000 });
  await page.click("#export-video");
  const d = await download;
  assert.match(d.suggestedFilename(), /\.webm$/);
  const r = await page.evaluate(decodeLastVideo);
  assert.equal(r.type, "video/webm");
  assert.ok(r.size > 1000, `non-empty (${r.size} bytes)`);
  assert.deepEqual([r.w, r.h], r.composed);
  assert.match(r.made.via, /^webcodecs VP[89]$/);
  // The duration the speed gives: every event at 100 events/s, then the end held 1.5 s;
  // within one frame (1/30 s) of it, whatever the machine's load.
  const expected = r.total / 100 + 1.5;
  assert.ok(Math.abs(r.duration - expected) <= 1 / 30 + 1e-3, `duration ${r.duration} s, expected ${expected} s (${r.total} events at 100/s + 1.5 s)`);
  assert.equal(r.frames, r.made.frames, "every planned frame was encoded");
  assert.equal(r.frames, Math.ceil((r.total * 30) / 100) + 46);
  assert.match(r.status, /Video saved: .* frames at 30 frames\/s/);
  // The decoded end frame has the map's colours: walls, CLOSED cells and the path.
  assert.ok(r.wall > 50 && r.closed > 50 && r.path > 20, `map colours in a decoded frame: wall ${r.wall}, closed ${r.closed}, path ${r.path}`);
  assert.equal(r.t, r.total, "the video played to the end");
  assert.deepEqual(errors, []);
  await context.close();
});

test("without WebCodecs the WebM export falls back to MediaRecorder and says so", async () => {
  const context = await browser.newContext({ viewport: VIEWPORTS.desktop });
  await context.addInitScript(() => { delete window.VideoEncoder; });
  const { page, errors } = await openPage(browser, PAGE_FILE_URL + "#w=16&h=16&rate=0.1&seed=2&cmp=1", { context });
  await showViews(page);
  assert.ok(await page.evaluate(() => typeof VideoEncoder === "undefined" && typeof MediaRecorder !== "undefined" && MediaRecorder.isTypeSupported("video/webm")), "no VideoEncoder, MediaRecorder with WebM");
  await page.selectOption("#video-speed", "500");
  const download = page.waitForEvent("download", { timeout: 60000 });
  await page.click("#export-video");
  assert.match(await page.textContent("#slides-status"), /no WebCodecs VideoEncoder.*MediaRecorder.*drops frames/);
  const d = await download;
  assert.match(d.suggestedFilename(), /\.webm$/);
  const r = await page.evaluate(decodeLastVideo);
  assert.equal(r.type, "video/webm");
  assert.ok(r.size > 1000, `non-empty (${r.size} bytes)`);
  assert.equal(r.made.via, "mediarecorder");
  assert.match(r.status, /no WebCodecs VideoEncoder.*Video saved/);
  // MediaRecorder stamps frames in real time, and a software encoder on a busy machine drops
  // some: the duration is only checked to be found; a decoded frame is checked.
  assert.ok(Number.isFinite(r.duration) && r.duration >= 0, `duration ${r.duration} s for ${r.total} events`);
  assert.ok(r.frames >= 3, `${r.frames} frames handed to the recorder`);
  assert.ok(r.dark > 100, "a decoded frame shows the map and the text");
  assert.equal(r.t, r.total, "the recording played to the end");
  assert.deepEqual(errors, []);
  await context.close();
});
