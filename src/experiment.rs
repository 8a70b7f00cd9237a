//! The paper's experiment (§V), reproducible and runnable in chunks.
//!
//! For each obstacle rate, `maps` seeded random `size × size` maps are drawn, each with a
//! start and goal that BFS connects (a map where BFS cannot reach the goal is drawn
//! again, and the redraws are counted). Every algorithm searches every map; the rows
//! report success rate, expansions, time per search and the deviation
//! (L − L_BFS) / L_BFS of the path length from the BFS optimum.
//!
//! The runner does one map per [`Experiment::step`], so a page can run it a map at a
//! time without freezing, and it never reads a clock itself: the caller passes one
//! (microseconds, e.g. `Instant` natively, `performance.now()` in a browser). Each
//! search is timed as a batch: it is repeated until the batch has lasted at least
//! [`ExperimentConfig::min_batch_us`], and the time per search is the batch time
//! divided by the repetitions, so a coarse browser timer still gives a fair mean.
//! [`ExperimentConfig::batches`] such batches are timed and the fastest kept, so that a
//! search the operating system interrupted does not count (interruptions only ever add
//! time). Algorithms take turns on each map, so a machine's load changes hit them alike.
//!
//! Everything but the times depends only on the configuration: the same seed gives the
//! same maps, expansions, deviations and success rates natively and in wasm.
//!
//! ```
//! use cosine_astar::experiment::{Experiment, ExperimentConfig};
//! let config = ExperimentConfig { size: 20, rates: vec![0.2], maps: 3, ..ExperimentConfig::default() };
//! let mut run = Experiment::new(config).unwrap();
//! while run.step(None).unwrap().is_some() {}
//! let report = run.report();
//! let bfs = report.rows.iter().find(|r| r.algorithm == "bfs").unwrap();
//! assert_eq!(bfs.success_rate, 1.0);
//! assert_eq!(bfs.mean_deviation, Some(0.0));
//! ```

use std::fmt::Write as _;
use std::str::FromStr;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::grid::{Grid, Point};
use crate::planner::{plan, Algorithm, PlannerOptions};
use crate::search::{FilterMode, Outcome};

/// How start and goal are placed on each map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Pairs {
    /// Start (0, 0), goal (W − 1, H − 1), as the paper appears to use. On a square map
    /// every AE then lies within 45° of SE, so the 60° filter can never fire.
    #[default]
    Corners,
    /// Start and goal drawn uniformly among the free cells of the map, redrawn until
    /// their Manhattan distance is at least `(W + H) / 2` (integer division; 80 on
    /// 80×80, about half the largest possible distance, 158).
    Random,
}

impl Pairs {
    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Pairs::Corners => "corners",
            Pairs::Random => "random",
        }
    }
}

impl FromStr for Pairs {
    type Err = Error;
    fn from_str(s: &str) -> Result<Pairs> {
        match s {
            "corners" => Ok(Pairs::Corners),
            "random" => Ok(Pairs::Random),
            _ => Err(Error::Parameter(format!(
                "pairs must be corners or random, got {s:?}"
            ))),
        }
    }
}

/// An algorithm as the experiment names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ExpAlgorithm {
    /// Breadth-first search (the reference).
    Bfs,
    /// Dijkstra's algorithm.
    Dijkstra,
    /// Plain A\*.
    Astar,
    /// A\* with the cross-product tie-breaker.
    CpAstar,
    /// Improved A\*, the paper's strict filter (incomplete).
    ImprovedStrict,
    /// Improved A\*, filtered cells deferred (complete).
    ImprovedDeferred,
    /// Improved A\* with the cosine term but no filter.
    ImprovedOff,
    /// Ant colony optimisation.
    Aco,
}

