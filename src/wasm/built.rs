//! Results built in JavaScript from numbers in wasm memory: `run()`'s [`RunResult`] and
//! `counters()`'s [`SearchCounters`], without JSON.
//!
//! [`convert::to_js`](super::convert::to_js) hands a result over as JSON text for
//! `JSON.parse`: one crossing, but `JSON.parse` of a `run()` result with a 160-cell path
//! (about 1.5 KB) takes some 14 µs in V8, more than an 80×80 search in wasm takes with
//! lifo ties, because it builds every `[x, y]` pair through the generic parser. Here Rust
//! writes the numbers into a scratch buffer and calls a small JS function once, which
//! reads them through a typed-array view of wasm memory and builds the same object with
//! object and array literals (about 1 µs). The function is made once per thread with
//! `new Function` (the page has no Content-Security-Policy that forbids it; where one does,
//! the results take the JSON route) and re-takes its views when wasm memory has grown.
//!
//! The objects are exactly those of the JSON route: the same keys in the same order, the
//! same values (a `u64` counter becomes the double `JSON.parse` would read, a missing or
//! non-finite length `null`); `tests/wasm.rs` compares the two routes on every planner.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use super::convert::{to_js, RunResult, SearchCounters};
use crate::search::{Outcome, StepSearch};

/// The JS side: `new Function("memory", BUILDERS)` gives the two builders. Counters are
/// 11 doubles (`pathLength` NaN when absent, `found` −1 while running); a run result is 4
/// doubles (found, length or NaN, micros, admissible) then the counters, and the path as
/// `n` pairs of u32 (x, y).
const BUILDERS: &str = r#"
let f = new Float64Array(memory.buffer), u = new Uint32Array(memory.buffer);
const views = () => {
  if (f.buffer !== memory.buffer) { f = new Float64Array(memory.buffer); u = new Uint32Array(memory.buffer); }
};
const num = (x) => (Number.isFinite(x) ? x : null);
const counters = (i) => ({
  events: f[i], expanded: f[i + 1], opened: f[i + 2], updated: f[i + 3], filtered: f[i + 4],
  released: f[i + 5], openSize: f[i + 6], maxOpen: f[i + 7], pathLength: num(f[i + 8]),
  finished: f[i + 9] === 1, found: f[i + 10] < 0 ? null : f[i + 10] === 1,
});
return {
  counters(at) { views(); return counters(at >>> 3); },
  run(at, xy, n) {
    views();
    const i = at >>> 3, path = new Array(n);
    for (let k = 0, j = xy >>> 2; k < n; k++, j += 2) path[k] = [u[j], u[j + 1]];
    return { found: f[i] === 1, length: num(f[i + 1]), path, counters: counters(i + 4), micros: num(f[i + 2]), admissible: f[i + 3] === 1 };
  },
};
"#;

#[wasm_bindgen]
extern "C" {
    /// The global `Function` constructor, to make [`Builders`] once.
    #[wasm_bindgen(js_name = Function)]
    type Maker;
    #[wasm_bindgen(constructor, js_class = "Function", catch)]
    fn new(args: &str, body: &str) -> Result<Maker, JsValue>;
    #[wasm_bindgen(method, js_name = call, catch)]
    fn make(this: &Maker, this_arg: &JsValue, memory: &JsValue) -> Result<Builders, JsValue>;

    /// What [`BUILDERS`] returns.
    type Builders;
    #[wasm_bindgen(method, js_name = counters)]
    fn counters(this: &Builders, at: u32) -> JsValue;
    #[wasm_bindgen(method, js_name = run)]
    fn run(this: &Builders, at: u32, xy: u32, n: u32) -> JsValue;
}

thread_local! {
    /// None where `new Function` is refused (a Content-Security-Policy without
    /// `unsafe-eval`): results then take the JSON route.
    static BUILT: Option<Builders> = Maker::new("memory", BUILDERS)
        .and_then(|m| m.make(&JsValue::NULL, &wasm_bindgen::memory()))
        .ok();
    /// The numbers handed over, reused from call to call.
    static SCRATCH: RefCell<(Vec<f64>, Vec<u32>)> = const { RefCell::new((Vec::new(), Vec::new())) };
}

fn push_counters(head: &mut Vec<f64>, c: &SearchCounters) {
    let found = match c.found {
        None => -1.0,
        Some(f) => f64::from(u8::from(f)),
    };
    head.extend_from_slice(&[
        c.events as f64,
        c.expanded as f64,
        c.opened as f64,
        c.updated as f64,
        c.filtered as f64,
        c.released as f64,
        c.open_size as f64,
        c.max_open as f64,
        c.path_length.unwrap_or(f64::NAN),
        f64::from(u8::from(c.finished)),
        found,
    ]);
}

/// `c` as the plain object `counters()` returns (that of [`SearchCounters`]' JSON).
pub fn counters(c: &SearchCounters) -> Result<JsValue, JsError> {
    if !BUILT.with(Option::is_some) {
        return to_js(c);
    }
    Ok(SCRATCH.with(|s| {
        let (head, _) = &mut *s.borrow_mut();
        head.clear();
        push_counters(head, c);
        // No allocation between taking the address and the call, which only reads.
        let at = head.as_ptr() as u32;
        BUILT.with(|b| b.as_ref().map_or(JsValue::NULL, |b| b.counters(at)))
    }))
}

/// `r` as the plain object `run()` returns (that of [`RunResult`]'s JSON).
pub fn run_result(r: &RunResult) -> Result<JsValue, JsError> {
    run_parts(
        r,
        |xy| xy.extend(r.path.iter().flatten()),
        r.path.len(),
        || to_js(r),
    )
}

/// What [`run_result`] gives for `RunResult::of(outcome, search, micros, admissible)`,
/// the path written straight from the outcome's points (no `[x, y]` list in between).
pub fn run_outcome(
    outcome: &Outcome,
    search: &dyn StepSearch,
    micros: f64,
    admissible: bool,
) -> Result<JsValue, JsError> {
    // RunResult::of without the path (`tests/wasm.rs` compares the two routes).
    let r = RunResult {
        admissible,
        found: outcome.found,
        length: outcome.length,
        path: Vec::new(),
        counters: SearchCounters::of(&outcome.counters, search),
        micros,
    };
    run_parts(
        &r,
        |xy| xy.extend(outcome.path.iter().flat_map(|p| [p.x, p.y])),
        outcome.path.len(),
        || to_js(&RunResult::of(outcome, search, micros, admissible)),
    )
}

/// The run result of `r` (its path left aside), the path's `pairs` pairs written by
/// `path`; `json` where results take the JSON route.
fn run_parts(
    r: &RunResult,
    path: impl FnOnce(&mut Vec<u32>),
    pairs: usize,
    json: impl FnOnce() -> Result<JsValue, JsError>,
) -> Result<JsValue, JsError> {
    if !BUILT.with(Option::is_some) {
        return json();
    }
    Ok(SCRATCH.with(|s| {
        let (head, xy) = &mut *s.borrow_mut();
        head.clear();
        head.extend_from_slice(&[
            f64::from(u8::from(r.found)),
            r.length.unwrap_or(f64::NAN),
            r.micros,
            f64::from(u8::from(r.admissible)),
        ]);
        push_counters(head, &r.counters);
        xy.clear();
        path(xy);
        let (at, pairs_at) = (head.as_ptr() as u32, xy.as_ptr() as u32);
        BUILT.with(|b| {
            b.as_ref()
                .map_or(JsValue::NULL, |b| b.run(at, pairs_at, pairs as u32))
        })
    }))
}
