// Colours: the Okabe–Ito colour-blind-safe palette, with OPEN and CLOSED told apart by
// lightness as well as hue, so the map reads in grey-scale and on a washed-out projector.
(function () {
  "use strict";
  const CA = window.CA;

  /** Cell-state bytes of the wasm states() view. */
  CA.STATE = { free: 0, blocked: 1, open: 2, closed: 3, filtered: 4, path: 5 };

  /** CSS colours, one per role. */
  CA.COLORS = {
    free: "#ffffff",
    blocked: "#3a3a3a",
    open: "#0072B2", // Okabe–Ito blue: the frontier, dark
    closed: "#A9D4EF", // sky blue, lightened: the explored area
    filtered: "#CC79A7", // reddish purple: rejected by the cosine filter
    path: "#E69F00", // orange
    start: "#009E73", // bluish green
    goal: "#D55E00", // vermillion
    current: "#000000",
    exact: "#000000", // the MILP path: black dashes on a white halo
    cone: "#5b5b5b",
    grid: "rgba(0,0,0,0.08)",
  };

  /** What each colour means, for the legend and screen readers. */
  CA.LEGEND = [
    ["free", "free"],
    ["blocked", "wall"],
    ["open", "OPEN (frontier)"],
    ["closed", "CLOSED (expanded)"],
    ["filtered", "filtered by cos θ"],
    ["path", "path"],
    ["start", "start S"],
    ["goal", "goal G"],
    ["current", "current node"],
    ["exact", "exact path (MILP), dashed"],
  ];

  function rgba32(hex) {
    const v = parseInt(hex.slice(1), 16);
    const r = (v >> 16) & 255, g = (v >> 8) & 255, b = v & 255;
    // ImageData is RGBA in memory; read as a little-endian Uint32 that is 0xAABBGGRR.
    return ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0;
  }

  /**
   * Uint32 colour per state byte (index = state), for filling ImageData 4 bytes at a time. The
   * panes' pixels come from Rust (src/wasm/paint.rs), whose palette is the same; a page test
   * checks that they agree.
   */
  CA.STATE_LUT = new Uint32Array(256);
  CA.STATE_LUT.fill(rgba32("#ff00ff")); // an unknown byte shows up loudly
  CA.STATE_LUT[0] = rgba32(CA.COLORS.free);
  CA.STATE_LUT[1] = rgba32(CA.COLORS.blocked);
  CA.STATE_LUT[2] = rgba32(CA.COLORS.open);
  CA.STATE_LUT[3] = rgba32(CA.COLORS.closed);
  CA.STATE_LUT[4] = rgba32(CA.COLORS.filtered);
  CA.STATE_LUT[5] = rgba32(CA.COLORS.path);

  /** Fills the legend element. */
  CA.buildLegend = function (root) {
    root.replaceChildren();
    for (const [key, label] of CA.LEGEND) {
      const sw = CA.el("span", { class: "swatch swatch-" + key, "aria-hidden": "true" });
      sw.style.setProperty("--c", CA.COLORS[key]);
      root.append(CA.el("span", { class: "legend-item" }, [sw, label]));
    }
    const cone = CA.el("span", { class: "swatch swatch-cone", "aria-hidden": "true" });
    root.append(CA.el("span", { class: "legend-item" }, [cone, "c_min cone (improved A*)"]));
  };
})();
