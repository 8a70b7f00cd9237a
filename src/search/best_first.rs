//! Best-first search on F = G + H: Dijkstra, A\*, CP-A\* and the paper's improved A\*.
//!
//! One engine serves them all; a [`BestFirstConfig`] says which heuristic terms are on.
//! OPEN uses lazy deletion (an improved cell is pushed again and the stale entry skipped
//! when popped), and every per-cell quantity is a flat array, so the loop allocates
//! nothing once the buffers have grown to the grid. OPEN is a binary heap in general and
//! a [`BucketQueue`] when every F is an integer (see `Open`); both pop in exactly the
//! same order, so the choice never changes an event.

use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::sync::Arc;

use super::bucket::{floor_bucket, BucketQueue, FloorQueue, GroupQueue, LevelQueue};
use super::{CellInfo, CellState, Event, Frame, Outcome, StepSearch, NO_PARENT};
use crate::error::Result;
use crate::grid::{Grid, Neighborhood, Neighbors, Point};
use crate::heuristic::{cross_product, Cosine, Heuristic};

mod config;
mod lazy;
mod list;
mod plain;
mod plain4;
mod plain8;

pub use config::{check_cosine_parameters, BestFirstConfig, FilterMode, TieBreak};
pub use lazy::Stepped;
use plain::{plain_loop, PlainFloors, PlainGroups};
use plain4::{plain_buckets, plain_levels};
use plain8::plain_loop8;

/// An OPEN entry. Priorities are kept as order-preserving integer images of the f64
/// values, so the heap compares integers only: this is the hottest comparison of the
/// crate. An entry is stale once its cell left OPEN or got a smaller F.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Entry {
    f: u64,
    tie: u64,
    seq: u32,
    cell: u32,
}

impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    // Reversed, so that std's max-heap pops the smallest (f, tie, seq).
    #[inline]
    fn cmp(&self, other: &Self) -> Ordering {
        (other.f, other.tie, other.seq).cmp(&(self.f, self.tie, self.seq))
    }
}

/// Maps an f64 to a u64 with the same order (for non-NaN values).
#[inline]
pub(crate) fn order_bits(x: f64) -> u64 {
    let b = x.to_bits();
    if b >> 63 == 1 {
        !b
    } else {
        b | (1 << 63)
    }
}

/// The inverse of [`order_bits`].
#[inline]
pub(crate) fn from_order_bits(b: u64) -> f64 {
    f64::from_bits(if b >> 63 == 1 { b & !(1 << 63) } else { !b })
}

/// OPEN, chosen once per configuration. Both pop the smallest (F, tie, insertion
/// number); stale entries are skipped by the caller.
// `repr(u8)`: the variant is a tag byte of its own, one load to tell, where the niche in a
// vector's capacity took a few instructions (the single step asks once or twice an event).
#[derive(Debug, Clone)]
#[repr(u8)]
enum Open {
    /// Any F: one binary heap of [`Entry`] (the reference the other two are tested
    /// against).
    #[cfg_attr(not(test), allow(dead_code))]
    Heap(BinaryHeap<Entry>),
    /// Any F: a small heap of [`Entry`] per ⌊F⌋ (see [`FloorQueue`]), the same pop
    /// order as one heap.
    Floors(FloorQueue<Entry>),
    /// F that repeats exactly (a sum of unit and √2 steps plus the octile, Manhattan or
    /// zero heuristic, no cross-product or cosine term: 8-connected A\* and Dijkstra):
    /// one group per key (F, tie) in insertion order, the groups of one ⌊F⌋ sorted (see
    /// [`GroupQueue`]), the same pop order as one heap.
    Groups(GroupQueue),
    /// Integer F and H (4-connected, Manhattan or zero heuristic, no cross-product or
    /// cosine term), tie-break high-g or low-g: a bucket per F, a sub-bucket per integer
    /// tie key. `top` bounds H on the grid, for the low-G key.
    Buckets { queue: BucketQueue, top: u32 },
    /// Integer F, tie-break fifo or lifo: a level per F and nothing else (the tie is the
    /// insertion order).
    Levels(LevelQueue),
}

