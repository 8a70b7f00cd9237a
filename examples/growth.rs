//! Where the work grows: the time of one search (a restart of the reused search plus its
//! run to the end, default options: A\*, 4-connected, Manhattan, fifo) against the grid
//! side, for a fixed-length problem (32 steps across the middle) and a corner-to-corner
//! one, on random maps with 10 % obstacles (the first seed from the side on whose map the
//! problem has a path).
//!
//! ```text
//! cargo run --release --example growth [quick]         # the table (time per search)
//! cargo run --release --example growth -- one SIDE fixed|corner REPS
//! ```
//!
//! `one` runs a single row's search `REPS` times, for
//! `valgrind --tool=callgrind --toggle-collect='growth::measured'`, which then counts the
//! instructions of the searches alone (`benches/whole_process.sh` does this).

use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

use cosine_astar::grid::{Grid, Point};
use cosine_astar::planner::{plan_shared, Planned, PlannerOptions};
use cosine_astar::search::StepSearch;

const SIDES: [u32; 7] = [64, 128, 256, 512, 1024, 2048, 4096];

fn problem(side: u32, kind: &str) -> (Point, Point) {
    match kind {
        "fixed" => (
            Point::new(side / 2 - 16, side / 2),
            Point::new(side / 2 + 16, side / 2),
        ),
        _ => (Point::new(0, 0), Point::new(side - 1, side - 1)),
    }
}

/// The reused search of one row: the first map (seeds from `side` on) on which the
/// problem has a path, run once to grow the buffers.
fn setup(side: u32, kind: &str) -> (Planned, Point, Point) {
    let (s, g) = problem(side, kind);
    for seed in u64::from(side).. {
        let grid = Arc::new(Grid::random(side, side, 0.1, seed, &[s, g]).expect("map"));
        let mut search = plan_shared(grid, s, g, &PlannerOptions::default()).expect("endpoints");
        if search.run_to_end().found {
            return (search, s, g);
        }
    }
    unreachable!("some seed gives a path")
}

/// One measured search: restart and run to the end; returns the cells expanded.
#[inline(never)]
fn measured(search: &mut dyn StepSearch, s: Point, g: Point) -> u64 {
    search.restart(s, g).expect("endpoints");
    black_box(search.run_to_end()).counters.expanded
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("one") && args.len() == 4 {
        let side: u32 = args[1].parse().expect("SIDE");
        let reps: u32 = args[3].parse().expect("REPS");
        let (mut search, s, g) = setup(side, &args[2]);
        let mut expanded = 0;
        for _ in 0..reps {
            expanded = measured(&mut search, s, g);
        }
        println!("{expanded}");
        return;
    }
    // `quick`: sides up to 512 and fewer repetitions.
    let quick = args.first().map(String::as_str) == Some("quick");
    let sides = if quick { &SIDES[..4] } else { &SIDES[..] };
    println!("| side | problem | expanded | µs per search | ns per expanded cell |");
    println!("|---:|---|---:|---:|---:|");
    for kind in ["fixed", "corner"] {
        for &side in sides {
            let (mut search, s, g) = setup(side, kind);
            let mut expanded = 0;
            let mut best = f64::MAX;
            let reps = match (kind, quick) {
                ("fixed", false) => 200,
                ("fixed", true) => 20,
                _ => 3,
            };
            for _ in 0..reps {
                let t = Instant::now();
                expanded = measured(&mut search, s, g);
                best = best.min(t.elapsed().as_secs_f64());
            }
            println!(
                "| {side} | {} | {expanded} | {:.1} | {:.1} |",
                if kind == "fixed" {
                    "fixed (32 steps)"
                } else {
                    "corner to corner"
                },
                best * 1e6,
                best * 1e9 / expanded.max(1) as f64
            );
        }
    }
}
