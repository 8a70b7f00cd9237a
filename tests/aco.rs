//! ACO: every path it returns is a valid walk from start to goal, and a seed fixes the run.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::aco::{Aco, AcoOptions};
use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::planner::{plan, solve, Algorithm, PlannerOptions};
use cosine_astar::search::{CellState, Event, StepSearch};
use proptest::prelude::*;

/// Checks that `path` starts at `s`, ends at `g`, moves between free neighbours, never
/// repeats a cell, and costs `length`.
fn assert_valid(grid: &Grid, s: Point, g: Point, path: &[Point], length: f64, nb: Neighborhood) {
    assert_eq!(path.first(), Some(&s));
    assert_eq!(path.last(), Some(&g));
    let mut seen = vec![false; grid.len()];
    let mut cost = 0.0;
    for w in path.windows(2) {
        let (a, b) = (grid.id(w[0]), grid.id(w[1]));
        let step = grid.neighbors(a, nb).find(|&(c, _)| c == b);
        let (_, c) = step.unwrap_or_else(|| panic!("{} → {} is not a move", w[0], w[1]));
        cost += c;
    }
    for &p in path {
        let id = grid.id(p) as usize;
        assert!(!grid.is_blocked(id as u32), "{p} is blocked");
        assert!(!seen[id], "{p} visited twice");
        seen[id] = true;
    }
    assert!(
        (cost - length).abs() < 1e-9,
        "cost {cost} vs length {length}"
    );
}

