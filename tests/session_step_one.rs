//! `Session::step_one` against `Session::step(1)`, natively.

// Native only: `wasm-pack test` compiles every test target for wasm32 (tests/wasm.rs runs there).
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::planner::{Algorithm, PlannerOptions};
use cosine_astar::search::TieBreak;
use cosine_astar::wasm::session::{Session, StepRecord};

/// `Session::step_one` (what `Search.stepOne()` calls) leaves the record `step(1)` leaves and
/// returns its last event, for every planner, connectivity and tie-break, on 1×1, 1×7, 7×1
/// and 12×9 grids; natively, so that `cargo test` checks it too (tests/wasm.rs runs in wasm).
#[test]
fn step_one_leaves_the_record_of_step_1() {
    let (mut sessions, mut events) = (0, 0);
    for (w, h) in [(1u32, 1u32), (1, 7), (7, 1), (12, 9)] {
        let (s, g) = (Point::new(0, 0), Point::new(w - 1, h - 1));
        let grid = Grid::random(w, h, 0.2, 3, &[s, g]).unwrap();
        for alg in [
            Algorithm::Astar,
            Algorithm::Dijkstra,
            Algorithm::Bfs,
            Algorithm::Improved,
            Algorithm::Aco,
        ] {
            for nb in [Neighborhood::Four, Neighborhood::Eight] {
                for tie in [
                    TieBreak::Fifo,
                    TieBreak::Lifo,
                    TieBreak::HighG,
                    TieBreak::LowG,
                ] {
                    let options = PlannerOptions {
                        algorithm: alg,
                        neighborhood: nb,
                        tie,
                        ..PlannerOptions::default()
                    };
                    let Ok(mut a) = Session::new(&grid, s, g, options) else {
                        continue;
                    };
                    sessions += 1;
                    let mut b = Session::new(&grid, s, g, options).unwrap();
                    let (mut ra, mut rb) = (StepRecord::default(), StepRecord::default());
                    for i in 0..100_000 {
                        a.step(1, &mut ra);
                        let e = b.step_one(&mut rb);
                        assert_eq!(ra, rb, "{options:?} {i}");
                        assert_eq!(e, ra.last.filter(|_| ra.events > 0));
                        events += ra.events;
                        assert_eq!(a.knows_end(), b.knows_end());
                        if ra.finished && ra.events == 0 {
                            break;
                        }
                    }
                }
            }
        }
    }
    // Most configurations run (ACO and the MILP refuse some), and they step for real.
    assert!(
        sessions >= 120 && events > 5_000,
        "{sessions} sessions, {events} events"
    );
}
