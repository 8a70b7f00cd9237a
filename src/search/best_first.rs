//! Best-first search on F = G + H: Dijkstra, A\*, CP-A\* and the paper's improved A\*.
//!
//! One engine serves them all; a [`BestFirstConfig`] says which heuristic terms are on.
//! OPEN uses lazy deletion (an improved cell is pushed again and the stale entry skipped
//! when popped), and every per-cell quantity is a flat array, so the loop allocates
//! nothing once the buffers have grown to the grid. OPEN is a binary heap in general and
//! a [`BucketQueue`] when every F is an integer (see [`Open`]); both pop in exactly the
//! same order, so the choice never changes an event.

use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::bucket::{floor_bucket, BucketQueue, FloorQueue, LevelQueue};
use super::{CellInfo, CellState, Event, Frame, Outcome, StepSearch, NO_PARENT};
use crate::error::{Error, Result};
use crate::grid::{Grid, Neighborhood, Neighbors, Point};
use crate::heuristic::{cross_product, Cosine, Heuristic};

mod list;

/// What the cosine filter does with a neighbour whose cos θ is below c_min.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum FilterMode {
    /// No filter.
    Off,
    /// The paper: the neighbour is dropped for good, so the search may report "no path"
    /// where one exists (it is incomplete).
    #[default]
    Strict,
    /// The neighbour waits in a second queue that is used only when OPEN runs empty:
    /// the search stays complete.
    Deferred,
}

impl FilterMode {
    /// Every filter mode.
    pub const ALL: &'static [FilterMode] =
        &[FilterMode::Off, FilterMode::Strict, FilterMode::Deferred];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            FilterMode::Off => "off",
            FilterMode::Strict => "strict",
            FilterMode::Deferred => "deferred",
        }
    }
}

impl std::str::FromStr for FilterMode {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        crate::error::parse_name(s, "filter mode", FilterMode::ALL, |f| f.name())
    }
}

impl std::str::FromStr for TieBreak {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        crate::error::parse_name(s, "tie-break", TieBreak::ALL, |t| t.name())
    }
}

/// How OPEN orders cells of equal F. This changes which cells are expanded and, for
/// inconsistent heuristics such as H₁, which path is returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum TieBreak {
    /// The cell that entered OPEN first (a stable sort of the paper's OPEN list).
    #[default]
    Fifo,
    /// The cell that entered OPEN last.
    Lifo,
    /// The larger G first (deeper cells), then first in.
    HighG,
    /// The smaller G first, then first in.
    LowG,
}

impl TieBreak {
    /// Every tie-break.
    pub const ALL: &'static [TieBreak] = &[
        TieBreak::Fifo,
        TieBreak::Lifo,
        TieBreak::HighG,
        TieBreak::LowG,
    ];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            TieBreak::Fifo => "fifo",
            TieBreak::Lifo => "lifo",
            TieBreak::HighG => "high-g",
            TieBreak::LowG => "low-g",
        }
    }
}

/// Which terms make up F in a [`BestFirst`] search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BestFirstConfig {
    /// 4- or 8-connected moves.
    pub neighborhood: Neighborhood,
    /// The base estimate H.
    pub heuristic: Heuristic,
    /// Weight w of the CP-A\* term `w·|cross|` added to H; 0 turns it off (CP-A\*'s is
    /// [`crate::heuristic::CROSS_WEIGHT`]).
    pub cross: f64,
    /// ω of H₁ = H − ω·cos θ; 0 turns the cosine term off.
    pub omega: f64,
    /// c_min: neighbours with cos θ below it are filtered (unless `filter` is off).
    pub min_cos: f64,
    /// What the filter does.
    pub filter: FilterMode,
    /// Order among equal F.
    pub tie: TieBreak,
}

impl BestFirstConfig {
    /// Plain A\* with the given neighbourhood and its default heuristic.
    pub fn astar(neighborhood: Neighborhood) -> Self {
        BestFirstConfig {
            neighborhood,
            heuristic: Heuristic::default_for(neighborhood),
            cross: 0.0,
            omega: 0.0,
            min_cos: 0.5,
            filter: FilterMode::Off,
            tie: TieBreak::Fifo,
        }
    }

