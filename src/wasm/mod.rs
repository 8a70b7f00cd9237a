//! The WebAssembly façade: the step-wise planner as a JavaScript API.
//!
//! A thin `wasm-bindgen` layer over the core, which stays free of wasm types. JavaScript
//! sees the classes `Grid`, `Search` and `StepChanges` and the function `version()`
//! (see `notes/WASM_API.md` and the README). Every bad input becomes a thrown JS `Error`
//! with the core's message; nothing here panics, so an instance stays usable after an
//! error. The logic that can run natively lives in [`session`], [`args`] and [`paint`],
//! which `cargo test` covers; the bindings below only convert values.

pub mod args;
pub mod experiment;
pub mod json;
pub mod milp;
mod open_list;
pub mod paint;
pub mod session;

use std::cell::RefCell;
use std::rc::Rc;

use js_sys::{Array, Object, Reflect, Uint32Array, Uint8Array, Uint8ClampedArray};
use wasm_bindgen::prelude::*;
use wasm_bindgen::{Clamped, JsCast};

use crate::error::Error;
use crate::grid::{Grid as CoreGrid, Point};
use crate::movingai;
use crate::planner::PlannerOptions;
use crate::search::{CellInfo, CellState, Counters, Event, StepSearch};
use json::JsonObject;
use session::{Session, StepRecord};

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** Planner options: the core's PlannerOptions in camelCase; missing fields take defaults. */
export interface SearchOptions {
  algorithm?: 'bfs' | 'dijkstra' | 'astar' | 'cp-astar' | 'improved' | 'aco' | 'milp';
  neighborhood?: 4 | 8;
  heuristic?: 'manhattan' | 'octile' | 'euclidean' | 'zero' | null;
  tie?: 'fifo' | 'lifo' | 'high-g' | 'low-g';
  omega?: number;
  minCos?: number;
  cosine?: boolean;
  filter?: 'off' | 'strict' | 'deferred';
  /** Ant colony parameters (algorithm 'aco' only). */
  aco?: {
    ants?: number; iterations?: number; alpha?: number; beta?: number;
    rho?: number; q?: number; tau0?: number; seed?: number | bigint;
  };
}
/** The name of a cell state; the byte in `states()` is its index in this list. */
export type CellStateName = 'free' | 'blocked' | 'open' | 'closed' | 'filtered' | 'path';
/** One event of a search; which fields are present depends on `kind`. */
export interface SearchEvent {
  kind: 'open' | 'expand' | 'update' | 'filter' | 'release' | 'found' | 'exhausted'
    | 'ant-move' | 'ant-done' | 'iteration';
  cell?: number; parent?: number | null; g?: number; h?: number; f?: number;
  cos?: number; length?: number | null; cells?: number;
  /** ACO: the ant (0-based within its iteration), the iteration, the best cost so far. */
  ant?: number; index?: number; best?: number | null;
}
export interface SearchCounters {
  events: number; expanded: number; opened: number; updated: number; filtered: number;
  released: number; openSize: number; maxOpen: number;
  pathLength: number | null; found: boolean | null; finished: boolean;
}
export interface RunResult {
  found: boolean; length: number | null; path: [number, number][];
  counters: SearchCounters; micros: number;
}
export interface CellInspection {
  x: number; y: number; state: CellStateName; g: number | null; h: number;
  cos: number; cosTerm: number; f: number | null; parent: [number, number] | null;
}
"#;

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

