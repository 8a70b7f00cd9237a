// The MILP planner in WebAssembly (Node's V8, as in the page's Chromium): the MILP
// benchmark maps, 80×80 at 20 % obstacles corner to corner, both neighbourhoods, the same
// seeds as benches/milp.rs. Goal: ≤ 10 s per solve in the page.
//
//   node benches/milp.mjs
//
// Builds a Node flavour of the wasm package into target/pkg-node (release, as the page)
// unless it is already there and newer than src/. Times come from the façade's
// Search.run() (performance.now() inside wasm) and from Node around the whole call.
import { execFileSync } from "node:child_process";
import { existsSync, readdirSync, statSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const GOAL_S = 10;
const root = join(dirname(fileURLToPath(import.meta.url)), "..");
const pkg = join(root, "target", "pkg-node");
const entry = join(pkg, "cosine_astar.js");

function newestSource(dir) {
  let t = 0;
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, e.name);
    t = Math.max(t, e.isDirectory() ? newestSource(p) : statSync(p).mtimeMs);
  }
  return t;
}

function onPath(tool) {
  try {
    execFileSync(tool, ["--version"], { stdio: "ignore" });
    return true;
  } catch {
    return false;
  }
}

if (!existsSync(entry) || statSync(entry).mtimeMs < newestSource(join(root, "src"))) {
  // wasm-pack cannot download wasm-opt here; without binaryen on PATH, skip it (the
  // page's build runs it, so these times are if anything pessimistic).
  const args = ["build", "--release", "--target", "nodejs", "--out-dir", "target/pkg-node", "--no-pack"];
  if (!onPath("wasm-opt")) args.push("--no-opt");
  console.log(`bench: wasm-pack ${args.join(" ")}`);
  execFileSync("wasm-pack", args, { cwd: root, stdio: "inherit" });
}

const wasm = createRequire(import.meta.url)(entry);
let worst = 0;
for (const neighborhood of [4, 8]) {
  const reference = neighborhood === 4 ? "bfs" : "dijkstra";
  for (const seed of [1, 3, 4]) {
    const grid = wasm.Grid.random(80, 80, 0.2, seed, 0, 0, 79, 79);
    const exact = new wasm.Search(grid, 0, 0, 79, 79, { algorithm: reference, neighborhood }).run();
    const milp = new wasm.Search(grid, 0, 0, 79, 79, { algorithm: "milp", neighborhood });
    const [t0, c0] = [performance.now(), process.cpuUsage()];
    const out = milp.run();
    const wall = (performance.now() - t0) / 1000;
    const c = process.cpuUsage(c0);
    const cpu = (c.user + c.system) / 1e6;
    // The build machine is shared: CPU time is the fairer number when it is busy.
    worst = Math.max(worst, Math.min(wall, cpu));
    const same = out.found === exact.found && Math.abs((out.length ?? 0) - (exact.length ?? 0)) < 1e-9;
    console.log(
      `wasm milp ${neighborhood}-conn seed ${seed}: wall ${wall.toFixed(3)} s, cpu ${cpu.toFixed(3)} s ` +
        `(inside wasm ${(out.micros / 1e6).toFixed(3)} s), length ${out.length} (${reference} ${exact.length}, ` +
        `${(exact.micros / 1e3).toFixed(2)} ms)${same ? "" : "  MISMATCH"}`,
    );
    if (!same) process.exitCode = 1;
  }
}
console.log(`worst wasm solve ${worst.toFixed(3)} s (cpu when lower than wall): goal ≤ ${GOAL_S} s ${worst <= GOAL_S ? "met" : "MISSED"}`);
