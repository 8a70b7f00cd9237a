//! The plain loop of a 4-connected grid with integer F (unit steps, the Manhattan or zero
//! heuristic, no cross term): [`plain_loop4`] on the level queue (fifo, lifo) and the
//! bucket queue (high-g, low-g), ending in exactly the state stepping ends in.

use super::plain::{add_run, OPEN};
use super::*;
use crate::search::bucket::{file_cell, Bucket, Sub};

/// OPEN of the 4-connected integer loop ([`plain_loop4`]): F and H are whole numbers.
pub(super) trait IntQueue {
    /// Whether [`pop_live`](Self::pop_live) gives the cell's H.
    const KNOWS_H: bool;
    /// Queues `cell`, whose F is `f` and H is `h`; `f` is at least the F of the last
    /// cell popped (the loop pushes only the neighbours of the cell it expands).
    fn push(&mut self, f: u32, h: u32, cell: u32);
    /// The best live cell of OPEN, its F and its H: the first entry out whose cell is
    /// still open (see [`PlainQueue`](super::plain::PlainQueue) for why the state alone decides). A queue without
    /// sub-key does not know H and gives 0 (its `push` ignores H).
    fn pop_live(&mut self, state: &[u8]) -> Option<(u32, u32, u32)>;
}

/// The [`LevelQueue`]'s parts, moved out for the loop so that they stay in registers
/// (the compiler cannot tell the cell arrays' stores from the queue's fields); `LIFO`
/// is the queue's direction. It pops exactly as [`LevelQueue::pop`]; a drained level
/// gives its array back when the cursor passes it rather than at once.
pub(super) struct PlainLevels<const LIFO: bool> {
    levels: Vec<Sub>,
    cursor: usize,
    len: usize,
    pool: Vec<Vec<u32>>,
}

impl<const LIFO: bool> PlainLevels<LIFO> {
    pub(super) fn take(queue: &mut LevelQueue) -> Self {
        debug_assert_eq!(queue.lifo, LIFO);
        PlainLevels {
            levels: std::mem::take(&mut queue.levels),
            cursor: queue.cursor,
            len: queue.len,
            pool: std::mem::take(&mut queue.pool),
        }
    }

    /// A push that needs memory: a new level, an array from the pool, or a larger one.
    /// Out of line, and the vectors go by value, so that no field of the queue has its
    /// address taken and all stay in registers in the loop.
    #[cold]
    #[inline(never)]
    fn push_cold(
        mut levels: Vec<Sub>,
        mut pool: Vec<Vec<u32>>,
        f: usize,
        cell: u32,
    ) -> (Vec<Sub>, Vec<Vec<u32>>) {
        if f >= levels.len() {
            levels.resize_with(f + 1, Sub::default);
        }
        let l = &mut levels[f];
        if l.cells.capacity() == 0 {
            l.cells = pool.pop().unwrap_or_default();
        }
        l.cells.push(cell);
        (levels, pool)
    }

    /// The level at `cursor` is drained: its array goes back to the pool (out of line,
    /// by value, as [`push_cold`](Self::push_cold)).
    #[cold]
    #[inline(never)]
    fn drained(
        mut levels: Vec<Sub>,
        mut pool: Vec<Vec<u32>>,
        cursor: usize,
    ) -> (Vec<Sub>, Vec<Vec<u32>>) {
        let l = &mut levels[cursor];
        l.cells.clear();
        l.head = 0;
        if l.cells.capacity() > 0 {
            pool.push(std::mem::take(&mut l.cells));
        }
        (levels, pool)
    }

    pub(super) fn put_back(self, queue: &mut LevelQueue) {
        queue.levels = self.levels;
        queue.cursor = self.cursor;
        queue.len = self.len;
        queue.pool = self.pool;
    }
}

impl<const LIFO: bool> IntQueue for PlainLevels<LIFO> {
    const KNOWS_H: bool = false;
    #[inline(always)]
    fn push(&mut self, f: u32, _h: u32, cell: u32) {
        let f = f as usize;
        match self.levels.get_mut(f) {
            Some(l) if l.cells.len() < l.cells.capacity() => l.cells.push(cell),
            _ => {
                let (levels, pool) = (
                    std::mem::take(&mut self.levels),
                    std::mem::take(&mut self.pool),
                );
                (self.levels, self.pool) = Self::push_cold(levels, pool, f, cell);
            }
        }
        // No non-empty level lies below the cursor without a test: the loop pushes only
        // after a pop, which left the cursor at the F of the cell expanded, and a
        // neighbour's F is no smaller (the heuristic is consistent).
        debug_assert!(f >= self.cursor);
        self.len += 1;
    }
    #[inline(always)]
    fn pop_live(&mut self, state: &[u8]) -> Option<(u32, u32, u32)> {
        while self.len > 0 {
            let l = &mut self.levels[self.cursor];
            let cell = if LIFO {
                l.cells.pop()
            } else if l.head < l.cells.len() {
                let c = l.cells[l.head];
                l.head += 1;
                Some(c)
            } else {
                None
            };
            let Some(cell) = cell else {
                let (levels, pool) = (
                    std::mem::take(&mut self.levels),
                    std::mem::take(&mut self.pool),
                );
                (self.levels, self.pool) = Self::drained(levels, pool, self.cursor);
                self.cursor += 1;
                continue;
            };
            self.len -= 1;
            if state[cell as usize] == OPEN {
                return Some((self.cursor as u32, 0, cell));
            }
        }
        None
    }
}

