//! Argument definitions shared by the subcommands, and the dispatch.

mod experiment;
mod plan;
mod scen;

use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand};
use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::heuristic::Heuristic;
use cosine_astar::planner::{Algorithm, PlannerOptions, DEFAULT_MIN_COS, DEFAULT_OMEGA};
use cosine_astar::search::{FilterMode, TieBreak};
use cosine_astar::{Error, Result};

/// Grid path planners from "An Improved A* Algorithm for UAV Path Planning Problems".
#[derive(Debug, Parser)]
#[command(name = "cosine-astar", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Plan one path on a Moving AI map or a seeded random map.
    Plan(plan::PlanArgs),
    /// Run every problem of a Moving AI scenario (.scen) file.
    Scen(scen::ScenArgs),
    /// Run the paper's experiment (§V) or an ω / c_min sweep on seeded random maps.
    Experiment(experiment::ExperimentArgs),
}

/// Runs the parsed command.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Plan(args) => plan::run(args),
        Command::Scen(args) => scen::run(args),
        Command::Experiment(args) => experiment::run(args),
    }
}

/// The planner options every subcommand takes.
#[derive(Debug, Clone, Args)]
pub struct PlannerArgs {
    /// Planner: bfs, dijkstra, astar, cp-astar or improved (the paper's).
    #[arg(long = "algo", default_value = "astar", value_name = "NAME")]
    algorithm: Algorithm,
    /// 4 (the paper's: unit steps) or 8 (diagonals cost √2, no corner cutting).
    #[arg(long, default_value = "4", value_name = "4|8", value_parser = parse_neighborhood)]
    neighborhood: Neighborhood,
    /// Base heuristic H: manhattan, octile, euclidean or zero [default: manhattan for 4, octile for 8].
    #[arg(long, value_name = "NAME")]
    heuristic: Option<Heuristic>,
    /// Order among equal F: fifo (insertion order), lifo, high-g (prefer larger G) or low-g.
    #[arg(long, default_value = "fifo", value_name = "NAME")]
    tie: TieBreak,
    /// ω of H₁ = H − ω·cos θ (improved only).
    #[arg(long, default_value_t = DEFAULT_OMEGA, value_name = "W", allow_negative_numbers = true)]
    omega: f64,
    /// c_min: neighbours with cos θ below it are filtered (improved only); 0.5 = 60°.
    #[arg(long, default_value_t = DEFAULT_MIN_COS, value_name = "C", allow_negative_numbers = true)]
    min_cos: f64,
    /// Turn the −ω·cos θ term off, keeping only the filter (improved only).
    #[arg(long)]
    no_cosine: bool,
    /// Filter mode (improved only): strict (the paper's: may miss paths), deferred (complete) or off.
    #[arg(long, default_value = "strict", value_name = "MODE")]
    filter: FilterMode,
}

impl PlannerArgs {
    /// The core options these arguments describe, checked.
    pub fn options(&self) -> Result<PlannerOptions> {
        let options = PlannerOptions {
            algorithm: self.algorithm,
            neighborhood: self.neighborhood,
            heuristic: self.heuristic,
            tie: self.tie,
            omega: self.omega,
            min_cos: self.min_cos,
            cosine: !self.no_cosine,
            filter: self.filter,
            aco: Default::default(),
        };
        options.validate()?;
        Ok(options)
    }
}

fn parse_neighborhood(s: &str) -> Result<Neighborhood> {
    let n: u8 = s
        .parse()
        .map_err(|_| Error::Parameter(format!("neighbourhood must be 4 or 8, got `{s}`")))?;
    Neighborhood::try_from(n)
}

/// Parses `X,Y`.
pub fn parse_point(s: &str) -> Result<Point> {
    let bad = || Error::Parameter(format!("expected a cell as X,Y (e.g. 3,4), got `{s}`"));
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    Ok(Point::new(
        x.trim().parse().map_err(|_| bad())?,
        y.trim().parse().map_err(|_| bad())?,
    ))
}

/// Parses `WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32)> {
    let bad = || Error::Parameter(format!("expected a size as WxH (e.g. 80x80), got `{s}`"));
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    Ok((
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    ))
}

/// Reads a file, naming it in the error.
pub fn read_file(path: &Path) -> Result<String> {
    std::fs::read_to_string(path)
        .map_err(|e| Error::Io(format!("cannot read {}: {e}", path.display())))
}

/// Reads and parses a Moving AI map, naming the file in the error.
pub fn load_map(path: &Path) -> Result<Grid> {
    let text = read_file(path)?;
    cosine_astar::movingai::parse_map(&text).map_err(|e| match e {
        Error::Parse { line, message } => {
            Error::Io(format!("{}: line {line}: {message}", path.display()))
        }
        other => Error::Io(format!("{}: {other}", path.display())),
    })
}

/// Writes a file, naming it in the error.
pub fn write_file(path: &PathBuf, text: &str) -> Result<()> {
    std::fs::write(path, text)
        .map_err(|e| Error::Io(format!("cannot write {}: {e}", path.display())))
}
