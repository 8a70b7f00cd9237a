//! `cosine-astar plan`: one search on one map.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

use clap::{Args, ValueEnum};
use cosine_astar::admissible::{admissibility, Admissibility};
use cosine_astar::grid::{Grid, Point};
use cosine_astar::milp::{Milp, Status};
use cosine_astar::movingai::write_map;
use cosine_astar::planner::{plan, Planned};
use cosine_astar::search::{CellState, Outcome, StepSearch};
use cosine_astar::Result;
use serde_json::json;

use super::{
    emit, finish, load_map, parse_f64, parse_point, parse_size, parse_u64, write_file, PlannerArgs,
};

/// `writeln!` into a String, which cannot fail.
macro_rules! wln {
    ($s:expr, $($t:tt)*) => {{
        let _ = writeln!($s, $($t)*);
    }};
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    Text,
    Json,
}

/// Arguments of `plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// A Moving AI .map file to plan on.
    #[arg(long, value_name = "FILE.map", required_unless_present = "random", conflicts_with_all = ["random", "rate", "seed"])]
    map: Option<PathBuf>,
    /// A seeded random map of this size instead, e.g. 80x80.
    #[arg(long, value_name = "WxH", value_parser = parse_size, allow_hyphen_values = true)]
    random: Option<(u32, u32)>,
    /// Obstacle rate of the random map, in [0, 1): exactly round(rate × cells) blocked.
    #[arg(long, value_name = "R", default_value_t = 0.2, requires = "random", value_parser = parse_f64, allow_negative_numbers = true)]
    rate: f64,
    /// Seed of the random map (same seed, same map, natively and in the browser).
    #[arg(long, value_name = "N", default_value_t = 1, requires = "random", value_parser = parse_u64, allow_negative_numbers = true)]
    seed: u64,
    /// Start cell [default: 0,0].
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    start: Option<Point>,
    /// Goal cell [default: W−1,H−1].
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    goal: Option<Point>,
    #[command(flatten)]
    planner: PlannerArgs,
    /// Also write the map searched to this Moving AI .map file.
    #[arg(long, value_name = "FILE.map")]
    save: Option<PathBuf>,
    /// Output: text (with a picture of small maps, and a warning line when the planner is
    /// not guaranteed optimal on this map) or json (its "admissible" key says the same).
    #[arg(long, value_enum, default_value = "text")]
    format: Format,
}

/// Runs `plan`.
pub fn run(args: PlanArgs) -> Result<()> {
    let options = args.planner.options()?;
    let (grid, start, goal) = match (&args.map, args.random) {
        (Some(path), _) => {
            let grid = load_map(path)?;
            let (start, goal) = endpoints(&args, &grid);
            (grid, start, goal)
        }
        (None, Some((w, h))) => {
            let start = args.start.unwrap_or(Point::new(0, 0));
            let goal = args
                .goal
                .unwrap_or(Point::new(w.saturating_sub(1), h.saturating_sub(1)));
            // Check sizes and endpoints first so the message names the start or goal.
            let empty = Grid::new(w, h)?;
            empty.check_endpoint(start, "start")?;
            empty.check_endpoint(goal, "goal")?;
            let grid = Grid::random(w, h, args.rate, args.seed, &[start, goal])?;
            (grid, start, goal)
        }
        (None, None) => unreachable!("clap requires --map or --random"),
    };
    if let Some(path) = &args.save {
        write_file(path, &write_map(&grid))?;
    }
    let options = args.planner.for_map(&options, &grid, start, goal);
    let clock = Instant::now();
    let mut search = plan(&grid, start, goal, &options)?;
    let outcome = search.run_to_end();
    let micros = clock.elapsed().as_secs_f64() * 1e6;
    let verdict = admissibility(&grid, start, goal, &options);
    let text = match args.format {
        Format::Json => {
            let mut json = plan_json(&outcome, micros, &args.planner.describe(&options), &verdict);
            if let (Some(milp), Some(out)) = (search.as_milp(), json.as_object_mut()) {
                if let serde_json::Value::Object(extra) = json!(milp.summary()) {
                    out.extend(extra);
                }
            }
            format!("{json}\n")
        }
        Format::Text => text(
            &search,
            &outcome,
            micros,
            &args.planner.describe(&options),
            &verdict,
        ),
    };
    let mut out = std::io::stdout().lock();
    emit(&mut out, &text, "stdout")?;
    finish(&mut out, "stdout")
}

