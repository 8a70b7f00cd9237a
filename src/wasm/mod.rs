//! The WebAssembly façade (feature `wasm`): the step-wise planner as a JavaScript API.
//!
//! A thin `wasm-bindgen` layer over the core, which stays free of wasm types. JavaScript
//! sees the classes `Grid` ([`grid`]), `Search` and `StepChanges` ([`search`]),
//! `Experiment` ([`experiment`]) and the function `version()`; `docs/js-api.md` describes
//! them. Every value crossing the boundary goes through serde in [`convert`], and the
//! TypeScript types of the `.d.ts` are generated from the Rust types. Every bad input
//! becomes a thrown JS `Error` with the core's message; nothing here panics, and large
//! allocations are checked first ([`memory`]), so an instance stays usable after an
//! error. The logic that can run natively lives in [`session`], [`args`], [`convert`] and
//! [`paint`], which `cargo test` covers; the bindings only convert values.

pub mod args;
pub mod built;
pub mod catalog;
pub mod convert;
pub mod experiment;
pub mod grid;
pub mod memory;
pub mod milp;
mod open_list;
pub mod overlay;
pub mod paint;
pub mod search;
pub mod session;

use js_sys::{Array, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

use crate::error::Error;
use crate::grid::Point;

pub use grid::JsGrid;
pub use search::{EventKind, OptionsArg, Search, StepChanges, StepInfo};

/// Installs the panic hook once, when the module is instantiated.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version, e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

fn js_err(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

fn or_null<T: Into<JsValue>>(v: Option<T>) -> JsValue {
    v.map_or(JsValue::NULL, Into::into)
}

fn point_js(p: Point) -> JsValue {
    Array::of2(&p.x.into(), &p.y.into()).into()
}

fn point_arg(x: f64, y: f64, role: &str) -> Result<Point, Error> {
    // The name is written only for the message (every `new Search` passes here twice).
    let coord = |v: f64, axis: &str| {
        args::coord("", v).or_else(|_| args::coord(&format!("{role} {axis}"), v))
    };
    Ok(Point::new(coord(x, "x")?, coord(y, "y")?))
}

/// `performance.now()` in milliseconds, from the global object (a window, a worker or
/// Node all have one; `Date.now()` if not).
fn now_ms() -> f64 {
    thread_local! {
        static PERFORMANCE: Option<web_sys::Performance> = {
            Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
                .ok()
                .filter(|p| p.is_object())
                .map(JsCast::unchecked_into)
        };
    }
    PERFORMANCE.with(|p| p.as_ref().map_or_else(js_sys::Date::now, |p| p.now()))
}
