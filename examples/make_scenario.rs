//! Writes a random map and a Moving AI scenario for it, with the project's own generator
//! (`Grid::random`) and reference lengths from an 8-connected Dijkstra (octile costs, no
//! corner cutting: the Moving AI rules, the same moves as `--neighborhood 8`).
//!
//! ```text
//! cargo run --release --example make_scenario -- SIZE RATE SEED buckets|pairs N OUT_STEM
//! ```
//!
//! `buckets N`: the Moving AI layout, buckets of 10 problems by ⌊optimal / 4⌋, buckets
//! 0..N (`random512-10-0` has 178 buckets, 1,780 problems); `pairs N`: N problems between
//! random cells that are connected (any length). Writes `OUT_STEM.map` and
//! `OUT_STEM.map.scen`. Benchmarks use it for an *equivalent* of the Moving AI maps (same
//! size, obstacle rate and layout): there is no network here to fetch the originals.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::fmt::Write as _;

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::movingai::write_map;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Octile distances from `from` to every cell (∞ where unreachable).
fn dijkstra(grid: &Grid, from: u32, dist: &mut Vec<f64>) {
    dist.clear();
    dist.resize(grid.len(), f64::INFINITY);
    let mut heap = BinaryHeap::new();
    dist[from as usize] = 0.0;
    heap.push(Reverse((0u64, from)));
    while let Some(Reverse((bits, c))) = heap.pop() {
        let d = f64::from_bits(bits);
        if d > dist[c as usize] {
            continue;
        }
        for (n, cost) in grid.neighbors(c, Neighborhood::Eight) {
            let nd = d + cost;
            if nd < dist[n as usize] {
                dist[n as usize] = nd;
                // Non-negative doubles order like their bits.
                heap.push(Reverse((nd.to_bits(), n)));
            }
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: make_scenario SIZE RATE SEED buckets|pairs N OUT_STEM";
    if args.len() != 6 {
        eprintln!("{usage}");
        std::process::exit(2);
    }
    let parse = |i: usize| -> f64 {
        args[i].parse().unwrap_or_else(|_| {
            eprintln!("{usage}: `{}` is not a number", args[i]);
            std::process::exit(2)
        })
    };
    let (size, rate, seed) = (parse(0) as u32, parse(1), parse(2) as u64);
    let (mode, n, stem) = (args[3].as_str(), parse(4) as usize, &args[5]);
    let grid = Grid::random(size, size, rate, seed, &[]).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(2)
    });
    let name = std::path::Path::new(stem)
        .file_name()
        .map(|f| format!("{}.map", f.to_string_lossy()))
        .unwrap_or_default();
    let free: Vec<u32> = (0..grid.len() as u32)
        .filter(|&c| !grid.is_blocked(c))
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5ce7_a510);
    let mut dist = Vec::new();
    // (bucket, start, goal, length)
    let mut problems: Vec<(usize, u32, u32, f64)> = Vec::new();
    match mode {
        "buckets" => {
            let mut need = vec![10usize; n];
            let mut candidates: Vec<Vec<u32>> = vec![Vec::new(); n];
            let mut starts = 0;
            while need.iter().any(|&k| k > 0) && starts < 20_000 {
                starts += 1;
                let s = free[rng.random_range(0..free.len())];
                dijkstra(&grid, s, &mut dist);
                for c in &mut candidates {
                    c.clear();
                }
                for (c, &d) in dist.iter().enumerate() {
                    let b = (d / 4.0) as usize;
                    if d.is_finite() && c as u32 != s && b < n && need[b] > 0 {
                        candidates[b].push(c as u32);
                    }
                }
                // One goal per bucket per start, so that starts vary within a bucket.
                for b in 0..n {
                    if need[b] > 0 && !candidates[b].is_empty() {
                        let g = candidates[b][rng.random_range(0..candidates[b].len())];
                        problems.push((b, s, g, dist[g as usize]));
                        need[b] -= 1;
                    }
                }
            }
            problems.sort_by_key(|p| p.0);
        }
        "pairs" => {
            let mut last = u32::MAX;
            while problems.len() < n {
                let s = free[rng.random_range(0..free.len())];
                if s != last {
                    dijkstra(&grid, s, &mut dist);
                    last = s;
                }
                let g = free[rng.random_range(0..free.len())];
                let d = dist[g as usize];
                if g != s && d.is_finite() {
                    problems.push(((d / 4.0) as usize, s, g, d));
                }
            }
        }
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    }
    let mut scen = String::from("version 1\n");
    for &(b, s, g, d) in &problems {
        let (s, g): (Point, Point) = (grid.point(s), grid.point(g));
        writeln!(
            scen,
            "{b}\t{name}\t{size}\t{size}\t{}\t{}\t{}\t{}\t{d:.8}",
            s.x, s.y, g.x, g.y
        )
        .expect("writing to a String");
    }
    let write = |path: String, text: &str| {
        std::fs::write(&path, text).unwrap_or_else(|e| {
            eprintln!("{path}: {e}");
            std::process::exit(1)
        })
    };
    write(format!("{stem}.map"), &write_map(&grid));
    write(format!("{stem}.map.scen"), &scen);
    eprintln!(
        "{stem}.map: {size}×{size}, {} blocked; {stem}.map.scen: {} problems",
        grid.blocked_count(),
        problems.len()
    );
}
