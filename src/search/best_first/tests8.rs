//! The 8-connected plain loop on the group queue (`plain_loop8`) against the reference:
//! stepping on one binary heap.

use super::*;

/// Runs `cfg` from `s` to `g` on `grid` to the end twice — the fast way (`run_to_end`,
/// the plain loop on the group queue, after `steps_first` steps) and by stepping on the
/// reference heap — and checks that both end in exactly the same state: outcome,
/// counters, every cell's state and information, and the insertion counter.
fn check(grid: &Grid, s: Point, g: Point, cfg: BestFirstConfig, steps_first: usize) -> Outcome {
    let mut fast = BestFirst::new(grid, s, g, cfg).unwrap();
    assert!(
        fast.plain() && matches!(fast.open, Open::Groups(_)),
        "{cfg:?}"
    );
    let mut heap = fast.clone();
    heap.open = Open::Heap(BinaryHeap::new());
    for _ in 0..steps_first {
        assert_eq!(fast.next(), heap.next(), "{cfg:?}");
    }
    let outcome = fast.run_to_end();
    while heap.next().is_some() {}
    assert_eq!(outcome, heap.outcome(), "{s:?} → {g:?}, {cfg:?}");
    assert_eq!(fast.states(), heap.states(), "{cfg:?}");
    assert_eq!(fast.seq, heap.seq, "{cfg:?}");
    for c in 0..grid.len() as u32 {
        assert_eq!(fast.cell_info(c), heap.cell_info(c), "cell {c}, {cfg:?}");
    }
    outcome
}

/// A grid whose free cells form one long corridor (a serpentine): F grows into the
/// thousands along it, with long plateaus and many groups alive at once.
fn serpentine(w: u32, h: u32) -> Grid {
    let mut grid = Grid::new(w, h).unwrap();
    for y in (1..h).step_by(2) {
        for x in 0..w {
            let gap = if (y / 2) % 2 == 0 { w - 1 } else { 0 };
            if x != gap {
                grid.set_blocked(Point::new(x, y), true).unwrap();
            }
        }
    }
    grid
}

#[test]
fn plain_loop8_ends_where_heap_stepping_ends() {
    let mut runs = 0;
    // Random maps, some with their border walled (the loop's edge tests and the
    // blocked states both), with every tie-break, from the start or mid-search.
    for seed in 0..6u64 {
        let (w, h) = (37, 29);
        let (s, g) = (Point::new(1, 2), Point::new(34, 26));
        let mut grid = Grid::random(w, h, 0.06 * seed as f64, seed, &[s, g]).unwrap();
        if seed % 2 == 1 {
            for x in 0..w {
                grid.set_blocked(Point::new(x, 0), true).unwrap();
                grid.set_blocked(Point::new(x, h - 1), true).unwrap();
            }
            for y in 0..h {
                grid.set_blocked(Point::new(0, y), true).unwrap();
                grid.set_blocked(Point::new(w - 1, y), true).unwrap();
            }
        }
        for &tie in TieBreak::ALL {
            let cfg = BestFirstConfig {
                tie,
                ..BestFirstConfig::astar(Neighborhood::Eight)
            };
            for steps_first in [0, 3, 40] {
                check(&grid, s, g, cfg, steps_first);
                runs += 1;
            }
            // Start and goal in the corners, the goal itself, a neighbour.
            for (a, b) in [
                (Point::new(1, 1), Point::new(w - 2, h - 2)),
                (s, s),
                (g, Point::new(33, 25)),
            ] {
                if !grid.is_blocked(grid.id(a)) && !grid.is_blocked(grid.id(b)) {
                    check(&grid, a, b, cfg, 0);
                    runs += 1;
                }
            }
        }
    }
    // An unreachable goal (walled in): the search is exhausted, OPEN drained.
    let mut grid = Grid::random(30, 30, 0.15, 7, &[Point::new(0, 0)]).unwrap();
    let goal = Point::new(20, 20);
    for dy in -1i32..=1 {
        for dx in -1i32..=1 {
            let p = Point::new((20 + dx) as u32, (20 + dy) as u32);
            grid.set_blocked(p, (dx, dy) != (0, 0)).unwrap();
        }
    }
    for &tie in TieBreak::ALL {
        let cfg = BestFirstConfig {
            tie,
            ..BestFirstConfig::astar(Neighborhood::Eight)
        };
        assert!(!check(&grid, Point::new(0, 0), goal, cfg, 0).found);
        runs += 1;
    }
    // Large F: corridors of several thousand steps, many F and floors.
    let grid = serpentine(64, 63);
    for &tie in TieBreak::ALL {
        let cfg = BestFirstConfig {
            tie,
            ..BestFirstConfig::astar(Neighborhood::Eight)
        };
        let out = check(&grid, Point::new(0, 0), Point::new(0, 62), cfg, 0);
        assert!(out.found && out.length.unwrap() > 1900.0, "{out:?}");
        runs += 1;
    }
    assert!(runs >= 100, "{runs}");
}

/// Restarts of one search (the `scen` pattern) on the group queue give the reference's
/// results problem after problem, whatever the last search left in the queue.
#[test]
fn restarted_plain_loop8_matches_heap_stepping() {
    let grid = Grid::random(48, 40, 0.2, 11, &[]).unwrap();
    let free: Vec<Point> = (0..grid.len() as u32)
        .filter(|&c| !grid.is_blocked(c))
        .map(|c| grid.point(c))
        .collect();
    for &tie in TieBreak::ALL {
        let cfg = BestFirstConfig {
            tie,
            ..BestFirstConfig::astar(Neighborhood::Eight)
        };
        let mut reused = BestFirst::new(&grid, free[0], free[1], cfg).unwrap();
        for k in 0..25usize {
            let (a, b) = (
                free[(k * 7919) % free.len()],
                free[(k * 104_729 + 13) % free.len()],
            );
            reused.restart(a, b).unwrap();
            let mut heap = BestFirst::new(&grid, a, b, cfg).unwrap();
            heap.open = Open::Heap(BinaryHeap::new());
            let outcome = reused.run_to_end();
            while heap.next().is_some() {}
            assert_eq!(outcome, heap.outcome(), "{a:?} → {b:?}, {cfg:?}");
            assert_eq!(reused.states(), heap.states());
        }
    }
}
