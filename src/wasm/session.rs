//! A step-wise search as the JavaScript side drives it: step by `n` events, remember
//! what changed, step back by replaying, run to the end.
//!
//! This layer is plain Rust (no JavaScript types), so `cargo test` covers it natively;
//! the bindings in [`crate::wasm`] only convert its values.

use std::cell::RefCell;
use std::mem::ManuallyDrop;
use std::sync::Arc;

use super::search::EventKind;
use crate::error::Result;
use crate::grid::{Grid, Point};
use crate::planner::{plan_shared, Planned, PlannerOptions};
use crate::search::best_first::Stepped;
use crate::search::{read_round, CellInfo, Event, Outcome, StepSearch};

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

    #[inline]
    fn note(&mut self, event: &Event) {
        self.events += 1;
        // The lists and the current node (`current_after`) in one match.
        match *event {
            Event::Open { cell, .. } => self.opened.push(cell),
            Event::Expand { cell, .. } => {
                self.closed.push(cell);
                self.current = Some(cell);
            }
            Event::Update { cell, .. } => self.updated.push(cell),
            Event::Filter { cell, .. } => self.filtered.push(cell),
            Event::Release { cell, .. } => self.released.push(cell),
            Event::AntMove { cell, .. } => self.current = Some(cell),
            Event::Found { .. }
            | Event::Exhausted
            | Event::AntDone { .. }
            | Event::Iteration { .. } => {}
        }
        debug_assert_eq!(self.current, current_after(event, self.current));
        self.last = Some(*event);
    }
}

/// A [`StepRecord`] that [`Session::step_lazy`] keeps up to date by its few scalars only
/// (the current node, the last event, the end), filling in the rest (`events` and the cell
/// lists) when it is read: a loop of single steps whose records are seldom read then pays
/// for no list. [`get`](Self::get) gives exactly the record [`Session::step_one`] (or
/// `step(1)`) would have left; the other `Session` calls take [`get_mut`](Self::get_mut),
/// as they take a `StepRecord`.
#[derive(Debug, Clone, Default)]
pub struct LazyRecord {
    rec: StepRecord,
    /// `Some` when the last call was a `step_lazy`, whose `events` and lists `rec` does
    /// not hold yet: `Some(true)` when it did one event (`rec.last`), `Some(false)` none.
    pending: Option<bool>,
}

impl LazyRecord {
    /// The record, filled in first if the last step left it pending.
    #[inline]
    pub fn get(&mut self) -> &StepRecord {
        self.fill();
        &self.rec
    }

    /// The record to hand to the eager `Session` calls (`step`, `run`, `seek`, ...),
    /// filled in first.
    #[inline]
    pub fn get_mut(&mut self) -> &mut StepRecord {
        self.fill();
        &mut self.rec
    }

    /// The cell expanded most recently in the whole search (as `get().current`, without
    /// filling anything in).
    #[inline]
    pub fn current(&self) -> Option<u32> {
        self.rec.current
    }

    /// The last event of the search so far (as `get().last`).
    #[inline]
    pub fn last(&self) -> Option<&Event> {
        self.rec.last.as_ref()
    }

    /// Whether the search has ended (as `get().finished`).
    #[inline]
    pub fn finished(&self) -> bool {
        self.rec.finished
    }

    /// `None` while running, then whether a path was found (as `get().found`).
    #[inline]
    pub fn found(&self) -> Option<bool> {
        self.rec.found
    }

    /// Whether `events` and the cell lists are still to be filled in (for tests).
    pub fn is_pending(&self) -> bool {
        self.pending.is_some()
    }

    /// `events` and the cell lists of the pending step: `note` of its event (whose current
    /// node and last event `step_lazy` already set, to the same values).
    #[cold]
    fn fill_pending(&mut self, one: bool) {
        self.rec.clear_changes();
        if one {
            let event = self.rec.last.expect("a pending event is the last one");
            self.rec.note(&event);
        }
    }