/// A JS string for a static name, made once: decoding a fresh string on every use
/// costs about a microsecond in Node, more than a search event.
fn name(s: &'static str) -> JsValue {
    thread_local! {
        static NAMES: RefCell<Vec<(&'static str, JsValue)>> = const { RefCell::new(Vec::new()) };
    }
    NAMES.with(|names| {
        let mut names = names.borrow_mut();
        if let Some((_, v)) = names.iter().find(|(n, _)| *n == s) {
            return v.clone();
        }
        let v = JsValue::from_str(s);
        names.push((s, v.clone()));
        v
    })
}

/// A plain JS object built field by field.
struct Obj(Object);

impl Obj {
    fn new() -> Obj {
        Obj(Object::new())
    }
    fn set(self, key: &'static str, value: impl Into<JsValue>) -> Obj {
        // Setting a property of a fresh plain object cannot throw.
        let _ = Reflect::set(&self.0, &name(key), &value.into());
        self
    }
    fn done(self) -> JsValue {
        self.0.into()
    }
}

fn or_null<T: Into<JsValue>>(v: Option<T>) -> JsValue {
    v.map_or(JsValue::NULL, Into::into)
}

fn point_js(p: Point) -> JsValue {
    Array::of2(&p.x.into(), &p.y.into()).into()
}

fn state_name(s: CellState) -> &'static str {
    match s {
        CellState::Free => "free",
        CellState::Blocked => "blocked",
        CellState::Open => "open",
        CellState::Closed => "closed",
        CellState::Filtered => "filtered",
        CellState::Path => "path",
    }
}

/// Parses JSON text that this module wrote (so always valid) into a JS value.
fn parse(json: &str) -> JsValue {
    js_sys::JSON::parse(json).unwrap_or(JsValue::NULL)
}

fn event_json(e: &Event) -> String {
    let mut o = JsonObject::new();
    o.text("kind", e.kind());
    let id = |c: u32| f64::from(c);
    match *e {
        Event::Expand { cell, g, h, f } => {
            o.num("cell", id(cell)).num("g", g).num("h", h).num("f", f)
        }
        Event::Open {
            cell,
            parent,
            g,
            h,
            f,
        } => o
            .num("cell", id(cell))
            .opt_num("parent", parent.map(id))
            .num("g", g)
            .num("h", h)
            .num("f", f),
        Event::Update {
            cell,
            parent,
            g,
            h,
            f,
        } => o
            .num("cell", id(cell))
            .num("parent", id(parent))
            .num("g", g)
            .num("h", h)
            .num("f", f),
        Event::Filter { cell, cos } => o.num("cell", id(cell)).num("cos", cos),
        Event::Release { cell, g, f } => o.num("cell", id(cell)).num("g", g).num("f", f),
        Event::Found { length, cells } => o.num("length", length).num("cells", id(cells)),
        Event::Exhausted => &mut o,
        Event::AntMove { ant, cell } => o.num("ant", id(ant)).num("cell", id(cell)),
        Event::AntDone { ant, length } => o.num("ant", id(ant)).opt_num("length", length),
        Event::Iteration { index, best } => o.num("index", id(index)).opt_num("best", best),
    };
    o.finish()
}

fn counters_json(c: &Counters, search: &dyn StepSearch) -> String {
    let finished = search.is_finished();
    let mut o = JsonObject::new();
    o.num("events", c.events as f64)
        .num("expanded", c.expanded as f64)
        .num("opened", c.opened as f64)
        .num("updated", c.updated as f64)
        .num("filtered", c.filtered as f64)
        .num("released", c.released as f64)
        .num("openSize", c.open_size as f64)
        .num("maxOpen", c.max_open as f64)
        .opt_num("pathLength", search.length())
        .flag("finished", finished);
    if finished {
        o.flag("found", search.length().is_some());
    } else {
        o.raw("found", "null");
    }
    o.finish()
}

fn cell_json(info: &CellInfo) -> String {
    let mut o = JsonObject::new();
    o.num("x", f64::from(info.point.x))
        .num("y", f64::from(info.point.y))
        .text("state", state_name(info.state))
        .opt_num("g", info.g)
        .num("h", info.h)
        .num("cos", info.cos)
        .num("cosTerm", info.cos_term)
        .opt_num("f", info.f);
    match info.parent {
        Some(p) => o.raw("parent", &format!("[{},{}]", p.x, p.y)),
        None => o.raw("parent", "null"),
    };
    o.finish()
}

/// `performance.now()` in milliseconds, from the global object (a window, a worker or
/// Node all have one; `Date.now()` if not).
fn now_ms() -> f64 {
    thread_local! {
        static PERFORMANCE: Option<web_sys::Performance> = {
            Reflect::get(&js_sys::global(), &name("performance"))
                .ok()
                .filter(|p| p.is_object())
                .map(JsCast::unchecked_into)
        };
    }
    PERFORMANCE.with(|p| p.as_ref().map_or_else(js_sys::Date::now, |p| p.now()))
}