fn endpoints(args: &PlanArgs, grid: &Grid) -> (Point, Point) {
    (
        args.start.unwrap_or(Point::new(0, 0)),
        args.goal
            .unwrap_or(Point::new(grid.width() - 1, grid.height() - 1)),
    )
}

/// The project's machine interface for one plan: keep these names. `admissible` says
/// whether the planner is guaranteed to return a shortest path on this map
/// ([`cosine_astar::admissible`]), `optimality` why, and `alternative` (when not) a
/// choice that is.
fn plan_json(
    outcome: &Outcome,
    micros: f64,
    planner: &str,
    verdict: &Admissibility,
) -> serde_json::Value {
    json!({
        "found": outcome.found,
        "length": outcome.length,
        "expanded": outcome.counters.expanded,
        "filtered": outcome.counters.filtered,
        "micros": micros,
        "path": outcome.path.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>(),
        "planner": planner,
        "admissible": verdict.admissible,
        "optimality": verdict.reason,
        "alternative": verdict.alternative,
    })
}

fn text(
    search: &Planned,
    outcome: &Outcome,
    micros: f64,
    planner: &str,
    verdict: &Admissibility,
) -> String {
    let mut s = String::new();
    let c = outcome.counters;
    wln!(s, "planner:  {planner}");
    wln!(
        s,
        "map:      {}×{}, start {}, goal {}",
        search.grid().width(),
        search.grid().height(),
        search.start(),
        search.goal()
    );
    let failure = match search.as_milp().map(Milp::status) {
        Some(Status::Failed(message)) => Some(message.clone()),
        _ => None,
    };
    match outcome.length {
        Some(len) => wln!(s,
            "found:    yes, length {len:.4} over {} cells",
            outcome.path.len()
        ),
        None if failure.is_some() => wln!(s,
            "found:    NO PATH reported, but this is not a proof: {}",
            failure.unwrap_or_default()
        ),
        None if c.filtered > 0 => wln!(s,
            "found:    NO PATH reported ({} cells were filtered; a path may still exist: try --filter deferred)",
            c.filtered
        ),
        None => wln!(s, "found:    no path exists"),
    }
    if !verdict.admissible {
        wln!(
            s,
            "warning:  not guaranteed optimal: {}{}",
            verdict.reason,
            verdict
                .alternative
                .as_ref()
                .map_or(String::new(), |a| format!("; {a}"))
        );
    }
    wln!(
        s,
        "searched: {} expanded, {} opened, {} updated, {} filtered, max OPEN {}",
        c.expanded,
        c.opened,
        c.updated,
        c.filtered,
        c.max_open
    );
    if let Some(milp) = search.as_milp() {
        let st = milp.stats();
        wln!(
            s,
            "model:    {} variables, {} constraints; solver {}, {} pivots, {} branch & bound nodes",
            milp.model().variables(),
            milp.model().constraints(),
            milp.status().name(),
            st.lp_iterations,
            st.nodes
        );
    }
    wln!(s, "time:     {micros:.1} µs");
    if search.grid().width() <= 120 {
        s.push('\n');
        s += &picture(search);
        wln!(
            s,
            "legend: S start, G goal, * path, o open, : closed, x filtered, # blocked"
        );
    }
    s
}

/// A character picture of the search state.
fn picture(search: &dyn StepSearch) -> String {
    let grid = search.grid();
    let (s, g) = (grid.id(search.start()), grid.id(search.goal()));
    let mut out = String::new();
    for (id, &b) in search.states().iter().enumerate() {
        let id = id as u32;
        out.push(if id == s {
            'S'
        } else if id == g {
            'G'
        } else {
            match CellState::from_byte(b) {
                Some(CellState::Blocked) => '#',
                Some(CellState::Open) => 'o',
                Some(CellState::Closed) => ':',
                Some(CellState::Filtered) => 'x',
                Some(CellState::Path) => '*',
                _ => '.',
            }
        });
        if (id + 1).is_multiple_of(grid.width()) {
            out.push('\n');
        }
    }
    out
}