impl ExpAlgorithm {
    /// Every algorithm the experiment knows.
    pub const ALL: &'static [ExpAlgorithm] = &[
        ExpAlgorithm::Bfs,
        ExpAlgorithm::Dijkstra,
        ExpAlgorithm::Astar,
        ExpAlgorithm::CpAstar,
        ExpAlgorithm::ImprovedStrict,
        ExpAlgorithm::ImprovedDeferred,
        ExpAlgorithm::ImprovedOff,
        ExpAlgorithm::Aco,
    ];

    /// The paper's line-up, in the order of the tables.
    pub const DEFAULT: [ExpAlgorithm; 6] = [
        ExpAlgorithm::Bfs,
        ExpAlgorithm::Astar,
        ExpAlgorithm::CpAstar,
        ExpAlgorithm::ImprovedStrict,
        ExpAlgorithm::ImprovedDeferred,
        ExpAlgorithm::Aco,
    ];

    /// The name used on the command line and in JSON rows.
    pub fn name(self) -> &'static str {
        match self {
            ExpAlgorithm::Bfs => "bfs",
            ExpAlgorithm::Dijkstra => "dijkstra",
            ExpAlgorithm::Astar => "astar",
            ExpAlgorithm::CpAstar => "cp-astar",
            ExpAlgorithm::ImprovedStrict => "improved-strict",
            ExpAlgorithm::ImprovedDeferred => "improved-deferred",
            ExpAlgorithm::ImprovedOff => "improved-off",
            ExpAlgorithm::Aco => "aco",
        }
    }

    /// Whether ω and c_min change this algorithm (so a sweep varies it).
    pub fn is_improved(self) -> bool {
        matches!(
            self,
            ExpAlgorithm::ImprovedStrict
                | ExpAlgorithm::ImprovedDeferred
                | ExpAlgorithm::ImprovedOff
        )
    }

    /// The planner options for this algorithm, the rest taken from `base`.
    pub fn options(self, base: &PlannerOptions) -> PlannerOptions {
        let (algorithm, filter) = match self {
            ExpAlgorithm::Bfs => (Algorithm::Bfs, base.filter),
            ExpAlgorithm::Dijkstra => (Algorithm::Dijkstra, base.filter),
            ExpAlgorithm::Astar => (Algorithm::Astar, base.filter),
            ExpAlgorithm::CpAstar => (Algorithm::CpAstar, base.filter),
            ExpAlgorithm::ImprovedStrict => (Algorithm::Improved, FilterMode::Strict),
            ExpAlgorithm::ImprovedDeferred => (Algorithm::Improved, FilterMode::Deferred),
            ExpAlgorithm::ImprovedOff => (Algorithm::Improved, FilterMode::Off),
            ExpAlgorithm::Aco => (Algorithm::Aco, base.filter),
        };
        PlannerOptions {
            algorithm,
            filter,
            cosine: true,
            ..*base
        }
    }
}

impl FromStr for ExpAlgorithm {
    type Err = Error;
    /// Parses a name; `improved` means `improved-strict`, the paper's.
    fn from_str(s: &str) -> Result<ExpAlgorithm> {
        if s == "improved" {
            return Ok(ExpAlgorithm::ImprovedStrict);
        }
        crate::planner::parse_name(s, "algorithm", ExpAlgorithm::ALL, |a| a.name())
    }
}

/// The parameter a sweep varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SweepParam {
    /// ω of H₁ = H − ω·cos θ.
    Omega,
    /// c_min of the filter.
    MinCos,
}

impl SweepParam {
    /// The name used on the command line (`omega`, `min-cos`).
    pub fn name(self) -> &'static str {
        match self {
            SweepParam::Omega => "omega",
            SweepParam::MinCos => "min-cos",
        }
    }

    /// The values swept when none are given. With corners on a square map cos θ ≥
    /// cos 45° ≈ 0.707 everywhere, so c_min below that never filters anything.
    pub fn default_values(self) -> Vec<f64> {
        match self {
            SweepParam::Omega => vec![0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0],
            SweepParam::MinCos => vec![0.0, 0.5, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95],
        }
    }
}

impl FromStr for SweepParam {
    type Err = Error;
    fn from_str(s: &str) -> Result<SweepParam> {
        match s {
            "omega" => Ok(SweepParam::Omega),
            "min-cos" => Ok(SweepParam::MinCos),
            _ => Err(Error::Parameter(format!(
                "sweep must be omega or min-cos, got {s:?}"
            ))),
        }
    }
}

/// A sweep: the improved variants are run once per value of one parameter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Sweep {
    /// What is varied.
    pub param: SweepParam,
    /// Its values.
    pub values: Vec<f64>,
}

