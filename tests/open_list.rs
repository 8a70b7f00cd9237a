//! The live OPEN list (`StepSearch::open_list`) against the events the planner goes on to
//! produce, for every planner with an OPEN, every tie-break and filter mode, on random
//! grids: the first entry is the cell the next `expand` takes, the list changes by
//! exactly what each event does, and a limit cuts the same list.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::grid::{Grid, Neighborhood, Point};
use cosine_astar::planner::{plan, Algorithm, PlannerOptions};
use cosine_astar::search::{
    Event, FilterMode, OpenEntry, OpenList, OpenOrder, StepSearch, TieBreak,
};
use proptest::prelude::*;

#[derive(Debug, Clone)]
struct Case {
    grid: Grid,
    start: Point,
    goal: Point,
    options: PlannerOptions,
}

fn case() -> impl Strategy<Value = Case> {
    (
        (2u32..=24, 2u32..=24, 0.0f64..0.45, any::<u64>()),
        any::<[u32; 4]>(),
        prop::sample::select(vec![
            Algorithm::Bfs,
            Algorithm::Dijkstra,
            Algorithm::Astar,
            Algorithm::CpAstar,
            Algorithm::Improved,
        ]),
        prop::sample::select(TieBreak::ALL.to_vec()),
        prop::sample::select(FilterMode::ALL.to_vec()),
        (any::<bool>(), any::<bool>(), 0.0f64..3.0, -0.2f64..0.9),
    )
        .prop_map(
            |((w, h, rate, seed), r, algorithm, tie, filter, (eight, cosine, omega, min_cos))| {
                let start = Point::new(r[0] % w, r[1] % h);
                let goal = Point::new(r[2] % w, r[3] % h);
                let grid = Grid::random(w, h, rate, seed, &[start, goal])
                    .unwrap_or_else(|_| Grid::new(w, h).unwrap());
                let neighborhood = if eight {
                    Neighborhood::Eight
                } else {
                    Neighborhood::Four
                };
                let options = PlannerOptions {
                    neighborhood,
                    tie,
                    filter,
                    cosine,
                    omega,
                    min_cos,
                    ..PlannerOptions::new(algorithm)
                };
                Case {
                    grid,
                    start,
                    goal,
                    options,
                }
            },
        )
}

/// What identifies an entry's place: the cell with its G and F.
fn keys(entries: &[OpenEntry]) -> Vec<(u32, f64, f64)> {
    entries.iter().map(|e| (e.cell, e.g, e.f)).collect()
}

fn without(entries: &[OpenEntry], cell: u32) -> Vec<(u32, f64, f64)> {
    keys(entries).into_iter().filter(|k| k.0 != cell).collect()
}