/// The [`BucketQueue`]'s parts moved out for the loop, as [`PlainLevels`]; `HIGH` is
/// the tie-break (high-g: the sub-bucket is H; low-g: `top` − H). It pops exactly as
/// [`BucketQueue::pop`], and as it empties a sub-bucket read to its end at once, so that
/// a drained bucket's sub-buckets go back to the pool without a pass over them.
pub(super) struct PlainBuckets<const HIGH: bool> {
    buckets: Vec<Bucket>,
    cursor: usize,
    len: usize,
    pool: Vec<Vec<Sub>>,
    top: u32,
}

impl<const HIGH: bool> PlainBuckets<HIGH> {
    pub(super) fn take(queue: &mut BucketQueue, top: u32) -> Self {
        debug_assert!(!queue.lifo);
        PlainBuckets {
            buckets: std::mem::take(&mut queue.buckets),
            cursor: queue.cursor,
            len: queue.len,
            pool: std::mem::take(&mut queue.pool),
            top,
        }
    }

    pub(super) fn put_back(self, queue: &mut BucketQueue) {
        queue.buckets = self.buckets;
        queue.cursor = self.cursor;
        queue.len = self.len;
        queue.pool = self.pool;
    }

    /// A push that needs memory or opens a bucket (out of line, by value, as
    /// [`PlainLevels::push_cold`]); as [`BucketQueue::push`].
    #[cold]
    #[inline(never)]
    fn push_cold(
        mut buckets: Vec<Bucket>,
        mut pool: Vec<Vec<Sub>>,
        f: usize,
        sub: usize,
        cell: u32,
    ) -> (Vec<Bucket>, Vec<Vec<Sub>>) {
        file_cell(&mut buckets, &mut pool, f, sub, cell);
        (buckets, pool)
    }

    /// The bucket at `f` is drained: its (empty) sub-buckets go back to the pool (out
    /// of line, by value).
    #[cold]
    #[inline(never)]
    fn drained(
        mut buckets: Vec<Bucket>,
        mut pool: Vec<Vec<Sub>>,
        f: usize,
    ) -> (Vec<Bucket>, Vec<Vec<Sub>>) {
        // Every sub-bucket is empty and its head 0 (a sub-bucket read to its end is
        // emptied at once), as `BucketQueue::pop` leaves them.
        let b = &mut buckets[f];
        debug_assert!(b.subs.iter().all(|s| s.cells.is_empty() && s.head == 0));
        pool.push(std::mem::take(&mut b.subs));
        (buckets, pool)
    }
}

impl<const HIGH: bool> IntQueue for PlainBuckets<HIGH> {
    const KNOWS_H: bool = true;
    #[inline(always)]
    fn push(&mut self, f: u32, h: u32, cell: u32) {
        let sub = if HIGH { h } else { self.top - h } as usize;
        let f = f as usize;
        match self.buckets.get_mut(f) {
            Some(b)
                if b.len > 0 && sub < b.subs.len() && {
                    let c = &b.subs[sub].cells;
                    c.len() < c.capacity()
                } =>
            {
                b.subs[sub].cells.push(cell);
                b.min_sub = b.min_sub.min(sub);
                b.len += 1;
            }
            _ => {
                let (buckets, pool) = (
                    std::mem::take(&mut self.buckets),
                    std::mem::take(&mut self.pool),
                );
                (self.buckets, self.pool) = Self::push_cold(buckets, pool, f, sub, cell);
            }
        }
        // No non-empty bucket lies below the cursor without a test: the loop pushes only
        // after a pop, which left the cursor at the F of the cell expanded, and a
        // neighbour's F is no smaller (the heuristic is consistent).
        debug_assert!(f >= self.cursor);
        self.len += 1;
    }
    #[inline(always)]
    fn pop_live(&mut self, state: &[u8]) -> Option<(u32, u32, u32)> {
        while self.len > 0 {
            let f = self.cursor;
            let b = &mut self.buckets[f];
            if b.len == 0 {
                self.cursor += 1;
                continue;
            }
            let (cell, sub) = b.pop_first();
            b.len -= 1;
            self.len -= 1;
            if b.len == 0 {
                let (buckets, pool) = (
                    std::mem::take(&mut self.buckets),
                    std::mem::take(&mut self.pool),
                );
                (self.buckets, self.pool) = Self::drained(buckets, pool, f);
            }
            if state[cell as usize] == OPEN {
                let h = if HIGH { sub } else { self.top - sub };
                return Some((f as u32, h, cell));
            }
        }
        None
    }
}

