//! The group queue: OPEN when F repeats exactly (8-connected grids with the octile,
//! Manhattan or zero heuristic, no cross or cosine term).
//!
//! F is a sum of unit and √2 steps, so many cells share one F: the entries of one F form
//! a *group*, and the groups of one *floor* (a quarter of a unit of F) a short array of
//! (F, slot) sorted by F, one array a floor. The groups themselves lie in a slab whose
//! slots keep their arrays when a group is dropped, so that a new group costs no
//! allocation, and the floor's array moves 12-byte entries only. A group emptied by a pop
//! stays in its floor until a pop finds it empty, so that the pushes of its F that
//! follow (in a search, the neighbours whose F is that of the cell just expanded: close
//! to half of the pushes) go straight to it. Inside a group, without a tie key (fifo, lifo) the cells
//! keep their insertion order: a push is an append and a pop a read. With a tie key
//! (high-g, low-g) a group is an array of (tie key, insertion number, cell) appended to
//! as long as nothing was popped from it, sorted once on its first pop, and kept sorted
//! after, laid out so that the tie-break's usual push is an append: with high-g every
//! push into the group being popped comes first (its G is the largest), so the array
//! runs from the last to pop to the next (popped from its end); with low-g such a push
//! comes last, so the array runs from the next to pop (at a head index) to the last.
//! Another push is inserted in its place.
//!
//! Keys are order-preserving integer images (`f`, `tie`), so the pops come in exactly the
//! order of one binary heap on `(f, tie, insertion number)` (fifo, keyed) or
//! `(f, −insertion number)` (lifo).
//!
//! Memory: the floor array grows to the largest floor pushed, 24 bytes a floor (an array
//! header): four floors a unit of F up to 65,536, then wider ones (see
//! [`group_floor_bits`]), so that it never exceeds 9.4 MB whatever F (96 kB for F up to
//! 1,000; before, 24 bytes a quarter unit of F up to 2²⁰, 100 MB); the floors' arrays
//! hold an entry per group alive, the slab the most groups alive at once, and their
//! arrays the entries queued.

/// F below this has floors of a quarter of a unit; above it a floor is 2⁻⁷ of F's
/// binade (see [`group_floor_bits`]).
pub(crate) const LINEAR_TOP: f64 = 65536.0;

/// Floors a unit of F below [`LINEAR_TOP`]. (Measured on the 512² scenario, 4 took the
/// fewest instructions on short searches, 8 or 16 fewer on long ones, all about the
/// same time; 2⁻⁵ to 2⁻⁹ of F's binade for every F, instead of fixed quarter units,
/// made the floors too wide for long searches.)
const SCALE: f64 = 4.0;

/// The quarter-unit floors: those of F in [0, [`LINEAR_TOP`]).
const LINEAR_FLOORS: u32 = SCALE as u32 * LINEAR_TOP as u32 + 1;

/// The bits below a floor above [`LINEAR_TOP`].
const FLOOR_BITS: u32 = 52 - 7;

/// 2⁵², whose unit in the last place is 1: adding it to a value in [0, 2⁵¹) rounds that
/// value to an integer, left in the low bits.
const ROUNDER: f64 = (1u64 << 52) as f64;

/// The order bits of 0.0 and of [`LINEAR_TOP`].
const ZERO_BITS: u64 = 1 << 63;
const TOP_BITS: u64 = (1 << 63) | ((1023 + 16) << 52);

/// One more than the largest floor of a [`GroupQueue`] entry, whatever its F (+∞ and NaN
/// included): under 400,000 floors, however large F is.
pub const GROUP_FLOORS: u32 = LINEAR_FLOORS + ((u64::MAX - TOP_BITS) >> FLOOR_BITS) as u32 + 1;

/// The floor of an F in [0, [`LINEAR_TOP`]): 4·F rounded to an integer (by the rounding
/// of an addition: four instructions, monotone in F).
#[inline(always)]
pub(crate) fn linear_floor(f: f64) -> u32 {
    debug_assert!((0.0..LINEAR_TOP).contains(&f));
    ((f * SCALE + ROUNDER).to_bits() - ROUNDER.to_bits()) as u32
}

/// The floor of a [`GroupQueue`] entry whose F has the order bits `f` (the f64's bits
/// mapped to a `u64` of the same order, sign bit flipped for F ≥ 0): 4·F rounded to an integer
/// for F in [0, 65536) (a quarter of a unit of F: few distinct F a floor), the leading
/// bits of F's exponent and mantissa past that (the floors widen with F, so that there
/// are few of them whatever F), and 0 for F below 0. Monotone in `f`, and below
/// [`GROUP_FLOORS`].
#[inline(always)]
pub fn group_floor_bits(f: u64) -> u32 {
    if f < ZERO_BITS {
        0
    } else if f < TOP_BITS {
        linear_floor(crate::search::best_first::from_order_bits(f))
    } else {
        LINEAR_FLOORS + ((f - TOP_BITS) >> FLOOR_BITS) as u32
    }
}

