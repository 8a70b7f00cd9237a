//! The MILP planner's model and solver state on `Search` (`search.milp()`).
//!
//! A `Search` with `algorithm: 'milp'` solves the paper's exact model (§III-B) on its
//! first step or `run()`; this adds what only that planner has: the model size (known
//! as soon as the search is made, before solving), the solver status and statistics.

use wasm_bindgen::prelude::*;

use super::Search;
use crate::milp::{Milp, Status};

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** The MILP planner's model size and solver state. */
export interface MilpInfo {
  variables: number; constraints: number;
  status: 'solving' | 'optimal' | 'infeasible' | 'failed'; message: string | null;
  lpIterations: number; nodes: number; solveMs: number; objective: number | null; offPathMoves: number;
}
"#;

/// The MILP state as JSON text: `{ variables, constraints, status, message,
/// lpIterations, nodes, solveMs, objective, offPathMoves }`.
///
/// ```
/// use cosine_astar::grid::{Grid, Neighborhood, Point};
/// use cosine_astar::milp::Milp;
/// use cosine_astar::search::StepSearch;
/// use cosine_astar::wasm::milp::milp_json;
/// let grid = Grid::new(3, 1).unwrap();
/// let mut milp = Milp::new(&grid, Point::new(0, 0), Point::new(2, 0), Neighborhood::Four).unwrap();
/// let before: serde_json::Value = serde_json::from_str(&milp_json(&milp)).unwrap();
/// assert_eq!((before["variables"].as_u64(), before["constraints"].as_u64()), (Some(4), Some(3)));
/// assert_eq!((before["status"].as_str(), before["objective"].is_null()), (Some("solving"), true));
/// milp.run_to_end();
/// let after: serde_json::Value = serde_json::from_str(&milp_json(&milp)).unwrap();
/// assert_eq!((after["status"].as_str(), after["objective"].as_f64()), (Some("optimal"), Some(2.0)));
/// ```
pub fn milp_json(milp: &Milp) -> String {
    let status = milp.status();
    let message = match status {
        Status::Failed(m) => Some(m.as_str()),
        _ => None,
    };
    let st = milp.stats();
    serde_json::json!({
        "variables": milp.model().variables(),
        "constraints": milp.model().constraints(),
        "status": status.name(),
        "message": message,
        "lpIterations": st.lp_iterations,
        "nodes": st.nodes,
        "solveMs": st.solve_ms,
        "objective": st.objective,
        "offPathMoves": st.off_path_moves,
    })
    .to_string()
}

#[wasm_bindgen]
impl Search {
    /// For a MILP search: `{ variables, constraints, status: 'solving' | 'optimal' |
    /// 'infeasible' | 'failed', message, lpIterations, nodes, solveMs, objective,
    /// offPathMoves }` (the model size is there before solving); null for the other
    /// planners.
    #[wasm_bindgen(unchecked_return_type = "MilpInfo | null")]
    pub fn milp(&self) -> JsValue {
        match self.session.search().as_milp() {
            Some(milp) => js_sys::JSON::parse(&milp_json(milp)).unwrap_or(JsValue::NULL),
            None => JsValue::NULL,
        }
    }
}
