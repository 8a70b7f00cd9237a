// Proves the browser test harness itself: headless chromium starts through playwright-core,
// serveDir() serves with the right MIME types (instantiateStreaming insists on application/wasm),
// and the www/pkg bundle from `./tasks.sh build` instantiates synchronously from file://.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { existsSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { launchBrowser, serveDir, fileUrl, PKG_DIR } from "./helpers/browser.mjs";

// (module (func (export "add") (param i32 i32) (result i32) local.get 0 local.get 1 i32.add))
const ADD_WASM = Uint8Array.from([
  0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00, // magic, version
  0x01, 0x07, 0x01, 0x60, 0x02, 0x7f, 0x7f, 0x01, 0x7f, // type: (i32, i32) -> i32
  0x03, 0x02, 0x01, 0x00, // function 0 has type 0
  0x07, 0x07, 0x01, 0x03, 0x61, 0x64, 0x64, 0x00, 0x00, // export "add" = func 0
  0x0a, 0x09, 0x01, 0x07, 0x00, 0x20, 0x00, 0x20, 0x01, 0x6a, 0x0b, // body
]);

let browser;
let tmp;
before(async () => {
  browser = await launchBrowser();
  tmp = mkdtempSync(join(tmpdir(), "cosine-astar-smoke-"));
});
after(async () => {
  await browser?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

test("chromium renders a data: URL and runs its script", async () => {
  const page = await browser.newPage();
  const html = `<!doctype html><title>smoke</title><p id="out">static</p>
    <script>document.getElementById("out").textContent = "script ran: " + (6 * 7);</script>`;
  await page.goto("data:text/html;charset=utf-8," + encodeURIComponent(html));
  assert.equal(await page.title(), "smoke");
  assert.equal(await page.textContent("#out"), "script ran: 42");
  await page.close();
});

test("serveDir serves html, js and wasm (application/wasm) to chromium", async () => {
  writeFileSync(join(tmp, "add.wasm"), ADD_WASM);
  writeFileSync(
    join(tmp, "main.js"),
    `WebAssembly.instantiateStreaming(fetch("add.wasm"))
       .then(({ instance }) => { document.getElementById("out").textContent = "2+3=" + instance.exports.add(2, 3); })
       .catch((e) => { document.getElementById("out").textContent = "error: " + e; });`,
  );
  writeFileSync(join(tmp, "index.html"), `<!doctype html><p id="out">loading</p><script src="main.js"></script>`);
  const server = await serveDir(tmp);
  try {
    assert.match(server.url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
    const page = await browser.newPage();
    const resp = await page.goto(server.url); // directory -> index.html
    assert.equal(resp.status(), 200);
    assert.match(resp.headers()["content-type"], /^text\/html/);
    await page.waitForFunction(() => document.getElementById("out").textContent !== "loading");
    assert.equal(await page.textContent("#out"), "2+3=5");

    const wasm = await page.request.get(server.url + "add.wasm");
    assert.equal(wasm.headers()["content-type"], "application/wasm");
    const js = await page.request.get(server.url + "main.js");
    assert.match(js.headers()["content-type"], /^text\/javascript/);
    assert.equal((await page.request.get(server.url + "missing.txt")).status(), 404);
    assert.equal((await page.request.get(server.url + "..%2f..%2fetc%2fpasswd")).status(), 403);
    await page.close();
  } finally {
    await server.close();
  }
});

test("the www/pkg bundle instantiates synchronously from file://", async () => {
  const glue = join(PKG_DIR, "cosine_astar.js");
  const bundle = join(PKG_DIR, "cosine_astar_wasm.js");
  assert.ok(existsSync(glue) && existsSync(bundle), `${glue} / ${bundle} missing: run ./tasks.sh build first`);
  const html = join(tmp, "file-page.html");
  writeFileSync(
    html,
    `<!doctype html><p id="out">not run</p>
     <script src="${fileUrl(glue)}"></script>
     <script src="${fileUrl(bundle)}"></script>
     <script>
       try {
         const exports = wasm_bindgen.initSync({ module: cosineAstarWasmBytes() });
         document.getElementById("out").textContent =
           exports.memory instanceof WebAssembly.Memory ? "wasm ok" : "no memory export";
       } catch (e) {
         document.getElementById("out").textContent = "error: " + e;
       }
     </script>`,
  );
  const page = await browser.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(fileUrl(html));
  assert.equal(await page.textContent("#out"), "wasm ok");
  assert.deepEqual(errors, []);
  await page.close();
});
