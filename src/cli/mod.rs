//! Argument definitions shared by the subcommands, and the dispatch.

mod experiment;
mod plan;
mod scen;

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand};
use cosine_astar::admissible::tie_breaker_cross_weight;
use cosine_astar::grid::{Grid, Neighborhood, Point, MAX_SIDE};
use cosine_astar::heuristic::Heuristic;
use cosine_astar::movingai::MAX_MAP_BYTES;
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

/// The planner options every subcommand takes. Defaults come from
/// [`PlannerOptions::default`], so they are stated once.
#[derive(Debug, Clone, Args)]
pub struct PlannerArgs {
    /// Planner: bfs, dijkstra, astar, cp-astar, improved (the paper's), aco or milp
    /// (grids of at most 6,400 cells).
    #[arg(long = "algo", default_value = PlannerOptions::default().algorithm.name(), value_name = "NAME")]
    algorithm: Algorithm,
    /// 4 (the paper's: unit steps) or 8 (diagonals cost √2, no corner cutting).
    #[arg(long, default_value = neighborhood_name(PlannerOptions::default().neighborhood), value_name = "4|8", value_parser = parse_neighborhood, allow_negative_numbers = true)]
    neighborhood: Neighborhood,
    /// Base heuristic H: manhattan, octile, euclidean or zero [default: manhattan for 4, octile for 8].
    #[arg(long, value_name = "NAME")]
    heuristic: Option<Heuristic>,
    /// Order among equal F: fifo (insertion order), lifo, high-g (prefer larger G) or low-g.
    #[arg(long, default_value = PlannerOptions::default().tie.name(), value_name = "NAME")]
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
    /// CP-A*'s weight w of w·|cross| (cp-astar only): a number in [0, 1], or auto, the
    /// largest 1-2-5 value that keeps the cross product a pure tie-breaker on the map at
    /// hand (so CP-A* stays optimal) [default: 0.001, the paper's].
    #[arg(long, value_name = "W|auto", value_parser = parse_cross_weight, allow_negative_numbers = true)]
    cross_weight: Option<CrossWeight>,
    /// Filter mode (improved only): strict (the paper's: may miss paths), deferred (complete) or off.
    #[arg(long, default_value = PlannerOptions::default().filter.name(), value_name = "MODE")]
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
            cross_weight: match self.cross_weight {
                Some(CrossWeight::Value(w)) => w,
                _ => PlannerOptions::default().cross_weight,
            },
            ..PlannerOptions::default()
        };
        options.validate()?;
        Ok(options)
    }

    /// `options` for one map and pair of endpoints: `--cross-weight auto` becomes the
    /// tie-breaking weight of this grid.
    pub fn for_map(
        &self,
        options: &PlannerOptions,
        grid: &Grid,
        start: Point,
        goal: Point,
    ) -> PlannerOptions {
        let mut o = *options;
        if self.cross_weight == Some(CrossWeight::Auto) {
            o.cross_weight =
                tie_breaker_cross_weight(grid, start, goal, o.neighborhood).unwrap_or(0.0);
        }
        o
    }
}

impl PlannerArgs {
    /// [`PlannerOptions::describe`], saying where an automatic cross weight came from.
    pub fn describe(&self, options: &PlannerOptions) -> String {
        let mut s = options.describe();
        if self.cross_weight == Some(CrossWeight::Auto) && options.algorithm == Algorithm::CpAstar {
            s += " (--cross-weight auto: the largest weight that only breaks ties on this map)";
        }
        s
    }
}

/// `--cross-weight`: a number, or the grid's tie-breaking weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CrossWeight {
    /// [`tie_breaker_cross_weight`] of the map searched.
    Auto,
    /// This weight.
    Value(f64),
}

fn parse_cross_weight(s: &str) -> Result<CrossWeight> {
    if s.trim() == "auto" {
        return Ok(CrossWeight::Auto);
    }
    parse_f64(s).map(CrossWeight::Value)
}

/// "4" or "8", as the command line writes a neighbourhood.
pub fn neighborhood_name(n: Neighborhood) -> &'static str {
    match n {
        Neighborhood::Four => "4",
        Neighborhood::Eight => "8",
    }
}