/// A seed as a JS number (an integer up to 2⁵³) or a BigInt (up to 2⁶⁴ − 1).
fn seed_arg(seed: &JsValue) -> Result<u64, Error> {
    if seed.is_bigint() {
        u64::try_from(seed.clone()).map_err(|_| {
            Error::Parameter("seed must be a BigInt in 0..2^64 (or an integer number)".into())
        })
    } else {
        args::seed(seed.as_f64().unwrap_or(f64::NAN))
    }
}

fn options_arg(options: &JsValue) -> Result<PlannerOptions, Error> {
    if options.is_undefined() || options.is_null() {
        return Ok(PlannerOptions::default());
    }
    if !options.is_object() || Array::is_array(options) {
        return Err(Error::Parameter(
            "options must be an object such as { algorithm: 'astar', neighborhood: 4 }".into(),
        ));
    }
    check_option_names(options)?;
    serde_wasm_bindgen::from_value(options.clone()).map_err(|e| {
        let msg = e.to_string();
        Error::Parameter(format!(
            "bad search options: {}",
            msg.strip_prefix("Error: ").unwrap_or(&msg)
        ))
    })
}

/// serde-wasm-bindgen reads only the fields it knows, so `deny_unknown_fields` never
/// fires for JS objects: compare the keys, nested records included, with those of the
/// default options (read once).
fn check_option_names(options: &JsValue) -> Result<(), Error> {
    thread_local! {
        static NAMES: OptionNames =
            OptionNames::of(&to_js(&PlannerOptions::default()).unwrap_or(JsValue::NULL));
    }
    NAMES.with(|names| names.check(options, ""))
}

/// The field names of an options record and of the records nested in it.
struct OptionNames {
    names: Vec<String>,
    nested: Vec<(String, OptionNames)>,
}

impl OptionNames {
    fn of(known: &JsValue) -> OptionNames {
        let mut out = OptionNames {
            names: Vec::new(),
            nested: Vec::new(),
        };
        if !known.is_object() {
            return out;
        }
        for key in Object::keys(known.unchecked_ref::<Object>()).iter() {
            let Some(key) = key.as_string() else { continue };
            let value = Reflect::get(known, &JsValue::from_str(&key)).unwrap_or(JsValue::NULL);
            if value.is_object() && !Array::is_array(&value) {
                out.nested.push((key.clone(), OptionNames::of(&value)));
            }
            out.names.push(key);
        }
        out
    }

    fn check(&self, given: &JsValue, prefix: &str) -> Result<(), Error> {
        for key in Object::keys(given.unchecked_ref::<Object>()).iter() {
            let key = key.as_string().unwrap_or_default();
            if !self.names.contains(&key) {
                let of = if prefix.is_empty() {
                    String::new()
                } else {
                    format!(" of `{}`", prefix.trim_end_matches('.'))
                };
                return Err(Error::Parameter(format!(
                    "unknown search option `{prefix}{key}`; the options{of} are {}",
                    self.names.join(", ")
                )));
            }
            if let Some((_, sub)) = self.nested.iter().find(|(k, _)| *k == key) {
                let value = Reflect::get(given, &JsValue::from_str(&key)).unwrap_or(JsValue::NULL);
                if value.is_object() && !Array::is_array(&value) {
                    sub.check(&value, &format!("{prefix}{key}."))?;
                }
            }
        }
        Ok(())
    }
}

/// Serializes with `None` as `null` (not `undefined`).
fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, serde_wasm_bindgen::Error> {
    value.serialize(&serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true))
}

fn point_arg(x: f64, y: f64, role: &str) -> Result<Point, Error> {
    Ok(Point::new(
        args::coord(&format!("{role} x"), x)?,
        args::coord(&format!("{role} y"), y)?,
    ))
}

/// A grid of free and blocked cells (JS class `Grid`).
#[wasm_bindgen(js_name = Grid)]
#[derive(Debug, Clone)]
pub struct JsGrid {
    inner: CoreGrid,
}

