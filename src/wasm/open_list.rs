//! `Search.openList(limit)`: the live OPEN list of the core
//! ([`StepSearch::open_list`](crate::search::StepSearch::open_list)) as a plain JS object;
//! its TypeScript types (`OpenList`, `OpenEntry` alias `OpenListEntry`, `OpenOrder`) are
//! generated from the core's types.

use wasm_bindgen::prelude::*;

use super::{args, convert, js_err, Search};
use crate::search::StepSearch;

#[wasm_bindgen]
impl Search {
    /// The cells in OPEN in the order the planner will take them (at most `limit`,
    /// default all) and the deferred queue; `null` for planners without an OPEN (ACO,
    /// MILP).
    #[wasm_bindgen(js_name = openList, unchecked_return_type = "OpenList | null")]
    pub fn open_list(&self, limit: Option<f64>) -> Result<JsValue, JsError> {
        let limit = match limit {
            Some(l) => args::count("open list limit", l).map_err(js_err)? as usize,
            None => usize::MAX,
        };
        let Some(list) = self.session.search().open_list(limit) else {
            return Ok(JsValue::NULL);
        };
        // One JSON text, like every result (a missing tie key is `null`).
        convert::to_js(&list)
    }
}
