//! `cosine-astar experiment`: the paper's §V experiment, and the ω / c_min sweeps.

use std::io::{IsTerminal, Write};
use std::time::Instant;

use clap::{Args, ValueEnum};
use cosine_astar::aco::AcoOptions;
use cosine_astar::experiment::{
    ExpAlgorithm, Experiment, ExperimentConfig, Pairs, Sweep, SweepParam,
};
use cosine_astar::grid::Neighborhood;
use cosine_astar::planner::{PlannerOptions, DEFAULT_MIN_COS, DEFAULT_OMEGA};
use cosine_astar::search::TieBreak;
use cosine_astar::{Error, Result};

use super::{emit, finish, neighborhood_name, parse_f64, parse_neighborhood, parse_u32, parse_u64};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Clock {
    /// CPU time of this thread: time the process spent waiting for a core is not counted.
    Cpu,
    /// Wall-clock time (std::time::Instant), as a browser's performance.now().
    Wall,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Table,
    Csv,
    Json,
}

/// Arguments of `experiment`. Defaults come from [`ExperimentConfig::default`] and
/// [`PlannerOptions::default`], and the ranges are checked by
/// [`ExperimentConfig::validate`], so both are stated once.
#[derive(Debug, Args)]
pub struct ExperimentArgs {
    /// Side of the square maps (2..=4096).
    #[arg(long, default_value_t = ExperimentConfig::default().size, value_name = "N", value_parser = parse_u32, allow_negative_numbers = true)]
    size: u32,
    /// Obstacle rates, comma-separated, each in [0, 1) (at most 100 of them).
    #[arg(
        long,
        default_values_t = ExperimentConfig::default().rates,
        value_name = "R,R,…",
        value_delimiter = ',',
        value_parser = parse_f64,
        allow_negative_numbers = true
    )]
    rates: Vec<f64>,
    /// Maps per rate (1..=1000000).
    #[arg(long, default_value_t = ExperimentConfig::default().maps, value_name = "N", value_parser = parse_u32, allow_negative_numbers = true)]
    maps: u32,
    /// Seed of the maps; each map's ACO seed is mixed from it.
    #[arg(long, default_value_t = ExperimentConfig::default().seed, value_name = "N", value_parser = parse_u64, allow_negative_numbers = true)]
    seed: u64,
    /// Start/goal placement: corners ((0,0) → (N−1,N−1)) or random (free cells at
    /// Manhattan distance ≥ N).
    #[arg(long, default_value = ExperimentConfig::default().pairs.name(), value_name = "corners|random", value_parser = parse_pairs)]
    pairs: Pairs,
    /// Algorithms, comma-separated: bfs, astar, cp-astar, improved-strict,
    /// improved-deferred, improved-off, aco, dijkstra [default: bfs, astar, cp-astar,
    /// improved-strict, improved-deferred, aco; with --sweep: astar and the improved ones].
    #[arg(long, value_name = "NAME,…", value_delimiter = ',', value_parser = parse_algo)]
    algos: Vec<ExpAlgorithm>,
    /// ω of H₁ = H − ω·cos θ.
    #[arg(long, default_value_t = DEFAULT_OMEGA, value_name = "W", value_parser = parse_f64, allow_negative_numbers = true)]
    omega: f64,
    /// c_min of the cosine filter; 0.5 = 60°.
    #[arg(long, default_value_t = DEFAULT_MIN_COS, value_name = "C", value_parser = parse_f64, allow_negative_numbers = true)]
    min_cos: f64,
    /// Order among equal F in every A* variant: fifo, lifo, high-g or low-g.
    #[arg(long, default_value = PlannerOptions::default().tie.name(), value_name = "NAME")]
    tie: TieBreak,
    /// 4 (the paper's) or 8.
    #[arg(long, default_value = neighborhood_name(PlannerOptions::default().neighborhood), value_name = "4|8", value_parser = parse_neighborhood, allow_negative_numbers = true)]
    neighborhood: Neighborhood,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    format: Format,
    /// Vary ω or c_min over the improved variants.
    #[arg(long, value_name = "omega|min-cos", value_parser = parse_sweep)]
    sweep: Option<SweepParam>,
    /// The swept values, comma-separated (at most 100) [default: ω 0,0.5,1,2,4,8,16,32,64;
    /// c_min 0,0.5,0.7,0.75,0.8,0.85,0.9,0.95].
    #[arg(
        long,
        value_name = "V,V,…",
        value_delimiter = ',',
        value_parser = parse_f64,
        allow_negative_numbers = true
    )]
    values: Vec<f64>,
    /// ACO: ants per iteration.
    #[arg(long, default_value_t = AcoOptions::default().ants, value_name = "N", value_parser = parse_u32, allow_negative_numbers = true)]
    ants: u32,
    /// ACO: iterations.
    #[arg(long, default_value_t = AcoOptions::default().iterations, value_name = "N", value_parser = parse_u32, allow_negative_numbers = true)]
    iterations: u32,
    /// ACO: α, the weight of pheromone.
    #[arg(long, default_value_t = AcoOptions::default().alpha, value_name = "A", value_parser = parse_f64, allow_negative_numbers = true)]
    alpha: f64,
    /// ACO: β, the weight of the heuristic.
    #[arg(long, default_value_t = AcoOptions::default().beta, value_name = "B", value_parser = parse_f64, allow_negative_numbers = true)]
    beta: f64,
    /// ACO: ρ, the evaporation rate.
    #[arg(long, default_value_t = AcoOptions::default().rho, value_name = "R", value_parser = parse_f64, allow_negative_numbers = true)]
    rho: f64,
    /// What the times measure: cpu (this thread's CPU time; the default, because on a
    /// shared machine wall time mostly measures the other processes) or wall.
    #[arg(long, value_enum, default_value = "cpu")]
    clock: Clock,
    /// Each search is repeated until its timed batch lasts this many µs (0..=1000000).
    #[arg(long, default_value_t = ExperimentConfig::default().min_batch_us, value_name = "US", value_parser = parse_f64, allow_negative_numbers = true)]
    min_batch_us: f64,
    /// Batches timed per search; the fastest is kept (1..=100).
    #[arg(long, default_value_t = ExperimentConfig::default().batches, value_name = "N", value_parser = parse_u32, allow_negative_numbers = true)]
    batches: u32,
}

