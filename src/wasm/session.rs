//! A step-wise search as the JavaScript side drives it: step by `n` events, remember
//! what changed, step back by replaying, run to the end.
//!
//! This layer is plain Rust (no JavaScript types), so `cargo test` covers it natively;
//! the bindings in [`crate::wasm`] only convert its values.

use std::sync::Arc;

use crate::error::Result;
use crate::grid::{Grid, Point};
use crate::planner::{plan_shared, Planned, PlannerOptions};
use crate::search::{CellInfo, Event, Outcome, StepSearch};

/// What the last [`Session::step`] changed. Its buffers are reused from call to call,
/// so stepping allocates nothing once they have grown.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, tsify_next::Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct StepRecord {
    /// Events done by the last call.
    pub events: u32,
    /// The cell expanded most recently in the whole search (not only this call), so the
    /// page can mark the node whose neighbours are being looked at.
    pub current: Option<u32>,
    /// Cells that entered OPEN (an `open` event).
    pub opened: Vec<u32>,
    /// Cells that entered CLOSED (an `expand` event).
    pub closed: Vec<u32>,
    /// Cells rejected by the cosine filter.
    pub filtered: Vec<u32>,
    /// Cells that got a cheaper g.
    pub updated: Vec<u32>,
    /// Cells the deferred queue handed back to OPEN.
    pub released: Vec<u32>,
    /// The last event of the search so far.
    pub last: Option<Event>,
    /// Whether the search has ended.
    pub finished: bool,
    /// `None` while running, then whether a path was found.
    pub found: Option<bool>,
}

impl StepRecord {
    fn clear_changes(&mut self) {
        self.events = 0;
        self.opened.clear();
        self.closed.clear();
        self.filtered.clear();
        self.updated.clear();
        self.released.clear();
    }

    fn note(&mut self, event: &Event) {
        self.events += 1;
        match *event {
            Event::Open { cell, .. } => self.opened.push(cell),
            Event::Expand { cell, .. } => self.closed.push(cell),
            Event::Update { cell, .. } => self.updated.push(cell),
            Event::Filter { cell, .. } => self.filtered.push(cell),
            Event::Release { cell, .. } => self.released.push(cell),
            Event::AntMove { .. }
            | Event::Found { .. }
            | Event::Exhausted
            | Event::AntDone { .. }
            | Event::Iteration { .. } => {}
        }
        self.current = current_after(event, self.current);
        self.last = Some(*event);
    }
}

/// The node being worked on after `event`, given the one before: the cell expanded last (an
/// ant's cell for ACO). The page marks it and shows it in its inspector; stepping and seeking
/// both keep it through this one rule.
pub fn current_after(event: &Event, before: Option<u32>) -> Option<u32> {
    match *event {
        Event::Expand { cell, .. } | Event::AntMove { cell, .. } => Some(cell),
        _ => before,
    }
}

/// One planner run over one grid, which can be stepped, rewound and replayed.
///
/// ```
/// use cosine_astar::grid::{Grid, Point};
/// use cosine_astar::planner::PlannerOptions;
/// use cosine_astar::wasm::session::{Session, StepRecord};
/// let grid = Grid::new(5, 5).unwrap();
/// let mut s = Session::new(&grid, Point::new(0, 0), Point::new(4, 4), PlannerOptions::default()).unwrap();
/// let mut rec = StepRecord::default();
/// s.step(1, &mut rec);
/// assert_eq!(rec.opened, vec![0]); // the start entered OPEN
/// let outcome = s.run(&mut rec);
/// assert_eq!(outcome.length, Some(8.0));
/// s.seek(1, &mut rec).unwrap();
/// assert_eq!(s.event_index(), 1);
/// ```
pub struct Session {
    grid: Arc<Grid>,
    start: Point,
    goal: Point,
    options: PlannerOptions,
    search: Planned,
}

impl Session {
    /// Plans a search; every bad input (endpoints, options) is an error here.
    pub fn new(grid: &Grid, start: Point, goal: Point, options: PlannerOptions) -> Result<Self> {
        let grid = Arc::new(grid.clone());
        let search = plan_shared(Arc::clone(&grid), start, goal, &options)?;
        Ok(Session {
            grid,
            start,
            goal,
            options,
            search,
        })
    }

    /// The search as it stands.
    pub fn search(&self) -> &Planned {
        &self.search
    }

    /// The grid searched.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The start cell.
    pub fn start(&self) -> Point {
        self.start
    }

    /// The goal cell.
    pub fn goal(&self) -> Point {
        self.goal
    }

    /// The options in use.
    pub fn options(&self) -> &PlannerOptions {
        &self.options
    }

    /// Events done since the start of the search.
    pub fn event_index(&self) -> u64 {
        self.search.counters().events
    }

    /// Does up to `n` events (fewer when the search ends) and records what changed.
    pub fn step(&mut self, n: u32, rec: &mut StepRecord) {
        rec.clear_changes();
        for _ in 0..n {
            match self.search.next() {
                Some(event) => rec.note(&event),
                None => break,
            }
        }
        self.finish_record(rec);
    }

    /// Runs to the end and returns the result, through the planner's own
    /// [`StepSearch::run_to_end`] (the fast loop that hands no events out). `rec` then
    /// holds the final event (`found` or `exhausted`, which every planner ends with), the
    /// goal as the current node when found (null otherwise: the loop does not report
    /// which cell it expanded last), and empty change lists.
    pub fn run(&mut self, rec: &mut StepRecord) -> Outcome {
        let before = self.event_index();
        let outcome = self.search.run_to_end();
        rec.clear_changes();
        if self.event_index() > before {
            rec.last = Some(match outcome.length {
                Some(length) => Event::Found {
                    length,
                    cells: outcome.path.len() as u32,
                },
                None => Event::Exhausted,
            });
            rec.current = outcome.found.then(|| self.grid.id(self.goal));
        }
        self.finish_record(rec);
        outcome
    }