/// The floor of a [`GroupQueue`] entry of priority `f`: [`group_floor_bits`] of its
/// order bits.
#[inline]
pub fn group_floor(f: f64) -> u32 {
    group_floor_bits(crate::search::best_first::order_bits(f))
}

/// No slot (the end of the free list).
pub(crate) const NIL: u32 = u32::MAX;

/// An entry of a keyed group as one integer: (tie key, insertion number, cell), in that
/// order of significance, so that integer order is the heap's order.
#[inline(always)]
pub(crate) fn keyed_entry(tie: u64, seq: u32, cell: u32) -> u128 {
    ((tie as u128) << 64) | ((seq as u128) << 32) | cell as u128
}

/// One F's entries.
#[derive(Debug, Clone, Default)]
pub(crate) struct Group {
    /// A free slot: the next free one, or [`NIL`].
    pub(crate) next: u32,
    /// Next cell ([`FIFO`]) or entry ([`KEYED`]) to pop; unused otherwise.
    pub(crate) head: u32,
    /// Keyed: whether `keyed` is sorted; set by the first pop.
    pub(crate) sorted: bool,
    /// The cells, without tie key.
    pub(crate) cells: Vec<u32>,
    /// The entries, with a tie key ([`keyed_entry`]). [`KEYED`]: from the smallest (at
    /// `head`) to the largest, so that an entry that comes after all others (low-g: a
    /// push into the group being popped, whose G is the largest) is an append;
    /// [`KEYED_BACK`]: from the largest to the smallest (popped from the end), so that an
    /// entry that comes before all others (high-g: likewise) is an append.
    pub(crate) keyed: Vec<u128>,
}

impl Group {
    /// Queues a keyed entry ([`KEYED`] or [`KEYED_BACK`]), keeping the order once the
    /// group is sorted.
    #[inline(always)]
    pub(crate) fn add_keyed<const MODE: u8>(&mut self, key: u128) {
        debug_assert!(is_keyed(MODE));
        let v = &self.keyed;
        // An append while unsorted, or when it comes last (`KEYED`) or first
        // (`KEYED_BACK`): the end of the array is its place.
        let append = !self.sorted
            || match v.last() {
                None => true,
                Some(&end) if MODE == KEYED => key > end,
                Some(&end) => key < end,
            }
            || (MODE == KEYED && self.head as usize == v.len());
        if append {
            self.keyed.push(key);
        } else {
            self.insert_keyed::<MODE>(key);
        }
    }

    /// [`add_keyed`](Self::add_keyed) into a sorted group, not at its end: its place
    /// (keys are distinct: the insertion numbers are).
    #[cold]
    #[inline(never)]
    fn insert_keyed<const MODE: u8>(&mut self, key: u128) {
        if MODE == KEYED {
            let head = self.head as usize;
            if head > 0 && key < self.keyed[head] {
                // Before every entry left: the slot of the last one popped.
                self.head -= 1;
                self.keyed[head - 1] = key;
            } else {
                let at = head + self.keyed[head..].partition_point(|&x| x < key);
                self.keyed.insert(at, key);
            }
        } else {
            let at = self.keyed.partition_point(|&x| x > key);
            self.keyed.insert(at, key);
        }
    }

    /// Whether the keyed group holds no entry.
    #[inline(always)]
    pub(crate) fn keyed_empty<const MODE: u8>(&self) -> bool {
        if MODE == KEYED {
            self.head as usize == self.keyed.len()
        } else {
            self.keyed.is_empty()
        }
    }

    /// Takes the next keyed entry. The group must be sorted ([`sort`](Self::sort)) and
    /// not empty.
    #[inline(always)]
    pub(crate) fn take_keyed<const MODE: u8>(&mut self) -> u128 {
        debug_assert!(self.sorted && !self.keyed_empty::<MODE>());
        if MODE == KEYED {
            let e = self
                .keyed
                .get(self.head as usize)
                .copied()
                .unwrap_or_default();
            self.head += 1;
            e
        } else {
            self.keyed.pop().unwrap_or_default()
        }
    }