    #[inline]
    fn fill(&mut self) {
        if let Some(one) = self.pending.take() {
            self.fill_pending(one);
        }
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
    start: Point,
    goal: Point,
    options: PlannerOptions,
    /// Always set; taken out only when the session is dropped, to be kept for reuse.
    search: ManuallyDrop<Box<Planned>>,
    /// The cell states at the end of the complete run, once it is known (a run, or steps
    /// to the end): which cells the whole search reads, for [`Session::set_blocked`].
    end_states: Option<Vec<u8>>,
}

/// What [`Session::set_blocked`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WallEdit {
    /// Done in place, and the complete run reads the cell nowhere: every event, the end
    /// and the result are those of before.
    Same,
    /// Done in place: the state now is that of a new search after as many events, but
    /// a later event reads the cell, so the rest of the run (its length, its result)
    /// may differ; or the complete run is not known yet.
    Changed,
    /// The search so far has read the cell: it was started over on the edited grid
    /// (event 0, no event recorded yet), reusing its buffers.
    Restarted,
    /// Not done: this planner (ACO, MILP) is planned again on the edited grid.
    Rebuild,
}

impl WallEdit {
    /// The word the page gets: `"same"`, `"changed"` or `"rebuild"`.
    pub fn word(self) -> &'static str {
        match self {
            WallEdit::Same => "same",
            WallEdit::Changed => "changed",
            WallEdit::Restarted => "restarted",
            WallEdit::Rebuild => "rebuild",
        }
    }
}

impl Session {
    /// Plans a search; every bad input (endpoints, options) is an error here.
    ///
    /// A best-first or breadth-first planner with the same options that an earlier session
    /// left behind (see [`release_pool`]) is restarted on `grid` instead of a new one being built: its
    /// buffers are reused, and a grid equal to the one it holds is not copied. A restarted
    /// planner is exactly a new one (`StepSearch::restart` and `restart_on` promise it, the
    /// core's tests and `tests/wasm.rs` check it), so this changes the cost only.
    pub fn new(grid: &Grid, start: Point, goal: Point, options: PlannerOptions) -> Result<Self> {
        // The planner holds the only copy, so an edit in place does not copy the grid.
        Session::shared(&Arc::new(grid.clone()), start, goal, options)
    }

    /// [`Session::new`] on a shared grid, which is not copied (an edit in place of either
    /// side copies it first). A reused planner that last searched this very grid starts
    /// over in what it touched; on another grid it sets its cell states afresh.
    pub fn shared(
        grid: &Arc<Grid>,
        start: Point,
        goal: Point,
        options: PlannerOptions,
    ) -> Result<Self> {
        // (Pooled options are valid: they were planned with.)
        let search = match take_pooled(&options) {
            // The frame takes the grid (checking the endpoints first, nothing changes on an
            // error), then the planner restarts its own buffers: together what the planners'
            // `restart_on` does, without comparing or copying the grid.
            Some(mut planner) => match planner.frame_mut() {
                Some(frame) => {
                    frame.restart_on(grid, start, goal)?;
                    planner.restart(start, goal)?;
                    planner
                }
                None => Box::new(plan_shared(Arc::clone(grid), start, goal, &options)?),
            },
            None => Box::new(plan_shared(Arc::clone(grid), start, goal, &options)?),
        };
        Ok(Session {
            end_states: None,
            start,
            goal,
            options,
            search: ManuallyDrop::new(search),
        })
    }

    /// The search as it stands.
    pub fn search(&self) -> &Planned {
        &self.search
    }

    /// The grid searched.
    pub fn grid(&self) -> &Grid {
        self.search.grid()
    }

    /// Puts a wall on (or takes it off) the cell `p` without planning again. When the
    /// search so far has not read that cell ([`crate::search::Frame::has_read`]) the
    /// state is exactly that of a new search on the edited grid after as many events,
    /// and stepping on gives that search's events; otherwise the search starts over on
    /// the edited grid (`rec` is reset). See [`WallEdit`]. Errors: a cell outside the
    /// grid, the start or the goal.
    pub fn set_blocked(
        &mut self,
        p: Point,
        blocked: bool,
        rec: &mut StepRecord,
    ) -> Result<WallEdit> {
        let id = self.grid().checked_id(p)?;
        if p == self.start || p == self.goal {
            return Err(crate::error::Error::Parameter(format!(
                "({}, {}) is the start or the goal: it cannot be a wall",
                p.x, p.y
            )));
        }
        if self.grid().is_blocked(id) == blocked {
            return Ok(WallEdit::Same);
        }
        let Some(frame) = self.search.frame_mut() else {
            return Ok(WallEdit::Rebuild);
        };
        if !frame.has_read(id) {
            frame.set_blocked_unread(p, blocked)?;
        } else {
            frame.set_blocked_for_restart(p, blocked)?;
            self.end_states = None;
            self.reset(rec)?;
            return Ok(WallEdit::Restarted);
        }
        let (w, h) = (self.grid().width(), self.grid().height());
        Ok(match self.end_states.as_mut() {
            Some(end) if !read_round(end, w, h, id) => {
                end[id as usize] = blocked as u8;
                WallEdit::Same
            }
            _ => {
                self.end_states = None;
                WallEdit::Changed
            }
        })
    }

