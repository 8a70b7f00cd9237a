// Entry of the workbench page (www/index.html → www/dist/workbench.js): start the wasm, then
// the app. A start-up failure is shown in the page, never a blank page.
//
// `window.CA` is a handle for the browser tests and the console (tests/js/page*.test.mjs read
// `CA.app` and its parts); the page's own code never reads it: modules import each other.
import { errText } from "../core/format.js";
import { message, showUncaught } from "../core/messages.js";
import { loadPlanners } from "../planners.js";
import { loadWasm } from "../core/wasm.js";
import { Renderer } from "../view/render.js";
import { timeRedraw } from "../view/redraw-timing.js";
import { App } from "../workbench/app.js";
import { hasSaved, STORAGE_KEY } from "../workbench/persist.js";
import { offerTour } from "../workbench/tour-offer.js";

showUncaught();

/** @type {Record<string, unknown>} */
const handle = { Renderer, timeRedraw, STORAGE_KEY };
window.CA = handle;

function start() {
  try {
    handle.wasm = loadWasm();
    loadPlanners();
  } catch (e) {
    message("The planner could not start: " + errText(e), "error", "wasm");
    document.body.classList.add("no-wasm");
    return;
  }
  // A first visit (nothing saved, no link state) is told about the tour; read before the app saves.
  const firstVisit = !hasSaved() && !location.hash;
  try {
    handle.app = new App();
  } catch (e) {
    // Caught here, where it is thrown: on file:// the window's handler would only see "Script error.".
    message("The workbench could not start: " + errText(e), "error", "start");
    console.error(e);
  }
  offerTour(firstVisit);
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();