    /// Sorts the group's entries (nothing popped yet: `head` is 0) into its layout:
    /// [`KEYED`] ascending, [`KEYED_BACK`] descending, after dropping those whose cell
    /// `live` rejects; returns how many were dropped.
    ///
    /// (The plain loop's `live` is the cell's state being open: when a group is first
    /// popped, an entry of a cell not open is stale for good, and one in four to one in
    /// three of the entries sorted are, the old entries of cells improved since.)
    ///
    /// A sort of 16-byte entries on random keys costs many comparisons and mispredicted
    /// branches, so the entries are sorted by a `u64` instead: the tie key's top 48 bits
    /// and the entry's position, sorted as integers (the sort of primitives, branchless
    /// in the main), then gathered in that order. The order is the entries' own but
    /// where two tie keys differ only in their low 16 bits (or insertion numbers do not
    /// follow the positions): a pass over neighbours finds each such run of equal top
    /// bits and sorts it by the whole entry.
    #[cold]
    #[inline(never)]
    fn sort<const MODE: u8, L: Fn(u32) -> bool>(
        &mut self,
        scratch: &mut SortScratch,
        live: &L,
    ) -> usize {
        const LOW: u64 = (1 << 16) - 1;
        // The live entries moved to the front in order, without a branch on each.
        let all = self.keyed.len();
        let mut n = 0;
        for i in 0..all {
            let e = self.keyed[i];
            self.keyed[n] = e;
            n += usize::from(live(e as u32));
        }
        self.keyed.truncate(n);
        if n <= SHORT_GROUP {
            // A few entries: an insertion sort, cheaper than the passes below.
            let v = &mut self.keyed;
            for i in 1..n {
                let e = v[i];
                let mut j = i;
                while j > 0
                    && (if MODE == KEYED {
                        v[j - 1] > e
                    } else {
                        v[j - 1] < e
                    })
                {
                    v[j] = v[j - 1];
                    j -= 1;
                }
                v[j] = e;
            }
        } else if n as u64 > LOW + 1 {
            // Too many positions for the low bits: the entries' own sort.
            if MODE == KEYED {
                self.keyed.sort_unstable();
            } else {
                self.keyed.sort_unstable_by(|a, b| b.cmp(a));
            }
        } else {
            let top = |e: u128| ((e >> 64) as u64) & !LOW;
            let packed = &mut scratch.packed;
            packed.clear();
            packed.extend(
                self.keyed
                    .iter()
                    .enumerate()
                    .map(|(i, &e)| top(e) | i as u64),
            );
            packed.sort_unstable();
            let keyed = &self.keyed;
            let at = |p: &u64| keyed[(p & LOW) as usize];
            let out = &mut scratch.entries;
            out.clear();
            if MODE == KEYED {
                out.extend(packed.iter().map(at));
            } else {
                out.extend(packed.iter().rev().map(at));
            }
            // Neighbours out of order share their top bits: sort their run.
            let before = |a: u128, b: u128| if MODE == KEYED { a < b } else { a > b };
            let mut i = 1;
            while i < n {
                // The next neighbours out of order, `out[i - 1]` and `out[i]`.
                let Some(j) = out[i - 1..].windows(2).position(|w| !before(w[0], w[1])) else {
                    break;
                };
                i += j;
                let t = top(out[i]);
                let start = out[..i]
                    .iter()
                    .rposition(|&e| top(e) != t)
                    .map_or(0, |j| j + 1);
                let end = out[i..]
                    .iter()
                    .position(|&e| top(e) != t)
                    .map_or(n, |j| i + j);
                let run = &mut out[start..end];
                if MODE == KEYED {
                    run.sort_unstable();
                } else {
                    run.sort_unstable_by(|a, b| b.cmp(a));
                }
                i = end;
            }
            std::mem::swap(&mut self.keyed, out);
        }
        debug_assert!(self.keyed.windows(2).all(|w| if MODE == KEYED {
            w[0] < w[1]
        } else {
            w[0] > w[1]
        }));
        self.sorted = true;
        all - n
    }

    /// [`reset`](Self::reset) of a group of a queue in `MODE`, which holds nothing in
    /// the other modes' array (nor the sorted flag, unless keyed).
    #[inline(always)]
    pub(crate) fn reset_mode<const MODE: u8>(&mut self) {
        debug_assert!(is_keyed(MODE) || (self.keyed.is_empty() && !self.sorted));
        debug_assert!(!is_keyed(MODE) || self.cells.is_empty());
        debug_assert!(MODE == FIFO || MODE == KEYED || self.head == 0);
        if is_keyed(MODE) {
            self.keyed.clear();
            self.sorted = false;
        } else {
            self.cells.clear();
        }
        if MODE == FIFO || MODE == KEYED {
            self.head = 0;
        }
    }

    /// Empties the group, keeping its arrays.
    #[inline(always)]
    pub(crate) fn reset(&mut self) {
        self.cells.clear();
        self.keyed.clear();
        self.head = 0;
        self.sorted = false;
    }
}

/// Tie-break modes of a [`GroupCore`]: insertion order (first in first out, last in
/// first out), or a tie key (the order bits of −G for high-g, of G for low-g).
pub(crate) const FIFO: u8 = 0;
pub(crate) const LIFO: u8 = 1;
pub(crate) const KEYED: u8 = 2;
/// Keyed too, the entries laid out for pushes that come before the others (high-g).
pub(crate) const KEYED_BACK: u8 = 3;

