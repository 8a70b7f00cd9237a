//! Checks for numbers that arrive from JavaScript.
//!
//! JavaScript hands over plain doubles: `1.5`, `-3`, `NaN` or a string coerced to
//! `NaN` would silently become some other integer under wasm-bindgen's `u32`
//! conversion, so the façade takes `f64` and checks it here, with a message that
//! names the argument.

use crate::error::{Error, Result};

/// The largest integer a double holds exactly (2⁵³).
pub const MAX_SAFE_INTEGER: f64 = 9_007_199_254_740_992.0;

/// `value` as an integer in `min..=max`, or an error naming `name`.
///
/// ```
/// use cosine_astar::wasm::args::int_in;
/// assert_eq!(int_in("x", 3.0, 0, 9).unwrap(), 3);
/// assert!(int_in("x", 1.5, 0, 9).unwrap_err().to_string().contains("x must be an integer"));
/// assert!(int_in("x", f64::NAN, 0, 9).is_err());
/// ```
pub fn int_in(name: &str, value: f64, min: u32, max: u32) -> Result<u32> {
    if value.is_finite()
        && value.fract() == 0.0
        && value >= f64::from(min)
        && value <= f64::from(max)
    {
        Ok(value as u32)
    } else {
        Err(Error::Parameter(format!(
            "{name} must be an integer in {min}..={max}, got {}",
            show(value)
        )))
    }
}

/// A grid side: an integer in `1..=MAX_SIDE`.
pub fn side(name: &str, value: f64) -> Result<u32> {
    int_in(name, value, 1, crate::grid::MAX_SIDE).map_err(|e| Error::Size(e.to_string()))
}

/// A coordinate: any integer a grid side can hold; the grid then checks it is inside.
pub fn coord(name: &str, value: f64) -> Result<u32> {
    int_in(name, value, 0, u32::MAX)
}

/// A count of events: an integer ≥ 0 (up to 2³²−1).
pub fn count(name: &str, value: f64) -> Result<u32> {
    int_in(name, value, 0, u32::MAX)
}

/// A seed given as a double: an integer in `0..=2⁵³`.
pub fn seed(value: f64) -> Result<u64> {
    if value.is_finite() && value.fract() == 0.0 && (0.0..=MAX_SAFE_INTEGER).contains(&value) {
        Ok(value as u64)
    } else {
        Err(Error::Parameter(format!(
            "seed must be an integer in 0..=2^53 (or a BigInt in 0..2^64), got {}",
            show(value)
        )))
    }
}

/// A finite number (obstacle rates and the like; the core checks the range).
pub fn finite(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::Parameter(format!(
            "{name} must be a finite number, got {}",
            show(value)
        )))
    }
}

/// Prints a double as JavaScript would (`NaN`, `Infinity`), which is what the caller typed.
fn show(v: f64) -> String {
    if v.is_nan() {
        "NaN (or not a number)".into()
    } else if v.is_infinite() {
        if v > 0.0 { "Infinity" } else { "-Infinity" }.into()
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_what_wasm_bindgen_would_wrap() {
        assert!(int_in("n", -1.0, 0, 10).is_err());
        assert!(int_in("n", 11.0, 0, 10).is_err());
        assert!(int_in("n", f64::INFINITY, 0, 10).is_err());
        assert_eq!(int_in("n", 10.0, 0, 10).unwrap(), 10);
        assert!(matches!(side("width", 0.0), Err(Error::Size(_))));
        assert!(side("width", 4097.0).is_err());
        assert_eq!(seed(MAX_SAFE_INTEGER).unwrap(), 1 << 53);
        assert!(seed(-1.0).is_err() && seed(0.5).is_err());
        let msg = finite("rate", f64::NAN).unwrap_err().to_string();
        assert!(msg.contains("rate") && msg.contains("NaN"), "{msg}");
    }
}
