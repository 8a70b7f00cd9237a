// §7, second figure: the paper's experiment, small (the same runner as `cosine-astar
// experiment`), run in the page a map at a time between frames, for S and E in the corners
// and anywhere. Then the paper's claims next to what this run measured.
import { el } from "../../core/dom.js";
import { errText, fmt } from "../../core/format.js";
import { wasm } from "../../core/wasm.js";
import { chartLegend, lineChart } from "../../workbench/charts.js";
import { command, live } from "../common.js";

export const RATES = [0.1, 0.15, 0.2, 0.25, 0.3, 0.35];
export const ALGOS = ["bfs", "astar", "improved-strict", "improved-deferred"];

/**
 * The configuration of one placement.
 * @param {"corners" | "random"} pairs
 * @param {number} size
 * @param {number} maps
 * @returns {wasm_bindgen.ExperimentConfig}
 */
export function config(pairs, size, maps) {
  return { size, rates: RATES, maps, seed: 1, pairs, algorithms: /** @type {any} */ (ALGOS), options: { tie: "fifo", omega: 1, minCos: 0.5 } };
}

const pct = (/** @type {number | null} */ x, /** @type {number} */ d) => (x === null ? "—" : (x * 100).toFixed(d) + " %");

export class ExperimentSection {
  /** @param {HTMLElement} root */
  constructor(root) {
    this.root = root;
    this.size = el("select", { "data-role": "size" }, [["20", "20×20"], ["40", "40×40"], ["80", "80×80 (the paper's)"]].map(([v, t]) => el("option", { value: v, text: t })));
    this.size.value = "40";
    this.maps = el("select", { "data-role": "maps" }, ["3", "5", "10", "20"].map((v) => el("option", { value: v, text: v })));
    this.maps.value = "5";
    this.runButton = el("button", { type: "button", "data-role": "run", class: "primary", text: "Run the experiment", onclick: () => this.run() });
    this.progress = el("progress", { max: 1, value: 0, hidden: true });
    this.status = el("p", { class: "fig-status", "aria-live": "polite", text: "Nothing has run yet." });
    this.out = el("div", { class: "exp-out" });
    const caption = root.querySelector("figcaption");
    root.prepend(
      el("div", { class: "fig-controls" }, [el("label", {}, ["map ", this.size]), el("label", {}, ["maps per rate ", this.maps]), this.runButton]),
      this.progress,
      this.status,
      this.out,
    );
    if (caption) root.append(caption);
    /** @type {Record<string, wasm_bindgen.ExperimentReport> | null} */
    this.reports = null;
  }

  /** Runs both placements, a map at a time between frames. */
  run() {
    const size = Number(this.size.value), maps = Number(this.maps.value);
    /** @type {[string, wasm_bindgen.Experiment][]} */
    let exps;
    try {
      exps = [["corners", new wasm.Experiment(config("corners", size, maps))], ["random", new wasm.Experiment(config("random", size, maps))]];
    } catch (e) {
      this.status.textContent = "The experiment could not start: " + errText(e);
      return;
    }
    this.runButton.disabled = true;
    this.progress.hidden = false;
    const total = exps.reduce((s, [, x]) => s + x.total, 0);
    this.progress.max = total;
    const t0 = performance.now();
    const chunk = () => {
      const until = performance.now() + 16;
      let done = 0;
      for (const [, x] of exps) {
        while (!x.finished && performance.now() < until) x.step();
        done += x.done;
      }
      this.progress.value = done;
      this.status.textContent = `Running: ${done} of ${total} maps…`;
      if (done < total) {
        setTimeout(chunk, 0);
        return;
      }
      /** @type {Record<string, wasm_bindgen.ExperimentReport>} */
      const reports = {};
      for (const [k, x] of exps) {
        reports[k] = x.report();
        x.free();
      }
      this.reports = reports;
      this.runButton.disabled = false;
      this.progress.hidden = true;
      this.status.textContent = `Done: ${total} maps of ${size}×${size} in ${((performance.now() - t0) / 1000).toFixed(1)} s (seed 1, FIFO ties, ω = 1, c_min = 0.5).`;
      this.show(reports, size, maps);
    };
    setTimeout(chunk, 0);
  }