/// [`plain_loop`] for a 4-connected grid with unit steps and the Manhattan (`MANHATTAN`)
/// or zero heuristic, without cross term: F and H are whole numbers (the level and
/// bucket queues). The same transitions as stepping, with three shortcuts that change
/// no value: a neighbour's H is its parent's plus or minus one (the Manhattan distance
/// of a unit step), so the estimate is not computed; F is formed in integers; and a
/// neighbour's state is read when it is visited, which gives the value read before the
/// visits, as a visit changes only its own cell.
#[inline(always)]
pub(super) fn plain_loop4<Q: IntQueue, const MANHATTAN: bool>(
    mut queue: Q,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    opened_cells: &mut [u32],
    seq: &mut u32,
) -> (Phase, Q) {
    const FREE: u8 = CellState::Free as u8;
    const CLOSED: u8 = CellState::Closed as u8;
    let w = frame.grid.width();
    let goal_point = frame.goal;
    let (gx, gy) = (goal_point.x, goal_point.y);
    let goal = frame.grid.id(goal_point);
    let Frame {
        state,
        touched: touched_list,
        counters,
        ..
    } = frame;
    let cells = state.len();
    let (state, g, h, parent) = (
        &mut state[..cells],
        &mut g[..cells],
        &mut h[..cells],
        &mut parent[..cells],
    );
    // The cells opened, in order, for the frame's list of touched cells (appended at
    // the end): a store and an index in the loop, no growth check.
    let mut t = 0usize;
    let mut c = *counters;
    let open_before = c.open_size;
    let (mut open, mut max_open) = (open_before, c.max_open);
    let (mut updated, mut exhausted) = (0u64, false);
    let phase = loop {
        max_open = max_open.max(open);
        let Some((fq, hq_int, q)) = queue.pop_live(state) else {
            exhausted = true;
            break Phase::Done;
        };
        let qi = q as usize;
        state[qi] = CLOSED;
        open -= 1;
        if q == goal {
            break Phase::Found;
        }
        let ng = g[qi] + 1.0;
        let hq = h[qi];
        debug_assert_eq!(fq as f64, g[qi] + hq);
        debug_assert!(!Q::KNOWS_H || hq_int as f64 == hq);
        let (x, y) = (q % w, q / w);
        // What `BestFirst::relax` does for neighbour `$n`; `$closer` says whether the
        // step moves towards the goal: its H is then one less and its F the same as
        // the cell expanded, otherwise one more and two more (F grows by one with the
        // zero heuristic).
        macro_rules! visit {
            ($n:expr, $closer:expr) => {{
                let n: u32 = $n;
                let i = n as usize;
                let st = state[i];
                if st == FREE || (st == OPEN && ng < g[i]) {
                    // H also as an integer, for the queue's sub-key (that of
                    // the cell expanded ± 1; unused by a queue without sub-key).
                    let (hn, hn_int, fnew) = if !MANHATTAN {
                        (0.0, 0, fq + 1)
                    } else if $closer {
                        (hq - 1.0, hq_int.wrapping_sub(1), fq)
                    } else {
                        (hq + 1.0, hq_int.wrapping_add(1), fq + 2)
                    };
                    g[i] = ng;
                    parent[i] = q;
                    if st == FREE {
                        debug_assert_eq!(
                            hn,
                            if MANHATTAN {
                                Heuristic::Manhattan
                            } else {
                                Heuristic::Zero
                            }
                            .estimate(Point::new(n % w, n / w), goal_point)
                        );
                        h[i] = hn;
                        state[i] = OPEN;
                        opened_cells[t] = n;
                        t += 1;
                        open += 1;
                    } else {
                        debug_assert_eq!(hn, h[i]);
                        updated += 1;
                    }
                    queue.push(fnew, hn_int, n);
                }
            }};
        }
        // Right, down, left, up: the order of `Grid::neighbors`.
        if x + 1 < w {
            visit!(q + 1, x < gx);
        }
        if qi + (w as usize) < cells {
            visit!(q + w, y < gy);
        }
        if x > 0 {
            visit!(q - 1, x > gx);
        }
        if q >= w {
            visit!(q - w, y > gy);
        }
    };
    touched_list.extend_from_slice(&opened_cells[..t]);
    let opened = t as u64;
    // Every pop that was not stale closed a cell: OPEN lost them all.
    let expanded = open_before + opened - open;
    add_run(&mut c, opened, expanded, updated, open, max_open, exhausted);
    *counters = c;
    // One insertion number per push, as stepping counts them.
    *seq += (opened + updated) as u32;
    (phase, queue)
}

/// [`plain_loop4`] on the level queue, out of line (one function per direction and
/// heuristic, whose registers serve this loop alone), with the queue's parts moved into
/// locals of this function, so that its cursor and length stay in registers.
#[inline(never)]
pub(super) fn plain_levels<const LIFO: bool, const MANHATTAN: bool>(
    queue: &mut LevelQueue,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    opened_cells: &mut [u32],
    seq: &mut u32,
) -> Phase {
    if let Some(phase) =
        pair_levels::<LIFO, MANHATTAN>(queue, frame, g, h, parent, opened_cells, seq)
    {
        return phase;
    }
    let plain = PlainLevels::<LIFO>::take(queue);
    let (phase, plain) = plain_loop4::<_, MANHATTAN>(plain, frame, g, h, parent, opened_cells, seq);
    plain.put_back(queue);
    phase
}