fn parse_pairs(s: &str) -> Result<Pairs> {
    s.parse()
}

fn parse_algo(s: &str) -> Result<ExpAlgorithm> {
    s.trim().parse()
}

fn parse_sweep(s: &str) -> Result<SweepParam> {
    s.parse()
}

impl ExperimentArgs {
    /// The experiment these arguments describe.
    fn config(&self) -> ExperimentConfig {
        let sweep = self.sweep.map(|param| Sweep {
            param,
            values: if self.values.is_empty() {
                param.default_values()
            } else {
                self.values.clone()
            },
        });
        let algorithms = match (&sweep, self.algos.is_empty()) {
            (_, false) => self.algos.clone(),
            (None, true) => ExpAlgorithm::DEFAULT.to_vec(),
            (Some(_), true) => vec![
                ExpAlgorithm::ASTAR,
                ExpAlgorithm::IMPROVED_STRICT,
                ExpAlgorithm::IMPROVED_DEFERRED,
            ],
        };
        let base = PlannerOptions::default();
        ExperimentConfig {
            size: self.size,
            rates: self.rates.clone(),
            maps: self.maps,
            seed: self.seed,
            pairs: self.pairs,
            algorithms,
            options: PlannerOptions {
                neighborhood: self.neighborhood,
                tie: self.tie,
                omega: self.omega,
                min_cos: self.min_cos,
                aco: AcoOptions {
                    ants: self.ants,
                    iterations: self.iterations,
                    alpha: self.alpha,
                    beta: self.beta,
                    rho: self.rho,
                    ..base.aco
                },
                ..base
            },
            sweep,
            min_batch_us: self.min_batch_us,
            batches: self.batches,
            clock: match self.clock {
                Clock::Cpu => "thread CPU time".into(),
                Clock::Wall => "wall clock".into(),
            },
            ..ExperimentConfig::default()
        }
    }
}

/// Draws `[####....] done/total` on stderr, in place.
fn progress_bar(done: usize, total: usize) {
    let width = 40;
    let filled = done * width / total.max(1);
    let mut err = std::io::stderr().lock();
    let _ = write!(
        err,
        "\r[{}{}] {done}/{total} maps",
        "#".repeat(filled),
        ".".repeat(width - filled)
    );
    if done == total {
        let _ = writeln!(err);
    }
    let _ = err.flush();
}

/// Runs `experiment`.
pub fn run(args: ExperimentArgs) -> Result<()> {
    let mut exp = Experiment::new(args.config())?;
    let origin = Instant::now();
    let mut wall = move || origin.elapsed().as_secs_f64() * 1e6;
    let mut cpu = thread_cpu_us;
    let clock: &mut dyn FnMut() -> f64 = match args.clock {
        Clock::Cpu if thread_cpu_available() => &mut cpu,
        Clock::Cpu => {
            return Err(Error::Parameter(
                "this system has no thread CPU clock; use --clock wall".into(),
            ))
        }
        Clock::Wall => &mut wall,
    };
    let interactive = std::io::stderr().is_terminal();
    let report = exp.run(Some(clock), |done, total| {
        if interactive {
            progress_bar(done, total);
        }
    })?;
    let text = match args.format {
        Format::Table => report.to_table(),
        Format::Csv => report.to_csv(),
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&report.rows)
                .map_err(|e| Error::Io(format!("cannot write JSON: {e}")))?;
            s.push('\n');
            s
        }
    };
    let mut out = std::io::stdout().lock();
    emit(&mut out, &text, "stdout")?;
    finish(&mut out, "stdout")
}

/// Reads this thread's CPU clock; `None` where there is none.
#[cfg(unix)]
fn read_thread_cpu() -> Option<f64> {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime only writes the timespec it is given a valid pointer to.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    (rc == 0).then(|| ts.tv_sec as f64 * 1e6 + ts.tv_nsec as f64 / 1e3)
}

#[cfg(not(unix))]
fn read_thread_cpu() -> Option<f64> {
    None
}

fn thread_cpu_available() -> bool {
    read_thread_cpu().is_some()
}

/// Microseconds of CPU time this thread has used (checked available before use).
fn thread_cpu_us() -> f64 {
    read_thread_cpu().unwrap_or(f64::NAN)
}