    /// Whether the complete run is known (see [`WallEdit::Same`]).
    pub fn knows_end(&self) -> bool {
        self.end_states.is_some()
    }

    /// Keeps the final states once the search has ended (the first time only).
    fn note_end(&mut self) {
        if self.end_states.is_none() && self.search.is_finished() {
            self.end_states = Some(self.search.states().to_vec());
        }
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
        // `finish_record` and `note_end` in one look at the planner (a loop of `step(1)`
        // calls this once an event).
        let finished = self.search.is_finished();
        rec.finished = finished;
        rec.found = finished.then(|| self.search.length().is_some());
        if finished && self.end_states.is_none() {
            self.end_states = Some(self.search.states().to_vec());
        }
    }

    /// [`step(1)`](Self::step), for loops over many events: does one event (none when
    /// the search has ended), records it as `step(1)` does, and returns it.
    #[inline]
    pub fn step_one(&mut self, rec: &mut StepRecord) -> Option<Event> {
        rec.clear_changes();
        let event = self.search.next();
        if let Some(e) = &event {
            rec.note(e);
        }
        let finished = self.search.is_finished();
        rec.finished = finished;
        rec.found = finished.then(|| self.search.length().is_some());
        if finished && self.end_states.is_none() {
            self.end_states = Some(self.search.states().to_vec());
        }
        event
    }

    /// [`step_one`](Self::step_one) into a [`LazyRecord`]: does one event (none when the
    /// search has ended) and returns it, setting only the record's current node, last event
    /// and end; its `events` and cell lists are filled in when it is read.
    /// `tests/session_step_one.rs` checks the record read against `step_one`'s, event by
    /// event and read now and then. [`step_lazy_kind`](Self::step_lazy_kind) with the
    /// event itself.
    #[inline]
    pub fn step_lazy(&mut self, lazy: &mut LazyRecord) -> Option<Event> {
        self.step_lazy_kind(lazy)?;
        Some(lazy.rec.last.expect("an event done is the last one"))
    }

    /// [`step_lazy`](Self::step_lazy) telling the event's kind and cell (`NO_CELL` when
    /// none: [`EventKind::with_cell`]) instead of handing the event back; `None` when the
    /// search had ended. What `Search.stepOne()` calls: a best-first search writes its event
    /// straight into the record (`BestFirst::step_into`), without going through
    /// [`Planned`]'s dispatch.
    #[inline]
    pub fn step_lazy_kind(&mut self, lazy: &mut LazyRecord) -> Option<(EventKind, u32)> {
        if let Planned::BestFirst(b) = &mut **self.search {
            let rec = &mut lazy.rec;
            // A neighbour's visit or a pop: the search goes on (an expanded goal is found
            // by the next event), and the current node changes on an expansion only.
            let did = match b.step_into(&mut rec.last) {
                Stepped::Open(cell) => (EventKind::Open, cell),
                Stepped::Update(cell) => (EventKind::Update, cell),
                Stepped::Expand(cell) => {
                    rec.current = Some(cell);
                    (EventKind::Expand, cell)
                }
                other => return self.lazy_other(other, lazy),
            };
            lazy.pending = Some(true);
            rec.finished = false;
            rec.found = None;
            return Some(did);
        }
        self.lazy_other(Stepped::Other, lazy)
    }

