// Keeping the user's work: the map (as .map text), start, goal and every setting in local
// storage, and a URL hash that reproduces a random-map view (size, rate, seed, endpoints,
// planners and their options) so a link can be shared.
(function () {
  "use strict";
  const CA = window.CA;

  const KEY = "cosine-astar.page.v1";
  CA.STORAGE_KEY = KEY;

  /** Reads the saved state, or null (also when storage is unavailable or the data is bad). */
  CA.loadSaved = function () {
    try {
      const raw = window.localStorage.getItem(KEY);
      if (!raw) return null;
      const s = JSON.parse(raw);
      return s && s.v === 1 ? s : null;
    } catch (e) {
      return null;
    }
  };

  /** Saves `state`; returns an error text when the browser refuses (e.g. a huge map). */
  CA.save = function (state) {
    try {
      window.localStorage.setItem(KEY, JSON.stringify({ v: 1, ...state }));
      return null;
    } catch (e) {
      // Keep the settings at least.
      try {
        window.localStorage.setItem(KEY, JSON.stringify({ v: 1, ...state, map: null }));
      } catch (e2) { /* storage is off */ }
      return "the map is too large to keep in this browser's local storage; save it as a .map file";
    }
  };

  // Short names of the options in the hash.
  const SHORT = {
    neighborhood: "nb", heuristic: "h", tie: "tie", cosine: "cos", omega: "w", minCos: "c", filter: "f",
    ants: "ants", iterations: "it", alpha: "al", beta: "be", rho: "rho", acoSeed: "as",
  };

  const xy = (p) => `${p.x},${p.y}`;

  /** The hash for a view: only when the map is a random one (else just the planners). */
  CA.encodeHash = function (model, panes, compare) {
    const q = new URLSearchParams();
    const src = model.source;
    if (src && src.kind === "random") {
      q.set("w", src.width);
      q.set("h", src.height);
      q.set("rate", src.rate);
      q.set("seed", src.seed);
      if (xy(src.keep.start) !== xy(model.start) || xy(src.keep.goal) !== xy(model.goal)) {
        q.set("ks", xy(src.keep.start));
        q.set("kg", xy(src.keep.goal));
      }
      q.set("s", xy(model.start));
      q.set("g", xy(model.goal));
    }
    panes.forEach((opts, i) => {
      const k = "ab"[i];
      q.set(k, opts.algorithm);
      for (const o of CA.PLANNERS[opts.algorithm].uses) {
        let v = opts[o];
        if (o === "heuristic" && !v) continue;
        if (typeof v === "boolean") v = v ? 1 : 0;
        q.set(`${k}.${SHORT[o]}`, v);
      }
    });
    q.set("cmp", compare ? 1 : 0);
    return "#" + q.toString();
  };

  /**
   * Reads a hash into {random?: {width, height, rate, seed, keep, start, goal}, panes: [opts?, opts?], compare?}.
   * Throws with a readable message when a value is malformed.
   */
  CA.decodeHash = function (hash) {
    const q = new URLSearchParams((hash || "").replace(/^#/, ""));
    const out = { panes: [null, null] };
    if (![...q.keys()].length) return out;
    const num = (k, int) => {
      const v = Number(q.get(k));
      if (q.get(k) === "" || !Number.isFinite(v) || (int && !Number.isInteger(v))) throw new Error(`link: “${k}=${q.get(k)}” is not a ${int ? "whole " : ""}number`);
      return v;
    };
    const point = (k) => {
      const p = CA.parseXY(q.get(k));
      if (!p) throw new Error(`link: “${k}=${q.get(k)}” is not “x,y”`);
      return p;
    };
    if (q.has("w") || q.has("seed")) {
      const r = { width: num("w", true), height: num("h", true), rate: num("rate"), seed: num("seed", true) };
      r.start = q.has("s") ? point("s") : null;
      r.goal = q.has("g") ? point("g") : null;
      r.keep = q.has("ks") ? { start: point("ks"), goal: point("kg") } : r.start && r.goal ? { start: r.start, goal: r.goal } : null;
      out.random = r;
    }
    ["a", "b"].forEach((k, i) => {
      if (!q.has(k)) return;
      const algorithm = q.get(k);
      if (!CA.PLANNERS[algorithm]) throw new Error(`link: unknown planner “${algorithm}”`);
      const opts = CA.defaultOptions(algorithm);
      for (const [o, s] of Object.entries(SHORT)) {
        const key = `${k}.${s}`;
        if (!q.has(key)) continue;
        const spec = CA.OPTIONS[o];
        const raw = q.get(key);
        if (spec.type === "checkbox") opts[o] = raw === "1" || raw === "true";
        else if (spec.type === "number" || o === "neighborhood") {
          const v = Number(raw);
          if (raw === "" || !Number.isFinite(v)) throw new Error(`link: “${key}=${raw}” is not a number`);
          opts[o] = v;
        } else {
          if (!spec.values.some((x) => String(x[0]) === raw)) throw new Error(`link: “${key}=${raw}” is not one of ${spec.values.map((x) => x[0] || "auto").join(", ")}`);
          opts[o] = raw;
        }
      }
      if (opts.neighborhood !== 4 && opts.neighborhood !== 8) throw new Error(`link: neighbourhood must be 4 or 8 (got ${opts.neighborhood})`);
      out.panes[i] = opts;
    });
    if (q.has("cmp")) out.compare = q.get("cmp") !== "0";
    return out;
  };
})();