/// [`plain_loop4`] on the bucket queue, out of line as [`plain_levels`]; `HIGH` is the
/// tie-break (high-g, else low-g).
#[inline(never)]
#[allow(clippy::too_many_arguments)]
pub(super) fn plain_buckets<const HIGH: bool, const MANHATTAN: bool>(
    queue: &mut BucketQueue,
    top: u32,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    opened_cells: &mut [u32],
    seq: &mut u32,
) -> Phase {
    if let Some(phase) =
        pair_buckets::<HIGH, MANHATTAN>(queue, top, frame, g, h, parent, opened_cells, seq)
    {
        return phase;
    }
    let plain = PlainBuckets::<HIGH>::take(queue, top);
    let (phase, plain) = plain_loop4::<_, MANHATTAN>(plain, frame, g, h, parent, opened_cells, seq);
    plain.put_back(queue);
    phase
}

/// What one step of [`PairQueue::pop_step`] gives.
enum Pop {
    /// An open cell, and its H when the queue knows it (else 0).
    Cell(u32, u32),
    /// Nothing yet (a stale entry taken, or F drained and F + `step` next): pop again.
    Again,
    /// OPEN is empty.
    Empty,
}

/// OPEN reduced to the two values of F that can hold cells, for [`pair_loop`]: with
/// integer F on a 4-connected grid, a cell expanded at F pushes its neighbours at F (a
/// step towards the goal, Manhattan heuristic) or at F + `step` (a step away: 2 with the
/// Manhattan heuristic, whose F keeps its parity; 1 with the zero heuristic). So if
/// every queued cell is at the F of the last pop or at F + `step` before a pop, the
/// same holds after it and its pushes (the pop takes the smaller F; if that is
/// F + `step`, F is empty), and it holds at the start (one cell). The `take` of each
/// queue checks it from the counts (every cell queued is in the two levels) rather than
/// trusting it, and leaves the queue as it was when it fails.
trait PairQueue {
    /// Whether [`pop`](Self::pop) gives the cell's H (the sub-bucket queues).
    const KNOWS_H: bool;
    /// Whether the search's loop takes [`pop_step`](Self::pop_step)s (else
    /// [`pop`](Self::pop)s): see [`pair_loop`].
    const STEPS: bool = false;
    /// The first entry out whose cell is open, and its H if known (else 0).
    fn pop(&mut self, state: &[u8]) -> Option<(u32, u32)>;
    /// One step of [`pop`](Self::pop): the cell it gives, or [`Pop::Again`] when the step
    /// took a stale entry or moved to the next level (nothing queued or changed
    /// otherwise: the caller calls again), or [`Pop::Empty`]. By default the whole pop.
    #[inline(always)]
    fn pop_step(&mut self, state: &[u8]) -> Pop {
        match self.pop(state) {
            Some((q, h)) => Pop::Cell(q, h),
            None => Pop::Empty,
        }
    }
    /// The F of the cells at the front (that of the last pop).
    fn f(&self) -> usize;
    /// Queues `cell`, whose H is `h`, at F (`closer`: one step towards the goal from the
    /// cell just popped, whose H was `h` + 1) or at F + `step`.
    fn push(&mut self, closer: bool, h: u32, cell: u32);
}

/// The level queue's two levels (fifo, lifo): see [`PairQueue`].
struct PairLevels<const LIFO: bool> {
    /// The cells at F, read from `head` (fifo) or from the end (lifo).
    cur: Vec<u32>,
    head: usize,
    /// The cells at F + `step`, in insertion order.
    next: Vec<u32>,
    f: usize,
    step: usize,
}

impl<const LIFO: bool> PairLevels<LIFO> {
    /// The two levels of `queue` from its first non-empty one, if they hold every cell
    /// queued (else `None`, and the queue is untouched).
    fn take(queue: &mut LevelQueue, step: usize) -> Option<Self> {
        debug_assert_eq!(queue.lifo, LIFO);
        let live = |l: &Sub| l.cells.len().saturating_sub(l.head);
        let f = (queue.cursor..queue.levels.len()).find(|&f| live(&queue.levels[f]) > 0)?;
        let after = queue.levels.get(f + step);
        if after.is_some_and(|l| l.head != 0)
            || live(&queue.levels[f]) + after.map_or(0, live) != queue.len
        {
            return None;
        }
        let cur = std::mem::take(&mut queue.levels[f]);
        let mut next = queue
            .levels
            .get_mut(f + step)
            .map(|l| std::mem::take(&mut l.cells))
            .unwrap_or_default();
        // An empty level has no array (see `LevelQueue::pop`): one from the pool, as
        // `LevelQueue::push` takes it, so that the arrays in use stay two.
        if next.capacity() == 0 {
            next = queue.pool.pop().unwrap_or_default();
        }
        Some(PairLevels {
            cur: cur.cells,
            head: cur.head,
            next,
            f,
            step,
        })
    }

    /// Back into `queue` as [`LevelQueue::pop`] would leave it: the cells at F and
    /// F + `step`, the cursor at F, an emptied array in the pool.
    fn put_back(self, queue: &mut LevelQueue) {
        let PairLevels {
            mut cur,
            mut head,
            next,
            f,
            step,
        } = self;
        let live = cur.len() - if LIFO { 0 } else { head };
        queue.len = live + next.len();
        if live == 0 {
            cur.clear();
            head = 0;
        }
        if queue.levels.len() <= f + step {
            queue.levels.resize_with(f + step + 1, Sub::default);
        }
        for (i, cells, head) in [(f, cur, head), (f + step, next, 0)] {
            if cells.is_empty() {
                if cells.capacity() > 0 {
                    queue.pool.push(cells);
                }
                continue;
            }
            let old = std::mem::replace(&mut queue.levels[i], Sub { cells, head });
            if old.cells.capacity() > 0 {
                queue.pool.push(old.cells);
            }
        }
        queue.cursor = f;
    }
}

