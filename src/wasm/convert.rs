//! Every value that crosses the JS ↔ Rust boundary, both ways, goes through serde here.
//!
//! **Out:** a result is serialized with `serde_json` and handed to `JSON.parse`: one
//! crossing per result, where building the object property by property from wasm costs
//! several crossings per field (a 160-cell path as `[[x, y], …]` would take over 600).
//! Rust prints every finite `f64` in its shortest round-trip form, so `JSON.parse` gets
//! back exactly the same double; NaN and ±∞, which JSON cannot hold, become `null`.
//!
//! **In:** an options or configuration object is read as JSON data and deserialized with
//! the types' own `deny_unknown_fields`, every error naming its key: `read`
//! ([`read_in_js`], one call into JavaScript, or [`JsReader`] where `new Function` is
//! refused; [`from_value`], [`options_from_js`]).
//!
//! The result types below derive [`Tsify`], which writes their TypeScript declarations
//! into the `.d.ts`: the types the page sees are generated from these, not restated.

mod read;

use serde::Serialize;
use tsify_next::Tsify;
use wasm_bindgen::prelude::*;

pub use read::{from_value, options_from_js, read_in_js, JsReader};

use crate::error::{Error, Result};
use crate::grid::Point;
use crate::search::{CellInfo, CellState, Counters, Outcome, StepSearch};

/// Serializes `value` to JSON text, as it will cross to JavaScript.
///
/// ```
/// use cosine_astar::search::Event;
/// let text = cosine_astar::wasm::convert::to_json(&Event::Filter { cell: 3, cos: 0.25 }).unwrap();
/// assert_eq!(text, r#"{"kind":"filter","cell":3,"cos":0.25}"#);
/// ```
pub fn to_json<T: Serialize>(value: &T) -> Result<String> {
    serde_json::to_string(value)
        .map_err(|e| Error::Parameter(format!("cannot write the result as JSON: {e}")))
}

/// `value` as a JS value: JSON text from [`to_json`], parsed by `JSON.parse`. Errors are
/// thrown, never turned into `null`.
pub fn to_js<T: Serialize>(value: &T) -> std::result::Result<JsValue, JsError> {
    let text = to_json(value).map_err(super::js_err)?;
    js_sys::JSON::parse(&text).map_err(|e| {
        JsError::new(&format!(
            "cannot read the result back in JavaScript: {}",
            js_message(&e)
        ))
    })
}

/// The message of a thrown JS value.
pub fn js_message(e: &JsValue) -> String {
    use wasm_bindgen::JsCast;
    match e.dyn_ref::<js_sys::Error>() {
        Some(e) => String::from(e.message()),
        None => e.as_string().unwrap_or_else(|| format!("{e:?}")),
    }
}

/// A JS value as a message shows it: strings quoted, numbers as JS prints them, objects by
/// their kind.
pub fn js_shown(v: &JsValue) -> String {
    if let Some(s) = v.as_string() {
        let short: String = s.chars().take(40).collect();
        return format!("{short:?}");
    }
    if let Some(x) = v.as_f64() {
        return if x.is_nan() {
            "NaN".into()
        } else {
            format!("{x}")
        };
    }
    if v.is_undefined() {
        return "undefined".into();
    }
    if v.is_null() {
        return "null".into();
    }
    if js_sys::Array::is_array(v) {
        return "an array".into();
    }
    format!(
        "a value of type {}",
        v.js_typeof().as_string().unwrap_or_default()
    )
}

#[wasm_bindgen(typescript_custom_section)]
const TS_ALIASES: &'static str = r#"
/** The options of `new Search(…)`: the core's PlannerOptions; missing keys take defaults. */
export type SearchOptions = PlannerOptions;
/** One event of a search (the core's Event); which fields it has depends on `kind`. */
export type SearchEvent = Event;
/** The name of a cell state; the byte in `states()` is its index in this list. */
export type CellStateName = CellState;
/** What `search.milp()` gives: the core's MilpSummary. */
export type MilpInfo = MilpSummary;
/** One cell of OPEN in `search.openList()`: the core's OpenEntry. */
export type OpenListEntry = OpenEntry;
"#;

