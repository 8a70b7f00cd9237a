//! What one event costs when a search is stepped event by event, against `run_to_end`:
//! the first `N` problems of a Moving AI scenario, each searched with the given tie-break
//! (4-connected A\*, Manhattan, otherwise default options) in one of four ways.
//!
//! ```text
//! cargo run --release --example step_cost -- MAP SCEN N TIE run|next|session|stepone|lazy [REPS]
//! valgrind --tool=callgrind --toggle-collect='step_cost::measured' \
//!     target/release/examples/step_cost /tmp/bd/r80.map /tmp/bd/r80.map.scen 1000 fifo next
//! ```
//!
//! `run`: restart + `run_to_end` (what `Search.run()` does). `next`: restart + the core's
//! `Iterator::next` until it ends (the step-wise search). `session`: a `Session` (the wasm
//! façade's plain-Rust layer) restarted + `step(1)` and the step-info numbers refreshed per
//! event, as `Search.stepOne()` did; `stepone`: the same through `Session::step_one`, the
//! view's numbers from the event, as `Search.stepOne()` did next; `lazy`: through
//! `Session::step_lazy_kind` into a `LazyRecord` (its lists left to be filled in when read,
//! the event written straight into it), as `Search.stepOne()` does now. Prints the events and the time per event; under
//! callgrind, `--toggle-collect='step_cost::measured'` counts the searches alone.

use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

use cosine_astar::grid::{Grid, Point};
use cosine_astar::movingai::{parse_map, parse_scen};
use cosine_astar::planner::{plan_shared, PlannerOptions};
use cosine_astar::search::{StepSearch, TieBreak};
use cosine_astar::wasm::search::{lazy_kind_info, step_info, EventKind};
use cosine_astar::wasm::session::{LazyRecord, Session, StepRecord};

/// One measured pass over the problems; returns the events done (and a checksum).
#[inline(never)]
fn measured(
    mode: &str,
    grid: &Arc<Grid>,
    problems: &[(Point, Point)],
    options: &PlannerOptions,
) -> (u64, u64) {
    let (mut events, mut sum) = (0u64, 0u64);
    match mode {
        "run" | "next" => {
            let (s, g) = problems[0];
            let mut search = plan_shared(Arc::clone(grid), s, g, options).expect("endpoints");
            for &(s, g) in problems {
                search.restart(s, g).expect("endpoints");
                if mode == "run" {
                    let o = black_box(search.run_to_end());
                    events += o.counters.events;
                    sum += o.path.len() as u64;
                } else {
                    for e in search.by_ref() {
                        events += 1;
                        sum += u64::from(e.cell().unwrap_or(0));
                    }
                }
            }
        }
        "session" => {
            let (s, g) = problems[0];
            let mut session = Session::shared(grid, s, g, *options).expect("endpoints");
            let mut rec = StepRecord::default();
            let mut info = [0u32; 6];
            for &(s, g) in problems {
                session.set_endpoints(s, g, &mut rec).expect("endpoints");
                loop {
                    session.step(1, &mut rec);
                    info = black_box(step_info(&rec));
                    if rec.events == 0 {
                        break;
                    }
                    events += 1;
                    sum += u64::from(info[2]);
                }
            }
            black_box(info);
        }
        "stepone" => {
            let (s, g) = problems[0];
            let mut session = Session::shared(grid, s, g, *options).expect("endpoints");
            let mut rec = StepRecord::default();
            let mut info = [0u32; 6];
            for &(s, g) in problems {
                session.set_endpoints(s, g, &mut rec).expect("endpoints");
                while let Some(e) = session.step_one(&mut rec) {
                    // What `Search.stepOne()` writes into its step-info view.
                    let (kind, cell) = EventKind::with_cell(&e);
                    info = black_box([
                        1,
                        kind as u32,
                        cell,
                        rec.current.unwrap_or(u32::MAX),
                        u32::from(rec.finished),
                        u32::from(rec.found.is_some()),
                    ]);
                    events += 1;
                    sum += u64::from(info[2]);
                }
            }
            black_box(info);
        }
        "lazy" => {
            let (s, g) = problems[0];
            let mut session = Session::shared(grid, s, g, *options).expect("endpoints");
            let mut lazy = LazyRecord::default();
            let mut info = [0u32; 6];
            for &(s, g) in problems {
                session
                    .set_endpoints(s, g, lazy.get_mut())
                    .expect("endpoints");
                while let Some(did) = session.step_lazy_kind(&mut lazy) {
                    // What `Search.stepOne()` writes into its step-info view.
                    info = black_box(lazy_kind_info(Some(did), &lazy).1);
                    events += 1;
                    sum += u64::from(info[2]);
                }
            }
            black_box(info);
        }
        other => panic!("unknown mode {other}"),
    }
    (events, sum)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    assert!(
        args.len() >= 5,
        "usage: step_cost MAP SCEN N fifo|lifo|high-g|low-g run|next|session|stepone|lazy [REPS]"
    );
    let grid = Arc::new(parse_map(&std::fs::read_to_string(&args[0]).expect("map")).expect("map"));
    let scen = parse_scen(&std::fs::read_to_string(&args[1]).expect("scen")).expect("scen");
    let n: usize = args[2].parse().expect("N");
    let tie = match args[3].as_str() {
        "fifo" => TieBreak::Fifo,
        "lifo" => TieBreak::Lifo,
        "high-g" => TieBreak::HighG,
        "low-g" => TieBreak::LowG,
        t => panic!("tie {t}"),
    };
    let reps: usize = args.get(5).map_or(1, |r| r.parse().expect("REPS"));
    let problems: Vec<(Point, Point)> = scen.iter().take(n).map(|p| (p.start, p.goal)).collect();
    let options = PlannerOptions {
        tie,
        ..PlannerOptions::default()
    };
    let mut best = f64::INFINITY;
    let mut result = (0, 0);
    for _ in 0..reps {
        let t = Instant::now();
        result = measured(&args[4], &grid, &problems, &options);
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!(
        "{} {} {}: {} events, checksum {}, {:.2} ns an event (best of {reps})",
        args[4],
        args[3],
        problems.len(),
        result.0,
        result.1,
        best * 1e9 / result.0 as f64
    );
}
