//! JS values in: an options or configuration object is read into a [`serde_json::Value`]
//! by [`JsReader`], which accepts only what JSON can say (plain objects, arrays, strings,
//! finite numbers, booleans, null; a BigInt where a whole number is wanted) and names the
//! key of anything else (`undefined`, a `Map`, a `Date`, a function, `NaN`). The value is
//! then deserialized by [`from_value`] with the types' own `deny_unknown_fields`, and
//! every error names the option it is about (`aco.ants`). This half is plain Rust, so
//! `cargo test` covers it, property tests included.

use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::Value;
use wasm_bindgen::prelude::*;

use super::js_message;
use crate::error::{Error, Result};

/// Deserializes `value` (read from JS by [`JsReader`]) as a `T`, with every error naming
/// the key it is about. `what` names the whole (`"search option"`); `undefined` lists the
/// keys whose value was `undefined` (read as `null`), which get their own message saying
/// what the key needs.
///
/// ```
/// use cosine_astar::planner::PlannerOptions;
/// use cosine_astar::wasm::convert::from_value;
/// let bad = |v: serde_json::Value, undef: &[&str]| {
///     let undef: Vec<String> = undef.iter().map(|s| s.to_string()).collect();
///     from_value::<PlannerOptions>("search option", v, &undef).unwrap_err().to_string()
/// };
/// let e = bad(serde_json::json!({ "omega": null }), &["omega"]);
/// assert!(e.contains("`omega` is undefined") && e.contains("a number"), "{e}");
/// let e = bad(serde_json::json!({ "aco": { "antz": 3 } }), &[]);
/// assert!(e.contains("unknown search option `aco.antz`") && e.contains("`ants`"), "{e}");
/// let e = bad(serde_json::json!({ "aco": [3, 5] }), &[]);
/// assert!(e.contains("`aco`") && e.contains("plain object"), "{e}");
/// ```
pub fn from_value<T>(what: &str, value: Value, undefined: &[String]) -> Result<T>
where
    T: DeserializeOwned + Serialize + Default,
{
    if !value.is_object() {
        return Err(Error::Parameter(format!(
            "{what}s must be a plain object {{ … }}, got {}",
            json_kind(&value)
        )));
    }
    if has_array(&value) {
        if let Ok(default) = serde_json::to_value(T::default()) {
            check_records(what, &value, &default, "")?;
        }
    }
    // `undefined` is refused even where null is fine (`heuristic`): it is almost always a
    // variable that was never set. Unknown keys are left to serde, which names them.
    for path in undefined {
        if let Some(needs) = needs_of::<T>(path) {
            return Err(Error::Parameter(format!(
                "{what} `{path}` is undefined: it needs {needs} (or leave it out for the default)"
            )));
        }
    }
    match serde_path_to_error::deserialize::<_, T>(value) {
        Ok(v) => Ok(v),
        Err(e) => {
            let path = e.path().to_string();
            let inner = e.into_inner().to_string();
            let inner = plain_serde_message(&inner);
            if let Some(rest) = inner.strip_prefix("unknown field `") {
                let expected = rest.split_once(", ").map_or("", |(_, e)| e);
                return Err(Error::Parameter(format!(
                    "unknown {what} `{path}`; {expected}"
                )));
            }
            Err(Error::Parameter(if path == "." {
                format!("bad {what}s: {inner}")
            } else {
                format!("bad {what} `{path}`: {inner}")
            }))
        }
    }
}

fn has_array(v: &Value) -> bool {
    match v {
        Value::Array(_) => true,
        Value::Object(o) => o.values().any(has_array),
        _ => false,
    }
}

/// serde lets a struct be written as an array of its fields (`aco: [3, 5]` would set
/// `ants` and `iterations`); a JavaScript reader expects an object there, so every
/// record of the default must be an object in the value too.
fn check_records(what: &str, given: &Value, default: &Value, path: &str) -> Result<()> {
    let (Value::Object(given), Value::Object(default)) = (given, default) else {
        return Ok(());
    };
    for (key, value) in given {
        let Some(expected) = default.get(key) else {
            continue;
        };
        let sub = if path.is_empty() {
            key.clone()
        } else {
            format!("{path}.{key}")
        };
        if expected.is_object() && !value.is_object() && !value.is_null() {
            return Err(Error::Parameter(format!(
                "bad {what} `{sub}`: it needs a plain object {{ … }}, got {}",
                json_kind(value)
            )));
        }
        check_records(what, value, expected, &sub)?;
    }
    Ok(())
}

