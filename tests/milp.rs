//! The MILP planner: exact lengths against BFS/Dijkstra, "no path" exactly when BFS
//! finds none, the model size of hand-made maps, the size limit, sliced solving and a
//! path extraction that survives cycles in a solution.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use std::time::Duration;

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::milp::{extract_path, Milp, Model, PathError, Status, MAX_CELLS};
use cosine_astar::planner::{plan, solve, Algorithm, PlannerOptions};
use cosine_astar::search::{CellState, Event, StepSearch};
use cosine_astar::Error;

fn options(algorithm: Algorithm, neighborhood: Neighborhood) -> PlannerOptions {
    PlannerOptions {
        neighborhood,
        ..PlannerOptions::new(algorithm)
    }
}

/// A small deterministic generator for endpoints (the maps come from `Grid::random`).
fn lcg(state: &mut u64) -> u32 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 33) as u32
}

/// Checks that `path` is a legal walk from `start` to `goal` whose cost is `length`.
fn assert_legal(
    grid: &Grid,
    nb: Neighborhood,
    path: &[Point],
    start: Point,
    goal: Point,
    length: f64,
) {
    assert_eq!(path.first(), Some(&start));
    assert_eq!(path.last(), Some(&goal));
    let mut cost = 0.0;
    for w in path.windows(2) {
        let (a, b) = (grid.id(w[0]), grid.id(w[1]));
        let step = grid.neighbors(a, nb).find(|&(n, _)| n == b);
        let Some((_, c)) = step else {
            panic!(
                "{} → {} is not a move of the {}-neighbourhood",
                w[0],
                w[1],
                u8::from(nb)
            );
        };
        cost += c;
    }
    assert!(
        (cost - length).abs() < 1e-9,
        "path cost {cost} ≠ reported {length}"
    );
}

#[test]
fn milp_length_equals_bfs_and_dijkstra_on_random_maps() {
    let mut rng = 12345u64;
    let mut found = [0usize; 2];
    let mut missing = [0usize; 2];
    for (k, nb) in [Neighborhood::Four, Neighborhood::Eight]
        .into_iter()
        .enumerate()
    {
        let reference = if nb == Neighborhood::Four {
            Algorithm::Bfs
        } else {
            Algorithm::Dijkstra
        };
        for case in 0..150u64 {
            let (w, h) = (4 + lcg(&mut rng) % 27, 3 + lcg(&mut rng) % 24);
            let rate = [0.0, 0.15, 0.3, 0.4][case as usize % 4];
            let start = Point::new(lcg(&mut rng) % w, lcg(&mut rng) % h);
            let goal = Point::new(lcg(&mut rng) % w, lcg(&mut rng) % h);
            let grid = Grid::random(w, h, rate, case, &[start, goal]).unwrap();
            let exact = solve(&grid, start, goal, &options(reference, nb)).unwrap();
            let bfs = solve(&grid, start, goal, &options(Algorithm::Bfs, nb)).unwrap();
            let mut milp = Milp::new(&grid, start, goal, nb).unwrap();
            let out = milp.run_to_end();
            let label = format!(
                "{w}×{h} rate {rate} seed {case} {start}→{goal} {}-conn",
                u8::from(nb)
            );
            assert_eq!(out.found, bfs.found, "{label}: found differs from BFS");
            match (out.length, exact.length) {
                (Some(a), Some(b)) => {
                    assert!(
                        (a - b).abs() < 1e-9,
                        "{label}: MILP {a} vs {} {b}",
                        reference.name()
                    );
                    assert_legal(&grid, nb, &out.path, start, goal, a);
                    assert_eq!(milp.status(), &Status::Optimal, "{label}");
                    assert_eq!(milp.stats().off_path_moves, 0, "{label}");
                    // Total unimodularity at work: the root LP is already integral.
                    assert_eq!(milp.stats().nodes, 0, "{label}: branch & bound was needed");
                    let objective = milp.stats().objective.unwrap();
                    assert!(
                        (objective - a).abs() < 1e-6,
                        "{label}: objective {objective}"
                    );
                    found[k] += 1;
                }
                (None, None) => {
                    assert_eq!(milp.status(), &Status::Infeasible, "{label}");
                    assert!(out.path.is_empty());
                    missing[k] += 1;
                }
                (a, b) => panic!("{label}: MILP {a:?} vs {} {b:?}", reference.name()),
            }
        }
    }
    // The sample must contain both kinds of case for both neighbourhoods.
    assert!(found.iter().all(|&n| n > 10), "found {found:?}");
    assert!(missing.iter().all(|&n| n > 2), "no path {missing:?}");
}