/// The counters of a search as JavaScript sees them (`search.counters()`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct SearchCounters {
    /// Events produced so far.
    pub events: u64,
    /// Cells moved to CLOSED.
    pub expanded: u64,
    /// Cells put into OPEN for the first time (the start not counted).
    pub opened: u64,
    /// Cheaper g found for a cell already reached.
    pub updated: u64,
    /// Cells rejected by the cosine filter.
    pub filtered: u64,
    /// Deferred cells handed back to OPEN.
    pub released: u64,
    /// Cells in OPEN now.
    pub open_size: u64,
    /// The largest OPEN seen.
    pub max_open: u64,
    /// The path cost once found.
    pub path_length: Option<f64>,
    /// Whether the search has ended.
    pub finished: bool,
    /// Null while running, then whether a path was found.
    pub found: Option<bool>,
}

impl SearchCounters {
    /// The counters `c` of `search`, with its length and whether it has ended.
    pub fn of(c: &Counters, search: &dyn StepSearch) -> Self {
        let finished = search.is_finished();
        SearchCounters {
            events: c.events,
            expanded: c.expanded,
            opened: c.opened,
            updated: c.updated,
            filtered: c.filtered,
            released: c.released,
            open_size: c.open_size,
            max_open: c.max_open,
            path_length: search.length(),
            finished,
            found: finished.then(|| search.length().is_some()),
        }
    }
}

/// What `search.run()` returns.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct RunResult {
    /// Whether a path was found.
    pub found: bool,
    /// Its cost, when found.
    pub length: Option<f64>,
    /// The path from start to goal as `[x, y]` pairs (empty when not found).
    pub path: Vec<[u32; 2]>,
    /// The final counters.
    pub counters: SearchCounters,
    /// Time of the run inside wasm, by `performance.now()`, in µs.
    pub micros: f64,
    /// Whether this planner is guaranteed to return a shortest path on this grid
    /// (`search.admissibility()` says why, and what would be).
    pub admissible: bool,
}

impl RunResult {
    /// The result of `outcome`, reached by `search` in `micros` µs; `admissible` as
    /// [`crate::admissible::admissibility`] decided it.
    pub fn of(outcome: &Outcome, search: &dyn StepSearch, micros: f64, admissible: bool) -> Self {
        RunResult {
            admissible,
            found: outcome.found,
            length: outcome.length,
            path: outcome.path.iter().map(|p| [p.x, p.y]).collect(),
            counters: SearchCounters::of(&outcome.counters, search),
            micros,
        }
    }
}

/// What `search.inspect(x, y)` returns: everything known about one cell now.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct CellInspection {
    /// Column.
    pub x: u32,
    /// Row.
    pub y: u32,
    /// Its state now.
    pub state: CellState,
    /// Cost from the start, once reached.
    pub g: Option<f64>,
    /// The base heuristic H (without the cosine term).
    pub h: f64,
    /// cos θ of the paper's Eq. (6) (1 at the goal).
    pub cos: f64,
    /// ω·cos θ as subtracted from H by improved A\* (0 for other planners).
    pub cos_term: f64,
    /// The priority used by this planner, once reached.
    pub f: Option<f64>,
    /// The cell it was reached from, as `[x, y]`.
    pub parent: Option<[u32; 2]>,
}

impl From<&CellInfo> for CellInspection {
    fn from(info: &CellInfo) -> Self {
        CellInspection {
            x: info.point.x,
            y: info.point.y,
            state: info.state,
            g: info.g,
            h: info.h,
            cos: info.cos,
            cos_term: info.cos_term,
            f: info.f,
            parent: info.parent.map(|p: Point| [p.x, p.y]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_serialize_to_the_shapes_the_page_reads() {
        let c = SearchCounters {
            events: 1,
            expanded: 2,
            opened: 3,
            updated: 4,
            filtered: 5,
            released: 6,
            open_size: 7,
            max_open: 8,
            path_length: None,
            finished: false,
            found: None,
        };
        assert_eq!(
            to_json(&c).unwrap(),
            r#"{"events":1,"expanded":2,"opened":3,"updated":4,"filtered":5,"released":6,"openSize":7,"maxOpen":8,"pathLength":null,"finished":false,"found":null}"#
        );
        let cell = CellInspection {
            x: 1,
            y: 2,
            state: CellState::Open,
            g: Some(1.5),
            h: 3.0,
            cos: f64::NAN,
            cos_term: 0.0,
            f: None,
            parent: Some([0, 2]),
        };
        assert_eq!(
            to_json(&cell).unwrap(),
            r#"{"x":1,"y":2,"state":"open","g":1.5,"h":3.0,"cos":null,"cosTerm":0.0,"f":null,"parent":[0,2]}"#
        );
    }
}
