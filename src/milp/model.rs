//! The paper's model (§III-B) for one grid: its variables (one per move between adjacent
//! free cells), the flow-conservation rows, the solver problem written with `good_lp`,
//! and reading a path off a solution ([`extract_path`]).

use good_lp::{variable, Expression, ProblemVariables};
use microlp::{SolveOptions, SolveOutcome};
use serde::Serialize;

use crate::error::{Error, Result};
use crate::grid::{Grid, Neighborhood, Point};

/// The largest grid (in cells) the MILP planner accepts: 80 × 80.
pub const MAX_CELLS: usize = 80 * 80;

/// "No cell" in the flat arrays.
pub(super) const NONE: u32 = u32::MAX;

/// One variable p_ij of the model: a move between two adjacent free cells.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Arc {
    /// The cell flown from (i).
    pub from: u32,
    /// The cell flown to (j).
    pub to: u32,
    /// Its weight in the objective: 1, or √2 for a diagonal move.
    pub cost: f64,
}

/// The paper's model built for one grid, start and goal: the variables and the
/// right-hand sides of the flow constraints. Building it is cheap; solving is not.
///
/// ```
/// use cosine_astar::grid::{Grid, Neighborhood, Point};
/// use cosine_astar::milp::Model;
/// // 3×1 corridor: 2 adjacent pairs, each in both directions; 3 free cells.
/// let grid = Grid::new(3, 1).unwrap();
/// let model = Model::new(&grid, Point::new(0, 0), Point::new(2, 0), Neighborhood::Four).unwrap();
/// assert_eq!((model.variables(), model.constraints()), (4, 3));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    arcs: Vec<Arc>,
    rows: Vec<u32>,
    start: u32,
    goal: u32,
}

impl Model {
    /// The model for a path from `start` to `goal`. Errors on a bad endpoint or a grid
    /// larger than [`MAX_CELLS`].
    pub fn new(grid: &Grid, start: Point, goal: Point, neighborhood: Neighborhood) -> Result<Self> {
        if grid.len() > MAX_CELLS {
            return Err(Error::Size(format!(
                "the MILP planner handles at most {MAX_CELLS} cells (80×80); this {}×{} grid has {}",
                grid.width(),
                grid.height(),
                grid.len()
            )));
        }
        let start = grid.check_endpoint(start, "start")?;
        let goal = grid.check_endpoint(goal, "goal")?;
        let rows: Vec<u32> = (0..grid.len() as u32)
            .filter(|&c| !grid.is_blocked(c))
            .collect();
        let mut arcs = Vec::with_capacity(rows.len() * 4);
        for &from in &rows {
            arcs.extend(grid.neighbors(from, neighborhood).map(|(to, cost)| Arc {
                from,
                to,
                cost,
            }));
        }
        Ok(Model {
            arcs,
            rows,
            start,
            goal,
        })
    }

    /// Number of variables p_ij: ordered pairs of adjacent free cells.
    pub fn variables(&self) -> usize {
        self.arcs.len()
    }

    /// Number of constraints: one flow-conservation equality per free cell.
    pub fn constraints(&self) -> usize {
        self.rows.len()
    }

    /// The variables, in the order they are given to the solver.
    pub fn arcs(&self) -> &[Arc] {
        &self.arcs
    }

    /// The cells with a constraint (every free cell), in constraint order.
    pub fn rows(&self) -> &[u32] {
        &self.rows
    }

    /// The right-hand side b of cell `cell`'s constraint (out − in = b).
    pub fn supply(&self, cell: u32) -> f64 {
        let mut b = 0.0;
        if cell == self.start {
            b += 1.0;
        }
        if cell == self.goal {
            b -= 1.0;
        }
        b
    }

