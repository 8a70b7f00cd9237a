//! JS values in: an options or configuration object is read into a [`serde_json::Value`]
//! by [`JsReader`] (or, in one call, by its JavaScript twin [`read_in_js`]), which accepts only what JSON can say (plain objects, arrays, strings,
//! finite numbers, booleans, null; a BigInt where a whole number is wanted) and names the
//! key of anything else (`undefined`, a `Map`, a `Date`, a function, `NaN`). The value is
//! then deserialized by [`from_value`] with the types' own `deny_unknown_fields`, and
//! every error names the option it is about (`aco.ants`). This half is plain Rust, so
//! `cargo test` covers it, property tests included.

use std::any::{Any, TypeId};
use std::cell::RefCell;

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
///
/// This is the reader written in Rust, one call into JavaScript for every check, key and
/// value. [`read_in_js`] does the same reading in one call where it can (its JS is made with
/// `new Function`); [`options_from_js`] takes that route first and this one where code
/// generation from strings is refused.
#[derive(Debug, Default)]
pub struct JsReader {
    /// Keys (dotted paths) whose value was `undefined`.
    pub undefined: Vec<String>,
}

/// How deep an options object may nest (ours nest two or three levels).
const MAX_DEPTH: usize = 16;

/// The refusals of both readers, so that both say exactly the same. `what` names the whole,
/// `path` the key (empty for the whole).
mod refuse {
    use super::js_message;
    use crate::error::Error;
    use wasm_bindgen::prelude::*;

    pub fn at(what: &str, path: &str) -> String {
        if path.is_empty() {
            what.to_string()
        } else {
            format!("{what}: `{path}`")
        }
    }
    pub fn too_deep(what: &str, path: &str) -> Error {
        Error::Parameter(format!(
            "{} nests deeper than {} levels",
            at(what, path),
            super::MAX_DEPTH
        ))
    }
    pub fn not_finite(what: &str, path: &str, x: f64) -> Error {
        Error::Parameter(format!(
            "{} must be a finite number, got {x}",
            at(what, path)
        ))
    }
    pub fn big(what: &str, path: &str) -> Error {
        Error::Parameter(format!("{} is a BigInt outside 0..2^64", at(what, path)))
    }
    /// `type_of`: the value's `typeof`.
    pub fn not_data(what: &str, path: &str, type_of: &str) -> Error {
        Error::Parameter(format!(
            "{} must be JSON data (an object, array, string, number, boolean or null), got a {type_of}",
            at(what, path),
        ))
    }
    /// `proto`: the prototype of the object, whose constructor's name is said.
    pub fn not_plain(what: &str, path: &str, proto: &JsValue) -> Error {
        let kind = js_sys::Reflect::get(proto, &JsValue::from_str("constructor"))
            .ok()
            .and_then(|c| js_sys::Reflect::get(&c, &JsValue::from_str("name")).ok())
            .and_then(|n| n.as_string())
            .filter(|n| !n.is_empty())
            .unwrap_or_else(|| "object of a class".into());
        Error::Parameter(format!(
            "{} must be a plain object {{ … }}, got a {kind}",
            at(what, path)
        ))
    }
    pub fn keys_threw(what: &str, path: &str, e: &JsValue) -> Error {
        Error::Parameter(format!(
            "{}: listing its keys threw: {}",
            at(what, path),
            js_message(e)
        ))
    }
    pub fn get_threw(what: &str, path: &str, key: &str, e: &JsValue) -> Error {
        Error::Parameter(format!(
            "{}: reading `{key}` threw: {}",
            at(what, path),
            js_message(e)
        ))
    }
}

impl JsReader {
    /// `value` as JSON data; `what` names the whole in messages (`"search options"`).
    pub fn read(&mut self, what: &str, value: &JsValue) -> Result<Value> {
        self.value(what, "", value, 0)
    }

