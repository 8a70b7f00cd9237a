//! Our A* against the `pathfinding` crate's `astar`, side by side in one run, on the same
//! maps and problems with equal path costs checked.
//!
//! `cargo bench --bench planners` prints a Markdown table of throughputs and ratios.
//! Each measurement alternates the two planners over several rounds and keeps the best
//! round of each, which is the least noisy figure on a shared machine.

use std::hint::black_box;
use std::time::Instant;

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::heuristic::Heuristic;
use cosine_astar::search::{BestFirst, BestFirstConfig, StepSearch, TieBreak};

/// Fixed-point step costs for the `pathfinding` crate, which needs integer costs.
const ORTHO: u64 = 10_000;
const DIAG: u64 = 14_142;

struct Workload {
    name: String,
    problems: Vec<(Grid, Point, Point)>,
    neighborhood: Neighborhood,
}

fn theirs(grid: &Grid, s: Point, g: Point, nb: Neighborhood) -> Option<u64> {
    let goal = grid.id(g);
    let (gx, gy) = (g.x as i64, g.y as i64);
    let w = grid.width();
    pathfinding::prelude::astar(
        &grid.id(s),
        |&id| {
            grid.neighbors(id, nb)
                .map(|(n, c)| (n, if c > 1.0 { DIAG } else { ORTHO }))
                .collect::<Vec<_>>()
        },
        |&id| {
            let (dx, dy) = (
                ((id % w) as i64 - gx).unsigned_abs(),
                ((id / w) as i64 - gy).unsigned_abs(),
            );
            match nb {
                Neighborhood::Four => (dx + dy) * ORTHO,
                Neighborhood::Eight => dx.max(dy) * ORTHO + dx.min(dy) * (DIAG - ORTHO),
            }
        },
        |&id| id == goal,
    )
    .map(|(_, cost)| cost)
}

fn ours(search: &mut BestFirst, grid: &Grid, s: Point, g: Point) -> Option<f64> {
    search.restart_on(grid, s, g).unwrap();
    search.run_to_end().length
}

/// Seconds for one pass over the workload, best of `rounds`, alternating planners.
fn measure(work: &Workload, rounds: usize) -> (f64, f64, f64) {
    // The `pathfinding` crate breaks ties in favour of the larger G; do the same, so
    // both expand comparable sets of cells.
    let cfg = BestFirstConfig {
        tie: TieBreak::HighG,
        ..BestFirstConfig::astar(work.neighborhood)
    };
    let (g0, s0, e0) = &work.problems[0];
    let mut search = BestFirst::new(g0, *s0, *e0, cfg).unwrap();
    // Equal costs first: the comparison is only meaningful if both solve the same thing.
    for (grid, s, g) in &work.problems {
        let a = ours(&mut search, grid, *s, *g);
        let b = theirs(grid, *s, *g, work.neighborhood);
        assert_eq!(a.is_some(), b.is_some(), "{}: found differs", work.name);
        if let (Some(a), Some(b)) = (a, b) {
            let b = b as f64 / ORTHO as f64;
            assert!(
                (a - b).abs() < 1e-3 * a.max(1.0),
                "{}: {a} vs {b}",
                work.name
            );
        }
    }
    let (mut best_ours, mut best_fresh, mut best_theirs) = (f64::MAX, f64::MAX, f64::MAX);
    for _ in 0..rounds {
        let t = Instant::now();
        for (grid, s, g) in &work.problems {
            black_box(ours(&mut search, grid, *s, *g));
        }
        best_ours = best_ours.min(t.elapsed().as_secs_f64());

        let t = Instant::now();
        for (grid, s, g) in &work.problems {
            let mut fresh = BestFirst::new(grid, *s, *g, cfg).unwrap();
            black_box(fresh.run_to_end().length);
        }
        best_fresh = best_fresh.min(t.elapsed().as_secs_f64());

        let t = Instant::now();
        for (grid, s, g) in &work.problems {
            black_box(theirs(grid, *s, *g, work.neighborhood));
        }
        best_theirs = best_theirs.min(t.elapsed().as_secs_f64());
    }
    (best_ours, best_fresh, best_theirs)
}

/// The workloads; `quick` (under `cargo test`) keeps a few problems of each.
fn workloads(quick: bool) -> Vec<Workload> {
    let (maps, big) = if quick { (5, 2) } else { (100, 20) };
    let mut out = Vec::new();
    for rate in [0.10, 0.20, 0.35] {
        let (s, g) = (Point::new(0, 0), Point::new(79, 79));
        let problems = (0..maps)
            .map(|seed| (Grid::random(80, 80, rate, seed, &[s, g]).unwrap(), s, g))
            .collect();
        out.push(Workload {
            name: format!(
                "80×80, {:.0} % obstacles, corners, 4-connected, {maps} maps",
                rate * 100.0
            ),
            problems,
            neighborhood: Neighborhood::Four,
        });
    }
    // One 512×512 map, 20 problems between spread-out free cells.
    let grid = Grid::random(512, 512, 0.2, 7, &[]).unwrap();
    let mut problems = Vec::new();
    let mut k = 0u32;
    while problems.len() < big {
        let pick = |i: u32| Point::new((i * 7919 + 13) % 512, (i * 104_729 + 71) % 512);
        let (s, g) = (pick(2 * k), pick(2 * k + 1));
        k += 1;
        let free = |p: Point| !grid.is_blocked(grid.id(p));
        if free(s) && free(g) && Heuristic::Manhattan.estimate(s, g) > 256.0 {
            problems.push((grid.clone(), s, g));
        }
    }
    out.push(Workload {
        name: format!("512×512, 20 % obstacles, 8-connected, {big} problems"),
        problems,
        neighborhood: Neighborhood::Eight,
    });
    out
}

fn main() {
    // `cargo test --benches` runs this without `--bench`: a quick check that both agree.
    let full = std::env::args().any(|a| a == "--bench");
    let rounds = if full { 7 } else { 1 };
    println!("| workload | ours (searches/s) | ours, fresh buffers | pathfinding::astar | ratio (ours / pathfinding) |");
    println!("|---|---:|---:|---:|---:|");
    for work in workloads(!full) {
        let (a, f, b) = measure(&work, rounds);
        let n = work.problems.len() as f64;
        println!(
            "| {} | {:.0} | {:.0} | {:.0} | {:.1}× |",
            work.name,
            n / a,
            n / f,
            n / b,
            b / a
        );
    }
}