    /// Back to before the first event, same grid and options: the planner's own
    /// [`StepSearch::restart`], which reuses its buffers and costs what the search touched.
    pub fn reset(&mut self, rec: &mut StepRecord) -> Result<()> {
        self.search.restart(self.start, self.goal)?;
        rec.clear_changes();
        rec.current = None;
        rec.last = None;
        self.finish_record(rec);
        Ok(())
    }

    /// The state after exactly `k` events (or the end, if the search has fewer); returns
    /// the event index reached. Going back replays from the start: searches are
    /// deterministic, so the replay passes through the very same states.
    pub fn seek(&mut self, k: u64, rec: &mut StepRecord) -> Result<u64> {
        if k < self.event_index() {
            self.reset(rec)?;
        }
        let mut current = rec.current;
        let mut last = None;
        while self.event_index() < k {
            match self.search.next() {
                Some(event) => {
                    current = current_after(&event, current);
                    last = Some(event);
                }
                None => break,
            }
        }
        rec.clear_changes();
        if last.is_some() {
            rec.last = last;
        }
        rec.current = current;
        self.finish_record(rec);
        Ok(self.event_index())
    }

    /// Everything known about the cell at `(x, y)`, or an error if it lies outside.
    pub fn inspect(&self, x: u32, y: u32) -> Result<CellInfo> {
        let id = self.grid.checked_id(Point::new(x, y))?;
        Ok(self.search.cell_info(id))
    }

    fn finish_record(&self, rec: &mut StepRecord) {
        rec.finished = self.search.is_finished();
        rec.found = rec.finished.then(|| self.search.length().is_some());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::Algorithm;
    use crate::search::FilterMode;

    fn session(alg: Algorithm) -> Session {
        let (s, g) = (Point::new(0, 0), Point::new(19, 19));
        let grid = Grid::random(20, 20, 0.25, 3, &[s, g]).unwrap();
        let opts = PlannerOptions {
            filter: FilterMode::Deferred,
            ..PlannerOptions::new(alg)
        };
        Session::new(&grid, s, g, opts).unwrap()
    }

    #[test]
    fn stepping_one_at_a_time_matches_run() {
        for alg in [
            Algorithm::Bfs,
            Algorithm::Dijkstra,
            Algorithm::Astar,
            Algorithm::CpAstar,
            Algorithm::Improved,
            Algorithm::Aco,
        ] {
            let mut a = session(alg);
            let mut rec = StepRecord::default();
            let mut steps = 0u64;
            let mut opened = 0;
            while !rec.finished {
                a.step(1, &mut rec);
                steps += rec.events as u64;
                opened += rec.opened.len();
                assert!(rec.events <= 1);
            }
            let mut b = session(alg);
            let mut brec = StepRecord::default();
            let whole = b.run(&mut brec);
            assert_eq!(brec.last, rec.last, "{alg:?}: final event");
            if whole.found && alg != Algorithm::Aco {
                assert_eq!(
                    brec.current, rec.current,
                    "{alg:?}: the goal, expanded last"
                );
            }
            assert_eq!(a.search().outcome(), whole, "{alg:?}");
            assert_eq!(steps, whole.counters.events);
            // The start is opened without being counted in `opened` by the core.
            if alg != Algorithm::Aco {
                assert_eq!(opened as u64, whole.counters.opened + 1);
            }
            assert_eq!(rec.found, Some(whole.found));
            assert_eq!(a.search().states(), b.search().states());
        }
    }

    #[test]
    fn seeking_back_gives_the_current_node_stepping_gave() {
        // ACO's current node is its ant's cell: seeking must keep it as stepping does.
        for alg in [Algorithm::Improved, Algorithm::Bfs, Algorithm::Aco] {
            let mut s = session(alg);
            let mut rec = StepRecord::default();
            s.step(30, &mut rec);
            let current30 = rec.current;
            assert!(current30.is_some(), "{alg:?}");
            s.step(7, &mut rec);
            s.seek(30, &mut rec).unwrap();
            assert_eq!(rec.current, current30, "{alg:?}");
        }
    }

    #[test]
    fn seek_back_and_forth_passes_through_the_same_states() {
        let mut s = session(Algorithm::Improved);
        let mut rec = StepRecord::default();
        s.step(40, &mut rec);
        let at40 = s.search().states().to_vec();
        let current40 = rec.current;
        let last40 = rec.last;
        s.step(25, &mut rec);
        assert_eq!(s.seek(40, &mut rec).unwrap(), 40);
        assert_eq!(s.search().states(), &at40[..]);
        assert_eq!((rec.current, rec.last), (current40, last40));
        assert!(rec.opened.is_empty() && rec.events == 0);
        let end = s.seek(u64::MAX, &mut rec).unwrap();
        assert!(rec.finished && end == s.event_index());
        s.reset(&mut rec).unwrap();
        assert_eq!((s.event_index(), rec.last, rec.current), (0, None, None));
        assert!(!rec.finished && rec.found.is_none());
    }

    #[test]
    fn step_past_the_end_is_harmless() {
        let mut s = session(Algorithm::Astar);
        let mut rec = StepRecord::default();
        s.step(u32::MAX, &mut rec);
        assert!(rec.finished);
        let total = s.event_index();
        s.step(5, &mut rec);
        assert_eq!((rec.events, s.event_index()), (0, total));
        assert!(rec.last.is_some());
        assert!(s.inspect(20, 0).is_err());
        assert!(s.inspect(19, 19).unwrap().g.is_some());
    }
}
