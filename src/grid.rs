//! The grid: free and blocked cells, their neighbourhoods, and seeded random maps.
//!
//! Cells are addressed by `(x, y)` with `x` the column and `y` the row, origin top-left,
//! as in Moving AI files. Internally a cell is a flat id `y * width + x`, so every
//! per-cell quantity in the crate is a plain array indexed by cell id.

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The largest width or height a grid may have.
pub const MAX_SIDE: u32 = 4096;

/// A cell position: `x` is the column, `y` the row, origin top-left.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Point {
    /// Column, from 0 at the left.
    pub x: u32,
    /// Row, from 0 at the top.
    pub y: u32,
}

impl Point {
    /// A point at column `x`, row `y`.
    pub const fn new(x: u32, y: u32) -> Self {
        Point { x, y }
    }
}

impl std::fmt::Display for Point {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "({}, {})", self.x, self.y)
    }
}

/// Which cells count as neighbours of a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(try_from = "u8", into = "u8")]
pub enum Neighborhood {
    /// Up, down, left, right; each step costs 1 (the paper's model).
    #[default]
    Four,
    /// The four above plus diagonals costing √2. A diagonal step needs both orthogonal
    /// cells it passes free (no corner cutting), as in the Moving AI benchmarks.
    Eight,
}

impl TryFrom<u8> for Neighborhood {
    type Error = Error;
    fn try_from(n: u8) -> Result<Self> {
        match n {
            4 => Ok(Neighborhood::Four),
            8 => Ok(Neighborhood::Eight),
            _ => Err(Error::Parameter(format!(
                "neighbourhood must be 4 or 8, got {n}"
            ))),
        }
    }
}

impl From<Neighborhood> for u8 {
    fn from(n: Neighborhood) -> u8 {
        match n {
            Neighborhood::Four => 4,
            Neighborhood::Eight => 8,
        }
    }
}

/// The neighbours of one cell: at most eight `(cell id, step cost)` pairs, no allocation.
///
/// Kept small (ids only; the orthogonal ones come first) because the search builds one
/// per expanded cell.
#[derive(Debug, Clone, Copy, Default)]
pub struct Neighbors {
    items: [u32; 8],
    len: u8,
    orthogonal: u8,
    next: u8,
}

impl Neighbors {
    /// Appends `c` when `ok` (branch-free: the slot is written either way).
    #[inline]
    fn push(&mut self, ok: bool, c: u32) {
        self.items[self.len as usize] = c;
        self.len += ok as u8;
    }
}

impl Iterator for Neighbors {
    type Item = (u32, f64);
    #[inline]
    fn next(&mut self) -> Option<(u32, f64)> {
        let i = self.next;
        if i < self.len {
            self.next += 1;
            let cost = if i < self.orthogonal {
                1.0
            } else {
                std::f64::consts::SQRT_2
            };
            Some((self.items[i as usize], cost))
        } else {
            None
        }
    }
}

/// A `width × height` grid of free and blocked cells.
///
/// ```
/// use cosine_astar::grid::{Grid, Point};
/// let mut grid = Grid::new(3, 2).unwrap();
/// grid.set_blocked(Point::new(1, 0), true).unwrap();
/// assert!(grid.is_blocked(grid.id(Point::new(1, 0))));
/// assert_eq!(grid.free_count(), 5);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grid {
    width: u32,
    height: u32,
    blocked: Vec<bool>,
}

impl Grid {
    /// An empty (all free) grid. Both sides must be in `1..=MAX_SIDE`.
    pub fn new(width: u32, height: u32) -> Result<Grid> {
        check_size(width, height)?;
        Ok(Grid {
            width,
            height,
            blocked: vec![false; width as usize * height as usize],
        })
    }

    /// A grid whose cells are given row by row, `true` meaning blocked.
    pub fn from_cells(width: u32, height: u32, blocked: Vec<bool>) -> Result<Grid> {
        check_size(width, height)?;
        if blocked.len() != width as usize * height as usize {
            return Err(Error::Size(format!(
                "{} cells given for a {width}×{height} grid",
                blocked.len()
            )));
        }
        Ok(Grid {
            width,
            height,
            blocked,
        })
    }

