//! The paper's exact formulation (§III-B) as a mixed integer linear program, built with
//! [`good_lp`] and solved by the pure-Rust [`microlp`], natively and in WebAssembly.
//!
//! # From the paper's equations to the model
//!
//! The paper has a boolean p_ij for "the UAV flies from region R_i to R_j" for every
//! ordered pair of the m regions (cells), minimises T = Σ p_ij and states (1)–(4).
//! Here:
//!
//! * **Variables, (1) and (2).** (1) allows p_ij = 1 only between adjacent cells and
//!   (2) forbids flying into or out of a blocked cell. Instead of m² variables most of
//!   which are forced to 0, the model has one binary variable per *ordered pair of
//!   adjacent free cells* ([`Model::arcs`]): (1) and (2) become the variable set. The
//!   paper's distance ≤ 1 is the 4-neighbourhood; the 8-connected model adds the
//!   diagonal moves of [`Grid::neighbors`] (no corner cutting).
//! * **Objective.** Σ p_ij, each term weighted by its step cost: 1 for an orthogonal
//!   move, √2 for a diagonal one. On 4-connected grids this is exactly the paper's T.
//! * **(3) and (4) → flow conservation.** At every free cell c, one constraint
//!   Σ_j p_cj − Σ_i p_ic = b_c with b = 1 at the start, −1 at the goal and 0 elsewhere
//!   (0 at all cells when start = goal). The supply at the start and the demand at the
//!   goal are (3) (the start is left once, the goal entered once); b_c = 0 everywhere
//!   else is (4) (whoever enters a cell leaves it: no stop mid-path).
//!
//! # Where the paper is loose
//!
//! * (4) "if Σ_i p_ij = 1 then Σ_k p_jk = 1" is an implication, not a linear
//!   constraint; the equality "in = out" at every intermediate cell is its linear
//!   form (and also forbids leaving a cell that was never entered).
//! * (3) writes p_0,i and p_j,m with indices that are not the start and goal of a
//!   numbering 1..m; we read them as "out of the start" and "into the goal".
//! * The text says the formulation "guarantees that all regions are fully covered"
//!   and minimises "the maximum time cost of all UAVs". The model has one UAV and
//!   one start-to-goal path; nothing in (1)–(4) asks for coverage, and with one UAV
//!   there is no maximum to take. What it solves is a shortest path.
//!
//! # Why the solution is integral
//!
//! The constraint matrix is the node-arc incidence matrix of the grid graph (one +1
//! and one −1 per column), which is totally unimodular; with integral b and bounds
//! 0 ≤ p ≤ 1 every vertex of the LP relaxation is integral. A simplex solver ends on
//! a vertex, so the root relaxation already gives a 0/1 solution and branch & bound
//! stops there: on every map we tried the solver reports 0 branch & bound nodes (a
//! test checks it). We still declare the variables binary (it is the paper's MILP) and
//! do not rely on total unimodularity for correctness: the solver checks integrality.
//! Solving the LP relaxation instead would not be faster here: on the 80×80 benchmark
//! maps it takes the same simplex pivots, because the MILP *is* its root LP.
//!
//! # Cost
//!
//! The model has one variable per ordered adjacent pair (≈ 16 000 on an 80×80 map at
//! 20 % obstacles, 4-connected; ≈ 26 000 8-connected) and one row per free cell
//! (≈ 5 100). microlp's simplex needs about one pivot per row, so an 80×80 map takes
//! seconds where BFS takes a fraction of a millisecond (`cargo bench --bench milp`,
//! `node benches/milp.mjs`). Hence [`MAX_CELLS`].
//! With all costs positive an optimal solution contains no cycle; the path extraction
//! ([`extract_path`]) still walks the chosen moves defensively and drops any cycle.
//!
//! ```
//! use cosine_astar::grid::{Grid, Neighborhood, Point};
//! use cosine_astar::milp::Milp;
//! use cosine_astar::search::StepSearch;
//! let grid = Grid::new(4, 3).unwrap();
//! let mut milp = Milp::new(&grid, Point::new(0, 0), Point::new(3, 2), Neighborhood::Four).unwrap();
//! assert_eq!((milp.model().variables(), milp.model().constraints()), (34, 12));
//! assert_eq!(milp.run_to_end().length, Some(5.0));
//! ```

