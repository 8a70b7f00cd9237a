//! The step-wise search engine shared by every planner.
//!
//! A search is an [`Iterator`] of [`Event`]s. Between two events its whole state can be
//! read through [`StepSearch`]: the per-cell [`CellState`] array (one byte a cell, which
//! the page draws directly), g, h, f, cos θ and parent of any cell, and the counters.
//! Driving the iterator to its end gives exactly what a one-shot solve gives.

pub mod best_first;
pub mod bfs;
pub mod bucket;
pub mod open_list;

use std::sync::Arc;

use serde::Serialize;

use crate::error::Result;
use crate::grid::{Grid, Point};

pub use best_first::{BestFirst, BestFirstConfig, FilterMode, TieBreak};
pub use bfs::Bfs;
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
        while self.next().is_some() {}
        self.outcome()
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

/// What every step-wise search holds: the problem, one [`CellState`] byte per cell (what
/// the page draws), the counters and, once found, the path and its cost.
///
/// The grid is shared ([`Arc`]), never copied from one search to the next on the same
/// map, and a restart costs what the last search touched, not the grid: every cell whose
/// state left [`CellState::Free`] is remembered, and only those are set back.
#[derive(Debug, Clone)]
pub struct Frame {
    /// The grid searched.
    pub grid: Arc<Grid>,
    /// The start cell.
    pub start: Point,
    /// The goal cell.
    pub goal: Point,
    /// One [`CellState`] byte per cell, row by row.
    state: Vec<u8>,
    /// Every cell set away from [`CellState::Free`] since the last reset (a cell may
    /// appear more than once).
    touched: Vec<u32>,
    /// Running totals.
    pub counters: Counters,
    /// The path found, start first (empty until [`found`](Self::found)).
    path: Vec<u32>,
    /// Its cost.
    length: Option<f64>,
}

impl Frame {
    /// A frame for a search from `start` to `goal`, both free cells of `grid` (copied
    /// once into a shared grid).
    pub fn new(grid: &Grid, start: Point, goal: Point) -> Result<Frame> {
        Frame::shared(Arc::new(grid.clone()), start, goal)
    }

    /// A frame on a shared grid: nothing is copied.
    pub fn shared(grid: Arc<Grid>, start: Point, goal: Point) -> Result<Frame> {
        grid.check_endpoint(start, "start")?;
        grid.check_endpoint(goal, "goal")?;
        // Blocked is 1 and Free 0, so the flags are the initial states.
        let state = grid.cells().iter().map(|&b| b as u8).collect();
        Ok(Frame {
            grid,
            start,
            goal,
            state,
            touched: Vec::new(),
            counters: Counters::default(),
            path: Vec::new(),
            length: None,
        })
    }

    /// Starts over on the same grid with new endpoints: checks them (nothing changes on
    /// an error), sets back only the cells the last search touched and zeroes the
    /// counters.
    pub fn restart(&mut self, start: Point, goal: Point) -> Result<()> {
        self.grid.check_endpoint(start, "start")?;
        self.grid.check_endpoint(goal, "goal")?;
        self.start = start;
        self.goal = goal;
        let blocked = self.grid.cells();
        for c in self.touched.drain(..) {
            self.state[c as usize] = blocked[c as usize] as u8;
        }
        self.counters = Counters::default();
        self.path.clear();
        self.length = None;
        Ok(())
    }

    /// Starts over on `grid` (shared, not copied) with new endpoints; on the grid already
    /// held this is [`restart`](Self::restart), otherwise every cell is set afresh.
    pub fn restart_on(&mut self, grid: &Arc<Grid>, start: Point, goal: Point) -> Result<()> {
        if Arc::ptr_eq(&self.grid, grid) {
            return self.restart(start, goal);
        }
        grid.check_endpoint(start, "start")?;
        grid.check_endpoint(goal, "goal")?;
        self.grid = Arc::clone(grid);
        self.start = start;
        self.goal = goal;
        self.state.clear();
        self.state.extend(grid.cells().iter().map(|&b| b as u8));
        self.touched.clear();
        self.counters = Counters::default();
        self.path.clear();
        self.length = None;
        Ok(())
    }

    /// Starts over on `grid` with new endpoints: a grid equal to the one held is kept
    /// (no copy, [`restart`](Self::restart)), another one is copied once.
    pub fn reset(&mut self, grid: &Grid, start: Point, goal: Point) -> Result<()> {
        if *self.grid == *grid {
            return self.restart(start, goal);
        }
        grid.check_endpoint(start, "start")?;
        grid.check_endpoint(goal, "goal")?;
        self.restart_on(&Arc::new(grid.clone()), start, goal)
    }

    /// One [`CellState`] byte per cell, row by row.
    #[inline]
    pub fn states(&self) -> &[u8] {
        &self.state
    }

    /// The state byte of `cell`.
    #[inline]
    pub fn byte(&self, cell: u32) -> u8 {
        self.state[cell as usize]
    }

    /// The state of `cell`.
    #[inline]
    pub fn get(&self, cell: u32) -> CellState {
        CellState::from_byte(self.state[cell as usize]).unwrap_or(CellState::Free)
    }

