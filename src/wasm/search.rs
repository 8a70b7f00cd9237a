//! JS classes `Search` (a step-wise search over a copy of a grid) and `StepChanges`
//! (what its last `step()` changed).

use std::cell::RefCell;
use std::rc::Rc;

use js_sys::{Reflect, Uint32Array, Uint8Array, Uint8ClampedArray};
use wasm_bindgen::prelude::*;
use wasm_bindgen::{Clamped, JsCast};

use super::convert::{self, CellInspection, SearchCounters};
use super::grid::JsGrid;
use super::session::{LazyRecord, Session, StepRecord};
use super::{args, built, js_err, memory, now_ms, or_null, paint, point_arg, point_js};
use crate::admissible::{admissibility, Admissibility};
use crate::planner::PlannerOptions;
use crate::search::StepSearch;

/// What the last `step()` changed (JS class `StepChanges`).
///
/// `step()` returns the same object every time, refreshed in place, so stepping
/// allocates nothing: read what you need before the next `step`, `seek`, `reset` or
/// `run`. The arrays are fresh copies made when read; `toJSON()` gives a plain snapshot.
#[wasm_bindgen]
pub struct StepChanges {
    record: Rc<RefCell<LazyRecord>>,
}

#[wasm_bindgen]
impl StepChanges {
    /// Events done by the last call.
    #[wasm_bindgen(getter)]
    pub fn events(&self) -> u32 {
        self.record.borrow_mut().get().events
    }

    /// The cell expanded most recently in the search (null before the first expansion).
    #[wasm_bindgen(getter, unchecked_return_type = "number | null")]
    pub fn current(&self) -> JsValue {
        or_null(self.record.borrow_mut().get().current)
    }

    /// Cells that entered OPEN.
    #[wasm_bindgen(getter)]
    pub fn opened(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow_mut().get().opened[..])
    }

    /// Cells that entered CLOSED.
    #[wasm_bindgen(getter)]
    pub fn closed(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow_mut().get().closed[..])
    }

    /// Cells rejected by the cosine filter.
    #[wasm_bindgen(getter)]
    pub fn filtered(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow_mut().get().filtered[..])
    }

    /// Cells that got a cheaper g.
    #[wasm_bindgen(getter)]
    pub fn updated(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow_mut().get().updated[..])
    }

    /// Cells handed back to OPEN by the deferred queue.
    #[wasm_bindgen(getter)]
    pub fn released(&self) -> Uint32Array {
        Uint32Array::from(&self.record.borrow_mut().get().released[..])
    }

    /// The last event of the search so far (null before the first).
    #[wasm_bindgen(getter, unchecked_return_type = "SearchEvent | null")]
    pub fn last(&self) -> Result<JsValue, JsError> {
        match self.record.borrow_mut().get().last.as_ref() {
            Some(e) => convert::to_js(e),
            None => Ok(JsValue::NULL),
        }
    }

    /// Whether the search has ended.
    #[wasm_bindgen(getter)]
    pub fn finished(&self) -> bool {
        self.record.borrow_mut().get().finished
    }

    /// Null while running, then whether a path was found.
    #[wasm_bindgen(getter, unchecked_return_type = "boolean | null")]
    pub fn found(&self) -> JsValue {
        or_null(self.record.borrow_mut().get().found)
    }

    /// A plain-object snapshot of every field, cell lists as plain arrays (also what
    /// `JSON.stringify` uses).
    #[wasm_bindgen(js_name = toJSON, unchecked_return_type = "StepRecord")]
    pub fn to_json(&self) -> Result<JsValue, JsError> {
        convert::to_js(self.record.borrow_mut().get())
    }
}

