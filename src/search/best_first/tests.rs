//! Tests of the best-first engine: every queue, fast path and restart against the plain
//! stepping of the binary heap.

use super::*;

/// The bucket and level queues pop exactly like the heap: for every tie-break, filter
/// mode and integer-F heuristic, the two OPENs give the same event sequence.
#[test]
fn bucket_open_gives_the_heap_events() {
    let (s, g) = (Point::new(0, 0), Point::new(29, 21));
    for seed in 0..6 {
        let grid = Grid::random(30, 22, 0.1 * seed as f64, seed, &[s, g]).unwrap();
        for &tie in TieBreak::ALL {
            for &filter in FilterMode::ALL {
                for heuristic in [Heuristic::Manhattan, Heuristic::Zero] {
                    let cfg = BestFirstConfig {
                        heuristic,
                        filter,
                        tie,
                        min_cos: 0.3,
                        ..BestFirstConfig::astar(Neighborhood::Four)
                    };
                    let buckets = BestFirst::new(&grid, s, g, cfg).unwrap();
                    assert!(
                        matches!(buckets.open, Open::Buckets { .. } | Open::Levels(_)),
                        "{cfg:?}"
                    );
                    let mut heap = buckets.clone();
                    heap.open = Open::Heap(BinaryHeap::new());
                    let (a, b): (Vec<Event>, Vec<Event>) = (buckets.collect(), heap.collect());
                    assert!(a.len() > 2, "{cfg:?}");
                    assert_eq!(a, b, "seed {seed}, {cfg:?}");
                }
            }
        }
    }
}

