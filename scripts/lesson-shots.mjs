// Screenshots of every lesson of the workbench at its start, middle and end, at 1440×900,
// 1024×768 (also with Large type) and 390×844, into test-artifacts/lessons/ (gitignored), so a
// person can look at what a class sees. Needs `./tasks.sh build` first.
//
//   node scripts/lesson-shots.mjs                 every lesson, every size
//   node scripts/lesson-shots.mjs gap 1024x768    only lessons / sizes named (any order)
//   node scripts/lesson-shots.mjs --full          whole page instead of the viewport
//
// The page opens on file:// with an empty local storage, as a first visit does; each lesson is
// opened by its link (index.html#lesson=ID). "middle" is half-way along the timeline, "end" is
// after End. The names are LESSON-WIDTHxHEIGHT[-large]-MOMENT.png.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { launchBrowser, fileUrl, WWW_DIR, ROOT_DIR } from "../tests/js/helpers/browser.mjs";

const OUT = join(ROOT_DIR, "test-artifacts", "lessons");
const LESSON_IDS = ["open", "gap", "deferred", "tie", "corners"];
const SIZES = [
  { name: "1440x900", width: 1440, height: 900 },
  { name: "1024x768", width: 1024, height: 768 },
  { name: "1024x768-large", width: 1024, height: 768, large: true },
  { name: "390x844", width: 390, height: 844 },
];

const args = process.argv.slice(2);
const full = args.includes("--full");
const named = args.filter((a) => !a.startsWith("--"));
const lessons = LESSON_IDS.filter((l) => !named.some((n) => LESSON_IDS.includes(n)) || named.includes(l));
const sizes = SIZES.filter((s) => !named.some((n) => SIZES.some((z) => z.name === n)) || named.includes(s.name));

/** Waits until the page has no rebuild, redraw or layout pending. */
async function settle(page) {
  await page.waitForFunction(() => window.CA && window.CA.app && window.CA.app.model.grid, null, { timeout: 20000 });
  // (waitForFunction does not wait for a promise its predicate returns: poll a frame at a time.)
  await page.waitForFunction(() => !CA.app.drawPending && !CA.app.rebuildPending && !CA.app.layoutPending && !CA.app.catchingUp && !CA.app.frozen, null, { timeout: 20000, polling: "raf" });
}

mkdirSync(OUT, { recursive: true });
const browser = await launchBrowser();
const url = fileUrl(WWW_DIR, "index.html");
let n = 0;
try {
  for (const size of sizes) {
    for (const id of lessons) {
      const context = await browser.newContext({ viewport: { width: size.width, height: size.height } });
      if (size.large) {
        await context.addInitScript(() => {
          if (!localStorage.getItem("cosine-astar.page.v1")) localStorage.setItem("cosine-astar.page.v1", JSON.stringify({ v: 1, largeType: true }));
        });
      }
      const page = await context.newPage();
      const errors = [];
      page.on("pageerror", (e) => errors.push(String(e)));
      await page.goto(`${url}#lesson=${id}`);
      await settle(page);
      // Dismiss nothing: what a class sees on opening the link is the point.
      const total = await page.evaluate(() => CA.app.timeline.total);
      const moments = [["start", 0], ["middle", Math.floor(total / 2)], ["end", total]];
      for (const [moment, t] of moments) {
        await page.evaluate((t) => { CA.app.timeline.pause(); CA.app.timeline.seek(t); }, t);
        await settle(page);
        const file = join(OUT, `${id}-${size.name}-${moment}.png`);
        await page.screenshot({ path: file, fullPage: full });
        n++;
      }
      if (errors.length) console.error(`${id} ${size.name}: page errors: ${errors.join("; ")}`);
      await context.close();
    }
  }
} finally {
  await browser.close();
}
console.log(`lesson-shots: ${n} screenshots in ${OUT}`);
