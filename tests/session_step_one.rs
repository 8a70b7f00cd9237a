//! `Session::step_one` against `Session::step(1)`, natively.

// Native only: `wasm-pack test` compiles every test target for wasm32 (tests/wasm.rs runs there).
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::planner::{Algorithm, PlannerOptions};
use cosine_astar::search::{StepSearch, TieBreak};
use cosine_astar::wasm::search::EventKind;
use cosine_astar::wasm::session::{Session, StepRecord};

const EVERY_TIE: [TieBreak; 4] = [
    TieBreak::Fifo,
    TieBreak::Lifo,
    TieBreak::HighG,
    TieBreak::LowG,
];

/// A random grid of each size (`rate` walls, `seed`) with its corners as start and goal,
/// and the options of each planner in `algorithms` with each connectivity and tie in
/// `ties`: the configurations the tests below step through.
fn configurations(
    sizes: &[(u32, u32)],
    rate: f64,
    seed: u64,
    algorithms: &[Algorithm],
    ties: &[TieBreak],
) -> Vec<(Grid, Point, Point, PlannerOptions)> {
    let mut out = Vec::new();
    for &(w, h) in sizes {
        let (s, g) = (Point::new(0, 0), Point::new(w - 1, h - 1));
        let grid = Grid::random(w, h, rate, seed, &[s, g]).unwrap();
        for &algorithm in algorithms {
            for neighborhood in [Neighborhood::Four, Neighborhood::Eight] {
                for &tie in ties {
                    let options = PlannerOptions {
                        algorithm,
                        neighborhood,
                        tie,
                        ..PlannerOptions::default()
                    };
                    out.push((grid.clone(), s, g, options));
                }
            }
        }
    }
    out
}

