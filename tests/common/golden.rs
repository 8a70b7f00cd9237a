//! The golden event record shared by `tests/golden.rs` (native: writes and checks it)
//! and `tests/wasm.rs` (wasm: replays it through the JS façade).
//!
//! Events are written as text lines with Rust's shortest round-trip float format, so the
//! comparison is exact without trusting a JSON float parser.

use cosine_astar::search::Event;

/// The record, relative to the crate root.
pub const PATH: &str = "tests/golden/wasm_events.json";
/// The random map of the record: 16×16, 30 % blocked, seed 288, start and goal kept
/// free. Start and goal lie on a nearly horizontal line, so the cosine filter has cells
/// to reject: on this map the strict filter loses the only ways through (the search
/// ends "exhausted") and the deferred one needs released cells.
pub const WIDTH: u32 = 16;
/// See [`WIDTH`].
pub const HEIGHT: u32 = 16;
/// See [`WIDTH`].
pub const RATE: f64 = 0.3;
/// See [`WIDTH`].
pub const SEED: u64 = 288;
/// Start and goal (x, y).
pub const START: (u32, u32) = (1, 7);
/// See [`START`].
pub const GOAL: (u32, u32) = (14, 8);

/// One run per entry: the options object as the page would pass it (JSON text).
pub const CASES: &[&str] = &[
    r#"{"algorithm":"bfs"}"#,
    r#"{"algorithm":"dijkstra","neighborhood":8}"#,
    r#"{"algorithm":"astar"}"#,
    r#"{"algorithm":"astar","neighborhood":8,"tie":"lifo"}"#,
    r#"{"algorithm":"cp-astar","tie":"high-g"}"#,
    r#"{"algorithm":"improved"}"#,
    r#"{"algorithm":"improved","filter":"deferred","omega":2,"tie":"low-g"}"#,
    r#"{"algorithm":"improved","neighborhood":8,"heuristic":"euclidean","cosine":false,"minCos":0.2}"#,
    r#"{"algorithm":"aco","aco":{"ants":3,"iterations":2,"seed":5}}"#,
];

/// One event as a line of the record.
pub fn event_line(e: &Event) -> String {
    match *e {
        Event::Open {
            cell,
            parent,
            g,
            h,
            f,
        } => {
            let parent = parent.map_or_else(|| "-".to_string(), |p| p.to_string());
            format!("open {cell} parent={parent} g={g} h={h} f={f}")
        }
        Event::Expand { cell, g, h, f } => format!("expand {cell} g={g} h={h} f={f}"),
        Event::Update {
            cell,
            parent,
            g,
            h,
            f,
        } => format!("update {cell} parent={parent} g={g} h={h} f={f}"),
        Event::Filter { cell, cos } => format!("filter {cell} cos={cos}"),
        Event::Release { cell, g, f } => format!("release {cell} g={g} f={f}"),
        Event::Found { length, cells } => format!("found length={length} cells={cells}"),
        Event::Exhausted => "exhausted".to_string(),
        Event::AntMove { ant, cell } => format!("ant-move {ant} {cell}"),
        Event::AntDone { ant, length } => format!("ant-done {ant} length={length:?}"),
        Event::Iteration { index, best } => format!("iteration {index} best={best:?}"),
    }
}

/// A path as one line of cell ids.
pub fn path_line(path: &[u32]) -> String {
    path.iter()
        .map(|c| c.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}