fn small() -> AcoOptions {
    AcoOptions {
        ants: 4,
        iterations: 4,
        ..AcoOptions::default()
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn path_is_valid_or_none(seed in 0u64..10_000, rate in 0.0f64..0.5, eight in any::<bool>(), aco_seed in 0u64..1000) {
        let (s, g) = (Point::new(0, 0), Point::new(14, 11));
        let grid = Grid::random(15, 12, rate, seed, &[s, g]).unwrap();
        let nb = if eight { Neighborhood::Eight } else { Neighborhood::Four };
        let opts = PlannerOptions {
            algorithm: Algorithm::Aco,
            neighborhood: nb,
            aco: AcoOptions { seed: aco_seed, ..small() },
            ..PlannerOptions::default()
        };
        let out = solve(&grid, s, g, &opts).unwrap();
        let reachable = solve(&grid, s, g, &PlannerOptions { algorithm: Algorithm::Dijkstra, ..opts }).unwrap();
        match out.length {
            Some(l) => {
                assert_valid(&grid, s, g, &out.path, l, nb);
                prop_assert!(l >= reachable.length.unwrap() - 1e-9);
            }
            None => {
                prop_assert!(out.path.is_empty());
                // With backtracking an ant explores its whole component: it fails only
                // when the goal is unreachable.
                prop_assert!(!reachable.found);
            }
        }
    }

    #[test]
    fn same_seed_same_run(seed in 0u64..10_000, aco_seed in 0u64..1000) {
        let (s, g) = (Point::new(0, 0), Point::new(19, 19));
        let grid = Grid::random(20, 20, 0.25, seed, &[s, g]).unwrap();
        let opts = AcoOptions { seed: aco_seed, ..small() };
        let a: Vec<Event> = Aco::new(&grid, s, g, Neighborhood::Four, opts).unwrap().collect();
        let b: Vec<Event> = Aco::new(&grid, s, g, Neighborhood::Four, opts).unwrap().collect();
        prop_assert_eq!(a, b);
    }
}

#[test]
fn seeds_differ_and_events_tell_the_story() {
    let (s, g) = (Point::new(0, 0), Point::new(29, 29));
    let grid = Grid::random(30, 30, 0.25, 11, &[s, g]).unwrap();
    let runs: Vec<Vec<Event>> = (0..4)
        .map(|seed| {
            let opts = AcoOptions { seed, ..small() };
            Aco::new(&grid, s, g, Neighborhood::Four, opts)
                .unwrap()
                .collect()
        })
        .collect();
    assert!(runs.windows(2).any(|w| w[0] != w[1]), "seed has no effect");

    let events = &runs[0];
    let iterations: Vec<u32> = events
        .iter()
        .filter_map(|e| match e {
            Event::Iteration { index, .. } => Some(*index),
            _ => None,
        })
        .collect();
    assert_eq!(iterations, vec![0, 1, 2, 3]);
    let done = events
        .iter()
        .filter(|e| matches!(e, Event::AntDone { .. }))
        .count();
    assert_eq!(done, 16);
    assert!(matches!(
        events.last(),
        Some(Event::Found { .. }) | Some(Event::Exhausted)
    ));
    // Every move is to a neighbour of the previous cell, or back onto the start.
    let mut at: Option<u32> = None;
    for e in events {
        match *e {
            Event::AntMove { cell, .. } => {
                if let Some(prev) = at {
                    let near = grid
                        .neighbors(prev, Neighborhood::Four)
                        .any(|(c, _)| c == cell);
                    assert!(near, "jump {prev} → {cell}");
                } else {
                    assert_eq!(cell, grid.id(s));
                }
                at = Some(cell);
                assert_eq!(e.cell(), Some(cell));
                assert_eq!(e.kind(), "ant-move");
            }
            Event::AntDone { .. } => at = None,
            _ => {}
        }
    }
}

#[test]
fn planner_gives_aco_with_pheromone_and_states() {
    let (s, g) = (Point::new(0, 0), Point::new(9, 9));
    let bfs = PlannerOptions::new(Algorithm::Bfs);
    let grid = (0..)
        .map(|seed| Grid::random(10, 10, 0.2, seed, &[s, g]).unwrap())
        .find(|grid| solve(grid, s, g, &bfs).unwrap().found)
        .unwrap();
    let opts = PlannerOptions {
        algorithm: Algorithm::Aco,
        aco: small(),
        ..PlannerOptions::default()
    };
    let mut search = plan(&grid, s, g, &opts).unwrap();
    assert!(search
        .as_aco()
        .is_some_and(|a| a.pheromone().iter().all(|&x| x == 1.0)));
    let out = search.run_to_end();
    assert!(out.found);
    let tau = search.as_aco().unwrap().pheromone();
    // Cells on the best path got pheromone; walls never do.
    let on_path = grid.id(out.path[1]) as usize;
    assert!(tau[on_path] > 1.0);
    for (c, &b) in grid.cells().iter().enumerate() {
        if b {
            assert!(tau[c] < 1.0);
            assert_eq!(search.states()[c], CellState::Blocked as u8);
        }
    }
    for p in &out.path {
        assert_eq!(search.states()[grid.id(*p) as usize], CellState::Path as u8);
    }
    assert!(opts.describe().contains("4 ants × 4 iterations"));
    // A* searches lay no pheromone.
    let astar = plan(&grid, s, g, &PlannerOptions::new(Algorithm::Astar)).unwrap();
    assert!(astar.as_aco().is_none());
}

#[test]
fn options_deserialise_with_defaults() {
    let opts: PlannerOptions =
        serde_json::from_str(r#"{"algorithm":"aco","aco":{"ants":3}}"#).unwrap();
    assert_eq!(opts.algorithm, Algorithm::Aco);
    assert_eq!(opts.aco.ants, 3);
    assert_eq!(opts.aco.iterations, AcoOptions::default().iterations);
    assert!(serde_json::from_str::<PlannerOptions>(r#"{"aco":{"antz":3}}"#).is_err());
    let bad = PlannerOptions {
        algorithm: Algorithm::Aco,
        aco: AcoOptions {
            iterations: 0,
            ..AcoOptions::default()
        },
        ..PlannerOptions::default()
    };
    let grid = Grid::new(3, 3).unwrap();
    assert!(plan(&grid, Point::new(0, 0), Point::new(2, 2), &bad).is_err());
}