use std::time::Duration;

mod model;

use microlp::{ResumeOptions, SolutionStatus, SolveOptions, SolveOutcome};
use serde::Serialize;

use model::NONE;
pub use model::{extract_path, Arc, Model, PathError, MAX_CELLS};

use crate::error::Result;
use crate::grid::{Grid, Neighborhood, Point};
use crate::heuristic::cos_theta;
use crate::search::{CellInfo, Event, Frame, StepSearch};

/// How a solve ended, as reported by [`Milp::status`].
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Not started, or interrupted by a time slice and waiting to be resumed.
    Solving,
    /// Solved to proven optimality.
    Optimal,
    /// The model has no feasible solution: there is no path.
    Infeasible,
    /// The solver failed (numerical trouble, an inconsistent solution); the search
    /// reports "not found" but this is not a proof that no path exists.
    Failed(String),
}

impl Status {
    /// `"solving"`, `"optimal"`, `"infeasible"` or `"failed"`.
    pub fn name(&self) -> &'static str {
        match self {
            Status::Solving => "solving",
            Status::Optimal => "optimal",
            Status::Infeasible => "infeasible",
            Status::Failed(_) => "failed",
        }
    }
}

/// What the solver did so far.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SolverStats {
    /// Simplex pivots, root relaxation included.
    pub lp_iterations: u64,
    /// Branch & bound nodes solved after the root (0 when the root is integral).
    pub nodes: u64,
    /// Wall-clock time inside the solver, in milliseconds (model building excluded).
    pub solve_ms: f64,
    /// The objective Σ cost·p of the solution, once solved.
    pub objective: Option<f64>,
    /// Moves with p = 1 that are not on the extracted path (cycles; 0 at an optimum).
    pub off_path_moves: u64,
}

/// The MILP planner's model size and solver state: the extra keys of the CLI's
/// `plan --algo milp --format json` and what `search.milp()` gives JavaScript.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[cfg_attr(feature = "wasm", tsify(missing_as_null))]
#[serde(rename_all = "camelCase")]
pub struct MilpSummary {
    /// Binary variables of the model (one per ordered pair of adjacent free cells).
    pub variables: usize,
    /// Constraint rows (one per free cell).
    pub constraints: usize,
    /// [`Status::name`]: `solving`, `optimal`, `infeasible` or `failed`.
    #[cfg_attr(
        feature = "wasm",
        tsify(type = "'solving' | 'optimal' | 'infeasible' | 'failed'")
    )]
    pub status: &'static str,
    /// Why the solver failed, when it did.
    pub message: Option<String>,
    /// Simplex pivots, root relaxation included.
    pub lp_iterations: u64,
    /// Branch & bound nodes solved after the root.
    pub nodes: u64,
    /// Wall-clock time inside the solver, in milliseconds.
    pub solve_ms: f64,
    /// The objective Σ cost·p of the solution, once solved.
    pub objective: Option<f64>,
    /// Moves with p = 1 that are not on the extracted path.
    pub off_path_moves: u64,
}

enum Phase {
    Pending,
    Running(Box<SolveOutcome>),
    Done,
}

/// The MILP planner as a step-wise search.
///
/// Its events are few: solving happens in [`Milp::advance`] (or in full on the first
/// [`Iterator::next`]), after which the search emits one [`Event::Found`] (the path
/// cells become [`CellState::Path`](crate::search::CellState::Path)) or [`Event::Exhausted`]. For a page that must not
/// freeze, call [`Milp::advance`] with a small time budget until it returns an event.
pub struct Milp {
    frame: Frame,
    neighborhood: Neighborhood,
    model: Model,
    g: Vec<f64>,
    parent: Vec<u32>,
    phase: Phase,
    status: Status,
    stats: SolverStats,
}

impl std::fmt::Debug for Milp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Milp")
            .field("start", &self.frame.start)
            .field("goal", &self.frame.goal)
            .field("variables", &self.model.variables())
            .field("constraints", &self.model.constraints())
            .field("status", &self.status)
            .finish()
    }
}

