//! Cell states to RGBA pixels, one pixel per cell, for a canvas `ImageData`.
//!
//! The colours are the Okabe–Ito palette, which stays distinguishable with the common
//! forms of colour blindness.

use crate::search::CellState;

/// RGBA of each [`CellState`] byte (index = the byte): the page's legend (`www/js/palette.js`),
/// OPEN and CLOSED told apart by lightness as well as hue.
pub const PALETTE: [[u8; 4]; 6] = [
    [0xff, 0xff, 0xff, 0xff], // free: white
    [0x3a, 0x3a, 0x3a, 0xff], // blocked: dark grey
    [0x00, 0x72, 0xb2, 0xff], // open: blue (the frontier, dark)
    [0xa9, 0xd4, 0xef, 0xff], // closed: sky blue, lightened (the explored area)
    [0xcc, 0x79, 0xa7, 0xff], // filtered: reddish purple
    [0xe6, 0x9f, 0x00, 0xff], // path: orange
];

/// The start cell: bluish green.
pub const START: [u8; 4] = [0x00, 0x9e, 0x73, 0xff];
/// The goal cell: vermillion.
pub const GOAL: [u8; 4] = [0xd5, 0x5e, 0x00, 0xff];

/// Where two searches differ: cells only the first expanded (blue).
pub const ONLY_A: [u8; 4] = [0x00, 0x72, 0xb2, 0xff];
/// Cells only the second expanded (vermillion).
pub const ONLY_B: [u8; 4] = [0xd5, 0x5e, 0x00, 0xff];
/// The white veil over the cells both or neither expanded.
pub const VEIL: [u8; 4] = [0xff, 0xff, 0xff, 0xc8];
/// cos θ heat map: kept cells from light (at c_min) to dark blue (cos θ = 1) ...
pub const HEAT_KEPT: [[u8; 3]; 2] = [[0xd8, 0xe9, 0xf5], [0x00, 0x5a, 0x8c]];
/// ... filtered cells from light (just below c_min) to reddish purple (cos θ = −1).
pub const HEAT_FILTERED: [[u8; 3]; 2] = [[0xf5, 0xe1, 0xec], [0x9e, 0x3d, 0x74]];

/// The heat-map colour of `cos` for a filter at `min_cos` (opaque).
///
/// ```
/// use cosine_astar::wasm::paint::{heat, HEAT_KEPT, HEAT_FILTERED};
/// assert_eq!(&heat(1.0, 0.5)[..3], &HEAT_KEPT[1]);
/// assert_eq!(&heat(-1.0, 0.5)[..3], &HEAT_FILTERED[1]);
/// assert_eq!(&heat(0.5, 0.5)[..3], &HEAT_KEPT[0]);
/// ```
pub fn heat(cos: f64, min_cos: f64) -> [u8; 4] {
    let (ends, t) = if cos >= min_cos {
        (
            HEAT_KEPT,
            if min_cos < 1.0 {
                (cos - min_cos) / (1.0 - min_cos)
            } else {
                1.0
            },
        )
    } else {
        (
            HEAT_FILTERED,
            if min_cos > -1.0 {
                (min_cos - cos) / (min_cos + 1.0)
            } else {
                1.0
            },
        )
    };
    let t = t.clamp(0.0, 1.0);
    let mix = |i: usize| {
        (f64::from(ends[0][i]) + t * (f64::from(ends[1][i]) - f64::from(ends[0][i]))).round() as u8
    };
    [mix(0), mix(1), mix(2), 0xff]
}

/// The colour of one state byte (bytes that are no state paint as free).
pub fn color(state: u8) -> [u8; 4] {
    PALETTE
        .get(state as usize)
        .copied()
        .unwrap_or(PALETTE[CellState::Free as usize])
}

/// Fills `out` with 4 bytes per cell of `states`, start and goal painted on top.
///
/// ```
/// use cosine_astar::wasm::paint::{paint, PALETTE, START, GOAL};
/// let mut rgba = Vec::new();
/// paint(&[0, 1, 3, 0], 0, 3, &mut rgba);
/// assert_eq!(rgba.len(), 16);
/// assert_eq!(&rgba[0..4], &START);
/// assert_eq!(&rgba[4..8], &PALETTE[1]);
/// assert_eq!(&rgba[12..16], &GOAL);
/// ```
pub fn paint(states: &[u8], start: u32, goal: u32, out: &mut Vec<u8>) {
    out.clear();
    out.reserve(states.len() * 4);
    for &s in states {
        out.extend_from_slice(&color(s));
    }
    for (cell, rgba) in [(start, START), (goal, GOAL)] {
        let i = cell as usize * 4;
        if let Some(px) = out.get_mut(i..i + 4) {
            px.copy_from_slice(&rgba);
        }
    }
}