/// Whether `mode` orders by a tie key ([`KEYED`] or [`KEYED_BACK`]).
#[inline(always)]
pub(crate) const fn is_keyed(mode: u8) -> bool {
    mode == KEYED || mode == KEYED_BACK
}

/// The parts of a [`GroupQueue`] but its mode, which the plain loop moves into a local
/// (so that its fields stay in registers: every call out of line takes the arrays by
/// value) and drives with the mode as a constant.
#[derive(Debug, Clone)]
pub(crate) struct GroupCore {
    /// Per floor: its groups' F (order bits) and slots, sorted from the largest F to the
    /// smallest (the next to pop is the last), contiguous so that a search of the floor
    /// reads one short array.
    pub(crate) floors: Vec<Vec<(u64, u32)>>,
    /// Every group, alive or free; a free slot keeps its arrays (empty).
    pub(crate) slots: Vec<Group>,
    /// The first free slot (the free slots are linked through `next`), or [`NIL`].
    pub(crate) free: u32,
    /// No non-empty floor lies below this index.
    pub(crate) cursor: usize,
    pub(crate) len: usize,
    /// Groups alive (for `clear`).
    pub(crate) live: usize,
}

/// Groups of up to this many entries are sorted by insertion (see [`Group::sort`]).
const SHORT_GROUP: usize = 8;

/// The arrays [`Group::sort`] works in, kept from sort to sort for their memory.
#[derive(Debug, Clone, Default)]
pub(crate) struct SortScratch {
    /// Per entry: its tie key's top bits and its position.
    packed: Vec<u64>,
    /// The entries in order (swapped with the group's array).
    entries: Vec<u128>,
}

impl Default for GroupCore {
    fn default() -> Self {
        GroupCore {
            floors: Vec::new(),
            slots: Vec::new(),
            free: NIL,
            cursor: 0,
            len: 0,
            live: 0,
        }
    }
}

impl GroupCore {
    /// Queues `cell` with F `f` (order bits) in floor `fl` ([`group_floor_bits`] of
    /// `f`); `key` is the keyed entry ([`keyed_entry`]) when keyed ([`is_keyed`]), unused otherwise.
    #[inline(always)]
    pub(crate) fn push<const MODE: u8>(&mut self, fl: u32, f: u64, key: u128, cell: u32) {
        let gi = self.group_of::<MODE>(fl, f);
        self.push_slot::<MODE>(gi, key, cell);
    }

    /// The slot of the group of F `f` (order bits) in floor `fl` ([`group_floor_bits`]
    /// of `f`), made (empty) if there is none: where [`push`](Self::push) queues, the
    /// entry then added by [`push_slot`](Self::push_slot).
    #[inline(always)]
    pub(crate) fn group_of<const MODE: u8>(&mut self, fl: u32, f: u64) -> u32 {
        debug_assert_eq!(fl, group_floor_bits(f));
        let fl = fl as usize;
        if fl >= self.floors.len() {
            self.floors = grow_floors(std::mem::take(&mut self.floors), fl);
        }
        debug_assert!(fl < self.floors.len());
        // The floor's groups from the largest F (new F tend to be the largest of their
        // floor: fewer steps than from the smallest): find `f` or where it goes.
        // SAFETY: `fl < self.floors.len()`, grown just above.
        let groups = unsafe { self.floors.get_unchecked(fl) };
        let mut i = 0;
        let found = loop {
            if i == groups.len() {
                break None;
            }
            let (gf, gi) = groups[i];
            if gf == f {
                break Some(gi);
            }
            if gf < f {
                break None;
            }
            i += 1;
        };
        match found {
            Some(gi) => gi,
            None => {
                // A new group at `i`, in the first free slot (or a new one).
                let gi = if self.free != NIL {
                    let gi = self.free;
                    self.free = self.slots[gi as usize].next;
                    gi
                } else {
                    self.slots = new_slot::<MODE>(std::mem::take(&mut self.slots));
                    (self.slots.len() - 1) as u32
                };
                // SAFETY: as for `groups` above.
                unsafe { self.floors.get_unchecked_mut(fl) }.insert(i, (f, gi));
                self.live += 1;
                // (A group found is in a non-empty floor, at or above the cursor.)
                if fl < self.cursor {
                    self.cursor = fl;
                }
                gi
            }
        }
    }

    /// Removes the entry that comes next; returns its F, the keyed entry (keyed
    /// modes; 0 otherwise) and the cell.
    #[inline(always)]
    pub(crate) fn pop<const MODE: u8>(
        &mut self,
        scratch: &mut SortScratch,
    ) -> Option<(u64, u128, u32)> {
        self.pop_slot::<MODE, _>(scratch, |_| true)
            .map(|(f, key, cell, _)| (f, key, cell))
    }

