//! A bucket queue for OPEN when every F is a small non-negative integer.
//!
//! On a 4-connected grid with unit steps and the Manhattan or zero heuristic (no
//! cross-product or cosine term), F = G + H is an integer, and so is H. Cells are then
//! filed in a bucket per F and, inside it, a sub-bucket per integer tie key; each
//! sub-bucket keeps its cells in insertion order. Pushing and popping cost O(1)
//! (amortised) instead of the binary heap's O(log n) with 24-byte entries, and the pop
//! order is exactly the heap's order on (F, tie key, insertion number).

pub use super::group_queue::{group_floor, group_floor_bits, GroupQueue, GROUP_FLOORS};

/// A monotone-friendly bucket queue of cell ids keyed by `(f, sub)`, ties in insertion
/// order (first in first out, or last in first out).
///
/// ```
/// use cosine_astar::search::bucket::BucketQueue;
/// let mut q = BucketQueue::new(false);
/// q.push(3, 0, 10);
/// q.push(2, 1, 11);
/// q.push(2, 0, 12);
/// q.push(2, 0, 13);
/// assert_eq!(q.pop(), Some((2, 12)));
/// assert_eq!(q.pop(), Some((2, 13)));
/// assert_eq!(q.pop(), Some((2, 11)));
/// assert_eq!(q.pop(), Some((3, 10)));
/// assert_eq!(q.pop(), None);
/// ```
#[derive(Debug, Clone, Default)]
pub struct BucketQueue {
    pub(super) lifo: bool,
    pub(super) buckets: Vec<Bucket>,
    /// No non-empty bucket lies below this F.
    pub(super) cursor: usize,
    pub(super) len: usize,
    /// Sub-bucket arrays of drained buckets, kept for reuse so that memory follows the
    /// number of F values alive at once, not the number seen.
    pub(super) pool: Vec<Vec<Sub>>,
    /// An empty array the plain loop's high-g dive borrows (kept for its memory).
    pub(crate) dive: Vec<(u32, u32)>,
}

#[derive(Debug, Clone, Default)]
pub(super) struct Bucket {
    pub(super) subs: Vec<Sub>,
    /// No non-empty sub-bucket lies below this key.
    pub(super) min_sub: usize,
    pub(super) len: usize,
}

impl Bucket {
    /// Takes the first cell in of the lowest non-empty sub-bucket and returns it with that
    /// sub-bucket's key; a sub-bucket read to its end is emptied at once. The bucket must
    /// hold a cell.
    #[inline(always)]
    pub(super) fn pop_first(&mut self) -> (u32, u32) {
        loop {
            let s = &mut self.subs[self.min_sub];
            if s.head < s.cells.len() {
                let c = s.cells[s.head];
                s.head += 1;
                if s.head == s.cells.len() {
                    s.cells.clear();
                    s.head = 0;
                }
                return (c, self.min_sub as u32);
            }
            self.min_sub += 1;
        }
    }
}

#[derive(Debug, Clone, Default)]
pub(super) struct Sub {
    pub(super) cells: Vec<u32>,
    /// Next cell to pop (first in first out); unused when last in first out.
    pub(super) head: usize,
}

impl BucketQueue {
    /// An empty queue; `lifo` makes equal keys pop newest first.
    pub fn new(lifo: bool) -> Self {
        BucketQueue {
            lifo,
            ..BucketQueue::default()
        }
    }

    /// Number of cells queued.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Empties the queue, keeping its memory.
    pub fn clear(&mut self) {
        // Up to the last cell queued, not to the end of the array (a search leaves its
        // cells in the few buckets above the cursor); in a bucket, from its smallest
        // sub-bucket (none below holds a cell: see `Bucket::min_sub`).
        let mut left = self.len;
        for b in &mut self.buckets[self.cursor..] {
            if left == 0 {
                break;
            }
            if b.len > 0 {
                left = left.saturating_sub(b.len);
                for s in b.subs.iter_mut().skip(b.min_sub) {
                    s.cells.clear();
                    s.head = 0;
                }
                b.len = 0;
                self.pool.push(std::mem::take(&mut b.subs));
            }
        }
        self.cursor = 0;
        self.len = 0;
    }

    /// Queues `cell` under key `(f, sub)`.
    #[inline(always)]
    pub fn push(&mut self, f: u32, sub: u32, cell: u32) {
        let (f, sub) = (f as usize, sub as usize);
        file_cell(&mut self.buckets, &mut self.pool, f, sub, cell);
        // An empty queue may have a stale cursor above `f`, so this also covers it.
        if f < self.cursor || self.len == 0 {
            self.cursor = f;
        }
        self.len += 1;
    }

