// The workbench's way to the tour: the header's "The tour" link always, and on a first visit
// (nothing saved yet, no link state, the tour never opened) a line under the title saying
// what the tour is for. Opening the
// tour, following the link or dismissing the note ends the offer for good.
import { el } from "../core/dom.js";

/** Local-storage key set once the tour was opened or the offer dismissed. */
export const TOUR_SEEN_KEY = "cosine-astar.tour.seen";

/** Whether local storage says the tour was seen (false when storage is unavailable). */
function seen() {
  try {
    return localStorage.getItem(TOUR_SEEN_KEY) === "1";
  } catch {
    return false;
  }
}

/** Remembers that the tour was seen (nothing happens when storage is unavailable). */
export function markTourSeen() {
  try {
    localStorage.setItem(TOUR_SEEN_KEY, "1");
  } catch {
    // private mode or storage disabled: the offer shows again next time
  }
}

/**
 * Shows the first-visit note next to the header's tour link when this is a first visit.
 * @param {boolean} firstVisit nothing saved and no state in the address
 */
export function offerTour(firstVisit) {
  const link = document.getElementById("tour-link");
  const title = document.querySelector(".topbar .title");
  if (!link || !title || !firstVisit || seen()) return;
  link.addEventListener("click", markTourSeen);
  const note = el("p", { class: "tour-offer", id: "tour-offer" }, [
    "New to A*? ",
    el("a", { href: "tour.html", onclick: markTourSeen, text: "Start with the tour" }),
    ": the paper from zero, one live figure per idea.",
    el("button", {
      type: "button",
      class: "tour-offer-close",
      "aria-label": "Hide this note",
      text: "×",
      onclick: () => {
        markTourSeen();
        note.remove();
      },
    }),
  ]);
  title.append(note);
}
