//! The plain loop: a search without cosine term or filter (Dijkstra, A*, CP-A*) run to its
//! end without building events, ending in exactly the state stepping ends in.

use super::*;
use crate::search::Counters;

/// OPEN as the plain loop drives it: the same keys as [`BestFirst::push_open`] and the
/// same staleness test as [`BestFirst::pop_open`], with the queue's type known.
///
/// Without cosine term or filter the staleness test needs only the cell's state: an
/// entry is queued again only for a smaller G, whose F is then no larger (addition is
/// monotone), so an older entry of a cell still in OPEN can come out first only with an
/// F equal to today's — which is the case the full test accepts too. Debug builds check
/// the F (the tests run every configuration).
pub(super) trait PlainQueue {
    /// Queues `cell` whose g and h are `g` and `h`; `seq` is its insertion number.
    fn push(&mut self, cell: u32, g: f64, h: f64, seq: u32);
    /// The best live cell of OPEN.
    fn pop_live(&mut self, state: &[u8], g: &[f64], h: &[f64]) -> Option<u32>;
}

pub(super) const OPEN: u8 = CellState::Open as u8;

pub(super) struct PlainFloors<'a> {
    pub(super) queue: &'a mut FloorQueue<Entry>,
    pub(super) tie: TieBreak,
}

impl PlainQueue for PlainFloors<'_> {
    #[inline(always)]
    fn push(&mut self, cell: u32, g: f64, h: f64, seq: u32) {
        let tie = match self.tie {
            TieBreak::HighG => order_bits(-g),
            TieBreak::LowG => order_bits(g),
            TieBreak::Fifo | TieBreak::Lifo => 0,
        };
        let seq = if self.tie == TieBreak::Lifo {
            u32::MAX - seq
        } else {
            seq
        };
        let f = g + h;
        let entry = Entry {
            f: order_bits(f),
            tie,
            seq,
            cell,
        };
        self.queue.push(floor_bucket(f), entry);
    }
    #[inline(always)]
    fn pop_live(&mut self, state: &[u8], g: &[f64], h: &[f64]) -> Option<u32> {
        while let Some(e) = self.queue.pop() {
            let c = e.cell as usize;
            if state[c] == OPEN {
                debug_assert_eq!(e.f, order_bits(g[c] + h[c]));
                return Some(e.cell);
            }
        }
        None
    }
}

pub(super) struct PlainGroups<'a> {
    pub(super) queue: &'a mut GroupQueue,
    pub(super) tie: TieBreak,
}

impl PlainQueue for PlainGroups<'_> {
    #[inline(always)]
    fn push(&mut self, cell: u32, g: f64, h: f64, seq: u32) {
        let tie = match self.tie {
            TieBreak::HighG => order_bits(-g),
            TieBreak::LowG => order_bits(g),
            TieBreak::Fifo | TieBreak::Lifo => 0,
        };
        let f = g + h;
        self.queue.push(order_bits(f), tie, seq, cell);
    }
    #[inline(always)]
    fn pop_live(&mut self, state: &[u8], g: &[f64], h: &[f64]) -> Option<u32> {
        while let Some((f, _, cell)) = self.queue.pop() {
            let c = cell as usize;
            if state[c] == OPEN {
                debug_assert_eq!(f, order_bits(g[c] + h[c]));
                return Some(cell);
            }
        }
        None
    }
}