/// What the key at `path` of a `T` needs, read off the default value: its JSON kind, or
/// for a name the list serde gives when asked for an impossible one.
fn needs_of<T: DeserializeOwned + Serialize + Default>(path: &str) -> Option<String> {
    let default = serde_json::to_value(T::default()).ok()?;
    let mut at = &default;
    for key in path.split('.') {
        at = at.get(key)?;
    }
    let shown = match at.as_f64() {
        // As JavaScript prints it: 1, not 1.0.
        Some(x) if x.fract() == 0.0 && x.abs() < 1e15 => format!("{}", x as i64),
        _ => serde_json::to_string(at).ok()?,
    };
    Some(match at {
        Value::Number(_) => format!("a number (default {shown})"),
        Value::Bool(_) => format!("true or false (default {shown})"),
        Value::Object(_) => "an object".into(),
        Value::Array(_) => format!("an array (default {shown})"),
        Value::String(_) | Value::Null => {
            // Ask serde which names it takes: give it one it cannot know.
            let mut probe = default.clone();
            let mut slot = &mut probe;
            for key in path.split('.') {
                slot = slot.get_mut(key)?;
            }
            *slot = Value::String("\u{1}".into());
            let names = match serde_path_to_error::deserialize::<_, T>(probe) {
                Err(e) => {
                    let msg = e.into_inner().to_string();
                    msg.split_once("expected ")
                        .map(|(_, names)| names.to_string())
                }
                Ok(_) => None,
            };
            let or_null = if at.is_null() { ", or null" } else { "" };
            match names {
                Some(names) => format!("{names}{or_null} (default {shown})"),
                None => format!("a string (default {shown})"),
            }
        }
    })
}

/// serde's messages with Rust's type names said as a JavaScript reader would.
fn plain_serde_message(msg: &str) -> String {
    msg.replace("expected f64", "expected a number")
        .replace("expected u32", "expected an integer in 0..=4294967295")
        .replace("expected u64", "expected an integer ≥ 0")
        .replace("expected usize", "expected an integer ≥ 0")
        .replace("expected u8", "expected an integer in 0..=255")
        .replace("invalid type: map", "invalid type: object")
        .replace("invalid type: sequence", "invalid type: array")
        .replace("invalid type: unit value", "invalid type: null")
        .replace("expected struct ", "expected an object ")
}

fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// Reads a JS value as JSON data, refusing anything JSON cannot say, with the key it was
/// found at. `undefined` values are read as `null` and their keys remembered in
/// [`JsReader::undefined`], so that [`from_value`] can say what they needed.
#[derive(Debug, Default)]
pub struct JsReader {
    /// Keys (dotted paths) whose value was `undefined`.
    pub undefined: Vec<String>,
}

/// How deep an options object may nest (ours nest two or three levels).
const MAX_DEPTH: usize = 16;

impl JsReader {
    /// `value` as JSON data; `what` names the whole in messages (`"search options"`).
    pub fn read(&mut self, what: &str, value: &JsValue) -> Result<Value> {
        self.value(what, "", value, 0)
    }