#[wasm_bindgen(js_class = Grid)]
impl JsGrid {
    /// An all-free grid; both sides in 1..=4096.
    pub fn empty(width: f64, height: f64) -> Result<JsGrid, JsError> {
        let (w, h) = (
            args::side("width", width).map_err(js_err)?,
            args::side("height", height).map_err(js_err)?,
        );
        Ok(JsGrid {
            inner: CoreGrid::new(w, h).map_err(js_err)?,
        })
    }

    /// A seeded random map with exactly round(rate·cells) blocked cells, start and goal
    /// kept free; the same cells as the native build for the same arguments.
    #[allow(clippy::too_many_arguments)]
    pub fn random(
        width: f64,
        height: f64,
        rate: f64,
        #[wasm_bindgen(unchecked_param_type = "number | bigint")] seed: JsValue,
        sx: f64,
        sy: f64,
        gx: f64,
        gy: f64,
    ) -> Result<JsGrid, JsError> {
        let w = args::side("width", width).map_err(js_err)?;
        let h = args::side("height", height).map_err(js_err)?;
        let rate = args::finite("obstacle rate", rate).map_err(js_err)?;
        let seed = seed_arg(&seed).map_err(js_err)?;
        let start = point_arg(sx, sy, "start").map_err(js_err)?;
        let goal = point_arg(gx, gy, "goal").map_err(js_err)?;
        let inner = CoreGrid::random(w, h, rate, seed, &[start, goal]).map_err(js_err)?;
        Ok(JsGrid { inner })
    }

    /// Parses Moving AI `.map` text; malformed text throws `"line N: ..."`.
    #[wasm_bindgen(js_name = fromMap)]
    pub fn from_map(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<JsGrid, JsError> {
        let text = text
            .as_string()
            .ok_or_else(|| JsError::new("map text must be a string"))?;
        Ok(JsGrid {
            inner: movingai::parse_map(&text).map_err(js_err)?,
        })
    }

    /// The grid as Moving AI `.map` text.
    #[wasm_bindgen(js_name = toMap)]
    pub fn to_map(&self) -> String {
        movingai::write_map(&self.inner)
    }

    /// Number of columns.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.inner.width()
    }

    /// Number of rows.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.inner.height()
    }

    /// Whether the cell at (x, y) is blocked; throws if it lies outside.
    #[wasm_bindgen(js_name = isBlocked)]
    pub fn is_blocked(&self, x: f64, y: f64) -> Result<bool, JsError> {
        let id = self.cell(x, y)?;
        Ok(self.inner.is_blocked(id))
    }

    /// Blocks or frees the cell at (x, y); throws if it lies outside.
    #[wasm_bindgen(js_name = setBlocked)]
    pub fn set_blocked(&mut self, x: f64, y: f64, blocked: bool) -> Result<(), JsError> {
        let id = self.cell(x, y)?;
        self.inner
            .set_blocked(self.inner.point(id), blocked)
            .map_err(js_err)
    }

    /// An independent copy.
    #[wasm_bindgen(js_name = clone)]
    pub fn duplicate(&self) -> JsGrid {
        self.clone()
    }

    /// Number of blocked cells.
    #[wasm_bindgen(js_name = blockedCount)]
    pub fn blocked_count(&self) -> u32 {
        self.inner.blocked_count() as u32
    }
}

impl JsGrid {
    /// The core grid.
    pub fn core(&self) -> &CoreGrid {
        &self.inner
    }

    fn cell(&self, x: f64, y: f64) -> Result<u32, JsError> {
        let p = point_arg(x, y, "cell").map_err(js_err)?;
        self.inner.checked_id(p).map_err(js_err)
    }
}

/// What the last `step()` changed (JS class `StepChanges`).
///
/// `step()` returns the same object every time, refreshed in place, so stepping
/// allocates nothing: read what you need before the next `step`, `seek`, `reset` or
/// `run`. The arrays are fresh copies made when read; `toJSON()` gives a plain snapshot.
#[wasm_bindgen]
pub struct StepChanges {
    record: Rc<RefCell<StepRecord>>,
}

