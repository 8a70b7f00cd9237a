//! The paper's cosine term and filter on hand-made maps whose answers are known.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::heuristic::cos_theta;
use cosine_astar::movingai::parse_map;
use cosine_astar::planner::{plan, solve, Algorithm, PlannerOptions};
use cosine_astar::search::{CellState, Event, FilterMode, StepSearch};

fn improved(filter: FilterMode) -> PlannerOptions {
    PlannerOptions {
        filter,
        ..PlannerOptions::new(Algorithm::Improved)
    }
}

/// The goal sits in a pocket open only on the far side, so every way in passes
/// cells "behind" the goal, where cos θ < 0.5.
const POCKET: &str = "type octile
height 11
width 12
map
............
............
............
.......@@@..
.......@....
S......@.G..
.......@....
.......@@@..
............
............
............
";

#[test]
fn strict_filter_reports_no_path_where_one_exists_and_deferred_finds_it() {
    let grid = parse_map(POCKET).unwrap();
    let (s, g) = (Point::new(0, 5), Point::new(9, 5));
    let bfs = solve(&grid, s, g, &PlannerOptions::new(Algorithm::Bfs)).unwrap();
    assert_eq!(bfs.length, Some(17.0));

    let strict = solve(&grid, s, g, &improved(FilterMode::Strict)).unwrap();
    assert!(
        !strict.found,
        "the paper's strict filter cannot reach the pocket"
    );
    assert!(strict.counters.filtered > 0);

    let deferred = solve(&grid, s, g, &improved(FilterMode::Deferred)).unwrap();
    assert_eq!(deferred.length, Some(17.0));
    assert!(deferred.counters.released > 0);
    // The way in passes behind the goal, through cells the strict filter dropped.
    assert!(deferred.path.iter().any(|p| p.x >= 10));
}

#[test]
fn filter_events_are_exactly_the_cells_outside_the_cone() {
    let grid = Grid::new(21, 21).unwrap();
    let (s, g) = (Point::new(0, 10), Point::new(20, 10));
    let mut search = plan(&grid, s, g, &improved(FilterMode::Strict)).unwrap();
    let (mut filtered, mut opened) = (0, 0);
    for event in search.by_ref() {
        match event {
            Event::Filter { cell, cos } => {
                let p = grid.point(cell);
                assert!(cos < 0.5 && (cos - cos_theta(p, s, g)).abs() < 1e-12);
                filtered += 1;
            }
            Event::Open { cell, .. } => {
                assert!(cos_theta(grid.point(cell), s, g) >= 0.5);
                opened += 1;
            }
            _ => {}
        }
    }
    assert!(opened > 0);
    assert_eq!(search.length(), Some(20.0));
    let states = search.states();
    let marked = states
        .iter()
        .filter(|&&b| b == CellState::Filtered as u8)
        .count();
    assert_eq!(marked, filtered);
}

#[test]
fn the_goal_is_never_filtered() {
    // With c_min = 0.99 both orthogonal neighbours of the start are filtered (cos ≈ 0.71),
    // yet the diagonal goal, whose angle is undefined, is reached.
    let grid = Grid::new(2, 2).unwrap();
    let o = PlannerOptions {
        neighborhood: Neighborhood::Eight,
        min_cos: 0.99,
        ..improved(FilterMode::Strict)
    };
    let r = solve(&grid, Point::new(0, 0), Point::new(1, 1), &o).unwrap();
    assert_eq!(r.length, Some(std::f64::consts::SQRT_2));
    assert_eq!(r.counters.filtered, 2);
}

#[test]
fn from_corner_to_corner_the_sixty_degree_filter_never_fires() {
    // Every cell of a square map sees the far corner within 45° of the diagonal SE,
    // so cos θ ≥ 0.707 > 0.5: the paper's filter is idle in this placement.
    for seed in 0..40 {
        let (s, g) = (Point::new(0, 0), Point::new(79, 79));
        let grid = Grid::random(80, 80, 0.35, seed, &[s, g]).unwrap();
        let r = solve(&grid, s, g, &improved(FilterMode::Strict)).unwrap();
        assert_eq!(r.counters.filtered, 0);
        let bfs = solve(&grid, s, g, &PlannerOptions::new(Algorithm::Bfs)).unwrap();
        assert_eq!(r.found, bfs.found);
        // ω = 1 only reorders ties on a 4-connected grid, so the path stays optimal.
        assert_eq!(r.length, bfs.length);
    }
}

#[test]
fn the_cone_narrows_the_search_on_an_open_map() {
    // Every cell of the box between S and E ties on F for plain A*; the cosine term
    // breaks those ties towards the line SE.
    let grid = Grid::new(41, 41).unwrap();
    let (s, g) = (Point::new(0, 30), Point::new(40, 10));
    let astar = solve(&grid, s, g, &PlannerOptions::new(Algorithm::Astar)).unwrap();
    let ours = solve(&grid, s, g, &improved(FilterMode::Strict)).unwrap();
    assert_eq!(ours.length, astar.length);
    assert!(
        ours.counters.expanded < astar.counters.expanded,
        "{} vs {}",
        ours.counters.expanded,
        astar.counters.expanded
    );
}

#[test]
fn inspection_shows_the_cosine_term() {
    let grid = Grid::new(10, 10).unwrap();
    let (s, g) = (Point::new(0, 0), Point::new(9, 0));
    let o = PlannerOptions {
        omega: 2.0,
        ..improved(FilterMode::Strict)
    };
    let mut search = plan(&grid, s, g, &o).unwrap();
    search.by_ref().take(3).count();
    let cell = grid.id(Point::new(1, 0));
    let info = search.cell_info(cell);
    assert_eq!(info.state, CellState::Open);
    assert_eq!(info.g, Some(1.0));
    assert_eq!(info.h, 8.0);
    assert_eq!(info.cos, 1.0);
    assert_eq!(info.cos_term, 2.0);
    assert_eq!(info.f, Some(1.0 + 8.0 - 2.0));
    assert_eq!(info.parent, Some(s));
}

#[test]
fn bad_parameters_are_errors_not_panics() {
    let grid = Grid::new(4, 4).unwrap();
    let (s, g) = (Point::new(0, 0), Point::new(3, 3));
    for o in [
        PlannerOptions {
            omega: f64::NAN,
            ..improved(FilterMode::Strict)
        },
        PlannerOptions {
            omega: -1.0,
            ..improved(FilterMode::Strict)
        },
        PlannerOptions {
            min_cos: 1.5,
            ..improved(FilterMode::Strict)
        },
        PlannerOptions {
            min_cos: f64::INFINITY,
            ..improved(FilterMode::Strict)
        },
    ] {
        let e = solve(&grid, s, g, &o).unwrap_err();
        assert!(e.to_string().contains("must be a finite number"), "{e}");
    }
    let mut walled = grid.clone();
    walled.set_blocked(g, true).unwrap();
    let e = solve(&walled, s, g, &improved(FilterMode::Strict)).unwrap_err();
    assert_eq!(e.to_string(), "goal (3, 3) is on a blocked cell");
    let e = solve(&grid, Point::new(4, 0), g, &improved(FilterMode::Strict)).unwrap_err();
    assert_eq!(e.to_string(), "start (4, 0) is outside the 4×4 grid");
}