impl Open {
    fn for_config(cfg: &BestFirstConfig) -> Open {
        let integer_f = cfg.neighborhood == Neighborhood::Four
            && matches!(cfg.heuristic, Heuristic::Manhattan | Heuristic::Zero)
            && cfg.cross == 0.0
            && cfg.omega == 0.0;
        let keyless = matches!(cfg.tie, TieBreak::Fifo | TieBreak::Lifo);
        if integer_f && keyless {
            Open::Levels(LevelQueue::new(cfg.tie == TieBreak::Lifo))
        } else if integer_f {
            Open::Buckets {
                queue: BucketQueue::new(cfg.tie == TieBreak::Lifo),
                top: 0,
            }
        } else if cfg.heuristic != Heuristic::Euclidean && cfg.cross == 0.0 && cfg.omega == 0.0 {
            // High-g's pushes into the group being popped come first: the layout that
            // makes them appends.
            Open::Groups(if cfg.tie == TieBreak::HighG {
                GroupQueue::keyed_from_back()
            } else {
                GroupQueue::new(cfg.tie == TieBreak::Lifo, !keyless)
            })
        } else {
            Open::Floors(FloorQueue::default())
        }
    }

    fn clear(&mut self, grid: &Grid) {
        match self {
            Open::Heap(heap) => heap.clear(),
            Open::Floors(queue) => queue.clear(),
            Open::Groups(queue) => queue.clear(),
            Open::Levels(queue) => queue.clear(),
            Open::Buckets { queue, top } => {
                queue.clear();
                *top = grid.width() + grid.height();
            }
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Start,
    Pop,
    Neighbors,
    Found,
    Done,
}

/// A step-wise best-first search (Dijkstra, A\*, CP-A\*, improved A\*).
///
/// ```
/// use cosine_astar::grid::{Grid, Neighborhood, Point};
/// use cosine_astar::search::{BestFirst, BestFirstConfig, StepSearch};
/// let grid = Grid::new(5, 5).unwrap();
/// let cfg = BestFirstConfig::astar(Neighborhood::Four);
/// let mut search = BestFirst::new(&grid, Point::new(0, 0), Point::new(4, 4), cfg).unwrap();
/// let first = search.next().unwrap();
/// assert_eq!(first.kind(), "open"); // the start enters OPEN
/// let outcome = search.run_to_end();
/// assert_eq!(outcome.length, Some(8.0));
/// ```
#[derive(Debug, Clone)]
pub struct BestFirst {
    frame: Frame,
    cfg: BestFirstConfig,
    cosine: Cosine,
    g: Vec<f64>,
    h: Vec<f64>,
    parent: Vec<u32>,
    /// Scratch of the plain loops on the level and bucket queues: the cells they opened
    /// (once a cell at most).
    opened: Vec<u32>,
    open: Open,
    deferred: BinaryHeap<Entry>,
    seq: u32,
    phase: Phase,
    current: u32,
    around: Neighbors,
    /// The neighbours of `current` still to visit on the integer-F queues without filter
    /// ([`step_int4`](Self::step_int4)); `around` serves the other configurations.
    around4: Around4,
}

/// What [`BestFirst::step_int4`] keeps of the cell it expanded, for the events of its
/// neighbours: computed once at the expansion, not per event.
#[derive(Debug, Clone, Copy, Default)]
struct Around4 {
    /// The directions (bit 0 right, 1 down, 2 left, 3 up: the order of
    /// [`Grid::neighbors`]) whose neighbour gets an event, an `open` or an `update`.
    todo: u8,
    /// The directions whose step goes towards the goal: with the Manhattan heuristic the
    /// neighbour's H is the expanded cell's minus one, else plus one.
    closer: u8,
    /// The expanded cell's G + 1: the G of each of those neighbours.
    ng: f64,
    /// The expanded cell's H.
    hq: f64,
    /// The F of a neighbour towards the goal and of one away from it (the same with the
    /// zero heuristic): the expanded cell's F + 0 and + 2 (+ 1 and + 1), in integers, so
    /// the queue's level needs no cast from G + H.
    f_closer: u32,
    f_away: u32,
}

/// A neighbour's visit on the integer-F path ([`BestFirst::int4_visit`]): an `open` of
/// `cell` when `opened`, else an `update`, reached from `parent` with G `g` and H `h`.
#[derive(Debug, Clone, Copy)]
struct Visit {
    opened: bool,
    cell: u32,
    parent: u32,
    g: f64,
    h: f64,
}

impl Visit {
    #[inline(always)]
    fn event(self) -> Event {
        let Visit {
            opened,
            cell,
            parent,
            g,
            h,
        } = self;
        if opened {
            Event::Open {
                cell,
                parent: Some(parent),
                g,
                h,
                f: g + h,
            }
        } else {
            Event::Update {
                cell,
                parent,
                g,
                h,
                f: g + h,
            }
        }
    }
}

/// An expansion on the integer-F path ([`BestFirst::int4_expand`]): `cell` with its G,
/// H and (integer) F.
#[derive(Debug, Clone, Copy)]
struct Expansion {
    cell: u32,
    g: f64,
    h: f64,
    f: u32,
}

impl Expansion {
    #[inline(always)]
    fn event(self) -> Event {
        Event::Expand {
            cell: self.cell,
            g: self.g,
            h: self.h,
            f: self.f as f64,
        }
    }
}

impl BestFirst {
    /// A search from `start` to `goal`; both must be free cells of `grid`.
    pub fn new(grid: &Grid, start: Point, goal: Point, cfg: BestFirstConfig) -> Result<Self> {
        BestFirst::shared(Arc::new(grid.clone()), start, goal, cfg)
    }

    /// A search on a shared grid (not copied); see [`new`](Self::new).
    pub fn shared(
        grid: Arc<Grid>,
        start: Point,
        goal: Point,
        cfg: BestFirstConfig,
    ) -> Result<Self> {
        cfg.validate()?;
        let mut search = BestFirst {
            frame: Frame::shared(grid, start, goal)?,
            cfg,
            cosine: Cosine::new(start, goal),
            g: Vec::new(),
            h: Vec::new(),
            parent: Vec::new(),
            opened: Vec::new(),
            open: Open::for_config(&cfg),
            deferred: BinaryHeap::new(),
            seq: 0,
            phase: Phase::Start,
            current: 0,
            around: Neighbors::default(),
            around4: Around4::default(),
        };
        search.reset_buffers();
        Ok(search)
    }

    /// Starts over on a (possibly different) grid and endpoints, reusing the buffers; a
    /// grid equal to the one held is not copied.
    pub fn restart_on(&mut self, grid: &Grid, start: Point, goal: Point) -> Result<()> {
        self.frame.reset(grid, start, goal)?;
        self.reset_buffers();
        Ok(())
    }

    /// After a frame reset: everything else back to a new search, in O(cells the last
    /// search touched) when the grid is the same.
    fn reset_buffers(&mut self) {
        let (start, goal) = (self.frame.start, self.frame.goal);
        let grid = &*self.frame.grid;
        self.cosine = Cosine::new(start, goal);
        // g, h and parent are read only for cells this search reached (state open,
        // closed, filtered or path; the frame reset marks every cell free or blocked),
        // so they keep the previous search's values: no 20 bytes a cell to rewrite.
        let n = grid.len();
        // The first time, zeroed memory (from the system, not written cell by cell);
        // the values are never read before the search writes them.
        if self.g.is_empty() {
            (self.g, self.h, self.parent) = (vec![0.0; n], vec![0.0; n], vec![0; n]);
        }
        self.g.resize(n, f64::INFINITY);
        self.h.resize(n, f64::NAN);
        self.parent.resize(n, NO_PARENT);
        // The group queue's loop writes the cells it opens straight into the frame's list.
        if matches!(self.open, Open::Levels(_) | Open::Buckets { .. }) {
            if self.opened.is_empty() {
                self.opened = vec![0; n];
            }
            self.opened.resize(n, 0);
        }
        self.open.clear(grid);
        self.deferred.clear();
        self.seq = 0;
        self.phase = Phase::Start;
    }

    /// The configuration in use.
    pub fn config(&self) -> &BestFirstConfig {
        &self.cfg
    }

    /// Whether this search needs cos θ at all (for H₁ or for the filter).
    #[inline]
    fn uses_cosine(&self) -> bool {
        self.cfg.omega != 0.0 || self.cfg.filter != FilterMode::Off
    }

    /// H (or H₁) at `p`, given its cos θ (ignored unless ω ≠ 0).
    #[inline]
    fn heuristic(&self, p: Point, cos: f64) -> f64 {
        let mut h = self.cfg.heuristic.estimate(p, self.frame.goal);
        if self.cfg.cross != 0.0 {
            h += self.cfg.cross * cross_product(p, self.frame.start, self.frame.goal);
        }
        if self.cfg.omega != 0.0 {
            h -= self.cfg.omega * cos;
        }
        h
    }

    #[inline]
    fn entry(&mut self, cell: u32) -> Entry {
        let g = self.g[cell as usize];
        let tie = match self.cfg.tie {
            TieBreak::HighG => order_bits(-g),
            TieBreak::LowG => order_bits(g),
            TieBreak::Fifo | TieBreak::Lifo => 0,
        };
        self.seq += 1;
        let seq = if self.cfg.tie == TieBreak::Lifo {
            u32::MAX - self.seq
        } else {
            self.seq
        };
        Entry {
            f: order_bits(g + self.h[cell as usize]),
            tie,
            seq,
            cell,
        }
    }

    /// Whether `e` still describes its cell, which must be in state `wanted`.
    #[inline]
    fn is_live(&self, e: &Entry, wanted: CellState) -> bool {
        let c = e.cell as usize;
        self.frame.byte(e.cell) == wanted as u8 && e.f == order_bits(self.g[c] + self.h[c])
    }

    /// The best live cell of OPEN and its F.
    #[inline(always)]
    fn pop_open(&mut self) -> Option<(u32, f64)> {
        match &mut self.open {
            Open::Floors(queue) => {
                while let Some(e) = queue.pop() {
                    let c = e.cell as usize;
                    if self.frame.byte(e.cell) == CellState::Open as u8
                        && e.f == order_bits(self.g[c] + self.h[c])
                    {
                        return Some((e.cell, from_order_bits(e.f)));
                    }
                }
                None
            }
            Open::Groups(queue) => {
                while let Some((f, _, cell)) = queue.pop() {
                    let c = cell as usize;
                    if self.frame.byte(cell) == CellState::Open as u8
                        && f == order_bits(self.g[c] + self.h[c])
                    {
                        return Some((cell, from_order_bits(f)));
                    }
                }
                None
            }
            Open::Heap(heap) => {
                while let Some(e) = heap.pop() {
                    let c = e.cell as usize;
                    if self.frame.byte(e.cell) == CellState::Open as u8
                        && e.f == order_bits(self.g[c] + self.h[c])
                    {
                        return Some((e.cell, from_order_bits(e.f)));
                    }
                }
                None
            }
            Open::Buckets { queue, .. } => {
                while let Some((f, cell)) = queue.pop() {
                    let c = cell as usize;
                    let f = f as f64;
                    if self.frame.byte(cell) == CellState::Open as u8 && f == self.g[c] + self.h[c]
                    {
                        return Some((cell, f));
                    }
                }
                None
            }
            Open::Levels(queue) => {
                while let Some((f, cell)) = queue.pop() {
                    let c = cell as usize;
                    let f = f as f64;
                    if self.frame.byte(cell) == CellState::Open as u8 && f == self.g[c] + self.h[c]
                    {
                        return Some((cell, f));
                    }
                }
                None
            }
        }
    }

    fn pop_deferred(&mut self) -> Option<Entry> {
        while let Some(e) = self.deferred.pop() {
            if self.is_live(&e, CellState::Filtered) {
                return Some(e);
            }
        }
        None
    }

    // Always inlined: an outlined call costs the heap path a few percent.
    #[inline(always)]
    fn push_open(&mut self, cell: u32) {
        if let Open::Levels(queue) = &mut self.open {
            self.seq += 1;
            let (g, h) = (self.g[cell as usize], self.h[cell as usize]);
            queue.push((g + h) as u32, cell);
        } else if let Open::Buckets { queue, top } = &mut self.open {
            // The insertion number is implicit in the bucket order, but the counter
            // still advances: the deferred heap shares it.
            self.seq += 1;
            let (g, h) = (self.g[cell as usize], self.h[cell as usize]);
            let sub = match self.cfg.tie {
                TieBreak::HighG => h as u32,
                TieBreak::LowG => *top - h as u32,
                TieBreak::Fifo | TieBreak::Lifo => 0,
            };
            queue.push((g + h) as u32, sub, cell);
        } else {
            let e = self.entry(cell);
            match &mut self.open {
                Open::Floors(queue) => queue.push(floor_bucket(from_order_bits(e.f)), e),
                Open::Groups(queue) => queue.push(e.f, e.tie, e.seq, e.cell),
                Open::Heap(heap) => heap.push(e),
                Open::Buckets { .. } | Open::Levels(_) => {}
            }
        }
    }

    #[inline(always)]
    fn enter_open(&mut self, cell: u32) {
        self.frame.set(cell, CellState::Open);
        self.frame.counters.open_size += 1;
        self.frame.counters.max_open = self
            .frame
            .counters
            .max_open
            .max(self.frame.counters.open_size);
        self.push_open(cell);
    }

    /// Looks at one neighbour of `q`; returns the event it causes, if any.
    #[inline(always)]
    fn relax(&mut self, q: u32, n: u32, cost: f64) -> Option<Event> {
        let state = self.frame.get(n);
        if state == CellState::Closed {
            return None;
        }
        let ng = self.g[q as usize] + cost;
        match state {
            CellState::Closed | CellState::Blocked | CellState::Path => None,
            CellState::Free => {
                self.g[n as usize] = ng;
                self.parent[n as usize] = q;
                let p = self.frame.grid.point(n);
                let cos = if self.uses_cosine() {
                    self.cosine.at(p)
                } else {
                    1.0
                };
                self.h[n as usize] = self.heuristic(p, cos);
                if self.cfg.filter != FilterMode::Off
                    && p != self.frame.goal
                    && cos < self.cfg.min_cos
                {
                    self.frame.set(n, CellState::Filtered);
                    self.frame.counters.filtered += 1;
                    if self.cfg.filter == FilterMode::Deferred {
                        let e = self.entry(n);
                        self.deferred.push(e);
                    }
                    return Some(Event::Filter { cell: n, cos });
                }
                self.enter_open(n);
                self.frame.counters.opened += 1;
                let h = self.h[n as usize];
                Some(Event::Open {
                    cell: n,
                    parent: Some(q),
                    g: ng,
                    h,
                    f: ng + h,
                })
            }
            CellState::Open | CellState::Filtered => {
                // A strictly filtered cell is gone for good; it is never improved.
                if ng >= self.g[n as usize]
                    || (state == CellState::Filtered && self.cfg.filter == FilterMode::Strict)
                {
                    return None;
                }
                self.g[n as usize] = ng;
                self.parent[n as usize] = q;
                if state == CellState::Open {
                    self.push_open(n);
                } else {
                    let e = self.entry(n);
                    self.deferred.push(e);
                }
                self.frame.counters.updated += 1;
                let h = self.h[n as usize];
                Some(Event::Update {
                    cell: n,
                    parent: q,
                    g: ng,
                    h,
                    f: ng + h,
                })
            }
        }
    }

    /// Whether [`run_plain`](Self::run_plain) may stand in for stepping: no cosine
    /// term, no filter, and an OPEN other than the reference heap.
    #[inline]
    fn plain(&self) -> bool {
        self.cfg.filter == FilterMode::Off
            && self.cfg.omega == 0.0
            && !matches!(self.open, Open::Heap(_))
    }

    /// The transitions of [`step`](Self::step) from a pop to the goal's expansion (or
    /// exhaustion), for a search without cosine term or filter ([`plain`](Self::plain)):
    /// see [`plain_loop`].
    fn run_plain(&mut self) {
        debug_assert!(self.phase == Phase::Pop && self.plain());
        let BestFirst {
            frame,
            cfg,
            g,
            h,
            parent,
            opened,
            open,
            seq,
            phase,
            ..
        } = self;
        let (tie, goal) = (cfg.tie, frame.goal);
        let heuristic = cfg.heuristic;
        // One copy of the loop per queue for its usual heuristic, where the estimate is
        // inlined, and one for the others, which dispatch on the heuristic per cell.
        // The neighbourhood is a constant of each copy too: integer F (the bucket and
        // level queues) means 4-connected.
        macro_rules! run {
            ($queue:expr, $usual:ident, $eight:expr) => {
                match heuristic {
                    Heuristic::$usual => {
                        plain_loop::<_, _, $eight>($queue, frame, cfg, g, h, parent, seq, |p| {
                            Heuristic::$usual.estimate(p, goal)
                        })
                    }
                    other => plain_loop::<_, _, $eight>(
                        $queue,
                        frame,
                        cfg,
                        g,
                        h,
                        parent,
                        seq,
                        move |p| other.estimate(p, goal),
                    ),
                }
            };
        }
        // Integer F (the level and bucket queues): 4-connected, the Manhattan or zero
        // heuristic, no cross term.
        let manhattan = heuristic == Heuristic::Manhattan;
        debug_assert!(
            manhattan
                || heuristic == Heuristic::Zero
                || !matches!(open, Open::Levels(_) | Open::Buckets { .. })
        );
        let o = opened;
        *phase = match open {
            Open::Levels(queue) => match (queue.lifo, manhattan) {
                (true, true) => plain_levels::<true, true>(queue, frame, g, h, parent, o, seq),
                (true, false) => plain_levels::<true, false>(queue, frame, g, h, parent, o, seq),
                (false, true) => plain_levels::<false, true>(queue, frame, g, h, parent, o, seq),
                (false, false) => plain_levels::<false, false>(queue, frame, g, h, parent, o, seq),
            },
            Open::Buckets { queue, top } => {
                let t = *top;
                match (tie == TieBreak::HighG, manhattan) {
                    (true, true) => {
                        plain_buckets::<true, true>(queue, t, frame, g, h, parent, o, seq)
                    }
                    (true, false) => {
                        plain_buckets::<true, false>(queue, t, frame, g, h, parent, o, seq)
                    }
                    (false, true) => {
                        plain_buckets::<false, true>(queue, t, frame, g, h, parent, o, seq)
                    }
                    (false, false) => {
                        plain_buckets::<false, false>(queue, t, frame, g, h, parent, o, seq)
                    }
                }
            }
            Open::Groups(queue)
                if cfg.neighborhood == Neighborhood::Eight && heuristic == Heuristic::Octile =>
            {
                plain_loop8(queue, tie, frame, g, h, parent, seq)
            }
            Open::Groups(queue) if cfg.neighborhood == Neighborhood::Eight => {
                run!(&mut PlainGroups { queue, tie }, Octile, true)
            }
            Open::Groups(queue) => run!(&mut PlainGroups { queue, tie }, Octile, false),
            Open::Floors(queue) if cfg.neighborhood == Neighborhood::Eight => {
                run!(&mut PlainFloors { queue, tie }, Octile, true)
            }
            Open::Floors(queue) => run!(&mut PlainFloors { queue, tie }, Euclidean, false),
            Open::Heap(_) => unreachable!("the plain loop never runs on the reference heap"),
        };
    }

    /// The next event: [`step_int4`](Self::step_int4) for a pop or a neighbour on the
    /// integer-F queues without filter, [`step_general`](Self::step_general) otherwise.
    #[inline(always)]
    fn step(&mut self) -> Option<Event> {
        if self.int4() {
            // A neighbour's visit, the commonest event, inline; a pop in its own function.
            if self.phase == Phase::Neighbors {
                return Some(self.int4_visit());
            }
            if self.phase == Phase::Pop {
                return self.step_int4();
            }
        }
        self.step_general()
    }

    /// Whether [`step_int4`](Self::step_int4) serves this search's pops and neighbours:
    /// the level or bucket queue (4-connected, integer F: unit steps, the Manhattan or
    /// zero heuristic, no cross or cosine term) and no filter.
    #[inline(always)]
    fn int4(&self) -> bool {
        self.cfg.filter == FilterMode::Off
            && matches!(self.open, Open::Levels(_) | Open::Buckets { .. })
    }

    /// The neighbour visit of [`step_int4`](Self::step_int4) (phase `Neighbors`): the
    /// event of the next direction in `around4.todo`, an `open` for a free cell, else an
    /// `update` (the cell is open with a larger G: `todo` holds only those).
    #[inline(always)]
    fn int4_visit(&mut self) -> Event {
        self.int4_visit_raw().event()
    }

    /// [`int4_visit`](Self::int4_visit), its event as numbers (see [`Visit`]).
    #[inline(always)]
    fn int4_visit_raw(&mut self) -> Visit {
        const FREE: u8 = CellState::Free as u8;
        let a = &mut self.around4;
        debug_assert!(a.todo != 0);
        let d = a.todo.trailing_zeros();
        a.todo &= a.todo - 1;
        if a.todo == 0 {
            self.phase = Phase::Pop;
        }
        let (ng, hq, closer) = (a.ng, a.hq, a.closer >> d & 1 == 1);
        let f = if closer { a.f_closer } else { a.f_away };
        let q = self.current;
        // Right (+1), down (+w), left (-1), up (-w).
        let by = if d & 1 == 0 {
            1
        } else {
            self.frame.grid.width()
        };
        let n = if d & 2 == 0 { q + by } else { q - by };
        let i = n as usize;
        self.g[i] = ng;
        self.parent[i] = q;
        if self.frame.state[i] == FREE {
            let h = if self.cfg.heuristic == Heuristic::Zero {
                0.0
            } else if closer {
                hq - 1.0
            } else {
                hq + 1.0
            };
            debug_assert_eq!(h, self.heuristic(self.frame.grid.point(n), 1.0), "cell {n}");
            self.h[i] = h;
            // `enter_open`: the cell's state (first touched now), the counters, the queue.
            self.frame.state[i] = CellState::Open as u8;
            self.frame.touched.push(n);
            let c = &mut self.frame.counters;
            c.open_size += 1;
            c.max_open = c.max_open.max(c.open_size);
            c.opened += 1;
            self.push_int4(n, f, h);
            return Visit {
                opened: true,
                cell: n,
                parent: q,
                g: ng,
                h,
            };
        }
        debug_assert_eq!(self.frame.state[i], CellState::Open as u8);
        let h = self.h[i];
        self.push_int4(n, f, h);
        self.frame.counters.updated += 1;
        Visit {
            opened: false,
            cell: n,
            parent: q,
            g: ng,
            h,
        }
    }

    /// [`push_open`](Self::push_open) on the level or bucket queue of `cell`, whose F and
    /// H are `f` and `h`.
    #[inline(always)]
    fn push_int4(&mut self, cell: u32, f: u32, h: f64) {
        debug_assert_eq!(
            f as f64,
            self.g[cell as usize] + self.h[cell as usize],
            "cell {cell}"
        );
        self.seq += 1;
        match &mut self.open {
            Open::Levels(queue) => queue.push(f, cell),
            Open::Buckets { queue, top } => {
                let sub = match self.cfg.tie {
                    TieBreak::HighG => h as u32,
                    TieBreak::LowG => *top - h as u32,
                    TieBreak::Fifo | TieBreak::Lifo => 0,
                };
                queue.push(f, sub, cell);
            }
            _ => unreachable!("step_int4 serves the level and bucket queues"),
        }
    }

    /// [`step_general`](Self::step_general)'s transitions from a pop or a neighbour
    /// visit, for the configurations of [`int4`](Self::int4), with what changes only per
    /// expansion worked out at the expansion: which of the four neighbours get an event
    /// (in bounds, and free, or open with a larger G: a visit changes its own cell only,
    /// so each neighbour is judged as its visit would judge it), which steps go towards
    /// the goal (a neighbour's H is then the expanded cell's minus one, else plus one,
    /// exactly the Manhattan estimate; zero with the zero heuristic), and G + 1. A visit
    /// is then one event, without a look at the cells that give none.
    #[inline(never)]
    fn step_int4(&mut self) -> Option<Event> {
        if self.phase == Phase::Neighbors {
            return Some(self.int4_visit());
        }
        match self.int4_expand() {
            Some(x) => Some(x.event()),
            // OPEN is empty: the general step ends the search (its pop finds nothing either).
            None => self.step_general(),
        }
    }

    /// The pop and expansion of [`step_int4`](Self::step_int4) (phase `Pop`), its `expand`
    /// event as numbers; `None`, with nothing changed but stale entries dropped, when OPEN
    /// is empty.
    #[inline(always)]
    fn int4_expand(&mut self) -> Option<Expansion> {
        const FREE: u8 = CellState::Free as u8;
        const OPEN: u8 = CellState::Open as u8;
        let w = self.frame.grid.width();
        debug_assert!(self.phase == Phase::Pop);
        let state = &self.frame.state;
        let (g, h) = (&self.g, &self.h);
        let live = |f: u32, cell: u32| {
            let c = cell as usize;
            state[c] == OPEN && f as f64 == g[c] + h[c]
        };
        let popped = match &mut self.open {
            Open::Levels(queue) => loop {
                match queue.pop() {
                    Some((f, cell)) if live(f, cell) => break Some((f, cell)),
                    Some(_) => {}
                    None => break None,
                }
            },
            Open::Buckets { queue, .. } => loop {
                match queue.pop() {
                    Some((f, cell)) if live(f, cell) => break Some((f, cell)),
                    Some(_) => {}
                    None => break None,
                }
            },
            _ => unreachable!("step_int4 serves the level and bucket queues"),
        };
        let (f, q) = popped?;
        let qi = q as usize;
        // `frame.set`: the cell is open (`live`), so it was touched already.
        self.frame.state[qi] = CellState::Closed as u8;
        self.frame.counters.open_size -= 1;
        self.frame.counters.expanded += 1;
        let (gq, hq) = (self.g[qi], self.h[qi]);
        let goal = self.frame.goal;
        if q == goal.y * w + goal.x {
            self.phase = Phase::Found;
        } else {
            let (x, y) = (q % w, q / w);
            let cells = self.frame.state.len();
            let ng = gq + 1.0;
            let state = &self.frame.state;
            let g = &self.g;
            let gets = |n: u32| {
                let s = state[n as usize];
                s == FREE || (s == OPEN && ng < g[n as usize])
            };
            let todo = u8::from(x + 1 < w && gets(q + 1))
                | u8::from(qi + (w as usize) < cells && gets(q + w)) << 1
                | u8::from(x > 0 && gets(q - 1)) << 2
                | u8::from(q >= w && gets(q - w)) << 3;
            let closer = u8::from(x < goal.x)
                | u8::from(y < goal.y) << 1
                | u8::from(x > goal.x) << 2
                | u8::from(y > goal.y) << 3;
            let zero = self.cfg.heuristic == Heuristic::Zero;
            self.around4 = Around4 {
                todo,
                closer,
                ng,
                hq,
                f_closer: if zero { f + 1 } else { f },
                f_away: if zero { f + 1 } else { f + 2 },
            };
            self.current = q;
            self.phase = if todo != 0 {
                Phase::Neighbors
            } else {
                Phase::Pop
            };
        }
        Some(Expansion {
            cell: q,
            g: gq,
            h: hq,
            f,
        })
    }

    /// The next event, for every configuration: the reference transitions.
    #[inline(never)]
    fn step_general(&mut self) -> Option<Event> {
        loop {
            match self.phase {
                Phase::Done => return None,
                Phase::Start => {
                    let s = self.frame.grid.id(self.frame.start);
                    self.g[s as usize] = 0.0;
                    self.parent[s as usize] = NO_PARENT;
                    self.h[s as usize] = self.heuristic(self.frame.start, 1.0);
                    self.enter_open(s);
                    self.phase = Phase::Pop;
                    let h = self.h[s as usize];
                    return Some(Event::Open {
                        cell: s,
                        parent: None,
                        g: 0.0,
                        h,
                        f: h,
                    });
                }
                Phase::Pop => {
                    let Some((q, f)) = self.pop_open() else {
                        if let Some(d) = self.pop_deferred() {
                            self.enter_open(d.cell);
                            self.frame.counters.released += 1;
                            return Some(Event::Release {
                                cell: d.cell,
                                g: self.g[d.cell as usize],
                                f: from_order_bits(d.f),
                            });
                        }
                        self.phase = Phase::Done;
                        return Some(Event::Exhausted);
                    };
                    self.frame.set(q, CellState::Closed);
                    self.frame.counters.open_size -= 1;
                    self.frame.counters.expanded += 1;
                    if self.frame.grid.point(q) == self.frame.goal {
                        self.phase = Phase::Found;
                    } else {
                        self.phase = Phase::Neighbors;
                        self.current = q;
                        self.around = self.frame.grid.neighbors(q, self.cfg.neighborhood);
                    }
                    return Some(Event::Expand {
                        cell: q,
                        g: self.g[q as usize],
                        h: self.h[q as usize],
                        f,
                    });
                }
                Phase::Neighbors => {
                    while let Some((n, cost)) = self.around.next() {
                        if let Some(ev) = self.relax(self.current, n, cost) {
                            return Some(ev);
                        }
                    }
                    self.phase = Phase::Pop;
                }
                Phase::Found => {
                    self.phase = Phase::Done;
                    return Some(self.frame.found(&self.parent, &self.g));
                }
            }
        }
    }
}

super::iterate_by_step!(BestFirst);

impl StepSearch for BestFirst {
    fn run_to_end(&mut self) -> Outcome {
        self.finish();
        self.outcome()
    }

    /// The same transitions as stepping, in a loop that skips handing each event out.
    fn finish(&mut self) {
        loop {
            match self.phase {
                Phase::Done => break,
                Phase::Neighbors if self.int4() => {
                    while self.phase == Phase::Neighbors {
                        self.int4_visit();
                        self.frame.counters.events += 1;
                    }
                }
                Phase::Neighbors => {
                    while let Some((n, cost)) = self.around.next() {
                        if self.relax(self.current, n, cost).is_some() {
                            self.frame.counters.events += 1;
                        }
                    }
                    self.phase = Phase::Pop;
                }
                Phase::Pop if self.plain() => self.run_plain(),
                _ => {
                    if self.step().is_some() {
                        self.frame.counters.events += 1;
                    }
                }
            }
        }
    }

    fn frame(&self) -> &Frame {
        &self.frame
    }
    fn frame_mut(&mut self) -> Option<&mut Frame> {
        Some(&mut self.frame)
    }
    fn cell_info(&self, id: u32) -> CellInfo {
        let i = id as usize;
        let p = self.frame.grid.point(id);
        let cos = self.cosine.at(p);
        // g and parent are stale for cells not reached (see `restart`).
        let state = self.frame.get(id);
        let reached = !matches!(state, CellState::Free | CellState::Blocked);
        let parent = self.parent[i];
        CellInfo {
            point: p,
            state,
            g: reached.then_some(self.g[i]),
            h: self.cfg.heuristic.estimate(p, self.frame.goal)
                + if self.cfg.cross != 0.0 {
                    self.cfg.cross * cross_product(p, self.frame.start, self.frame.goal)
                } else {
                    0.0
                },
            cos,
            cos_term: self.cfg.omega * cos,
            f: reached.then(|| self.g[i] + self.heuristic(p, cos)),
            parent: (reached && parent != NO_PARENT).then(|| self.frame.grid.point(parent)),
        }
    }
    fn is_finished(&self) -> bool {
        self.phase == Phase::Done
    }
    fn restart(&mut self, start: Point, goal: Point) -> Result<()> {
        self.frame.restart(start, goal)?;
        self.reset_buffers();
        Ok(())
    }
    fn open_list(&self, limit: usize) -> Option<super::OpenList> {
        Some(BestFirst::open_list(self, limit))
    }
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests8;