    /// [`pop`](Self::pop), with the slot of the entry's group too. That group stays in
    /// its floor even when this pop empties it (it goes when a pop finds it empty), so
    /// that until the next pop a push of the same F may go straight to it
    /// ([`push_slot`](Self::push_slot)).
    /// Keyed, a group's first pop sorts it in `scratch`, dropping the entries whose
    /// cell `live` rejects (see [`Group::sort`]): `live` must reject only cells whose
    /// entries every later pop would skip.
    #[inline(always)]
    pub(crate) fn pop_slot<const MODE: u8, L: Fn(u32) -> bool>(
        &mut self,
        scratch: &mut SortScratch,
        live: L,
    ) -> Option<(u64, u128, u32, u32)> {
        if self.len == 0 {
            return None;
        }
        let mut cur = self.cursor;
        loop {
            debug_assert!(cur < self.floors.len());
            // SAFETY: `len > 0`, so some floor at or above `cursor` holds a group that is
            // not empty (no non-empty floor lies below it, and every entry is in a floor's
            // group), and the scan stops at or before the first one, below `floors.len()`
            // (an empty group found is dropped from its floor, and the floor read again).
            // A keyed group's sort may drop entries and lower `len`: an emptied group then
            // returns `None` at once when `len` reached 0, so `len > 0` holds at every read.
            let Some(&(f, gi)) = unsafe { self.floors.get_unchecked(cur) }.last() else {
                cur += 1;
                continue;
            };
            debug_assert!((gi as usize) < self.slots.len());
            // SAFETY: as in `push`, a slot index held is below `slots.len()`.
            let g = unsafe { self.slots.get_unchecked_mut(gi as usize) };
            if is_keyed(MODE) && !g.sorted {
                self.len -= g.sort::<MODE, L>(scratch, &live);
            }
            let empty = if is_keyed(MODE) {
                g.keyed_empty::<MODE>()
            } else if MODE == LIFO {
                g.cells.is_empty()
            } else {
                g.head as usize == g.cells.len()
            };
            if empty {
                // Emptied by an earlier pop: it leaves its floor and goes back to the
                // free slots.
                // SAFETY: `cur` is the floor just read.
                unsafe { self.floors.get_unchecked_mut(cur) }.pop();
                g.reset_mode::<MODE>();
                g.next = self.free;
                self.free = gi;
                self.live -= 1;
                if is_keyed(MODE) && self.len == 0 {
                    // Its dead entries were the last ones: nothing below `cur` either.
                    self.cursor = cur;
                    return None;
                }
                continue;
            }
            self.cursor = cur;
            let (key, cell) = if is_keyed(MODE) {
                let e = g.take_keyed::<MODE>();
                (e, e as u32)
            } else if MODE == LIFO {
                (0, g.cells.pop().unwrap_or_default())
            } else {
                debug_assert!((g.head as usize) < g.cells.len());
                // SAFETY: the group is not empty (tested above): its next cell, at
                // `head`, is below `cells.len()`.
                let c = unsafe { *g.cells.get_unchecked(g.head as usize) };
                g.head += 1;
                (0, c)
            };
            self.len -= 1;
            return Some((f, key, cell, gi));
        }
    }

    /// Queues `cell` (keyed entry `key` when keyed) into the group in slot `gi`: the
    /// same as [`push`](Self::push) with that group's F, for the slot returned by the
    /// last [`pop_slot`](Self::pop_slot) (with no pop since: the group is in its floor,
    /// even if empty) or by [`group_of`](Self::group_of) (with no pop since).
    #[inline(always)]
    pub(crate) fn push_slot<const MODE: u8>(&mut self, gi: u32, key: u128, cell: u32) {
        debug_assert!((gi as usize) < self.slots.len());
        // SAFETY: `gi` was returned by `pop_slot` or `group_of`, a slot index held (in a
        // floor or the free list), below `slots.len()`: slots are made at the end of
        // `slots`, which never shrinks.
        let g = unsafe { self.slots.get_unchecked_mut(gi as usize) };
        if is_keyed(MODE) {
            g.add_keyed::<MODE>(key);
        } else {
            g.cells.push(cell);
        }
        self.len += 1;
    }

    /// Empties the queue, keeping its memory; costs the range of floors used.
    pub(crate) fn clear(&mut self) {
        let mut fl = self.cursor;
        while self.live > 0 && fl < self.floors.len() {
            for (_, gi) in self.floors[fl].drain(..) {
                let g = &mut self.slots[gi as usize];
                g.reset();
                g.next = self.free;
                self.free = gi;
                self.live -= 1;
            }
            fl += 1;
        }
        debug_assert_eq!(self.live, 0);
        self.live = 0;
        self.cursor = 0;
        self.len = 0;
    }
}

