//! Breadth-first search: the paper's ground truth on 4-connected grids.
//!
//! BFS expands cells in the order they were reached, so on a grid where every step
//! costs 1 it returns a shortest path. On 8-connected grids it minimises the number of
//! moves, not their cost; use Dijkstra there.

use std::sync::Arc;

use super::{CellInfo, CellState, Event, Frame, StepSearch, NO_PARENT};
use crate::error::Result;
use crate::grid::{Grid, Neighborhood, Neighbors, Point};
use crate::heuristic::{cos_theta, Heuristic};

#[derive(Debug, Clone)]
enum Phase {
    Start,
    Pop,
    Neighbors(u32, Neighbors),
    Found,
    Done,
}

/// A step-wise breadth-first search.
///
/// ```
/// use cosine_astar::grid::{Grid, Neighborhood, Point};
/// use cosine_astar::search::{Bfs, StepSearch};
/// let grid = Grid::new(4, 3).unwrap();
/// let mut bfs = Bfs::new(&grid, Point::new(0, 0), Point::new(3, 2), Neighborhood::Four).unwrap();
/// assert_eq!(bfs.run_to_end().length, Some(5.0));
/// ```
#[derive(Debug, Clone)]
pub struct Bfs {
    frame: Frame,
    neighborhood: Neighborhood,
    g: Vec<f64>,
    parent: Vec<u32>,
    queue: Vec<u32>,
    head: usize,
    phase: Phase,
}

impl Bfs {
    /// A search from `start` to `goal`; both must be free cells of `grid`.
    pub fn new(grid: &Grid, start: Point, goal: Point, neighborhood: Neighborhood) -> Result<Self> {
        Bfs::shared(Arc::new(grid.clone()), start, goal, neighborhood)
    }

    /// A search on a shared grid (not copied); see [`new`](Self::new).
    pub fn shared(
        grid: Arc<Grid>,
        start: Point,
        goal: Point,
        neighborhood: Neighborhood,
    ) -> Result<Self> {
        let mut bfs = Bfs {
            frame: Frame::shared(grid, start, goal)?,
            neighborhood,
            g: Vec::new(),
            parent: Vec::new(),
            queue: Vec::new(),
            head: 0,
            phase: Phase::Start,
        };
        bfs.reset_buffers();
        Ok(bfs)
    }

    /// Starts over on a (possibly different) grid and endpoints, reusing the buffers; a
    /// grid equal to the one held is not copied.
    pub fn restart_on(&mut self, grid: &Grid, start: Point, goal: Point) -> Result<()> {
        self.frame.reset(grid, start, goal)?;
        self.reset_buffers();
        Ok(())
    }

    /// After a frame reset. g and parent are read only for cells this search reached
    /// (their state is neither free nor blocked), so they keep stale values elsewhere.
    fn reset_buffers(&mut self) {
        let n = self.frame.grid.len();
        self.g.resize(n, f64::INFINITY);
        self.parent.resize(n, NO_PARENT);
        self.queue.clear();
        self.head = 0;
        self.phase = Phase::Start;
    }

    fn enqueue(&mut self, cell: u32, parent: u32, g: f64) {
        self.frame.set(cell, CellState::Open);
        self.g[cell as usize] = g;
        self.parent[cell as usize] = parent;
        self.queue.push(cell);
        self.frame.counters.open_size += 1;
        self.frame.counters.max_open = self
            .frame
            .counters
            .max_open
            .max(self.frame.counters.open_size);
    }

    fn step(&mut self) -> Option<Event> {
        loop {
            match std::mem::replace(&mut self.phase, Phase::Done) {
                Phase::Done => return None,
                Phase::Start => {
                    let s = self.frame.grid.id(self.frame.start);
                    self.enqueue(s, NO_PARENT, 0.0);
                    self.phase = Phase::Pop;
                    return Some(Event::Open {
                        cell: s,
                        parent: None,
                        g: 0.0,
                        h: 0.0,
                        f: 0.0,
                    });
                }
                Phase::Pop => {
                    let Some(&q) = self.queue.get(self.head) else {
                        return Some(Event::Exhausted);
                    };
                    self.head += 1;
                    self.frame.set(q, CellState::Closed);
                    self.frame.counters.open_size -= 1;
                    self.frame.counters.expanded += 1;
                    self.phase = if self.frame.grid.point(q) == self.frame.goal {
                        Phase::Found
                    } else {
                        Phase::Neighbors(q, self.frame.grid.neighbors(q, self.neighborhood))
                    };
                    let g = self.g[q as usize];
                    return Some(Event::Expand {
                        cell: q,
                        g,
                        h: 0.0,
                        f: g,
                    });
                }
                Phase::Neighbors(q, mut around) => {
                    for (n, cost) in around.by_ref() {
                        if self.frame.byte(n) == CellState::Free as u8 {
                            let g = self.g[q as usize] + cost;
                            self.enqueue(n, q, g);
                            self.frame.counters.opened += 1;
                            self.phase = Phase::Neighbors(q, around);
                            return Some(Event::Open {
                                cell: n,
                                parent: Some(q),
                                g,
                                h: 0.0,
                                f: g,
                            });
                        }
                    }
                    self.phase = Phase::Pop;
                }
                Phase::Found => {
                    return Some(self.frame.found(&self.parent, &self.g));
                }
            }
        }
    }
}

super::iterate_by_step!(Bfs);

impl StepSearch for Bfs {
    fn frame(&self) -> &Frame {
        &self.frame
    }
    fn frame_mut(&mut self) -> Option<&mut Frame> {
        Some(&mut self.frame)
    }
    fn cell_info(&self, id: u32) -> CellInfo {
        let i = id as usize;
        let p = self.frame.grid.point(id);
        let state = self.frame.get(id);
        let reached = !matches!(state, CellState::Free | CellState::Blocked);
        let parent = self.parent[i];
        CellInfo {
            point: p,
            state,
            g: reached.then_some(self.g[i]),
            h: Heuristic::Zero.estimate(p, self.frame.goal),
            cos: cos_theta(p, self.frame.start, self.frame.goal),
            cos_term: 0.0,
            f: reached.then_some(self.g[i]),
            parent: (reached && parent != NO_PARENT).then(|| self.frame.grid.point(parent)),
        }
    }
    fn is_finished(&self) -> bool {
        matches!(self.phase, Phase::Done)
    }
    fn restart(&mut self, start: Point, goal: Point) -> Result<()> {
        self.frame.restart(start, goal)?;
        self.reset_buffers();
        Ok(())
    }
    fn open_list(&self, limit: usize) -> Option<super::OpenList> {
        Some(super::open_list::arrival_list(
            &self.frame,
            &self.g,
            &self.queue[self.head..],
            limit,
        ))
    }
}
