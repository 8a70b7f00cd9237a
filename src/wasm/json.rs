//! A small JSON writer for the façade's result objects.
//!
//! Handing JavaScript one JSON text to `JSON.parse` costs one crossing, where building
//! the same object property by property from wasm costs several per field (a 160-cell
//! path as `[[x, y], …]` would take over 600). Rust prints every finite `f64` in its
//! shortest round-trip form, so `JSON.parse` gets back exactly the same double.

use std::fmt::Write;

/// Writes one JSON object; keys are static names that need no escaping.
///
/// ```
/// use cosine_astar::wasm::json::JsonObject;
/// let mut o = JsonObject::new();
/// o.num("g", 1.5).opt_num("f", None).flag("found", true).text("kind", "open");
/// o.raw("path", "[[0,0]]");
/// assert_eq!(o.finish(), r#"{"g":1.5,"f":null,"found":true,"kind":"open","path":[[0,0]]}"#);
/// ```
#[derive(Debug, Default)]
pub struct JsonObject {
    out: String,
}

impl JsonObject {
    /// An empty object.
    pub fn new() -> Self {
        JsonObject {
            out: String::from("{"),
        }
    }

    fn key(&mut self, key: &'static str) -> &mut String {
        if self.out.len() > 1 {
            self.out.push(',');
        }
        self.out.push('"');
        self.out.push_str(key);
        self.out.push_str("\":");
        &mut self.out
    }

    /// A number; NaN and ±∞, which JSON cannot hold, become `null`.
    pub fn num(&mut self, key: &'static str, v: f64) -> &mut Self {
        let out = self.key(key);
        push_num(out, v);
        self
    }

    /// A number or `null`.
    pub fn opt_num(&mut self, key: &'static str, v: Option<f64>) -> &mut Self {
        match v {
            Some(v) => self.num(key, v),
            None => self.raw(key, "null"),
        }
    }

    /// `true` or `false`.
    pub fn flag(&mut self, key: &'static str, v: bool) -> &mut Self {
        self.raw(key, if v { "true" } else { "false" })
    }

    /// A string made of characters that need no escaping (names such as `"open"`).
    pub fn text(&mut self, key: &'static str, v: &str) -> &mut Self {
        debug_assert!(!v.contains(['"', '\\']) && !v.contains(char::is_control));
        let out = self.key(key);
        out.push('"');
        out.push_str(v);
        out.push('"');
        self
    }

    /// Any JSON text as the value.
    pub fn raw(&mut self, key: &'static str, json: &str) -> &mut Self {
        self.key(key).push_str(json);
        self
    }

    /// The finished text.
    pub fn finish(mut self) -> String {
        self.out.push('}');
        self.out
    }
}

/// Appends `v` as a JSON number (`null` when not finite).
pub fn push_num(out: &mut String, v: f64) {
    if v.is_finite() {
        let _ = write!(out, "{v}");
    } else {
        out.push_str("null");
    }
}

/// `[[x, y], …]` for a list of points.
///
/// ```
/// use cosine_astar::grid::Point;
/// assert_eq!(cosine_astar::wasm::json::points(&[Point::new(0, 1), Point::new(2, 3)]), "[[0,1],[2,3]]");
/// ```
pub fn points(path: &[crate::grid::Point]) -> String {
    let mut out = String::with_capacity(2 + path.len() * 10);
    out.push('[');
    for (i, p) in path.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        let _ = write!(out, "[{},{}]", p.x, p.y);
    }
    out.push(']');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_and_non_finite_is_null() {
        let mut o = JsonObject::new();
        let x = 0.1 + 0.2;
        o.num("x", x)
            .num("nan", f64::NAN)
            .num("inf", f64::INFINITY)
            .num("big", 1e300);
        let text = o.finish();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["x"].as_f64(), Some(x));
        assert!(v["nan"].is_null() && v["inf"].is_null());
        assert_eq!(v["big"].as_f64(), Some(1e300));
        assert_eq!(JsonObject::new().finish(), "{}");
        assert_eq!(points(&[]), "[]");
    }
}
