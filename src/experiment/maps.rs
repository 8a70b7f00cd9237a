//! The experiment's maps: seeded, drawn again while BFS cannot reach the goal.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::config::{ExperimentConfig, Pairs};
use crate::error::{Error, Result};
use crate::grid::{Grid, Point};
use crate::planner::{plan, Algorithm, PlannerOptions};
use crate::search::Outcome;
use crate::search::StepSearch;

/// The most draws of one map before the experiment gives up.
pub const MAX_REDRAWS: u32 = 1000;

/// The most draws of the first map of a rate: when 20 maps in a row have no path, a
/// draw succeeds less than about 1 time in 7 (95 % confidence), the rate is past
/// percolation, and the experiment stops at once instead of after [`MAX_REDRAWS`].
pub const EARLY_GIVE_UP: u32 = 20;

/// A map of the experiment with its start and goal.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawnMap {
    /// The map.
    pub grid: Grid,
    /// The start.
    pub start: Point,
    /// The goal.
    pub goal: Point,
    /// How many maps were rejected before this one (goal unreachable).
    pub redraws: u32,
    /// The shortest path (BFS).
    pub bfs: Outcome,
    /// The seed of the accepted map.
    pub seed: u64,
}

/// The splitmix64 finaliser: spreads a seed's bits so nearby inputs give unrelated seeds.
pub(super) fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of draw `attempt` of map `index` at `rate`. The rate enters in units of
/// 10⁻⁴, so a rate's maps do not depend on which other rates are run.
pub fn map_seed(seed: u64, rate: f64, index: u32, attempt: u32) -> u64 {
    let rate_key = (rate * 10_000.0).round() as u64;
    mix(mix(mix(seed) ^ rate_key) ^ index as u64) ^ mix(attempt as u64)
}

/// Draws map `index` at `rate` as the experiment does, with its redraws.
///
/// ```
/// use cosine_astar::experiment::{draw_map, ExperimentConfig, Pairs};
/// let config = ExperimentConfig { size: 30, pairs: Pairs::Random, ..ExperimentConfig::default() };
/// let m = draw_map(&config, 0.3, 7).unwrap();
/// let d = m.start.x.abs_diff(m.goal.x) + m.start.y.abs_diff(m.goal.y);
/// assert!(d >= 30 && m.bfs.found);
/// ```
pub fn draw_map(config: &ExperimentConfig, rate: f64, index: u32) -> Result<DrawnMap> {
    draw_map_within(config, rate, index, MAX_REDRAWS)
}

/// [`draw_map`] giving up after `attempts` draws without a path, with a message that
/// says why (percolation).
pub(super) fn draw_map_within(
    config: &ExperimentConfig,
    rate: f64,
    index: u32,
    attempts: u32,
) -> Result<DrawnMap> {
    let n = config.size;
    let bfs = PlannerOptions {
        algorithm: Algorithm::Bfs,
        ..config.options
    };
    for attempt in 0..attempts.max(1) {
        let seed = map_seed(config.seed, rate, index, attempt);
        let (grid, start, goal) = match config.pairs {
            Pairs::Corners => {
                let (s, g) = (Point::new(0, 0), Point::new(n - 1, n - 1));
                (Grid::random(n, n, rate, seed, &[s, g])?, s, g)
            }
            Pairs::Random => {
                let grid = Grid::random(n, n, rate, seed, &[])?;
                match random_pair(&grid, mix(seed ^ 0x5041_4952)) {
                    Some((s, g)) => (grid, s, g),
                    None => continue,
                }
            }
        };
        let out = plan(&grid, start, goal, &bfs)?.run_to_end();
        if out.found {
            return Ok(DrawnMap {
                grid,
                start,
                goal,
                redraws: attempt,
                bfs: out,
                seed,
            });
        }
    }
    let (free, connected) = match config.options.neighborhood {
        crate::grid::Neighborhood::Four => ("4-connected", "40"),
        crate::grid::Neighborhood::Eight => ("8-connected", "59"),
    };
    let what = match config.pairs {
        Pairs::Corners => "the corners",
        Pairs::Random => "far-apart start and goal cells",
    };
    Err(Error::Parameter(format!(
        "stopped: {attempts} maps in a row at obstacle rate {rate} (map {index}) had no path between {what}. \
         Above about {connected} % obstacles the free cells of a {free} grid stop forming one \
         large connected region (percolation), so connected endpoints become rare; lower the rate"
    )))
}

/// Start and goal uniform among free cells, at Manhattan distance ≥ (W + H) / 2
/// (rejection sampling, uniform over such pairs); `None` after 100 000 tries.
fn random_pair(grid: &Grid, seed: u64) -> Option<(Point, Point)> {
    let free: Vec<u32> = (0..grid.len() as u32)
        .filter(|&c| !grid.is_blocked(c))
        .collect();
    if free.len() < 2 {
        return None;
    }
    let min = (grid.width() + grid.height()) / 2;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..100_000 {
        let s = grid.point(free[rng.random_range(0..free.len() as u32) as usize]);
        let g = grid.point(free[rng.random_range(0..free.len() as u32) as usize]);
        if s.x.abs_diff(g.x) + s.y.abs_diff(g.y) >= min {
            return Some((s, g));
        }
    }
    None
}
