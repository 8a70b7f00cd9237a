//! The step-wise search engine shared by every planner.
//!
//! A search is an [`Iterator`] of [`Event`]s. Between two events its whole state can be
//! read through [`StepSearch`]: the per-cell [`CellState`] array (one byte a cell, which
//! the page draws directly), g, h, f, cos θ and parent of any cell, and the counters.
//! Driving the iterator to its end gives exactly what a one-shot solve gives.

pub mod best_first;
pub mod bfs;
pub mod bucket;
mod frame;
mod group_queue;
pub mod open_list;

use serde::Serialize;

use crate::error::Result;
use crate::grid::{Grid, Point};

pub use best_first::{BestFirst, BestFirstConfig, FilterMode, TieBreak};
pub use bfs::Bfs;
pub use frame::{read_round, Frame};
pub use open_list::{OpenEntry, OpenList, OpenOrder};

/// Marks "no parent" in parent arrays.
pub const NO_PARENT: u32 = u32::MAX;

/// What a cell is at some moment of a search. Stored as one byte a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
#[repr(u8)]
pub enum CellState {
    /// Free and not yet reached.
    Free = 0,
    /// An obstacle.
    Blocked = 1,
    /// Reached and waiting in OPEN.
    Open = 2,
    /// Expanded: in CLOSED.
    Closed = 3,
    /// Rejected by the cosine filter (strict: gone; deferred: waiting in the second queue).
    Filtered = 4,
    /// On the final path.
    Path = 5,
}

impl CellState {
    /// The state stored as byte `b`, if it is one.
    pub fn from_byte(b: u8) -> Option<CellState> {
        Some(match b {
            0 => CellState::Free,
            1 => CellState::Blocked,
            2 => CellState::Open,
            3 => CellState::Closed,
            4 => CellState::Filtered,
            5 => CellState::Path,
            _ => return None,
        })
    }
}

/// One step of a search. Cells are ids (`y * width + x`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[cfg_attr(feature = "wasm", tsify(missing_as_null))]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Event {
    /// `cell` left OPEN and entered CLOSED (Algorithm 1, lines 4–6).
    Expand {
        /// The expanded cell.
        cell: u32,
        /// Its cost from the start.
        g: f64,
        /// Its heuristic value (H, or H₁ for improved A\*).
        h: f64,
        /// g + h.
        f: f64,
    },
    /// `cell` entered OPEN for the first time (line 20). The start has no parent.
    Open {
        /// The new cell.
        cell: u32,
        /// The cell it was reached from, if any.
        parent: Option<u32>,
        /// Cost from the start.
        g: f64,
        /// Heuristic value.
        h: f64,
        /// g + h.
        f: f64,
    },
    /// A cell already reached got a cheaper g through a new parent (lines 15–17).
    Update {
        /// The improved cell.
        cell: u32,
        /// Its new parent.
        parent: u32,
        /// Its new cost from the start.
        g: f64,
        /// Heuristic value.
        h: f64,
        /// g + h.
        f: f64,
    },
    /// The cosine filter rejected `cell`: cos θ fell below c_min.
    Filter {
        /// The rejected cell.
        cell: u32,
        /// Its cos θ.
        cos: f64,
    },
    /// OPEN ran empty and the deferred queue handed back its best cell.
    Release {
        /// The cell moved from the deferred queue to OPEN.
        cell: u32,
        /// Its cost from the start.
        g: f64,
        /// g + h.
        f: f64,
    },
    /// The goal was expanded; the path is in [`StepSearch::path`].
    Found {
        /// Path cost (steps on 4-connected grids).
        length: f64,
        /// Number of cells on the path, start and goal included.
        cells: u32,
    },
    /// OPEN ran empty without reaching the goal: the search reports "no path".
    Exhausted,
    /// ACO: ant `ant` (0-based within its iteration) stepped to `cell`, forwards, or
    /// back out of a dead end; its first event places it on the start.
    AntMove {
        /// The ant, 0-based within the iteration.
        ant: u32,
        /// The cell it stands on now.
        cell: u32,
    },
    /// ACO: ant `ant` reached the goal (`length` is its path cost) or got stuck (`None`).
    AntDone {
        /// The ant, 0-based within the iteration.
        ant: u32,
        /// Its path cost, if it reached the goal.
        length: Option<f64>,
    },
    /// ACO: every ant of iteration `index` (0-based) is done and the pheromone updated.
    Iteration {
        /// The iteration, 0-based.
        index: u32,
        /// The best path cost found so far, over all iterations.
        best: Option<f64>,
    },
}

impl Event {
    /// The kind of event as written in JSON (`"expand"`, `"open"`, …).
    pub fn kind(&self) -> &'static str {
        match self {
            Event::Expand { .. } => "expand",
            Event::Open { .. } => "open",
            Event::Update { .. } => "update",
            Event::Filter { .. } => "filter",
            Event::Release { .. } => "release",
            Event::Found { .. } => "found",
            Event::Exhausted => "exhausted",
            Event::AntMove { .. } => "ant-move",
            Event::AntDone { .. } => "ant-done",
            Event::Iteration { .. } => "iteration",
        }
    }

    /// The cell the event is about, if it is about one.
    pub fn cell(&self) -> Option<u32> {
        match *self {
            Event::Expand { cell, .. }
            | Event::Open { cell, .. }
            | Event::Update { cell, .. }
            | Event::Filter { cell, .. }
            | Event::Release { cell, .. }
            | Event::AntMove { cell, .. } => Some(cell),
            Event::Found { .. }
            | Event::Exhausted
            | Event::AntDone { .. }
            | Event::Iteration { .. } => None,
        }
    }
}

