// DOM building and look-ups shared by every page.

/**
 * The element with `id`; throws when the page lacks it (a page and its code out of step is a
 * bug to see at once, not a null to trip over later).
 * @param {string} id
 * @returns {HTMLElement}
 */
export function byId(id) {
  const node = document.getElementById(id);
  if (!node) throw new Error(`the page has no element #${id}`);
  return node;
}

/**
 * The element with `id`, checked to be of class `type` (e.g. HTMLInputElement).
 * @template {HTMLElement} T
 * @param {string} id
 * @param {{ new (): T; prototype: T }} type
 * @returns {T}
 */
export function byIdAs(id, type) {
  const node = byId(id);
  if (!(node instanceof type)) throw new Error(`#${id} is a <${node.tagName.toLowerCase()}>, not the element the code expects`);
  return node;
}

/** @param {string} id */
export const inputById = (id) => byIdAs(id, HTMLInputElement);
/** @param {string} id */
export const selectById = (id) => byIdAs(id, HTMLSelectElement);

/**
 * The first element under `root` matching `sel`, checked to be of class `type`; throws when
 * there is none.
 * @template {Element} T
 * @param {ParentNode} root
 * @param {string} sel
 * @param {{ new (): T; prototype: T }} type
 * @returns {T}
 */
export function find(root, sel, type) {
  const node = root.querySelector(sel);
  if (!(node instanceof type)) throw new Error(`no ${type.name} matches ${sel}`);
  return node;
}

/**
 * @typedef {string | number | boolean | null | undefined | ((e: any) => void)} AttrValue
 * @typedef {Node | string | number | null | undefined | false} Child
 */

/**
 * Builds an element: el("button", { class: "x", onclick: f }, ["text", child]).
 * Attributes starting with "on" become listeners; `text` sets textContent, `html` innerHTML;
 * null, undefined and false leave an attribute out, true sets it empty.
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Record<string, AttrValue>} [attrs]
 * @param {Child | Child[]} [children]
 * @returns {HTMLElementTagNameMap[K]}
 */
export function el(tag, attrs, children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith("on") && typeof v === "function") node.addEventListener(k.slice(2), v);
    else if (k === "text") node.textContent = String(v);
    else if (k === "html") node.innerHTML = String(v);
    else node.setAttribute(k, v === true ? "" : String(v));
  }
  for (const c of /** @type {Child[]} */ ([]).concat(children ?? [])) {
    if (c === null || c === undefined || c === false) continue;
    node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return node;
}

/**
 * Saves `text` as a download called `name` (a Blob URL; works on file:// too).
 * @param {string} text
 * @param {string} name
 * @param {string} type MIME type
 */
export function download(text, name, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = el("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

/**
 * Whether the page is used with a finger first (a phone or tablet): the edit and inspector
 * hints then speak of taps and holds instead of the pointer.
 */
export const touchFirst = () => (typeof matchMedia === "function" && matchMedia("(pointer: coarse)").matches) || (typeof navigator !== "undefined" && navigator.maxTouchPoints > 0 && typeof matchMedia === "function" && !matchMedia("(pointer: fine)").matches);