    /// Removes the cell with the smallest `(f, sub)`, first or last in among equals;
    /// returns its `f` and the cell.
    #[inline(always)]
    pub fn pop(&mut self) -> Option<(u32, u32)> {
        if self.len == 0 {
            return None;
        }
        while self.buckets[self.cursor].len == 0 {
            self.cursor += 1;
        }
        let f = self.cursor;
        let b = &mut self.buckets[f];
        let cell = if self.lifo {
            loop {
                if let Some(c) = b.subs[b.min_sub].cells.pop() {
                    break c;
                }
                b.min_sub += 1;
            }
        } else {
            b.pop_first().0
        };
        b.len -= 1;
        self.len -= 1;
        if b.len == 0 {
            self.pool.push(std::mem::take(&mut b.subs));
        }
        Some((f as u32, cell))
    }
}

/// Files `cell` in bucket `f`, sub-bucket `sub`, growing what must grow (a bucket that
/// opens takes its sub-bucket array from `pool`): the push of [`BucketQueue`] and of the
/// plain loop's copy of it, without the cursor and length each keeps.
#[inline(always)]
pub(super) fn file_cell(
    buckets: &mut Vec<Bucket>,
    pool: &mut Vec<Vec<Sub>>,
    f: usize,
    sub: usize,
    cell: u32,
) {
    if f >= buckets.len() {
        buckets.resize_with(f + 1, Bucket::default);
    }
    let b = &mut buckets[f];
    if b.len == 0 {
        if b.subs.is_empty() {
            b.subs = pool.pop().unwrap_or_default();
        }
        b.min_sub = sub;
    } else if sub < b.min_sub {
        b.min_sub = sub;
    }
    if sub >= b.subs.len() {
        b.subs.resize_with(sub + 1, Sub::default);
    }
    b.subs[sub].cells.push(cell);
    b.len += 1;
}

/// A bucket queue of cell ids keyed by a small non-negative integer `f` alone, ties in
/// insertion order (first in first out, or last in first out): the [`BucketQueue`] of a
/// tie-break without sub-key (fifo, lifo), one array of cells per `f` and no sub-bucket
/// to find, so a push is an append and a pop a read.
///
/// ```
/// use cosine_astar::search::bucket::LevelQueue;
/// let mut q = LevelQueue::new(false);
/// q.push(3, 10);
/// q.push(2, 11);
/// q.push(2, 12);
/// assert_eq!(q.pop(), Some((2, 11)));
/// assert_eq!(q.pop(), Some((2, 12)));
/// assert_eq!(q.pop(), Some((3, 10)));
/// assert_eq!(q.pop(), None);
/// ```
#[derive(Debug, Clone, Default)]
pub struct LevelQueue {
    pub(super) lifo: bool,
    pub(super) levels: Vec<Sub>,
    /// No non-empty level lies below this `f`.
    pub(super) cursor: usize,
    pub(super) len: usize,
    /// Arrays of drained levels, kept for reuse so that memory follows the number of
    /// `f` values alive at once, not the number seen.
    pub(super) pool: Vec<Vec<u32>>,
}

impl LevelQueue {
    /// An empty queue; `lifo` makes equal keys pop newest first.
    pub fn new(lifo: bool) -> Self {
        LevelQueue {
            lifo,
            ..LevelQueue::default()
        }
    }

    /// Number of cells queued.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Empties the queue, keeping its memory.
    pub fn clear(&mut self) {
        // Up to the last cell queued, not to the end of the array (a search leaves its
        // cells in the few levels above the cursor).
        let mut left = self.len;
        for l in &mut self.levels[self.cursor..] {
            if left == 0 {
                break;
            }
            if l.cells.capacity() > 0 {
                left = left.saturating_sub(l.cells.len().saturating_sub(l.head));
                l.cells.clear();
                l.head = 0;
                self.pool.push(std::mem::take(&mut l.cells));
            }
        }
        self.cursor = 0;
        self.len = 0;
    }

    /// Queues `cell` under key `f`.
    #[inline(always)]
    pub fn push(&mut self, f: u32, cell: u32) {
        let f = f as usize;
        if f >= self.levels.len() {
            self.levels.resize_with(f + 1, Sub::default);
        }
        let l = &mut self.levels[f];
        if l.cells.capacity() == 0 {
            l.cells = self.pool.pop().unwrap_or_default();
        }
        l.cells.push(cell);
        // An empty queue may have a stale cursor above `f`, so this also covers it.
        if f < self.cursor || self.len == 0 {
            self.cursor = f;
        }
        self.len += 1;
    }

