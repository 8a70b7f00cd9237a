//! OPEN as a list: the cells waiting in OPEN, in exactly the order the planner will take
//! them out if nothing else enters first.
//!
//! A teacher's view of Algorithm 1, line 4 ("take the node with the lowest F out of
//! OPEN"): the list is what the planner's own queue pops, read off a copy of that queue
//! (stale entries skipped exactly as the planner skips them), so its order cannot drift
//! from the search. [`StepSearch::open_list`](super::StepSearch::open_list) gives it for
//! the planners that have an OPEN (best-first searches and BFS); its first entry is the
//! cell the next `expand` event takes, whenever the next event is an expansion.

use serde::Serialize;

use super::TieBreak;
use crate::grid::Point;

/// What orders an [`OpenList`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum OpenOrder {
    /// Lowest F first; among equal F the tie-break decides (Dijkstra, A\*, CP-A\*,
    /// improved A\*).
    F,
    /// First in, first out, whatever G is (BFS).
    Arrival,
}

/// One cell of OPEN (or of the deferred queue), as the planner will take it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[cfg_attr(feature = "wasm", tsify(missing_as_null))]
#[serde(rename_all = "camelCase")]
pub struct OpenEntry {
    /// The cell id (`y * width + x`).
    pub cell: u32,
    /// Its column.
    pub x: u32,
    /// Its row.
    pub y: u32,
    /// G: the cost from the start along the best path found so far.
    pub g: f64,
    /// H: the base estimate of the cost to the goal (with CP-A\*'s cross-product term),
    /// without the cosine term.
    pub h: f64,
    /// cos θ of the paper's Eq. (6) at the cell.
    pub cos: f64,
    /// H₁ = H − ω·cos θ, the estimate the planner adds to G (equal to `h` when ω = 0 or
    /// for planners without the cosine term; 0 for BFS).
    pub h1: f64,
    /// F = G + H₁, the planner's priority (G for BFS).
    pub f: f64,
    /// The tie-break's second key among equal F: G for `high-g` (larger first) and
    /// `low-g` (smaller first); `None` for `fifo`, `lifo` and BFS, where the order of
    /// arrival decides.
    pub tie_key: Option<f64>,
    /// The position of this cell among the cells that share its F and tie key (0: taken
    /// first of them). Those are ordered by when they entered OPEN or last got a lower G:
    /// earliest first with `fifo`, `high-g`, `low-g` and BFS, latest first with `lifo`.
    pub tie_rank: u32,
    /// How many cells of OPEN share its F and tie key (1: the values alone decide; always
    /// 1 for BFS, where only the arrival counts).
    pub tied: u32,
}

/// The cells of OPEN in the order the planner will take them, and the deferred queue:
/// `entries[0]` is the next cell expanded (when the next event is an expansion).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[cfg_attr(feature = "wasm", tsify(missing_as_null))]
#[serde(rename_all = "camelCase")]
pub struct OpenList {
    /// What orders the list.
    pub order: OpenOrder,
    /// The tie-break among equal F (BFS: `fifo`).
    pub tie: TieBreak,
    /// Cells in OPEN now (`entries` holds the first `limit` of them).
    pub open: u64,
    /// The first cells of OPEN, next to be taken first.
    pub entries: Vec<OpenEntry>,
    /// Cells waiting in the deferred queue now (deferred filter; 0 otherwise).
    pub waiting: u64,
    /// The first cells of the deferred queue, in the order they would be handed back to
    /// OPEN when it runs empty (lowest F first, same tie-break).
    pub deferred: Vec<OpenEntry>,
}

/// A cell as the queues report it, before the tie groups are known.
pub(crate) struct Popped {
    pub cell: u32,
    pub point: Point,
    pub g: f64,
    pub h: f64,
    pub cos: f64,
    pub h1: f64,
    pub f: f64,
    pub tie_key: Option<f64>,
}

/// Builds the entries from cells in pop order (`next` yields them): past the first
/// `limit`, cells are read only while they tie with the last entry kept, so that its
/// group is counted in full. Without `grouped` (an arrival order), no two cells tie.
pub(crate) fn entries(
    limit: usize,
    grouped: bool,
    mut next: impl FnMut() -> Option<Popped>,
) -> Vec<OpenEntry> {
    let mut out: Vec<OpenEntry> = Vec::new();
    let same = |a: &OpenEntry, b: &Popped| grouped && a.f == b.f && a.tie_key == b.tie_key;
    let mut extra = 0u32;
    while let Some(p) = next() {
        if out.len() >= limit {
            match out.last() {
                Some(last) if same(last, &p) => {
                    extra += 1;
                    continue;
                }
                _ => break,
            }
        }
        let rank = match out.last() {
            Some(last) if same(last, &p) => last.tie_rank + 1,
            _ => 0,
        };
        out.push(OpenEntry {
            cell: p.cell,
            x: p.point.x,
            y: p.point.y,
            g: p.g,
            h: p.h,
            cos: p.cos,
            h1: p.h1,
            f: p.f,
            tie_key: p.tie_key,
            tie_rank: rank,
            tied: 1,
        });
    }
    // Each run of equal (F, tie key) is one tie group; the last one may go on past the
    // limit by `extra` cells.
    let mut i = out.len();
    while i > 0 {
        let last = i - 1;
        let first = last - out[last].tie_rank as usize;
        let size = out[last].tie_rank + 1 + if i == out.len() { extra } else { 0 };
        for e in &mut out[first..=last] {
            e.tied = size;
        }
        i = first;
    }
    out
}

/// The list of a first-in-first-out OPEN (BFS): `queue` holds the cells still waiting,
/// oldest first; G is the cost so far, H and H₁ are 0 and F is G.
pub(crate) fn arrival_list(
    frame: &super::Frame,
    g: &[f64],
    queue: &[u32],
    limit: usize,
) -> OpenList {
    let cosine = crate::heuristic::Cosine::new(frame.start, frame.goal);
    let mut cells = queue.iter();
    let entries = entries(limit, false, || {
        let &cell = cells.next()?;
        let point = frame.grid.point(cell);
        let g = g[cell as usize];
        Some(Popped {
            cell,
            point,
            g,
            h: 0.0,
            cos: cosine.at(point),
            h1: 0.0,
            f: g,
            tie_key: None,
        })
    });
    OpenList {
        order: OpenOrder::Arrival,
        tie: TieBreak::Fifo,
        open: frame.counters.open_size,
        entries,
        waiting: 0,
        deferred: Vec::new(),
    }
}
