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
 * @param {{ label: string, run: () => void }} [action] a button in the message (it closes the message)
 * @returns {HTMLElement | undefined} the message element
 */
export function message(text, kind, key, action) {
  const box = document.getElementById("messages");
  if (!box) return undefined;
  const k = kind || "error";
  const id = key || text;
  clearMessage(id);
  const item = el("div", { class: "msg " + k + (action ? " with-action" : ""), "data-key": id }, [
    el("span", { class: "msg-kind", text: k === "error" ? "Error" : k === "warning" ? "Note" : "Info" }),
    el("span", { class: "msg-text", text }),
    ...(action ? [el("button", { type: "button", class: "msg-action", text: action.label, onclick: () => { item.remove(); action.run(); } })] : []),
    el("button", { type: "button", class: "msg-close", "aria-label": "Dismiss", text: "×", onclick: () => item.remove() }),
  ]);
  box.append(item);
  while (box.children.length > MAX_MESSAGES) box.firstElementChild?.remove();
  if (k === "info") setTimeout(() => item.remove(), 6000);
  return item;
}

/**
 * Keeps --messages-h (on the root) at the height the message area takes while it stays in view
 * (it holds an error or a warning: css .messages:has(…)), 0 otherwise, so what is scrolled to
 * or sticks at the top goes below it instead of under it.
 */
export function reserveMessageRoom() {
  const box = document.getElementById("messages");
  if (!box) return;
  const update = () => {
    const h = getComputedStyle(box).position === "sticky" ? box.getBoundingClientRect().height : 0;
    document.documentElement.style.setProperty("--messages-h", `${Math.ceil(h)}px`);
  };
  new MutationObserver(update).observe(box, { childList: true });
  new ResizeObserver(update).observe(box);
  update();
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

/** When the last error was shown with its own message (see catchWhereThrown). */
let lastCaught = -Infinity;

/**
 * Shows an error thrown by one of the page's callbacks with its real message.
 * @param {unknown} e
 */
export function reportUncaught(e) {
  lastCaught = performance.now();
  message("Unexpected error: " + errText(e), "error", "uncaught");
  console.error(e);
}

/**
 * Wraps `fn` so that an error it throws is shown with its own message and stops there.
 * @template {(...args: any[]) => any} F
 * @param {F} fn
 * @returns {F}
 */
export function caught(fn) {
  return /** @type {F} */ (function (/** @type {any[]} */ ...args) {
    try {
      // @ts-ignore: `this` is whatever the caller binds
      return fn.apply(this, args);
    } catch (e) {
      reportUncaught(e);
      return undefined;
    }
  });
}

/**
 * On file:// the browser hides the message of an error that reaches the window ("Script
 * error."): the page's scripts count as another origin. So every callback the page hands to
 * the browser (event listeners, animation frames, timers, message ports) is wrapped where it
 * is registered, and an error is caught where it is thrown and shown with its real message.
 */
export function catchWhereThrown() {
  if (typeof EventTarget !== "function" || typeof window.requestAnimationFrame !== "function") return;
  /** @type {WeakMap<object, EventListener>} */
  const wrapped = new WeakMap();
  const proto = EventTarget.prototype;
  const add = proto.addEventListener, remove = proto.removeEventListener;
  /** @param {EventListenerOrEventListenerObject | null} l @returns {EventListenerOrEventListenerObject | null} */
  const wrap = (l) => {
    if (!l) return l;
    let w = wrapped.get(l);
    if (!w) {
      const call = typeof l === "function" ? l : (/** @type {Event} */ e) => l.handleEvent(e);
      w = caught(call);
      wrapped.set(l, w);
    }
    return w;
  };
  proto.addEventListener = function (type, l, opts) { return add.call(this, type, wrap(l), opts); };
  proto.removeEventListener = function (type, l, opts) { return remove.call(this, type, (l && wrapped.get(l)) || l, opts); };
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) => raf(caught(cb));
  const st = window.setTimeout.bind(window);
  // @ts-ignore: the same signature, handler wrapped
  window.setTimeout = (cb, ms, ...rest) => st(typeof cb === "function" ? caught(cb) : cb, ms, ...rest);
  // Any of these may be missing (a browser without workers, a test that removes them).
  for (const C of [window.MessagePort, window.Worker, window.FileReader]) {
    const P = typeof C === "function" ? C.prototype : null;
    if (!P) continue;
    for (const prop of ["onmessage", "onload", "onerror"]) {
      const d = Object.getOwnPropertyDescriptor(P, prop);
      if (!d || !d.set || !d.get) continue;
      const { get, set } = d;
      Object.defineProperty(P, prop, {
        configurable: true,
        enumerable: d.enumerable,
        get() { return get.call(this); },
        set(/** @type {unknown} */ v) { set.call(this, typeof v === "function" ? caught(/** @type {(...a: any[]) => any} */ (v)) : v); },
      });
    }
  }
}

/** Anything uncaught still ends up in the page (with its message when the browser gives it). */
export function showUncaught() {
  catchWhereThrown();
  window.addEventListener("error", (e) => {
    // Already shown with its real message by the callback that threw it.
    if (e.message === "Script error." && performance.now() - lastCaught < 1000) return;
    message("Unexpected error: " + (e.error ? errText(e.error) : e.message || "unknown") + (e.message === "Script error." ? " (the browser hides the details of errors on file:// pages; the console has them)" : ""), "error", "uncaught");
  });
  window.addEventListener("unhandledrejection", (e) => message("Unexpected error: " + errText(e.reason), "error", "uncaught"));
}
