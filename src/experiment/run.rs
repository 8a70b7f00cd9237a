//! Running an experiment a map at a time, each search timed as a batch.

use serde::Serialize;

use super::config::{ExperimentConfig, Variant};
use super::maps::{draw_map_within, mix, DrawnMap, EARLY_GIVE_UP, MAX_REDRAWS};
use super::report::Report;
use crate::error::Result;
use crate::grid::Point;
use crate::planner::{plan, PlannerOptions};
use crate::search::Outcome;
use crate::search::StepSearch;

/// A search at least this long (µs) is timed in one batch of one: interruptions are
/// small beside it, and repeating ACO would triple the experiment's running time.
pub const LONG_SEARCH_US: f64 = 10_000.0;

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

/// Running sums of one row.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Acc {
    pub(super) maps: u32,
    pub(super) found: u32,
    pub(super) expanded: u64,
    pub(super) max_expanded: u64,
    pub(super) filtered: u64,
    pub(super) fired: u32,
    pub(super) time_us: f64,
    pub(super) timed: u32,
    pub(super) dev_sum: f64,
    pub(super) dev_max: f64,
    pub(super) dev_n: u32,
}

/// A running experiment: call [`step`](Self::step) until it returns `None`.
#[derive(Debug, Clone)]
pub struct Experiment {
    pub(super) config: ExperimentConfig,
    pub(super) variants: Vec<Variant>,
    pub(super) next: usize,
    pub(super) acc: Vec<Acc>,
    pub(super) redraws: Vec<u64>,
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
        // The first map of a rate gives up early: if it takes EARLY_GIVE_UP draws, the
        // rate is past the point where start and goal are connected often enough.
        let attempts = if map_index == 0 {
            EARLY_GIVE_UP
        } else {
            MAX_REDRAWS
        };
        let drawn = draw_map_within(&self.config, rate, map_index, attempts)?;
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
}

/// Runs one search, timed as a batch when a clock is given.
fn run_search(
    map: &DrawnMap,
    options: &PlannerOptions,
    clock: Option<&mut (dyn FnMut() -> f64 + '_)>,
    config: &ExperimentConfig,
) -> Result<SearchResult> {
    // One search, planned once and restarted for each repetition (a restart costs what
    // the last search touched and gives exactly a new search's run).
    let mut search = plan(&map.grid, map.start, map.goal, options)?;
    let mut planned = true;
    let mut once = || -> Result<Outcome> {
        if !planned {
            search.restart(map.start, map.goal)?;
        }
        planned = false;
        Ok(search.run_to_end())
    };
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