#[wasm_bindgen]
impl StepChanges {
    /// Events done by the last call.
    #[wasm_bindgen(getter)]
    pub fn events(&self) -> u32 {
        self.record.borrow().events
    }

    /// The cell expanded most recently in the search (null before the first expansion).
    #[wasm_bindgen(getter, unchecked_return_type = "number | null")]
    pub fn current(&self) -> JsValue {
        or_null(self.record.borrow().current)
    }

    /// Cells that entered OPEN.
    #[wasm_bindgen(getter)]
    pub fn opened(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow().opened[..])
    }

    /// Cells that entered CLOSED.
    #[wasm_bindgen(getter)]
    pub fn closed(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow().closed[..])
    }

    /// Cells rejected by the cosine filter.
    #[wasm_bindgen(getter)]
    pub fn filtered(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow().filtered[..])
    }

    /// Cells that got a cheaper g.
    #[wasm_bindgen(getter)]
    pub fn updated(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow().updated[..])
    }

    /// Cells handed back to OPEN by the deferred queue.
    #[wasm_bindgen(getter)]
    pub fn released(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow().released[..])
    }

    /// The last event of the search so far (null before the first).
    #[wasm_bindgen(getter, unchecked_return_type = "SearchEvent | null")]
    pub fn last(&self) -> JsValue {
        match self.record.borrow().last.as_ref() {
            Some(e) => parse(&event_json(e)),
            None => JsValue::NULL,
        }
    }

    /// Whether the search has ended.
    #[wasm_bindgen(getter)]
    pub fn finished(&self) -> bool {
        self.record.borrow().finished
    }

    /// Null while running, then whether a path was found.
    #[wasm_bindgen(getter, unchecked_return_type = "boolean | null")]
    pub fn found(&self) -> JsValue {
        or_null(self.record.borrow().found)
    }

    /// A plain-object snapshot of every field, cell lists as plain arrays (also what
    /// `JSON.stringify` uses).
    #[wasm_bindgen(js_name = toJSON)]
    pub fn to_json(&self) -> JsValue {
        Obj::new()
            .set("events", self.events())
            .set("current", self.current())
            .set("opened", Array::from(&self.opened()))
            .set("closed", Array::from(&self.closed()))
            .set("filtered", Array::from(&self.filtered()))
            .set("updated", Array::from(&self.updated()))
            .set("released", Array::from(&self.released()))
            .set("last", self.last())
            .set("finished", self.finished())
            .set("found", self.found())
            .done()
    }
}

/// A step-wise search over a copy of a grid (JS class `Search`).
#[wasm_bindgen]
pub struct Search {
    session: Session,
    record: Rc<RefCell<StepRecord>>,
    changes: Option<JsValue>,
    rgba: Vec<u8>,
}

#[wasm_bindgen]
impl Search {
    /// A search from (sx, sy) to (gx, gy) on a copy of `grid`; `options` as the core's
    /// PlannerOptions in camelCase (missing fields take defaults, unknown ones throw).
    #[wasm_bindgen(constructor)]
    pub fn new(
        grid: &JsGrid,
        sx: f64,
        sy: f64,
        gx: f64,
        gy: f64,
        options: Option<OptionsArg>,
    ) -> Result<Search, JsError> {
        let start = point_arg(sx, sy, "start").map_err(js_err)?;
        let goal = point_arg(gx, gy, "goal").map_err(js_err)?;
        let options = options.map_or(JsValue::UNDEFINED, Into::into);
        let options = options_arg(&options).map_err(js_err)?;
        let session = Session::new(&grid.inner, start, goal, options).map_err(js_err)?;
        Ok(Search {
            session,
            record: Rc::default(),
            changes: None,
            rgba: Vec::new(),
        })
    }

    /// Does up to `n` events (default 1; fewer when the search ends) and returns what
    /// changed: this search's `StepChanges` object, refreshed in place.
    #[wasm_bindgen(unchecked_return_type = "StepChanges")]
    pub fn step(&mut self, n: Option<f64>) -> Result<JsValue, JsError> {
        let n = args::count("step count", n.unwrap_or(1.0)).map_err(js_err)?;
        self.session.step(n, &mut self.record.borrow_mut());
        Ok(self.changes())
    }

