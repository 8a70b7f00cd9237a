//! Property tests of every planner on random grids, with the `pathfinding` crate as an
//! independent oracle.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::planner::{plan, solve, Algorithm, PlannerOptions};
use cosine_astar::search::{CellState, Event, FilterMode, Outcome, StepSearch, TieBreak};
use proptest::prelude::*;

/// A random grid with free start and goal.
#[derive(Debug, Clone)]
struct Case {
    grid: Grid,
    start: Point,
    goal: Point,
    neighborhood: Neighborhood,
}

fn case() -> impl Strategy<Value = Case> {
    (
        1u32..=64,
        1u32..=64,
        0.0f64..0.5,
        any::<u64>(),
        any::<bool>(),
        any::<[u32; 4]>(),
    )
        .prop_map(|(w, h, rate, seed, eight, r)| {
            let start = Point::new(r[0] % w, r[1] % h);
            let goal = Point::new(r[2] % w, r[3] % h);
            // Tiny grids may have no room for round(rate × cells) obstacles.
            let grid = Grid::random(w, h, rate, seed, &[start, goal])
                .unwrap_or_else(|_| Grid::new(w, h).unwrap());
            let neighborhood = if eight {
                Neighborhood::Eight
            } else {
                Neighborhood::Four
            };
            Case {
                grid,
                start,
                goal,
                neighborhood,
            }
        })
}

/// [`case`] on grids of at most 12×12.
fn small_case() -> impl Strategy<Value = Case> {
    case().prop_map(|c| {
        let (w, h) = (c.grid.width().min(12), c.grid.height().min(12));
        let start = Point::new(c.start.x % w, c.start.y % h);
        let goal = Point::new(c.goal.x % w, c.goal.y % h);
        let mut cells = Vec::with_capacity((w * h) as usize);
        for y in 0..h {
            for x in 0..w {
                let p = Point::new(x, y);
                cells.push(p != start && p != goal && c.grid.is_blocked(c.grid.id(p)));
            }
        }
        Case {
            grid: Grid::from_cells(w, h, cells).unwrap(),
            start,
            goal,
            neighborhood: c.neighborhood,
        }
    })
}

fn options(algorithm: Algorithm, neighborhood: Neighborhood) -> PlannerOptions {
    PlannerOptions {
        neighborhood,
        ..PlannerOptions::new(algorithm)
    }
}

/// The ground truth for the neighbourhood: BFS on 4, Dijkstra on 8.
fn truth(c: &Case) -> Outcome {
    let algo = match c.neighborhood {
        Neighborhood::Four => Algorithm::Bfs,
        Neighborhood::Eight => Algorithm::Dijkstra,
    };
    solve(&c.grid, c.start, c.goal, &options(algo, c.neighborhood)).unwrap()
}

/// Checks that `path` is a legal walk from start to goal and returns its cost.
fn check_path(c: &Case, path: &[Point]) -> f64 {
    assert_eq!(path.first(), Some(&c.start));
    assert_eq!(path.last(), Some(&c.goal));
    let mut cost = 0.0;
    for pair in path.windows(2) {
        let (a, b) = (c.grid.id(pair[0]), c.grid.id(pair[1]));
        let step = c
            .grid
            .neighbors(a, c.neighborhood)
            .find(|&(n, _)| n == b)
            .unwrap_or_else(|| panic!("{} → {} is not a legal move", pair[0], pair[1]));
        cost += step.1;
    }
    for &p in path {
        assert!(!c.grid.is_blocked(c.grid.id(p)), "{p} is blocked");
    }
    cost
}

/// The `pathfinding` crate's Dijkstra, costs in millionths of a step.
fn oracle(c: &Case) -> Option<f64> {
    let grid = &c.grid;
    let (start, goal) = (grid.id(c.start), grid.id(c.goal));
    pathfinding::prelude::dijkstra(
        &start,
        |&id| {
            grid.neighbors(id, c.neighborhood)
                .map(|(n, cost)| (n, (cost * 1e6).round() as u64))
                .collect::<Vec<_>>()
        },
        |&id| id == goal,
    )
    .map(|(_, cost)| cost as f64 / 1e6)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-6 * a.max(1.0)
}