    /// [`step_lazy_kind`](Self::step_lazy_kind) for every other event: of a best-first
    /// search whose `step_into` did `stepped` (`Other`: the event is in the record;
    /// `Nothing`: none), or of another planner (`stepped` is then ignored: its event is
    /// done here). Out of line: the best-first visits and pops stay a small function.
    #[inline(never)]
    fn lazy_other(&mut self, stepped: Stepped, lazy: &mut LazyRecord) -> Option<(EventKind, u32)> {
        let rec = &mut lazy.rec;
        let did = match &mut **self.search {
            Planned::BestFirst(_) => match stepped {
                Stepped::Open(_) | Stepped::Update(_) | Stepped::Expand(_) => {
                    unreachable!("step_lazy_kind records these")
                }
                Stepped::Other => {
                    let e = rec.last.as_ref().expect("step_into wrote its event");
                    rec.current = current_after(e, rec.current);
                    Some(EventKind::with_cell(e))
                }
                Stepped::Nothing => None,
            },
            other => other.next().map(|e| {
                rec.current = current_after(&e, rec.current);
                rec.last = Some(e);
                EventKind::with_cell(&e)
            }),
        };
        let finished = self.search.is_finished();
        lazy.pending = Some(did.is_some());
        rec.finished = finished;
        if finished {
            self.note_finished(lazy);
        } else {
            rec.found = None;
        }
        did
    }

    /// The end of a search in a lazy record, and its final states kept.
    #[cold]
    #[inline(never)]
    fn note_finished(&mut self, lazy: &mut LazyRecord) {
        lazy.rec.found = Some(self.search.length().is_some());
        self.note_end();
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
            rec.current = outcome.found.then(|| self.grid().id(self.goal));
        }
        self.finish_record(rec);
        self.note_end();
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

    /// A new problem on the same grid with the same options: the planner's own
    /// [`StepSearch::restart`] from `start` to `goal`, which reuses every buffer and costs
    /// what the last search touched, not the grid (no copy, no new memory). The events
    /// that follow are those of a new session on these endpoints. On an error (an
    /// endpoint outside the grid or blocked) nothing changes.
    pub fn set_endpoints(&mut self, start: Point, goal: Point, rec: &mut StepRecord) -> Result<()> {
        self.search.restart(start, goal)?;
        self.start = start;
        self.goal = goal;
        self.end_states = None;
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
        self.note_end();
        Ok(self.event_index())
    }

    /// Everything known about the cell at `(x, y)`, or an error if it lies outside.
    pub fn inspect(&self, x: u32, y: u32) -> Result<CellInfo> {
        let id = self.grid().checked_id(Point::new(x, y))?;
        Ok(self.search.cell_info(id))
    }

    fn finish_record(&self, rec: &mut StepRecord) {
        rec.finished = self.search.is_finished();
        rec.found = rec.finished.then(|| self.search.length().is_some());
    }
}

/// Planners of dropped sessions kept for the next [`Session::new`] with the same options
/// (newest last): a page or a benchmark that makes a new `Search` per problem and frees
/// the last one then pays neither the allocation of the per-cell arrays nor their filling.
/// Only best-first and breadth-first planners are kept, at most [`POOL_SIZE`] of them and
/// [`POOL_CELLS`] grid cells in all (the oldest go first), so that a few option sets used
/// in turn all find theirs (otherwise each would allocate anew while the kept ones pin
/// memory, and wasm memory would creep up through fragmentation); [`release_pool`] gives
/// their memory back (done before reporting that wasm memory is exhausted).
struct Pooled {
    options: PlannerOptions,
    planner: Box<Planned>,
}

/// The most planners kept for reuse (see [`release_pool`]).
pub const POOL_SIZE: usize = 16;
/// The most grid cells of all planners kept for reuse: one 512×512 grid's, about 6 MB of
/// buffers, or 40 of 80×80.
pub const POOL_CELLS: usize = 1 << 18;

thread_local! {
    static POOL: RefCell<Vec<Pooled>> = const { RefCell::new(Vec::new()) };
}

fn take_pooled(options: &PlannerOptions) -> Option<Box<Planned>> {
    POOL.with(|p| {
        let mut pool = p.borrow_mut();
        let i = pool.iter().rposition(|k| k.options == *options)?;
        Some(pool.remove(i).planner)
    })
}

/// Frees the planners kept for reuse; returns how many there were.
pub fn release_pool() -> usize {
    POOL.with(|p| std::mem::take(&mut *p.borrow_mut()).len())
}