impl<const LIFO: bool> PairLevels<LIFO> {
    /// F is drained: F + `step` is next, and its array the new (empty) level after it.
    /// Out of line, which keeps the levels' fields in memory, read where they are used:
    /// fewer values for the loop's registers than the pop and the pushes would keep in
    /// them (callgrind: 74.3 M against 72.2 M on the 80×80 benchmark).
    #[cold]
    #[inline(never)]
    fn advance(&mut self) {
        self.cur.clear();
        self.head = 0;
        std::mem::swap(&mut self.cur, &mut self.next);
        self.f += self.step;
    }
}

impl<const LIFO: bool> PairQueue for PairLevels<LIFO> {
    const KNOWS_H: bool = false;
    // In wasm with fifo: there one loop of pop steps and expansions took 0.90–0.93x the
    // time of a loop of pops (80×80 corner to corner, Node); with lifo 1.01–1.06x, and
    // natively more instructions (callgrind, 80×80 scenario: 70.7 M against 68.7 M).
    const STEPS: bool = cfg!(target_arch = "wasm32") && !LIFO;
    #[inline(always)]
    fn pop(&mut self, state: &[u8]) -> Option<(u32, u32)> {
        loop {
            match self.pop_step(state) {
                Pop::Cell(q, h) => return Some((q, h)),
                Pop::Again => {}
                Pop::Empty => return None,
            }
        }
    }
    #[inline(always)]
    fn pop_step(&mut self, state: &[u8]) -> Pop {
        let cell = if LIFO {
            self.cur.pop()
        } else if self.head < self.cur.len() {
            self.head += 1;
            Some(self.cur[self.head - 1])
        } else {
            None
        };
        match cell {
            Some(q) if state[q as usize] == OPEN => Pop::Cell(q, 0),
            Some(_) => Pop::Again,
            None if self.next.is_empty() => Pop::Empty,
            None => {
                self.advance();
                Pop::Again
            }
        }
    }
    #[inline(always)]
    fn f(&self) -> usize {
        self.f
    }
    #[inline(always)]
    fn push(&mut self, closer: bool, _h: u32, cell: u32) {
        append(
            if closer {
                &mut self.cur
            } else {
                &mut self.next
            },
            cell,
        );
    }
}

/// `cells.push(cell)`, with the growth out of line and by value, so that no array's
/// address is taken in the loop and its pointer and length can stay in registers.
#[inline(always)]
fn append<T>(cells: &mut Vec<T>, cell: T) {
    if cells.len() < cells.capacity() {
        cells.push(cell);
    } else {
        *cells = grown(std::mem::take(cells), cell);
    }
}

#[cold]
#[inline(never)]
fn grown<T>(mut cells: Vec<T>, cell: T) -> Vec<T> {
    cells.push(cell);
    cells
}

/// The bucket queue's two buckets (high-g: the sub-bucket is H; low-g: `top` − H):
/// see [`PairQueue`]. Pops exactly as [`BucketQueue::pop`], which empties a sub-bucket
/// read to its end at once.
struct PairBuckets<const HIGH: bool> {
    cur: Bucket,
    next: Bucket,
    f: usize,
    step: usize,
    top: u32,
}

impl<const HIGH: bool> PairBuckets<HIGH> {
    /// The two buckets of `queue` from its first non-empty one, if they hold every cell
    /// queued (else `None`, and the queue is untouched).
    fn take(queue: &mut BucketQueue, step: usize, top: u32) -> Option<Self> {
        debug_assert!(!queue.lifo);
        let f = (queue.cursor..queue.buckets.len()).find(|&f| queue.buckets[f].len > 0)?;
        let after = queue.buckets.get(f + step).map_or(0, |b| b.len);
        if queue.buckets[f].len + after != queue.len {
            return None;
        }
        let cur = std::mem::take(&mut queue.buckets[f]);
        let mut next = queue
            .buckets
            .get_mut(f + step)
            .map(std::mem::take)
            .unwrap_or_default();
        // A drained bucket gave its sub-buckets to the pool (see `BucketQueue::pop`).
        if next.len == 0 && next.subs.is_empty() {
            next.subs = queue.pool.pop().unwrap_or_default();
        }
        Some(PairBuckets {
            cur,
            next,
            f,
            step,
            top,
        })
    }

    /// Back into `queue` as [`BucketQueue::pop`] would leave it.
    fn put_back(self, queue: &mut BucketQueue) {
        let PairBuckets {
            cur, next, f, step, ..
        } = self;
        queue.len = cur.len + next.len;
        if queue.buckets.len() <= f + step {
            queue.buckets.resize_with(f + step + 1, Bucket::default);
        }
        for (i, b) in [(f, cur), (f + step, next)] {
            if b.len == 0 {
                debug_assert!(b.subs.iter().all(|s| s.cells.is_empty() && s.head == 0));
                if !b.subs.is_empty() {
                    queue.pool.push(b.subs);
                }
                continue;
            }
            let old = std::mem::replace(&mut queue.buckets[i], b);
            if !old.subs.is_empty() {
                queue.pool.push(old.subs);
            }
        }
        queue.cursor = f;
    }