    /// Writes the model with `good_lp`, hands it to `microlp` and starts solving.
    pub(super) fn solve(
        &self,
        grid_len: usize,
        options: SolveOptions,
    ) -> std::result::Result<SolveOutcome, microlp::Error> {
        let mut vars = ProblemVariables::new();
        let p = vars.add_vector(variable().binary(), self.arcs.len());
        let mut objective = Expression::with_capacity(self.arcs.len());
        // Row index of each cell, so the incidence sums are built in one pass.
        let mut row = vec![NONE; grid_len];
        for (r, &c) in self.rows.iter().enumerate() {
            row[c as usize] = r as u32;
        }
        let mut flow: Vec<Expression> = (0..self.rows.len())
            .map(|_| Expression::with_capacity(8))
            .collect();
        for (a, &v) in self.arcs.iter().zip(&p) {
            objective.add_mul(a.cost, v);
            flow[row[a.from as usize] as usize].add_mul(1.0, v);
            flow[row[a.to as usize] as usize].add_mul(-1.0, v);
        }
        let mut model = vars.minimise(objective).using(good_lp::microlp);
        for (expr, &c) in flow.into_iter().zip(&self.rows) {
            good_lp::SolverModel::add_constraint(&mut model, expr.eq(self.supply(c)));
        }
        model.as_inner().solve_with(options)
    }
}

/// Why a solution could not be read as a path ([`extract_path`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PathError {
    /// The solution does not have one value per variable of the model.
    ValueCount {
        /// Values in the solution.
        values: usize,
        /// Variables of the model.
        variables: usize,
    },
    /// The chosen moves stop at `cell` before the goal.
    DeadEnd {
        /// The last cell reached.
        cell: u32,
    },
}

impl std::fmt::Display for PathError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PathError::ValueCount { values, variables } => write!(
                f,
                "the solution has {values} values for {variables} variables"
            ),
            PathError::DeadEnd { cell } => write!(
                f,
                "inconsistent solution: the chosen moves stop at cell {cell} before the goal"
            ),
        }
    }
}

impl std::error::Error for PathError {}

/// Follows p_ij = 1 from the start to the goal in a solution of `model` (one value per
/// arc) and returns the simple path with the number of chosen moves not on it.
///
/// Each chosen move is used at most once, and a walk that comes back to a cell drops
/// the loop it closed, so cycles and subtours in the solution cannot hang or panic it.
/// An inconsistent solution (a dead end before the goal) is a [`PathError`].
///
/// ```
/// use cosine_astar::grid::{Grid, Neighborhood, Point};
/// use cosine_astar::milp::{extract_path, Model, PathError};
/// let grid = Grid::new(3, 1).unwrap();
/// let model = Model::new(&grid, Point::new(0, 0), Point::new(2, 0), Neighborhood::Four).unwrap();
/// // Arcs: 0→1, 1→2, 1→0, 2→1. Choose 0→1, 1→2.
/// assert_eq!(extract_path(&model, &[1.0, 1.0, 0.0, 0.0], 3), Ok((vec![0, 1, 2], 0)));
/// assert_eq!(extract_path(&model, &[1.0, 0.0, 0.0, 0.0], 3), Err(PathError::DeadEnd { cell: 1 }));
/// ```
pub fn extract_path(
    model: &Model,
    values: &[f64],
    grid_len: usize,
) -> std::result::Result<(Vec<u32>, usize), PathError> {
    if values.len() != model.arcs.len() {
        return Err(PathError::ValueCount {
            values: values.len(),
            variables: model.arcs.len(),
        });
    }
    // Chosen moves as singly linked lists per cell: flat arrays, no maps.
    let mut first = vec![NONE; grid_len];
    let mut next = vec![NONE; model.arcs.len()];
    let mut chosen = 0usize;
    for (i, (a, &v)) in model.arcs.iter().zip(values).enumerate().rev() {
        if v > 0.5 {
            next[i] = first[a.from as usize];
            first[a.from as usize] = i as u32;
            chosen += 1;
        }
    }
    let mut pos = vec![NONE; grid_len];
    let mut path = vec![model.start];
    pos[model.start as usize] = 0;
    let mut cur = model.start;
    while cur != model.goal {
        let a = first[cur as usize];
        if a == NONE {
            return Err(PathError::DeadEnd { cell: cur });
        }
        first[cur as usize] = next[a as usize];
        cur = model.arcs[a as usize].to;
        let seen = pos[cur as usize];
        if seen != NONE {
            // Came back: drop the loop.
            for &c in &path[seen as usize + 1..] {
                pos[c as usize] = NONE;
            }
            path.truncate(seen as usize + 1);
        } else {
            pos[cur as usize] = path.len() as u32;
            path.push(cur);
        }
    }
    Ok((path.clone(), chosen - (path.len() - 1)))
}
