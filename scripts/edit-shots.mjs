// Screenshots of the wall drawing and the video export of the workbench at 1440×900, 1024×768
// and 390×844, into test-artifacts/edits/ (gitignored), so a person can look at them. Needs
// `./tasks.sh build` first.
//
//   node scripts/edit-shots.mjs
//
// drawing-SIZE.png: a 1024×1024 map at the end of its timeline, pointer down in the middle of
// a drag: the panes while their searches catch up with the walls just drawn ("updating after
// the edit …", the new walls already on them; the catch-up is slowed for the picture). drawn-SIZE.png: the same after the release,
// the panes up to date. video-SIZE.png: the Overlays & slides panel after a WebM export
// (WebCodecs), its status line saying frames, speed and length; video-fallback-SIZE.png: the
// same in a browser without VideoEncoder (MediaRecorder, and the page says why).
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launchBrowser, fileUrl, WWW_DIR, ROOT_DIR } from "../tests/js/helpers/browser.mjs";

const OUT = join(ROOT_DIR, "test-artifacts", "edits");
const SIZES = [
  { name: "1440x900", width: 1440, height: 900 },
  { name: "1024x768", width: 1024, height: 768 },
  { name: "390x844", width: 390, height: 844 },
];
const STORE = ["cosine-astar.page.v1", JSON.stringify({ v: 1, panels: ["map", "views"] })];

/** Until nothing is pending and no search is catching up with an edit. */
async function settle(page) {
  await page.waitForFunction(() => window.CA && CA.app && CA.app.model.grid && !CA.app.catchingUp && !CA.app.frozen, null, { timeout: 120000, polling: "raf" });
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
}

mkdirSync(OUT, { recursive: true });
const browser = await launchBrowser();
try {
  for (const size of SIZES) {
    for (const fallback of [false, true]) {
      const context = await browser.newContext({ viewport: { width: size.width, height: size.height } });
      await context.addInitScript(([k, v, fb]) => { localStorage.setItem(k, v); if (fb) delete window.VideoEncoder; }, [...STORE, fallback]);
      let page = await context.newPage();
      if (!fallback) {
        await page.goto(fileUrl(WWW_DIR, "index.html") + "#w=1024&h=1024&rate=0.2&seed=1&cmp=1");
        await settle(page);
        await page.evaluate(() => { CA.app.timeline.toEnd(); document.querySelector('input[name="tool"][value="draw"]').click(); });
        await settle(page);
        await page.evaluate(() => document.getElementById("pane-0").scrollIntoView({ block: "start" }));
        const pts = await page.evaluate(() => {
          const a = CA.app, r = a.panes[0].renderer, rect = r.canvas.getBoundingClientRect(), k = r.canvas.width / rect.width, out = [];
          // A band of walls 12 cells high (a 1-cell wall is under a pixel at this scale).
          for (let y = 552; y < 564; y++) for (let x = y % 2 ? 300 : 700; y % 2 ? x < 700 : x > 300; x += y % 2 ? 8 : -8) { const [cx, cy] = r.center(x, y); out.push({ x: rect.left + cx / k, y: rect.top + cy / k }); }
          return out;
        });
        // The catch-up slowed to 2,000 events a frame, so that the screenshot catches it.
        await page.evaluate(() => { CA.app.sliceMax = 2000; });
        await page.mouse.move(pts[0].x, pts[0].y);
        await page.mouse.down();
        for (const p of pts.slice(1)) await page.mouse.move(p.x, p.y);
        await page.waitForFunction(() => CA.app.frozen, null, { timeout: 20000, polling: "raf" });
        await page.screenshot({ path: join(OUT, `drawing-${size.name}.png`) });
        await page.mouse.up();
        await page.evaluate(() => { CA.app.sliceMax = Infinity; });
        await page.waitForTimeout(300);
        await settle(page);
        await page.screenshot({ path: join(OUT, `drawn-${size.name}.png`) });
        await page.close();
        page = await context.newPage();
      }
      await page.goto(fileUrl(WWW_DIR, "index.html") + "#w=16&h=16&rate=0.1&seed=2&cmp=1");
      await settle(page);
      await page.selectOption("#video-speed", "100");
      const download = page.waitForEvent("download", { timeout: 120000 });
      await page.click("#export-video");
      await download;
      await page.evaluate(() => document.getElementById("slides-status").scrollIntoView({ block: "center" }));
      await page.screenshot({ path: join(OUT, `video${fallback ? "-fallback" : ""}-${size.name}.png`) });
      await context.close();
    }
    console.log(`edit-shots: ${size.name} done`);
  }
} finally {
  await browser.close();
}
console.log(`edit-shots: written to ${OUT}`);