    /// Files `cell` in sub-bucket `sub` of `b` (as `file_cell`), out of line when the
    /// sub-bucket array must grow.
    #[inline(always)]
    fn file(b: &mut Bucket, sub: usize, cell: u32) {
        match b.subs.get_mut(sub) {
            Some(s) => append(&mut s.cells, cell),
            None => b.subs = Self::grown(std::mem::take(&mut b.subs), sub, cell),
        }
        b.min_sub = if b.len == 0 { sub } else { b.min_sub.min(sub) };
        b.len += 1;
    }

    /// `subs` with a sub-bucket `sub` holding `cell` (out of line and by value, as
    /// [`grown`]).
    #[cold]
    #[inline(never)]
    fn grown(mut subs: Vec<Sub>, sub: usize, cell: u32) -> Vec<Sub> {
        subs.resize_with(sub + 1, Sub::default);
        subs[sub].cells.push(cell);
        subs
    }
}

impl<const HIGH: bool> PairQueue for PairBuckets<HIGH> {
    const KNOWS_H: bool = true;
    #[inline(always)]
    fn pop(&mut self, state: &[u8]) -> Option<(u32, u32)> {
        loop {
            if self.cur.len == 0 {
                if self.next.len == 0 {
                    return None;
                }
                // F is drained (every sub-bucket emptied): F + `step` is next, and its
                // sub-bucket array serves the new (empty) bucket after it.
                std::mem::swap(&mut self.cur, &mut self.next);
                self.f += self.step;
                continue;
            }
            let b = &mut self.cur;
            let (cell, sub) = b.pop_first();
            b.len -= 1;
            if state[cell as usize] == OPEN {
                return Some((cell, if HIGH { sub } else { self.top - sub }));
            }
        }
    }
    #[inline(always)]
    fn f(&self) -> usize {
        self.f
    }
    #[inline(always)]
    fn push(&mut self, closer: bool, h: u32, cell: u32) {
        let sub = if HIGH { h } else { self.top - h } as usize;
        if closer {
            Self::file(&mut self.cur, sub, cell);
        } else {
            Self::file(&mut self.next, sub, cell);
        }
    }
}

/// High-g's two buckets ([`PairBuckets`]) with the current bucket's *dive* on a stack.
/// Popping the smallest H at F, a step towards the goal files its cell at H − 1, below
/// every cell left at F: so the search dives towards the goal, and with a sub-bucket
/// per H (as [`BucketQueue`] files them) most sub-buckets hold one cell and most pops
/// pass an emptied one. Here those cells go on a stack instead, which is kept in pop
/// order: its cells, from the end, ascend in (H, insertion) and all lie below the
/// current bucket's smallest sub-bucket. A pop takes the stack's end (that order's
/// first) before the sub-buckets; a cell a step towards the goal from it goes below
/// the cells its pop already put there (`mark`: at H − 1, like them, but later in), and
/// above every other (a larger H). `put_back` files the stack's cells in their
/// sub-buckets, where [`BucketQueue`] would have them.
struct PairDive {
    buckets: PairBuckets<true>,
    /// The dive's cells and their H, the next to pop at the end.
    stack: Vec<(u32, u32)>,
    /// The stack's length after the last pop.
    mark: usize,
}

impl PairDive {
    fn put_back(self, queue: &mut BucketQueue) {
        let PairDive {
            mut buckets,
            mut stack,
            ..
        } = self;
        for &(cell, h) in stack.iter().rev() {
            PairBuckets::<true>::file(&mut buckets.cur, h as usize, cell);
        }
        stack.clear();
        queue.dive = stack;
        buckets.put_back(queue);
    }
}

impl PairQueue for PairDive {
    const KNOWS_H: bool = true;
    #[inline(always)]
    fn pop(&mut self, state: &[u8]) -> Option<(u32, u32)> {
        while let Some((cell, h)) = self.stack.pop() {
            if state[cell as usize] == OPEN {
                self.mark = self.stack.len();
                return Some((cell, h));
            }
        }
        // The dive is over: the stack is empty until the next step towards the goal.
        self.mark = 0;
        self.buckets.pop(state)
    }
    #[inline(always)]
    fn f(&self) -> usize {
        self.buckets.f
    }
    #[inline(always)]
    fn push(&mut self, closer: bool, h: u32, cell: u32) {
        if !closer {
            PairBuckets::<true>::file(&mut self.buckets.next, h as usize, cell);
            return;
        }
        let (stack, mark) = (&mut self.stack, self.mark);
        match stack.len() - mark {
            0 => append(stack, (cell, h)),
            // The one cell this pop filed before stays the next out.
            1 => {
                let first = stack[mark];
                stack[mark] = (cell, h);
                append(stack, first);
            }
            // Not on a grid (two steps at most lead towards the goal), but exact.
            _ => stack.insert(mark, (cell, h)),
        }
    }
}