/// The fields of [`Search::step_info`]'s view (JS enum `StepInfo`): indices into its
/// `Uint32Array`.
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepInfo {
    /// Events done by the last `stepOne`/`step` (0 after any other call).
    Events = 0,
    /// The kind of the last event of the search so far, an [`EventKind`].
    Kind = 1,
    /// The cell that event is about (`NO_CELL` when none).
    Cell = 2,
    /// The cell expanded most recently (an ant's cell for ACO; `NO_CELL` before the first).
    Current = 3,
    /// 1 once the search has ended, else 0.
    Finished = 4,
    /// 0 while running, 1 ended without a path, 2 ended with one.
    Found = 5,
    /// The number of fields.
    Len = 6,
}

/// The kind of an event as [`StepInfo::Kind`] gives it (JS enum `EventKind`); `None`
/// before the first event. The names are those of `SearchEvent.kind`.
#[wasm_bindgen]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// No event yet.
    None = 0,
    /// `"open"`.
    Open = 1,
    /// `"expand"`.
    Expand = 2,
    /// `"update"`.
    Update = 3,
    /// `"filter"`.
    Filter = 4,
    /// `"release"`.
    Release = 5,
    /// `"found"`.
    Found = 6,
    /// `"exhausted"`.
    Exhausted = 7,
    /// `"ant-move"`.
    AntMove = 8,
    /// `"ant-done"`.
    AntDone = 9,
    /// `"iteration"`.
    Iteration = 10,
}

impl EventKind {
    /// The kind of `event`.
    pub fn of(event: &crate::search::Event) -> EventKind {
        use crate::search::Event as E;
        match event {
            E::Open { .. } => EventKind::Open,
            E::Expand { .. } => EventKind::Expand,
            E::Update { .. } => EventKind::Update,
            E::Filter { .. } => EventKind::Filter,
            E::Release { .. } => EventKind::Release,
            E::Found { .. } => EventKind::Found,
            E::Exhausted => EventKind::Exhausted,
            E::AntMove { .. } => EventKind::AntMove,
            E::AntDone { .. } => EventKind::AntDone,
            E::Iteration { .. } => EventKind::Iteration,
        }
    }

    /// The kind of `event` and its cell (`NO_CELL` when none): [`EventKind::of`] and
    /// `event.cell()` in one match.
    #[inline]
    pub fn with_cell(event: &crate::search::Event) -> (EventKind, u32) {
        use crate::search::Event as E;
        match *event {
            E::Open { cell, .. } => (EventKind::Open, cell),
            E::Expand { cell, .. } => (EventKind::Expand, cell),
            E::Update { cell, .. } => (EventKind::Update, cell),
            E::Filter { cell, .. } => (EventKind::Filter, cell),
            E::Release { cell, .. } => (EventKind::Release, cell),
            E::AntMove { cell, .. } => (EventKind::AntMove, cell),
            E::Found { .. } => (EventKind::Found, NO_CELL),
            E::Exhausted => (EventKind::Exhausted, NO_CELL),
            E::AntDone { .. } => (EventKind::AntDone, NO_CELL),
            E::Iteration { .. } => (EventKind::Iteration, NO_CELL),
        }
    }
}

/// [`StepInfo::Found`]'s number for a record's `found`: 0 running, 1 no path, 2 found.
#[inline]
fn found_code(found: Option<bool>) -> u32 {
    match found {
        None => 0,
        Some(false) => 1,
        Some(true) => 2,
    }
}

/// [`StepInfo::Cell`] and [`StepInfo::Current`] when there is no cell (`0xFFFFFFFF`).
pub const NO_CELL: u32 = u32::MAX;

/// The numbers of [`StepInfo`] for the record `rec`.
pub fn step_info(rec: &StepRecord) -> [u32; StepInfo::Len as usize] {
    let (kind, cell) = match &rec.last {
        Some(e) => (EventKind::of(e), e.cell().unwrap_or(NO_CELL)),
        None => (EventKind::None, NO_CELL),
    };
    [
        rec.events,
        kind as u32,
        cell,
        rec.current.unwrap_or(NO_CELL),
        u32::from(rec.finished),
        found_code(rec.found),
    ]
}