    /// Checks ω and c_min.
    pub fn validate(&self) -> Result<()> {
        check_cosine_parameters(self.omega, self.min_cos)
    }
}

/// Checks ω (finite, ≥ 0) and c_min (finite, in [−1, 1]).
pub fn check_cosine_parameters(omega: f64, min_cos: f64) -> Result<()> {
    if !omega.is_finite() || omega < 0.0 {
        return Err(Error::Parameter(format!(
            "ω (omega) must be a finite number ≥ 0, got {omega}"
        )));
    }
    if !min_cos.is_finite() || !(-1.0..=1.0).contains(&min_cos) {
        return Err(Error::Parameter(format!(
            "c_min (min-cos) must be a finite number in [-1, 1], got {min_cos}"
        )));
    }
    Ok(())
}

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
fn from_order_bits(b: u64) -> f64 {
    f64::from_bits(if b >> 63 == 1 { b & !(1 << 63) } else { !b })
}

/// OPEN, chosen once per configuration. Both pop the smallest (F, tie, insertion
/// number); stale entries are skipped by the caller.
#[derive(Debug, Clone)]
enum Open {
    /// Any F: one binary heap of [`Entry`] (the reference the other two are tested
    /// against).
    #[cfg_attr(not(test), allow(dead_code))]
    Heap(BinaryHeap<Entry>),
    /// Any F: a small heap of [`Entry`] per ⌊F⌋ (see [`FloorQueue`]), the same pop
    /// order as one heap.
    Floors(FloorQueue<Entry>),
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
        } else {
            Open::Floors(FloorQueue::default())
        }
    }

    fn clear(&mut self, grid: &Grid) {
        match self {
            Open::Heap(heap) => heap.clear(),
            Open::Floors(queue) => queue.clear(),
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
    open: Open,
    deferred: BinaryHeap<Entry>,
    seq: u32,
    phase: Phase,
    current: u32,
    around: Neighbors,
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
            open: Open::for_config(&cfg),
            deferred: BinaryHeap::new(),
            seq: 0,
            phase: Phase::Start,
            current: 0,
            around: Neighbors::default(),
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
        self.g.resize(n, f64::INFINITY);
        self.h.resize(n, f64::NAN);
        self.parent.resize(n, NO_PARENT);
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
        *phase = match open {
            Open::Levels(queue) => {
                // Moved out for the loop, so that its fields stay in registers (the
                // compiler cannot tell the cell arrays' stores from the queue's fields).
                let mut plain = PlainLevels {
                    queue: std::mem::take(queue),
                };
                let phase = run!(&mut plain, Manhattan, false);
                *queue = plain.queue;
                phase
            }
            Open::Buckets { queue, top } => run!(
                &mut PlainBuckets {
                    queue,
                    top: *top,
                    tie,
                },
                Manhattan,
                false
            ),
            Open::Floors(queue) if cfg.neighborhood == Neighborhood::Eight => {
                run!(&mut PlainFloors { queue, tie }, Octile, true)
            }
            Open::Floors(queue) => run!(&mut PlainFloors { queue, tie }, Euclidean, false),
            Open::Heap(_) => unreachable!("the plain loop never runs on the reference heap"),
        };
    }

    fn step(&mut self) -> Option<Event> {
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
    /// The same transitions as stepping, in a loop that skips handing each event out.
    fn run_to_end(&mut self) -> Outcome {
        loop {
            match self.phase {
                Phase::Done => break,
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
        self.outcome()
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

/// OPEN as the plain loop drives it: the same keys as [`BestFirst::push_open`] and the
/// same staleness test as [`BestFirst::pop_open`], with the queue's type known.
///
/// Without cosine term or filter the staleness test needs only the cell's state: an
/// entry is queued again only for a smaller G, whose F is then no larger (addition is
/// monotone), so an older entry of a cell still in OPEN can come out first only with an
/// F equal to today's — which is the case the full test accepts too. Debug builds check
/// the F (the tests run every configuration).
trait PlainQueue {
    /// Queues `cell` whose g and h are `g` and `h`; `seq` is its insertion number.
    fn push(&mut self, cell: u32, g: f64, h: f64, seq: u32);
    /// The best live cell of OPEN.
    fn pop_live(&mut self, state: &[u8], g: &[f64], h: &[f64]) -> Option<u32>;
}

const OPEN: u8 = CellState::Open as u8;

struct PlainLevels {
    queue: LevelQueue,
}

impl PlainQueue for PlainLevels {
    #[inline(always)]
    fn push(&mut self, cell: u32, g: f64, h: f64, _seq: u32) {
        self.queue.push((g + h) as u32, cell);
    }
    #[inline(always)]
    fn pop_live(&mut self, state: &[u8], g: &[f64], h: &[f64]) -> Option<u32> {
        while let Some((f, cell)) = self.queue.pop() {
            let c = cell as usize;
            if state[c] == OPEN {
                debug_assert_eq!(f as f64, g[c] + h[c]);
                return Some(cell);
            }
        }
        None
    }
}

struct PlainBuckets<'a> {
    queue: &'a mut BucketQueue,
    top: u32,
    tie: TieBreak,
}

impl PlainQueue for PlainBuckets<'_> {
    #[inline(always)]
    fn push(&mut self, cell: u32, g: f64, h: f64, _seq: u32) {
        let sub = match self.tie {
            TieBreak::HighG => h as u32,
            TieBreak::LowG => self.top - h as u32,
            TieBreak::Fifo | TieBreak::Lifo => 0,
        };
        self.queue.push((g + h) as u32, sub, cell);
    }
    #[inline(always)]
    fn pop_live(&mut self, state: &[u8], g: &[f64], h: &[f64]) -> Option<u32> {
        while let Some((f, cell)) = self.queue.pop() {
            let c = cell as usize;
            if state[c] == OPEN {
                debug_assert_eq!(f as f64, g[c] + h[c]);
                return Some(cell);
            }
        }
        None
    }
}

struct PlainFloors<'a> {
    queue: &'a mut FloorQueue<Entry>,
    tie: TieBreak,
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
fn plain_loop<Q: PlainQueue, E: Fn(Point) -> f64, const EIGHT: bool>(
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
    c.opened += opened;
    c.expanded += expanded;
    c.updated += updated;
    c.open_size = open;
    c.max_open = max_open;
    c.events += expanded + opened + updated + exhausted as u64;
    *counters = c;
    *seq = s;
    phase
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bucket and level queues pop exactly like the heap: for every tie-break, filter
    /// mode and integer-F heuristic, the two OPENs give the same event sequence.
    #[test]
    fn bucket_open_gives_the_heap_events() {
        let (s, g) = (Point::new(0, 0), Point::new(29, 21));
        for seed in 0..6 {
            let grid = Grid::random(30, 22, 0.1 * seed as f64, seed, &[s, g]).unwrap();
            for &tie in TieBreak::ALL {
                for &filter in FilterMode::ALL {
                    for heuristic in [Heuristic::Manhattan, Heuristic::Zero] {
                        let cfg = BestFirstConfig {
                            heuristic,
                            filter,
                            tie,
                            min_cos: 0.3,
                            ..BestFirstConfig::astar(Neighborhood::Four)
                        };
                        let buckets = BestFirst::new(&grid, s, g, cfg).unwrap();
                        assert!(
                            matches!(buckets.open, Open::Buckets { .. } | Open::Levels(_)),
                            "{cfg:?}"
                        );
                        let mut heap = buckets.clone();
                        heap.open = Open::Heap(BinaryHeap::new());
                        let (a, b): (Vec<Event>, Vec<Event>) = (buckets.collect(), heap.collect());
                        assert!(a.len() > 2, "{cfg:?}");
                        assert_eq!(a, b, "seed {seed}, {cfg:?}");
                    }
                }
            }
        }
    }

    /// The ⌊F⌋ queue pops exactly like one heap: for every tie-break, filter mode,
    /// heuristic and term (cross product, cosine with several ω) on 8- and 4-connected
    /// grids, the two OPENs give the same event sequence.
    #[test]
    fn floor_open_gives_the_heap_events() {
        let (s, g) = (Point::new(1, 2), Point::new(28, 19));
        let mut checked = 0;
        for seed in 0..4 {
            let grid = Grid::random(30, 22, 0.12 * seed as f64, seed, &[s, g]).unwrap();
            for neighborhood in [Neighborhood::Eight, Neighborhood::Four] {
                for &tie in TieBreak::ALL {
                    for &filter in FilterMode::ALL {
                        for heuristic in [
                            Heuristic::Octile,
                            Heuristic::Euclidean,
                            Heuristic::Manhattan,
                            Heuristic::Zero,
                        ] {
                            for (cross, omega) in [
                                (0.0, 0.0),
                                (0.001, 0.0),
                                (0.05, 0.0),
                                (0.0, 1.0),
                                (0.0, 5.0),
                            ] {
                                let cfg = BestFirstConfig {
                                    neighborhood,
                                    heuristic,
                                    cross,
                                    omega,
                                    filter,
                                    tie,
                                    min_cos: 0.3,
                                };
                                let floors = BestFirst::new(&grid, s, g, cfg).unwrap();
                                if !matches!(floors.open, Open::Floors(_)) {
                                    continue;
                                }
                                let mut heap = floors.clone();
                                heap.open = Open::Heap(BinaryHeap::new());
                                let (a, b): (Vec<Event>, Vec<Event>) =
                                    (floors.collect(), heap.collect());
                                assert!(a.len() > 2, "{cfg:?}");
                                assert_eq!(a, b, "seed {seed}, {cfg:?}");
                                checked += 1;
                            }
                        }
                    }
                }
            }
        }
        assert!(checked > 400, "{checked}");
    }

    /// The fast loop of `run_to_end` ([`BestFirst::run_plain`]) ends exactly where
    /// stepping ends: same outcome, counters, cell states and cell information, for
    /// every configuration it serves, from the start or from the middle of a search,
    /// with the goal reachable or not.
    #[test]
    fn run_plain_ends_where_stepping_ends() {
        let (s, g) = (Point::new(0, 1), Point::new(27, 20));
        let mut served = 0;
        for seed in 0..5 {
            let mut grid = Grid::random(28, 21, 0.1 * seed as f64, seed, &[s, g]).unwrap();
            if seed == 4 {
                // Wall the goal in: the search is exhausted.
                for p in [Point::new(26, 20), Point::new(27, 19), Point::new(26, 19)] {
                    grid.set_blocked(p, true).unwrap();
                }
            }
            for neighborhood in [Neighborhood::Four, Neighborhood::Eight] {
                for &tie in TieBreak::ALL {
                    for &heuristic in Heuristic::ALL {
                        for cross in [0.0, 0.001] {
                            let cfg = BestFirstConfig {
                                heuristic,
                                cross,
                                tie,
                                ..BestFirstConfig::astar(neighborhood)
                            };
                            for steps_first in [0, 1, 2, 57] {
                                let mut fast = BestFirst::new(&grid, s, g, cfg).unwrap();
                                assert!(fast.plain(), "{cfg:?}");
                                for _ in 0..steps_first {
                                    fast.next();
                                }
                                let mut stepped = fast.clone();
                                while stepped.next().is_some() {}
                                let outcome = fast.run_to_end();
                                assert_eq!(outcome, stepped.outcome(), "seed {seed}, {cfg:?}");
                                assert_eq!(fast.states(), stepped.states(), "{cfg:?}");
                                for c in 0..grid.len() as u32 {
                                    assert_eq!(fast.cell_info(c), stepped.cell_info(c), "{cfg:?}");
                                }
                                if seed == 4 {
                                    assert!(!outcome.found, "{cfg:?}");
                                }
                                served += 1;
                            }
                        }
                    }
                }
            }
        }
        assert_eq!(served, 5 * 2 * 4 * 4 * 2 * 4);
        // The cosine term or the filter turn the fast loop off.
        let improved = BestFirstConfig {
            omega: 1.0,
            ..BestFirstConfig::astar(Neighborhood::Four)
        };
        let filtered = BestFirstConfig {
            filter: FilterMode::Strict,
            ..BestFirstConfig::astar(Neighborhood::Four)
        };
        let grid = Grid::new(5, 5).unwrap();
        for cfg in [improved, filtered] {
            assert!(!BestFirst::new(&grid, s, Point::new(4, 4), cfg)
                .unwrap()
                .plain());
        }
    }

    /// A restarted search, whose g, h and parent still hold the last search's values,
    /// reports the same events and cell information as a fresh one.
    #[test]
    fn restart_matches_a_fresh_search() {
        // The second start was reached (with a parent) by the first search.
        let (s, s2, g) = (Point::new(2, 1), Point::new(6, 4), Point::new(20, 17));
        let first = Grid::random(24, 19, 0.15, 8, &[s, s2, g]).unwrap();
        let second = Grid::random(24, 19, 0.3, 9, &[s, s2, g]).unwrap();
        for cfg in [
            BestFirstConfig::astar(Neighborhood::Four),
            BestFirstConfig {
                omega: 1.0,
                filter: FilterMode::Deferred,
                tie: TieBreak::HighG,
                ..BestFirstConfig::astar(Neighborhood::Eight)
            },
        ] {
            let mut reused = BestFirst::new(&first, s, g, cfg).unwrap();
            reused.run_to_end();
            assert!(reused.cell_info(second.id(s2)).parent.is_some());
            reused.restart_on(&second, s2, g).unwrap();
            let mut fresh = BestFirst::new(&second, s2, g, cfg).unwrap();
            let all = |b: &BestFirst| {
                (0..second.len() as u32)
                    .map(|c| b.cell_info(c))
                    .collect::<Vec<_>>()
            };
            assert_eq!(all(&reused), all(&fresh));
            let mut steps = 0;
            loop {
                let (a, b) = (reused.next(), fresh.next());
                assert_eq!(a, b, "{cfg:?}");
                if steps % 7 == 0 || a.is_none() {
                    assert_eq!(all(&reused), all(&fresh), "{cfg:?}, step {steps}");
                }
                if a.is_none() {
                    break;
                }
                steps += 1;
            }
            assert!(steps > 10);
            assert_eq!(reused.outcome(), fresh.outcome());
        }
    }

    /// A restart on another grid empties the bucket (or level) queue and resizes its key
    /// range.
    #[test]
    fn bucket_open_survives_restarts() {
        for tie in [TieBreak::LowG, TieBreak::Fifo, TieBreak::Lifo] {
            let cfg = BestFirstConfig {
                tie,
                ..BestFirstConfig::astar(Neighborhood::Four)
            };
            let small =
                Grid::random(12, 9, 0.2, 3, &[Point::new(0, 0), Point::new(11, 8)]).unwrap();
            let big =
                Grid::random(40, 33, 0.25, 4, &[Point::new(0, 0), Point::new(39, 32)]).unwrap();
            let mut search =
                BestFirst::new(&small, Point::new(0, 0), Point::new(11, 8), cfg).unwrap();
            search.next();
            search.next();
            for (grid, goal) in [(&big, Point::new(39, 32)), (&small, Point::new(11, 8))] {
                search.restart_on(grid, Point::new(0, 0), goal).unwrap();
                let mut heap = search.clone();
                heap.open = Open::Heap(BinaryHeap::new());
                let a: Vec<Event> = search.by_ref().collect();
                let b: Vec<Event> = heap.collect();
                assert_eq!(a, b, "{tie:?}");
            }
        }
    }
}