/// A finished search ends the way every planner ends, through its frame: a `found` event
/// saying the path's cost and cell count, the path in `path()`, every cell of it marked
/// path; or `exhausted` and no path.
fn ends_through_the_frame(s: &impl StepSearch, events: &[Event]) -> Result<(), TestCaseError> {
    match events.last() {
        Some(&Event::Found { length, cells }) => {
            prop_assert_eq!(s.length(), Some(length));
            prop_assert_eq!(s.path().len(), cells as usize);
            let grid = s.grid();
            prop_assert_eq!(s.path().first(), Some(&grid.id(s.start())));
            prop_assert_eq!(s.path().last(), Some(&grid.id(s.goal())));
            for &c in s.path() {
                prop_assert_eq!(s.states()[c as usize], CellState::Path as u8);
            }
        }
        Some(Event::Exhausted) => {
            prop_assert!(s.path().is_empty() && s.length().is_none());
        }
        other => prop_assert!(false, "ended with {:?}", other),
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn ground_truth_agrees_with_the_pathfinding_crate(c in case()) {
        let t = truth(&c);
        let o = oracle(&c);
        prop_assert_eq!(t.found, o.is_some());
        if let (Some(a), Some(b)) = (t.length, o) {
            prop_assert!((a - b).abs() < 1e-3, "ours {} oracle {}", a, b);
            prop_assert!(close(check_path(&c, &t.path), a));
        }
    }

    #[test]
    fn complete_planners_find_a_path_exactly_when_one_exists(c in case()) {
        let t = truth(&c);
        for algo in [Algorithm::Astar, Algorithm::CpAstar, Algorithm::Improved, Algorithm::Dijkstra] {
            let mut o = options(algo, c.neighborhood);
            o.filter = FilterMode::Deferred;
            let r = solve(&c.grid, c.start, c.goal, &o).unwrap();
            prop_assert_eq!(r.found, t.found, "{}", o.describe());
            if let Some(len) = r.length {
                prop_assert!(close(check_path(&c, &r.path), len));
                prop_assert!(len >= t.length.unwrap() - 1e-9);
            }
        }
    }

    #[test]
    fn astar_is_optimal_under_every_tie_break(c in case()) {
        let t = truth(&c);
        for tie in TieBreak::ALL {
            let o = PlannerOptions { tie: *tie, ..options(Algorithm::Astar, c.neighborhood) };
            let r = solve(&c.grid, c.start, c.goal, &o).unwrap();
            prop_assert_eq!(r.found, t.found);
            if let (Some(a), Some(b)) = (r.length, t.length) {
                prop_assert!(close(a, b), "{}: {} vs optimum {}", o.describe(), a, b);
            }
        }
    }

    #[test]
    fn strict_improved_fails_only_where_it_filtered(c in case()) {
        let t = truth(&c);
        let r = solve(&c.grid, c.start, c.goal, &options(Algorithm::Improved, c.neighborhood)).unwrap();
        if let Some(len) = r.length {
            prop_assert!(close(check_path(&c, &r.path), len));
            prop_assert!(len >= t.length.unwrap() - 1e-9);
        } else if t.found {
            prop_assert!(r.counters.filtered > 0, "a failure with nothing filtered");
        }
    }

    /// Every planner but ACO and MILP (which have their own, on smaller grids, below).
    #[test]
    fn stepping_equals_solving_and_is_deterministic(c in case(), algo in 0usize..5) {
        let algo = Algorithm::ALL[algo];
        let o = options(algo, c.neighborhood);
        let mut a = plan(&c.grid, c.start, c.goal, &o).unwrap();
        let events_a: Vec<Event> = a.by_ref().collect();
        let events_b: Vec<Event> = plan(&c.grid, c.start, c.goal, &o).unwrap().collect();
        prop_assert_eq!(&events_a, &events_b);
        prop_assert_eq!(a.outcome(), solve(&c.grid, c.start, c.goal, &o).unwrap());
        let ended = matches!(events_a.last(), Some(Event::Found { .. } | Event::Exhausted));
        prop_assert!(ended, "the last event must be found or exhausted");
        prop_assert_eq!(a.counters().events, events_a.len() as u64);
        ends_through_the_frame(&a, &events_a)?;
    }

    /// ACO (a small colony) and MILP (grids of at most 12×12, where a solve takes
    /// milliseconds): the same property.
    #[test]
    fn aco_and_milp_stepping_equals_solving(c in small_case(), milp in any::<bool>()) {
        let o = if milp {
            options(Algorithm::Milp, c.neighborhood)
        } else {
            PlannerOptions {
                aco: cosine_astar::aco::AcoOptions {
                    ants: 4,
                    iterations: 3,
                    ..Default::default()
                },
                ..options(Algorithm::Aco, c.neighborhood)
            }
        };
        let mut a = plan(&c.grid, c.start, c.goal, &o).unwrap();
        let events_a: Vec<Event> = a.by_ref().collect();
        let events_b: Vec<Event> = plan(&c.grid, c.start, c.goal, &o).unwrap().collect();
        prop_assert_eq!(&events_a, &events_b);
        prop_assert_eq!(a.outcome(), solve(&c.grid, c.start, c.goal, &o).unwrap());
        prop_assert_eq!(a.counters().events, events_a.len() as u64);
        ends_through_the_frame(&a, &events_a)?;
        let t = truth(&c);
        if milp {
            // The exact model: the optimum, found exactly when a path exists.
            prop_assert_eq!(a.outcome().found, t.found);
            if let (Some(x), Some(y)) = (a.outcome().length, t.length) {
                prop_assert!((x - y).abs() < 1e-6, "MILP {x} vs {y}");
            }
        } else if let (Some(x), Some(y)) = (a.outcome().length, t.length) {
            prop_assert!(x >= y - 1e-9, "ACO {x} shorter than optimal {y}");
        }
    }

    #[test]
    fn improved_without_its_terms_is_plain_astar(c in case()) {
        let plain = options(Algorithm::Astar, c.neighborhood);
        let bare = PlannerOptions {
            cosine: false,
            filter: FilterMode::Off,
            ..options(Algorithm::Improved, c.neighborhood)
        };
        let a: Vec<Event> = plan(&c.grid, c.start, c.goal, &plain).unwrap().collect();
        let b: Vec<Event> = plan(&c.grid, c.start, c.goal, &bare).unwrap().collect();
        prop_assert_eq!(a, b);
    }
}

/// CP-A*'s cross-product term is not admissible on large maps. Whether that costs
/// optimality is measured here rather than assumed: every path must still be at least
/// optimal and found exactly when BFS finds one.
#[test]
fn cp_astar_is_complete_and_never_shorter_than_optimal() {
    let (mut worse, mut total) = (0, 0);
    for seed in 0..200 {
        let (s, g) = (Point::new(0, 0), Point::new(63, 63));
        let grid = Grid::random(64, 64, 0.3, seed, &[s, g]).unwrap();
        let c = Case {
            grid,
            start: s,
            goal: g,
            neighborhood: Neighborhood::Four,
        };
        let t = truth(&c);
        let r = solve(
            &c.grid,
            s,
            g,
            &options(Algorithm::CpAstar, Neighborhood::Four),
        )
        .unwrap();
        assert_eq!(r.found, t.found);
        if let (Some(a), Some(b)) = (r.length, t.length) {
            total += 1;
            assert!(a >= b);
            worse += (a > b + 1e-9) as u32;
        }
    }
    assert!(total > 50);
    eprintln!("CP-A* longer than optimal on {worse} of {total} maps");
}
