//! What defines an experiment: its configuration, checked, and the rows it produces.

use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::planner::{Algorithm, PlannerOptions};
use crate::search::FilterMode;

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

/// An algorithm as the experiment names it: a planner, and for improved A\* which filter
/// (the experiment compares the three). Its name is the planner's (`astar`), or
/// `improved-` and the filter's (`improved-strict`); `improved` alone is the paper's,
/// `improved-strict`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "&'static str", try_from = "String")]
pub struct ExpAlgorithm {
    algorithm: Algorithm,
    /// The filter, for improved A\* only.
    filter: Option<FilterMode>,
}

impl ExpAlgorithm {
    const fn planner(algorithm: Algorithm) -> Self {
        ExpAlgorithm {
            algorithm,
            filter: None,
        }
    }
    const fn improved(filter: FilterMode) -> Self {
        ExpAlgorithm {
            algorithm: Algorithm::Improved,
            filter: Some(filter),
        }
    }

    /// Breadth-first search (the reference).
    pub const BFS: Self = Self::planner(Algorithm::Bfs);
    /// Dijkstra's algorithm.
    pub const DIJKSTRA: Self = Self::planner(Algorithm::Dijkstra);
    /// Plain A\*.
    pub const ASTAR: Self = Self::planner(Algorithm::Astar);
    /// A\* with the cross-product tie-breaker.
    pub const CP_ASTAR: Self = Self::planner(Algorithm::CpAstar);
    /// Improved A\*, the paper's strict filter (incomplete).
    pub const IMPROVED_STRICT: Self = Self::improved(FilterMode::Strict);
    /// Improved A\*, filtered cells deferred (complete).
    pub const IMPROVED_DEFERRED: Self = Self::improved(FilterMode::Deferred);
    /// Improved A\* with the cosine term but no filter.
    pub const IMPROVED_OFF: Self = Self::improved(FilterMode::Off);
    /// Ant colony optimisation.
    pub const ACO: Self = Self::planner(Algorithm::Aco);

    /// Every algorithm the experiment knows (every planner but the MILP, whose solves
    /// take seconds a map; improved A\* once per filter).
    pub const ALL: &'static [ExpAlgorithm] = &[
        Self::BFS,
        Self::DIJKSTRA,
        Self::ASTAR,
        Self::CP_ASTAR,
        Self::IMPROVED_STRICT,
        Self::IMPROVED_DEFERRED,
        Self::IMPROVED_OFF,
        Self::ACO,
    ];

    /// The paper's line-up, in the order of the tables.
    pub const DEFAULT: [ExpAlgorithm; 6] = [
        Self::BFS,
        Self::ASTAR,
        Self::CP_ASTAR,
        Self::IMPROVED_STRICT,
        Self::IMPROVED_DEFERRED,
        Self::ACO,
    ];

    /// The planner it runs.
    pub fn algorithm(self) -> Algorithm {
        self.algorithm
    }

    /// The name used on the command line and in JSON rows.
    pub fn name(self) -> &'static str {
        match self.filter {
            None => self.algorithm.name(),
            Some(FilterMode::Strict) => "improved-strict",
            Some(FilterMode::Deferred) => "improved-deferred",
            Some(FilterMode::Off) => "improved-off",
        }
    }

    /// Whether ω and c_min change this algorithm (so a sweep varies it).
    pub fn is_improved(self) -> bool {
        self.algorithm == Algorithm::Improved
    }

    /// The planner options for this algorithm, the rest taken from `base`.
    pub fn options(self, base: &PlannerOptions) -> PlannerOptions {
        PlannerOptions {
            algorithm: self.algorithm,
            filter: self.filter.unwrap_or(base.filter),
            cosine: true,
            ..*base
        }
    }
}

impl From<ExpAlgorithm> for &'static str {
    fn from(a: ExpAlgorithm) -> &'static str {
        a.name()
    }
}

impl TryFrom<String> for ExpAlgorithm {
    type Error = Error;
    fn try_from(s: String) -> Result<ExpAlgorithm> {
        s.parse()
    }
}

impl FromStr for ExpAlgorithm {
    type Err = Error;
    /// Parses a name; `improved` means `improved-strict`, the paper's.
    fn from_str(s: &str) -> Result<ExpAlgorithm> {
        if s == "improved" {
            return Ok(ExpAlgorithm::IMPROVED_STRICT);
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
    /// Obstacle rates, each in [0, 1), at most [`MAX_LIST`] of them (10 % to 35 % in
    /// steps of 5 by default).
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
    /// Each search is repeated until its batch lasts this long (µs, 0..=1 000 000; 1000
    /// by default).
    pub min_batch_us: f64,
    /// The most repetitions of one search in a batch (1..=1 000 000; 1000 by default).
    pub max_repeats: u32,
    /// What the caller's clock measures, named in [`describe`](Self::describe)
    /// ("wall clock" by default; the CLI uses "thread CPU time").
    pub clock: String,
    /// Batches timed per search, the fastest kept (1..=100; 3 by default). A search that
    /// alone lasts longer than [`LONG_SEARCH_US`](super::LONG_SEARCH_US) is timed once.
    pub batches: u32,
}

/// The most obstacle rates, algorithms or swept values of one experiment.
pub const MAX_LIST: usize = 100;

/// The longest batch asked for, in µs (one second).
pub const MAX_BATCH_US: f64 = 1_000_000.0;

/// The most batches timed per search.
pub const MAX_BATCHES: u32 = 100;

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
        if self.rates.len() > MAX_LIST {
            return bad(format!(
                "at most {MAX_LIST} obstacle rates, got {}",
                self.rates.len()
            ));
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
        if self.algorithms.len() > MAX_LIST {
            return bad(format!(
                "at most {MAX_LIST} algorithms, got {}",
                self.algorithms.len()
            ));
        }
        if !(0.0..=MAX_BATCH_US).contains(&self.min_batch_us) {
            return bad(format!(
                "min batch time must be in 0..={MAX_BATCH_US} µs, got {}",
                self.min_batch_us
            ));
        }
        if !(1..=1_000_000).contains(&self.max_repeats) {
            return bad(format!(
                "max repeats must be in 1..=1000000, got {}",
                self.max_repeats
            ));
        }
        if !(1..=MAX_BATCHES).contains(&self.batches) {
            return bad(format!(
                "batches must be in 1..={MAX_BATCHES}, got {}",
                self.batches
            ));
        }
        if let Some(sweep) = &self.sweep {
            if sweep.values.is_empty() {
                return bad(format!("give at least one {} value", sweep.param.name()));
            }
            if sweep.values.len() > MAX_LIST {
                return bad(format!(
                    "at most {MAX_LIST} {} values, got {}",
                    sweep.param.name(),
                    sweep.values.len()
                ));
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
