// The page's namespace and the few helpers every module uses: DOM building, number
// formatting, and the message area (errors are shown in the page, never as a blank page).
(function () {
  "use strict";
  const CA = (window.CA = window.CA || {});

  /** querySelector shorthand. */
  CA.$ = (sel, root) => (root || document).querySelector(sel);

  /**
   * Builds an element: CA.el("button", { class: "x", onclick: f }, ["text", child]).
   * Attributes starting with "on" become listeners; `text` sets textContent.
   */
  CA.el = function (tag, attrs, children) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (v === undefined || v === null || v === false) continue;
      if (k.startsWith("on") && typeof v === "function") node.addEventListener(k.slice(2), v);
      else if (k === "text") node.textContent = v;
      else if (k === "html") node.innerHTML = v;
      else node.setAttribute(k, v === true ? "" : v);
    }
    for (const c of [].concat(children || [])) {
      if (c === null || c === undefined || c === false) continue;
      node.append(c instanceof Node ? c : document.createTextNode(String(c)));
    }
    return node;
  };

  /** A number for people: null/NaN as "—", integers as they are, others with `digits`. */
  CA.fmt = function (x, digits) {
    if (x === null || x === undefined || Number.isNaN(x)) return "—";
    if (x === Infinity) return "∞";
    if (Number.isInteger(x)) return String(x);
    return x.toFixed(digits === undefined ? 3 : digits);
  };

  /** An integer with thin thousands separators. */
  CA.int = (x) => (x === null || x === undefined ? "—" : Number(x).toLocaleString("en-US"));

  /** "x, y" → {x, y}, or null when it is not two whole numbers. */
  CA.parseXY = function (text) {
    const m = /^\s*(\d+)\s*[, ]\s*(\d+)\s*$/.exec(text || "");
    return m ? { x: Number(m[1]), y: Number(m[2]) } : null;
  };

  /** The message text of anything thrown (wasm errors are JS Errors with a message). */
  CA.errText = (e) => (e && e.message ? e.message : String(e));

  // --- messages -----------------------------------------------------------------------------
  // One line per message, newest last, at most a few; errors stay until dismissed or replaced
  // by the same text, notices fade after a while.
  const MAX_MESSAGES = 4;

  /**
   * Shows `text` in the message area. kind: "error" | "warning" | "info".
   * `key` replaces an earlier message with the same key (e.g. one per input field).
   */
  CA.message = function (text, kind, key) {
    const box = document.getElementById("messages");
    if (!box) return;
    kind = kind || "error";
    key = key || text;
    for (const old of box.querySelectorAll(".msg")) {
      if (old.dataset.key === key) old.remove();
    }
    const item = CA.el("div", { class: "msg " + kind, "data-key": key }, [
      CA.el("span", { class: "msg-kind", text: kind === "error" ? "Error" : kind === "warning" ? "Note" : "Info" }),
      CA.el("span", { class: "msg-text", text }),
      CA.el("button", { type: "button", class: "msg-close", "aria-label": "Dismiss", text: "×", onclick: () => item.remove() }),
    ]);
    box.append(item);
    while (box.children.length > MAX_MESSAGES) box.firstElementChild.remove();
    if (kind === "info") setTimeout(() => item.remove(), 6000);
    return item;
  };

  /** Removes the messages with `key`. */
  CA.clearMessage = function (key) {
    const box = document.getElementById("messages");
    if (!box) return;
    for (const old of box.querySelectorAll(".msg")) if (old.dataset.key === key) old.remove();
  };

  // Anything uncaught still ends up in the page.
  window.addEventListener("error", (e) => CA.message("Unexpected error: " + (e.message || e.error), "error", "uncaught"));
  window.addEventListener("unhandledrejection", (e) => CA.message("Unexpected error: " + CA.errText(e.reason), "error", "uncaught"));

  /** Runs `fn`, showing a thrown error as a message (with `prefix`); returns fn's value or undefined. */
  CA.guard = function (prefix, fn, key) {
    try {
      const v = fn();
      if (key) CA.clearMessage(key);
      return v;
    } catch (e) {
      CA.message((prefix ? prefix + ": " : "") + CA.errText(e), "error", key);
      return undefined;
    }
  };

  // --- wasm ---------------------------------------------------------------------------------
  /**
   * Instantiates the wasm synchronously from the base64 bytes of pkg/cosine_astar_wasm.js
   * (works on file://, where fetch of .wasm and ES modules are not allowed).
   */
  CA.loadWasm = function () {
    // wasm-bindgen's glue declares `let wasm_bindgen` at top level: a global binding, but not a
    // property of window, so it is named directly.
    /* global wasm_bindgen */
    if (typeof wasm_bindgen === "undefined" || typeof window.cosineAstarWasmBytes !== "function") {
      throw new Error("the WebAssembly build is missing (www/pkg/cosine_astar.js and cosine_astar_wasm.js): run ./tasks.sh build");
    }
    wasm_bindgen.initSync({ module: window.cosineAstarWasmBytes() });
    CA.wasm = wasm_bindgen;
    return CA.wasm;
  };
})();