impl Milp {
    /// A MILP search from `start` to `goal`; builds the model (not the solver problem).
    pub fn new(grid: &Grid, start: Point, goal: Point, neighborhood: Neighborhood) -> Result<Self> {
        Milp::shared(std::sync::Arc::new(grid.clone()), start, goal, neighborhood)
    }

    /// A MILP search on a shared grid (not copied); see [`new`](Self::new).
    pub fn shared(
        grid: std::sync::Arc<Grid>,
        start: Point,
        goal: Point,
        neighborhood: Neighborhood,
    ) -> Result<Self> {
        let model = Model::new(&grid, start, goal, neighborhood)?;
        Ok(Milp {
            neighborhood,
            g: vec![f64::INFINITY; grid.len()],
            parent: vec![NONE; grid.len()],
            frame: Frame::shared(grid, start, goal)?,
            model,
            phase: Phase::Pending,
            status: Status::Solving,
            stats: SolverStats::default(),
        })
    }

    /// The model being solved (its size is known before solving).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// How the solve stands.
    pub fn status(&self) -> &Status {
        &self.status
    }

    /// Solver statistics so far.
    pub fn stats(&self) -> SolverStats {
        self.stats
    }

    /// The model size and the solver state so far, in one record.
    ///
    /// ```
    /// use cosine_astar::grid::{Grid, Neighborhood, Point};
    /// use cosine_astar::milp::Milp;
    /// use cosine_astar::search::StepSearch;
    /// let grid = Grid::new(3, 1).unwrap();
    /// let mut milp = Milp::new(&grid, Point::new(0, 0), Point::new(2, 0), Neighborhood::Four).unwrap();
    /// let before = milp.summary();
    /// assert_eq!((before.variables, before.constraints, before.status), (4, 3, "solving"));
    /// assert_eq!(before.objective, None);
    /// milp.run_to_end();
    /// let after = milp.summary();
    /// assert_eq!((after.status, after.objective), ("optimal", Some(2.0)));
    /// ```
    pub fn summary(&self) -> MilpSummary {
        let st = self.stats;
        MilpSummary {
            variables: self.model.variables(),
            constraints: self.model.constraints(),
            status: self.status.name(),
            message: match &self.status {
                Status::Failed(m) => Some(m.clone()),
                _ => None,
            },
            lp_iterations: st.lp_iterations,
            nodes: st.nodes,
            solve_ms: st.solve_ms,
            objective: st.objective,
            off_path_moves: st.off_path_moves,
        }
    }

    /// Solves for at most about `budget` (all the way with `None`), then returns the
    /// final event, or `None` if the solve was interrupted and needs another call.
    /// Once the final event was returned (here or by [`Iterator::next`]), returns `None`.
    ///
    /// The first call also builds the solver problem, which is not sliced. microlp looks
    /// at the clock every 1000 simplex pivots, so a slice lasts at least that long
    /// (≈ 0.3–0.5 s on 80×80 maps) unless the solve ends first.
    ///
    /// ```
    /// use std::time::Duration;
    /// use cosine_astar::grid::{Grid, Neighborhood, Point};
    /// use cosine_astar::milp::{Milp, Status};
    /// use cosine_astar::search::{Event, StepSearch};
    /// let (s, g) = (Point::new(0, 0), Point::new(29, 29));
    /// let grid = Grid::random(30, 30, 0.2, 1, &[s, g]).unwrap();
    /// let mut milp = Milp::new(&grid, s, g, Neighborhood::Four).unwrap();
    /// let size = (milp.model().variables(), milp.model().constraints()); // known upfront
    /// assert_eq!(size.1, grid.free_count());
    /// let event = loop {
    ///     if let Some(event) = milp.advance(Some(Duration::from_millis(50))) {
    ///         break event;
    ///     }
    ///     // … show "solving", repaint, then continue.
    /// };
    /// assert!(milp.is_finished() && milp.status() != &Status::Solving);
    /// assert_eq!(matches!(event, Event::Found { .. }), milp.length().is_some());
    /// ```
    pub fn advance(&mut self, budget: Option<Duration>) -> Option<Event> {
        let event = self.solve_for(budget);
        self.frame.counted(event)
    }

