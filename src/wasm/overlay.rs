//! What the page draws over the cells, computed here for whole grids: where two searches
//! differ, cos θ as a heat map with its c_min contour, and the numbers of the cells.

use js_sys::{Float32Array, Float64Array};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::search::{image_data, ImageArg, Search};
use super::{convert, js_err, paint};
use crate::grid::Point;
use crate::heuristic::Cosine;
use crate::planner::Algorithm;
use crate::search::{CellState, StepSearch};

/// How many cells only one search expanded (ACO: walked), at the moment each stands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, tsify_next::Tsify)]
#[serde(rename_all = "camelCase")]
pub struct Difference {
    /// Cells only the first search expanded.
    pub only_a: u32,
    /// Cells only the second search expanded.
    pub only_b: u32,
    /// Cells both expanded.
    pub both: u32,
}

/// Whether a state byte counts as expanded for this planner (ACO: walked by an ant).
fn expanded(state: u8, aco: bool) -> bool {
    state == CellState::Closed as u8
        || state == CellState::Path as u8
        || (aco && state == CellState::Open as u8)
}

/// The cells only `a` expanded and only `b` expanded, painted into `image` (an ImageData
/// of the grid's size): only A opaque in [`paint::ONLY_A`], only B in [`paint::ONLY_B`],
/// walls transparent, every other cell a white veil ([`paint::VEIL`]) that lets the
/// states show faintly. Returns the counts. Both searches must be on grids of one size.
#[wasm_bindgen(js_name = paintDifference, unchecked_return_type = "Difference")]
pub fn paint_difference(a: &Search, b: &Search, image: ImageArg) -> Result<JsValue, JsError> {
    let (ga, gb) = (a.session.grid(), b.session.grid());
    if (ga.width(), ga.height()) != (gb.width(), gb.height()) {
        return Err(JsError::new(
            "paintDifference needs two searches on grids of one size",
        ));
    }
    let data = image_data(&image.into(), ga.width(), ga.height(), "paintDifference")?;
    let aco = |s: &Search| s.session.options().algorithm == Algorithm::Aco;
    let (aa, ab) = (aco(a), aco(b));
    let (sa, sb) = (a.session.search().states(), b.session.search().states());
    let mut out = Vec::with_capacity(sa.len() * 4);
    let mut d = Difference {
        only_a: 0,
        only_b: 0,
        both: 0,
    };
    for (i, (&x, &y)) in sa.iter().zip(sb).enumerate() {
        let rgba = match (expanded(x, aa), expanded(y, ab)) {
            (true, false) => {
                d.only_a += 1;
                paint::ONLY_A
            }
            (false, true) => {
                d.only_b += 1;
                paint::ONLY_B
            }
            (true, true) => {
                d.both += 1;
                paint::VEIL
            }
            (false, false) if ga.is_blocked(i as u32) => [0, 0, 0, 0],
            (false, false) => paint::VEIL,
        };
        out.extend_from_slice(&rgba);
    }
    data.copy_from(&out);
    convert::to_js(&d)
}

#[wasm_bindgen]
impl Search {
    /// cos θ of every free cell as a heat map, painted into `image` (an ImageData of the
    /// grid's size): cells with cos θ ≥ `minCos` (kept by the filter) in blues, darker
    /// towards 1, the others in reddish purples, darker towards −1; walls transparent.
    /// θ is the angle between A→E and S→E, as the filter computes it (E itself: 1).
    #[wasm_bindgen(js_name = paintCosHeat, unchecked_return_type = "ImageData")]
    pub fn paint_cos_heat(&self, image: ImageArg, min_cos: f64) -> Result<JsValue, JsError> {
        let min_cos = super::args::finite("minCos", min_cos).map_err(js_err)?;
        let grid = self.session.grid();
        let image: JsValue = image.into();
        let data = image_data(&image, grid.width(), grid.height(), "paintCosHeat")?;
        let cos = Cosine::new(self.session.start(), self.session.goal());
        let mut out = Vec::with_capacity(grid.len() * 4);
        for id in 0..grid.len() as u32 {
            if grid.is_blocked(id) {
                out.extend_from_slice(&[0, 0, 0, 0]);
                continue;
            }
            out.extend_from_slice(&paint::heat(cos.at(grid.point(id)), min_cos));
        }
        data.copy_from(&out);
        Ok(image)
    }