    /// Sets the state of `cell`.
    #[inline]
    pub fn set(&mut self, cell: u32, state: CellState) {
        let s = &mut self.state[cell as usize];
        if *s == CellState::Free as u8 {
            self.touched.push(cell);
        }
        *s = state as u8;
    }

    /// Whether the search so far has read cell `id` of the grid: a search looks at the
    /// walls only round the cells it expands (their neighbours, and for a diagonal move
    /// the two cells beside it), so a cell is read once a cell within one step of it in
    /// the 8 directions (itself included) was expanded (state closed or path).
    pub fn has_read(&self, id: u32) -> bool {
        read_round(&self.state, self.grid.width(), self.grid.height(), id)
    }

    /// Puts a wall on (or takes it off) cell `p` in place, when the search so far has
    /// not read it ([`has_read`](Self::has_read)): the state is then exactly that of a
    /// new search on the edited grid after as many events, and the events that follow
    /// are that search's. Returns false, changing nothing, when the cell was read (plan
    /// again), and an error for a cell outside the grid or an endpoint.
    pub fn set_blocked_unread(&mut self, p: Point, blocked: bool) -> Result<bool> {
        let id = self.grid.checked_id(p)?;
        if p == self.start || p == self.goal {
            return Err(crate::error::Error::Parameter(format!(
                "({}, {}) is the start or the goal: it cannot be a wall",
                p.x, p.y
            )));
        }
        if self.grid.is_blocked(id) == blocked {
            return Ok(true);
        }
        if self.has_read(id) {
            return Ok(false);
        }
        // Unread, so its state is still the grid's flag (free 0, blocked 1).
        Arc::make_mut(&mut self.grid).set_blocked(p, blocked)?;
        self.state[id as usize] = blocked as u8;
        Ok(true)
    }

    /// Puts a wall on (or takes it off) cell `p` whether or not the search read it,
    /// leaving the states of the cells it touched as they are: call
    /// [`StepSearch::restart`] next, which sets those back from the edited grid. Errors
    /// as [`set_blocked_unread`](Self::set_blocked_unread).
    pub fn set_blocked_for_restart(&mut self, p: Point, blocked: bool) -> Result<()> {
        if !self.set_blocked_unread(p, blocked)? {
            let id = self.grid.id(p);
            Arc::make_mut(&mut self.grid).set_blocked(p, blocked)?;
            // A cell the search never set keeps the grid's flag; the others are reset by
            // the restart.
            if self.state[id as usize] <= CellState::Blocked as u8 {
                self.state[id as usize] = blocked as u8;
            }
        }
        Ok(())
    }

    /// The path found (start first; empty until [`found`](Self::found)).
    #[inline]
    pub fn path(&self) -> &[u32] {
        &self.path
    }

    /// The cost of the path found.
    #[inline]
    pub fn length(&self) -> Option<f64> {
        self.length
    }

    /// The goal was reached by a search with parent pointers: traces the path back
    /// through `parent` from the goal and hands it to [`found_path`](Self::found_path)
    /// with the goal's cost from `g`.
    pub fn found(&mut self, parent: &[u32], g: &[f64]) -> Event {
        let goal = self.grid.id(self.goal);
        let mut path = std::mem::take(&mut self.path);
        trace_path(parent, goal, &mut path);
        self.found_path(path, g[goal as usize])
    }

    /// A path from start to goal of cost `length` was found: keeps it (what
    /// [`StepSearch::path`] and [`StepSearch::length`] give), marks its cells
    /// [`CellState::Path`] and returns the [`Event::Found`]. Every planner ends a
    /// successful search here.
    pub fn found_path(&mut self, path: Vec<u32>, length: f64) -> Event {
        for &c in &path {
            self.set(c, CellState::Path);
        }
        self.path = path;
        self.length = Some(length);
        Event::Found {
            length,
            cells: self.path.len() as u32,
        }
    }

    /// Counts `event` (if any) and hands it on: every `Iterator::next` ends here.
    #[inline]
    pub fn counted(&mut self, event: Option<Event>) -> Option<Event> {
        if event.is_some() {
            self.counters.events += 1;
        }
        event
    }
}

/// Whether a cell within one step of `id` (8 directions, itself included) is expanded in
/// `states` (closed or on the path): see [`Frame::has_read`].
pub fn read_round(states: &[u8], width: u32, height: u32, id: u32) -> bool {
    let (x, y) = (id % width, id / width);
    for ny in y.saturating_sub(1)..=(y + 1).min(height - 1) {
        for nx in x.saturating_sub(1)..=(x + 1).min(width - 1) {
            let s = states[(ny * width + nx) as usize];
            if s == CellState::Closed as u8 || s == CellState::Path as u8 {
                return true;
            }
        }
    }
    false
}

/// Walks parent pointers from `goal` back to the start and returns start → goal.
fn trace_path(parent: &[u32], goal: u32, out: &mut Vec<u32>) {
    out.clear();
    let mut c = goal;
    while c != NO_PARENT {
        out.push(c);
        c = parent[c as usize];
    }
    out.reverse();
}
