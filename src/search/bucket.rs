//! A bucket queue for OPEN when every F is a small non-negative integer.
//!
//! On a 4-connected grid with unit steps and the Manhattan or zero heuristic (no
//! cross-product or cosine term), F = G + H is an integer, and so is H. Cells are then
//! filed in a bucket per F and, inside it, a sub-bucket per integer tie key; each
//! sub-bucket keeps its cells in insertion order. Pushing and popping cost O(1)
//! (amortised) instead of the binary heap's O(log n) with 24-byte entries, and the pop
//! order is exactly the heap's order on (F, tie key, insertion number).

use std::collections::BinaryHeap;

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
        let cell = loop {
            let s = &mut b.subs[b.min_sub];
            if self.lifo {
                if let Some(c) = s.cells.pop() {
                    break c;
                }
            } else if s.head < s.cells.len() {
                let c = s.cells[s.head];
                s.head += 1;
                if s.head == s.cells.len() {
                    s.cells.clear();
                    s.head = 0;
                }
                break c;
            }
            b.min_sub += 1;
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
            let mut x: u64 = 12345;
            let mut rnd = |m: u64| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                x % m
            };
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
            let mut x: u64 = 777;
            let mut rnd = |m: u64| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                x % m
            };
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
        let mut x: u64 = 99;
        let mut rnd = |m: u64| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % m
        };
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

/// The number of floors of a [`GroupQueue`] at most: F from 2²⁰ on share the last one
/// (order is kept, as the floor stays monotone in F).
pub const GROUP_FLOORS: u32 = 1 << 22;

/// The floor of a [`GroupQueue`] entry of priority `f`: ⌊4·F⌋, so that a floor (a
/// quarter of a unit of F) holds few distinct F, with negative values in floor 0 and
/// values past the last floor (and NaN) in the last one; monotone in `f`.
#[inline]
pub fn group_floor(f: f64) -> u32 {
    if f >= 0.0 {
        // `as` saturates, and the `min` caps it.
        ((f * 4.0) as u32).min(GROUP_FLOORS - 1)
    } else if f < 0.0 {
        0
    } else {
        GROUP_FLOORS - 1
    }
}

/// A queue for F that repeats exactly (8-connected grids with the octile, Manhattan or
/// zero heuristic: F is a sum of unit and √2 steps, so many cells share one F): the
/// entries of one F form a *group*, the groups of one ⌊F⌋ lie in a short array sorted
/// by F, and those arrays lie in an array by ⌊F⌋, as in [`FloorQueue`]. A push finds
/// its group by a short scan of its floor, a pop takes the next entry of the smallest
/// group. Inside a group, without a tie key (fifo, lifo) the cells keep their insertion
/// order (first in first out, or last in first out): a push is an append and a pop a
/// read; with a tie key (high-g, low-g) a group is a small binary heap on (tie key,
/// insertion number).
///
/// Keys are order-preserving integer images (`f`, `tie`), so the pops come in exactly
/// the order of one binary heap on `(f, tie, insertion number)` (fifo, keyed) or
/// `(f, −insertion number)` (lifo).
///
/// ```
/// use cosine_astar::search::bucket::GroupQueue;
/// let mut q = GroupQueue::new(false, true);
/// q.push(1, 17, 0, 1, 10);
/// q.push(1, 12, 5, 2, 11);
/// q.push(1, 12, 0, 3, 12);
/// q.push(1, 12, 0, 4, 13);
/// let order: Vec<u32> = std::iter::from_fn(|| q.pop()).map(|(_, _, c)| c).collect();
/// assert_eq!(order, [12, 13, 11, 10]);
/// ```
#[derive(Debug, Clone, Default)]
pub struct GroupQueue {
    lifo: bool,
    keyed: bool,
    /// Per ⌊F⌋ bucket: its groups, sorted by F from the largest to the smallest (the
    /// next to pop is the last).
    floors: Vec<Vec<Group>>,
    /// No non-empty floor lies below this index.
    cursor: usize,
    /// No non-empty floor lies above this index.
    top: usize,
    len: usize,
    /// Arrays of drained groups, kept for reuse.
    pool: Vec<Vec<u32>>,
    heap_pool: Vec<BinaryHeap<Keyed>>,
}

