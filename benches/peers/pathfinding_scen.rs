//! The peer of `cosine-astar scen`: the `pathfinding` crate's `astar` over the same
//! Moving AI map and scenario files, as a whole program, so the two can be timed and
//! counted (callgrind) side by side as users run them.
//!
//! ```text
//! cargo build --release --example pathfinding_scen
//! target/release/examples/pathfinding_scen FILE.map FILE.map.scen 4|8 > out.jsonl
//! ```
//!
//! The peer's best shot, as its documentation shows `astar` used: integer costs (10000
//! a straight step, 14142 a diagonal one), the integer Manhattan or octile heuristic,
//! successors handed back as a non-allocating iterator over the grid's own neighbour
//! array, and a release build. Its queue breaks ties on equal F towards the larger G;
//! `cosine-astar scen --tie high-g` does the same, so both expand the same cells (up to
//! ties of equal F and G, which the crate's heap leaves unordered). It prints one JSON
//! line per problem (`expanded` counts the goal, as `cosine-astar` does) and a summary
//! on stderr.

// The `pathfinding` crate is a native-only dev-dependency; under wasm this is empty.
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    peer::main()
}

#[cfg(not(target_arch = "wasm32"))]
mod peer {
    use std::io::{BufWriter, Write};

    use cosine_astar::grid::{Grid, Neighborhood};
    use cosine_astar::movingai::{parse_map, parse_scen};

    /// Fixed-point step costs: the crate needs integer (`Ord`) costs.
    const ORTHO: u64 = 10_000;
    const DIAG: u64 = 14_142;

    pub fn main() {
        let args: Vec<String> = std::env::args().skip(1).collect();
        if args.len() != 3 {
            eprintln!("usage: pathfinding_scen FILE.map FILE.map.scen 4|8");
            std::process::exit(2);
        }
        let read = |p: &str| {
            std::fs::read_to_string(p).unwrap_or_else(|e| {
                eprintln!("{p}: {e}");
                std::process::exit(1)
            })
        };
        let grid: Grid = parse_map(&read(&args[0])).unwrap_or_else(|e| {
            eprintln!("{}: {e}", args[0]);
            std::process::exit(1)
        });
        let problems = parse_scen(&read(&args[1])).unwrap_or_else(|e| {
            eprintln!("{}: {e}", args[1]);
            std::process::exit(1)
        });
        let nb = match args[2].as_str() {
            "4" => Neighborhood::Four,
            "8" => Neighborhood::Eight,
            other => {
                eprintln!("neighbourhood must be 4 or 8, got {other}");
                std::process::exit(2)
            }
        };
        let w = grid.width();
        let mut out = BufWriter::new(std::io::stdout().lock());
        let (mut found, mut total_expanded) = (0usize, 0u64);
        for (line, p) in problems.iter().enumerate() {
            if p.check_map(&grid).is_err()
                || grid.check_endpoint(p.start, "start").is_err()
                || grid.check_endpoint(p.goal, "goal").is_err()
            {
                eprintln!("problem {line}: bad endpoints or map size");
                std::process::exit(1);
            }
            let goal = grid.id(p.goal);
            let (gx, gy) = (p.goal.x as i64, p.goal.y as i64);
            let mut expanded = 1u64; // the goal, which `astar` pops without expanding
            let result = pathfinding::prelude::astar(
                &grid.id(p.start),
                |&id| {
                    expanded += 1;
                    grid.neighbors(id, nb)
                        .map(|(n, c)| (n, if c > 1.0 { DIAG } else { ORTHO }))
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
            );
            let length = result.map(|(_, cost)| cost as f64 / ORTHO as f64);
            if length.is_none() {
                expanded -= 1;
            }
            found += length.is_some() as usize;
            total_expanded += expanded;
            let length = length.map_or("null".to_string(), |l| l.to_string());
            writeln!(
                out,
                "{{\"expanded\":{expanded},\"found\":{},\"length\":{length},\"line\":{line}}}",
                length != "null"
            )
            .expect("writing the results");
        }
        out.flush().expect("writing the results");
        eprintln!(
            "pathfinding::astar: {} problems, {found} found, mean {:.1} expanded",
            problems.len(),
            total_expanded as f64 / problems.len().max(1) as f64
        );
    }
}