/// Running totals of a search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Counters {
    /// Events produced so far.
    pub events: u64,
    /// Cells moved to CLOSED (the goal included when found).
    pub expanded: u64,
    /// Cells put into OPEN for the first time.
    pub opened: u64,
    /// Cheaper g found for a cell already reached.
    pub updated: u64,
    /// Cells rejected by the cosine filter.
    pub filtered: u64,
    /// Deferred cells handed back to OPEN.
    pub released: u64,
    /// Cells in OPEN now.
    pub open_size: u64,
    /// The largest OPEN seen.
    pub max_open: u64,
}

/// Everything known about one cell at the current step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CellInfo {
    /// The cell's position.
    pub point: Point,
    /// Its state now.
    pub state: CellState,
    /// Cost from the start, once reached.
    pub g: Option<f64>,
    /// The base heuristic H (without the cosine term).
    pub h: f64,
    /// cos θ of the paper's Eq. (6) (1 at the goal).
    pub cos: f64,
    /// ω·cos θ as subtracted from H by improved A\* (0 for other planners).
    pub cos_term: f64,
    /// The priority g + h used by this planner, once reached.
    pub f: Option<f64>,
    /// The cell it was reached from.
    pub parent: Option<Point>,
}

/// The result of a finished search.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    /// Whether a path was found.
    pub found: bool,
    /// Its cost, when found.
    pub length: Option<f64>,
    /// The cells from start to goal, both included; empty when not found.
    pub path: Vec<Point>,
    /// Final counters.
    pub counters: Counters,
}

/// `Iterator` for a planner whose `step()` makes its next event, counted in its `frame`:
/// every planner's `next()`, written once.
macro_rules! iterate_by_step {
    ($planner:ty) => {
        impl Iterator for $planner {
            type Item = $crate::search::Event;
            #[inline]
            fn next(&mut self) -> Option<$crate::search::Event> {
                let event = self.step();
                self.frame.counted(event)
            }
        }
    };
}
pub(crate) use iterate_by_step;

/// A search that can be stepped event by event and inspected between steps.
pub trait StepSearch: Iterator<Item = Event> {
    /// The problem and the per-cell states every search holds.
    fn frame(&self) -> &Frame;
    /// The grid searched.
    fn grid(&self) -> &Grid {
        &self.frame().grid
    }
    /// The start cell.
    fn start(&self) -> Point {
        self.frame().start
    }
    /// The goal cell.
    fn goal(&self) -> Point {
        self.frame().goal
    }
    /// One [`CellState`] byte per cell, row by row.
    fn states(&self) -> &[u8] {
        self.frame().states()
    }
    /// Everything known about cell `id` now.
    fn cell_info(&self, id: u32) -> CellInfo;
    /// The counters now.
    fn counters(&self) -> Counters {
        self.frame().counters
    }
    /// Whether the search has ended (found or exhausted).
    fn is_finished(&self) -> bool;
    /// Starts over from `start` to `goal` on the same grid with the same options,
    /// reusing every buffer: the events that follow are exactly those of a new search.
    /// On an error (an endpoint outside the grid or blocked) the search is unchanged.
    fn restart(&mut self, start: Point, goal: Point) -> Result<()>;
    /// The path found so far: empty until the search found one (the frame's, which
    /// [`Frame::found`] sets).
    fn path(&self) -> &[u32] {
        self.frame().path()
    }
    /// The path cost, once found.
    fn length(&self) -> Option<f64> {
        self.frame().length()
    }

    /// The cells in OPEN in the order this search will take them (at most `limit`), for
    /// the planners that have an OPEN (best-first searches, BFS); `None` for the others.
    /// See [`open_list`].
    fn open_list(&self, _limit: usize) -> Option<OpenList> {
        None
    }

    /// The frame, for an edit of the grid in place ([`Frame::set_blocked_unread`]):
    /// given by the planners whose other state does not depend on the walls (the
    /// best-first searches and BFS); `None` for the others, which must be planned again.
    fn frame_mut(&mut self) -> Option<&mut Frame> {
        None
    }

    /// Runs to the end and returns the result.
    fn run_to_end(&mut self) -> Outcome {
        self.finish();
        self.outcome()
    }

    /// Runs to the end, as [`run_to_end`](Self::run_to_end), without building the
    /// result (its path as points): read [`length`](Self::length) and
    /// [`counters`](Self::counters) after it.
    fn finish(&mut self) {
        while self.next().is_some() {}
    }

    /// The result as it stands (final once [`is_finished`](Self::is_finished)).
    fn outcome(&self) -> Outcome {
        let grid = self.grid();
        Outcome {
            found: self.length().is_some(),
            length: self.length(),
            path: self.path().iter().map(|&c| grid.point(c)).collect(),
            counters: self.counters(),
        }
    }
}

/// Random numbers below `m` for the tests: xorshift64 from `seed` (not 0), the same
/// sequence for the same seed.
#[cfg(test)]
pub(crate) fn xorshift(seed: u64) -> impl FnMut(u64) -> u64 {
    let mut x = seed;
    move |m| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x % m
    }
}