/// The hand-made map (`#` blocked):
///
/// ```text
///   x=0 1 2 3
/// y=0 . . # .
/// y=1 . . . #
/// ```
fn tiny() -> Grid {
    let b = [false, false, true, false, false, false, false, true];
    Grid::from_cells(4, 2, b.to_vec()).unwrap()
}

#[test]
fn tiny_map_model_has_the_counted_variables_and_constraints() {
    let grid = tiny();
    let (s, e) = (Point::new(0, 0), Point::new(2, 1));
    // Free cells: (0,0) (1,0) (3,0) (0,1) (1,1) (2,1) → 6 constraints, the isolated
    // (3,0) included (its row reads 0 = 0).
    // 4-connected adjacent free pairs: (0,0)-(1,0), (0,0)-(0,1), (1,0)-(1,1),
    // (0,1)-(1,1), (1,1)-(2,1) → 5 pairs, 2 directions each → 10 variables.
    let four = Model::new(&grid, s, e, Neighborhood::Four).unwrap();
    assert_eq!((four.variables(), four.constraints()), (10, 6));
    // 8-connected adds the diagonals whose two orthogonal cells are free:
    // (0,0)-(1,1) and (1,0)-(0,1); not (1,0)-(2,1) ((2,0) is blocked) nor (2,1)-(3,0)
    // ((2,0), (3,1) blocked) → 7 pairs → 14 variables, still 6 constraints.
    let eight = Model::new(&grid, s, e, Neighborhood::Eight).unwrap();
    assert_eq!((eight.variables(), eight.constraints()), (14, 6));
    let diagonals = eight.arcs().iter().filter(|a| a.cost > 1.0).count();
    assert_eq!(diagonals, 4);
    // Right-hand sides: 1 at the start, −1 at the goal, 0 elsewhere.
    let b: Vec<f64> = four.rows().iter().map(|&c| four.supply(c)).collect();
    assert_eq!(b, [1.0, 0.0, 0.0, 0.0, 0.0, -1.0]);
    // Every variable appears in exactly two rows, with +1 and −1 (incidence matrix).
    for a in eight.arcs() {
        assert!(eight.rows().contains(&a.from) && eight.rows().contains(&a.to));
        assert_ne!(a.from, a.to);
    }
}

#[test]
fn tiny_map_solves_in_both_neighbourhoods_and_the_isolated_cell_has_no_path() {
    let grid = tiny();
    let (s, e) = (Point::new(0, 0), Point::new(2, 1));
    let four = solve(&grid, s, e, &options(Algorithm::Milp, Neighborhood::Four)).unwrap();
    assert_eq!(four.length, Some(3.0));
    let eight = solve(&grid, s, e, &options(Algorithm::Milp, Neighborhood::Eight)).unwrap();
    assert_eq!(
        eight.path,
        [Point::new(0, 0), Point::new(1, 1), Point::new(2, 1)]
    );
    assert!((eight.length.unwrap() - (1.0 + 2f64.sqrt())).abs() < 1e-12);
    let mut milp = Milp::new(&grid, s, Point::new(3, 0), Neighborhood::Four).unwrap();
    assert_eq!(milp.next(), Some(Event::Exhausted));
    assert_eq!(milp.next(), None);
    assert_eq!(milp.status(), &Status::Infeasible);
    assert!(milp.is_finished() && milp.path().is_empty() && milp.length().is_none());
}

