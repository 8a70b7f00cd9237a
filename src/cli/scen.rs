//! `cosine-astar scen`: every problem of a Moving AI scenario file.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Args, ValueEnum};
use cosine_astar::grid::Neighborhood;
use cosine_astar::movingai::parse_scen;
use cosine_astar::planner::plan;
use cosine_astar::{Error, Result};
use serde_json::json;

use super::{load_map, read_file, PlannerArgs};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Jsonl,
    Text,
}

/// Arguments of `scen`.
#[derive(Debug, Args)]
pub struct ScenArgs {
    /// The Moving AI scenario file (.scen).
    #[arg(value_name = "FILE.scen")]
    scen: PathBuf,
    /// The map to use [default: the map the scenario names, looked up beside the scenario].
    #[arg(long, value_name = "FILE.map")]
    map: Option<PathBuf>,
    #[command(flatten)]
    planner: PlannerArgs,
    /// Output: one JSON object per problem (jsonl) or a text line per problem.
    #[arg(long, value_enum, default_value = "jsonl")]
    format: Format,
}

/// Runs `scen`.
pub fn run(args: ScenArgs) -> Result<()> {
    let options = args.planner.options()?;
    let problems = parse_scen(&read_file(&args.scen)?).map_err(|e| match e {
        Error::Parse { line, message } => {
            Error::Io(format!("{}: line {line}: {message}", args.scen.display()))
        }
        other => other,
    })?;
    let Some(first) = problems.first() else {
        return Err(Error::Parameter(format!(
            "{} holds no problems",
            args.scen.display()
        )));
    };
    let map_path = match &args.map {
        Some(p) => p.clone(),
        None => locate_map(&args.scen, &first.map)?,
    };
    let grid = load_map(&map_path)?;
    let (mut found, mut matched, mut expanded, mut total_micros) = (0usize, 0usize, 0u64, 0.0);
    for (line, problem) in problems.iter().enumerate() {
        problem
            .check_map(&grid)
            .map_err(|e| Error::Size(format!("problem {line}: {e}")))?;
        let clock = Instant::now();
        let mut search = plan(&grid, problem.start, problem.goal, &options)
            .map_err(|e| Error::Point(format!("problem {line}: {e}")))?;
        let outcome = search.run_to_end();
        let micros = clock.elapsed().as_secs_f64() * 1e6;
        total_micros += micros;
        found += outcome.found as usize;
        expanded += outcome.counters.expanded;
        if outcome
            .length
            .is_some_and(|l| (l - problem.optimal).abs() <= 1e-4 * problem.optimal.max(1.0))
        {
            matched += 1;
        }
        let (s, g) = (problem.start, problem.goal);
        match args.format {
            Format::Jsonl => println!(
                "{}",
                json!({
                    "line": line,
                    "start": [s.x, s.y],
                    "goal": [g.x, g.y],
                    "found": outcome.found,
                    "length": outcome.length,
                    "reference": problem.optimal,
                    "expanded": outcome.counters.expanded,
                    "micros": micros,
                })
            ),
            Format::Text => println!(
                "{line:>6}  ({},{}) -> ({},{})  {}  reference {:.4}  expanded {}  {micros:.1} µs",
                s.x,
                s.y,
                g.x,
                g.y,
                outcome
                    .length
                    .map_or("no path".to_string(), |l| format!("length {l:.4}")),
                problem.optimal,
                outcome.counters.expanded
            ),
        }
    }
    let n = problems.len();
    eprintln!(
        "{n} problems on {}: {found} found, {matched} equal to the reference length, mean {:.1} expanded, mean {:.1} µs; planner {}",
        map_path.display(),
        expanded as f64 / n as f64,
        total_micros / n as f64,
        options.describe()
    );
    if options.neighborhood == Neighborhood::Four {
        eprintln!("note: Moving AI reference lengths are 8-connected (--neighborhood 8); 4-connected paths are longer");
    }
    Ok(())
}

/// The map a scenario names, looked up beside the scenario file (also by its bare name).
fn locate_map(scen: &Path, name: &str) -> Result<PathBuf> {
    let dir = scen.parent().unwrap_or(Path::new("."));
    let named = Path::new(name);
    let candidates = [
        dir.join(named),
        dir.join(named.file_name().unwrap_or(named.as_os_str())),
    ];
    candidates
        .iter()
        .find(|p| p.is_file())
        .cloned()
        .ok_or_else(|| {
            Error::Io(format!(
                "the map `{name}` named by {} was not found beside it (looked for {}); pass --map",
                scen.display(),
                candidates[0].display()
            ))
        })
}
