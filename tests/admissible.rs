//! `admissible::admissibility` against the planners themselves: whenever it says a
//! planner is guaranteed optimal, the planner's path is as short as the ground truth's,
//! on random grids and options; and known counterexamples (CP-A*'s 389 against 387) are flagged.
//!
//! Longer: `PROPTEST_CASES=20000 cargo test --test admissible` (about a minute).

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::admissible::{admissibility, max_cross, min_cos, tie_breaker_cross_weight};
use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::heuristic::Heuristic;
use cosine_astar::heuristic::{cross_product, Cosine};
use cosine_astar::planner::{solve, Algorithm, PlannerOptions};
use cosine_astar::search::{FilterMode, TieBreak};
use proptest::prelude::*;

fn truth(grid: &Grid, s: Point, g: Point, nb: Neighborhood) -> Option<f64> {
    let o = PlannerOptions {
        neighborhood: nb,
        ..PlannerOptions::new(Algorithm::Dijkstra)
    };
    solve(grid, s, g, &o).unwrap().length
}

#[test]
fn the_issues_counterexamples_are_flagged() {
    let (s, g) = (Point::new(31, 32), Point::new(123, 327));
    let grid = Grid::random(208, 393, 0.2, 298799, &[s, g]).unwrap();
    let cp = PlannerOptions::new(Algorithm::CpAstar);
    let out = solve(&grid, s, g, &cp).unwrap();
    assert_eq!(
        (out.length, truth(&grid, s, g, Neighborhood::Four)),
        (Some(389.0), Some(387.0))
    );
    let v = admissibility(&grid, s, g, &cp);
    assert!(!v.admissible, "{v:?}");
    // The offered weight really is a tie-breaker here: w·max|cross| < 2.
    let w = tie_breaker_cross_weight(&grid, s, g, Neighborhood::Four).unwrap();
    assert!(
        w * max_cross(&grid, s, g) < 2.0 && w * max_cross(&grid, s, g) > 0.2,
        "{w}"
    );
    assert!(v.alternative.unwrap().contains(&format!("{w:e}")));
    // With that weight CP-A* is guaranteed, and optimal, here.
    let tie = PlannerOptions {
        cross_weight: w,
        ..cp
    };
    assert!(admissibility(&grid, s, g, &tie).admissible);
    assert_eq!(solve(&grid, s, g, &tie).unwrap().length, Some(387.0));

    // Manhattan on an 8-connected grid: a longer path on some of these maps, always flagged.
    let (mut longer, mut maps) = (0, 0);
    for seed in 0..40 {
        let (s, g) = (Point::new(0, 0), Point::new(39, 29));
        let grid = Grid::random(40, 30, 0.2, seed, &[s, g]).unwrap();
        let o = PlannerOptions {
            neighborhood: Neighborhood::Eight,
            heuristic: Some(Heuristic::Manhattan),
            ..PlannerOptions::new(Algorithm::Astar)
        };
        assert!(!admissibility(&grid, s, g, &o).admissible);
        if let (Some(a), Some(b)) = (
            solve(&grid, s, g, &o).unwrap().length,
            truth(&grid, s, g, Neighborhood::Eight),
        ) {
            maps += 1;
            longer += (a > b + 1e-9) as u32;
        }
    }
    assert!(longer > 0 && maps > 20, "{longer} of {maps}");
}

#[test]
fn the_paper_setting_is_guaranteed_and_a_larger_omega_or_an_active_filter_is_not() {
    let (s, g) = (Point::new(0, 0), Point::new(79, 79));
    let grid = Grid::random(80, 80, 0.2, 1, &[s, g]).unwrap();
    let improved = PlannerOptions::new(Algorithm::Improved);
    // Corners of a square: every cell within 45° of SE, the 60° filter never fires, and
    // ω = 1 spreads −ω·cos θ over 1 − cos 45° ≈ 0.29 < 2.
    assert!(admissibility(&grid, s, g, &improved).admissible);
    let big = PlannerOptions {
        omega: 8.0,
        ..improved
    };
    let v = admissibility(&grid, s, g, &big);
    assert!(
        !v.admissible && v.alternative.as_ref().unwrap().contains("--omega"),
        "{v:?}"
    );
    // A goal in the middle: cells behind it fall below c_min.
    let mid = Point::new(40, 40);
    let grid = Grid::new(80, 80).unwrap();
    for filter in [FilterMode::Strict, FilterMode::Deferred] {
        let o = PlannerOptions { filter, ..improved };
        let v = admissibility(&grid, s, mid, &o);
        assert!(!v.admissible && v.reason.contains("filter"), "{v:?}");
    }
    // CP-A* on a small grid: 0.001·|cross| < 2 there.
    let small = Grid::new(30, 30).unwrap();
    let cp = PlannerOptions::new(Algorithm::CpAstar);
    assert!(admissibility(&small, Point::new(0, 0), Point::new(29, 29), &cp).admissible);
    // BFS on 8: fewest moves, not shortest.
    let bfs8 = PlannerOptions {
        neighborhood: Neighborhood::Eight,
        ..PlannerOptions::new(Algorithm::Bfs)
    };
    assert!(!admissibility(&small, Point::new(0, 0), Point::new(29, 29), &bfs8).admissible);
}

#[derive(Debug, Clone)]
struct Case {
    grid: Grid,
    start: Point,
    goal: Point,
    options: PlannerOptions,
}