#[test]
fn the_search_emits_one_event_and_marks_the_path() {
    let (s, e) = (Point::new(0, 0), Point::new(11, 8));
    // The first seed whose map has a path (BFS decides).
    let grid = (0..)
        .map(|seed| Grid::random(12, 9, 0.2, seed, &[s, e]).unwrap())
        .find(|g| {
            solve(g, s, e, &options(Algorithm::Bfs, Neighborhood::Four))
                .unwrap()
                .found
        })
        .unwrap();
    let opts = options(Algorithm::Milp, Neighborhood::Four);
    let mut search = plan(&grid, Point::new(0, 0), Point::new(11, 8), &opts).unwrap();
    let before: Vec<u8> = search.states().to_vec();
    assert!(before.iter().all(|&b| b <= CellState::Blocked as u8));
    assert!(!search.is_finished());
    let events: Vec<Event> = search.by_ref().collect();
    assert_eq!(events.len(), 1);
    let Event::Found { length, cells } = events[0] else {
        panic!("expected Found, got {:?}", events[0]);
    };
    assert!(search.is_finished());
    assert_eq!(search.counters().events, 1);
    assert_eq!(cells as usize, search.path().len());
    assert_eq!(search.length(), Some(length));
    for (i, (&now, &was)) in search.states().iter().zip(&before).enumerate() {
        let on_path = search.path().contains(&(i as u32));
        assert_eq!(now == CellState::Path as u8, on_path, "cell {i}");
        if !on_path {
            assert_eq!(now, was, "cell {i}");
        }
    }
    // inspect() gives cost along the path and the previous path cell as parent.
    let path = search.path().to_vec();
    let last = search.cell_info(*path.last().unwrap());
    assert_eq!(last.g, Some(length));
    assert_eq!(last.parent, Some(grid.point(path[path.len() - 2])));
    assert_eq!(search.cell_info(path[0]).parent, None);
}

#[test]
fn start_equal_to_goal_is_a_one_cell_path() {
    let grid = Grid::new(5, 5).unwrap();
    let p = Point::new(2, 3);
    let out = solve(&grid, p, p, &options(Algorithm::Milp, Neighborhood::Eight)).unwrap();
    assert_eq!((out.length, out.path), (Some(0.0), vec![p]));
}

#[test]
fn sizes_beyond_80_by_80_and_bad_endpoints_are_clear_errors() {
    let ok = Grid::new(80, 80).unwrap();
    assert_eq!(ok.len(), MAX_CELLS);
    let model = Model::new(
        &ok,
        Point::new(0, 0),
        Point::new(79, 79),
        Neighborhood::Four,
    )
    .unwrap();
    // 2 directions × (80 rows × 79 + 80 columns × 79) adjacent pairs.
    assert_eq!((model.variables(), model.constraints()), (25_280, 6400));
    let big = Grid::new(81, 80).unwrap();
    let err = plan(
        &big,
        Point::new(0, 0),
        Point::new(1, 1),
        &options(Algorithm::Milp, Neighborhood::Four),
    )
    .err()
    .unwrap();
    assert!(
        matches!(&err, Error::Size(m) if m.contains("6400") && m.contains("81×80")),
        "{err}"
    );
    let mut walled = Grid::new(5, 5).unwrap();
    walled.set_blocked(Point::new(4, 4), true).unwrap();
    let err = Milp::new(
        &walled,
        Point::new(0, 0),
        Point::new(4, 4),
        Neighborhood::Four,
    )
    .unwrap_err();
    assert!(matches!(err, Error::Point(_)), "{err}");
    let err = Milp::new(
        &walled,
        Point::new(9, 0),
        Point::new(1, 1),
        Neighborhood::Four,
    )
    .unwrap_err();
    assert!(matches!(err, Error::Point(_)), "{err}");
}

#[test]
fn sliced_solving_gives_the_one_shot_result() {
    let (s, e) = (Point::new(0, 0), Point::new(44, 44));
    let grid = Grid::random(45, 45, 0.15, 9, &[s, e]).unwrap();
    let mut whole = Milp::new(&grid, s, e, Neighborhood::Four).unwrap();
    let expected = whole.run_to_end();
    let mut sliced = Milp::new(&grid, s, e, Neighborhood::Four).unwrap();
    let mut calls = 0;
    let event = loop {
        calls += 1;
        assert!(calls < 100_000, "no progress");
        if let Some(ev) = sliced.advance(Some(Duration::from_millis(2))) {
            break ev;
        }
        assert_eq!(sliced.status(), &Status::Solving);
        assert!(!sliced.is_finished());
    };
    assert!(matches!(event, Event::Found { .. }), "{event:?}");
    assert_eq!(sliced.advance(None), None);
    assert_eq!(sliced.next(), None);
    let got = sliced.outcome();
    assert_eq!((got.length, &got.path), (expected.length, &expected.path));
    // microlp counts one extra pivot attempt per interruption; otherwise the simplex
    // path is the same.
    let (a, b) = (sliced.stats().lp_iterations, whole.stats().lp_iterations);
    assert!(
        a >= b && a - b < calls,
        "{a} pivots sliced, {b} whole, {calls} calls"
    );
    assert!(calls > 1, "the map was too easy to need a second slice");
}

