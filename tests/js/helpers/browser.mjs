// Shared helpers for the JS / browser tests under tests/js/ (run by `./tasks.sh test` with
// `node --test`).
//
//   import { launchBrowser, serveDir, fileUrl, WWW_DIR } from "./helpers/browser.mjs";
//
//   const browser = await launchBrowser();          // headless Debian chromium via playwright-core
//   const server = await serveDir(WWW_DIR);         // { url: "http://127.0.0.1:PORT/", port, close }
//   const page = await browser.newPage();
//   await page.goto(server.url + "index.html");     // or: await page.goto(fileUrl(WWW_DIR, "index.html"))
//   ...
//   await browser.close(); await server.close();
//
// The browser is the system `chromium` (apt package, installed by ./tasks.sh setup); Playwright's
// own browser downloads do not work on these machines. Set CHROMIUM_PATH to use another binary.
import { execFileSync } from "node:child_process";
import { existsSync, statSync, createReadStream } from "node:fs";
import { createServer } from "node:http";
import { dirname, extname, join, resolve, sep } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

/** Repository root and the static web page directory. */
export const ROOT_DIR = resolve(dirname(fileURLToPath(import.meta.url)), "..", "..", "..");
export const WWW_DIR = join(ROOT_DIR, "www");
/** Where `./tasks.sh build` puts wasm-pack's output and the base64 bundle. */
export const PKG_DIR = join(WWW_DIR, "pkg");

/**
 * Flags for headless chromium on these machines. The background-networking flags matter: the
 * network is closed, and without them chromium keeps trying (and failing) to reach Google.
 * Playwright itself adds a fresh temporary --user-data-dir for every launch (it refuses one in
 * `args`; use chromium.launchPersistentContext for a fixed profile).
 */
export const CHROMIUM_ARGS = [
  "--headless",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
];

/** Path of the chromium binary: $CHROMIUM_PATH, else `which chromium`, else /usr/bin/chromium. */
export function chromiumPath() {
  if (process.env.CHROMIUM_PATH) return process.env.CHROMIUM_PATH;
  try {
    const p = execFileSync("which", ["chromium"], { encoding: "utf8" }).trim();
    if (p) return p;
  } catch {
    // not on PATH
  }
  return "/usr/bin/chromium";
}

/**
 * Launch headless chromium. `options` are passed to playwright's chromium.launch(); extra
 * `options.args` are appended to CHROMIUM_ARGS.
 * @returns {Promise<import("playwright-core").Browser>}
 */
export async function launchBrowser(options = {}) {
  const executablePath = chromiumPath();
  if (!existsSync(executablePath)) {
    throw new Error(`chromium not found at ${executablePath}: run ./tasks.sh setup (apt-get install chromium)`);
  }
  const { args = [], ...rest } = options;
  return chromium.launch({
    executablePath,
    headless: true,
    args: [...CHROMIUM_ARGS, ...args],
    timeout: 60_000,
    ...rest,
  });
}

/** file:// URL of a path (joined from the parts), for pages opened the way a user would. */
export function fileUrl(...parts) {
  return pathToFileURL(resolve(...parts)).href;
}

export const MIME_TYPES = {
  ".html": "text/html; charset=utf-8",
  ".htm": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".cjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".map": "application/json; charset=utf-8",
  ".wasm": "application/wasm",
  ".ts": "text/plain; charset=utf-8",
  ".txt": "text/plain; charset=utf-8",
  ".md": "text/plain; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".jpeg": "image/jpeg",
  ".gif": "image/gif",
  ".webp": "image/webp",
  ".ico": "image/x-icon",
  ".csv": "text/csv; charset=utf-8",
};

/**
 * Serve `dir` over HTTP on 127.0.0.1 (random free port). GET/HEAD only; directories serve
 * their index.html; nothing outside `dir` is reachable.
 * @returns {Promise<{url: string, port: number, close: () => Promise<void>}>} url ends in "/"
 */
export async function serveDir(dir) {
  const base = resolve(dir);
  const server = createServer((req, res) => {
    if (req.method !== "GET" && req.method !== "HEAD") {
      res.writeHead(405, { Allow: "GET, HEAD" }).end();
      return;
    }
    let pathname;
    try {
      pathname = decodeURIComponent(new URL(req.url, "http://x").pathname);
    } catch {
      res.writeHead(400).end("bad request");
      return;
    }
    let file = resolve(base, "." + pathname);
    if (file !== base && !file.startsWith(base + sep)) {
      res.writeHead(403).end("forbidden");
      return;
    }
    try {
      if (statSync(file).isDirectory()) file = join(file, "index.html");
      const st = statSync(file);
      res.writeHead(200, {
        "Content-Type": MIME_TYPES[extname(file).toLowerCase()] ?? "application/octet-stream",
        "Content-Length": st.size,
        "Cache-Control": "no-store",
      });
      if (req.method === "HEAD") res.end();
      else createReadStream(file).pipe(res);
    } catch {
      res.writeHead(404, { "Content-Type": "text/plain; charset=utf-8" }).end(`not found: ${pathname}`);
    }
  });
  await new Promise((ok, fail) => {
    server.once("error", fail);
    server.listen(0, "127.0.0.1", ok);
  });
  const { port } = server.address();
  return {
    url: `http://127.0.0.1:${port}/`,
    port,
    close: () =>
      new Promise((ok) => {
        server.closeAllConnections?.();
        server.close(() => ok());
      }),
  };
}
