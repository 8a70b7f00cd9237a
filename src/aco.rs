//! Ant colony optimisation (ACO): the paper's other control, as a step-wise search.
//!
//! The colony works in iterations. In each, `ants` ants walk one after the other from the
//! start; an ant at cell `i` picks a free neighbour `j` it has not visited yet (its
//! tabu list) with probability proportional to `τ(j)^α · η(i, j)^β`, where `τ` is the
//! pheromone on `j` and `η` comes from the distance to the goal `H` (Manhattan on
//! 4-connected grids, octile on 8-connected ones): `η(i, j) = 1 / (1 + c(i, j) + H(j) −
//! H(i))`, one over one plus the step's cost beyond the progress it makes towards the
//! goal (A\*'s reduced cost). A step straight towards the goal has η = 1, a step away
//! η = 1/3 on a 4-connected grid. The textbook `1 / H(j)` would hardly tell the two
//! apart far from the goal (1/100 against 1/102), and the ants would wander.
//!
//! * **Dead ends**: an ant with no unvisited free neighbour steps back to the previous
//!   cell of its path (the dead end stays tabu) and chooses again. An ant that backs up
//!   to the start with nothing left has failed. Each ant therefore ends after at most
//!   twice as many moves as there are free cells, and its path never has a loop.
//! * **Pheromone update**, once every ant of an iteration is done: every cell
//!   evaporates, `τ ← (1 − ρ)·τ`, then each ant that reached the goal adds `Q / L` to
//!   every cell of its path, `L` being the path cost (Ant System, pheromone on cells).
//! * **Result**: the cheapest path any ant found in any iteration (the first one found
//!   among equals). Work is counted in ant moves ([`Counters::expanded`](crate::search::Counters::expanded)).
//!
//! Everything random comes from one ChaCha8 stream seeded by [`AcoOptions::seed`], drawn
//! as `u32`s, and the powers use the pure-Rust `libm`, so a run gives the same path
//! natively and in wasm.
//!
//! ```
//! use cosine_astar::aco::{Aco, AcoOptions};
//! use cosine_astar::grid::{Grid, Neighborhood, Point};
//! use cosine_astar::search::StepSearch;
//! let grid = Grid::random(20, 20, 0.2, 3, &[Point::new(0, 0), Point::new(19, 19)]).unwrap();
//! let opts = AcoOptions { ants: 5, iterations: 5, ..AcoOptions::default() };
//! let mut aco = Aco::new(&grid, Point::new(0, 0), Point::new(19, 19), Neighborhood::Four, opts).unwrap();
//! let outcome = aco.run_to_end();
//! if let Some(length) = outcome.length {
//!     assert!(length >= 38.0); // never shorter than the Manhattan distance
//! }
//! ```

use std::sync::Arc;

use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::grid::{Grid, Neighborhood, Point};
use crate::heuristic::{cos_theta, Heuristic};
use crate::search::{CellInfo, CellState, Event, Frame, StepSearch};

/// The parameters of the colony. The paper gives none; these defaults find a path on
/// most 80×80 maps in a few milliseconds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(default, rename_all = "camelCase", deny_unknown_fields)]
pub struct AcoOptions {
    /// Ants per iteration (1..=10 000).
    pub ants: u32,
    /// Iterations (1..=100 000).
    pub iterations: u32,
    /// α, the weight of pheromone (≥ 0).
    pub alpha: f64,
    /// β, the weight of the heuristic η(i, j) = 1 / (1 + c(i, j) + H(j) − H(i)) (≥ 0).
    pub beta: f64,
    /// ρ, the share of pheromone that evaporates each iteration (0..=1).
    pub rho: f64,
    /// Q: an ant whose path costs L adds Q / L to each of its cells (> 0).
    pub q: f64,
    /// The pheromone every cell starts with (> 0).
    pub tau0: f64,
    /// Seed of the random stream.
    #[cfg_attr(feature = "wasm", tsify(type = "number | bigint"))]
    pub seed: u64,
}

impl Default for AcoOptions {
    fn default() -> Self {
        AcoOptions {
            ants: 10,
            iterations: 20,
            alpha: 1.0,
            beta: 3.0,
            rho: 0.1,
            q: 100.0,
            tau0: 1.0,
            seed: 1,
        }
    }
}