/// The loop of a search without cosine term or filter, from a pop to the goal's
/// expansion or to exhaustion; returns the phase that follows. It makes exactly the
/// transitions that stepping makes there — the same pops, the same neighbours in the
/// same order (those of [`Grid::neighbors`]), the same g, h, parents, states, insertion
/// numbers and counters — but builds no event and keeps its state in locals. `estimate`
/// is `cfg.heuristic` towards the goal. Tests compare it with stepping for every
/// configuration it serves.
///
/// What makes it cheap: the state byte of a neighbour says all it needs (an obstacle is
/// [`CellState::Blocked`], so the grid is not read, and the diagonals' corner rule reads
/// the orthogonal states already loaded); the counters that follow from others (cells
/// opened: the frame's list of touched cells grows by one per cell opened; events: one
/// per pop, cell opened and cell updated) are worked out once at the end; the largest
/// OPEN is taken before each pop, where every maximum is seen.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn plain_loop<Q: PlainQueue, E: Fn(Point) -> f64, const EIGHT: bool>(
    queue: &mut Q,
    frame: &mut Frame,
    cfg: &BestFirstConfig,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    seq: &mut u32,
    estimate: E,
) -> Phase {
    const D: f64 = std::f64::consts::SQRT_2;
    const FREE: u8 = CellState::Free as u8;
    const BLOCKED: u8 = CellState::Blocked as u8;
    let (w, height) = (frame.grid.width(), frame.grid.height());
    let (start, goal_point) = (frame.start, frame.goal);
    let goal = frame.grid.id(goal_point);
    debug_assert_eq!(EIGHT, cfg.neighborhood == Neighborhood::Eight);
    let cross = cfg.cross;
    let Frame {
        state,
        touched: touched_list,
        counters,
        ..
    } = frame;
    // Moved out for the loop, as the queue (see `run_plain`).
    let mut touched = std::mem::take(touched_list);
    // One length for every per-cell array, so that one register serves all their bounds.
    let cells = state.len();
    let (state, g, h, parent) = (
        &mut state[..cells],
        &mut g[..cells],
        &mut h[..cells],
        &mut parent[..cells],
    );
    let touched_before = touched.len();
    let mut c = *counters;
    let (mut open, mut max_open) = (c.open_size, c.max_open);
    let (mut expanded, mut updated, mut exhausted) = (0u64, 0u64, false);
    let mut s = *seq;
    let phase = loop {
        max_open = max_open.max(open);
        let Some(q) = queue.pop_live(state, g, h) else {
            // No deferred queue without the filter: the search is exhausted.
            exhausted = true;
            break Phase::Done;
        };
        state[q as usize] = CellState::Closed as u8;
        open -= 1;
        expanded += 1;
        if q == goal {
            break Phase::Found;
        }
        let gq = g[q as usize];
        let (x, y) = (q % w, q / w);
        // What `BestFirst::relax` does for a neighbour in state `st`: cell `$n` at
        // (`$x`, `$y`), a step of `$cost` away (a macro, so that every call site is
        // inlined; the cell id is formed only where the cell exists).
        macro_rules! visit {
            ($st:expr, $n:expr, $cost:expr, $x:expr, $y:expr) => {{
                let st: u8 = $st;
                if st == FREE {
                    let n: u32 = $n;
                    let i = n as usize;
                    let ng = gq + $cost;
                    let p = Point::new($x, $y);
                    // As `BestFirst::heuristic` with ω = 0.
                    let mut hn = estimate(p);
                    if cross != 0.0 {
                        hn += cross * cross_product(p, start, goal_point);
                    }
                    g[i] = ng;
                    parent[i] = q;
                    h[i] = hn;
                    state[i] = OPEN;
                    touched.push(n);
                    open += 1;
                    s += 1;
                    queue.push(n, ng, hn, s);
                } else if st == OPEN {
                    let n: u32 = $n;
                    let i = n as usize;
                    let ng = gq + $cost;
                    if ng < g[i] {
                        g[i] = ng;
                        parent[i] = q;
                        updated += 1;
                        s += 1;
                        queue.push(n, ng, h[i], s);
                    }
                }
            }};
        }
        // The orthogonal neighbours' states, outside the grid as if blocked, read before
        // any visit changes one (a visit changes only its own cell).
        let right = if x + 1 < w {
            state[q as usize + 1]
        } else {
            BLOCKED
        };
        let down = if y + 1 < height {
            state[(q + w) as usize]
        } else {
            BLOCKED
        };
        let left = if x > 0 {
            state[q as usize - 1]
        } else {
            BLOCKED
        };
        let up = if y > 0 {
            state[(q - w) as usize]
        } else {
            BLOCKED
        };
        visit!(right, q + 1, 1.0, x + 1, y);
        visit!(down, q + w, 1.0, x, y + 1);
        visit!(left, q - 1, 1.0, x - 1, y);
        visit!(up, q - w, 1.0, x, y - 1);
        if EIGHT {
            // A diagonal needs both orthogonal cells it passes free (not blocked).
            let (right, down, left, up) = (
                right != BLOCKED,
                down != BLOCKED,
                left != BLOCKED,
                up != BLOCKED,
            );
            if down && right {
                let n = q + w + 1;
                visit!(state[n as usize], n, D, x + 1, y + 1);
            }
            if down && left {
                let n = q + w - 1;
                visit!(state[n as usize], n, D, x - 1, y + 1);
            }
            if up && left {
                let n = q - w - 1;
                visit!(state[n as usize], n, D, x - 1, y - 1);
            }
            if up && right {
                let n = q - w + 1;
                visit!(state[n as usize], n, D, x + 1, y - 1);
            }
        }
    };
    let opened = (touched.len() - touched_before) as u64;
    *touched_list = touched;
    add_run(&mut c, opened, expanded, updated, open, max_open, exhausted);
    *counters = c;
    *seq = s;
    phase
}

/// What one run of a plain loop adds to the counters: the cells `opened`, `expanded` and
/// `updated`, OPEN left at `open` cells with `max_open` its largest, and one event per
/// pop, cell opened and cell updated (and one for running out of cells, if `exhausted`).
#[inline(always)]
pub(super) fn add_run(
    c: &mut Counters,
    opened: u64,
    expanded: u64,
    updated: u64,
    open: u64,
    max_open: u64,
    exhausted: bool,
) {
    c.opened += opened;
    c.expanded += expanded;
    c.updated += updated;
    c.open_size = open;
    c.max_open = max_open;
    c.events += expanded + opened + updated + exhausted as u64;
}
