//! JS class `Grid`: a map of free and blocked cells.

use std::sync::Arc;

use wasm_bindgen::prelude::*;

use super::{args, js_err, memory, point_arg};
use crate::error::Error;
use crate::grid::Grid as CoreGrid;
use crate::movingai;

/// A grid of free and blocked cells (JS class `Grid`).
#[wasm_bindgen(js_name = Grid)]
#[derive(Debug, Clone)]
pub struct JsGrid {
    /// Shared with the searches made on it (`new Search` copies nothing); an edit of
    /// either side copies it first (`Arc::make_mut`), so each keeps the cells it had.
    inner: Arc<CoreGrid>,
}

/// Bytes a grid of `cells` cells takes while it is made (the cells and a copy).
fn grid_bytes(cells: u64) -> u64 {
    cells * 2
}

#[wasm_bindgen(js_class = Grid)]
impl JsGrid {
    /// An all-free grid; both sides in 1..=4096.
    pub fn empty(width: f64, height: f64) -> Result<JsGrid, JsError> {
        let (w, h) = (
            args::side("width", width).map_err(js_err)?,
            args::side("height", height).map_err(js_err)?,
        );
        memory::reserve(grid_bytes(u64::from(w) * u64::from(h)), "the grid").map_err(js_err)?;
        Ok(JsGrid {
            inner: Arc::new(CoreGrid::new(w, h).map_err(js_err)?),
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
        // Random maps also keep a list of the cells to block (4 bytes a cell).
        memory::reserve(grid_bytes(u64::from(w) * u64::from(h)) * 3, "the grid").map_err(js_err)?;
        let inner = CoreGrid::random(w, h, rate, seed, &[start, goal]).map_err(js_err)?;
        Ok(JsGrid {
            inner: Arc::new(inner),
        })
    }

    /// Parses Moving AI `.map` text; malformed text throws `"line N: ..."`.
    #[wasm_bindgen(js_name = fromMap)]
    pub fn from_map(
        #[wasm_bindgen(unchecked_param_type = "string")] text: JsValue,
    ) -> Result<JsGrid, JsError> {
        let text = text
            .as_string()
            .ok_or_else(|| JsError::new("map text must be a string"))?;
        memory::reserve(grid_bytes(text.len() as u64), "the grid").map_err(js_err)?;
        Ok(JsGrid {
            inner: Arc::new(movingai::parse_map(&text).map_err(js_err)?),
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

    /// Blocks (`true` or 1) or frees (`false` or 0) the cell at (x, y); throws if it lies
    /// outside or `blocked` is anything else.
    #[wasm_bindgen(js_name = setBlocked)]
    pub fn set_blocked(
        &mut self,
        x: f64,
        y: f64,
        #[wasm_bindgen(unchecked_param_type = "boolean | 0 | 1")] blocked: JsValue,
    ) -> Result<(), JsError> {
        let blocked = blocked_arg(&blocked).map_err(js_err)?;
        let id = self.cell(x, y)?;
        let p = self.inner.point(id);
        if self.inner.is_blocked(id) == blocked {
            return Ok(());
        }
        Arc::make_mut(&mut self.inner)
            .set_blocked(p, blocked)
            .map_err(js_err)
    }

    /// An independent copy.
    #[wasm_bindgen(js_name = clone)]
    pub fn duplicate(&self) -> Result<JsGrid, JsError> {
        memory::reserve(grid_bytes(self.inner.len() as u64), "the copy").map_err(js_err)?;
        Ok(JsGrid {
            inner: Arc::new(CoreGrid::clone(&self.inner)),
        })
    }

    /// Number of blocked cells.
    #[wasm_bindgen(js_name = blockedCount)]
    pub fn blocked_count(&self) -> u32 {
        self.inner.blocked_count() as u32
    }

    /// The cells as bits (1 = blocked), row-major, the first cell in the high bit of the first
    /// byte: ⌈width·height / 8⌉ bytes, the last one padded with 0 (what the page packs into a
    /// link, without writing the map as text).
    #[wasm_bindgen(js_name = blockedBits)]
    pub fn blocked_bits(&self) -> Vec<u8> {
        let cells = self.inner.cells();
        let mut out = vec![0u8; cells.len().div_ceil(8)];
        for (i, &blocked) in cells.iter().enumerate() {
            if blocked {
                out[i >> 3] |= 0x80 >> (i & 7);
            }
        }
        out
    }
}

impl JsGrid {
    /// The core grid.
    pub fn core(&self) -> &CoreGrid {
        &self.inner
    }

    /// The grid as shared with a search (no copy).
    pub fn shared(&self) -> &Arc<CoreGrid> {
        &self.inner
    }

    fn cell(&self, x: f64, y: f64) -> Result<u32, JsError> {
        let p = point_arg(x, y, "cell").map_err(js_err)?;
        self.inner.checked_id(p).map_err(js_err)
    }
}

/// `true`/`false`, or 1/0; anything else (`"yes"`, `{}`, `2`, `undefined`) is an error.
pub(super) fn blocked_arg(v: &JsValue) -> Result<bool, Error> {
    if let Some(b) = v.as_bool() {
        return Ok(b);
    }
    match v.as_f64() {
        Some(1.0) => Ok(true),
        Some(0.0) => Ok(false),
        _ => Err(Error::Parameter(format!(
            "setBlocked needs true or false (or 1 or 0) as its third argument, got {}",
            super::convert::js_shown(v)
        ))),
    }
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
