//! [`BestFirst::open_list`]: OPEN and the deferred queue read off copies of the planner's
//! own queues, popped with the planner's own staleness test.

use std::collections::{BinaryHeap, HashSet};

use super::{from_order_bits, order_bits, BestFirst, Entry, FilterMode, Open, TieBreak};
use crate::heuristic::cross_product;
use crate::search::open_list::{entries, OpenList, OpenOrder, Popped};
use crate::search::CellState;

impl Open {
    /// Takes out the entry that comes next, live or stale: the order bits of its F, of
    /// its tie key (heap entries; buckets have integer G, so G is the key) and its cell.
    fn pop_any(&mut self) -> Option<(u64, Option<u64>, u32)> {
        match self {
            Open::Heap(heap) => heap.pop().map(|e| (e.f, Some(e.tie), e.cell)),
            Open::Floors(queue) => queue.pop().map(|e| (e.f, Some(e.tie), e.cell)),
            Open::Groups(queue) => queue.pop().map(|(f, tie, c)| (f, Some(tie), c)),
            // Integer G: the key is G itself, exact.
            Open::Buckets { queue, .. } => {
                queue.pop().map(|(f, c)| (order_bits(f as f64), None, c))
            }
            Open::Levels(queue) => queue.pop().map(|(f, c)| (order_bits(f as f64), None, c)),
        }
    }
}

impl BestFirst {
    /// The cells in OPEN in the order this search will expand them if no other cell
    /// enters first (at most `limit` of them), and the deferred queue in the order it
    /// would hand its cells back. Whenever the next event is an `expand`, it expands
    /// `entries[0]`; when OPEN is empty and the next event is a `release`, it releases
    /// `deferred[0]`. Costs a copy of the queues and `limit` pops.
    ///
    /// ```
    /// use cosine_astar::grid::{Grid, Neighborhood, Point};
    /// use cosine_astar::search::{BestFirst, BestFirstConfig, Event};
    /// let grid = Grid::new(6, 4).unwrap();
    /// let cfg = BestFirstConfig::astar(Neighborhood::Four);
    /// let mut search = BestFirst::new(&grid, Point::new(0, 0), Point::new(5, 3), cfg).unwrap();
    /// for _ in 0..4 {
    ///     search.next(); // the start enters OPEN, is expanded, two neighbours enter
    /// }
    /// let list = search.open_list(10);
    /// assert_eq!(list.open, 2);
    /// assert_eq!((list.entries[0].g, list.entries[0].f), (1.0, 8.0));
    /// let next = search.by_ref().find(|e| matches!(e, Event::Expand { .. })).unwrap();
    /// assert_eq!(next.cell(), Some(list.entries[0].cell));
    /// ```
    pub fn open_list(&self, limit: usize) -> OpenList {
        let mut open = self.open.clone();
        let entries_open = self.drain(limit, CellState::Open, || open.pop_any());
        let waiting = if self.cfg.filter == FilterMode::Deferred {
            let c = &self.frame.counters;
            c.filtered.saturating_sub(c.released)
        } else {
            0
        };
        let mut deferred: BinaryHeap<Entry> = self.deferred.clone();
        let entries_deferred = self.drain(limit, CellState::Filtered, || {
            deferred.pop().map(|e| (e.f, Some(e.tie), e.cell))
        });
        OpenList {
            order: OpenOrder::F,
            tie: self.cfg.tie,
            open: self.frame.counters.open_size,
            entries: entries_open,
            waiting,
            deferred: entries_deferred,
        }
    }