/// Parses `4` or `8`.
pub fn parse_neighborhood(s: &str) -> Result<Neighborhood> {
    let n: u8 = s.trim().parse().map_err(|_| {
        Error::Parameter(format!(
            "neighbourhood must be 4 or 8, got `{}`",
            excerpt(s)
        ))
    })?;
    Neighborhood::try_from(n)
}

/// Parses a whole number in `0..=u64::MAX`; a negative or too large one is out of range.
pub fn parse_u64(s: &str) -> Result<u64> {
    parse_whole(s, u64::MAX).map(|v| v as u64)
}

/// Parses a whole number in `0..=u32::MAX`.
pub fn parse_u32(s: &str) -> Result<u32> {
    parse_whole(s, u32::MAX as u128).map(|v| v as u32)
}

/// A whole number in `0..=max`, with the same message for anything out of range
/// (negative or too large) and a different one for what is not a number.
fn parse_whole(s: &str, max: impl Into<u128>) -> Result<u128> {
    let max = max.into();
    let t = s.trim();
    let digits = t.strip_prefix(['-', '+']).unwrap_or(t);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Err(Error::Parameter(format!(
            "expected a whole number, got `{}`",
            excerpt(s)
        )));
    }
    let negative = t.starts_with('-') && digits.bytes().any(|b| b != b'0');
    match digits.parse::<u128>() {
        Ok(v) if !negative && v <= max => Ok(v),
        _ => Err(Error::Parameter(format!(
            "{} is out of range: expected a whole number in 0..={max}",
            excerpt(t)
        ))),
    }
}

/// Parses a finite number (negative ones included: the option's own check says
/// whether it is in range).
pub fn parse_f64(s: &str) -> Result<f64> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| Error::Parameter(format!("expected a number, got `{}`", excerpt(s))))
}

/// Parses `X,Y`; a negative or too large coordinate is outside every grid.
pub fn parse_point(s: &str) -> Result<Point> {
    let bad = || {
        Error::Parameter(format!(
            "expected a cell as X,Y (e.g. 3,4), got `{}`",
            excerpt(s)
        ))
    };
    let (x, y) = s.split_once(',').ok_or_else(bad)?;
    let coord = |c: &str| -> Result<u32> {
        let c = c.trim();
        let v: i128 = c.parse().map_err(|_| bad())?;
        u32::try_from(v).map_err(|_| {
            Error::Point(format!(
                "cell {} is outside every grid: coordinates are whole numbers from 0 to {}",
                excerpt(s.trim()),
                MAX_SIDE - 1
            ))
        })
    };
    Ok(Point::new(coord(x)?, coord(y)?))
}

/// Parses `WxH`; sides outside `1..=MAX_SIDE` get the grid's own message.
pub fn parse_size(s: &str) -> Result<(u32, u32)> {
    let bad = || {
        Error::Parameter(format!(
            "expected a size as WxH (e.g. 80x80), got `{}`",
            excerpt(s)
        ))
    };
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |v: &str| -> Result<u32> {
        let v: i128 = v.trim().parse().map_err(|_| bad())?;
        if v > MAX_SIDE as i128 {
            return Err(Error::Size(format!(
                "{} is too large: grid sides must be at most {MAX_SIDE}",
                excerpt(s.trim())
            )));
        }
        if v < 1 {
            return Err(Error::Size(format!(
                "{}: grid sides must be at least 1 (and at most {MAX_SIDE})",
                excerpt(s.trim())
            )));
        }
        Ok(v as u32)
    };
    Ok((side(w)?, side(h)?))
}

/// At most this many characters of a user's input are echoed in a message.
pub const EXCERPT_CHARS: usize = 60;

/// `s` fit for a one-line message: control characters escaped, cut to
/// [`EXCERPT_CHARS`] characters with "…" (see [`cosine_astar::movingai::excerpt`]).
pub fn excerpt(s: &str) -> String {
    cosine_astar::movingai::excerpt(s, EXCERPT_CHARS)
}