    /// Runs to the end and returns the result; `micros` is the time this call took
    /// inside wasm, by `performance.now()`.
    #[wasm_bindgen(unchecked_return_type = "RunResult")]
    pub fn run(&mut self) -> JsValue {
        let t0 = now_ms();
        let outcome = self.session.run(&mut self.record.borrow_mut());
        let micros = (now_ms() - t0) * 1000.0;
        let mut o = JsonObject::new();
        o.flag("found", outcome.found)
            .opt_num("length", outcome.length)
            .raw("path", &json::points(&outcome.path))
            .raw(
                "counters",
                &counters_json(&outcome.counters, self.session.search()),
            )
            .num("micros", micros);
        parse(&o.finish())
    }

    /// A zero-copy view of the per-cell state bytes (0 free, 1 blocked, 2 open,
    /// 3 closed, 4 filtered, 5 path), row by row. It is live: it shows each later step
    /// without being taken again, until wasm memory grows (the view then has length 0)
    /// or `reset`/`seek` back rebuilds the search (the view then shows stale memory).
    /// Taking it again is cheap: do so after any such call. Treat it as read-only.
    pub fn states(&self) -> Uint8Array {
        let states = self.session.search().states();
        // SAFETY: the view aliases `states`, which lives as long as this search's
        // current planner. Creating it allocates nothing in wasm, so the slice is valid
        // when the view is made; afterwards the view is only read by JS between calls,
        // while no Rust reference to the bytes is alive. Memory growth detaches the
        // view (length 0) instead of leaving it dangling; a rebuilt planner (reset,
        // seek back) leaves it pointing at freed bytes, which is why the docs tell
        // callers to re-take it after those calls.
        unsafe { Uint8Array::view(states) }
    }

    /// Everything known about the cell at (x, y) now.
    #[wasm_bindgen(unchecked_return_type = "CellInspection")]
    pub fn inspect(&self, x: f64, y: f64) -> Result<JsValue, JsError> {
        let p = point_arg(x, y, "cell").map_err(js_err)?;
        let info = self.session.inspect(p.x, p.y).map_err(js_err)?;
        Ok(parse(&cell_json(&info)))
    }

    /// The counters now.
    #[wasm_bindgen(unchecked_return_type = "SearchCounters")]
    pub fn counters(&self) -> JsValue {
        let search = self.session.search();
        parse(&counters_json(&search.counters(), search))
    }

    /// The path found, as cell ids from start to goal (empty until found).
    pub fn path(&self) -> Uint32Array {
        Uint32Array::from(self.session.search().path())
    }

    /// Number of events done so far.
    #[wasm_bindgen(getter, js_name = eventIndex)]
    pub fn event_index(&self) -> f64 {
        self.session.event_index() as f64
    }

    /// Back to before the first event, same grid and options.
    pub fn reset(&mut self) -> Result<(), JsError> {
        self.session
            .reset(&mut self.record.borrow_mut())
            .map_err(js_err)
    }

    /// The state after exactly `k` events (or the end if there are fewer); returns the
    /// event index reached. Going back replays from the start.
    pub fn seek(&mut self, k: f64) -> Result<f64, JsError> {
        let k = args::int_in("event index", k, 0, u32::MAX).map_err(js_err)?;
        let at = self
            .session
            .seek(u64::from(k), &mut self.record.borrow_mut())
            .map_err(js_err)?;
        Ok(at as f64)
    }

