//! [`Frame`]: what every step-wise search holds (the problem, one state byte a cell, the
//! counters, the path once found) and the one way each planner marks a cell, restarts, and
//! ends a successful search.

use std::sync::Arc;

use super::{CellState, Counters, Event, NO_PARENT};
use crate::error::Result;
use crate::grid::{Grid, Point};

/// What every step-wise search holds: the problem, one [`CellState`] byte per cell (what
/// the page draws), the counters and, once found, the path and its cost.
///
/// The grid is shared ([`Arc`]), never copied from one search to the next on the same
/// map, and a restart costs what the last search touched, not the grid: every cell whose
/// state left [`CellState::Free`] is remembered, and only those are set back.
#[derive(Debug, Clone)]
pub struct Frame {
    /// The grid searched. Not public: an edit must go through the frame's own
    /// `set_blocked*` methods, which note it for [`restart`](Self::restart) (it sets the
    /// touched cells back to Free without reading the grid unless one was made); see
    /// [`grid`](Self::grid) to read it.
    pub(crate) grid: Arc<Grid>,
    /// The start cell.
    pub start: Point,
    /// The goal cell.
    pub goal: Point,
    /// One [`CellState`] byte per cell, row by row. (The search engine's plain loop
    /// borrows it with `touched` directly; everyone else goes through `set`.)
    pub(super) state: Vec<u8>,
    /// Every cell set away from [`CellState::Free`] since the last reset (a cell may
    /// appear more than once).
    pub(super) touched: Vec<u32>,
    /// Running totals.
    pub counters: Counters,
    /// The path found, start first (empty until [`found`](Self::found)).
    path: Vec<u32>,
    /// Its cost.
    length: Option<f64>,
    /// Whether the grid was edited since the last (re)start: only then may a cell in
    /// `touched` be blocked (it was free when touched), so that a restart reads the
    /// grid's flags instead of writing [`CellState::Free`].
    edited: bool,
}

impl Frame {
    /// The grid searched (shared, never copied).
    pub fn grid(&self) -> &Arc<Grid> {
        &self.grid
    }

    /// A frame for a search from `start` to `goal`, both free cells of `grid` (copied
    /// once into a shared grid).
    pub fn new(grid: &Grid, start: Point, goal: Point) -> Result<Frame> {
        Frame::shared(Arc::new(grid.clone()), start, goal)
    }

    /// A frame on a shared grid: nothing is copied.
    pub fn shared(grid: Arc<Grid>, start: Point, goal: Point) -> Result<Frame> {
        grid.check_endpoint(start, "start")?;
        grid.check_endpoint(goal, "goal")?;
        // Blocked is 1 and Free 0, so the flags are the initial states (one copy).
        let state = grid.cell_bytes().to_vec();
        Ok(Frame {
            grid,
            start,
            goal,
            state,
            touched: Vec::new(),
            counters: Counters::default(),
            path: Vec::new(),
            length: None,
            edited: false,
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
        let blocked = self.grid.cell_bytes();
        if self.touched.len() >= self.state.len() / 16 {
            // Many cells touched: a copy of the whole grid (a `memcpy`) costs less than
            // a read, a look-up and a store per cell.
            self.state.copy_from_slice(blocked);
            self.touched.clear();
        } else if !self.edited {
            // Every touched cell was free when touched and the grid is unchanged: free
            // again, without reading the grid (a load a cell less).
            let n = self.state.len();
            let state = &mut self.state[..n];
            for &c in &self.touched {
                let c = c as usize;
                debug_assert!(c < n && !self.grid.cells()[c]);
                // SAFETY: `c < n`, the length of `state` (see the loop below).
                unsafe { *state.get_unchecked_mut(c) = CellState::Free as u8 };
            }
            self.touched.clear();
        } else {
            // An indexed loop over both arrays cut to one length, without bound checks
            // (with them, eight instructions a cell; `drain` cost about twelve).
            let n = self.state.len();
            let (state, blocked) = (&mut self.state[..n], &blocked[..n]);
            for &c in &self.touched {
                let c = c as usize;
                debug_assert!(c < n);
                // SAFETY: `c < n`, the length of both: every cell in `touched` is a cell
                // of this grid (`set` indexes `state` checked, the plain loops push cells
                // they read in bounds), and a new grid (`restart_on`) clears the list;
                // the grid's size never changes otherwise.
                unsafe { *state.get_unchecked_mut(c) = *blocked.get_unchecked(c) };
            }
            self.touched.clear();
        }
        self.counters = Counters::default();
        self.path.clear();
        self.length = None;
        self.edited = false;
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
        // The flags are the initial states, as in `shared`: one `memcpy` (in wasm one
        // `memory.copy`, where the loop turning flags into bytes took about 5
        // instructions a cell: 33 K an 80×80 search on another map).
        self.state.clear();
        self.state.extend_from_slice(grid.cell_bytes());
        self.touched.clear();
        self.counters = Counters::default();
        self.path.clear();
        self.length = None;
        self.edited = false;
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
        self.edited = true;
        self.state[id as usize] = blocked as u8;
        Ok(true)
    }

    /// Puts a wall on (or takes it off) cell `p` whether or not the search read it,
    /// leaving the states of the cells it touched as they are: call
    /// [`StepSearch::restart`](super::StepSearch::restart) next, which sets those back from the edited grid. Errors
    /// as [`set_blocked_unread`](Self::set_blocked_unread).
    pub fn set_blocked_for_restart(&mut self, p: Point, blocked: bool) -> Result<()> {
        if !self.set_blocked_unread(p, blocked)? {
            let id = self.grid.id(p);
            Arc::make_mut(&mut self.grid).set_blocked(p, blocked)?;
            self.edited = true;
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
    /// [`StepSearch::path`](super::StepSearch::path) and [`StepSearch::length`](super::StepSearch::length) give), marks its cells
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Neighborhood;
    use crate::search::{BestFirst, BestFirstConfig, StepSearch};

    /// A restart after a wall put on a cell the search read and touched gives the states
    /// and the search of a new one on the edited grid, and so does a restart without an
    /// edit: a short search on a large grid, so that the restart sets the touched cells
    /// back one by one (not by a copy of the grid), by both of its paths.
    #[test]
    fn a_restart_sets_the_touched_cells_back_after_an_edit_or_none() {
        let grid = Grid::new(64, 64).unwrap();
        let (s, g) = (Point::new(10, 10), Point::new(14, 10));
        let cfg = BestFirstConfig::astar(Neighborhood::Four);
        for edit in [false, true] {
            let mut search = BestFirst::new(&grid, s, g, cfg).unwrap();
            search.run_to_end();
            let mut edited = grid.clone();
            let frame = search.frame_mut().unwrap();
            assert!(frame.touched.len() < frame.state.len() / 16);
            if edit {
                // A cell of the path: read and touched.
                let wall = Point::new(12, 10);
                assert!(frame.has_read(grid.id(wall)));
                frame.set_blocked_for_restart(wall, true).unwrap();
                edited.set_blocked(wall, true).unwrap();
            }
            search.restart(s, g).unwrap();
            let mut fresh = BestFirst::new(&edited, s, g, cfg).unwrap();
            assert_eq!(
                search.frame().states(),
                fresh.frame().states(),
                "edit {edit}"
            );
            assert_eq!(search.run_to_end(), fresh.run_to_end(), "edit {edit}");
        }
    }
}