fn check_entries(list: &OpenList, c: &Case) -> Result<(), TestCaseError> {
    for e in list.entries.iter().chain(&list.deferred) {
        prop_assert_eq!(e.f, e.g + e.h1);
        prop_assert_eq!(e.cell, c.grid.id(Point::new(e.x, e.y)));
        prop_assert!(e.tie_rank < e.tied);
    }
    if list.order == OpenOrder::F {
        // Sorted on F, then on the tie key (larger G first for high-g).
        for pair in list.entries.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            prop_assert!(a.f <= b.f, "{:?} before {:?}", a, b);
            if a.f == b.f {
                // The tie key is the G the entry was queued with (an ulp off today's G
                // when a cheaper G rounded to the same F).
                match list.tie {
                    TieBreak::HighG => prop_assert!(a.tie_key >= b.tie_key),
                    TieBreak::LowG => prop_assert!(a.tie_key <= b.tie_key),
                    TieBreak::Fifo | TieBreak::Lifo => {}
                }
                if let (Some(k), TieBreak::HighG | TieBreak::LowG) = (a.tie_key, list.tie) {
                    prop_assert!((k - a.g).abs() <= 1e-9 * a.g.abs().max(1.0));
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn popping_follows_the_open_list(c in case()) {
        let mut search = plan(&c.grid, c.start, c.goal, &c.options).unwrap();
        let mut list = search.open_list(usize::MAX).unwrap();
        let mut expansions = 0;
        loop {
            prop_assert_eq!(list.entries.len() as u64, list.open);
            check_entries(&list, &c)?;
            // A limit cuts the very same list.
            let cut = search.open_list(3).unwrap();
            prop_assert_eq!(&cut.entries[..], &list.entries[..cut.entries.len()]);
            prop_assert_eq!(cut.entries.len(), list.entries.len().min(3));
            let Some(event) = search.next() else { break };
            let after = search.open_list(usize::MAX).unwrap();
            match event {
                Event::Expand { cell, g, h, f } => {
                    let first = list.entries[0];
                    prop_assert_eq!((cell, g, h, f), (first.cell, first.g, first.h1, first.f));
                    // Taking the first out leaves the rest in the same order.
                    prop_assert_eq!(keys(&after.entries), keys(&list.entries[1..]));
                    expansions += 1;
                }
                Event::Open { cell, g, f, .. } | Event::Update { cell, g, f, .. } => {
                    // Into OPEN, or (a cheaper G for a deferred cell) into the deferred queue.
                    let k = (cell, g, f);
                    prop_assert!(
                        keys(&after.entries).contains(&k) || keys(&after.deferred).contains(&k)
                    );
                    prop_assert_eq!(without(&after.entries, cell), without(&list.entries, cell));
                    prop_assert_eq!(without(&after.deferred, cell), without(&list.deferred, cell));
                }
                Event::Release { cell, g, f } => {
                    prop_assert!(list.entries.is_empty());
                    prop_assert_eq!(keys(&list.deferred[..1]), vec![(cell, g, f)]);
                    prop_assert_eq!(keys(&after.entries), vec![(cell, g, f)]);
                    prop_assert_eq!(keys(&after.deferred), keys(&list.deferred[1..]));
                }
                Event::Filter { cell, .. } => {
                    prop_assert_eq!(keys(&after.entries), keys(&list.entries));
                    let deferred = c.options.filter == FilterMode::Deferred;
                    prop_assert_eq!(keys(&after.deferred).iter().any(|k| k.0 == cell), deferred);
                    prop_assert_eq!(after.waiting, list.waiting + u64::from(deferred));
                }
                Event::Exhausted => {
                    prop_assert!(list.entries.is_empty() && list.deferred.is_empty());
                }
                Event::Found { .. } => {}
                other => prop_assert!(false, "unexpected {:?}", other),
            }
            list = after;
        }
        prop_assert!(expansions >= 1);
    }
}

/// A hand-checked list: 4-connected A\* on an open 5×5 grid after the start's expansion
/// has the start's two neighbours in insertion order (FIFO), both at F = 8, tied.
#[test]
fn the_first_list_of_a_small_search() {
    let grid = Grid::new(5, 5).unwrap();
    let options = PlannerOptions::new(Algorithm::Astar);
    let mut search = plan(&grid, Point::new(0, 0), Point::new(4, 4), &options).unwrap();
    let empty = search.open_list(10).unwrap();
    assert_eq!((empty.open, empty.entries.len()), (0, 0));
    for _ in 0..4 {
        search.next(); // open S, expand S, open (1,0), open (0,1)
    }
    let list = search.open_list(10).unwrap();
    assert_eq!(list.order, OpenOrder::F);
    assert_eq!(list.tie, TieBreak::Fifo);
    let cells: Vec<(u32, u32, f64, f64, f64, u32, u32)> = list
        .entries
        .iter()
        .map(|e| (e.x, e.y, e.g, e.h, e.f, e.tie_rank, e.tied))
        .collect();
    assert_eq!(
        cells,
        vec![(1, 0, 1.0, 7.0, 8.0, 0, 2), (0, 1, 1.0, 7.0, 8.0, 1, 2)]
    );
    // ACO has no OPEN.
    let aco = plan(
        &grid,
        Point::new(0, 0),
        Point::new(4, 4),
        &PlannerOptions::new(Algorithm::Aco),
    )
    .unwrap();
    assert!(aco.open_list(10).is_none());
}