/// `Session::step_one` (what `Search.stepOne()` calls) leaves the record `step(1)` leaves and
/// returns its last event, for every planner, connectivity and tie-break, on 1×1, 1×7, 7×1
/// and 12×9 grids; natively, so that `cargo test` checks it too (tests/wasm.rs runs in wasm).
#[test]
fn step_one_leaves_the_record_of_step_1() {
    let (mut sessions, mut events) = (0, 0);
    let algorithms = [
        Algorithm::Astar,
        Algorithm::Dijkstra,
        Algorithm::Bfs,
        Algorithm::Improved,
        Algorithm::Aco,
    ];
    let sizes = [(1, 1), (1, 7), (7, 1), (12, 9)];
    for (grid, s, g, options) in configurations(&sizes, 0.2, 3, &algorithms, &EVERY_TIE) {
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
    // Most configurations run (ACO and the MILP refuse some), and they step for real.
    assert!(
        sessions >= 120 && events > 5_000,
        "{sessions} sessions, {events} events"
    );
}

/// `Session::step_lazy_kind` (what `Search.stepOne()` calls) and `Session::step_lazy` into a
/// `LazyRecord` give, whenever the record is read, exactly the record `Session::step_one`
/// leaves, the event's kind and cell, and the record's scalars (current node, last event,
/// end) without a read; the record is read after every step, every few steps
/// (lists left pending over several events) or never until the end, and an eager call
/// (`step(n)`, `seek`) in between takes the filled record. Every planner, connectivity and
/// tie-break, whole searches on 1×1, 1×7, 7×1, 12×9 and 30×30 grids.
#[test]
fn a_lazy_record_reads_as_the_eager_one() {
    use cosine_astar::wasm::session::LazyRecord;
    let (mut sessions, mut reads) = (0, 0);
    let sizes = [(1, 1), (1, 7), (7, 1), (12, 9), (30, 30)];
    for (grid, s, g, options) in configurations(&sizes, 0.25, 5, Algorithm::ALL, &EVERY_TIE) {
        for every in [1u64, 3, 7, u64::MAX] {
            let Ok(mut eager) = Session::new(&grid, s, g, options) else {
                continue;
            };
            sessions += 1;
            let mut lazy = Session::new(&grid, s, g, options).unwrap();
            let (mut re, mut rl) = (StepRecord::default(), LazyRecord::default());
            let what = format!("{options:?}, read every {every}");
            for i in 0..100_000u64 {
                // Now and then an eager call on both, taking the filled record.
                if every == 7 && i % 50 == 20 {
                    eager.step(2, &mut re);
                    lazy.step(2, rl.get_mut());
                } else if every == 3 && i % 40 == 30 {
                    eager.seek(i / 2, &mut re).unwrap();
                    lazy.seek(i / 2, rl.get_mut()).unwrap();
                }
                let e = eager.step_one(&mut re);
                // `step_lazy_kind` (what `Search.stepOne()` calls) and `step_lazy` in turn:
                // the kind and cell it tells are those of the event, which is the last.
                let l = if i % 2 == 0 {
                    let did = lazy.step_lazy_kind(&mut rl);
                    assert_eq!(did, e.as_ref().map(EventKind::with_cell), "{what}: {i}");
                    did.map(|_| *rl.last().expect("an event done is the last"))
                } else {
                    lazy.step_lazy(&mut rl)
                };
                assert_eq!(e, l, "{what}: event {i}");
                assert_eq!(rl.current(), re.current, "{what}: {i}");
                assert_eq!(rl.last(), re.last.as_ref(), "{what}: {i}");
                assert_eq!(rl.finished(), re.finished, "{what}: {i}");
                assert_eq!(rl.found(), re.found, "{what}: {i}");
                assert!(rl.is_pending());
                let end = re.finished && re.events == 0;
                if end || i % every == 0 {
                    assert_eq!(rl.get(), &re, "{what}: record after {i}");
                    assert!(!rl.is_pending());
                    reads += 1;
                }
                assert_eq!(eager.knows_end(), lazy.knows_end(), "{what}: {i}");
                assert_eq!(eager.event_index(), lazy.event_index());
                if end {
                    assert_eq!(eager.search().states(), lazy.search().states(), "{what}");
                    break;
                }
            }
        }
    }
    assert!(
        sessions >= 500 && reads > 20_000,
        "{sessions} sessions, {reads} reads"
    );
}

/// The lazy record with every other `Session` call between its steps (`reset`,
/// `set_endpoints`, `set_blocked`, `run`): each takes the filled record, so the record read
/// after it and the steps after it are the eager record's.
#[test]
fn a_lazy_record_stays_the_eager_one_across_other_calls() {
    use cosine_astar::wasm::session::LazyRecord;
    let (mut sessions, mut calls) = (0, 0);
    let sizes = [(1, 1), (7, 1), (12, 9), (30, 30)];
    let ties = [TieBreak::Fifo, TieBreak::HighG];
    for (grid, s, g, options) in configurations(&sizes, 0.25, 9, Algorithm::ALL, &ties) {
        let (w, h) = (grid.width(), grid.height());
        let wall = Point::new(w / 2, h / 2);
        let Ok(mut eager) = Session::new(&grid, s, g, options) else {
            continue;
        };
        sessions += 1;
        let mut lazy = Session::new(&grid, s, g, options).unwrap();
        let (mut re, mut rl) = (StepRecord::default(), LazyRecord::default());
        let what = format!("{options:?} on {w}x{h}");
        let mut swapped = false;
        for i in 0..3_000u64 {
            match i % 97 {
                13 => {
                    eager.reset(&mut re).unwrap();
                    lazy.reset(rl.get_mut()).unwrap();
                    calls += 1;
                }
                41 => {
                    swapped = !swapped;
                    let (a, b) = if swapped { (g, s) } else { (s, g) };
                    let e = eager.set_endpoints(a, b, &mut re);
                    let l = lazy.set_endpoints(a, b, rl.get_mut());
                    assert_eq!(e.is_ok(), l.is_ok(), "{what}: {i}");
                    calls += 1;
                }
                67 => {
                    let blocked = !eager.grid().is_blocked(eager.grid().id(wall));
                    let e = eager.set_blocked(wall, blocked, &mut re);
                    let l = lazy.set_blocked(wall, blocked, rl.get_mut());
                    assert_eq!(format!("{e:?}"), format!("{l:?}"), "{what}: {i}");
                    calls += 1;
                }
                _ => {}
            }
            assert_eq!(rl.get(), &re, "{what}: record after the call at {i}");
            if i == 2_500 {
                let e = eager.run(&mut re);
                let l = lazy.run(rl.get_mut());
                assert_eq!(e.length, l.length, "{what}");
                assert_eq!(e.path, l.path, "{what}");
                assert_eq!(rl.get(), &re, "{what}: record after run");
                calls += 1;
                break;
            }
            let e = eager.step_one(&mut re);
            let l = lazy.step_lazy(&mut rl);
            assert_eq!(e, l, "{what}: event {i}");
            if i % 5 == 0 {
                assert_eq!(rl.get(), &re, "{what}: record after {i}");
            }
            assert_eq!(eager.event_index(), lazy.event_index(), "{what}: {i}");
        }
        assert_eq!(eager.search().states(), lazy.search().states(), "{what}");
    }
    assert!(
        sessions >= 100 && calls > 1_000,
        "{sessions} sessions, {calls} calls"
    );
}