/// The floor array grown to hold floor `fl` (out of line, by value: see [`GroupCore`]).
#[cold]
#[inline(never)]
fn grow_floors(mut floors: Vec<Vec<(u64, u32)>>, fl: usize) -> Vec<Vec<(u64, u32)>> {
    floors.resize_with(fl + 1, Vec::new);
    floors
}

/// The slab with one slot more (out of line, by value: see [`GroupCore`]), its array of
/// `MODE` made with room for [`SLOT_ROOM`] bytes: a slot keeps its array from group to
/// group and search to search, so a group of a search's usual size never grows it
/// (growing from empty cost the 512² scenario's first 300 problems about 5 instructions
/// an expanded cell in `realloc`; 128 bytes, about 4).
#[cold]
#[inline(never)]
fn new_slot<const MODE: u8>(mut slots: Vec<Group>) -> Vec<Group> {
    let mut g = Group::default();
    if is_keyed(MODE) {
        g.keyed
            .reserve_exact(SLOT_ROOM / std::mem::size_of::<u128>());
    } else {
        g.cells
            .reserve_exact(SLOT_ROOM / std::mem::size_of::<u32>());
    }
    slots.push(g);
    slots
}

/// Bytes a new slot's array has room for (see [`new_slot`]): 1 kB a slot, and a search
/// has a few hundred slots at most alive at once (the groups of its frontier).
const SLOT_ROOM: usize = 1024;

/// A queue of cells keyed by an F that repeats exactly, ties by a tie key and the
/// insertion number, or by insertion order (see the module).
///
/// ```
/// use cosine_astar::search::bucket::GroupQueue;
/// let mut q = GroupQueue::new(false, true);
/// q.push(17, 0, 1, 10);
/// q.push(12, 5, 2, 11);
/// q.push(12, 0, 3, 12);
/// q.push(12, 0, 4, 13);
/// let order: Vec<u32> = std::iter::from_fn(|| q.pop()).map(|(_, _, c)| c).collect();
/// assert_eq!(order, [12, 13, 11, 10]);
/// ```
#[derive(Debug, Clone, Default)]
pub struct GroupQueue {
    /// [`FIFO`], [`LIFO`], [`KEYED`] or [`KEYED_BACK`]; set when the queue is made and
    /// never after:
    /// `reset_mode` and the unchecked fifo read in the pop rely on a queue's groups having
    /// been filled in this one mode (a setter would have to clear the queue first).
    pub(crate) mode: u8,
    pub(crate) core: GroupCore,
    /// The arrays of keyed sorts (apart from the core, which the plain loop moves into
    /// a local: a larger core cost that loop registers, in every mode).
    pub(crate) scratch: SortScratch,
}

impl GroupQueue {
    /// An empty queue; `lifo` makes equal F pop newest first (without tie key), `keyed`
    /// orders equal F by the tie key, then the insertion number.
    pub fn new(lifo: bool, keyed: bool) -> Self {
        let mode = if keyed {
            KEYED
        } else if lifo {
            LIFO
        } else {
            FIFO
        };
        GroupQueue {
            mode,
            core: GroupCore::default(),
            scratch: SortScratch::default(),
        }
    }

    /// An empty keyed queue (as `new(false, true)`, the same pops) laid out for pushes
    /// into the group being popped that come before its other entries, as high-g's do.
    pub fn keyed_from_back() -> Self {
        GroupQueue {
            mode: KEYED_BACK,
            core: GroupCore::default(),
            scratch: SortScratch::default(),
        }
    }

    /// Number of cells queued.
    pub fn len(&self) -> usize {
        self.core.len
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.core.len == 0
    }

    /// Bytes held by the floor array and the floors' group arrays.
    pub fn floor_bytes(&self) -> usize {
        self.core.floors.capacity() * std::mem::size_of::<Vec<(u64, u32)>>()
            + self
                .core
                .floors
                .iter()
                .map(|g| g.capacity() * std::mem::size_of::<(u64, u32)>())
                .sum::<usize>()
    }

    /// Empties the queue, keeping its memory; costs the range of floors used.
    pub fn clear(&mut self) {
        self.core.clear();
    }

    /// Queues `cell` with key `(f, tie)` and insertion number `seq`, where `f` is the
    /// order bits of F; `tie` and `seq` are used only by a keyed queue.
    #[inline]
    pub fn push(&mut self, f: u64, tie: u64, seq: u32, cell: u32) {
        let fl = group_floor_bits(f);
        match self.mode {
            KEYED => self
                .core
                .push::<KEYED>(fl, f, keyed_entry(tie, seq, cell), cell),
            KEYED_BACK => self
                .core
                .push::<KEYED_BACK>(fl, f, keyed_entry(tie, seq, cell), cell),
            LIFO => self.core.push::<LIFO>(fl, f, 0, cell),
            _ => self.core.push::<FIFO>(fl, f, 0, cell),
        }
    }

