// The workbench's way to the tour: the header's "Tour" link, which on a first visit (nothing
// saved yet, no link state, the tour never opened) also says what the tour is for. Opening the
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
  if (!link || !firstVisit || seen()) return;
  link.addEventListener("click", markTourSeen);
  const note = el("span", { class: "tour-offer", role: "note" }, [
    "New to A*? Start here: the paper from zero, one live figure per idea.",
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
  link.after(note);
}
