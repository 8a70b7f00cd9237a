//! A search reused for the next problem (`StepSearch::restart`, as `scen`, the
//! experiment and the page's reset do) gives exactly the events, cell states, cell
//! information and result of a new search: on the golden record's map and options, and
//! on random maps for every planner, neighbourhood and tie-break.
#![cfg(not(target_arch = "wasm32"))]

#[path = "common/golden.rs"]
mod golden;

use std::sync::Arc;

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::planner::{plan, plan_shared, Algorithm, PlannerOptions};
use cosine_astar::search::{Event, FilterMode, StepSearch, TieBreak};

/// Runs `search` to its end, checking after every few events that its states and cell
/// information equal those of `fresh`, driven alongside.
fn same_run(reused: &mut dyn StepSearch, fresh: &mut dyn StepSearch, what: &str) -> Vec<Event> {
    let n = fresh.grid().len() as u32;
    let info = |s: &dyn StepSearch| (0..n).map(|c| s.cell_info(c)).collect::<Vec<_>>();
    assert_eq!(info(reused), info(fresh), "{what}: before the first event");
    let mut events = Vec::new();
    loop {
        let (a, b) = (reused.next(), fresh.next());
        assert_eq!(a, b, "{what}: event {}", events.len());
        if events.len() % 5 == 0 || a.is_none() {
            assert_eq!(reused.states(), fresh.states(), "{what}: states");
            assert_eq!(info(reused), info(fresh), "{what}: cell info");
        }
        match a {
            Some(e) => events.push(e),
            None => break,
        }
    }
    assert_eq!(reused.outcome(), fresh.outcome(), "{what}");
    events
}

#[test]
fn a_restarted_search_replays_the_golden_record() {
    let (start, goal) = (
        Point::new(golden::START.0, golden::START.1),
        Point::new(golden::GOAL.0, golden::GOAL.1),
    );
    let grid = Arc::new(
        Grid::random(
            golden::WIDTH,
            golden::HEIGHT,
            golden::RATE,
            golden::SEED,
            &[start, goal],
        )
        .unwrap(),
    );
    let record: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(golden::PATH),
        )
        .unwrap(),
    )
    .unwrap();
    // Another problem first, on cells the golden problem reaches too.
    let other = (0..grid.len() as u32)
        .rev()
        .map(|c| grid.point(c))
        .find(|&p| !grid.is_blocked(grid.id(p)) && p != goal)
        .unwrap();
    for (i, case) in golden::CASES.iter().enumerate() {
        let options: PlannerOptions = serde_json::from_str(case).unwrap();
        let mut reused = plan_shared(Arc::clone(&grid), other, start, &options).unwrap();
        reused.run_to_end();
        // A bad endpoint is refused and changes nothing.
        assert!(reused.restart(Point::new(99, 0), goal).is_err());
        reused.restart(start, goal).unwrap();
        let mut fresh = plan(&grid, start, goal, &options).unwrap();
        let events = same_run(&mut reused, &mut fresh, case);
        let lines: Vec<String> = events.iter().map(golden::event_line).collect();
        let want: Vec<String> = record["runs"][i]["events"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap().to_string())
            .collect();
        assert_eq!(lines, want, "{case}");
        let path = golden::path_line(reused.path());
        assert_eq!(path, record["runs"][i]["path"].as_str().unwrap(), "{case}");
    }
}

#[test]
fn restarts_on_random_maps_match_new_searches() {
    let mut checked = 0;
    for seed in 0..5u64 {
        let grid = Arc::new(Grid::random(23, 17, 0.08 * seed as f64, seed, &[]).unwrap());
        let free: Vec<Point> = (0..grid.len() as u32)
            .filter(|&c| !grid.is_blocked(c))
            .map(|c| grid.point(c))
            .collect();
        let pick = |k: usize| free[(k * 7919 + seed as usize * 31) % free.len()];
        for &algorithm in Algorithm::ALL {
            if algorithm == Algorithm::Milp {
                continue; // below, on a smaller map: solving is slow
            }
            for neighborhood in [Neighborhood::Four, Neighborhood::Eight] {
                for &tie in TieBreak::ALL {
                    let options = PlannerOptions {
                        neighborhood,
                        tie,
                        filter: if seed % 2 == 0 {
                            FilterMode::Deferred
                        } else {
                            FilterMode::Strict
                        },
                        aco: cosine_astar::aco::AcoOptions {
                            ants: 2,
                            iterations: 2,
                            ..Default::default()
                        },
                        ..PlannerOptions::new(algorithm)
                    };
                    let mut reused =
                        plan_shared(Arc::clone(&grid), pick(0), pick(1), &options).unwrap();
                    for k in 1..4 {
                        reused.run_to_end();
                        let (s, g) = (pick(2 * k), pick(2 * k + 1));
                        reused.restart(s, g).unwrap();
                        let mut fresh = plan(&grid, s, g, &options).unwrap();
                        let what = format!("seed {seed}, {}, problem {k}", options.describe());
                        same_run(&mut reused, &mut fresh, &what);
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked >= 5 * 6 * 2 * 4 * 3);
}

#[test]
fn a_restarted_milp_search_matches_a_new_one() {
    let (s, g) = (Point::new(0, 0), Point::new(7, 6));
    let grid = Arc::new(Grid::random(9, 8, 0.2, 4, &[s, g, Point::new(8, 0)]).unwrap());
    let options = PlannerOptions::new(Algorithm::Milp);
    let mut reused = plan_shared(Arc::clone(&grid), Point::new(8, 0), g, &options).unwrap();
    reused.run_to_end();
    reused.restart(s, g).unwrap();
    let mut fresh = plan(&grid, s, g, &options).unwrap();
    let events = same_run(&mut reused, &mut fresh, "milp");
    assert!(matches!(events.last(), Some(Event::Found { .. })));
}