    fn value(&mut self, what: &str, path: &str, v: &JsValue, depth: usize) -> Result<Value> {
        use wasm_bindgen::JsCast;
        let at = |path: &str| {
            if path.is_empty() {
                what.to_string()
            } else {
                format!("{what}: `{path}`")
            }
        };
        if depth > MAX_DEPTH {
            return Err(Error::Parameter(format!(
                "{} nests deeper than {MAX_DEPTH} levels",
                at(path)
            )));
        }
        if v.is_undefined() {
            self.undefined.push(path.to_string());
            return Ok(Value::Null);
        }
        if v.is_null() {
            return Ok(Value::Null);
        }
        if let Some(b) = v.as_bool() {
            return Ok(Value::Bool(b));
        }
        if let Some(x) = v.as_f64() {
            // Whole numbers as integers, so that integer fields (`ants`, `neighborhood`)
            // take them, as they do from JSON text.
            if x.fract() == 0.0 && x.abs() <= crate::wasm::args::MAX_SAFE_INTEGER {
                return Ok(Value::Number(if x >= 0.0 {
                    (x as u64).into()
                } else {
                    (x as i64).into()
                }));
            }
            return serde_json::Number::from_f64(x)
                .map(Value::Number)
                .ok_or_else(|| {
                    Error::Parameter(format!("{} must be a finite number, got {x}", at(path)))
                });
        }
        if let Some(s) = v.as_string() {
            return Ok(Value::String(s));
        }
        if v.is_bigint() {
            return u64::try_from(v.clone())
                .map(|n| Value::Number(n.into()))
                .map_err(|_| {
                    Error::Parameter(format!("{} is a BigInt outside 0..2^64", at(path)))
                });
        }
        if v.is_function() || v.is_symbol() || !v.is_object() {
            return Err(Error::Parameter(format!(
                "{} must be JSON data (an object, array, string, number, boolean or null), got a {}",
                at(path),
                v.js_typeof().as_string().unwrap_or_default()
            )));
        }
        if js_sys::Array::is_array(v) {
            let array: &js_sys::Array = v.unchecked_ref();
            let mut out = Vec::with_capacity(array.length() as usize);
            for (i, item) in array.iter().enumerate() {
                out.push(self.value(what, &format!("{path}[{i}]"), &item, depth + 1)?);
            }
            return Ok(Value::Array(out));
        }
        let object: &js_sys::Object = v.unchecked_ref();
        // Plain: made by `{ … }` or `Object.create(null)`, so its prototype is null or an
        // `Object.prototype`, the one object whose own prototype is null. (Comparing with
        // this realm's `Object.prototype` would refuse objects from another realm: a
        // worker's message, a `vm` context.)
        let proto: JsValue = js_sys::Object::get_prototype_of(v).into();
        let plain = proto.is_null() || js_sys::Object::get_prototype_of(&proto).is_null();
        if !plain {
            let kind = js_sys::Reflect::get(&proto, &JsValue::from_str("constructor"))
                .ok()
                .and_then(|c| js_sys::Reflect::get(&c, &JsValue::from_str("name")).ok())
                .and_then(|n| n.as_string())
                .filter(|n| !n.is_empty())
                .unwrap_or_else(|| "object of a class".into());
            return Err(Error::Parameter(format!(
                "{} must be a plain object {{ … }}, got a {kind}",
                at(path)
            )));
        }
        let mut out = serde_json::Map::new();
        // Reflect.ownKeys, not Object.keys: it is caught if a Proxy throws (an exception
        // going through wasm would leave the grid argument borrowed for good).
        let keys = js_sys::Reflect::own_keys(object).map_err(|e| {
            Error::Parameter(format!(
                "{}: listing its keys threw: {}",
                at(path),
                js_message(&e)
            ))
        })?;
        for key_js in keys.iter() {
            // Symbol keys are not data.
            let Some(key) = key_js.as_string() else {
                continue;
            };
            let item = js_sys::Reflect::get(v, &key_js).map_err(|e| {
                Error::Parameter(format!(
                    "{}: reading `{key}` threw: {}",
                    at(path),
                    js_message(&e)
                ))
            })?;
            let sub = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            out.insert(key, self.value(what, &sub, &item, depth + 1)?);
        }
        Ok(Value::Object(out))
    }
}

/// Reads a JS options object as a `T` ([`JsReader`], then [`from_value`]); `undefined`
/// and `null` give the defaults.
pub fn options_from_js<T>(what: &str, v: &JsValue) -> Result<T>
where
    T: DeserializeOwned + Serialize + Default,
{
    if v.is_undefined() || v.is_null() {
        return Ok(T::default());
    }
    let mut reader = JsReader::default();
    let value = reader.read(&format!("{what}s"), v)?;
    from_value(what, value, &reader.undefined)
}

