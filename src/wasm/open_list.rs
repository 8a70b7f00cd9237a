//! `Search.openList(limit)`: the live OPEN list of the core
//! ([`StepSearch::open_list`](crate::search::StepSearch::open_list)) as a plain JS object.

use wasm_bindgen::prelude::*;

use super::{args, convert, js_err, Search};

#[wasm_bindgen(typescript_custom_section)]
const TS_OPEN_LIST: &'static str = r#"
/** One cell of OPEN (or of the deferred queue), as the planner will take it. */
export interface OpenListEntry {
  /** Cell id (y·width + x) and position. */
  cell: number; x: number; y: number;
  /** G: cost from the start so far. H: base estimate (with CP-A*'s cross term), no cosine
   *  term. h1: H₁ = H − ω·cos θ, what the planner adds to G (= h when ω = 0; 0 for BFS).
   *  F = G + H₁ (G for BFS). cos: cos θ of Eq. (6). */
  g: number; h: number; h1: number; f: number; cos: number;
  /** Second key among equal F: G for 'high-g' (larger first) and 'low-g' (smaller
   *  first); null for 'fifo', 'lifo' and BFS (arrival decides). */
  tieKey: number | null;
  /** Position among the cells sharing F and tie key (0 is taken first), and how many
   *  share them (1: the values alone decide). */
  tieRank: number; tied: number;
}
/** OPEN in the planner's pop order: entries[0] is the next cell expanded (when the next
 *  event is an expansion). */
export interface OpenList {
  /** 'f': lowest F first, then the tie-break; 'arrival': first in, first out (BFS). */
  order: 'f' | 'arrival';
  tie: 'fifo' | 'lifo' | 'high-g' | 'low-g';
  /** Cells in OPEN now; `entries` holds the first `limit` of them. */
  open: number;
  entries: OpenListEntry[];
  /** Cells in the deferred queue now, and the first of them in release order. */
  waiting: number;
  deferred: OpenListEntry[];
}
"#;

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
