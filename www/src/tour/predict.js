// "You pick": the reader taps the cell they think the planner expands next; the page says
// right or wrong, shows the numbers that decided (F, and G or the order of entry for ties),
// then takes the step. The answer is the planner's own next expansion (Stepper.next()).
import { el } from "../core/dom.js";
import { fmt } from "../core/format.js";

/** @typedef {import("./stepper.js").Stepper} Stepper */
/** @typedef {import("./maps.js").XY} XY */

const TIE_WORDS = {
  fifo: "FIFO (first in, first out; section 3 is about ties) takes the one that entered OPEN first",
  lifo: "LIFO (last in, first out) takes the one that entered OPEN last",
  "high-g": "“high G first” takes the one with the larger G",
  "low-g": "“low G first” takes the one with the smaller G",
};

export class Predict {
  /**
   * @param {import("./figure.js").Figure} fig
   * @param {() => Stepper} stepper the figure's current search
   * @param {() => void} advance takes the planner's step and redraws
   */
  constructor(fig, stepper, advance) {
    this.stepper = stepper;
    this.advance = advance;
    this.right = 0;
    this.tries = 0;
    this.on = false;
    this.toggle = el("input", { type: "checkbox", "data-role": "predict" });
    this.toggle.addEventListener("change", () => {
      this.on = this.toggle.checked;
      this.box.hidden = !this.on;
      this.say(this.on ? "Tap the cell you think comes out of OPEN next." : "");
    });
    fig.controls.append(el("label", { class: "fig-toggle" }, [this.toggle, " You pick"]));
    this.feedback = el("p", { class: "predict-feedback", "aria-live": "polite" });
    this.score = el("p", { class: "predict-score", "data-role": "score" });
    this.box = el("div", { class: "predict", hidden: true }, [this.feedback, this.score]);
    fig.side.append(this.box);
    this.showScore();
  }

  /** @param {string} text */
  say(text) {
    this.feedback.textContent = text;
  }

  showScore() {
    this.score.textContent = `Score: ${this.right} of ${this.tries}`;
  }

  /**
   * The reader picked `cell`; returns whether it was the planner's next expansion (null when
   * predict mode is off or the search is over).
   * @param {XY} cell
   * @returns {boolean | null}
   */
  pick(cell) {
    if (!this.on) return null;
    const s = this.stepper();
    const next = s.next();
    if (next === null) {
      this.say("The search is over: press Reset to start again.");
      return null;
    }
    const id = cell.y * s.width + cell.x;
    const ok = id === next;
    this.tries++;
    if (ok) this.right++;
    const n = s.xy(next);
    this.say((ok ? "Right! " : `Not that one: the planner takes (${n.x}, ${n.y}). `) + this.why(s, id, next));
    this.showScore();
    this.advance();
    return ok;
  }

  /**
   * Why the planner took `next`: its F against the picked cell's, and the tie-break.
   * @param {Stepper} s
   * @param {number} picked
   * @param {number} next
   */
  why(s, picked, next) {
    const ordered = s.openList();
    if (!ordered) return "";
    const it = ordered.entries.find((c) => c.cell === next);
    const mine = ordered.entries.find((c) => c.cell === picked);
    if (!it) return "";
    if (ordered.order === "arrival") {
      return `BFS takes cells in the order it found them: this one has G = ${fmt(it.g)}` + (mine && mine.cell !== next ? `, yours G = ${fmt(mine.g)}, found later.` : ".");
    }
    // F, then the tie key, then the order of entry.
    let text = `Its F = ${fmt(it.f, 2)}, the lowest in OPEN`;
    if (mine && mine.cell !== next) {
      if (Math.abs(mine.f - it.f) >= 1e-9) text += `; yours has F = ${fmt(mine.f, 2)}.`;
      else if (mine.tieKey !== null && mine.tieKey !== it.tieKey) text += `; yours has the same F but G = ${fmt(mine.tieKey, 2)} against ${fmt(it.tieKey, 2)}: ${TIE_WORDS[ordered.tie]}.`;
      else text += `; yours has the same F${it.tieKey === null ? "" : " and G"}: a tie, and ${TIE_WORDS[ordered.tie]} (yours is number ${mine.tieRank + 1} of ${mine.tied} in that order).`;
    } else if (!mine && picked !== next) text += "; the cell you picked is not in OPEN.";
    else if (it.tied > 1) text += `, tied with ${it.tied - 1} other${it.tied > 2 ? "s" : ""}: ${TIE_WORDS[ordered.tie]}.`;
    else text += ".";
    return text;
  }
}
