//! The paper's experiment (§V), reproducible and runnable in chunks.
//!
//! For each obstacle rate, `maps` seeded random `size × size` maps are drawn, each with a
//! start and goal that BFS connects (a map where BFS cannot reach the goal is drawn
//! again, and the redraws are counted; the run stops with a message naming percolation
//! when the first map of a rate needs [`EARLY_GIVE_UP`] draws). Every algorithm searches every map; the rows
//! report success rate, expansions, time per search and the deviation
//! (L − L_BFS) / L_BFS of the path length from the BFS optimum.
//!
//! The code is in four parts: `config` (what defines a run), `maps` (drawing them),
//! `run` (the step-wise runner and its timing) and `report` (rows, table, CSV).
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

mod config;
mod maps;
mod report;
mod run;

pub use config::{
    ExpAlgorithm, ExperimentConfig, Pairs, Sweep, SweepParam, Variant, MAX_BATCHES, MAX_BATCH_US,
    MAX_LIST,
};
pub use maps::{draw_map, map_seed, DrawnMap, EARLY_GIVE_UP, MAX_REDRAWS};
pub use report::{RateSummary, Report, Row, RowDetail, CSV_COLUMNS};
pub use run::{Experiment, SearchResult, UnitResult, LONG_SEARCH_US};