    /// [`Iterator::next`]: the whole solve at once.
    fn step(&mut self) -> Option<Event> {
        self.solve_for(None)
    }

    /// [`advance`](Self::advance), the event not yet counted.
    fn solve_for(&mut self, budget: Option<Duration>) -> Option<Event> {
        let result = match std::mem::replace(&mut self.phase, Phase::Done) {
            Phase::Done => return None,
            Phase::Pending => {
                let mut options = SolveOptions::default();
                options.time_limit = budget;
                self.model.solve(self.frame.grid.len(), options)
            }
            Phase::Running(outcome) => {
                let mut options = ResumeOptions::default();
                options.time_limit = budget;
                outcome.resume_with(options)
            }
        };
        let event = match result {
            Ok(outcome) => {
                let st = outcome.stats();
                self.stats.lp_iterations = st.lp_iterations;
                self.stats.nodes = st.nodes_solved;
                self.stats.solve_ms = st.elapsed.as_secs_f64() * 1e3;
                match outcome {
                    SolveOutcome::Solution(sol) if sol.status() == SolutionStatus::Optimal => {
                        let values: Vec<f64> = sol.iter().map(|(_, v)| v).collect();
                        self.stats.objective = Some(sol.objective());
                        self.finish(&values)
                    }
                    unfinished => {
                        self.phase = Phase::Running(Box::new(unfinished));
                        return None;
                    }
                }
            }
            Err(microlp::Error::Infeasible) => {
                self.status = Status::Infeasible;
                Event::Exhausted
            }
            Err(e) => {
                self.status = Status::Failed(format!("the MILP solver failed: {e}"));
                Event::Exhausted
            }
        };
        Some(event)
    }

    /// Reads the path off an optimal solution and marks it.
    fn finish(&mut self, values: &[f64]) -> Event {
        match extract_path(&self.model, values, self.frame.grid.len()) {
            Ok((path, off_path)) => {
                self.stats.off_path_moves = off_path as u64;
                let mut g = 0.0;
                let mut prev = NONE;
                for &c in &path {
                    if prev != NONE {
                        g += step_cost(&self.frame.grid, prev, c);
                    }
                    self.g[c as usize] = g;
                    self.parent[c as usize] = prev;
                    prev = c;
                }
                self.status = Status::Optimal;
                self.frame.found_path(path, g)
            }
            Err(error) => {
                self.status = Status::Failed(error.to_string());
                Event::Exhausted
            }
        }
    }
}

fn step_cost(grid: &Grid, a: u32, b: u32) -> f64 {
    let (p, q) = (grid.point(a), grid.point(b));
    if p.x != q.x && p.y != q.y {
        std::f64::consts::SQRT_2
    } else {
        1.0
    }
}

crate::search::iterate_by_step!(Milp);

impl StepSearch for Milp {
    fn frame(&self) -> &Frame {
        &self.frame
    }
    fn cell_info(&self, id: u32) -> CellInfo {
        let i = id as usize;
        let p = self.frame.grid.point(id);
        let on_path = self.g[i].is_finite();
        CellInfo {
            point: p,
            state: self.frame.get(id),
            g: on_path.then_some(self.g[i]),
            h: 0.0,
            cos: cos_theta(p, self.frame.start, self.frame.goal),
            cos_term: 0.0,
            f: on_path.then_some(self.g[i]),
            parent: (self.parent[i] != NONE).then(|| self.frame.grid.point(self.parent[i])),
        }
    }
    fn is_finished(&self) -> bool {
        self.status != Status::Solving
    }
    /// Builds the model for the new endpoints (cheap); the solve starts afresh.
    fn restart(&mut self, start: Point, goal: Point) -> Result<()> {
        // Checks the endpoints as the frame does: nothing changes on an error.
        let model = Model::new(&self.frame.grid, start, goal, self.neighborhood)?;
        // g and parent are set on the path cells only.
        for &c in self.frame.path() {
            self.g[c as usize] = f64::INFINITY;
            self.parent[c as usize] = NONE;
        }
        self.frame.restart(start, goal)?;
        self.model = model;
        self.phase = Phase::Pending;
        self.status = Status::Solving;
        self.stats = SolverStats::default();
        Ok(())
    }
}
