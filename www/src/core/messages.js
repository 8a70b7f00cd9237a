// The message area: errors are shown in the page, never as a blank page. One line per
// message, newest last, at most a few; errors stay until dismissed or replaced by the same
// key, notices fade after a while.
import { el } from "./dom.js";
import { errText } from "./format.js";

const MAX_MESSAGES = 4;

/** @typedef {"error" | "warning" | "info"} MessageKind */

/**
 * Shows `text` in the message area (#messages). `key` replaces an earlier message with the
 * same key (e.g. one per input field).
 * @param {string} text
 * @param {MessageKind} [kind] "error" by default
 * @param {string} [key] the text by default
 * @returns {HTMLElement | undefined} the message element
 */
export function message(text, kind, key) {
  const box = document.getElementById("messages");
  if (!box) return undefined;
  const k = kind || "error";
  const id = key || text;
  clearMessage(id);
  const item = el("div", { class: "msg " + k, "data-key": id }, [
    el("span", { class: "msg-kind", text: k === "error" ? "Error" : k === "warning" ? "Note" : "Info" }),
    el("span", { class: "msg-text", text }),
    el("button", { type: "button", class: "msg-close", "aria-label": "Dismiss", text: "×", onclick: () => item.remove() }),
  ]);
  box.append(item);
  while (box.children.length > MAX_MESSAGES) box.firstElementChild?.remove();
  if (k === "info") setTimeout(() => item.remove(), 6000);
  return item;
}

/**
 * Removes the messages with `key`.
 * @param {string} key
 */
export function clearMessage(key) {
  const box = document.getElementById("messages");
  if (!box) return;
  for (const old of box.querySelectorAll(".msg")) if (old instanceof HTMLElement && old.dataset.key === key) old.remove();
}

/**
 * Runs `fn`, showing a thrown error as a message (with `prefix`); returns fn's value, or
 * undefined when it threw. A success clears the messages with `key`.
 * @template T
 * @param {string} prefix
 * @param {() => T} fn
 * @param {string} [key]
 * @returns {T | undefined}
 */
export function guard(prefix, fn, key) {
  try {
    const v = fn();
    if (key) clearMessage(key);
    return v;
  } catch (e) {
    message((prefix ? prefix + ": " : "") + errText(e), "error", key);
    return undefined;
  }
}

/** Anything uncaught still ends up in the page. */
export function showUncaught() {
  window.addEventListener("error", (e) => message("Unexpected error: " + (e.message || e.error), "error", "uncaught"));
  window.addEventListener("unhandledrejection", (e) => message("Unexpected error: " + errText(e.reason), "error", "uncaught"));
}
