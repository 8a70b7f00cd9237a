//! Planner selection: one options record for every algorithm, and a factory that turns
//! it into a step-wise search.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::aco::{Aco, AcoOptions};
/// Re-exported for the experiment, which names its algorithms the same way.
pub(crate) use crate::error::parse_name;
use crate::error::{Error, Result};
use crate::grid::{Grid, Neighborhood, Point};
use crate::heuristic::Heuristic;
use crate::milp::Milp;
use crate::search::{
    BestFirst, BestFirstConfig, Bfs, CellInfo, Event, FilterMode, Frame, OpenList, Outcome,
    StepSearch, TieBreak,
};

/// The planners of the crate, named as on the command line (`--algo`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// Breadth-first search: the paper's ground truth (4-connected).
    Bfs,
    /// Dijkstra's algorithm: the ground truth for 8-connected grids.
    Dijkstra,
    /// A\* with F = G + H.
    #[default]
    Astar,
    /// A\* with the cross-product tie-breaker added to H.
    CpAstar,
    /// The paper's improved A\*: H₁ = H − ω·cos θ and the cosine filter.
    Improved,
    /// Ant colony optimisation, the paper's other control (see [`crate::aco`]).
    Aco,
    /// The paper's exact MILP model (§III-B), solved by a general solver (grids ≤ 80×80).
    Milp,
}

impl Algorithm {
    /// Every planner, in the order the CLI lists them.
    pub const ALL: &'static [Algorithm] = &[
        Algorithm::Bfs,
        Algorithm::Dijkstra,
        Algorithm::Astar,
        Algorithm::CpAstar,
        Algorithm::Improved,
        Algorithm::Aco,
        Algorithm::Milp,
    ];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Bfs => "bfs",
            Algorithm::Dijkstra => "dijkstra",
            Algorithm::Astar => "astar",
            Algorithm::CpAstar => "cp-astar",
            Algorithm::Improved => "improved",
            Algorithm::Aco => "aco",
            Algorithm::Milp => "milp",
        }
    }
}

impl std::str::FromStr for Algorithm {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        parse_name(s, "algorithm", Algorithm::ALL, |a| a.name())
    }
}

/// The default ω. With ω = 1 the cosine term moves H by at most one step. On a
/// 4-connected grid every A\* value F = G + H of one search has the same parity, so two
/// different F are at least 2 apart, while ω·cos θ varies by at most 0.5 inside the
/// 60° cone: the term then only reorders ties (towards the line SE). The path stays
/// optimal when, in addition, the filter cannot drop a cell of the grid (corner to
/// corner on a square, for instance); [`crate::admissible`] decides it for each input.
/// Larger ω trades optimality for fewer expansions (see the ω sweep).
pub const DEFAULT_OMEGA: f64 = 1.0;

/// The default c_min: cos 60° = 0.5, the paper's filter.
pub const DEFAULT_MIN_COS: f64 = 0.5;

/// Every option of every planner; each planner reads the ones it uses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[cfg_attr(feature = "wasm", tsify(missing_as_null))]
#[serde(default, rename_all = "camelCase", deny_unknown_fields)]
pub struct PlannerOptions {
    /// Which planner.
    pub algorithm: Algorithm,
    /// 4- or 8-connected moves (4 by default, the paper's).
    #[cfg_attr(feature = "wasm", tsify(type = "4 | 8"))]
    pub neighborhood: Neighborhood,
    /// The base H; `None` picks Manhattan for 4 and octile for 8.
    pub heuristic: Option<Heuristic>,
    /// Order among equal F (insertion order by default).
    pub tie: TieBreak,
    /// ω of H₁ = H − ω·cos θ (improved A\* only).
    pub omega: f64,
    /// c_min of the filter (improved A\* only).
    pub min_cos: f64,
    /// Weight w of CP-A\*'s `w·|cross|` (CP-A\* only; the paper's 0.001 by default). Use
    /// [`crate::admissible::tie_breaker_cross_weight`] for one that stays a tie-breaker.
    pub cross_weight: f64,
    /// Whether the −ω·cos θ term is on (improved A\* only).
    pub cosine: bool,
    /// What the filter does (improved A\* only; strict is the paper's).
    pub filter: FilterMode,
    /// The colony's parameters (ACO only).
    pub aco: AcoOptions,
}

impl Default for PlannerOptions {
    fn default() -> Self {
        PlannerOptions {
            algorithm: Algorithm::Astar,
            neighborhood: Neighborhood::Four,
            heuristic: None,
            tie: TieBreak::Fifo,
            omega: DEFAULT_OMEGA,
            min_cos: DEFAULT_MIN_COS,
            cross_weight: crate::heuristic::CROSS_WEIGHT,
            cosine: true,
            filter: FilterMode::Strict,
            aco: AcoOptions::default(),
        }
    }
}