    /// Paints the cell states into `image` (an ImageData of the grid's size, or any
    /// `{ width, height, data: Uint8ClampedArray }`) and returns it; with no argument,
    /// returns `image()`.
    #[wasm_bindgen(unchecked_return_type = "ImageData")]
    pub fn paint(&mut self, image: Option<ImageArg>) -> Result<JsValue, JsError> {
        let Some(image) = image.map(JsValue::from) else {
            return self.image().map(Into::into);
        };
        let (w, h) = (self.session.grid().width(), self.session.grid().height());
        let get = |k: &str| Reflect::get(&image, &JsValue::from_str(k)).ok();
        let size = (
            get("width").and_then(|v| v.as_f64()),
            get("height").and_then(|v| v.as_f64()),
        );
        if size != (Some(f64::from(w)), Some(f64::from(h))) {
            return Err(JsError::new(&format!(
                "paint needs an ImageData of the grid's size {w}×{h}"
            )));
        }
        let data = get("data")
            .and_then(|d| d.dyn_into::<Uint8ClampedArray>().ok())
            .filter(|d| d.length() as usize == w as usize * h as usize * 4)
            .ok_or_else(|| {
                JsError::new("paint needs an ImageData whose data is a Uint8ClampedArray")
            })?;
        self.fill_rgba();
        data.copy_from(&self.rgba);
        Ok(image)
    }

    /// A new ImageData (1 px per cell) showing the cell states; browser only (throws
    /// where there is no ImageData, e.g. in Node). It is a view of this search's pixel
    /// buffer: put it on the canvas right away (`putImageData` copies it).
    pub fn image(&mut self) -> Result<web_sys::ImageData, JsError> {
        self.fill_rgba();
        let (w, h) = (self.session.grid().width(), self.session.grid().height());
        web_sys::ImageData::new_with_u8_clamped_array_and_sh(Clamped(&self.rgba), w, h).map_err(
            |e| {
                JsError::new(&format!(
                    "cannot make an ImageData here (browser only; use paint(imageData) elsewhere): {}",
                    e.dyn_ref::<js_sys::Error>()
                        .map_or_else(|| format!("{e:?}"), |e| String::from(e.message()))
                ))
            },
        )
    }

    /// One line naming the planner, its options and its tie-break.
    pub fn describe(&self) -> String {
        self.session.options().describe()
    }

    /// The options in effect, defaults filled in.
    #[wasm_bindgen(unchecked_return_type = "SearchOptions")]
    pub fn options(&self) -> Result<JsValue, JsError> {
        to_js(self.session.options()).map_err(|e| JsError::new(&e.to_string()))
    }

    /// Number of columns of the grid searched.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.session.grid().width()
    }

    /// Number of rows of the grid searched.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.session.grid().height()
    }

    /// The start as [x, y].
    #[wasm_bindgen(getter, unchecked_return_type = "[number, number]")]
    pub fn start(&self) -> JsValue {
        point_js(self.session.start())
    }

    /// The goal as [x, y].
    #[wasm_bindgen(getter, unchecked_return_type = "[number, number]")]
    pub fn goal(&self) -> JsValue {
        point_js(self.session.goal())
    }
}

impl Drop for Search {
    /// Frees this search's `StepChanges` now: left to JS, its Rust side would live until
    /// the garbage collector runs its finalizers, which a busy loop never lets happen.
    fn drop(&mut self) {
        if let Some(changes) = self.changes.take() {
            // If JS already freed it, `free` does nothing.
            let _ = changes.unchecked_into::<Freeable>().free();
        }
    }
}

#[wasm_bindgen]
extern "C" {
    /// The options argument, typed `SearchOptions` in the `.d.ts` (checked by hand).
    #[wasm_bindgen(typescript_type = "SearchOptions")]
    pub type OptionsArg;
    /// An ImageData or look-alike, typed for the `.d.ts` (checked by hand).
    #[wasm_bindgen(
        typescript_type = "ImageData | { width: number; height: number; data: Uint8ClampedArray }"
    )]
    pub type ImageArg;
    /// Any wasm-bindgen object, seen through its `free()` method.
    type Freeable;
    #[wasm_bindgen(method, catch)]
    fn free(this: &Freeable) -> Result<(), JsValue>;
}

impl Search {
    fn changes(&mut self) -> JsValue {
        let record = &self.record;
        self.changes
            .get_or_insert_with(|| {
                JsValue::from(StepChanges {
                    record: Rc::clone(record),
                })
            })
            .clone()
    }

    fn fill_rgba(&mut self) {
        let grid = self.session.grid();
        let (s, g) = (grid.id(self.session.start()), grid.id(self.session.goal()));
        paint::paint(self.session.search().states(), s, g, &mut self.rgba);
    }
}