/// Everything that defines an experiment. The defaults are the paper's §V.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, rename_all = "camelCase", deny_unknown_fields)]
pub struct ExperimentConfig {
    /// Side of the square maps (2..=4096; 80 by default).
    pub size: u32,
    /// Obstacle rates, each in [0, 1) (10 % to 35 % in steps of 5 by default).
    pub rates: Vec<f64>,
    /// Maps per rate (1..=1 000 000; 100 by default).
    pub maps: u32,
    /// Seed of every map. ACO on a map is seeded with a mix of the map's seed and
    /// `options.aco.seed`, so the default `options.aco.seed` (1) needs no change.
    pub seed: u64,
    /// Start and goal placement.
    pub pairs: Pairs,
    /// The algorithms, in the order of the rows. BFS always runs as the reference;
    /// it gets a row only when listed.
    pub algorithms: Vec<ExpAlgorithm>,
    /// Options shared by all algorithms: neighbourhood, tie-break, ω, c_min, ACO.
    /// `algorithm` and `filter` are set per row.
    pub options: PlannerOptions,
    /// Vary ω or c_min over the improved variants.
    pub sweep: Option<Sweep>,
    /// Each search is repeated until its batch lasts this long (µs, ≥ 0; 2000 by default).
    pub min_batch_us: f64,
    /// The most repetitions of one search in a batch (≥ 1; 1000 by default).
    pub max_repeats: u32,
    /// What the caller's clock measures, named in [`describe`](Self::describe)
    /// ("wall clock" by default; the CLI uses "thread CPU time").
    pub clock: String,
    /// Batches timed per search, the fastest kept (≥ 1; 3 by default). A search that
    /// alone lasts longer than [`LONG_SEARCH_US`] is timed once.
    pub batches: u32,
}

/// A search at least this long (µs) is timed in one batch of one: interruptions are
/// small beside it, and repeating ACO would triple the experiment's running time.
pub const LONG_SEARCH_US: f64 = 10_000.0;

impl Default for ExperimentConfig {
    fn default() -> Self {
        ExperimentConfig {
            size: 80,
            rates: vec![0.10, 0.15, 0.20, 0.25, 0.30, 0.35],
            maps: 100,
            seed: 1,
            pairs: Pairs::Corners,
            algorithms: ExpAlgorithm::DEFAULT.to_vec(),
            options: PlannerOptions::default(),
            sweep: None,
            min_batch_us: 1000.0,
            max_repeats: 1000,
            batches: 3,
            clock: "wall clock".into(),
        }
    }
}

/// The most times a map is drawn again before the experiment gives up.
pub const MAX_REDRAWS: u32 = 1000;

impl ExperimentConfig {
    /// Checks every field; the message names the first bad one.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::Parameter(m));
        if !(2..=crate::grid::MAX_SIDE).contains(&self.size) {
            return bad(format!(
                "size must be in 2..={}, got {}",
                crate::grid::MAX_SIDE,
                self.size
            ));
        }
        if self.rates.is_empty() {
            return bad("give at least one obstacle rate".into());
        }
        if let Some(r) = self.rates.iter().find(|r| !(0.0..1.0).contains(*r)) {
            return bad(format!("obstacle rates must be in [0, 1), got {r}"));
        }
        if !(1..=1_000_000).contains(&self.maps) {
            return bad(format!("maps must be in 1..=1000000, got {}", self.maps));
        }
        if self.algorithms.is_empty() {
            return bad("give at least one algorithm".into());
        }
        if !(self.min_batch_us.is_finite() && self.min_batch_us >= 0.0) {
            return bad(format!(
                "min batch time must be a finite number ≥ 0, got {}",
                self.min_batch_us
            ));
        }
        if self.max_repeats == 0 {
            return bad("max repeats must be at least 1".into());
        }
        if self.batches == 0 {
            return bad("batches must be at least 1".into());
        }
        if let Some(sweep) = &self.sweep {
            if sweep.values.is_empty() {
                return bad(format!("give at least one {} value", sweep.param.name()));
            }
        }
        for v in self.variants() {
            v.options.validate()?;
        }
        Ok(())
    }

    /// One row per variant: each algorithm once, or, in a sweep, each improved variant
    /// once per value.
    pub fn variants(&self) -> Vec<Variant> {
        let mut out = Vec::new();
        for &algorithm in &self.algorithms {
            let options = algorithm.options(&self.options);
            match &self.sweep {
                Some(sweep) if algorithm.is_improved() => {
                    for &value in &sweep.values {
                        let mut options = options;
                        match sweep.param {
                            SweepParam::Omega => options.omega = value,
                            SweepParam::MinCos => options.min_cos = value,
                        }
                        out.push(Variant {
                            algorithm,
                            options,
                            param: Some(value),
                        });
                    }
                }
                _ => out.push(Variant {
                    algorithm,
                    options,
                    param: None,
                }),
            }
        }
        out
    }

    /// A line naming everything a reader needs to reproduce a table, the tie-break first.
    pub fn describe(&self) -> String {
        let o = &self.options;
        let a = &o.aco;
        format!(
            "tie-break {}; {}×{} maps, {}-connected, H {}, pairs {}, {} maps per rate, seed {}; \
             improved: ω {}, c_min {}; ACO: {} ants × {} iterations, α {}, β {}, ρ {}, Q {}; \
             times ({}): fastest of {} batches of ≥ {} µs",
            o.tie.name(),
            self.size,
            self.size,
            u8::from(o.neighborhood),
            o.heuristic().name(),
            self.pairs.name(),
            self.maps,
            self.seed,
            o.omega,
            o.min_cos,
            a.ants,
            a.iterations,
            a.alpha,
            a.beta,
            a.rho,
            a.q,
            self.clock,
            self.batches,
            self.min_batch_us
        )
    }
}