impl PlannerOptions {
    /// Default options for `algorithm`.
    pub fn new(algorithm: Algorithm) -> Self {
        PlannerOptions {
            algorithm,
            ..PlannerOptions::default()
        }
    }

    /// The heuristic in effect (the default for the neighbourhood when unset).
    pub fn heuristic(&self) -> Heuristic {
        self.heuristic
            .unwrap_or_else(|| Heuristic::default_for(self.neighborhood))
    }

    /// The best-first configuration for the A\* family, or `None` for other planners.
    pub fn best_first(&self) -> Option<BestFirstConfig> {
        let base = BestFirstConfig {
            neighborhood: self.neighborhood,
            heuristic: self.heuristic(),
            cross: 0.0,
            omega: 0.0,
            min_cos: self.min_cos,
            filter: FilterMode::Off,
            tie: self.tie,
        };
        match self.algorithm {
            Algorithm::Bfs | Algorithm::Aco | Algorithm::Milp => None,
            Algorithm::Dijkstra => Some(BestFirstConfig {
                heuristic: Heuristic::Zero,
                ..base
            }),
            Algorithm::Astar => Some(base),
            Algorithm::CpAstar => Some(BestFirstConfig {
                cross: self.cross_weight,
                ..base
            }),
            Algorithm::Improved => Some(BestFirstConfig {
                omega: if self.cosine { self.omega } else { 0.0 },
                filter: self.filter,
                ..base
            }),
        }
    }

    /// Checks every parameter, whichever planner reads it.
    pub fn validate(&self) -> Result<()> {
        crate::search::best_first::check_cosine_parameters(self.omega, self.min_cos)?;
        if !(self.cross_weight.is_finite() && (0.0..=1.0).contains(&self.cross_weight)) {
            return Err(Error::Parameter(format!(
                "the cross weight must be a number in [0, 1], got {}",
                self.cross_weight
            )));
        }
        self.aco.validate()
    }

    /// A one-line description naming the planner, its options and the tie-break.
    pub fn describe(&self) -> String {
        if self.algorithm == Algorithm::Milp {
            return format!(
                "milp on a {}-connected grid, solver microlp (via good_lp); ties between equal-cost paths are the solver's",
                u8::from(self.neighborhood)
            );
        }
        let mut s = format!(
            "{} on a {}-connected grid, tie-break {}",
            self.algorithm.name(),
            u8::from(self.neighborhood),
            self.tie.name()
        );
        if matches!(
            self.algorithm,
            Algorithm::Astar | Algorithm::CpAstar | Algorithm::Improved
        ) {
            s += &format!(", H {}", self.heuristic().name());
        }
        if self.algorithm == Algorithm::CpAstar
            && self.cross_weight != crate::heuristic::CROSS_WEIGHT
        {
            s += &format!(", cross weight {}", self.cross_weight);
        }
        if self.algorithm == Algorithm::Improved {
            let filter = self.filter.name();
            if self.cosine {
                s += &format!(", ω {}", self.omega);
            } else {
                s += ", cosine term off";
            }
            s += &format!(", c_min {}, filter {filter}", self.min_cos);
        }
        if self.algorithm == Algorithm::Aco {
            let a = &self.aco;
            s += &format!(
                ", {} ants × {} iterations, α {}, β {}, ρ {}, Q {}, τ₀ {}, seed {}",
                a.ants, a.iterations, a.alpha, a.beta, a.rho, a.q, a.tau0, a.seed
            );
        }
        s
    }
}

/// A step-wise search for `options.algorithm` from `start` to `goal` on `grid`.
///
/// ```
/// use cosine_astar::grid::{Grid, Point};
/// use cosine_astar::planner::{plan, Algorithm, PlannerOptions};
/// use cosine_astar::search::StepSearch;
/// let grid = Grid::new(8, 8).unwrap();
/// let mut search = plan(&grid, Point::new(0, 0), Point::new(7, 7), &PlannerOptions::new(Algorithm::Improved)).unwrap();
/// let events = search.by_ref().count();
/// assert!(events > 0 && search.is_finished());
/// assert_eq!(search.length(), Some(14.0));
/// ```
pub fn plan(grid: &Grid, start: Point, goal: Point, options: &PlannerOptions) -> Result<Planned> {
    plan_shared(Arc::new(grid.clone()), start, goal, options)
}