/// [`plain_loop4`] on a [`PairQueue`]: the same pops and pushes as [`plain_levels`] and
/// [`plain_buckets`], with the two levels in locals (no level to index, no count of
/// cells queued: the run ends when both are empty), the neighbours' indices unchecked
/// where the grid's bounds prove them, and the cells opened written straight into the
/// frame's list of touched cells.
#[inline(always)]
fn pair_loop<P: PairQueue, const MANHATTAN: bool>(
    queue: &mut P,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    opened_cells: &mut [u32],
    seq: &mut u32,
) -> Phase {
    const FREE: u8 = CellState::Free as u8;
    const CLOSED: u8 = CellState::Closed as u8;
    let (w, height) = (frame.grid.width(), frame.grid.height());
    // A grid has a column at least. (`expect` rather than a fallback to 1: `w_nonzero`
    // is then `w` itself to the compiler, one value in the loop where it kept two.)
    let w_nonzero = std::num::NonZeroU32::new(w).expect("a grid has a column");
    let goal_point = frame.goal;
    let gx = goal_point.x;
    let goal = frame.grid.id(goal_point);
    // The first cell of the goal's row and of the row below: a cell's row is above
    // the goal's (a step down moves towards it) when its id is below `row`, below the
    // goal's when its id is `row_below` or more.
    let row = goal - gx;
    let row_below = row + w;
    let Frame {
        state,
        touched: touched_list,
        counters,
        ..
    } = frame;
    // Every per-cell slice exactly `cells` long (the grid's cells), which the unchecked
    // reads below rely on.
    let cells = w as usize * height as usize;
    let (state, g, h, parent, opened_cells) = (
        &mut state[..cells],
        &mut g[..cells],
        &mut h[..cells],
        &mut parent[..cells],
        &mut opened_cells[..cells],
    );
    // Where the next cell opened goes: a pointer moved along `opened_cells`, one value
    // in the loop where an index needs the array's start too (V8 then kept the index,
    // its byte offset and the start: wasm runs took 1.1x the time).
    let start = opened_cells.as_mut_ptr();
    let mut out = start;
    let mut c = *counters;
    let open_before = c.open_size;
    let (mut open, mut max_open) = (open_before, c.max_open);
    let (mut updated_count, mut exhausted) = (0u64, false);
    // OPEN's size before each pop counts towards its maximum. With pop steps
    // (`P::STEPS`) it is taken here for the first pop and at the end of each expansion
    // for the next (a step that gives no cell changes no count), so that the loop's head
    // is the pop step and every way back goes there: one loop, where a pop's own loop
    // made two, and V8 checks the stack at each loop's head.
    let steps = takes_steps::<P>();
    if steps {
        max_open = max_open.max(open);
    }
    // With pop steps (wasm) the count of updates, rare, is kept in memory: one value
    // fewer for the loop's registers, which V8 otherwise spills and reloads on most paths.
    let updated: &mut u64 = if steps {
        std::hint::black_box(&mut updated_count)
    } else {
        &mut updated_count
    };
    let phase = loop {
        // The pop reads the cell's state checked: `q < cells` is what makes the
        // neighbours' reads safe.
        let popped = if steps {
            match queue.pop_step(state) {
                Pop::Cell(q, h) => Some((q, h)),
                Pop::Again => continue,
                Pop::Empty => None,
            }
        } else {
            max_open = max_open.max(open);
            queue.pop(state)
        };
        let Some((q, hq_int)) = popped else {
            exhausted = true;
            break Phase::Done;
        };
        let qi = q as usize;
        state[qi] = CLOSED;
        open -= 1;
        if q == goal {
            break Phase::Found;
        }
        let ng = g[qi] + 1.0;
        let hq = h[qi];
        debug_assert_eq!(queue.f() as f64, g[qi] + hq);
        debug_assert!(!P::KNOWS_H || hq_int as f64 == hq);
        // No division check: `w_nonzero` is `w`.
        let x = q % w_nonzero;
        // What `BestFirst::relax` does for neighbour `$n` once it is free, or open with
        // a larger G: `$hn` is its H (`$hi` as an integer), `$closer` whether the step
        // moves towards the goal.
        macro_rules! relax {
            ($n:expr, $st:expr, $hn:expr, $hi:expr, $closer:expr) => {{
                let (n, st, hn): (u32, u8, f64) = ($n, $st, $hn);
                let i = n as usize;
                // SAFETY: `i < cells` (see `visit!`).
                unsafe {
                    *g.get_unchecked_mut(i) = ng;
                    *parent.get_unchecked_mut(i) = q;
                }
                if st == FREE {
                    debug_assert_eq!(
                        hn,
                        if MANHATTAN {
                            Heuristic::Manhattan
                        } else {
                            Heuristic::Zero
                        }
                        .estimate(Point::new(n % w, n / w), goal_point)
                    );
                    // SAFETY: `i < cells` (see `visit!`); `out` is less than `cells`
                    // entries into `opened_cells`, which is `cells` long: it has moved
                    // one entry for each cell this run turned from free to open before
                    // `n`, each once at most (no cell goes back to free), and `n` is
                    // none of them.
                    unsafe {
                        *h.get_unchecked_mut(i) = hn;
                        *state.get_unchecked_mut(i) = OPEN;
                        out.write(n);
                        out = out.add(1);
                    }
                    open += 1;
                } else {
                    debug_assert_eq!(hn, h[i]);
                    *updated += 1;
                }
                queue.push($closer, $hi, n);
            }};
        }
        // Neighbour `$n`; `$closer` says whether the step moves towards the goal
        // (always false with the zero heuristic, whose F grows by one a step).
        macro_rules! visit {
            ($n:expr, $closer:expr) => {{
                let n: u32 = $n;
                let i = n as usize;
                // SAFETY: `i < cells`, the length of every slice indexed by `i` here:
                // `q < cells` (its state was read checked), so `y = q / w < height`
                // with `cells = w · height`, and each call site tests the bound of its
                // step (right: `x + 1 < w`, so `q + 1 ≤ y·w + w − 1 < cells`; down:
                // `q + w < cells`; left: `x > 0`, so `q ≥ 1`; up: `q ≥ w`).
                let st = unsafe { *state.get_unchecked(i) };
                // Free (0) or open (2) in one test: blocked (1) and closed (3) are
                // the usual states and leave at once.
                if st | OPEN == OPEN && (st == FREE || ng < unsafe { *g.get_unchecked(i) }) {
                    // The H of a neighbour a step towards the goal and a step away (as
                    // integers too, for a queue's sub-key), and their queue: F, or
                    // F + `step`.
                    if !MANHATTAN {
                        relax!(n, st, 0.0, 0, false);
                    } else if $closer {
                        relax!(n, st, hq - 1.0, hq_int.wrapping_sub(1), true);
                    } else {
                        relax!(n, st, hq + 1.0, hq_int.wrapping_add(1), false);
                    }
                }
            }};
        }
        // Right, down, left, up: the order of `Grid::neighbors`.
        if x + 1 < w {
            visit!(q + 1, x < gx);
        }
        if qi + (w as usize) < cells {
            visit!(q + w, q < row);
        }
        if x > 0 {
            visit!(q - 1, x > gx);
        }
        if q >= w {
            visit!(q - w, q >= row_below);
        }
        if steps {
            max_open = max_open.max(open);
        }
    };
    // SAFETY: `out` is `start` moved forward within `opened_cells` (or to one past its
    // end).
    let t = unsafe { out.offset_from(start) } as usize;
    touched_list.extend_from_slice(&opened_cells[..t]);
    let opened = t as u64;
    let expanded = open_before + opened - open;
    let updated = *updated;
    add_run(&mut c, opened, expanded, updated, open, max_open, exhausted);
    *counters = c;
    *seq += (opened + updated) as u32;
    phase
}