    /// Removes the entry that comes next; returns its F, tie key and cell.
    #[inline]
    pub fn pop(&mut self) -> Option<(u64, u64, u32)> {
        let e = match self.mode {
            KEYED => self.core.pop::<KEYED>(&mut self.scratch),
            KEYED_BACK => self.core.pop::<KEYED_BACK>(&mut self.scratch),
            LIFO => self.core.pop::<LIFO>(&mut self.scratch),
            _ => self.core.pop::<FIFO>(&mut self.scratch),
        };
        e.map(|(f, key, cell)| (f, (key >> 64) as u64, cell))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;

    /// Pops match one binary heap on (f, tie, ±insertion number) for random pushes and
    /// pops with many equal keys, fifo, lifo and keyed, across clears, with F close
    /// together (many groups in a floor) or spread out.
    #[test]
    fn pops_in_heap_order() {
        // (lifo, keyed, laid out from the back)
        let modes = [
            (false, false, false),
            (true, false, false),
            (false, true, false),
            (false, true, true),
        ];
        for (lifo, keyed, back) in modes {
            for scale in [1.0 / 4096.0, 1.0, 64.0] {
                let mut q = if back {
                    GroupQueue::keyed_from_back()
                } else {
                    GroupQueue::new(lifo, keyed)
                };
                let mut heap = BinaryHeap::new();
                let mut rnd = crate::search::xorshift(4242);
                let mut seq = 0u32;
                for round in 0..4u32 {
                    for i in 0..4000u32 {
                        if rnd(3) == 0 {
                            let a = q.pop();
                            let b = heap.pop().map(|Reverse((f, t, _, c))| (f, t, c));
                            assert_eq!(
                                a, b,
                                "lifo {lifo} keyed {keyed} back {back} ×{scale}, round {round} step {i}"
                            );
                        } else {
                            // F in [-2, 40) · scale on a grid of 1/8 (many equal), a few
                            // huge, infinite, NaN or negative ones.
                            let fv = match rnd(60) {
                                0 => 1e12,
                                1 => -3.5,
                                2 => 3e6,
                                3 => f64::NAN,
                                4 => f64::INFINITY,
                                5 => -f64::NAN,
                                _ => ((rnd(336) as f64) * 0.125 - 2.0) * scale + 1.0,
                            };
                            let f = crate::search::best_first::order_bits(fv);
                            let tie = if keyed { rnd(3) } else { 0 };
                            seq += 1;
                            let order = if lifo { u32::MAX - seq } else { seq };
                            assert!(group_floor(fv) < GROUP_FLOORS);
                            q.push(f, tie, seq, seq);
                            heap.push(Reverse((f, tie, order, seq)));
                        }
                        assert_eq!(q.len(), heap.len());
                    }
                    if round % 2 == 1 {
                        q.clear();
                        heap.clear();
                        assert!(q.is_empty() && q.pop().is_none());
                    }
                }
                while let Some(Reverse((f, t, _, c))) = heap.pop() {
                    assert_eq!(q.pop(), Some((f, t, c)));
                }
                assert_eq!(q.pop(), None);
                // One array header a floor, and the groups alive at most.
                assert!(q.floor_bytes() <= 24 * (GROUP_FLOORS as usize) + 16 * 12000);
            }
        }
    }

    /// The floor is monotone in F over every kind of value, F below 0 share floor 0, a
    /// floor is a quarter of a unit up to 65,536, and there are fewer than 400,000.
    #[test]
    fn floors_are_monotone_and_few() {
        let mut values = vec![f64::NEG_INFINITY, -1e300, -2.0, -0.0, 0.0, 1e-300, 0.5];
        let mut x = 1.0f64;
        while x < 1e300 {
            values.extend([x, x * 1.000_001, x * 1.3, x * 1.7]);
            x *= 2.0;
        }
        values.extend([f64::MAX, f64::INFINITY]);
        let floors: Vec<u32> = values.iter().map(|&f| group_floor(f)).collect();
        assert!(floors.windows(2).all(|w| w[0] <= w[1]), "{floors:?}");
        assert!(floors.iter().all(|&f| f < GROUP_FLOORS));
        assert_eq!(group_floor(0.1), 0);
        assert_eq!(group_floor(-5.0), 0);
        assert_eq!(group_floor(-0.0), 0);
        assert_eq!(group_floor(1.0), 4);
        assert_eq!(group_floor(65535.9), 4 * 65536);
        assert_eq!(group_floor(65536.0), LINEAR_FLOORS);
        const { assert!(GROUP_FLOORS < 400_000) };
        assert_eq!(group_floor_bits(u64::MAX), GROUP_FLOORS - 1);
        assert!(group_floor(f64::NAN) >= group_floor(f64::INFINITY));
        // A quarter of a unit (4·F rounded).
        assert_eq!(group_floor(700.12), group_floor(700.0));
        assert_ne!(group_floor(700.13), group_floor(700.0));
        assert_ne!(group_floor(699.87), group_floor(700.0));
    }

    /// The search's patterns: pushes into the group being popped with a smaller tie key
    /// (high-g: the front of a sorted group) or a larger one (low-g: its back), mixed
    /// with pushes elsewhere and insertions inside a sorted group.
    #[test]
    fn keyed_sorted_groups_keep_the_order() {
        for back in [false, true] {
            keyed_order_with(back);
        }
    }

    /// A keyed group's first pop drops the entries `live` rejects: with the dead
    /// entries still popped skipped, as the plain loop skips them, the pops are the
    /// heap's with those entries skipped, in both layouts, down to an empty queue.
    /// A keyed queue (high-g's order) in one of its two layouts: from the back, or forward.
    fn keyed_queue(back: bool) -> GroupQueue {
        if back {
            GroupQueue::keyed_from_back()
        } else {
            GroupQueue::new(false, true)
        }
    }

    #[test]
    fn keyed_pops_drop_dead_entries() {
        for back in [false, true] {
            let mut q = keyed_queue(back);
            let mut heap = BinaryHeap::new();
            let mut rnd = crate::search::xorshift(7);
            // Dead for good, as a closed cell is: every third cell.
            let live = |cell: u32| !cell.is_multiple_of(3);
            let pop = |q: &mut GroupQueue| {
                let (core, scratch) = (&mut q.core, &mut q.scratch);
                let e = if back {
                    core.pop_slot::<KEYED_BACK, _>(scratch, live)
                } else {
                    core.pop_slot::<KEYED, _>(scratch, live)
                };
                e.map(|(f, key, cell, _)| (f, (key >> 64) as u64, cell))
            };
            // The dead entries the queue hands out: fewer than were pushed when a sort drops some.
            let dead_out = std::cell::Cell::new(0u32);
            let pop = |q: &mut GroupQueue| {
                std::iter::from_fn(|| pop(q)).find(|&(_, _, c)| {
                    dead_out.set(dead_out.get() + u32::from(!live(c)));
                    live(c)
                })
            };
            let mut seq = 0u32;
            for step in 0..6000u32 {
                if rnd(3) == 0 {
                    let b = std::iter::from_fn(|| heap.pop())
                        .map(|Reverse((f, t, _, c))| (f, t, c))
                        .find(|&(_, _, c)| live(c));
                    assert_eq!(pop(&mut q), b, "back {back} step {step}");
                } else {
                    seq += 1;
                    let (f, tie) = (rnd(5) + 10, rnd(40) * 4099);
                    q.push(f, tie, seq, seq);
                    heap.push(Reverse((f, tie, seq, seq)));
                }
            }
            while let Some(Reverse((f, t, _, c))) = heap.pop() {
                if live(c) {
                    assert_eq!(pop(&mut q), Some((f, t, c)));
                }
            }
            assert_eq!(pop(&mut q), None);
            let dead_in = (1..=seq).filter(|&c| !live(c)).count() as u32;
            assert!(
                dead_out.get() < dead_in,
                "back {back}: {} of {dead_in} dead entries popped, the sorts dropped too few",
                dead_out.get()
            );
            assert!(q.is_empty());
        }
    }

    /// [`keyed_sorted_groups_keep_the_order`] for one layout of the keyed groups.
    fn keyed_order_with(back: bool) {
        const SPREAD: u64 = 4099;
        let mut q = keyed_queue(back);
        let mut heap = BinaryHeap::new();
        let mut rnd = crate::search::xorshift(99);
        let mut seq = 0u32;
        let mut tie_of_last = 1000u64;
        for step in 0..20000u32 {
            if rnd(2) == 0 {
                let a = q.pop();
                let b = heap.pop().map(|Reverse((f, t, _, c))| (f, t, c));
                assert_eq!(a, b, "back {back} step {step}");
                if let Some((_, t, _)) = a {
                    tie_of_last = t / SPREAD;
                }
            } else {
                let f = rnd(6) + 10;
                // Before the last popped (high-g's pushes), equal, after (low-g's), or
                // anywhere.
                let tie = match rnd(4) {
                    0 => tie_of_last.saturating_sub(1 + rnd(3)),
                    1 => tie_of_last,
                    2 => tie_of_last + 1 + rnd(3),
                    _ => rnd(1000),
                };
                // Spread over the bits, so that keys differ both above and below the
                // 16 bits the keyed sort leaves out of its first pass.
                let tie = tie * SPREAD;
                seq += 1;
                q.push(f, tie, seq, seq);
                heap.push(Reverse((f, tie, seq, seq)));
            }
        }
        while let Some(Reverse((f, t, _, c))) = heap.pop() {
            assert_eq!(q.pop(), Some((f, t, c)));
        }
    }
}
