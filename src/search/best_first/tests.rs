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
/// the start and mid-search: same outcome, counters, states, cell information and OPEN.
#[test]
fn pair_loops_end_where_stepping_ends() {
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