  /**
   * The tables, charts and claims.
   * @param {Record<string, wasm_bindgen.ExperimentReport>} reports
   * @param {number} size
   * @param {number} maps
   */
  show(reports, size, maps) {
    /** @param {string} pairs @param {string} alg @param {number} rate */
    const row = (pairs, alg, rate) => {
      const rep = reports[pairs];
      const i = rep.rows.findIndex((r) => r.algorithm === alg && Math.abs(r.rate - rate) < 1e-9);
      return { row: rep.rows[i], detail: rep.details[i] };
    };
    const head = el("tr", {}, ["rate", "filter fired, corners", "filter fired, random", "strict success, random", "expanded A* / improved, corners", "time improved / A*, corners"].map((t) => el("th", { text: t })));
    const body = RATES.map((rate) => {
      const sc = row("corners", "improved-strict", rate), sr = row("random", "improved-strict", rate), ac = row("corners", "astar", rate);
      return el("tr", { "data-rate": String(rate) }, [
        el("th", { text: Math.round(rate * 100) + " %" }),
        el("td", { "data-key": "fired-corners", text: `${sc.detail.filterFiredMaps} of ${sc.row.maps}` }),
        el("td", { "data-key": "fired-random", text: `${sr.detail.filterFiredMaps} of ${sr.row.maps}` }),
        el("td", { "data-key": "success-random", text: pct(sr.row.success_rate, 0) }),
        el("td", { text: `${fmt(ac.row.mean_expanded, 0)} / ${fmt(sc.row.mean_expanded, 0)}` }),
        el("td", { text: fmt(sc.row.time_ratio_vs_astar, 2) }),
      ]);
    });
    const table = el("table", { class: "exp-table", "data-role": "exp-table" }, [el("thead", {}, [head]), el("tbody", {}, body)]);
    /** @param {string} pairs @param {string} key @param {string} title @param {string} yLabel */
    const chart = (pairs, key, title, yLabel) =>
      lineChart({
        title, yLabel, rates: RATES,
        series: ["astar", "improved-strict", "improved-deferred"].map((k) => ({ key: k, points: RATES.map((r) => /** @type {[number, number | null]} */ ([r, /** @type {any} */ (row(pairs, k, r).row)[key]])) })),
      });
    const charts = el("div", { class: "charts" }, [
      chart("corners", "mean_expanded", "Expanded cells, corners", "cells"),
      chart("random", "mean_expanded", "Expanded cells, random pairs", "cells"),
      chart("random", "success_rate", "Success rate, random pairs", "share of maps"),
      chart("corners", "mean_time_us", "Time per search, corners (µs)", "µs"),
    ]);
    // The claims.
    const r35 = row("corners", "improved-strict", 0.35).row;
    const a35 = row("corners", "astar", 0.35).row;
    const d20 = row("corners", "improved-strict", 0.2).row;
    const firedCorners = RATES.reduce((s, r) => s + row("corners", "improved-strict", r).detail.filterFiredMaps, 0);
    const worstSuccess = Math.min(...RATES.map((r) => row("random", "improved-strict", r).row.success_rate));
    const deferredAll = RATES.every((r) => row("random", "improved-deferred", r).row.success_rate === 1);
    const ratio = r35.time_ratio_vs_astar;
    // The shortest corner-to-corner path on one of the paper's 80×80 maps at 20 %: the least
    // non-zero deviation of one map is a 2-step detour on it.
    const g80 = wasm.Grid.random(80, 80, 0.2, 1, 0, 0, 79, 79);
    const bfs80 = new wasm.Search(g80, 0, 0, 79, 79, { algorithm: "bfs" });
    const l80 = bfs80.run().length || 158;
    bfs80.free();
    g80.free();
    const least = 2 / l80 / 100;
    live("s7-fired-corners", firedCorners);
    live("s7-ratio-35", ratio === null ? null : fmt(ratio, 2));
    live("s7-worst-success", pct(worstSuccess, 0));
    const claims = el("ul", { class: "claims", "data-role": "claims" }, [
      claim("77 % less time than A* at 35 % obstacles", ratio !== null && ratio <= 0.3,
        `Here improved A* takes ${fmt(ratio, 2)}× the time of A* at 35 % (corners), and expands ${fmt(r35.mean_expanded, 0)} cells on average to A*'s ${fmt(a35.mean_expanded, 0)}. With corners the filter never fires (${firedCorners} maps of ${RATES.length * maps}), so there is nothing to save but a different tie-break. Most of the time gap is this program, not the paper's idea: A*'s F is a whole number, so it runs in a loop made for that, on a queue of one list per F; H₁ makes F fractional, so improved A* runs the general step-by-step search on a queue of small heaps, which costs many times more an expansion. Compare the expansions: they depend neither on the program nor on the machine; times of a few microseconds depend on both, and on the timer.`, "time"),
      claim("Deviation from the shortest path only 0.0012 % at 20 %", d20.mean_deviation !== null && Math.abs(d20.mean_deviation - 0.000012) < 0.000006,
        `Here improved A* deviates by ${pct(d20.mean_deviation, 4)} at 20 % (corners). On a 4-connected grid a detour costs at least 2 steps. The shortest corner-to-corner path on an 80×80 map at 20 % (seed 1) has ${l80} steps, so one map off by the least possible, among 100, gives a mean of 2/${l80}/100 = ${pct(least, 4)} — ${fmt(least / 0.000012, 0)} times 0.0012 %. 100 maps cannot produce 0.0012 %.`, "deviation"),
      claim("A higher success rate than plain A*", worstSuccess >= 1,
        `With S and E anywhere, the strict filter reaches E on as few as ${pct(worstSuccess, 0)} of the maps at one rate, where BFS always does (every map has a path). The deferred variant ${deferredAll ? "reaches E on every map" : "misses some maps"}.`, "success"),
    ]);
    this.out.replaceChildren(
      el("div", { class: "table-scroll" }, [table]),
      chartLegend(["astar", "improved-strict", "improved-deferred"]),
      charts,
      el("h3", { text: "The paper's claims, against this run" }),
      claims,
      el("p", { class: "exp-cli" }, ["The same run on the command line: ", command(`cosine-astar experiment --size ${size} --maps ${maps} --algos ${ALGOS.join(",")} --pairs corners`), " (and ", command("--pairs random"), ")."]),
    );
  }
}

/**
 * @param {string} text the paper's claim
 * @param {boolean} ok whether this run confirms it
 * @param {string} why
 * @param {string} key
 */
function claim(text, ok, why, key) {
  return el("li", { "data-claim": key, "data-confirmed": String(ok) }, [
    el("span", { class: "verdict " + (ok ? "yes" : "no"), text: ok ? "Confirmed: " : "Not confirmed: " }),
    el("q", { text }),
    el("br"),
    why,
  ]);
}