/// What [`Search::step_one`] returns and writes into the step-info view after
/// [`Session::step_lazy`] gave `event`: the event's kind ([`EventKind::None`] for none) and
/// [`step_info`] of the record, taken from the event in hand without filling the record in
/// (one match for its kind and cell; `tests/wasm.rs` checks the view against `step(1)`'s).
#[inline]
pub fn lazy_step_info(
    event: Option<&crate::search::Event>,
    lazy: &LazyRecord,
) -> (EventKind, [u32; StepInfo::Len as usize]) {
    lazy_kind_info(event.map(EventKind::with_cell), lazy)
}

/// [`lazy_step_info`] from the kind and cell of the event done
/// ([`Session::step_lazy_kind`], `None` for none), as [`Search::step_one`] calls it.
#[inline]
pub fn lazy_kind_info(
    did: Option<(EventKind, u32)>,
    lazy: &LazyRecord,
) -> (EventKind, [u32; StepInfo::Len as usize]) {
    let (events, (kind, cell)) = match did {
        Some(kc) => (1, kc),
        None => (
            0,
            lazy.last()
                .map_or((EventKind::None, NO_CELL), EventKind::with_cell),
        ),
    };
    let info = [
        events,
        kind as u32,
        cell,
        lazy.current().unwrap_or(NO_CELL),
        u32::from(lazy.finished()),
        found_code(lazy.found()),
    ];
    (if did.is_some() { kind } else { EventKind::None }, info)
}

/// A step-wise search over a copy of a grid (JS class `Search`).
#[wasm_bindgen]
pub struct Search {
    pub(super) session: Session,
    admissibility: Rc<Admissibility>,
    /// What the last call changed; `stepOne` leaves its lists to be filled in when read.
    record: Rc<RefCell<LazyRecord>>,
    changes: Option<JsValue>,
    /// What [`Search::step_info`] shows, boxed so that its view keeps its address.
    info: Box<[u32; StepInfo::Len as usize]>,
    rgba: Vec<u8>,
}