    /// The c_min contour on the grid: the cell edges between a cell with cos θ ≥
    /// `minCos` and a neighbour below it (walls included: the contour is geometry), as
    /// segments `x0, y0, x1, y1, …` in cell units (cell (x, y) spans x..x+1, y..y+1).
    #[wasm_bindgen(js_name = cosContour)]
    pub fn cos_contour(&self, min_cos: f64) -> Result<Float32Array, JsError> {
        let min_cos = super::args::finite("minCos", min_cos).map_err(js_err)?;
        let grid = self.session.grid();
        let (w, h) = (grid.width(), grid.height());
        let cos = Cosine::new(self.session.start(), self.session.goal());
        let kept = |x: u32, y: u32| cos.at(Point::new(x, y)) >= min_cos;
        let mut seg: Vec<f32> = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let k = kept(x, y);
                if x + 1 < w && kept(x + 1, y) != k {
                    seg.extend_from_slice(&[
                        (x + 1) as f32,
                        y as f32,
                        (x + 1) as f32,
                        (y + 1) as f32,
                    ]);
                }
                if y + 1 < h && kept(x, y + 1) != k {
                    seg.extend_from_slice(&[
                        x as f32,
                        (y + 1) as f32,
                        (x + 1) as f32,
                        (y + 1) as f32,
                    ]);
                }
            }
        }
        Ok(Float32Array::from(&seg[..]))
    }

    /// One number per cell of the rectangle `x0, y0, w, h` (row by row), NaN where it
    /// has none: `"g"` (cost from S, once reached), `"h"` (the base estimate H), `"h1"`
    /// (H₁ = H − ω·cos θ, improved A\*'s; H for the others), `"f"` (this planner's F,
    /// once reached) or `"cos"` (cos θ). Walls have none.
    #[wasm_bindgen(js_name = cellNumbers)]
    pub fn cell_numbers(
        &self,
        kind: &str,
        x0: f64,
        y0: f64,
        w: f64,
        h: f64,
    ) -> Result<Float64Array, JsError> {
        let grid = self.session.grid();
        let p = super::point_arg(x0, y0, "corner").map_err(js_err)?;
        let w = super::args::int_in("width", w, 0, grid.width()).map_err(js_err)?;
        let h = super::args::int_in("height", h, 0, grid.height()).map_err(js_err)?;
        if p.x + w > grid.width() || p.y + h > grid.height() {
            return Err(JsError::new(&format!(
                "cellNumbers: the rectangle ({}, {}) {w}×{h} leaves the {}×{} grid",
                p.x,
                p.y,
                grid.width(),
                grid.height()
            )));
        }
        let pick: fn(&crate::search::CellInfo) -> Option<f64> = match kind {
            "g" => |i| i.g,
            "h" => |i| Some(i.h),
            "h1" => |i| Some(i.h - i.cos_term),
            "f" => |i| i.f,
            "cos" => |i| Some(i.cos),
            _ => {
                return Err(JsError::new(&format!(
                    "cellNumbers: kind must be \"g\", \"h\", \"h1\", \"f\" or \"cos\", got {kind:?}"
                )))
            }
        };
        let mut out = Vec::with_capacity((w * h) as usize);
        for y in p.y..p.y + h {
            for x in p.x..p.x + w {
                let id = grid.id(Point::new(x, y));
                let v = if grid.is_blocked(id) {
                    None
                } else {
                    pick(&self.session.search().cell_info(id))
                };
                out.push(v.unwrap_or(f64::NAN));
            }
        }
        Ok(Float64Array::from(&out[..]))
    }
}