impl Drop for Session {
    fn drop(&mut self) {
        // SAFETY: `search` is not used again: this is the session's last use.
        let planner = unsafe { ManuallyDrop::take(&mut self.search) };
        let cells = planner.grid().len();
        let keep = matches!(*planner, Planned::BestFirst(_) | Planned::Bfs(_))
            && cells <= POOL_CELLS
            && POOL_SIZE > 0;
        if keep {
            let options = self.options;
            // `try_with`: nothing is kept while the thread's storage is being torn down.
            let _ = POOL.try_with(|p| {
                let mut pool = p.borrow_mut();
                let mut total: usize = pool.iter().map(|k| k.planner.grid().len()).sum();
                while !pool.is_empty() && (pool.len() == POOL_SIZE || total + cells > POOL_CELLS) {
                    total -= pool.remove(0).planner.grid().len();
                }
                pool.push(Pooled { options, planner });
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::Algorithm;
    use crate::search::FilterMode;

    /// A session made after others were dropped (its planner taken from the pool and
    /// restarted on another grid, size or endpoints) steps through exactly the events of
    /// a planner built afresh, and ends in its states and outcome; its run to the end too.
    /// Every planner but the MILP, in the CLI's order.
    fn step_planners() -> impl Iterator<Item = Algorithm> {
        Algorithm::ALL
            .iter()
            .copied()
            .filter(|&a| a != Algorithm::Milp)
    }

    #[test]
    fn a_pooled_planner_is_a_new_one() {
        use crate::grid::Neighborhood;
        use crate::search::TieBreak;
        release_pool();
        let grids: Vec<(Grid, Point, Point)> = [
            (20, 20, 0.25, 3),
            (20, 20, 0.3, 4),
            (13, 9, 0.2, 5),
            (20, 20, 0.0, 6),
        ]
        .into_iter()
        .map(|(w, h, rate, seed)| {
            let (s, g) = (Point::new(0, 0), Point::new(w - 1, h - 1));
            (Grid::random(w, h, rate, seed, &[s, g]).unwrap(), s, g)
        })
        .collect();
        let mut reused = 0;
        for alg in [
            Algorithm::Bfs,
            Algorithm::Dijkstra,
            Algorithm::Astar,
            Algorithm::CpAstar,
            Algorithm::Improved,
        ] {
            for (nb, tie) in [
                (Neighborhood::Four, TieBreak::Fifo),
                (Neighborhood::Eight, TieBreak::Lifo),
                (Neighborhood::Four, TieBreak::HighG),
            ] {
                let opts = PlannerOptions {
                    filter: FilterMode::Deferred,
                    neighborhood: nb,
                    tie,
                    ..PlannerOptions::new(alg)
                };
                for (round, (grid, s, g)) in grids.iter().enumerate() {
                    let pooled = POOL.with(|p| p.borrow().iter().any(|k| k.options == opts));
                    assert_eq!(
                        pooled,
                        round > 0,
                        "{opts:?}: the last session's planner is kept"
                    );
                    reused += usize::from(pooled);
                    // Another grid's planner first; then (below) this grid's own again.
                    let shared = Arc::new(grid.clone());
                    let mut session = Session::shared(&shared, *s, *g, opts).unwrap();
                    let mut fresh = plan_shared(Arc::new(grid.clone()), *s, *g, &opts).unwrap();
                    assert_eq!(session.search().states(), fresh.states());
                    let mut rec = StepRecord::default();
                    let mut events = 0;
                    loop {
                        session.step(1, &mut rec);
                        let want = fresh.next();
                        assert_eq!(
                            rec.last.filter(|_| rec.events == 1),
                            want,
                            "{opts:?} round {round}, event {events}"
                        );
                        if want.is_none() {
                            break;
                        }
                        events += 1;
                    }
                    assert_eq!(
                        session.search().states(),
                        fresh.states(),
                        "{opts:?} round {round}"
                    );
                    assert_eq!(
                        session.search().outcome(),
                        fresh.outcome(),
                        "{opts:?} round {round}"
                    );
                    // And a run to the end from a pooled planner.
                    drop(session);
                    let mut session = Session::shared(&shared, *s, *g, opts).unwrap();
                    assert!(Arc::ptr_eq(session.search().frame().grid(), &shared));
                    assert_eq!(
                        session.search().states(),
                        plan_shared(Arc::clone(&shared), *s, *g, &opts)
                            .unwrap()
                            .states()
                    );
                    let outcome = session.run(&mut StepRecord::default());
                    assert_eq!(outcome, fresh.outcome(), "{opts:?} round {round}: run");
                }
            }
        }
        assert!(reused > 40, "{reused}");
        // Bad endpoints are refused on a pooled planner as on a new one.
        let (grid, s, _) = &grids[0];
        drop(Session::new(
            grid,
            *s,
            Point::new(1, 1),
            PlannerOptions::default(),
        ));
        let e = Session::new(grid, *s, Point::new(20, 0), PlannerOptions::default()).err();
        let want = plan_shared(
            Arc::new(grid.clone()),
            *s,
            Point::new(20, 0),
            &PlannerOptions::default(),
        )
        .err();
        assert_eq!(e.map(|e| e.to_string()), want.map(|e| e.to_string()));
        assert!(release_pool() <= POOL_SIZE);
    }

    fn session(alg: Algorithm) -> Session {
        let (s, g) = (Point::new(0, 0), Point::new(19, 19));
        let grid = Grid::random(20, 20, 0.25, 3, &[s, g]).unwrap();
        let opts = PlannerOptions {
            filter: FilterMode::Deferred,
            ..PlannerOptions::new(alg)
        };
        Session::new(&grid, s, g, opts).unwrap()
    }

    /// New endpoints restart the session in place: the events, the result and the
    /// states are those of a new session on them; bad endpoints change nothing.
    #[test]
    fn new_endpoints_give_a_new_sessions_events() {
        let (s, g) = (Point::new(0, 0), Point::new(19, 19));
        let (s2, g2) = (Point::new(3, 17), Point::new(16, 2));
        let grid = Grid::random(20, 20, 0.25, 3, &[s, g, s2, g2]).unwrap();
        let blocked = (0..grid.len() as u32)
            .map(|c| grid.point(c))
            .find(|&p| grid.is_blocked(grid.id(p)))
            .unwrap();
        for alg in step_planners() {
            let opts = PlannerOptions {
                filter: FilterMode::Deferred,
                ..PlannerOptions::new(alg)
            };
            let mut reused = Session::new(&grid, s, g, opts).unwrap();
            let mut rec = StepRecord::default();
            reused.step(25, &mut rec);
            reused.run(&mut rec);
            let before = reused.search().outcome();
            assert!(reused.set_endpoints(blocked, g2, &mut rec).is_err());
            assert_eq!(reused.search().outcome(), before, "{alg:?}: unchanged");
            reused.set_endpoints(s2, g2, &mut rec).unwrap();
            assert!(!rec.finished && rec.last.is_none(), "{alg:?}");
            assert_eq!((reused.start(), reused.goal()), (s2, g2));
            let mut fresh = Session::new(&grid, s2, g2, opts).unwrap();
            assert_eq!(reused.search().states(), fresh.search().states());
            let mut frec = StepRecord::default();
            loop {
                reused.step(1, &mut rec);
                fresh.step(1, &mut frec);
                assert_eq!(rec.last, frec.last, "{alg:?}");
                assert_eq!(rec.opened, frec.opened, "{alg:?}");
                assert_eq!(reused.search().states(), fresh.search().states());
                if frec.finished {
                    break;
                }
            }
            assert!(rec.finished);
            assert_eq!(
                reused.search().outcome(),
                fresh.search().outcome(),
                "{alg:?}"
            );
            // And run() after new endpoints gives a new session's result too.
            reused.set_endpoints(s, g, &mut rec).unwrap();
            let whole = reused.run(&mut rec);
            let mut again = Session::new(&grid, s, g, opts).unwrap();
            assert_eq!(whole, again.run(&mut StepRecord::default()), "{alg:?}");
        }
    }

    #[test]
    fn stepping_one_at_a_time_matches_run() {
        for alg in step_planners() {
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

    /// Every event (cell lists and last event) and the states after each, to the end.
    fn rest(s: &mut Session) -> Vec<(StepRecord, Vec<u8>)> {
        let mut out = Vec::new();
        let mut rec = StepRecord::default();
        loop {
            s.step(1, &mut rec);
            if rec.events == 0 {
                return out;
            }
            out.push((rec.clone(), s.search().states().to_vec()));
        }
    }

    #[test]
    fn a_wall_set_in_place_gives_the_search_of_the_edited_grid() {
        use crate::grid::Neighborhood;
        let (s, g) = (Point::new(2, 3), Point::new(17, 12));
        let mut applied = [0usize; 3];
        for seed in 0..6u64 {
            let grid = Grid::random(20, 16, 0.2, seed, &[s, g]).unwrap();
            for (alg, filter, nb) in [
                (Algorithm::Bfs, FilterMode::Off, Neighborhood::Four),
                (Algorithm::Dijkstra, FilterMode::Off, Neighborhood::Eight),
                (Algorithm::Astar, FilterMode::Off, Neighborhood::Eight),
                (Algorithm::CpAstar, FilterMode::Off, Neighborhood::Four),
                (Algorithm::Improved, FilterMode::Strict, Neighborhood::Four),
                (
                    Algorithm::Improved,
                    FilterMode::Deferred,
                    Neighborhood::Eight,
                ),
            ] {
                let opts = PlannerOptions {
                    filter,
                    neighborhood: nb,
                    ..PlannerOptions::new(alg)
                };
                let mut whole = Session::new(&grid, s, g, opts).unwrap();
                let total = whole.run(&mut StepRecord::default()).counters.events;
                for (i, k) in [0, 1, total / 3, total / 2, total].into_iter().enumerate() {
                    // A cell somewhere, a different one each time.
                    let cell = Point::new(
                        (seed as u32 * 7 + i as u32 * 5) % 20,
                        (seed as u32 * 3 + i as u32 * 11) % 16,
                    );
                    if cell == s || cell == g {
                        continue;
                    }
                    let mut a = Session::new(&grid, s, g, opts).unwrap();
                    a.run(&mut StepRecord::default());
                    let mut rec = StepRecord::default();
                    a.seek(k, &mut rec).unwrap();
                    let blocked = !grid.is_blocked(grid.id(cell));
                    let edit = a.set_blocked(cell, blocked, &mut rec).unwrap();
                    applied[edit as usize] += 1;
                    let mut edited = grid.clone();
                    edited.set_blocked(cell, blocked).unwrap();
                    assert_eq!(a.grid(), &edited);
                    let mut fresh = Session::new(&edited, s, g, opts).unwrap();
                    let mut frec = StepRecord::default();
                    if edit == WallEdit::Restarted {
                        assert_eq!((a.event_index(), rec.last, rec.current), (0, None, None));
                    } else {
                        fresh.seek(k, &mut frec).unwrap();
                    }
                    let what = format!(
                        "{alg:?} {filter:?} {nb:?} seed {seed}, {cell:?} at event {k}: {edit:?}"
                    );
                    assert_eq!(a.search().states(), fresh.search().states(), "{what}");
                    let (ra, rf) = (rest(&mut a), rest(&mut fresh));
                    assert_eq!(ra, rf, "{what}");
                    assert_eq!(a.search().outcome(), fresh.search().outcome(), "{what}");
                    if edit == WallEdit::Same {
                        assert_eq!(a.event_index(), total, "{what}");
                        assert_eq!(a.search().length(), whole.search().length(), "{what}");
                    }
                    // A reset replays the edited grid too.
                    a.seek(k, &mut rec).unwrap();
                    fresh.seek(k, &mut frec).unwrap();
                    assert_eq!(
                        a.search().states(),
                        fresh.search().states(),
                        "{what}, after a seek back"
                    );
                }
            }
        }
        // Each outcome happened (the test sees every case but Rebuild, which is ACO's).
        assert!(applied[..3].iter().all(|&n| n > 0), "{applied:?}");
        // ACO is always planned again; endpoints are refused.
        let grid = Grid::random(20, 16, 0.2, 1, &[s, g]).unwrap();
        let mut aco = Session::new(&grid, s, g, PlannerOptions::new(Algorithm::Aco)).unwrap();
        let free = (0..16)
            .flat_map(|y| (0..20).map(move |x| Point::new(x, y)))
            .find(|&p| p != s && p != g && !grid.is_blocked(grid.id(p)))
            .unwrap();
        let mut rec = StepRecord::default();
        assert_eq!(
            aco.set_blocked(free, true, &mut rec).unwrap(),
            WallEdit::Rebuild
        );
        assert_eq!(aco.grid(), &grid);
        assert!(aco.set_blocked(s, true, &mut rec).is_err());
        assert!(aco.set_blocked(Point::new(20, 0), true, &mut rec).is_err());
    }
}