fn case() -> impl Strategy<Value = Case> {
    let sizes = (
        2u32..=48,
        2u32..=48,
        0.0f64..0.45,
        any::<u64>(),
        any::<[u32; 4]>(),
    );
    let planner = (
        0usize..5,
        any::<bool>(),
        0usize..5,
        0usize..4,
        prop_oneof![Just(0.0), Just(0.5), Just(1.0), 0.0f64..3.0, 3.0f64..40.0],
        prop_oneof![Just(0.5), Just(-1.0), -1.0f64..1.0],
        0usize..3,
        any::<bool>(),
    );
    (sizes, planner).prop_map(
        |((w, h, rate, seed, r), (algo, eight, heur, tie, omega, min_cos, filter, cosine))| {
            let start = Point::new(r[0] % w, r[1] % h);
            let goal = Point::new(r[2] % w, r[3] % h);
            let grid = Grid::random(w, h, rate, seed, &[start, goal])
                .unwrap_or_else(|_| Grid::new(w, h).unwrap());
            let algorithm = [
                Algorithm::Bfs,
                Algorithm::Dijkstra,
                Algorithm::Astar,
                Algorithm::CpAstar,
                Algorithm::Improved,
            ][algo];
            let options = PlannerOptions {
                algorithm,
                neighborhood: if eight {
                    Neighborhood::Eight
                } else {
                    Neighborhood::Four
                },
                heuristic: [
                    None,
                    Some(Heuristic::Manhattan),
                    Some(Heuristic::Octile),
                    Some(Heuristic::Euclidean),
                    Some(Heuristic::Zero),
                ][heur],
                tie: TieBreak::ALL[tie],
                omega,
                min_cos,
                cosine,
                filter: FilterMode::ALL[filter],
                ..PlannerOptions::default()
            };
            let mut options = options;
            // Half the CP-A* runs use the weight offered as a tie-breaker on this grid.
            if algorithm == Algorithm::CpAstar && cosine {
                options.cross_weight =
                    tie_breaker_cross_weight(&grid, start, goal, options.neighborhood)
                        .unwrap_or(0.0);
            }
            Case {
                grid,
                start,
                goal,
                options,
            }
        },
    )
}

proptest! {
    /// The O(height) shortcuts equal a scan of every cell.
    #[test]
    fn min_cos_and_max_cross_equal_a_scan(w in 1u32..40, h in 1u32..40, r in any::<[u32; 4]>()) {
        let grid = Grid::new(w, h).unwrap();
        let (s, g) = (Point::new(r[0] % w, r[1] % h), Point::new(r[2] % w, r[3] % h));
        let cone = Cosine::new(s, g);
        let (mut least, mut most) = (1.0f64, 0.0f64);
        for y in 0..h {
            for x in 0..w {
                let p = Point::new(x, y);
                if p != g {
                    least = least.min(cone.at(p));
                }
                most = most.max(cross_product(p, s, g));
            }
        }
        let m = min_cos(&grid, s, g);
        prop_assert!(m <= least && least - m < 1e-14, "{} vs {}", m, least);
        prop_assert_eq!(max_cross(&grid, s, g), most);
    }

    /// The guarantee holds wherever it is given: same length as Dijkstra, and a path
    /// exactly when Dijkstra finds one (a strict filter that could fire is never called
    /// optimal, so a guaranteed search is also complete).
    #[test]
    fn guaranteed_means_shortest(c in case()) {
        let v = admissibility(&c.grid, c.start, c.goal, &c.options);
        prop_assert_eq!(v.alternative.is_none(), v.admissible);
        let want = truth(&c.grid, c.start, c.goal, c.options.neighborhood);
        let got = solve(&c.grid, c.start, c.goal, &c.options).unwrap().length;
        if v.admissible {
            match (got, want) {
                (Some(a), Some(b)) => prop_assert!((a - b).abs() < 1e-9, "{a} vs {b}: {v:?}"),
                (None, None) => {}
                other => prop_assert!(false, "found {other:?}: {v:?}"),
            }
        }
    }
}

/// Both verdicts occur often in the property test's space, and the "not guaranteed"
/// ones include real losses: the property test above is not vacuous.
#[test]
fn both_verdicts_occur_and_some_unguaranteed_answers_are_longer() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let (mut yes, mut no, mut longer) = (0, 0, 0);
    for _ in 0..600 {
        let c = case().new_tree(&mut runner).unwrap().current();
        let v = admissibility(&c.grid, c.start, c.goal, &c.options);
        if v.admissible {
            yes += 1;
        } else {
            no += 1;
            let want = truth(&c.grid, c.start, c.goal, c.options.neighborhood);
            let got = solve(&c.grid, c.start, c.goal, &c.options).unwrap().length;
            if let (Some(a), Some(b)) = (got, want) {
                longer += (a > b + 1e-9) as u32;
            }
        }
    }
    eprintln!("{yes} guaranteed, {no} not, {longer} of these longer than optimal");
    assert!(
        yes > 100 && no > 100 && longer > 5,
        "{yes} guaranteed, {no} not, {longer} longer"
    );
}

#[test]
fn with_the_filter_off_the_reason_says_it_is_off_not_that_it_never_fires() {
    // A goal in the middle: the filter would fire, but it is off (and ω 0.5 spreads
    // −ω·cos θ over 1 < 2).
    let (s, mid) = (Point::new(0, 0), Point::new(40, 40));
    let grid = Grid::new(80, 80).unwrap();
    let off = PlannerOptions {
        filter: FilterMode::Off,
        omega: 0.5,
        ..PlannerOptions::new(Algorithm::Improved)
    };
    let v = admissibility(&grid, s, mid, &off);
    assert!(v.admissible, "{v:?}");
    assert!(v.reason.starts_with("the filter is off and"), "{v:?}");
    assert!(!v.reason.contains("never fires"), "{v:?}");
}
