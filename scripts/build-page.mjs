#!/usr/bin/env node
// Usage: node scripts/build-page.mjs [--check]
//
// Bundles the page's ES modules (www/src/) into one classic script per page with esbuild:
// every www/src/pages/NAME.js becomes www/dist/NAME.js (an IIFE, so a page opened from
// file:// can load it with a plain <script src>) plus www/dist/NAME.js.map for debugging.
// Each HTML page loads wasm-bindgen's glue and the wasm bytes (www/pkg/, classic scripts)
// first, then its bundle. Called by `./tasks.sh build`.
//
// It also refuses import cycles between the modules (esbuild bundles them silently).
import { readdirSync, rmSync } from "node:fs";
import { dirname, join, relative, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { build } from "esbuild";

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), "..");
const SRC = join(ROOT, "www", "src");
const PAGES = join(SRC, "pages");
const OUT = join(ROOT, "www", "dist");

const entries = readdirSync(PAGES).filter((f) => f.endsWith(".js")).sort().map((f) => join(PAGES, f));
if (!entries.length) {
  console.error(`build-page: no entry in ${relative(ROOT, PAGES)}/`);
  process.exit(1);
}

rmSync(OUT, { recursive: true, force: true });
const result = await build({
  entryPoints: entries,
  outdir: OUT,
  bundle: true,
  format: "iife",
  sourcemap: true,
  target: ["es2020"],
  charset: "utf8",
  metafile: true,
  logLevel: "warning",
  // Function sources are sent to the MILP worker as text (exact.js): no renaming helpers.
  keepNames: false,
  minify: false,
});

// No cycles: a depth-first walk over the import graph of the bundled modules.
const graph = new Map();
for (const [file, info] of Object.entries(result.metafile.inputs)) {
  graph.set(file, info.imports.filter((i) => !i.external).map((i) => i.path));
}
const state = new Map();
const cycles = [];
function visit(file, stack) {
  state.set(file, "open");
  for (const next of graph.get(file) || []) {
    if (state.get(next) === "open") cycles.push([...stack.slice(stack.indexOf(next)), next].join(" → "));
    else if (!state.has(next)) visit(next, [...stack, next]);
  }
  state.set(file, "done");
}
for (const file of graph.keys()) if (!state.has(file)) visit(file, [file]);
if (cycles.length) {
  console.error("build-page: import cycles between the page's modules:\n  " + cycles.join("\n  "));
  process.exit(1);
}

for (const [file, info] of Object.entries(result.metafile.outputs)) {
  if (file.endsWith(".js")) console.log(`build-page: ${file}: ${info.bytes} bytes from ${Object.keys(info.inputs).length} modules`);
}
