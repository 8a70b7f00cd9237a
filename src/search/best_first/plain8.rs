//! The plain loop of an 8-connected grid with the octile heuristic and no cross term, on
//! the [`GroupQueue`] (see [`plain_loop8`]).

use super::*;
use crate::search::group_queue::{
    group_floor_bits, is_keyed, keyed_entry, linear_floor, FIFO, KEYED, KEYED_BACK, LIFO,
    LINEAR_TOP,
};

/// [`plain_loop`](super::plain::plain_loop) for an 8-connected grid with the octile
/// heuristic, without cross term, on the [`GroupQueue`]: the same transitions as
/// stepping. `MODE` is the queue's ([`FIFO`], [`LIFO`], [`KEYED`], [`KEYED_BACK`]) and
/// `HIGH` the tie
/// key of a keyed queue (high-g: the order bits of −G; low-g: of G), constants of each
/// copy. The shortcuts, none of which changes a value:
///
/// - the queue's parts are moved into a local ([`GroupCore`](crate::search::group_queue::GroupCore), its out-of-line paths take
///   the arrays by value), so that its cursor, length and arrays stay in registers;
/// - a neighbour's state is read when it is visited, which gives the value read before
///   the visits, as a visit changes only its own cell, and a diagonal's corner rule uses
///   the orthogonal states read by their visits (a visit only turns a free cell open,
///   never blocked or free);
/// - H is computed with the same operations as [`Heuristic::Octile`], and the cells
///   opened go straight to the frame's touched list, into room reserved for every cell
///   (no growth check, no copy).
///
/// Out of line, so that its registers serve this loop alone.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn loop8<const MODE: u8, const HIGH: bool>(
    queue: &mut GroupQueue,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    seq: &mut u32,
) -> Phase {
    const D: f64 = std::f64::consts::SQRT_2;
    const FREE: u8 = CellState::Free as u8;
    const OPEN: u8 = CellState::Open as u8;
    const CLOSED: u8 = CellState::Closed as u8;
    const BLOCKED: u8 = CellState::Blocked as u8;
    debug_assert_eq!(queue.mode, MODE);
    let (w, height) = (frame.grid.width(), frame.grid.height());
    // A grid has a column at least.
    let w_nonzero = std::num::NonZeroU32::new(w).unwrap_or(std::num::NonZeroU32::MIN);
    let goal_point = frame.goal;
    let (gx, gy) = (goal_point.x, goal_point.y);
    let goal = frame.grid.id(goal_point);
    let Frame {
        state,
        touched: touched_list,
        counters,
        ..
    } = frame;
    // Every per-cell slice exactly `w · height` long (the grid's cells: slicing checks
    // it once), the bound the unchecked accesses below rely on.
    let cells = w as usize * height as usize;
    let (state, g, h, parent) = (
        &mut state[..cells],
        &mut g[..cells],
        &mut h[..cells],
        &mut parent[..cells],
    );
    // Room for every cell after the touched list's end: the cells this run opens, each
    // once at most (no cell goes back to free), are written there and the length set
    // past them at the end.
    touched_list.reserve(cells);
    let touched_before = touched_list.len();
    let opened_cells = &mut touched_list.spare_capacity_mut()[..cells];
    let mut core = std::mem::take(&mut queue.core);
    let scratch = &mut queue.scratch;
    let mut t = 0usize;
    let seq_before = *seq;
    // The insertion numbers: one a push, which is a cell opened (`t`) or improved
    // (`upd`); counted per push only where a push needs it (keyed entries).
    let mut s = seq_before;
    let mut upd = 0u32;
    let mut c = *counters;
    let open_before = c.open_size;
    // OPEN's size less the cells opened (`t`), modulo 2⁶⁴ (more cells may be expanded
    // than were open at the start): one update an expansion instead of one a cell opened.
    let (mut open_base, mut max_open) = (open_before, c.max_open);
    let mut exhausted = false;
    let phase = loop {
        max_open = max_open.max(open_base.wrapping_add(t as u64));
        // The first entry out whose cell is still open (see `PlainQueue` for why the
        // state alone decides).
        let q = loop {
            // Keyed, a group's first pop drops the entries of cells not open, none live
            // (see `Group::sort`).
            let popped = if is_keyed(MODE) {
                let st = &*state;
                core.pop_slot::<MODE, _>(scratch, |cell| st[cell as usize] == OPEN)
            } else {
                core.pop_slot::<MODE, _>(scratch, |_| true)
            };
            match popped {
                Some((f, _, cell, gi)) => {
                    let i = cell as usize;
                    if state[i] == OPEN {
                        debug_assert_eq!(f, order_bits(g[i] + h[i]));
                        break Some((cell, f, gi));
                    }
                }
                None => break None,
            }
        };
        let Some((q, fq, gq_slot)) = q else {
            exhausted = true;
            break Phase::Done;
        };
        let qi = q as usize;
        state[qi] = CLOSED;
        open_base = open_base.wrapping_sub(1);
        if q == goal {
            break Phase::Found;
        }
        let gq = g[qi];
        // No division check: `w_nonzero` is `w`.
        let (x, y) = (q % w_nonzero, q / w_nonzero);
        // Queues cell `n` with G `ng` and F `f` (≥ 0: G and H are), as
        // `BestFirst::push_open` does after `BestFirst::entry`.
        macro_rules! push {
            ($n:expr, $ng:expr, $f:expr) => {{
                let (ng, f): (f64, f64) = ($ng, $f);
                if is_keyed(MODE) {
                    s += 1;
                }
                // G > 0 and F ≥ 0 (G and H are), where `order_bits` is the bits with the
                // sign bit set (and of −G the bits negated, sign bit clear).
                debug_assert!(ng > 0.0 && f >= 0.0);
                let key = if is_keyed(MODE) {
                    let tie = if HIGH {
                        !ng.to_bits() & (u64::MAX >> 1)
                    } else {
                        ng.to_bits() | (1 << 63)
                    };
                    debug_assert_eq!(tie, order_bits(if HIGH { -ng } else { ng }));
                    keyed_entry(tie, s, $n)
                } else {
                    0
                };
                let bits = f.to_bits() | (1 << 63);
                debug_assert_eq!(bits, order_bits(f));
                // Below 65,536 the floor straight from F.
                let floor = || {
                    if f < LINEAR_TOP {
                        linear_floor(f)
                    } else {
                        group_floor_bits(bits)
                    }
                };
                if is_keyed(MODE) {
                    // The group (for the F of the cell expanded, its group, still in
                    // its floor), then one keyed insertion after either: one copy of its
                    // code a visit (measured: 453 → 443 instructions an expanded cell
                    // with high-g on the 512² scenario; fifo lost 9 so).
                    let gi = if bits == fq {
                        gq_slot
                    } else {
                        core.group_of::<MODE>(floor(), bits)
                    };
                    core.push_slot::<MODE>(gi, key, $n);
                } else if bits == fq {
                    // The F of the cell expanded: its group, still in its floor.
                    core.push_slot::<MODE>(gq_slot, key, $n);
                } else {
                    core.push::<MODE>(floor(), bits, key, $n);
                }
            }};
        }
        // What `BestFirst::relax` does for neighbour `$n` at (`$x`, `$y`), a step of
        // `$cost` away, whose state is `$st`. Every call site passes an `$n` inside the
        // grid, which the accesses below rely on (see the SAFETY comment at the reads).
        macro_rules! visit {
            ($st:expr, $n:expr, $cost:expr, $x:expr, $y:expr) => {{
                let st: u8 = $st;
                if st == FREE {
                    let n: u32 = $n;
                    let i = n as usize;
                    debug_assert!(i < cells && t < cells);
                    let ng = gq + $cost;
                    // `Heuristic::Octile.estimate`, the same operations.
                    let (dx, dy) = ($x.abs_diff(gx) as f64, $y.abs_diff(gy) as f64);
                    let hn = dx.max(dy) + (D - 1.0) * dx.min(dy);
                    debug_assert_eq!(
                        hn,
                        Heuristic::Octile.estimate(Point::new($x, $y), goal_point)
                    );
                    // SAFETY: `i < cells`, the length of `g`, `parent`, `h` and `state`
                    // (the call site's bound, see the reads); `t < cells`, the length of
                    // `opened_cells`: `t` counts the cells this run turned from free to
                    // open, each once at most (no cell goes back to free), and `n` is one
                    // more.
                    unsafe {
                        *g.get_unchecked_mut(i) = ng;
                        *parent.get_unchecked_mut(i) = q;
                        *h.get_unchecked_mut(i) = hn;
                        *state.get_unchecked_mut(i) = OPEN;
                        opened_cells.get_unchecked_mut(t).write(n);
                    }
                    t += 1;
                    push!(n, ng, ng + hn);
                } else if st == OPEN {
                    let n: u32 = $n;
                    let i = n as usize;
                    debug_assert!(i < cells);
                    let ng = gq + $cost;
                    // SAFETY: `i < cells`, the length of `g`, `h` and `parent` (the call
                    // site's bound, see the reads).
                    unsafe {
                        if ng < *g.get_unchecked(i) {
                            upd += 1;
                            *g.get_unchecked_mut(i) = ng;
                            *parent.get_unchecked_mut(i) = q;
                            push!(n, ng, ng + *h.get_unchecked(i));
                        }
                    }
                }
            }};
        }
        // The state of neighbour `$i`, inside the grid.
        macro_rules! state_at {
            ($i:expr) => {{
                let i: usize = $i;
                debug_assert!(i < cells);
                // SAFETY: `i < cells = w · height`, the length of `state`: `q < cells`
                // (its state was read checked), so `y = q / w < height`, and each call
                // site tests the bounds of its step: right `x + 1 < w`, so `q + 1 ≤
                // y·w + w − 1 < cells`; down `y + 1 < height`, so `q + w < cells`; left
                // `x > 0`, so `q ≥ 1`; up `y > 0`, so `q ≥ w`; a diagonal both of its
                // orthogonal steps' bounds (it is visited only when both orthogonal
                // cells are not blocked, and a cell outside counts as blocked).
                unsafe { *state.get_unchecked(i) }
            }};
        }
        // Right, down, left, up, then the diagonals: the order of `Grid::neighbors`.
        // Outside the grid counts as blocked.
        let wu = w as usize;
        let right = if x + 1 < w {
            state_at!(qi + 1)
        } else {
            BLOCKED
        };
        visit!(right, q + 1, 1.0, x + 1, y);
        let down = if y + 1 < height {
            state_at!(qi + wu)
        } else {
            BLOCKED
        };
        visit!(down, q + w, 1.0, x, y + 1);
        let left = if x > 0 { state_at!(qi - 1) } else { BLOCKED };
        visit!(left, q - 1, 1.0, x - 1, y);
        let up = if y > 0 { state_at!(qi - wu) } else { BLOCKED };
        visit!(up, q - w, 1.0, x, y - 1);
        // A diagonal needs both orthogonal cells it passes not blocked.
        let (right, down, left, up) = (
            right != BLOCKED,
            down != BLOCKED,
            left != BLOCKED,
            up != BLOCKED,
        );
        if down && right {
            let n = q + w + 1;
            visit!(state_at!(n as usize), n, D, x + 1, y + 1);
        }
        if down && left {
            let n = q + w - 1;
            visit!(state_at!(n as usize), n, D, x - 1, y + 1);
        }
        if up && left {
            let n = q - w - 1;
            visit!(state_at!(n as usize), n, D, x - 1, y - 1);
        }
        if up && right {
            let n = q - w + 1;
            visit!(state_at!(n as usize), n, D, x + 1, y - 1);
        }
    };
    queue.core = core;
    debug_assert!(t <= cells && touched_list.capacity() >= touched_before + cells);
    // SAFETY: the `t` entries after the list's end were written (`opened_cells[..t]`),
    // within the room reserved (`t ≤ cells`).
    unsafe { touched_list.set_len(touched_before + t) };
    let opened = t as u64;
    let open = open_base.wrapping_add(opened);
    if !is_keyed(MODE) {
        s = seq_before + t as u32 + upd;
    }
    debug_assert!(!is_keyed(MODE) || s == seq_before + t as u32 + upd);
    let expanded = open_before + opened - open;
    // One insertion number per push: a cell opened or improved.
    let updated = (s - seq_before) as u64 - opened;
    super::plain::add_run(&mut c, opened, expanded, updated, open, max_open, exhausted);
    *counters = c;
    *seq = s;
    phase
}

/// [`loop8`] with the queue's mode and the tie-break as constants.
#[allow(clippy::too_many_arguments)]
pub(super) fn plain_loop8(
    queue: &mut GroupQueue,
    tie: TieBreak,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    seq: &mut u32,
) -> Phase {
    match (queue.mode, tie) {
        (KEYED_BACK, TieBreak::HighG) => loop8::<KEYED_BACK, true>(queue, frame, g, h, parent, seq),
        (KEYED_BACK, _) => loop8::<KEYED_BACK, false>(queue, frame, g, h, parent, seq),
        (KEYED, TieBreak::HighG) => loop8::<KEYED, true>(queue, frame, g, h, parent, seq),
        (KEYED, _) => loop8::<KEYED, false>(queue, frame, g, h, parent, seq),
        (LIFO, _) => loop8::<LIFO, false>(queue, frame, g, h, parent, seq),
        _ => loop8::<FIFO, false>(queue, frame, g, h, parent, seq),
    }
}
