//! [`BestFirst::step_into`]: one event for a caller that keeps only the last event (the
//! wasm `Search.stepOne()` through `Session::step_lazy`), written straight into its slot.

use super::{BestFirst, Phase};
use crate::search::Event;

/// What [`BestFirst::step_into`] did; its event is in the slot it was given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stepped {
    /// An `open` event of this cell.
    Open(u32),
    /// An `update` event of this cell.
    Update(u32),
    /// An `expand` event of this cell.
    Expand(u32),
    /// Another event (from the general step).
    Other,
    /// No event: the search had ended.
    Nothing,
}

impl BestFirst {
    /// `Iterator::next` for a caller that keeps the last event in `last`: does the next
    /// event, writes it into `last` (left alone when there is none) and tells its kind and
    /// cell without `last` having to be read back. The same transitions and counters as
    /// `next()`; on the integer-F queues without filter (the configurations of
    /// `step_int4`) a neighbour's visit and a pop build their event in `last` directly,
    /// where `next()`'s would be copied from the stack (wasm reads the copy in 8-byte
    /// words from 4-byte stores, which stalls).
    #[inline(always)]
    pub fn step_into(&mut self, last: &mut Option<Event>) -> Stepped {
        if self.int4() {
            if self.phase == Phase::Neighbors {
                let v = self.int4_visit_raw();
                self.frame.counters.events += 1;
                *last = Some(v.event());
                return if v.opened {
                    Stepped::Open(v.cell)
                } else {
                    Stepped::Update(v.cell)
                };
            }
            if self.phase == Phase::Pop {
                let q = self.int4_pop_into(last);
                if q != u32::MAX {
                    return Stepped::Expand(q);
                }
                // OPEN is empty: `next()` ends the search (its pop finds nothing either).
            }
        }
        self.step_into_general(last)
    }

    /// [`step_into`](Self::step_into) through `next()`: every event the fast path does not
    /// do (the start, the end, the other configurations). Out of line, so that the hot
    /// path stays a small function for the JIT.
    #[inline(never)]
    fn step_into_general(&mut self, last: &mut Option<Event>) -> Stepped {
        match self.next() {
            Some(e) => {
                *last = Some(e);
                Stepped::Other
            }
            None => Stepped::Nothing,
        }
    }

    /// The pop of [`step_into`](Self::step_into) (phase `Pop`, the integer-F path): the
    /// expansion, counted, its event written into `last`; returns the cell expanded, or
    /// `u32::MAX` with nothing written when OPEN is empty. Out of line, as `step_int4`.
    #[inline(never)]
    fn int4_pop_into(&mut self, last: &mut Option<Event>) -> u32 {
        match self.int4_expand() {
            Some(x) => {
                self.frame.counters.events += 1;
                *last = Some(x.event());
                x.cell
            }
            None => u32::MAX,
        }
    }
}
