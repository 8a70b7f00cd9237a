//! Native side of `benches/wasm_vs_pathfindingjs.mjs`: times the same searches that the
//! Node benchmark runs in wasm, so both sides are measured in one run.
//!
//! Reads a JSON list of cases on stdin, each
//! `{ "width", "height", "rate", "seed", "start": [x, y], "goal": [x, y], "options": {…}, "reps" }`,
//! builds each map with `Grid::random` (the same cells as `Grid.random` in wasm), and
//! prints one JSON line per case: the fastest time of plan + run-to-end over `reps`
//! repetitions (after one warm-up; the benchmark keeps the fastest on every side), the path length and the event count.
//!
//! `cargo run --release --example native_timings < cases.json`

use std::io::Read;
use std::time::Instant;

use cosine_astar::grid::{Grid, Point};
use cosine_astar::planner::{plan, PlannerOptions};
use cosine_astar::search::StepSearch;
use serde::Deserialize;
use serde_json::json;

#[derive(Deserialize)]
struct Case {
    width: u32,
    height: u32,
    rate: f64,
    seed: u64,
    start: [u32; 2],
    goal: [u32; 2],
    options: PlannerOptions,
    reps: usize,
}

fn fastest(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut input = String::new();
    std::io::stdin().read_to_string(&mut input)?;
    let cases: Vec<Case> = serde_json::from_str(&input)?;
    for case in cases {
        let (start, goal) = (
            Point::new(case.start[0], case.start[1]),
            Point::new(case.goal[0], case.goal[1]),
        );
        let grid = Grid::random(
            case.width,
            case.height,
            case.rate,
            case.seed,
            &[start, goal],
        )?;
        let mut times = Vec::with_capacity(case.reps);
        let mut result = None;
        for rep in 0..=case.reps {
            let t = Instant::now();
            let outcome = plan(&grid, start, goal, &case.options)?.run_to_end();
            let micros = t.elapsed().as_secs_f64() * 1e6;
            if rep > 0 {
                times.push(micros);
            }
            result = Some(outcome);
        }
        let outcome = result.expect("at least one run");
        println!(
            "{}",
            json!({
                "micros": fastest(&times),
                "length": outcome.length,
                "events": outcome.counters.events,
                "expanded": outcome.counters.expanded,
            })
        );
    }
    Ok(())
}