    fn value(&mut self, what: &str, path: &str, v: &JsValue, depth: usize) -> Result<Value> {
        use wasm_bindgen::JsCast;
        if depth > MAX_DEPTH {
            return Err(refuse::too_deep(what, path));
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
                .ok_or_else(|| refuse::not_finite(what, path, x));
        }
        if let Some(s) = v.as_string() {
            return Ok(Value::String(s));
        }
        if v.is_bigint() {
            return u64::try_from(v.clone())
                .map(|n| Value::Number(n.into()))
                .map_err(|_| refuse::big(what, path));
        }
        if v.is_function() || v.is_symbol() || !v.is_object() {
            let type_of = v.js_typeof().as_string().unwrap_or_default();
            return Err(refuse::not_data(what, path, &type_of));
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
            return Err(refuse::not_plain(what, path, &proto));
        }
        let mut out = serde_json::Map::new();
        // Reflect.ownKeys, not Object.keys: it is caught if a Proxy throws (an exception
        // going through wasm would leave the grid argument borrowed for good).
        let keys =
            js_sys::Reflect::own_keys(object).map_err(|e| refuse::keys_threw(what, path, &e))?;
        for key_js in keys.iter() {
            // Symbol keys are not data.
            let Some(key) = key_js.as_string() else {
                continue;
            };
            let item = js_sys::Reflect::get(v, &key_js)
                .map_err(|e| refuse::get_threw(what, path, &key, &e))?;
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

/// The reader of [`read_in_js`]: [`JsReader::value`] step for step in JavaScript (the same
/// operations on the value in the same order: a Proxy sees the same traps, a getter runs as
/// often), which writes JSON text instead of handing each key and value to wasm. Rust
/// still says every refusal: the reader returns the text, or `[0, text, undefinedPaths]`
/// when some values were `undefined`, or where [`JsReader`] stops, `[code, path, …]`:
/// 1 too deep, 2 a number that is not finite (`x`), 3 a BigInt outside 0..2^64, 4 not
/// JSON data (its `typeof`), 5 not a plain object (its prototype), 6 `Reflect.ownKeys`
/// threw (the exception), 7 reading a key threw (the key, the exception). What throws
/// through `JsReader` (a Proxy's `getPrototypeOf` trap, an array's getter) throws through
/// here too.
///
/// Text as `JsReader` reads it: a whole number up to 2^53 is written as an integer,
/// any other as a float (`1e20` as `100000000000000000000.0`, so that serde reads a
/// float, as `JsReader` makes one); a BigInt as its digits; strings escaped for JSON, a
/// lone surrogate becoming U+FFFD as it does in every string wasm-bindgen hands to Rust.
const READER_JS: &str = r#"
const getProto = Object.getPrototypeOf, ownKeys = Reflect.ownKeys, get = Reflect.get;
const isArray = Array.isArray, isInteger = Number.isInteger, abs = Math.abs;
const MAX_DEPTH = 16, TWO_53 = 9007199254740992, TWO_64 = 18446744073709551616n;
// What is read is kept as tokens: the primitives as they are, objects and arrays between
// markers, keys before their values. Equal tokens make equal text.
const OBJ = {}, ARR = {}, END = {}, UNDEF = {};
const quote = (s) => {
  let out = '"', from = 0;
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    if (c >= 0x20 && c !== 0x22 && c !== 0x5c && (c < 0xd800 || c > 0xdfff)) continue;
    let rep;
    if (c === 0x22) rep = '\\"';
    else if (c === 0x5c) rep = '\\\\';
    else if (c < 0x20) rep = '\\u00' + (c < 0x10 ? '0' : '') + c.toString(16);
    else if (c <= 0xdbff && i + 1 < s.length && (s.charCodeAt(i + 1) & 0xfc00) === 0xdc00) { i++; continue; }
    else rep = '\ufffd';
    out += s.slice(from, i) + rep;
    from = i + 1;
  }
  return out + s.slice(from) + '"';
};
const text = (t) => {
  let i = 0;
  const val = () => {
    const x = t[i++];
    if (x === OBJ || x === ARR) {
      let s = '';
      while (t[i] !== END) s += (s ? ',' : '') + (x === OBJ ? quote(t[i++]) + ':' : '') + val();
      i++;
      return x === OBJ ? '{' + s + '}' : '[' + s + ']';
    }
    if (x === null || x === UNDEF) return 'null';
    const ty = typeof x;
    if (ty === 'string') return quote(x);
    if (ty === 'boolean') return x ? 'true' : 'false';
    if (ty === 'bigint' || (isInteger(x) && abs(x) <= TWO_53)) return '' + x;
    const s = '' + x;
    return isInteger(x) && s.indexOf('e') < 0 ? s + '.0' : s;
  };
  return val();
};
// The path of the keys being read, as JsReader writes it.
const pathOf = (st) => {
  let p = '';
  for (const k of st.keys) p = typeof k === 'number' ? p + '[' + k + ']' : p === '' ? k : p + '.' + k;
  return p;
};
// One token: compared with the last read's while they agree, copied from the first difference.
const emit = (st, x) => {
  if (st.toks === null) {
    if (st.pos < st.base.length && st.base[st.pos] === x) { st.pos++; return; }
    st.toks = st.base.slice(0, st.pos);
  }
  st.toks.push(x);
  st.pos++;
};
// false when reading stops (st.fail says why).
const value = (st, v, depth) => {
  if (depth > MAX_DEPTH) { st.fail = [1, pathOf(st)]; return false; }
  if (v === undefined) { (st.undef || (st.undef = [])).push(pathOf(st)); emit(st, UNDEF); return true; }
  if (v === null) { emit(st, null); return true; }
  const t = typeof v;
  if (t === 'boolean' || t === 'string') { emit(st, v); return true; }
  if (t === 'number') {
    if (v - v !== 0) { st.fail = [2, pathOf(st), v]; return false; }
    emit(st, v);
    return true;
  }
  if (t === 'bigint') {
    if (v >= 0n && v < TWO_64) { emit(st, v); return true; }
    st.fail = [3, pathOf(st)];
    return false;
  }
  if (t !== 'object') { st.fail = [4, pathOf(st), t]; return false; }
  if (isArray(v)) {
    // The length is read twice, as JsReader does (Vec::with_capacity, then Array::iter).
    v.length;
    const n = v.length >>> 0;
    emit(st, ARR);
    for (let i = 0; i < n; i++) {
      st.keys.push(i);
      if (!value(st, v[i], depth + 1)) return false;
      st.keys.pop();
    }
    emit(st, END);
    return true;
  }
  const proto = getProto(v);
  if (!(proto === null || getProto(proto) === null)) { st.fail = [5, pathOf(st), proto]; return false; }
  let keys;
  try { keys = ownKeys(v); } catch (e) { st.fail = [6, pathOf(st), e]; return false; }
  emit(st, OBJ);
  for (let k = 0; k < keys.length; k++) {
    const key = keys[k];
    if (typeof key !== 'string') continue;
    let item;
    try { item = get(v, key); } catch (e) { st.fail = [7, pathOf(st), key, e]; return false; }
    emit(st, key);
    st.keys.push(key);
    if (!value(st, item, depth + 1)) return false;
    st.keys.pop();
  }
  emit(st, END);
  return true;
};
// The last text handed to Rust, its tokens, and the kind of options Rust read from it.
let last = '', lastToks = [], lastKind = 0, answer;
return {
  // `kind`: 0, or the kind of options Rust keeps the value of the last text for. Returns 1
  // when the text is that one again, else 0 with the answer left for `take()`.
  read(v, kind) {
    // (A getter may make a Search of its own, which reads options too: each call has its
    // own state, and compares with what was last when it began.)
    const base = lastToks, baseText = last;
    const st = { keys: [], undef: null, fail: null, toks: null, pos: 0, base };
    if (!value(st, v, 0)) { answer = st.fail; return 0; }
    const same = st.toks === null && st.pos === base.length;
    const t = same ? baseText : text(st.toks);
    if (st.undef) { answer = [0, t, st.undef]; return 0; }
    if (same && kind !== 0 && kind === lastKind && base === lastToks) return 1;
    last = t;
    lastToks = same ? base : st.toks;
    lastKind = kind;
    answer = t;
    return 0;
  },
  take() {
    const r = answer;
    answer = undefined;
    return r;
  },
};
"#;

#[wasm_bindgen]
extern "C" {
    /// The global `Function` constructor, to make [`Reader`] once.
    #[wasm_bindgen(js_name = Function)]
    type ReaderMaker;
    #[wasm_bindgen(constructor, js_class = "Function", catch)]
    fn new(body: &str) -> std::result::Result<ReaderMaker, JsValue>;
    #[wasm_bindgen(method, js_name = call, catch)]
    fn make(this: &ReaderMaker, this_arg: &JsValue) -> std::result::Result<Reader, JsValue>;

    /// What [`READER_JS`] returns.
    type Reader;
    /// Not `catch`: what throws through [`JsReader`] throws through here.
    #[wasm_bindgen(method, js_name = read)]
    fn read(this: &Reader, v: &JsValue, kind: u32) -> u32;
    /// The answer of the last `read` that returned 0.
    #[wasm_bindgen(method, js_name = take)]
    fn take(this: &Reader) -> JsValue;
}

/// The options read from the reader's last text, which [`options_from_js`] gives again
/// when the next object reads as the same text (the reader answers 1): `from_value` of the
/// same text is the same value.
struct Kept {
    /// The kind of options, as the reader was told it (an index into [`KINDS`], plus 1).
    kind: u32,
    value: Box<dyn Any>,
}

thread_local! {
    /// None where `new Function` is refused (a Content-Security-Policy without
    /// `unsafe-eval`): [`options_from_js`] then reads with [`JsReader`].
    static READER: Option<Reader> = ReaderMaker::new(READER_JS)
        .and_then(|m| m.make(&JsValue::NULL))
        .ok();
    /// What the reader's last text was read as, if it was.
    static KEPT: RefCell<Option<Kept>> = const { RefCell::new(None) };
    /// The kinds of options read so far: the type and its name in messages.
    static KINDS: RefCell<Vec<(TypeId, String)>> = const { RefCell::new(Vec::new()) };
}

/// The number of the kind `T` read as `what` (1, 2, …).
fn kind_of<T: 'static>(what: &str) -> u32 {
    KINDS.with(|kinds| {
        let mut kinds = kinds.borrow_mut();
        let ty = TypeId::of::<T>();
        let at = match kinds.iter().position(|(t, w)| *t == ty && w == what) {
            Some(at) => at,
            None => {
                kinds.push((ty, what.to_string()));
                kinds.len() - 1
            }
        };
        at as u32 + 1
    })
}

/// What [`JsReader::read`] gives for `value` (the JSON data, or the same refusal, and the
/// keys that were `undefined`), read in one call into JavaScript; `None` where that
/// reader could not be made (no `new Function`). `tests/wasm_options.rs` compares the two on
/// random and hostile values, Proxies counting their traps included.
pub fn read_in_js(what: &str, value: &JsValue) -> Option<Result<(Value, Vec<String>)>> {
    let r = READER
        .with(|r| r.as_ref().map(|r| (r.read(value, 0), r.take())))?
        .1;
    if r.is_string() {
        // The reader's last text is this one now, which nothing was read as.
        KEPT.with(|k| k.borrow_mut().take());
    }
    Some(answer(what, r))
}

/// The data or the refusal of [`READER_JS`]'s answer `r`.
fn answer(what: &str, r: JsValue) -> Result<(Value, Vec<String>)> {
    use wasm_bindgen::JsCast;
    let parse = |text: Option<String>| {
        serde_json::from_str::<Value>(text.as_deref().unwrap_or_default()).map_err(|e| {
            Error::Parameter(format!("{what}: cannot read the text of the options: {e}"))
        })
    };
    if let Some(text) = r.as_string() {
        return Ok((parse(Some(text))?, Vec::new()));
    }
    let r: js_sys::Array = r.unchecked_into();
    let code = r.get(0).as_f64().unwrap_or_default() as u32;
    if code == 0 {
        let undefined: js_sys::Array = r.get(2).unchecked_into();
        let undefined = undefined
            .iter()
            .map(|p| p.as_string().unwrap_or_default())
            .collect();
        return Ok((parse(r.get(1).as_string())?, undefined));
    }
    let path = r.get(1).as_string().unwrap_or_default();
    Err(match code {
        1 => refuse::too_deep(what, &path),
        2 => refuse::not_finite(what, &path, r.get(2).as_f64().unwrap_or(f64::NAN)),
        3 => refuse::big(what, &path),
        4 => refuse::not_data(what, &path, &r.get(2).as_string().unwrap_or_default()),
        5 => refuse::not_plain(what, &path, &r.get(2)),
        6 => refuse::keys_threw(what, &path, &r.get(2)),
        _ => refuse::get_threw(
            what,
            &path,
            &r.get(2).as_string().unwrap_or_default(),
            &r.get(3),
        ),
    })
}

/// Reads a JS options object as a `T` ([`read_in_js`], or [`JsReader`] where that cannot
/// be, then [`from_value`]); `undefined` and `null` give the defaults.
///
/// Options that read as the same text as the last ones (the same keys and values: the
/// page and a loop of searches pass the same object again and again) are not parsed again:
/// the reader says so and the value read from that text is given again.
pub fn options_from_js<T>(what: &str, v: &JsValue) -> Result<T>
where
    T: DeserializeOwned + Serialize + Default + Clone + 'static,
{
    if v.is_undefined() || v.is_null() {
        return Ok(T::default());
    }
    let kind = kind_of::<T>(what);
    let kept = KEPT.with(|k| k.borrow().as_ref().is_some_and(|k| k.kind == kind));
    let read = READER.with(|r| {
        r.as_ref()
            .map(|r| match r.read(v, if kept { kind } else { 0 }) {
                1 => None,
                _ => Some(r.take()),
            })
    });
    let whole = || format!("{what}s");
    let r = match read {
        None => {
            let mut reader = JsReader::default();
            let value = reader.read(&whole(), v)?;
            return from_value(what, value, &reader.undefined);
        }
        // The text of the kept options again (the reader answers 1 only for the kind of
        // options kept, and only Rust changes what is kept, right after each answer).
        Some(None) => {
            return KEPT.with(|k| {
                k.borrow()
                    .as_ref()
                    .filter(|k| k.kind == kind)
                    .and_then(|k| k.value.downcast_ref::<T>().cloned())
                    .ok_or_else(|| {
                        Error::Parameter(format!("{}: the options read last are lost", whole()))
                    })
            })
        }
        Some(Some(r)) => r,
    };
    let text = r.is_string();
    if text {
        KEPT.with(|k| k.borrow_mut().take());
    }
    let (value, undefined) = answer(&whole(), r)?;
    let options: T = from_value(what, value, &undefined)?;
    if text {
        KEPT.with(|k| {
            *k.borrow_mut() = Some(Kept {
                kind,
                value: Box::new(options.clone()),
            })
        });
    }
    Ok(options)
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
