//! The MILP planner on its benchmark maps: 80×80, 20 % obstacles, corner to
//! corner, both neighbourhoods, three seeds each. Goal: ≤ 3 s per solve natively (the
//! page's goal, ≤ 10 s in wasm, is measured by benches/milp.mjs).
//!
//! Prints wall time and, because the build machine is shared, the CPU time of this
//! thread (Linux: /proc/thread-self/schedstat) next to BFS/Dijkstra on the same map.
//! `cargo bench --bench milp`
//!
//! Under `cargo test` (no `--bench` argument) it runs a quick mode instead: one 24×24
//! map per neighbourhood with a path, checked against BFS/Dijkstra, so the bench is built and its
//! checks run without the 80×80 solves' half a minute.
use std::time::Instant;

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::milp::Milp;
use cosine_astar::planner::{solve, Algorithm, PlannerOptions};
use cosine_astar::search::StepSearch;

/// CPU seconds this thread has run, when the OS tells us.
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns / 1e9)
}

/// How the page would solve: 50 ms budgets, repainting in between. Reports the
/// number of slices and the longest one (microlp checks the clock every 1000 pivots).
fn sliced(start: Point, goal: Point) {
    let grid = Grid::random(80, 80, 0.2, 1, &[start, goal]).unwrap();
    let mut milp = Milp::new(&grid, start, goal, Neighborhood::Four).unwrap();
    let (mut slices, mut longest) = (0, 0.0f64);
    let total = Instant::now();
    loop {
        let t = Instant::now();
        let done = milp.advance(Some(std::time::Duration::from_millis(50)));
        slices += 1;
        longest = longest.max(t.elapsed().as_secs_f64());
        if done.is_some() {
            break;
        }
    }
    println!(
        "sliced (50 ms budget) 4-conn seed 1: {slices} slices, longest {longest:.3} s, total {:.3} s, length {:?}",
        total.elapsed().as_secs_f64(),
        milp.length()
    );
}

fn main() {
    const GOAL_S: f64 = 3.0;
    // `cargo bench` passes --bench; `cargo test` runs bench targets without it.
    let quick = !std::env::args().any(|a| a == "--bench");
    let side = if quick { 24 } else { 80 };
    let (start, goal) = (Point::new(0, 0), Point::new(side - 1, side - 1));
    // Quick: seed 2 has a path corner to corner on 24×24 (seed 1 does not).
    let seeds: &[u64] = if quick { &[2] } else { &[1, 3, 4] };
    let mut worst = 0.0f64;
    for nb in [Neighborhood::Four, Neighborhood::Eight] {
        let reference = if nb == Neighborhood::Four {
            Algorithm::Bfs
        } else {
            Algorithm::Dijkstra
        };
        // Seeds 1, 3, 4 have a path corner to corner (seed 2 walls the start in).
        for &seed in seeds {
            let grid = Grid::random(side, side, 0.2, seed, &[start, goal]).unwrap();
            let (wall, cpu) = (Instant::now(), cpu_seconds());
            let mut milp = Milp::new(&grid, start, goal, nb).unwrap();
            let out = milp.run_to_end();
            let wall = wall.elapsed().as_secs_f64();
            let cpu = cpu.and_then(|c| Some(cpu_seconds()? - c));
            let t = Instant::now();
            let opts = PlannerOptions {
                neighborhood: nb,
                ..PlannerOptions::new(reference)
            };
            let exact = solve(&grid, start, goal, &opts).unwrap();
            let ref_s = t.elapsed().as_secs_f64();
            let st = milp.stats();
            let time = cpu.unwrap_or(wall);
            worst = worst.max(time);
            println!(
                "milp {}-conn seed {seed}: {} variables, {} constraints; wall {wall:.3} s, cpu {}; \
                 {} pivots, {} B&B nodes; length {:?} ({} {:?}, {:.2} ms, MILP/{} = {:.0}×)",
                u8::from(nb),
                milp.model().variables(),
                milp.model().constraints(),
                cpu.map_or("n/a".into(), |c| format!("{c:.3} s")),
                st.lp_iterations,
                st.nodes,
                out.length,
                reference.name(),
                exact.length,
                ref_s * 1e3,
                reference.name(),
                wall / ref_s
            );
            assert_eq!(out.found, exact.found);
            assert!(!quick || out.found, "the quick map must have a path");
            assert_eq!(
                out.length.map(|l| (l * 1e6).round()),
                exact.length.map(|l| (l * 1e6).round())
            );
        }
    }
    if quick {
        println!("quick mode (cargo test): run `cargo bench --bench milp` for the 80×80 timings");
        return;
    }
    sliced(start, goal);
    println!(
        "worst solve {worst:.3} s (cpu if known): goal ≤ {GOAL_S} s {}",
        if worst <= GOAL_S { "met" } else { "MISSED" }
    );
}
