// The shared clock of the panes: one event index t for all of them (lock-step), moved by
// play/pause, step, step back, the scrubber and the keyboard. Playing advances
// speed × elapsed time events per animation frame, so 1 and 20 000 events/s both work.

/** @typedef {{ total: number, goTo(t: number): void }} Clocked a pane, as the timeline sees it */

/** Speed slider position 0..100 ↔ events per second 1..20 000 (logarithmic). */
const MAX_SPEED = 20000;
/** @param {number} v slider position */
export const sliderToSpeed = (v) => Math.max(1, Math.round(Math.pow(MAX_SPEED, v / 100)));
/** @param {number} s events per second */
export const speedToSlider = (s) => Math.round((100 * Math.log(Math.max(1, s))) / Math.log(MAX_SPEED));

export class Timeline {
  /**
   * @param {() => Clocked[]} panes the active panes
   * @param {() => void} onChange redraw hook
   * @param {() => void} [prepare] called before the clock moves (brings the panes' lengths up to date)
   */
  constructor(panes, onChange, prepare) {
    this.panes = panes;
    this.onChange = onChange;
    this.prepare = prepare || (() => {});
    this.t = 0;
    this.speed = 20;
    this.playing = false;
    this.acc = 0;
    this.lastTime = 0;
    this.frame = this.frame.bind(this);
    /** While playing from t to t + n: an event in (t, t + n] to pause at instead (a lesson's
     * stop), or null. @type {(from: number, to: number) => number | null} */
    this.stopBetween = () => null;
  }

  /** The length of the longest search: the end of the timeline. */
  get total() {
    let m = 0;
    for (const p of this.panes()) m = Math.max(m, p.total);
    return m;
  }

  get atEnd() { return this.t >= this.total; }

  /** Moves every pane to event t (clamped), then tells the page. */
  /** @param {number} t */
  seek(t) {
    this.prepare();
    this.moveTo(t);
  }

  /** The same without prepare (after the panes were rebuilt). @param {number} t */
  moveTo(t) {
    this.t = Number.isFinite(t) ? Math.max(0, Math.min(Math.round(t), this.total)) : this.t; // NaN keeps the place
    for (const p of this.panes()) p.goTo(this.t);
    if (this.atEnd) this.pause();
    this.onChange();
  }

  /** @param {number} [n] */
  step(n) { this.seek(this.t + (n || 1)); }
  /** @param {number} [n] */
  back(n) { this.pause(); this.seek(this.t - (n || 1)); }
  toStart() { this.pause(); this.seek(0); }
  toEnd() { this.pause(); this.seek(this.total); }

  play() {
    if (this.playing) return;
    this.prepare();
    if (this.atEnd) this.seek(0); // play again from the start
    this.playing = true;
    this.acc = 0;
    this.lastTime = performance.now();
    requestAnimationFrame(this.frame);
    this.onChange();
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    this.onChange();
  }

  toggle() { if (this.playing) this.pause(); else this.play(); }

  /** @param {number} now */
  frame(now) {
    if (!this.playing) return;
    // Cap the catch-up after a hidden tab or a slow frame.
    const dt = Math.min(now - this.lastTime, 250);
    this.lastTime = now;
    this.acc += (dt * this.speed) / 1000;
    const n = Math.floor(this.acc);
    if (n > 0) {
      this.acc -= n;
      const stop = this.stopBetween(this.t, Math.min(this.t + n, this.total));
      if (stop !== null) {
        this.playing = false;
        this.seek(stop);
        return;
      }
      this.step(n);
    }
    if (this.playing) requestAnimationFrame(this.frame);
  }

  /** After the panes were rebuilt (map or options changed): keep t where it was, if it fits. */
  rebuilt() { this.moveTo(this.t); }
}