#[cfg(test)]
thread_local! {
    /// Whether [`pair_loop`] takes pop steps whatever the queue's
    /// [`STEPS`](PairQueue::STEPS) says (`None`: as it says), for the tests to check both
    /// shapes of the loop on every queue natively.
    pub(super) static PAIR_STEPS: std::cell::Cell<Option<bool>> = const { std::cell::Cell::new(None) };
}

/// Whether [`pair_loop`] takes [`PairQueue::pop_step`]s on `P`: `P::STEPS` (in the tests,
/// unless [`PAIR_STEPS`] says otherwise).
#[inline(always)]
fn takes_steps<P: PairQueue>() -> bool {
    #[cfg(test)]
    if let Some(steps) = PAIR_STEPS.with(std::cell::Cell::get) {
        return steps;
    }
    P::STEPS
}

/// [`pair_loop`] on the level queue, out of line; `None` (nothing done) when the cells
/// queued are not in two levels of a [`PairQueue`].
#[inline(never)]
fn pair_levels<const LIFO: bool, const MANHATTAN: bool>(
    queue: &mut LevelQueue,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    opened_cells: &mut [u32],
    seq: &mut u32,
) -> Option<Phase> {
    let mut pair = PairLevels::<LIFO>::take(queue, if MANHATTAN { 2 } else { 1 })?;
    let phase = pair_loop::<_, MANHATTAN>(&mut pair, frame, g, h, parent, opened_cells, seq);
    pair.put_back(queue);
    Some(phase)
}

/// [`pair_loop`] on the bucket queue, out of line; `None` (nothing done) when the cells
/// queued are not in two buckets of a [`PairQueue`].
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn pair_buckets<const HIGH: bool, const MANHATTAN: bool>(
    queue: &mut BucketQueue,
    top: u32,
    frame: &mut Frame,
    g: &mut [f64],
    h: &mut [f64],
    parent: &mut [u32],
    opened_cells: &mut [u32],
    seq: &mut u32,
) -> Option<Phase> {
    let step = if MANHATTAN { 2 } else { 1 };
    if HIGH {
        let buckets = PairBuckets::<true>::take(queue, step, top)?;
        let stack = std::mem::take(&mut queue.dive);
        let mut dive = PairDive {
            buckets,
            stack,
            mark: 0,
        };
        let phase = pair_loop::<_, MANHATTAN>(&mut dive, frame, g, h, parent, opened_cells, seq);
        dive.put_back(queue);
        return Some(phase);
    }
    let mut pair = PairBuckets::<HIGH>::take(queue, step, top)?;
    let phase = pair_loop::<_, MANHATTAN>(&mut pair, frame, g, h, parent, opened_cells, seq);
    pair.put_back(queue);
    Some(phase)
}