/// The ⌊F⌋ queue and the group queue pop exactly like one heap: for every tie-break,
/// filter mode, heuristic and term (cross product, cosine with several ω) on 8- and
/// 4-connected grids, the two OPENs give the same event sequence.
#[test]
fn floor_open_gives_the_heap_events() {
    let (s, g) = (Point::new(1, 2), Point::new(28, 19));
    let (mut checked, mut groups) = (0, 0);
    for seed in 0..4 {
        let grid = Grid::random(30, 22, 0.12 * seed as f64, seed, &[s, g]).unwrap();
        for neighborhood in [Neighborhood::Eight, Neighborhood::Four] {
            for &tie in TieBreak::ALL {
                for &filter in FilterMode::ALL {
                    for heuristic in [
                        Heuristic::Octile,
                        Heuristic::Euclidean,
                        Heuristic::Manhattan,
                        Heuristic::Zero,
                    ] {
                        for (cross, omega) in [
                            (0.0, 0.0),
                            (0.001, 0.0),
                            (0.05, 0.0),
                            (0.0, 1.0),
                            (0.0, 5.0),
                        ] {
                            let cfg = BestFirstConfig {
                                neighborhood,
                                heuristic,
                                cross,
                                omega,
                                filter,
                                tie,
                                min_cos: 0.3,
                            };
                            let floors = BestFirst::new(&grid, s, g, cfg).unwrap();
                            if !matches!(floors.open, Open::Floors(_) | Open::Groups(_)) {
                                continue;
                            }
                            groups += matches!(floors.open, Open::Groups(_)) as usize;
                            let mut heap = floors.clone();
                            heap.open = Open::Heap(BinaryHeap::new());
                            let (a, b): (Vec<Event>, Vec<Event>) =
                                (floors.collect(), heap.collect());
                            assert!(a.len() > 2, "{cfg:?}");
                            assert_eq!(a, b, "seed {seed}, {cfg:?}");
                            checked += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(checked > 400, "{checked}");
    // Octile on both grids, Manhattan and zero on 8-connected ones, without term.
    assert_eq!(groups, 4 * 4 * 3 * 4, "{groups}");
}

/// The fast loop of `run_to_end` ([`BestFirst::run_plain`]) ends exactly where
/// stepping ends: same outcome, counters, cell states and cell information, for
/// every configuration it serves, from the start or from the middle of a search,
/// with the goal reachable or not.
#[test]
fn run_plain_ends_where_stepping_ends() {
    let (s, g) = (Point::new(0, 1), Point::new(27, 20));
    let mut served = 0;
    for seed in 0..5 {
        let mut grid = Grid::random(28, 21, 0.1 * seed as f64, seed, &[s, g]).unwrap();
        if seed == 4 {
            // Wall the goal in: the search is exhausted.
            for p in [Point::new(26, 20), Point::new(27, 19), Point::new(26, 19)] {
                grid.set_blocked(p, true).unwrap();
            }
        }
        for neighborhood in [Neighborhood::Four, Neighborhood::Eight] {
            for &tie in TieBreak::ALL {
                for &heuristic in Heuristic::ALL {
                    for cross in [0.0, 0.001] {
                        let cfg = BestFirstConfig {
                            heuristic,
                            cross,
                            tie,
                            ..BestFirstConfig::astar(neighborhood)
                        };
                        for steps_first in [0, 1, 2, 57] {
                            let mut fast = BestFirst::new(&grid, s, g, cfg).unwrap();
                            assert!(fast.plain(), "{cfg:?}");
                            for _ in 0..steps_first {
                                fast.next();
                            }
                            let mut stepped = fast.clone();
                            while stepped.next().is_some() {}
                            let outcome = fast.run_to_end();
                            assert_eq!(outcome, stepped.outcome(), "seed {seed}, {cfg:?}");
                            assert_eq!(fast.states(), stepped.states(), "{cfg:?}");
                            // OPEN left as stepping leaves it (the page lists it).
                            assert_eq!(fast.open_list(usize::MAX), stepped.open_list(usize::MAX));
                            for c in 0..grid.len() as u32 {
                                assert_eq!(fast.cell_info(c), stepped.cell_info(c), "{cfg:?}");
                            }
                            if seed == 4 {
                                assert!(!outcome.found, "{cfg:?}");
                            }
                            served += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(served, 5 * 2 * 4 * 4 * 2 * 4);
    // The cosine term or the filter turn the fast loop off.
    let improved = BestFirstConfig {
        omega: 1.0,
        ..BestFirstConfig::astar(Neighborhood::Four)
    };
    let filtered = BestFirstConfig {
        filter: FilterMode::Strict,
        ..BestFirstConfig::astar(Neighborhood::Four)
    };
    let grid = Grid::new(5, 5).unwrap();
    for cfg in [improved, filtered] {
        assert!(!BestFirst::new(&grid, s, Point::new(4, 4), cfg)
            .unwrap()
            .plain());
    }
}

/// A restarted search, whose g, h and parent still hold the last search's values,
/// reports the same events and cell information as a fresh one.
#[test]
fn restart_matches_a_fresh_search() {
    // The second start was reached (with a parent) by the first search.
    let (s, s2, g) = (Point::new(2, 1), Point::new(6, 4), Point::new(20, 17));
    let first = Grid::random(24, 19, 0.15, 8, &[s, s2, g]).unwrap();
    let second = Grid::random(24, 19, 0.3, 9, &[s, s2, g]).unwrap();
    for cfg in [
        BestFirstConfig::astar(Neighborhood::Four),
        BestFirstConfig {
            omega: 1.0,
            filter: FilterMode::Deferred,
            tie: TieBreak::HighG,
            ..BestFirstConfig::astar(Neighborhood::Eight)
        },
    ] {
        let mut reused = BestFirst::new(&first, s, g, cfg).unwrap();
        reused.run_to_end();
        assert!(reused.cell_info(second.id(s2)).parent.is_some());
        reused.restart_on(&second, s2, g).unwrap();
        let mut fresh = BestFirst::new(&second, s2, g, cfg).unwrap();
        let all = |b: &BestFirst| {
            (0..second.len() as u32)
                .map(|c| b.cell_info(c))
                .collect::<Vec<_>>()
        };
        assert_eq!(all(&reused), all(&fresh));
        let mut steps = 0;
        loop {
            let (a, b) = (reused.next(), fresh.next());
            assert_eq!(a, b, "{cfg:?}");
            if steps % 7 == 0 || a.is_none() {
                assert_eq!(all(&reused), all(&fresh), "{cfg:?}, step {steps}");
            }
            if a.is_none() {
                break;
            }
            steps += 1;
        }
        assert!(steps > 10);
        assert_eq!(reused.outcome(), fresh.outcome());
    }
}

/// A restart on another grid empties the bucket (or level) queue and resizes its key
/// range.
#[test]
fn bucket_open_survives_restarts() {
    for tie in [TieBreak::LowG, TieBreak::Fifo, TieBreak::Lifo] {
        let cfg = BestFirstConfig {
            tie,
            ..BestFirstConfig::astar(Neighborhood::Four)
        };
        let small = Grid::random(12, 9, 0.2, 3, &[Point::new(0, 0), Point::new(11, 8)]).unwrap();
        let big = Grid::random(40, 33, 0.25, 4, &[Point::new(0, 0), Point::new(39, 32)]).unwrap();
        let mut search = BestFirst::new(&small, Point::new(0, 0), Point::new(11, 8), cfg).unwrap();
        search.next();
        search.next();
        for (grid, goal) in [(&big, Point::new(39, 32)), (&small, Point::new(11, 8))] {
            search.restart_on(grid, Point::new(0, 0), goal).unwrap();
            let mut heap = search.clone();
            heap.open = Open::Heap(BinaryHeap::new());
            let a: Vec<Event> = search.by_ref().collect();
            let b: Vec<Event> = heap.collect();
            assert_eq!(a, b, "{tie:?}");
        }
    }
}

/// The two-level loops of the 4-connected integer queues (`plain4::pair_loop`) against
/// stepping, on the edge cases: walls along the border and next to the endpoints, the
/// start on the goal, endpoints in corners and on the border, a goal walled in (the
/// search is exhausted), for every tie-break, the Manhattan and zero heuristics, from
/// the start and mid-search, with the loop taking whole pops and pop steps (the shape
/// wasm takes with fifo): same outcome, counters, states, cell information and OPEN.
#[test]
fn pair_loops_end_where_stepping_ends() {
    for steps in [false, true] {
        plain4::PAIR_STEPS.with(|c| c.set(Some(steps)));
        pair_loops_end_where_stepping_ends_with();
    }
    plain4::PAIR_STEPS.with(|c| c.set(None));
}

fn pair_loops_end_where_stepping_ends_with() {
    let mut served = 0;
    let (w, h) = (17, 13);
    let bordered = |rate: f64, seed: u64, keep: &[Point]| {
        let mut grid = Grid::random(w, h, rate, seed, keep).unwrap();
        for x in 0..w {
            for y in [0, h - 1] {
                let p = Point::new(x, y);
                if !keep.contains(&p) && x % 5 != 2 {
                    grid.set_blocked(p, true).unwrap();
                }
            }
        }
        for y in 0..h {
            let p = Point::new(0, y);
            if !keep.contains(&p) {
                grid.set_blocked(p, true).unwrap();
            }
        }
        grid
    };
    let cases: Vec<(Point, Point)> = vec![
        (Point::new(0, 0), Point::new(w - 1, h - 1)),
        (Point::new(w - 1, 0), Point::new(0, h - 1)),
        (Point::new(5, 6), Point::new(5, 6)),
        (Point::new(8, 0), Point::new(8, h - 1)),
        (Point::new(w - 1, 6), Point::new(1, 6)),
        (Point::new(3, 3), Point::new(12, 9)),
    ];
    for (k, &(s, g)) in cases.iter().enumerate() {
        for seed in 0..4u64 {
            let mut grid = bordered(0.1 * seed as f64, seed + 10 * k as u64, &[s, g]);
            if seed == 3 && s != g {
                // The goal walled in: every neighbour blocked.
                for n in grid
                    .neighbors(grid.id(g), Neighborhood::Four)
                    .collect::<Vec<_>>()
                {
                    grid.set_blocked(grid.point(n.0), true).unwrap();
                }
            }
            for &tie in TieBreak::ALL {
                for heuristic in [Heuristic::Manhattan, Heuristic::Zero] {
                    let cfg = BestFirstConfig {
                        heuristic,
                        tie,
                        ..BestFirstConfig::astar(Neighborhood::Four)
                    };
                    for steps_first in [0, 1, 3, 20] {
                        let mut fast = BestFirst::new(&grid, s, g, cfg).unwrap();
                        assert!(matches!(fast.open, Open::Levels(_) | Open::Buckets { .. }));
                        for _ in 0..steps_first {
                            fast.next();
                        }
                        let mut stepped = fast.clone();
                        while stepped.next().is_some() {}
                        let outcome = fast.run_to_end();
                        let at = format!("case {k}, seed {seed}, {cfg:?}, {steps_first} steps");
                        assert_eq!(outcome, stepped.outcome(), "{at}");
                        assert_eq!(fast.states(), stepped.states(), "{at}");
                        assert_eq!(
                            fast.open_list(usize::MAX),
                            stepped.open_list(usize::MAX),
                            "{at}"
                        );
                        for c in 0..grid.len() as u32 {
                            assert_eq!(fast.cell_info(c), stepped.cell_info(c), "{at}");
                        }
                        if seed == 3 && s != g {
                            assert!(!outcome.found, "{at}");
                        }
                        if s == g {
                            assert_eq!(outcome.path.len(), 1, "{at}");
                        }
                        // A restart reuses the queue the loop put back.
                        fast.restart(s, g).unwrap();
                        let mut fresh = BestFirst::new(&grid, s, g, cfg).unwrap();
                        assert_eq!(fast.run_to_end(), fresh.run_to_end(), "{at}");
                        served += 1;
                    }
                }
            }
        }
    }
    assert_eq!(served, 6 * 4 * 4 * 2 * 4);
}

/// When OPEN holds cells at more than two values of F (never the case in a search, but
/// the pair loops check it rather than trust it), the general loop runs instead and
/// still pops every cell in the heap's order.
#[test]
fn pair_loops_fall_back_when_open_spans_more_levels() {
    let grid = Grid::new(9, 7).unwrap();
    let (s, g) = (Point::new(0, 0), Point::new(8, 6));
    for &tie in TieBreak::ALL {
        let cfg = BestFirstConfig {
            tie,
            ..BestFirstConfig::astar(Neighborhood::Four)
        };
        let mut fast = BestFirst::new(&grid, s, g, cfg).unwrap();
        fast.next(); // the start opens
                     // Three more cells open at F = 14, 16 and 18 with parent the start, as if
                     // reached by longer paths; stepping and the fast loop must agree from here.
        for (p, extra) in [
            (Point::new(3, 3), 0.0),
            (Point::new(5, 1), 2.0),
            (Point::new(1, 6), 4.0),
        ] {
            let c = grid.id(p);
            let hh = Heuristic::Manhattan.estimate(p, g);
            fast.g[c as usize] = 14.0 - hh + extra;
            fast.h[c as usize] = hh;
            fast.parent[c as usize] = grid.id(s);
            fast.enter_open(c);
        }
        let mut stepped = fast.clone();
        while stepped.next().is_some() {}
        let outcome = fast.run_to_end();
        assert_eq!(outcome, stepped.outcome(), "{tie:?}");
        assert_eq!(fast.states(), stepped.states(), "{tie:?}");
        assert_eq!(fast.counters(), stepped.counters(), "{tie:?}");
    }
}

/// The fast paths (the integer-F step `step_int4`, the plain loops, the level, bucket and
/// group queues) against the heap's general step on every grid from 1×1 to 5×5 at three wall
/// densities, every start and goal pair, every heuristic and tie-break: events, counters and
/// states in lockstep, `run_to_end` from every event (a half-visited expansion included), and
/// restarts with swapped endpoints.
#[test]
fn tiny_grids_step_and_finish_as_the_heap() {
    let mut checked = 0u64;
    for w in 1..=5u32 {
        for hgt in 1..=5u32 {
            for seed in 0..3u64 {
                let rate = [0.0, 0.25, 0.45][seed as usize];
                let grid =
                    Grid::random(w, hgt, rate, seed * 31 + (w * 7 + hgt) as u64, &[]).unwrap();
                let free: Vec<Point> = (0..grid.len() as u32)
                    .filter(|&c| !grid.is_blocked(c))
                    .map(|c| grid.point(c))
                    .collect();
                for &s in &free {
                    for &g in &free {
                        for neighborhood in [Neighborhood::Four, Neighborhood::Eight] {
                            let heuristics: &[Heuristic] = if neighborhood == Neighborhood::Four {
                                &[Heuristic::Manhattan, Heuristic::Zero]
                            } else {
                                &[Heuristic::Octile, Heuristic::Manhattan, Heuristic::Zero]
                            };
                            for &heuristic in heuristics {
                                for &tie in TieBreak::ALL {
                                    let cfg = BestFirstConfig {
                                        heuristic,
                                        tie,
                                        ..BestFirstConfig::astar(neighborhood)
                                    };
                                    let fast = BestFirst::new(&grid, s, g, cfg).unwrap();
                                    let mut heap = fast.clone();
                                    heap.open = Open::Heap(BinaryHeap::new());
                                    // Lockstep, with a finish() from every point.
                                    let (mut a, mut b) = (fast.clone(), heap.clone());
                                    let mut k = 0;
                                    loop {
                                        let mut fa = a.clone();
                                        let mut fb = b.clone();
                                        let oa = fa.run_to_end();
                                        while fb.next().is_some() {}
                                        let at = format!(
                                            "{w}x{hgt} seed {seed} {s:?}->{g:?} {cfg:?} k {k}"
                                        );
                                        assert_eq!(oa, fb.outcome(), "{at}");
                                        assert_eq!(fa.states(), fb.states(), "{at}");
                                        assert_eq!(fa.counters(), fb.counters(), "{at}");
                                        for c in 0..grid.len() as u32 {
                                            assert_eq!(fa.cell_info(c), fb.cell_info(c), "{at}");
                                        }
                                        // Restart mid-search with swapped endpoints.
                                        if k % 3 == 1 {
                                            let (mut ra, mut rb) = (a.clone(), b.clone());
                                            ra.restart(g, s).unwrap();
                                            rb.restart(g, s).unwrap();
                                            let ea: Vec<Event> = ra.by_ref().collect();
                                            let eb: Vec<Event> = rb.by_ref().collect();
                                            assert_eq!(ea, eb, "restart {at}");
                                            assert_eq!(
                                                ra.counters(),
                                                rb.counters(),
                                                "restart {at}"
                                            );
                                            assert_eq!(ra.states(), rb.states(), "restart {at}");
                                        }
                                        let (ea, eb) = (a.next(), b.next());
                                        assert_eq!(ea, eb, "{at}");
                                        assert_eq!(a.counters(), b.counters(), "{at}");
                                        assert_eq!(a.states(), b.states(), "{at}");
                                        checked += 1;
                                        if ea.is_none() {
                                            break;
                                        }
                                        k += 1;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(checked > 10_000, "{checked}");
}

/// 1×4096, 4096×1 and 2-wide grids (the neighbour bounds of the unchecked reads), finished
/// after a few steps, against the heap.
#[test]
fn long_thin_grids_finish_as_the_heap() {
    for (w, hgt) in [(1u32, 4096u32), (4096, 1), (2, 3000), (3000, 2), (64, 64)] {
        for seed in 0..2u64 {
            let rate = 0.1 * seed as f64;
            let (s, g) = (Point::new(0, 0), Point::new(w - 1, hgt - 1));
            let grid = Grid::random(w, hgt, rate, seed, &[s, g]).unwrap();
            for neighborhood in [Neighborhood::Four, Neighborhood::Eight] {
                for &tie in TieBreak::ALL {
                    // `astar` takes the usual heuristic: Manhattan 4-connected, octile 8-connected.
                    let cfg = BestFirstConfig {
                        tie,
                        ..BestFirstConfig::astar(neighborhood)
                    };
                    for steps in [0usize, 1, 2, 5, 50] {
                        let mut fast = BestFirst::new(&grid, s, g, cfg).unwrap();
                        for _ in 0..steps {
                            fast.next();
                        }
                        let mut heap = fast.clone();
                        heap.open = Open::Heap(BinaryHeap::new());
                        // The heap from the same point: restarted and stepped the same number of events.
                        heap.restart(s, g).unwrap();
                        for _ in 0..steps {
                            heap.next();
                        }
                        let oa = fast.run_to_end();
                        while heap.next().is_some() {}
                        assert_eq!(oa, heap.outcome(), "{w}x{hgt} {cfg:?} {steps}");
                        assert_eq!(fast.states(), heap.states(), "{w}x{hgt} {cfg:?}");
                        assert_eq!(fast.counters(), heap.counters(), "{w}x{hgt} {cfg:?}");
                    }
                }
            }
        }
    }
}

/// A serpentine whose path is longer than 65,536 (F past the group queue's linear floors,
/// into its widening ones), every tie-break, 4- and 8-connected, against the heap.
#[test]
fn serpentine_past_the_linear_floors_runs_as_the_heap() {
    let (w, hgt) = (600u32, 260u32);
    let mut grid = Grid::new(w, hgt).unwrap();
    for y in (1..hgt).step_by(2) {
        let gap = if (y / 2) % 2 == 0 { w - 1 } else { 0 };
        for x in 0..w {
            if x != gap {
                grid.set_blocked(Point::new(x, y), true).unwrap();
            }
        }
    }
    let (s, g) = (Point::new(0, 0), Point::new(0, hgt - 1));
    for neighborhood in [Neighborhood::Eight, Neighborhood::Four] {
        for &tie in TieBreak::ALL {
            // `astar` takes the usual heuristic: Manhattan 4-connected, octile 8-connected.
            let cfg = BestFirstConfig {
                tie,
                ..BestFirstConfig::astar(neighborhood)
            };
            let mut fast = BestFirst::new(&grid, s, g, cfg).unwrap();
            let mut heap = fast.clone();
            heap.open = Open::Heap(BinaryHeap::new());
            let oa = fast.run_to_end();
            while heap.next().is_some() {}
            assert!(oa.length.unwrap() > 70000.0, "{:?}", oa.length);
            assert_eq!(oa, heap.outcome(), "{cfg:?}");
            assert_eq!(fast.states(), heap.states(), "{cfg:?}");
            assert_eq!(fast.counters(), heap.counters(), "{cfg:?}");
        }
    }
}

/// Mid-search restarts onto other grids and endpoints after a random number of events, with
/// finishes on the way, against the heap.
#[test]
fn random_restarts_on_other_grids_step_as_the_heap() {
    let mut rnd = crate::search::xorshift(99);
    let grids: Vec<Grid> = (0..4)
        .map(|i| Grid::random(3 + 9 * i, 17 - 4 * i, 0.2, i as u64, &[]).unwrap())
        .collect();
    for round in 0..300 {
        let neighborhood = if round % 2 == 0 {
            Neighborhood::Four
        } else {
            Neighborhood::Eight
        };
        let tie = TieBreak::ALL[rnd(4) as usize];
        let heuristic = match (neighborhood, rnd(2)) {
            (Neighborhood::Four, 0) => Heuristic::Manhattan,
            (Neighborhood::Four, _) => Heuristic::Zero,
            (_, 0) => Heuristic::Octile,
            _ => Heuristic::Manhattan,
        };
        let cfg = BestFirstConfig {
            heuristic,
            tie,
            ..BestFirstConfig::astar(neighborhood)
        };
        let pick = |grid: &Grid, r: u64| {
            let free: Vec<u32> = (0..grid.len() as u32)
                .filter(|&c| !grid.is_blocked(c))
                .collect();
            grid.point(free[(r % free.len() as u64) as usize])
        };
        let g0 = &grids[rnd(4) as usize];
        let (s, g) = (pick(g0, rnd(1000)), pick(g0, rnd(1000)));
        let mut fast = BestFirst::new(g0, s, g, cfg).unwrap();
        let mut heap = fast.clone();
        heap.open = Open::Heap(BinaryHeap::new());
        for _ in 0..4 {
            let k = rnd(60);
            for _ in 0..k {
                assert_eq!(fast.next(), heap.next(), "round {round}");
            }
            assert_eq!(fast.counters(), heap.counters());
            if rnd(3) == 0 {
                let mut f2 = fast.clone();
                let mut h2 = heap.clone();
                assert_eq!(f2.run_to_end(), {
                    while h2.next().is_some() {}
                    h2.outcome()
                });
                assert_eq!(f2.states(), h2.states());
                assert_eq!(f2.counters(), h2.counters());
            }
            let gi = &grids[rnd(4) as usize];
            let (s, g) = (pick(gi, rnd(1000)), pick(gi, rnd(1000)));
            fast.restart_on(gi, s, g).unwrap();
            heap.restart_on(gi, s, g).unwrap();
        }
        let a: Vec<Event> = fast.by_ref().collect();
        let b: Vec<Event> = heap.by_ref().collect();
        assert_eq!(a, b);
    }
}