/// An entry of a keyed group: (tie key, insertion number, cell), the smallest first.
type Keyed = std::cmp::Reverse<(u64, u32, u32)>;

#[derive(Debug, Clone, Default)]
struct Group {
    f: u64,
    /// Next cell to pop (first in first out); unused when last in first out.
    head: usize,
    /// The cells, without tie key.
    cells: Vec<u32>,
    /// The entries, with a tie key.
    heap: BinaryHeap<Keyed>,
}

impl Group {
    #[inline(always)]
    fn add(&mut self, keyed: bool, tie: u64, seq: u32, cell: u32) {
        if keyed {
            self.heap.push(std::cmp::Reverse((tie, seq, cell)));
        } else {
            self.cells.push(cell);
        }
    }
}

impl GroupQueue {
    /// An empty queue; `lifo` makes equal F pop newest first (without tie key), `keyed`
    /// orders equal F by the tie key, then the insertion number.
    pub fn new(lifo: bool, keyed: bool) -> Self {
        GroupQueue {
            lifo: lifo && !keyed,
            keyed,
            ..GroupQueue::default()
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

    /// Empties the queue, keeping its memory; costs the range of floors used.
    pub fn clear(&mut self) {
        if self.len > 0 {
            for groups in &mut self.floors[self.cursor..=self.top] {
                for g in groups.drain(..) {
                    Self::recycle(g, &mut self.pool, &mut self.heap_pool);
                }
            }
        }
        self.cursor = 0;
        self.top = 0;
        self.len = 0;
    }

    fn recycle(mut g: Group, pool: &mut Vec<Vec<u32>>, heap_pool: &mut Vec<BinaryHeap<Keyed>>) {
        if g.cells.capacity() > 0 {
            g.cells.clear();
            pool.push(g.cells);
        }
        if g.heap.capacity() > 0 {
            g.heap.clear();
            heap_pool.push(g.heap);
        }
    }

    /// Queues `cell` with key `(f, tie)` and insertion number `seq` in floor `floor`
    /// (from [`floor_bucket`] of the F whose order bits are `f`); `tie` and `seq` are
    /// used only by a keyed queue, where `seq` must grow from push to push.
    #[inline(always)]
    pub fn push(&mut self, floor: u32, f: u64, tie: u64, seq: u32, cell: u32) {
        let fl = floor as usize;
        if fl >= self.floors.len() {
            self.floors.resize_with(fl + 1, Vec::new);
        }
        let groups = &mut self.floors[fl];
        // The common case first: the group that pops next.
        match groups.last_mut() {
            Some(g) if g.f == f => g.add(self.keyed, tie, seq, cell),
            _ => self.push_search(fl, f, tie, seq, cell),
        }
        if self.len == 0 {
            self.cursor = fl;
            self.top = fl;
        } else if fl < self.cursor {
            self.cursor = fl;
        } else if fl > self.top {
            self.top = fl;
        }
        self.len += 1;
    }

    /// A push whose F is not the floor's smallest: a scan from the smallest F up (F
    /// descends along the array; a floor holds few distinct F).
    #[inline(always)]
    fn push_search(&mut self, fl: usize, f: u64, tie: u64, seq: u32, cell: u32) {
        let groups = &mut self.floors[fl];
        let mut i = groups.len();
        while i > 0 {
            let g = &mut groups[i - 1];
            if g.f == f {
                g.add(self.keyed, tie, seq, cell);
                return;
            }
            if g.f > f {
                break;
            }
            i -= 1;
        }
        self.insert_group(fl, i, f, tie, seq, cell);
    }

    /// A new group at `i` of floor `fl`, its array from the pool.
    #[inline(never)]
    fn insert_group(&mut self, fl: usize, i: usize, f: u64, tie: u64, seq: u32, cell: u32) {
        let mut g = Group {
            f,
            head: 0,
            cells: Vec::new(),
            heap: BinaryHeap::new(),
        };
        if self.keyed {
            g.heap = self.heap_pool.pop().unwrap_or_default();
        } else {
            g.cells = self.pool.pop().unwrap_or_default();
        }
        g.add(self.keyed, tie, seq, cell);
        self.floors[fl].insert(i, g);
    }

    /// Removes the entry that comes next; returns its F, tie key and cell.
    #[inline(always)]
    pub fn pop(&mut self) -> Option<(u64, u64, u32)> {
        if self.len == 0 {
            return None;
        }
        loop {
            let groups = &mut self.floors[self.cursor];
            if let Some(g) = groups.last_mut() {
                let (tie, cell, drained) = if self.keyed {
                    let std::cmp::Reverse((tie, _, cell)) = g.heap.pop().unwrap_or_default();
                    (tie, cell, g.heap.is_empty())
                } else if self.lifo {
                    let cell = g.cells.pop().unwrap_or_default();
                    (0, cell, g.cells.is_empty())
                } else {
                    let c = g.cells[g.head];
                    g.head += 1;
                    (0, c, g.head == g.cells.len())
                };
                let f = g.f;
                if drained {
                    self.drop_group();
                }
                self.len -= 1;
                return Some((f, tie, cell));
            }
            self.cursor += 1;
        }
    }

    /// The smallest group of the cursor's floor is drained: its array goes back to the
    /// pool.
    #[inline(never)]
    fn drop_group(&mut self) {
        if let Some(g) = self.floors[self.cursor].pop() {
            Self::recycle(g, &mut self.pool, &mut self.heap_pool);
        }
    }
}

#[cfg(test)]
mod group_tests {
    use super::*;
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;

    /// Pops match one binary heap on (f, tie, ±insertion number) for random pushes and
    /// pops with many equal keys, fifo, lifo and keyed, across clears.
    #[test]
    fn pops_in_heap_order() {
        for (lifo, keyed) in [(false, false), (true, false), (false, true)] {
            let mut q = GroupQueue::new(lifo, keyed);
            let mut heap = BinaryHeap::new();
            let mut x: u64 = 4242;
            let mut rnd = |m: u64| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                x % m
            };
            let mut seq = 0u32;
            for round in 0..3u32 {
                for i in 0..4000u32 {
                    if rnd(3) == 0 {
                        let a = q.pop();
                        let b = heap.pop().map(|Reverse((f, t, _, c))| (f, t, c));
                        assert_eq!(a, b, "lifo {lifo} keyed {keyed}, round {round} step {i}");
                    } else {
                        // F in [-2, 40) on a grid of 1/8 (many equal), a few huge, NaN
                        // or negative ones.
                        let fv = match rnd(60) {
                            0 => 1e12,
                            1 => -3.5,
                            2 => 3e6,
                            _ => (rnd(336) as f64) * 0.125 - 2.0,
                        };
                        let f = crate::search::best_first::order_bits(fv);
                        let tie = if keyed { rnd(3) } else { 0 };
                        seq += 1;
                        let order = if lifo { u32::MAX - seq } else { seq };
                        q.push(group_floor(fv), f, tie, seq, seq);
                        heap.push(Reverse((f, tie, order, seq)));
                    }
                    assert_eq!(q.len(), heap.len());
                }
                if round == 1 {
                    q.clear();
                    heap.clear();
                    assert!(q.is_empty() && q.pop().is_none());
                }
            }
            while let Some(Reverse((f, t, _, c))) = heap.pop() {
                assert_eq!(q.pop(), Some((f, t, c)));
            }
            assert_eq!(q.pop(), None);
        }
    }
}
