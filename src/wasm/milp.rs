//! The MILP planner's model and solver state on `Search` (`search.milp()`).
//!
//! A `Search` with `algorithm: 'milp'` solves the paper's exact model (§III-B) on its
//! first step or `run()`; this adds what only that planner has: the model size (known
//! as soon as the search is made, before solving), the solver status and statistics, as
//! the core's [`MilpSummary`](crate::milp::MilpSummary) (the CLI prints the same keys).

use wasm_bindgen::prelude::*;

use super::{convert, Search};

#[wasm_bindgen]
impl Search {
    /// For a MILP search: `{ variables, constraints, status: 'solving' | 'optimal' |
    /// 'infeasible' | 'failed', message, lpIterations, nodes, solveMs, objective,
    /// offPathMoves }` (the model size is there before solving); null for the other
    /// planners.
    #[wasm_bindgen(unchecked_return_type = "MilpInfo | null")]
    pub fn milp(&self) -> Result<JsValue, JsError> {
        match self.session.search().as_milp() {
            Some(milp) => convert::to_js(&milp.summary()),
            None => Ok(JsValue::NULL),
        }
    }
}