#[wasm_bindgen]
impl Search {
    /// A search from (sx, sy) to (gx, gy) on a copy of `grid`; `options` as the core's
    /// PlannerOptions in camelCase (missing fields take defaults; unknown keys, values
    /// of the wrong type and anything but a plain object throw).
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
        let options: PlannerOptions =
            convert::options_from_js("search option", &options).map_err(js_err)?;
        let cells = grid.core().len() as u64;
        memory::reserve(memory::search_bytes(cells), "the search").map_err(js_err)?;
        let session = Session::shared(grid.shared(), start, goal, options).map_err(js_err)?;
        Ok(Search {
            admissibility: admissibility_of(grid.core(), start, goal, session.options()),
            session,
            record: Rc::default(),
            changes: None,
            info: Box::new(step_info(&StepRecord::default())),
            rgba: Vec::new(),
        })
    }

    /// Does up to `n` events (default 1; fewer when the search ends) and returns what
    /// changed: this search's `StepChanges` object, refreshed in place.
    #[wasm_bindgen(unchecked_return_type = "StepChanges")]
    pub fn step(&mut self, n: Option<f64>) -> Result<JsValue, JsError> {
        let n = match n {
            None => 1,
            Some(1.0) => 1,
            Some(n) => args::count("step count", n).map_err(js_err)?,
        };
        self.session.step(n, self.record.borrow_mut().get_mut());
        self.sync_info();
        Ok(self.changes())
    }

    /// Does one event and returns its kind (`EventKind.None`, 0, once the search has
    /// ended): `step(1)` without handing an object back, for loops over many events. It
    /// takes no argument, so it cannot fail. Everything else `step(1)` tells is refreshed
    /// as well: [`stepInfo()`](Search::step_info)'s view (the event's cell, the current
    /// node, the end) and this search's `StepChanges` object.
    #[wasm_bindgen(js_name = stepOne)]
    // Inline into the export wasm-bindgen makes for it: one call less per event (rustc
    // reports the attribute unused on that export, where it lands too).
    #[allow(unused_attributes)]
    #[inline(always)]
    pub fn step_one(&mut self) -> EventKind {
        let lazy = &mut *self.record.borrow_mut();
        // The record's lists are filled in only if the `StepChanges` object is read.
        let did = self.session.step_lazy_kind(lazy);
        let (kind, info) = lazy_kind_info(did, lazy);
        *self.info = info;
        debug_assert_eq!(*self.info, step_info(lazy.clone().get()));
        kind
    }

    /// A zero-copy view (`Uint32Array`, indexed by `StepInfo`) of what the last call
    /// left: `info[StepInfo.Events]` events done by the last `stepOne`/`step` (0 after
    /// any other call), `info[StepInfo.Kind]` the last event's `EventKind`,
    /// `info[StepInfo.Cell]` its cell, `info[StepInfo.Current]` the current node
    /// (`0xFFFFFFFF` for none), `info[StepInfo.Finished]` 1 at the end,
    /// `info[StepInfo.Found]` 0 running, 1 no path, 2 found. Every call that moves the
    /// search (`stepOne`, `step`, `run`, `seek`, `reset`, `setEndpoints`, `setBlocked`)
    /// refreshes it in place. It lives as long as this search, but wasm memory growth
    /// detaches it (its length becomes 0): take it again then, e.g.
    /// `if (!info.length) info = s.stepInfo()`. Treat it as read-only.
    #[wasm_bindgen(js_name = stepInfo)]
    pub fn step_info(&self) -> Uint32Array {
        // SAFETY: the view aliases `self.info`, a box that lives (at one address) as long
        // as this search. Creating it allocates nothing in wasm, so the slice is valid
        // when the view is made; JS only reads it between calls, while Rust writes it
        // only inside them. Memory growth detaches the view (length 0); freeing the search
        // leaves a view of freed memory, which the docs tell callers not to read.
        unsafe { Uint32Array::view(&self.info[..]) }
    }

    /// Runs to the end and returns the result; `micros` is the time this call took
    /// inside wasm, by `performance.now()`.
    #[wasm_bindgen(unchecked_return_type = "RunResult")]
    pub fn run(&mut self) -> Result<JsValue, JsError> {
        let t0 = now_ms();
        let outcome = self.session.run(self.record.borrow_mut().get_mut());
        let micros = (now_ms() - t0) * 1000.0;
        self.sync_info();
        let admissible = self.admissibility.admissible;
        built::run_outcome(&outcome, self.session.search(), micros, admissible)
    }

    /// Whether this planner is guaranteed to return a shortest path (when it finds one)
    /// on this grid between these endpoints, why, and when it is not, a cheap choice that
    /// is (`alternative`, in the CLI's words). Known before the first step.
    #[wasm_bindgen(unchecked_return_type = "Admissibility")]
    pub fn admissibility(&self) -> Result<JsValue, JsError> {
        convert::to_js(&*self.admissibility)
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
        convert::to_js(&CellInspection::from(&info))
    }

    /// The counters now.
    #[wasm_bindgen(unchecked_return_type = "SearchCounters")]
    pub fn counters(&self) -> Result<JsValue, JsError> {
        let search = self.session.search();
        built::counters(&SearchCounters::of(&search.counters(), search))
    }

    /// The path found, as cell ids from start to goal (empty until found).
    pub fn path(&self) -> Uint32Array {
        Uint32Array::from(self.session.search().path())
    }

    /// Puts a wall on (`true` or 1) or takes it off (`false` or 0) the cell at (x, y) of
    /// this search's own grid without planning again, when the search so far has not
    /// looked at that cell: then the state is exactly that of a new search on the edited
    /// grid after as many events, and the steps that follow are that search's. Returns
    /// `"same"` (the complete run never looks at the cell: every event, the end and the
    /// result stay), `"changed"` (a later event does, or the run is not known yet: run it
    /// again for its length and result), `"restarted"` (the search had looked at the
    /// cell: it starts over on the edited grid, at event 0, reusing its memory) or
    /// `"rebuild"` (not done, the grid unchanged: ACO and MILP are planned anew). Throws
    /// for a cell outside the grid, the start or the goal.
    #[wasm_bindgen(js_name = setBlocked, unchecked_return_type = "\"same\" | \"changed\" | \"restarted\" | \"rebuild\"")]
    pub fn set_blocked(
        &mut self,
        x: f64,
        y: f64,
        #[wasm_bindgen(unchecked_param_type = "boolean | 0 | 1")] blocked: JsValue,
    ) -> Result<String, JsError> {
        let blocked = super::grid::blocked_arg(&blocked).map_err(js_err)?;
        let p = point_arg(x, y, "cell").map_err(js_err)?;
        let edit = self
            .session
            .set_blocked(p, blocked, self.record.borrow_mut().get_mut())
            .map_err(js_err)?;
        self.sync_info();
        Ok(edit.word().to_string())
    }

    /// The colour `paint` gives the cell at (x, y) now, as 0xRRGGBBAA: for updating a few
    /// pixels of a painted image after an edit in place.
    #[wasm_bindgen(js_name = cellRgba)]
    pub fn cell_rgba(&self, x: f64, y: f64) -> Result<u32, JsError> {
        let p = point_arg(x, y, "cell").map_err(js_err)?;
        let grid = self.session.grid();
        let id = grid.checked_id(p).map_err(js_err)?;
        let rgba = if p == self.session.start() {
            paint::START
        } else if p == self.session.goal() {
            paint::GOAL
        } else {
            paint::color(self.session.search().states()[id as usize])
        };
        Ok(u32::from_be_bytes(rgba))
    }

    /// Number of events done so far.
    #[wasm_bindgen(getter, js_name = eventIndex)]
    pub fn event_index(&self) -> f64 {
        self.session.event_index() as f64
    }

    /// Back to before the first event, same grid and options.
    pub fn reset(&mut self) -> Result<(), JsError> {
        self.session
            .reset(self.record.borrow_mut().get_mut())
            .map_err(js_err)?;
        self.sync_info();
        Ok(())
    }

    /// A new problem from (sx, sy) to (gx, gy) on the same grid with the same options,
    /// reusing this search: it starts over in place, costing what the last search
    /// touched (no copy of the grid, no new memory). What follows is exactly a new
    /// `Search` on these endpoints. Bad endpoints throw and change nothing.
    #[wasm_bindgen(js_name = setEndpoints)]
    pub fn set_endpoints(&mut self, sx: f64, sy: f64, gx: f64, gy: f64) -> Result<(), JsError> {
        let start = point_arg(sx, sy, "start").map_err(js_err)?;
        let goal = point_arg(gx, gy, "goal").map_err(js_err)?;
        self.session
            .set_endpoints(start, goal, self.record.borrow_mut().get_mut())
            .map_err(js_err)?;
        self.admissibility =
            admissibility_of(self.session.grid(), start, goal, self.session.options());
        self.sync_info();
        Ok(())
    }

    /// The state after exactly `k` events (or the end if there are fewer); returns the
    /// event index reached. Going back replays from the start.
    pub fn seek(&mut self, k: f64) -> Result<f64, JsError> {
        let k = args::int_in("event index", k, 0, u32::MAX).map_err(js_err)?;
        let at = self
            .session
            .seek(u64::from(k), self.record.borrow_mut().get_mut())
            .map_err(js_err)?;
        self.sync_info();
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
        let data = image_data(&image, w, h, "paint")?;
        self.fill_rgba()?;
        data.copy_from(&self.rgba);
        Ok(image)
    }

    /// A new ImageData (1 px per cell) showing the cell states; browser only (throws
    /// where there is no ImageData, e.g. in Node). It is a view of this search's pixel
    /// buffer: put it on the canvas right away (`putImageData` copies it).
    pub fn image(&mut self) -> Result<web_sys::ImageData, JsError> {
        self.fill_rgba()?;
        let (w, h) = (self.session.grid().width(), self.session.grid().height());
        web_sys::ImageData::new_with_u8_clamped_array_and_sh(Clamped(&self.rgba), w, h).map_err(
            |e| {
                JsError::new(&format!(
                    "cannot make an ImageData here (browser only; use paint(imageData) elsewhere): {}",
                    convert::js_message(&e)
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
        convert::to_js(self.session.options())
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
    /// The options argument, typed `SearchOptions` in the `.d.ts` (generated from
    /// `PlannerOptions`).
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

/// The pixels of `image` (an ImageData or look-alike of `w`×`h`), checked; `what` names
/// the method in the error.
pub(super) fn image_data(
    image: &JsValue,
    w: u32,
    h: u32,
    what: &str,
) -> Result<Uint8ClampedArray, JsError> {
    let get = |k: &str| Reflect::get(image, &JsValue::from_str(k)).ok();
    let size = (
        get("width").and_then(|v| v.as_f64()),
        get("height").and_then(|v| v.as_f64()),
    );
    if size != (Some(f64::from(w)), Some(f64::from(h))) {
        return Err(JsError::new(&format!(
            "{what} needs an ImageData of the grid's size {w}×{h}"
        )));
    }
    get("data")
        .and_then(|d| d.dyn_into::<Uint8ClampedArray>().ok())
        .filter(|d| d.length() as usize == w as usize * h as usize * 4)
        .ok_or_else(|| {
            JsError::new(&format!(
                "{what} needs an ImageData whose data is a Uint8ClampedArray"
            ))
        })
}

impl Search {
    /// Refreshes what [`Search::step_info`] shows from the record.
    fn sync_info(&mut self) {
        *self.info = step_info(self.record.borrow_mut().get());
    }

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

    fn fill_rgba(&mut self) -> Result<(), JsError> {
        let grid = self.session.grid();
        let need = grid.len() * 4;
        if self.rgba.capacity() < need {
            self.rgba
                .try_reserve_exact(need - self.rgba.len())
                .map_err(|_| {
                    js_err(crate::error::Error::Parameter(format!(
                        "out of memory: {} MB needed for the picture",
                        (need as u64).div_ceil(1 << 20)
                    )))
                })?;
        }
        let (s, g) = (grid.id(self.session.start()), grid.id(self.session.goal()));
        paint::paint(self.session.search().states(), s, g, &mut self.rgba);
        Ok(())
    }
}

/// [`admissibility`] for a search, the answer kept for the last grid size, endpoints and
/// options asked about: it reads only the grid's width and height, and it writes its
/// reasons with `format!`, which a loop of new searches would otherwise pay every time.
fn admissibility_of(
    grid: &crate::grid::Grid,
    start: crate::grid::Point,
    goal: crate::grid::Point,
    options: &PlannerOptions,
) -> Rc<Admissibility> {
    type Key = (
        u32,
        u32,
        crate::grid::Point,
        crate::grid::Point,
        PlannerOptions,
    );
    thread_local! {
        static LAST: RefCell<Option<(Key, Rc<Admissibility>)>> = const { RefCell::new(None) };
    }
    let key = (grid.width(), grid.height(), start, goal, *options);
    LAST.with(|last| {
        let mut last = last.borrow_mut();
        match &*last {
            Some((k, a)) if *k == key => Rc::clone(a),
            _ => {
                let a = Rc::new(admissibility(grid, start, goal, options));
                *last = Some((key, Rc::clone(&a)));
                a
            }
        }
    })
}