impl AcoOptions {
    /// Checks every parameter against the ranges documented on its field.
    pub fn validate(&self) -> Result<()> {
        let bad = |what: &str, v: String| Err(Error::Parameter(format!("ACO {what}, got {v}")));
        if !(1..=10_000).contains(&self.ants) {
            return bad("ants must be in 1..=10000", self.ants.to_string());
        }
        if !(1..=100_000).contains(&self.iterations) {
            return bad(
                "iterations must be in 1..=100000",
                self.iterations.to_string(),
            );
        }
        for (name, v) in [("α (alpha)", self.alpha), ("β (beta)", self.beta)] {
            if !v.is_finite() || v < 0.0 {
                return bad(
                    &format!("{name} must be a finite number ≥ 0"),
                    v.to_string(),
                );
            }
        }
        if !(0.0..=1.0).contains(&self.rho) {
            return bad("ρ (rho) must be in [0, 1]", self.rho.to_string());
        }
        for (name, v) in [("Q (q)", self.q), ("τ₀ (tau0)", self.tau0)] {
            if !v.is_finite() || v <= 0.0 {
                return bad(
                    &format!("{name} must be a finite number > 0"),
                    v.to_string(),
                );
            }
        }
        Ok(())
    }
}

/// `x^e` by multiplication for small whole `e` and through the pure-Rust `libm`
/// otherwise, so that wasm and native builds agree bit for bit.
#[inline]
fn power(x: f64, e: f64) -> f64 {
    if e == e.trunc() && (0.0..=8.0).contains(&e) {
        let mut r = 1.0;
        for _ in 0..e as u32 {
            r *= x;
        }
        r
    } else {
        libm::pow(x, e)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Put the next ant on the start.
    Place,
    /// The current ant makes one move (or finds itself at the goal).
    Walk,
    /// Evaporate and deposit, then announce the iteration.
    Update,
    /// Announce the result.
    Finish,
    Done,
}

/// A step-wise ant colony search. Cell states: cells any ant has walked are
/// [`CellState::Closed`], the current ant's path is [`CellState::Open`], and at the end
/// the best path is [`CellState::Path`].
#[derive(Debug, Clone)]
pub struct Aco {
    frame: Frame,
    neighborhood: Neighborhood,
    heuristic: Heuristic,
    opts: AcoOptions,
    rng: ChaCha8Rng,
    tau: Vec<f64>,
    /// H per cell, computed once.
    h: Vec<f64>,
    /// The serial of the last ant that visited each cell (its tabu list).
    visited_by: Vec<u32>,
    serial: u32,
    /// The current ant's path and the cost to each of its cells.
    walk: Vec<u32>,
    walk_g: Vec<f64>,
    /// Paths of this iteration's successful ants, end to end, with (end, cost) marks.
    deposits: Vec<u32>,
    deposit_marks: Vec<(usize, f64)>,
    best: Vec<u32>,
    best_length: Option<f64>,
    iteration: u32,
    ant: u32,
    phase: Phase,
}

impl Aco {
    /// A colony from `start` to `goal`; both must be free cells of `grid`.
    pub fn new(
        grid: &Grid,
        start: Point,
        goal: Point,
        neighborhood: Neighborhood,
        opts: AcoOptions,
    ) -> Result<Self> {
        Aco::shared(Arc::new(grid.clone()), start, goal, neighborhood, opts)
    }

    /// A colony on a shared grid (not copied); see [`new`](Self::new).
    pub fn shared(
        grid: Arc<Grid>,
        start: Point,
        goal: Point,
        neighborhood: Neighborhood,
        opts: AcoOptions,
    ) -> Result<Self> {
        opts.validate()?;
        let frame = Frame::shared(grid, start, goal)?;
        let mut aco = Aco {
            frame,
            neighborhood,
            heuristic: Heuristic::default_for(neighborhood),
            opts,
            rng: ChaCha8Rng::seed_from_u64(opts.seed),
            tau: Vec::new(),
            h: Vec::new(),
            visited_by: Vec::new(),
            serial: 0,
            walk: Vec::new(),
            walk_g: Vec::new(),
            deposits: Vec::new(),
            deposit_marks: Vec::new(),
            best: Vec::new(),
            best_length: None,
            iteration: 0,
            ant: 0,
            phase: Phase::Place,
        };
        aco.reset_buffers();
        Ok(aco)
    }

    /// After a frame reset: the colony as new, reusing its buffers. The pheromone and H
    /// cover the whole grid by nature (every cell starts at τ₀), so this is O(grid).
    fn reset_buffers(&mut self) {
        let n = self.frame.grid.len();
        let (grid, goal, heuristic) = (&*self.frame.grid, self.frame.goal, self.heuristic);
        self.h.clear();
        self.h
            .extend((0..n as u32).map(|c| heuristic.estimate(grid.point(c), goal)));
        self.tau.clear();
        self.tau.resize(n, self.opts.tau0);
        self.visited_by.clear();
        self.visited_by.resize(n, 0);
        self.rng = ChaCha8Rng::seed_from_u64(self.opts.seed);
        self.serial = 0;
        self.walk.clear();
        self.walk_g.clear();
        self.deposits.clear();
        self.deposit_marks.clear();
        self.best.clear();
        self.best_length = None;
        self.iteration = 0;
        self.ant = 0;
        self.phase = Phase::Place;
    }

    /// The options in use.
    pub fn options(&self) -> &AcoOptions {
        &self.opts
    }

    /// The pheromone τ on each cell, row by row.
    pub fn pheromone(&self) -> &[f64] {
        &self.tau
    }

    /// The current ant's path, start first (empty between ants).
    pub fn ant_path(&self) -> &[u32] {
        &self.walk
    }

    /// The iteration now running (0-based; equals `iterations` once all are done).
    pub fn iteration(&self) -> u32 {
        self.iteration
    }

    /// The ant now walking, 0-based within its iteration.
    pub fn ant(&self) -> u32 {
        self.ant
    }

    fn set_state(&mut self, cell: u32, s: CellState) {
        self.frame.set(cell, s);
    }

    /// A uniform number in [0, 1) from one `u32` draw.
    fn unit(&mut self) -> f64 {
        self.rng.next_u32() as f64 * (1.0 / 4_294_967_296.0)
    }

    /// Chooses the next cell among the free, unvisited neighbours of `from`.
    fn choose(&mut self, from: u32) -> Option<(u32, f64)> {
        let mut cand = [(0u32, 0.0f64, 0.0f64); 8];
        let mut len = 0;
        let mut total = 0.0;
        let h_from = self.h[from as usize];
        for (c, cost) in self.frame.grid.neighbors(from, self.neighborhood) {
            if self.visited_by[c as usize] != self.serial {
                let reduced = (cost + self.h[c as usize] - h_from).max(0.0);
                let eta = power(1.0 / (1.0 + reduced), self.opts.beta);
                let w = power(self.tau[c as usize], self.opts.alpha) * eta;
                total += w;
                cand[len] = (c, cost, w);
                len += 1;
            }
        }
        match len {
            0 => None,
            1 => Some((cand[0].0, cand[0].1)),
            _ if !(total > 0.0 && total.is_finite()) => {
                // Weights underflowed or overflowed: choose uniformly instead.
                let k = (self.unit() * len as f64) as usize;
                let (c, cost, _) = cand[k.min(len - 1)];
                Some((c, cost))
            }
            _ => {
                let mut r = self.unit() * total;
                for &(c, cost, w) in &cand[..len - 1] {
                    if r < w {
                        return Some((c, cost));
                    }
                    r -= w;
                }
                Some((cand[len - 1].0, cand[len - 1].1))
            }
        }
    }

    fn visit(&mut self, cell: u32) {
        if self.frame.byte(cell) == CellState::Free as u8 {
            self.frame.counters.opened += 1;
        }
        self.visited_by[cell as usize] = self.serial;
        self.set_state(cell, CellState::Open);
    }

    /// Ends the current ant: its cells become walked, its path is kept for the deposit.
    fn finish_ant(&mut self, reached: bool) -> Event {
        let length = reached.then(|| *self.walk_g.last().unwrap_or(&0.0));
        for i in 0..self.walk.len() {
            let c = self.walk[i];
            self.set_state(c, CellState::Closed);
        }
        if let Some(l) = length {
            self.deposits.extend_from_slice(&self.walk);
            self.deposit_marks.push((self.deposits.len(), l));
            if self.best_length.is_none_or(|b| l < b) {
                self.best_length = Some(l);
                self.best.clone_from(&self.walk);
            }
        }
        self.walk.clear();
        self.walk_g.clear();
        let ant = self.ant;
        self.ant += 1;
        self.phase = if self.ant == self.opts.ants {
            Phase::Update
        } else {
            Phase::Place
        };
        Event::AntDone { ant, length }
    }

    fn update_pheromone(&mut self) {
        let keep = 1.0 - self.opts.rho;
        for t in &mut self.tau {
            *t *= keep;
        }
        let mut from = 0;
        for &(end, length) in &self.deposit_marks {
            // A zero-cost path (start = goal) deposits as if it cost one step.
            let amount = self.opts.q / length.max(1.0);
            for &c in &self.deposits[from..end] {
                self.tau[c as usize] += amount;
            }
            from = end;
        }
        self.deposits.clear();
        self.deposit_marks.clear();
    }

    fn step(&mut self) -> Option<Event> {
        match self.phase {
            Phase::Done => None,
            Phase::Place => {
                self.serial += 1;
                let s = self.frame.grid.id(self.frame.start);
                self.walk.push(s);
                self.walk_g.push(0.0);
                self.visit(s);
                self.phase = Phase::Walk;
                Some(Event::AntMove {
                    ant: self.ant,
                    cell: s,
                })
            }
            Phase::Walk => {
                let here = *self.walk.last()?;
                if here == self.frame.grid.id(self.frame.goal) {
                    return Some(self.finish_ant(true));
                }
                self.frame.counters.expanded += 1;
                let cell = if let Some((next, cost)) = self.choose(here) {
                    let g = self.walk_g.last().copied().unwrap_or(0.0) + cost;
                    self.walk.push(next);
                    self.walk_g.push(g);
                    self.visit(next);
                    next
                } else {
                    // Dead end: step back; the dead end stays tabu.
                    self.walk.pop();
                    self.walk_g.pop();
                    self.set_state(here, CellState::Closed);
                    match self.walk.last() {
                        Some(&back) => back,
                        None => {
                            self.frame.counters.expanded -= 1;
                            return Some(self.finish_ant(false));
                        }
                    }
                };
                Some(Event::AntMove {
                    ant: self.ant,
                    cell,
                })
            }
            Phase::Update => {
                self.update_pheromone();
                let index = self.iteration;
                self.iteration += 1;
                self.ant = 0;
                self.phase = if self.iteration == self.opts.iterations {
                    Phase::Finish
                } else {
                    Phase::Place
                };
                Some(Event::Iteration {
                    index,
                    best: self.best_length,
                })
            }
            Phase::Finish => {
                self.phase = Phase::Done;
                Some(match self.best_length {
                    Some(length) => self.frame.found_path(self.best.clone(), length),
                    None => Event::Exhausted,
                })
            }
        }
    }
}

crate::search::iterate_by_step!(Aco);

impl StepSearch for Aco {
    fn frame(&self) -> &Frame {
        &self.frame
    }
    fn cell_info(&self, id: u32) -> CellInfo {
        let p = self.frame.grid.point(id);
        CellInfo {
            point: p,
            state: self.frame.get(id),
            g: None,
            h: self.heuristic.estimate(p, self.frame.goal),
            cos: cos_theta(p, self.frame.start, self.frame.goal),
            cos_term: 0.0,
            f: None,
            parent: None,
        }
    }
    fn is_finished(&self) -> bool {
        self.phase == Phase::Done
    }
    fn restart(&mut self, start: Point, goal: Point) -> Result<()> {
        self.frame.restart(start, goal)?;
        self.reset_buffers();
        Ok(())
    }
    /// The best path so far, while the colony runs too (the frame's once finished).
    fn path(&self) -> &[u32] {
        &self.best
    }
    /// The cost of the best path so far, while the colony runs too.
    fn length(&self) -> Option<f64> {
        self.best_length
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walls_make_it_fail_cleanly() {
        let mut g = Grid::new(5, 1).unwrap();
        g.set_blocked(Point::new(2, 0), true).unwrap();
        let mut aco = Aco::new(
            &g,
            Point::new(0, 0),
            Point::new(4, 0),
            Neighborhood::Four,
            AcoOptions::default(),
        )
        .unwrap();
        let events: Vec<Event> = aco.by_ref().collect();
        assert_eq!(events.last(), Some(&Event::Exhausted));
        assert!(aco.length().is_none() && aco.path().is_empty());
        // Each ant: placed, one step right, one back, then stuck.
        let ant_done = events
            .iter()
            .filter(|e| matches!(e, Event::AntDone { length: None, .. }))
            .count();
        assert_eq!(ant_done, 10 * 20);
    }

    #[test]
    fn corridor_is_walked_straight() {
        let g = Grid::new(6, 1).unwrap();
        let mut aco = Aco::new(
            &g,
            Point::new(0, 0),
            Point::new(5, 0),
            Neighborhood::Four,
            AcoOptions {
                ants: 2,
                iterations: 3,
                ..AcoOptions::default()
            },
        )
        .unwrap();
        let out = aco.run_to_end();
        assert_eq!(out.length, Some(5.0));
        assert_eq!(out.counters.expanded, 5 * 2 * 3);
        // Evaporated three times, and deposited 100 / 5 by each of two ants each time.
        let tau = aco.pheromone()[0];
        let mut want = 1.0;
        for _ in 0..3 {
            want = want * 0.9 + 2.0 * 20.0;
        }
        assert!((tau - want).abs() < 1e-9, "{tau} vs {want}");
    }

    #[test]
    fn rejects_bad_options() {
        let g = Grid::new(3, 3).unwrap();
        for opts in [
            AcoOptions {
                ants: 0,
                ..AcoOptions::default()
            },
            AcoOptions {
                rho: 1.5,
                ..AcoOptions::default()
            },
            AcoOptions {
                beta: f64::NAN,
                ..AcoOptions::default()
            },
            AcoOptions {
                q: 0.0,
                ..AcoOptions::default()
            },
        ] {
            let r = Aco::new(
                &g,
                Point::new(0, 0),
                Point::new(2, 2),
                Neighborhood::Four,
                opts,
            );
            assert!(matches!(r, Err(Error::Parameter(_))));
        }
    }
}