/// One row of an experiment: an algorithm with its options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// Which algorithm.
    pub algorithm: ExpAlgorithm,
    /// Its full options.
    pub options: PlannerOptions,
    /// The swept parameter's value, in a sweep.
    pub param: Option<f64>,
}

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
fn mix(mut z: u64) -> u64 {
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
    let n = config.size;
    let bfs = PlannerOptions {
        algorithm: Algorithm::Bfs,
        ..config.options
    };
    for attempt in 0..=MAX_REDRAWS {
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
    Err(Error::Parameter(format!(
        "no map with a reachable goal in {} draws at obstacle rate {rate}; lower the rate",
        MAX_REDRAWS + 1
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

/// What one algorithm did on one map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SearchResult {
    /// The path cost, if found.
    pub length: Option<f64>,
    /// Cells expanded (ACO: ant moves).
    pub expanded: u64,
    /// Cells the cosine filter rejected.
    pub filtered: u64,
    /// Time per search in µs (batch time / repetitions), when a clock was given.
    pub time_us: Option<f64>,
    /// Searches in the timed batch.
    pub repeats: u32,
}

/// What one [`Experiment::step`] did.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct UnitResult {
    /// Index into the rates.
    pub rate_index: usize,
    /// The rate.
    pub rate: f64,
    /// The map's index within its rate.
    pub map_index: u32,
    /// Maps rejected before this one.
    pub redraws: u32,
    /// The start.
    pub start: Point,
    /// The goal.
    pub goal: Point,
    /// The BFS path cost.
    pub bfs_length: f64,
    /// One per variant, in row order.
    pub results: Vec<SearchResult>,
}

#[derive(Debug, Clone, Copy, Default)]
struct Acc {
    maps: u32,
    found: u32,
    expanded: u64,
    max_expanded: u64,
    filtered: u64,
    fired: u32,
    time_us: f64,
    timed: u32,
    dev_sum: f64,
    dev_max: f64,
    dev_n: u32,
}

/// One row of a report. It serialises to exactly the keys of the issue, plus `omega` or
/// `min_cos` in a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// Obstacle rate.
    pub rate: f64,
    /// Algorithm name (`bfs`, `astar`, `cp-astar`, `improved-strict`, …).
    pub algorithm: String,
    /// Maps searched.
    pub maps: u32,
    /// Share of maps where a path was found (every map has one).
    pub success_rate: f64,
    /// Mean cells expanded, over all maps (ACO: ant moves).
    pub mean_expanded: f64,
    /// Most cells expanded on one map.
    pub max_expanded: u64,
    /// Mean time per search in µs; `None` when untimed.
    pub mean_time_us: Option<f64>,
    /// Mean (L − L_BFS) / L_BFS over maps where both found a path.
    pub mean_deviation: Option<f64>,
    /// Largest such deviation.
    pub max_deviation: Option<f64>,
    /// mean_time_us / A\*'s at the same rate; `None` without A\* or times.
    pub time_ratio_vs_astar: Option<f64>,
    /// Mean cells rejected by the cosine filter.
    pub mean_filtered: f64,
    /// ω of this row, in an ω sweep.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega: Option<f64>,
    /// c_min of this row, in a c_min sweep.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min_cos: Option<f64>,
}

/// What a row does not carry but a reader of the filter question needs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RowDetail {
    /// Maps on which the filter rejected at least one cell.
    pub filter_fired_maps: u32,
    /// Maps on which a path was found.
    pub found: u32,
}

/// Per obstacle rate.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RateSummary {
    /// The rate.
    pub rate: f64,
    /// Maps done.
    pub maps: u32,
    /// Maps drawn again because BFS could not reach the goal.
    pub redraws: u64,
}