    /// A seeded random map with exactly `round(rate × cells)` blocked cells, placed
    /// uniformly among the cells other than `keep_free` (usually start and goal).
    ///
    /// The same arguments give the same map on every platform, natively and in wasm.
    ///
    /// ```
    /// use cosine_astar::grid::{Grid, Point};
    /// let keep = [Point::new(0, 0), Point::new(9, 9)];
    /// let a = Grid::random(10, 10, 0.3, 7, &keep).unwrap();
    /// assert_eq!(a.blocked_count(), 30);
    /// assert_eq!(a, Grid::random(10, 10, 0.3, 7, &keep).unwrap());
    /// ```
    pub fn random(
        width: u32,
        height: u32,
        rate: f64,
        seed: u64,
        keep_free: &[Point],
    ) -> Result<Grid> {
        let mut grid = Grid::new(width, height)?;
        if !(0.0..1.0).contains(&rate) {
            return Err(Error::Parameter(format!(
                "obstacle rate must be in [0, 1), got {rate}"
            )));
        }
        let mut keep: Vec<u32> = Vec::with_capacity(keep_free.len());
        for &p in keep_free {
            keep.push(grid.checked_id(p)?);
        }
        keep.sort_unstable();
        keep.dedup();
        let cells = grid.len() as u32;
        let wanted = (rate * cells as f64).round() as u32;
        let candidates = cells - keep.len() as u32;
        if wanted > candidates {
            return Err(Error::Parameter(format!(
                "cannot block {wanted} of {candidates} cells that are not kept free"
            )));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        // Sample among candidate ranks, then map a rank to the cell id that skips the
        // kept cells. Ranks are u32 so wasm32 and 64-bit hosts draw the same numbers.
        let mut ranks: Vec<u32> = sample(&mut rng, candidates as usize, wanted as usize)
            .into_iter()
            .map(|r| r as u32)
            .collect();
        ranks.sort_unstable();
        let mut skipped = 0usize;
        for rank in ranks {
            while skipped < keep.len() && keep[skipped] <= rank + skipped as u32 {
                skipped += 1;
            }
            grid.blocked[(rank + skipped as u32) as usize] = true;
        }
        Ok(grid)
    }

    /// Number of columns.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Number of rows.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Number of cells, `width × height`.
    pub fn len(&self) -> usize {
        self.blocked.len()
    }

    /// Always false: a grid has at least one cell.
    pub fn is_empty(&self) -> bool {
        self.blocked.is_empty()
    }

    /// Whether `p` lies inside the grid.
    pub fn contains(&self, p: Point) -> bool {
        p.x < self.width && p.y < self.height
    }

    /// The cell id of `p`, which must lie inside the grid.
    pub fn id(&self, p: Point) -> u32 {
        debug_assert!(self.contains(p));
        p.y * self.width + p.x
    }

    /// The cell id of `p`, or an error naming the point if it lies outside.
    pub fn checked_id(&self, p: Point) -> Result<u32> {
        if self.contains(p) {
            Ok(self.id(p))
        } else {
            Err(Error::Point(format!(
                "{p} is outside the {}×{} grid",
                self.width, self.height
            )))
        }
    }

    /// The position of cell `id`.
    pub fn point(&self, id: u32) -> Point {
        Point::new(id % self.width, id / self.width)
    }

    /// Whether cell `id` is blocked.
    pub fn is_blocked(&self, id: u32) -> bool {
        self.blocked[id as usize]
    }

    /// The blocked flags, row by row.
    pub fn cells(&self) -> &[bool] {
        &self.blocked
    }

    /// The blocked flags as bytes, 1 blocked and 0 free, row by row: a search's initial
    /// cell states, copied with one `memcpy` (in wasm one `memory.copy`; a loop turning
    /// each flag into a byte is not vectorised there and costs about a cycle a cell).
    pub fn cell_bytes(&self) -> &[u8] {
        // SAFETY: `bool` is one byte holding 0 or 1 (same size and alignment as `u8`),
        // and every byte value is a valid `u8`; the slice borrows `self.blocked` as is.
        unsafe {
            std::slice::from_raw_parts(self.blocked.as_ptr().cast::<u8>(), self.blocked.len())
        }
    }

    /// Block or free the cell at `p`.
    pub fn set_blocked(&mut self, p: Point, blocked: bool) -> Result<()> {
        let id = self.checked_id(p)?;
        self.blocked[id as usize] = blocked;
        Ok(())
    }

    /// Number of blocked cells.
    pub fn blocked_count(&self) -> usize {
        self.blocked.iter().filter(|&&b| b).count()
    }

    /// Number of free cells.
    pub fn free_count(&self) -> usize {
        self.len() - self.blocked_count()
    }

    /// A point that may serve as a start or goal: inside and free, else a clear error.
    /// `role` names it in the message ("start", "goal").
    pub fn check_endpoint(&self, p: Point, role: &str) -> Result<u32> {
        let id = self.checked_id(p).map_err(|_| {
            Error::Point(format!(
                "{role} {p} is outside the {}×{} grid",
                self.width, self.height
            ))
        })?;
        if self.is_blocked(id) {
            return Err(Error::Point(format!("{role} {p} is on a blocked cell")));
        }
        Ok(id)
    }

    /// The free neighbours of cell `id` with their step costs.
    ///
    /// Order is fixed (right, down, left, up, then down-right, down-left, up-left,
    /// up-right) so every search is deterministic.
    #[inline]
    pub fn neighbors(&self, id: u32, neighborhood: Neighborhood) -> Neighbors {
        let (w, h) = (self.width, self.height);
        let (x, y) = (id % w, id / w);
        let free = |c: u32| !self.blocked[c as usize];
        let right = x + 1 < w && free(id + 1);
        let down = y + 1 < h && free(id + w);
        let left = x > 0 && free(id - 1);
        let up = y > 0 && free(id - w);
        let mut out = Neighbors::default();
        out.push(right, id.wrapping_add(1));
        out.push(down, id.wrapping_add(w));
        out.push(left, id.wrapping_sub(1));
        out.push(up, id.wrapping_sub(w));
        out.orthogonal = out.len;
        if neighborhood == Neighborhood::Eight {
            out.push(down && right && free(id + w + 1), id.wrapping_add(w + 1));
            out.push(
                down && left && free(id + w - 1),
                id.wrapping_add(w).wrapping_sub(1),
            );
            out.push(up && left && free(id - w - 1), id.wrapping_sub(w + 1));
            out.push(
                up && right && free(id - w + 1),
                id.wrapping_sub(w).wrapping_add(1),
            );
        }
        out
    }
}

fn check_size(width: u32, height: u32) -> Result<()> {
    if width == 0 || height == 0 {
        return Err(Error::Size(format!(
            "grid sides must be at least 1, got {width}×{height}"
        )));
    }
    if width > MAX_SIDE || height > MAX_SIDE {
        return Err(Error::Size(format!(
            "grid sides must be at most {MAX_SIDE}, got {width}×{height}"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bytes are the flags, 1 blocked and 0 free, after edits too.
    #[test]
    fn cell_bytes_are_the_flags() {
        let mut g = Grid::random(37, 23, 0.3, 5, &[]).unwrap();
        g.set_blocked(Point::new(3, 4), true).unwrap();
        g.set_blocked(Point::new(36, 22), false).unwrap();
        let flags: Vec<u8> = g.cells().iter().map(|&b| u8::from(b)).collect();
        assert_eq!(g.cell_bytes(), &flags[..]);
        assert!(g.cell_bytes().contains(&1) && g.cell_bytes().contains(&0));
    }

    #[test]
    fn rejects_bad_sizes() {
        assert!(matches!(Grid::new(0, 5), Err(Error::Size(_))));
        assert!(matches!(Grid::new(5, MAX_SIDE + 1), Err(Error::Size(_))));
        assert!(Grid::new(MAX_SIDE, 1).is_ok());
    }

    #[test]
    fn random_keeps_endpoints_free_and_counts_exactly() {
        let keep = [Point::new(0, 0), Point::new(4, 4)];
        for seed in 0..50 {
            let g = Grid::random(5, 5, 0.9, seed, &keep).unwrap();
            assert_eq!(g.blocked_count(), 23); // round(0.9 * 25) = 23 = all but the two kept
            assert!(!g.is_blocked(0) && !g.is_blocked(24));
        }
        assert!(Grid::random(5, 5, 0.99, 1, &keep).is_err());
        assert!(Grid::random(5, 5, 1.0, 1, &[]).is_err());
        assert!(Grid::random(5, 5, -0.1, 1, &[]).is_err());
        assert!(Grid::random(5, 5, 0.2, 1, &[Point::new(5, 0)]).is_err());
    }

    #[test]
    fn random_is_uniform_enough() {
        // Each of the 23 non-kept cells of a 5×5 grid should be blocked ~half the time.
        let keep = [Point::new(0, 0), Point::new(4, 4)];
        let mut hits = [0u32; 25];
        for seed in 0..2000 {
            let g = Grid::random(5, 5, 0.46, seed, &keep).unwrap();
            for (i, &b) in g.cells().iter().enumerate() {
                hits[i] += b as u32;
            }
        }
        assert_eq!(hits[0] + hits[24], 0);
        for &h in &hits[1..24] {
            assert!((800..1200).contains(&h), "cell blocked {h} times of 2000");
        }
    }

    #[test]
    fn diagonals_do_not_cut_corners() {
        let mut g = Grid::new(3, 3).unwrap();
        let centre = g.id(Point::new(1, 1));
        assert_eq!(g.neighbors(centre, Neighborhood::Eight).count(), 8);
        g.set_blocked(Point::new(2, 1), true).unwrap();
        let around: Vec<u32> = g
            .neighbors(centre, Neighborhood::Eight)
            .map(|(c, _)| c)
            .collect();
        // Losing the right cell also loses both right-hand diagonals.
        assert_eq!(around.len(), 5);
        assert!(!around.contains(&g.id(Point::new(2, 0))));
        assert!(!around.contains(&g.id(Point::new(2, 2))));
        assert_eq!(g.neighbors(0, Neighborhood::Four).count(), 2);
    }
}