/// Reads at most `limit` bytes of a file as UTF-8, naming the file and the limit in the
/// error: a larger file (or a device such as /dev/zero) is refused after `limit + 1`
/// bytes, never read whole.
pub fn read_file(path: &Path, limit: u64, what: &str) -> Result<String> {
    use std::io::Read;
    let cannot = |e: std::io::Error| Error::Io(format!("cannot read {}: {e}", path.display()));
    let file = std::fs::File::open(path).map_err(cannot)?;
    // Room for the whole file at once when its size is known (`take` hides it from
    // `read_to_end`, which would otherwise grow the buffer by doubling, a copy each time).
    let hint = file.metadata().map_or(0, |m| m.len().min(limit + 1));
    let mut bytes = Vec::with_capacity(hint as usize + 1);
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    if bytes.len() as u64 > limit {
        return Err(Error::Io(format!(
            "{} is larger than {} bytes ({:.1} MB), the limit for {what}",
            path.display(),
            limit,
            limit as f64 / 1e6
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        Error::Io(format!(
            "{} is not UTF-8 text (byte {} is not valid UTF-8)",
            path.display(),
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Reads and parses a Moving AI map, naming the file in the error.
pub fn load_map(path: &Path) -> Result<Grid> {
    let text = read_file(path, MAX_MAP_BYTES, "a .map file (a 4096×4096 map)")?;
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

/// Writes `text` to `out`, mapping a failure (a full disk, /dev/full) to an error that
/// ends the program with status 2. A closed pipe ends it quietly first: SIGPIPE is
/// left at its default (see main.rs).
pub fn emit(out: &mut impl Write, text: &str, name: &str) -> Result<()> {
    out.write_all(text.as_bytes())
        .map_err(|e| Error::Io(format!("cannot write to {name}: {e}")))
}

/// Flushes `out` (see [`emit`]).
pub fn finish(out: &mut impl Write, name: &str) -> Result<()> {
    out.flush()
        .map_err(|e| Error::Io(format!("cannot write to {name}: {e}")))
}

/// The most characters of an error message printed (a message repeats parts of the
/// input, each already cut; this bounds the whole line).
pub const MAX_MESSAGE_CHARS: usize = 400;

/// Prints `error: <message>` on one line of stderr (control characters escaped, cut at
/// [`MAX_MESSAGE_CHARS`]) and returns exit status 2. If stderr itself cannot be written
/// there is nobody to tell: the status says it.
pub fn fail(message: &str) -> std::process::ExitCode {
    let one_line = cosine_astar::movingai::excerpt(message, MAX_MESSAGE_CHARS);
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "error: {one_line}").and_then(|()| err.flush());
    std::process::ExitCode::from(2)
}

/// What clap's error becomes: `--help` and `--version` print to stdout (status 0, or 2
/// when stdout cannot be written); every other error is one line on stderr, status 2.
pub fn clap_failure(e: &clap::Error) -> std::process::ExitCode {
    use clap::error::ErrorKind;
    if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
        let mut out = std::io::stdout().lock();
        let text = e.render().to_string();
        return match emit(&mut out, &text, "stdout").and_then(|()| finish(&mut out, "stdout")) {
            Ok(()) => std::process::ExitCode::SUCCESS,
            Err(err) => fail(&err.to_string()),
        };
    }
    fail(&one_line(&e.render().to_string()))
}

/// Clap's message on one line: its lines joined (with "; " unless a line ends in ":"),
/// without the "error: " it
/// starts with, the usage block and the pointer to --help (which is added back briefly).
pub fn one_line(rendered: &str) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut in_usage = false;
    for line in rendered.lines() {
        let t = line.trim();
        if t.is_empty() {
            in_usage = false;
            continue;
        }
        if t.starts_with("Usage:") {
            in_usage = true;
            continue;
        }
        if in_usage || t.starts_with("For more information") {
            continue;
        }
        parts.push(t.strip_prefix("error:").map_or(t, str::trim).to_string());
    }
    let mut s = String::new();
    for p in parts {
        if !s.is_empty() {
            s += if s.ends_with(':') { " " } else { "; " };
        }
        s += &p;
    }
    s += " (see --help)";
    s
}