/// The result of an experiment (complete once every step is done).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Report {
    /// [`ExperimentConfig::describe`]: the tie-break and everything else.
    pub description: String,
    /// One per rate and variant, rate-major.
    pub rows: Vec<Row>,
    /// In the order of `rows`.
    pub details: Vec<RowDetail>,
    /// One per rate.
    pub rates: Vec<RateSummary>,
}

/// A running experiment: call [`step`](Self::step) until it returns `None`.
#[derive(Debug, Clone)]
pub struct Experiment {
    config: ExperimentConfig,
    variants: Vec<Variant>,
    next: usize,
    acc: Vec<Acc>,
    redraws: Vec<u64>,
}

impl Experiment {
    /// Checks the configuration and prepares the run.
    pub fn new(config: ExperimentConfig) -> Result<Experiment> {
        config.validate()?;
        let variants = config.variants();
        let acc = vec![Acc::default(); variants.len() * config.rates.len()];
        let redraws = vec![0; config.rates.len()];
        Ok(Experiment {
            config,
            variants,
            next: 0,
            acc,
            redraws,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &ExperimentConfig {
        &self.config
    }

    /// The rows' variants.
    pub fn variants(&self) -> &[Variant] {
        &self.variants
    }

    /// Work units (maps) in all: rates × maps.
    pub fn total(&self) -> usize {
        self.config.rates.len() * self.config.maps as usize
    }

    /// Work units done.
    pub fn done(&self) -> usize {
        self.next
    }

    /// Whether every unit is done.
    pub fn is_finished(&self) -> bool {
        self.next >= self.total()
    }

    /// Draws the next map and runs every variant on it; `None` once finished.
    ///
    /// `clock` returns microseconds from any fixed origin; without it nothing is
    /// timed and each search runs once.
    pub fn step(
        &mut self,
        clock: Option<&mut (dyn FnMut() -> f64 + '_)>,
    ) -> Result<Option<UnitResult>> {
        if self.is_finished() {
            return Ok(None);
        }
        let maps = self.config.maps as usize;
        let (rate_index, map_index) = (self.next / maps, (self.next % maps) as u32);
        let rate = self.config.rates[rate_index];
        let drawn = draw_map(&self.config, rate, map_index)?;
        let bfs_length = drawn.bfs.length.unwrap_or(f64::NAN);
        let mut clock = clock;
        let mut results = Vec::with_capacity(self.variants.len());
        for (v, variant) in self.variants.iter().enumerate() {
            let mut options = variant.options;
            options.aco.seed = mix(options.aco.seed ^ drawn.seed);
            let r = run_search(&drawn, &options, clock.as_deref_mut(), &self.config)?;
            let acc = &mut self.acc[rate_index * self.variants.len() + v];
            acc.maps += 1;
            acc.expanded += r.expanded;
            acc.max_expanded = acc.max_expanded.max(r.expanded);
            acc.filtered += r.filtered;
            acc.fired += (r.filtered > 0) as u32;
            if let Some(t) = r.time_us {
                acc.time_us += t;
                acc.timed += 1;
            }
            if let Some(l) = r.length {
                acc.found += 1;
                let dev = (l - bfs_length) / bfs_length.max(f64::MIN_POSITIVE);
                let dev = if l == bfs_length { 0.0 } else { dev };
                acc.dev_sum += dev;
                acc.dev_max = if acc.dev_n == 0 {
                    dev
                } else {
                    acc.dev_max.max(dev)
                };
                acc.dev_n += 1;
            }
            results.push(r);
        }
        self.redraws[rate_index] += drawn.redraws as u64;
        self.next += 1;
        Ok(Some(UnitResult {
            rate_index,
            rate,
            map_index,
            redraws: drawn.redraws,
            start: drawn.start,
            goal: drawn.goal,
            bfs_length,
            results,
        }))
    }

    /// Runs every remaining unit, calling `progress(done, total)` after each.
    pub fn run(
        &mut self,
        mut clock: Option<&mut (dyn FnMut() -> f64 + '_)>,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<Report> {
        while self.step(clock.as_deref_mut())?.is_some() {
            progress(self.done(), self.total());
        }
        Ok(self.report())
    }

    /// The rows so far (all of them once finished).
    pub fn report(&self) -> Report {
        let nv = self.variants.len();
        let mut rows = Vec::new();
        let mut details = Vec::new();
        let mut rates = Vec::new();
        for (ri, &rate) in self.config.rates.iter().enumerate() {
            let accs = &self.acc[ri * nv..(ri + 1) * nv];
            let mean_time = |a: &Acc| (a.timed > 0).then(|| a.time_us / a.timed as f64);
            let astar = self
                .variants
                .iter()
                .position(|v| v.algorithm == ExpAlgorithm::Astar)
                .and_then(|i| mean_time(&accs[i]));
            for (variant, a) in self.variants.iter().zip(accs) {
                let per_map = |x: f64| if a.maps > 0 { x / a.maps as f64 } else { 0.0 };
                let t = mean_time(a);
                let param = |p: SweepParam| {
                    self.config
                        .sweep
                        .as_ref()
                        .filter(|s| s.param == p)
                        .and(variant.param)
                };
                rows.push(Row {
                    rate,
                    algorithm: variant.algorithm.name().to_string(),
                    maps: a.maps,
                    success_rate: per_map(a.found as f64),
                    mean_expanded: per_map(a.expanded as f64),
                    max_expanded: a.max_expanded,
                    mean_time_us: t,
                    mean_deviation: (a.dev_n > 0).then(|| a.dev_sum / a.dev_n as f64),
                    max_deviation: (a.dev_n > 0).then_some(a.dev_max),
                    time_ratio_vs_astar: match (t, astar) {
                        (Some(t), Some(base)) if base > 0.0 => Some(t / base),
                        _ => None,
                    },
                    mean_filtered: per_map(a.filtered as f64),
                    omega: param(SweepParam::Omega),
                    min_cos: param(SweepParam::MinCos),
                });
                details.push(RowDetail {
                    filter_fired_maps: a.fired,
                    found: a.found,
                });
            }
            rates.push(RateSummary {
                rate,
                maps: accs.first().map_or(0, |a| a.maps),
                redraws: self.redraws[ri],
            });
        }
        Report {
            description: self.config.describe(),
            rows,
            details,
            rates,
        }
    }
}

/// Runs one search, timed as a batch when a clock is given.
fn run_search(
    map: &DrawnMap,
    options: &PlannerOptions,
    clock: Option<&mut (dyn FnMut() -> f64 + '_)>,
    config: &ExperimentConfig,
) -> Result<SearchResult> {
    let once = || Ok::<_, Error>(plan(&map.grid, map.start, map.goal, options)?.run_to_end());
    let Some(clock) = clock else {
        let out = once()?;
        return Ok(SearchResult {
            length: out.length,
            expanded: out.counters.expanded,
            filtered: out.counters.filtered,
            time_us: None,
            repeats: 1,
        });
    };
    // One batch: repeat until it lasts min_batch_us; (last outcome, µs per search, repeats).
    let mut batch = || -> Result<(Outcome, f64, u32)> {
        let t0 = clock();
        let mut repeats = 0u32;
        loop {
            let out = once()?;
            repeats += 1;
            let elapsed = clock() - t0;
            if elapsed >= config.min_batch_us || repeats >= config.max_repeats {
                return Ok((out, elapsed / repeats as f64, repeats));
            }
        }
    };
    let (out, mut best, mut repeats) = batch()?;
    for _ in 1..config.batches {
        if best >= LONG_SEARCH_US {
            break;
        }
        let (_, t, r) = batch()?;
        best = best.min(t);
        repeats += r;
    }
    let time_us = Some(best);
    Ok(SearchResult {
        length: out.length,
        expanded: out.counters.expanded,
        filtered: out.counters.filtered,
        time_us,
        repeats,
    })
}

/// The columns of [`Report::to_csv`], the JSON keys in order.
pub const CSV_COLUMNS: [&str; 11] = [
    "rate",
    "algorithm",
    "maps",
    "success_rate",
    "mean_expanded",
    "max_expanded",
    "mean_time_us",
    "mean_deviation",
    "max_deviation",
    "time_ratio_vs_astar",
    "mean_filtered",
];

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

impl Report {
    /// The sweep parameter's JSON key, if the rows carry one.
    fn sweep_key(&self) -> Option<&'static str> {
        if self.rows.iter().any(|r| r.omega.is_some()) {
            Some("omega")
        } else if self.rows.iter().any(|r| r.min_cos.is_some()) {
            Some("min_cos")
        } else {
            None
        }
    }

    /// Comma-separated values with a header of the JSON keys (and the swept
    /// parameter first in a sweep); empty cells for missing values.
    pub fn to_csv(&self) -> String {
        let key = self.sweep_key();
        let mut s = String::new();
        if let Some(k) = key {
            s += k;
            s += ",";
        }
        s += &CSV_COLUMNS.join(",");
        s += "\n";
        for r in &self.rows {
            if key.is_some() {
                s += &opt(r.omega.or(r.min_cos));
                s += ",";
            }
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{},{},{}",
                r.rate,
                r.algorithm,
                r.maps,
                r.success_rate,
                r.mean_expanded,
                r.max_expanded,
                opt(r.mean_time_us),
                opt(r.mean_deviation),
                opt(r.max_deviation),
                opt(r.time_ratio_vs_astar),
                r.mean_filtered
            );
        }
        s
    }

    /// A table for people: the description, then one line per row. Deviations are in
    /// percent; "fired" is the share of maps where the filter rejected a cell.
    pub fn to_table(&self) -> String {
        let key = self.sweep_key();
        let mut s = String::new();
        let _ = writeln!(s, "# {}", self.description);
        let redraws: Vec<String> = self
            .rates
            .iter()
            .map(|r| format!("{:.0}%: {}", r.rate * 100.0, r.redraws))
            .collect();
        let _ = writeln!(
            s,
            "# maps redrawn (goal unreachable): {}",
            redraws.join(", ")
        );
        let pcol = key.map_or(String::new(), |k| format!("{k:>8} "));
        let _ = writeln!(
            s,
            "{:>5} {:<18} {pcol}{:>5} {:>8} {:>9} {:>7} {:>10} {:>8} {:>10} {:>10} {:>9} {:>6}",
            "rate",
            "algorithm",
            "maps",
            "success",
            "mean exp",
            "max exp",
            "mean µs",
            "vs A*",
            "mean dev%",
            "max dev%",
            "filtered",
            "fired"
        );
        let f = |v: Option<f64>, scale: f64, digits: usize| {
            v.map_or("-".to_string(), |x| format!("{:.*}", digits, x * scale))
        };
        for (r, d) in self.rows.iter().zip(&self.details) {
            let p = match key {
                Some(_) => format!("{:>8} ", f(r.omega.or(r.min_cos), 1.0, 2)),
                None => String::new(),
            };
            let _ = writeln!(
                s,
                "{:>5} {:<18} {p}{:>5} {:>8.3} {:>9.1} {:>7} {:>10} {:>8} {:>10} {:>10} {:>9.1} {:>5.0}%",
                format!("{:.0}%", r.rate * 100.0),
                r.algorithm,
                r.maps,
                r.success_rate,
                r.mean_expanded,
                r.max_expanded,
                f(r.mean_time_us, 1.0, 1),
                f(r.time_ratio_vs_astar, 1.0, 3),
                f(r.mean_deviation, 100.0, 4),
                f(r.max_deviation, 100.0, 3),
                r.mean_filtered,
                if r.maps > 0 {
                    100.0 * d.filter_fired_maps as f64 / r.maps as f64
                } else {
                    0.0
                }
            );
        }
        s
    }
}