// Native only: proptest does not build for wasm32 (`wasm-pack test` compiles this crate's
// unit tests too).
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::grid::Point;
    use crate::planner::{Algorithm, PlannerOptions};
    use crate::search::StepSearch;
    use proptest::prelude::*;
    use serde_json::json;

    fn parse(v: Value) -> Result<PlannerOptions> {
        from_value("search option", v, &[])
    }

    #[test]
    fn good_options_parse_and_bad_ones_name_their_key() {
        let o =
            parse(json!({ "algorithm": "improved", "omega": 2, "aco": { "ants": 3 } })).unwrap();
        assert_eq!((o.omega, o.aco.ants), (2.0, 3));
        for (v, key) in [
            (json!({ "omega": "x" }), "`omega`"),
            (json!({ "aco": { "ants": -1 } }), "`aco.ants`"),
            (json!({ "neighborhood": 5 }), "`neighborhood`"),
            (json!({ "tie": "bogus" }), "`tie`"),
            (json!({ "omgea": 1 }), "omgea"),
            (json!({ "aco": { "antz": 1 } }), "antz"),
        ] {
            let e = parse(v.clone()).unwrap_err().to_string();
            assert!(e.contains(key), "{v}: {e}");
        }
        let e = parse(json!([])).unwrap_err().to_string();
        assert!(e.contains("plain object"), "{e}");
        let e = parse(json!({ "omega": 1.0, "aco": { "ants": 1.5 } }))
            .unwrap_err()
            .to_string();
        assert!(e.contains("`aco.ants`"), "{e}");
    }

    #[test]
    fn undefined_names_what_the_key_needs() {
        let undef = |key: &str| {
            let mut v = json!({});
            let parts: Vec<&str> = key.split('.').collect();
            if parts.len() == 1 {
                v[key] = Value::Null;
            } else {
                v[parts[0]] = json!({ parts[1]: null });
            }
            from_value::<PlannerOptions>("search option", v, &[key.to_string()])
                .unwrap_err()
                .to_string()
        };
        let e = undef("omega");
        assert!(
            e.contains("`omega` is undefined") && e.contains("a number (default 1"),
            "{e}"
        );
        let e = undef("algorithm");
        assert!(e.contains("`bfs`") && e.contains("`milp`"), "{e}");
        let e = undef("cosine");
        assert!(e.contains("true or false"), "{e}");
        let e = undef("aco.seed");
        assert!(
            e.contains("`aco.seed` is undefined") && e.contains("a number"),
            "{e}"
        );
        let e = undef("heuristic");
        assert!(e.contains("`manhattan`") && e.contains("or null"), "{e}");
    }

    fn json_leaf() -> impl Strategy<Value = Value> {
        prop_oneof![
            Just(Value::Null),
            any::<bool>().prop_map(Value::Bool),
            any::<f64>().prop_filter_map("finite", |x| serde_json::Number::from_f64(x)
                .map(Value::Number)),
            (0u64..20_000).prop_map(|n| Value::Number(n.into())),
            prop::sample::select(vec![
                "bfs",
                "astar",
                "improved",
                "aco",
                "milp",
                "fifo",
                "lifo",
                "deferred",
                "strict",
                "manhattan",
                "octile",
                "",
                "x",
            ])
            .prop_map(|s| Value::String(s.into())),
        ]
    }

    fn json_value() -> impl Strategy<Value = Value> {
        json_leaf().prop_recursive(3, 24, 6, |inner| {
            prop_oneof![
                prop::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
                prop::collection::vec((option_key(), inner), 0..6)
                    .prop_map(|kv| Value::Object(kv.into_iter().collect())),
            ]
        })
    }

    fn option_key() -> impl Strategy<Value = String> {
        prop::sample::select(vec![
            "algorithm",
            "neighborhood",
            "heuristic",
            "tie",
            "omega",
            "minCos",
            "cosine",
            "filter",
            "aco",
            "ants",
            "iterations",
            "alpha",
            "beta",
            "rho",
            "q",
            "tau0",
            "seed",
            "bogus",
        ])
        .prop_map(String::from)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(
            std::env::var("PROPTEST_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(512)))]

        /// Random option objects: a result or a clear error, never a panic; whatever
        /// parses is a planner the core accepts or refuses with an error.
        #[test]
        fn random_option_objects_give_options_or_a_clear_error(
            v in prop::collection::vec((option_key(), json_value()), 0..8)
                .prop_map(|kv| Value::Object(kv.into_iter().collect())),
            undefined in prop::collection::vec(option_key(), 0..2),
        ) {
            match from_value::<PlannerOptions>("search option", v.clone(), &undefined) {
                Ok(o) => {
                    let grid = crate::grid::Grid::new(6, 6).unwrap();
                    let (s, g) = (Point::new(0, 0), Point::new(5, 5));
                    // The core validates the ranges; both outcomes are fine, a panic is not.
                    // (A colony is run only when small: 10⁴ ants × 10⁵ iterations is valid.)
                    let small = o.algorithm != Algorithm::Aco
                        || u64::from(o.aco.ants) * u64::from(o.aco.iterations) <= 2_000;
                    if let Ok(mut p) = crate::planner::plan(&grid, s, g, &o) {
                        if small {
                            p.run_to_end();
                        }
                    }
                }
                Err(e) => {
                    let msg = e.to_string();
                    prop_assert!(msg.starts_with("bad search option") || msg.starts_with("unknown search option")
                        || msg.contains("is undefined"), "{}", msg);
                    prop_assert!(!msg.contains("unit value") && !msg.contains("f64"), "{}", msg);
                }
            }
        }
    }
}