    /// Removes the first (or last) cell in of the smallest `f`; returns `f` and the cell.
    #[inline(always)]
    pub fn pop(&mut self) -> Option<(u32, u32)> {
        if self.len == 0 {
            return None;
        }
        loop {
            let l = &mut self.levels[self.cursor];
            let cell = if self.lifo {
                l.cells.pop()
            } else if l.head < l.cells.len() {
                let c = l.cells[l.head];
                l.head += 1;
                Some(c)
            } else {
                None
            };
            match cell {
                Some(c) => {
                    self.len -= 1;
                    if l.head == l.cells.len() {
                        // Drained: the array goes back to the pool (rare: once per level).
                        l.cells.clear();
                        l.head = 0;
                        self.pool.push(std::mem::take(&mut l.cells));
                    }
                    return Some((self.cursor as u32, c));
                }
                None => self.cursor += 1,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BinaryHeap;

    /// Pops match a binary heap on (f, sub, insertion number) for random operations.
    #[test]
    fn pops_in_heap_order() {
        for lifo in [false, true] {
            let mut q = BucketQueue::new(lifo);
            let mut heap = BinaryHeap::new();
            let mut rnd = crate::search::xorshift(12345);
            for round in 0..3 {
                for i in 0..2000u32 {
                    let seq = round * 2000 + i;
                    if rnd(3) == 0 {
                        let a = q.pop();
                        let b = heap.pop().map(|std::cmp::Reverse((f, s, _, c))| {
                            let _: u32 = s;
                            (f, c)
                        });
                        assert_eq!(a, b, "round {round} seq {seq}");
                    } else {
                        let (f, s) = (rnd(20) as u32 + 5, rnd(6) as u32);
                        let order = if lifo { u32::MAX - seq } else { seq };
                        q.push(f, s, seq);
                        heap.push(std::cmp::Reverse((f, s, order, seq)));
                    }
                    assert_eq!(q.len(), heap.len());
                }
                if round == 1 {
                    q.clear();
                    heap.clear();
                    assert!(q.is_empty());
                }
            }
            while let Some(std::cmp::Reverse((f, _, _, c))) = heap.pop() {
                assert_eq!(q.pop(), Some((f, c)));
            }
            assert_eq!(q.pop(), None);
        }
    }

    /// The level queue pops like a binary heap on (f, insertion number), either way.
    #[test]
    fn level_queue_pops_in_heap_order() {
        for lifo in [false, true] {
            let mut q = LevelQueue::new(lifo);
            let mut heap = BinaryHeap::new();
            let mut rnd = crate::search::xorshift(777);
            for round in 0..3 {
                for i in 0..3000u32 {
                    let seq = round * 3000 + i;
                    if rnd(3) == 0 {
                        let a = q.pop();
                        let b = heap.pop().map(|std::cmp::Reverse((f, _, c))| (f, c));
                        assert_eq!(a, b, "round {round} seq {seq}");
                    } else {
                        let f = rnd(25) as u32 + 3 * round;
                        let order = if lifo { u32::MAX - seq } else { seq };
                        q.push(f, seq);
                        heap.push(std::cmp::Reverse((f, order, seq)));
                    }
                    assert_eq!(q.len(), heap.len());
                }
                if round == 1 {
                    q.clear();
                    heap.clear();
                    assert!(q.is_empty() && q.pop().is_none());
                }
            }
            while let Some(std::cmp::Reverse((f, _, c))) = heap.pop() {
                assert_eq!(q.pop(), Some((f, c)));
            }
            assert_eq!(q.pop(), None);
        }
    }
}

/// A queue for any F (8-connected grids, H₁, the cross-product term): a small binary
/// heap per ⌊F⌋, the heaps in an array by ⌊F⌋. Every entry of a lower bucket has a
/// smaller F than every entry of a higher one, and inside a bucket the heap orders
/// entries on their full key, so pops come in exactly the order of one binary heap over
/// all entries — each heap only holds the entries of one unit of F, so it stays small.
///
/// `T` is the entry, whose [`Ord`] is the heap's (the greatest pops first); the caller
/// gives each push its bucket, which must not decrease as the entry's priority falls.
///
/// ```
/// use std::cmp::Reverse;
/// use cosine_astar::search::bucket::{floor_bucket, FloorQueue};
/// let mut q = FloorQueue::default();
/// for f in [2.5f64, 1.75, 2.25, 0.5] {
///     q.push(floor_bucket(f), Reverse((f.to_bits(), 0u32)));
/// }
/// let order: Vec<f64> = std::iter::from_fn(|| q.pop()).map(|Reverse((b, _))| f64::from_bits(b)).collect();
/// assert_eq!(order, [0.5, 1.75, 2.25, 2.5]);
/// ```
#[derive(Debug, Clone)]
pub struct FloorQueue<T> {
    buckets: Vec<std::collections::BinaryHeap<T>>,
    /// No non-empty bucket lies below this index.
    cursor: usize,
    /// No non-empty bucket lies above this index.
    top: usize,
    len: usize,
}

impl<T> Default for FloorQueue<T> {
    fn default() -> Self {
        FloorQueue {
            buckets: Vec::new(),
            cursor: 0,
            top: 0,
            len: 0,
        }
    }
}

/// The number of buckets of a [`FloorQueue`] at most: larger F share the last one
/// (order is kept, as the bucket index stays monotone in F).
pub const FLOOR_BUCKETS: u32 = 1 << 16;

/// The [`FloorQueue`] bucket of priority `f`: ⌊f⌋, with negative values in bucket 0 and
/// values past [`FLOOR_BUCKETS`] (and NaN) in the last one; monotone in `f`.
#[inline]
pub fn floor_bucket(f: f64) -> u32 {
    if f >= 0.0 {
        // `as` saturates, and the `min` caps it.
        (f as u32).min(FLOOR_BUCKETS - 1)
    } else if f < 0.0 {
        0
    } else {
        FLOOR_BUCKETS - 1
    }
}

impl<T: Ord> FloorQueue<T> {
    /// Number of entries queued.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Empties the queue, keeping its memory; costs the range of buckets used.
    pub fn clear(&mut self) {
        if self.len > 0 {
            for b in &mut self.buckets[self.cursor..=self.top] {
                b.clear();
            }
        }
        self.cursor = 0;
        self.top = 0;
        self.len = 0;
    }

    /// Queues `entry` in bucket `floor` (from [`floor_bucket`]).
    #[inline]
    pub fn push(&mut self, floor: u32, entry: T) {
        let f = floor as usize;
        if f >= self.buckets.len() {
            self.buckets
                .resize_with(f + 1, std::collections::BinaryHeap::new);
        }
        self.buckets[f].push(entry);
        if self.len == 0 {
            self.cursor = f;
            self.top = f;
        } else if f < self.cursor {
            self.cursor = f;
        } else if f > self.top {
            self.top = f;
        }
        self.len += 1;
    }

    /// Removes the greatest entry of the lowest non-empty bucket: the greatest entry of
    /// all, when buckets follow the order.
    #[inline]
    pub fn pop(&mut self) -> Option<T> {
        if self.len == 0 {
            return None;
        }
        loop {
            if let Some(e) = self.buckets[self.cursor].pop() {
                self.len -= 1;
                return Some(e);
            }
            self.cursor += 1;
        }
    }
}

#[cfg(test)]
mod floor_tests {
    use super::*;
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;

    /// Pops match one binary heap for random pushes and pops of fractional priorities.
    #[test]
    fn pops_in_heap_order() {
        let mut q = FloorQueue::default();
        let mut heap = BinaryHeap::new();
        let mut rnd = crate::search::xorshift(99);
        for round in 0..3u32 {
            for i in 0..3000u32 {
                if rnd(3) == 0 {
                    assert_eq!(q.pop(), heap.pop(), "round {round} step {i}");
                } else {
                    // Priorities in [-2, 40) with many ties, and a few huge or NaN-free extremes.
                    let f = match rnd(50) {
                        0 => 1e12,
                        1 => -7.5,
                        _ => (rnd(168) as f64) * 0.25 - 2.0,
                    };
                    let key = Reverse((crate::search::best_first::order_bits(f), rnd(4), i));
                    q.push(floor_bucket(f), key);
                    heap.push(key);
                }
                assert_eq!(q.len(), heap.len());
            }
            if round == 1 {
                q.clear();
                heap.clear();
                assert!(q.is_empty() && q.pop().is_none());
            }
        }
        while let Some(e) = heap.pop() {
            assert_eq!(q.pop(), Some(e));
        }
        assert_eq!(q.pop(), None);
    }
}