    /// Pops `pop` (a copy of a queue) as the planner does: an entry counts only while its
    /// cell is in state `wanted` with that very F, and a cell only once (the planner
    /// would have moved it on after its first pop).
    fn drain(
        &self,
        limit: usize,
        wanted: CellState,
        mut pop: impl FnMut() -> Option<(u64, Option<u64>, u32)>,
    ) -> Vec<crate::search::open_list::OpenEntry> {
        let mut seen = HashSet::new();
        let next = || loop {
            let (f_bits, tie_bits, cell) = pop()?;
            let c = cell as usize;
            if self.frame.get(cell) != wanted
                || f_bits != order_bits(self.g[c] + self.h[c])
                || !seen.insert(cell)
            {
                continue;
            }
            let point = self.frame.grid.point(cell);
            let mut h = self.cfg.heuristic.estimate(point, self.frame.goal);
            if self.cfg.cross != 0.0 {
                h += self.cfg.cross * cross_product(point, self.frame.start, self.frame.goal);
            }
            let g = self.g[c];
            return Some(Popped {
                cell,
                point,
                g,
                h,
                cos: self.cosine.at(point),
                h1: self.h[c],
                f: from_order_bits(f_bits),
                // The key the entry was queued with, which is what orders the pops: it
                // can differ from today's G by an ulp when a cheaper G rounded to the
                // same F and left the older entry live (8-connected sums of √2).
                tie_key: match (self.cfg.tie, tie_bits) {
                    (TieBreak::HighG, Some(t)) => Some(-from_order_bits(t)),
                    (TieBreak::LowG, Some(t)) => Some(from_order_bits(t)),
                    (TieBreak::HighG | TieBreak::LowG, None) => Some(g),
                    (TieBreak::Fifo | TieBreak::Lifo, _) => None,
                },
            });
        };
        entries(limit, true, next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{Grid, Neighborhood, Point};
    use crate::heuristic::Heuristic;
    use crate::search::{BestFirstConfig, Event};

    /// The list is exactly what the planner's own pops return, to the last cell: pop a
    /// copy of the search until OPEN is empty and compare, at every step of searches
    /// with both OPEN queues, every tie-break and filter mode.
    #[test]
    fn the_list_is_the_planners_pop_order() {
        let (s, goal) = (Point::new(1, 1), Point::new(17, 12));
        let mut compared = 0;
        for seed in 0..3 {
            let grid = Grid::random(19, 14, 0.15 * seed as f64, seed, &[s, goal]).unwrap();
            for &tie in TieBreak::ALL {
                for &filter in FilterMode::ALL {
                    for (neighborhood, heuristic, omega) in [
                        (Neighborhood::Four, Heuristic::Manhattan, 0.0),
                        (Neighborhood::Four, Heuristic::Manhattan, 1.0),
                        (Neighborhood::Eight, Heuristic::Octile, 1.0),
                        (Neighborhood::Eight, Heuristic::Euclidean, 0.0),
                    ] {
                        let cfg = BestFirstConfig {
                            neighborhood,
                            heuristic,
                            omega,
                            filter,
                            tie,
                            min_cos: 0.3,
                            ..BestFirstConfig::astar(neighborhood)
                        };
                        let mut search = BestFirst::new(&grid, s, goal, cfg).unwrap();
                        loop {
                            let list = search.open_list(usize::MAX);
                            assert_eq!(list.entries.len() as u64, list.open, "{cfg:?}");
                            let mut copy = search.clone();
                            let mut popped = Vec::new();
                            while let Some((cell, f)) = copy.pop_open() {
                                copy.frame.set(cell, CellState::Closed);
                                popped.push((cell, f));
                            }
                            let listed: Vec<(u32, f64)> =
                                list.entries.iter().map(|e| (e.cell, e.f)).collect();
                            assert_eq!(listed, popped, "{cfg:?}");
                            let mut released = Vec::new();
                            while let Some(e) = copy.pop_deferred() {
                                copy.frame.set(e.cell, CellState::Closed);
                                released.push(e.cell);
                            }
                            let listed: Vec<u32> = list.deferred.iter().map(|e| e.cell).collect();
                            assert_eq!(listed, released, "{cfg:?}");
                            assert_eq!(list.waiting as usize, released.len(), "{cfg:?}");
                            compared += 1;
                            if search.next().is_none() {
                                break;
                            }
                        }
                    }
                }
            }
        }
        assert!(compared > 10_000, "{compared}");
    }

    /// H, H₁ and F are the planner's numbers: F = G + H₁, H₁ = H − ω·cos θ, and the
    /// expand event of the first entry carries the same G, H₁ and F.
    #[test]
    fn entries_carry_the_planners_numbers() {
        let (s, goal) = (Point::new(0, 3), Point::new(15, 9));
        let grid = Grid::random(16, 12, 0.2, 5, &[s, goal]).unwrap();
        let cfg = BestFirstConfig {
            omega: 1.0,
            filter: FilterMode::Deferred,
            ..BestFirstConfig::astar(Neighborhood::Eight)
        };
        let mut search = BestFirst::new(&grid, s, goal, cfg).unwrap();
        let mut expansions = 0;
        loop {
            let list = search.open_list(3);
            assert!(list.entries.len() <= 3);
            for e in list.entries.iter().chain(&list.deferred) {
                assert_eq!(e.f, e.g + e.h1);
                assert!((e.h1 - (e.h - e.cos)).abs() < 1e-12, "{e:?}");
                assert_eq!(e.cell, grid.id(Point::new(e.x, e.y)));
            }
            match search.next() {
                Some(Event::Expand { cell, g, h, f }) => {
                    let first = list.entries[0];
                    assert_eq!((cell, g, h, f), (first.cell, first.g, first.h1, first.f));
                    expansions += 1;
                }
                Some(_) => {}
                None => break,
            }
        }
        assert!(expansions > 10);
    }

    /// Tie groups: equal F (and G for the G tie-breaks) share `tied`, ranks count up
    /// within a group, and a group cut by the limit is still counted in full.
    #[test]
    fn tie_groups_are_counted_past_the_limit() {
        let grid = Grid::new(9, 9).unwrap();
        for &tie in TieBreak::ALL {
            let cfg = BestFirstConfig {
                heuristic: Heuristic::Zero,
                tie,
                ..BestFirstConfig::astar(Neighborhood::Four)
            };
            // Dijkstra from the centre: after the first ring is expanded, OPEN holds the
            // 8 cells at distance 2, all with F = 2.
            let mut search =
                BestFirst::new(&grid, Point::new(4, 4), Point::new(0, 0), cfg).unwrap();
            while search.frame.counters.expanded < 5
                || !matches!(search.clone().next(), Some(Event::Expand { .. }))
            {
                search.next();
            }
            let full = search.open_list(usize::MAX);
            assert_eq!(full.entries.len(), 8, "{tie:?}");
            assert!(full.entries.iter().all(|e| e.f == 2.0 && e.tied == 8));
            let ranks: Vec<u32> = full.entries.iter().map(|e| e.tie_rank).collect();
            assert_eq!(ranks, (0..8).collect::<Vec<_>>());
            let cut = search.open_list(3);
            assert_eq!(cut.entries, full.entries[..3].to_vec());
        }
    }
}