/// [`plan`] on a shared grid, which is not copied: searches on one map share it, and
/// [`StepSearch::restart`] then runs the next problem on it reusing every buffer.
///
/// ```
/// use std::sync::Arc;
/// use cosine_astar::grid::{Grid, Point};
/// use cosine_astar::planner::{plan_shared, PlannerOptions};
/// use cosine_astar::search::StepSearch;
/// let grid = Arc::new(Grid::new(8, 8).unwrap());
/// let mut search = plan_shared(Arc::clone(&grid), Point::new(0, 0), Point::new(7, 7), &PlannerOptions::default()).unwrap();
/// assert_eq!(search.run_to_end().length, Some(14.0));
/// search.restart(Point::new(7, 0), Point::new(0, 0)).unwrap();
/// assert_eq!(search.run_to_end().length, Some(7.0));
/// ```
pub fn plan_shared(
    grid: Arc<Grid>,
    start: Point,
    goal: Point,
    options: &PlannerOptions,
) -> Result<Planned> {
    options.validate()?;
    let nb = options.neighborhood;
    Ok(match options.algorithm {
        Algorithm::Aco => Planned::Aco(Aco::shared(grid, start, goal, nb, options.aco)?),
        Algorithm::Milp => Planned::Milp(Milp::shared(grid, start, goal, nb)?),
        _ => match options.best_first() {
            Some(cfg) => Planned::BestFirst(BestFirst::shared(grid, start, goal, cfg)?),
            None => Planned::Bfs(Bfs::shared(grid, start, goal, nb)?),
        },
    })
}

/// The search [`plan`] made, one variant per engine. [`StepSearch`] is what every planner
/// does; what only one planner has (the MILP model and solver state, ACO's pheromone) is
/// reached through its variant, e.g. [`Planned::as_milp`].
///
/// ```
/// use cosine_astar::grid::{Grid, Point};
/// use cosine_astar::planner::{plan, Algorithm, PlannerOptions};
/// let grid = Grid::new(4, 4).unwrap();
/// let (s, g) = (Point::new(0, 0), Point::new(3, 3));
/// let milp = plan(&grid, s, g, &PlannerOptions::new(Algorithm::Milp)).unwrap();
/// assert_eq!(milp.as_milp().map(|m| m.summary().status), Some("solving"));
/// assert!(plan(&grid, s, g, &PlannerOptions::default()).unwrap().as_milp().is_none());
/// ```
// One value per search, moved once (out of `plan`) and never kept in bulk, so its size
// does not matter; boxing the colony would add an indirection to every ACO step.
#[allow(clippy::large_enum_variant)]
#[derive(Debug)]
pub enum Planned {
    /// Dijkstra, A\*, CP-A\* and improved A\*: the shared best-first engine.
    BestFirst(BestFirst),
    /// Breadth-first search.
    Bfs(Bfs),
    /// Ant colony optimisation.
    Aco(Aco),
    /// The exact MILP model.
    Milp(Milp),
}

impl Planned {
    /// The MILP planner (model size, solver status, sliced solving), for `milp`.
    pub fn as_milp(&self) -> Option<&Milp> {
        match self {
            Planned::Milp(m) => Some(m),
            _ => None,
        }
    }

    /// The ant colony (its pheromone, the ant walking now), for `aco`.
    pub fn as_aco(&self) -> Option<&Aco> {
        match self {
            Planned::Aco(a) => Some(a),
            _ => None,
        }
    }
}

/// `$body` with `$s` bound to the search inside `$planned`, whatever its variant.
macro_rules! each {
    ($planned:expr, $s:ident => $body:expr) => {
        match $planned {
            Planned::BestFirst($s) => $body,
            Planned::Bfs($s) => $body,
            Planned::Aco($s) => $body,
            Planned::Milp($s) => $body,
        }
    };
}

impl Iterator for Planned {
    type Item = Event;
    #[inline]
    fn next(&mut self) -> Option<Event> {
        each!(self, s => Iterator::next(s))
    }
}

impl StepSearch for Planned {
    fn frame(&self) -> &Frame {
        each!(self, s => StepSearch::frame(s))
    }
    fn frame_mut(&mut self) -> Option<&mut Frame> {
        each!(self, s => StepSearch::frame_mut(s))
    }
    fn cell_info(&self, id: u32) -> CellInfo {
        each!(self, s => StepSearch::cell_info(s, id))
    }
    fn is_finished(&self) -> bool {
        each!(self, s => StepSearch::is_finished(s))
    }
    fn restart(&mut self, start: Point, goal: Point) -> Result<()> {
        each!(self, s => StepSearch::restart(s, start, goal))
    }
    fn path(&self) -> &[u32] {
        each!(self, s => StepSearch::path(s))
    }
    fn length(&self) -> Option<f64> {
        each!(self, s => StepSearch::length(s))
    }
    fn open_list(&self, limit: usize) -> Option<OpenList> {
        each!(self, s => StepSearch::open_list(s, limit))
    }
    fn run_to_end(&mut self) -> Outcome {
        each!(self, s => StepSearch::run_to_end(s))
    }
    fn finish(&mut self) {
        each!(self, s => StepSearch::finish(s))
    }
}

/// Plans and runs to the end in one call.
pub fn solve(grid: &Grid, start: Point, goal: Point, options: &PlannerOptions) -> Result<Outcome> {
    Ok(plan(grid, start, goal, options)?.run_to_end())
}