#[test]
fn extraction_drops_cycles_and_subtours_without_panicking() {
    // 3×3 open grid, start (0,0) = 0, goal (2,0) = 2.
    let grid = Grid::new(3, 3).unwrap();
    let model = Model::new(
        &grid,
        Point::new(0, 0),
        Point::new(2, 0),
        Neighborhood::Four,
    )
    .unwrap();
    let pick = |moves: &[(u32, u32)]| -> Vec<f64> {
        model
            .arcs()
            .iter()
            .map(|a| f64::from(moves.contains(&(a.from, a.to))))
            .collect()
    };
    let straight = pick(&[(0, 1), (1, 2)]);
    assert_eq!(extract_path(&model, &straight, 9), Ok((vec![0, 1, 2], 0)));
    // A subtour 4 → 5 → 8 → 7 → 4 disjoint from the path.
    let subtour = pick(&[(0, 1), (1, 2), (4, 5), (5, 8), (8, 7), (7, 4)]);
    assert_eq!(extract_path(&model, &subtour, 9), Ok((vec![0, 1, 2], 4)));
    // A loop through the path: 0 → 1 → 4 → 3 → 0 → … is flow-feasible; walked and dropped.
    let looped = pick(&[(0, 1), (1, 4), (4, 3), (3, 0), (1, 2)]);
    let (path, off) = extract_path(&model, &looped, 9).unwrap();
    assert_eq!(path.first(), Some(&0));
    assert_eq!(path.last(), Some(&2));
    assert_eq!(off, 5 - (path.len() - 1));
    // A 2-cycle at the start and a dead end are handled: the first as a loop, the second
    // as an error.
    let two = pick(&[(0, 3), (3, 0), (0, 1), (1, 2)]);
    assert_eq!(extract_path(&model, &two, 9).map(|(p, _)| p.len()), Ok(3));
    assert_eq!(
        extract_path(&model, &pick(&[(0, 1)]), 9),
        Err(PathError::DeadEnd { cell: 1 })
    );
    let variables = model.arcs().len();
    assert_eq!(
        extract_path(&model, &[1.0], 9),
        Err(PathError::ValueCount {
            values: 1,
            variables
        })
    );
}

#[test]
fn the_planner_knows_milp_by_name() {
    assert_eq!(Algorithm::Milp.name(), "milp");
    let opts: PlannerOptions =
        serde_json::from_str(r#"{"algorithm":"milp","neighborhood":8}"#).unwrap();
    assert_eq!(opts.algorithm, Algorithm::Milp);
    assert!(opts.describe().starts_with("milp on a 8-connected grid"));
}

fn cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_cosine-astar"))
        .args(args)
        .output()
        .expect("the binary runs")
}

#[test]
fn cli_plan_milp_prints_the_plan_json_plus_the_model_size() {
    let args = [
        "plan", "--random", "30x20", "--rate", "0.2", "--seed", "5", "--format", "json",
    ];
    let run = |algo: &str, nb: &str| -> serde_json::Value {
        let mut a = args.to_vec();
        a.extend(["--algo", algo, "--neighborhood", nb]);
        let o = cli(&a);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    for (nb, reference) in [("4", "bfs"), ("8", "dijkstra")] {
        let milp = run("milp", nb);
        let exact = run(reference, nb);
        for key in exact.as_object().unwrap().keys() {
            assert!(milp.get(key).is_some(), "missing {key} in {milp}");
        }
        assert_eq!(milp["found"], exact["found"]);
        let (a, b) = (milp["length"].as_f64(), exact["length"].as_f64());
        assert!(
            a.zip(b).is_some_and(|(a, b)| (a - b).abs() < 1e-9),
            "{a:?} vs {b:?}"
        );
        let grid = Grid::random(30, 20, 0.2, 5, &[Point::new(0, 0), Point::new(29, 19)]).unwrap();
        let nbh = if nb == "4" {
            Neighborhood::Four
        } else {
            Neighborhood::Eight
        };
        let model = Model::new(&grid, Point::new(0, 0), Point::new(29, 19), nbh).unwrap();
        assert_eq!(milp["variables"], model.variables());
        assert_eq!(milp["constraints"], model.constraints());
        assert_eq!(milp["constraints"], grid.free_count());
        assert_eq!(milp["status"], "optimal");
    }
}

#[test]
fn cli_rejects_maps_beyond_the_milp_limit_with_exit_status_2() {
    let o = cli(&["plan", "--random", "90x90", "--algo", "milp"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("at most 6400 cells (80×80)"), "{err}");
}
