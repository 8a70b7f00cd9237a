//! Reading options objects under `wasm-pack test --node`: the reader written in JavaScript
//! (`read_in_js`, one call a read) against the one written in Rust (`JsReader`, one call a
//! check) on ordinary, odd and hostile values — the same JSON data, the same `undefined`
//! keys, the same refusal word for word, and the same operations seen by Proxies and
//! getters; and `new Search` giving the options of the object as it is now when the same
//! object comes again, changed or not.
#![cfg(target_arch = "wasm32")]

use cosine_astar::wasm::convert::{read_in_js, JsReader};
use cosine_astar::wasm::{JsGrid, Search};
use js_sys::{Array, Function, Reflect};
use serde_json::Value;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;

const WHAT: &str = "search options";

/// Makes case `i` of the list below afresh: `[value, log]`, the log filled by the Proxies'
/// traps and the getters as the value is read. `length` is the number of cases.
const CASES: &str = r#"
const P = (target, log, over = {}) => new Proxy(target, {
  getPrototypeOf(t) { log.push('proto'); return over.proto ? over.proto() : Reflect.getPrototypeOf(t); },
  ownKeys(t) { log.push('keys'); return over.keys ? over.keys() : Reflect.ownKeys(t); },
  get(t, k, r) { log.push('get ' + String(k)); return over.get ? over.get(k) : Reflect.get(t, k, r); },
  getOwnPropertyDescriptor(t, k) { log.push('desc ' + String(k)); return Reflect.getOwnPropertyDescriptor(t, k); },
  has(t, k) { log.push('has ' + String(k)); return Reflect.has(t, k); },
});
const deep = (n) => (n === 0 ? 1 : { a: deep(n - 1) });
const deepArray = (n) => (n === 0 ? [] : [deepArray(n - 1)]);
const cases = [
  () => ({ algorithm: 'astar', neighborhood: 4, tie: 'fifo' }),
  () => ({ algorithm: 'aco', aco: { ants: 3, iterations: 2, seed: 5 } }),
  () => ({}),
  () => ({ s: 'a"b\\c\n\t\u0001\u001f\u007f é 中 😀 \\u0041', [Symbol('x')]: 1, '': { '': [''] } }),
  () => ({ lone: 'a\ud800b', tail: 'x\udc00', pair: '\ud83d\ude00', 'k\ud800': 1, 'k\udc00': 2, end: '\ud83d' }),
  () => ({ n: [-0, 0, 1, -1, 2 ** 53, -(2 ** 53), 2 ** 53 + 2, -(2 ** 53 + 2), 2 ** 64, 1e20, 1e21, -1e21,
    0.1, 5e-324, 1.7976931348623157e308, 123456789.125, 1.5e-7, 4294967296, 4294967295.5] }),
  () => ({ omega: NaN }),
  () => ({ omega: Infinity }),
  () => ({ a: { b: [1, -Infinity] } }),
  () => ({ seed: 0n, b: 18446744073709551615n, c: 5n }),
  () => ({ b: 18446744073709551616n }),
  () => ({ a: [1, -1n] }),
  () => ({ f() {} }),
  () => ({ s: Symbol('s') }),
  () => ({ d: new Date(0) }),
  () => ({ m: new Map() }),
  () => ({ n: new Number(3) }),
  () => Object.assign(Object.create(null), { a: 1, b: Object.create(null) }),
  () => JSON.parse('{"__proto__": {"a": 1}, "b": [1, {"c": null}], "constructor": "x"}'),
  () => ({ u: undefined, a: { b: undefined, c: [undefined, 1] } }),
  () => ({ omega: undefined, tie: 'lifo' }),
  () => undefined,
  () => null,
  () => 'astar',
  () => 4,
  () => true,
  () => [1, 'a', null, [], {}],
  () => deep(15),
  () => deep(16),
  () => deep(17),
  () => deepArray(16),
  () => deepArray(17),
  (log) => ({ get a() { log.push('getter a'); return 1; }, get b() { log.push('getter b'); throw new Error('no b'); }, c: 3 }),
  (log) => ({ x: 1, get a() { log.push('getter a'); throw 'a plain string'; } }),
  (log) => ({ get a() { log.push('getter a'); throw 42; } }),
  (log) => ({ get a() { log.push('getter a'); return { b: 2 }; } }),
  (log) => P({ a: 1, b: { c: 2 }, [Symbol('s')]: 3 }, log),
  (log) => P({ a: 1 }, log, { keys() { throw new TypeError('no keys'); } }),
  (log) => P({ a: 1, b: 2 }, log, { get(k) { throw new RangeError('no ' + String(k)); } }),
  (log) => P({ a: 1 }, log, { keys() { return ['a', 'b', 'a b']; }, get(k) { return k === 'b' ? undefined : k; } }),
  (log) => P([1, 2, 3], log),
  (log) => ({ arr: P([1, { x: 1 }], log), after: 2 }),
  (log) => P({ a: 1 }, log, { proto() { return Map.prototype; } }),
  (log) => P({ a: 1 }, log, { proto() { return null; } }),
  (log) => ({ a: P(new Date(0), log) }),
  () => new (class Foo { constructor() { this.a = 1; } })(),
  () => new (class {})(),
  () => Object.create(Object.create({})),
  () => ({ a: Object.create(Object.create(null)) }),
];
return { length: cases.length, make(i) { const log = []; return [cases[i](log), log]; } };
"#;

/// What a reader made of a value, comparable across the two.
fn shown(r: Result<(Value, Vec<String>), cosine_astar::error::Error>) -> String {
    match r {
        Ok((v, undefined)) => format!("{v:?} undefined {undefined:?}"),
        Err(e) => format!("error: {e}"),
    }
}

fn log_of(log: &JsValue) -> String {
    js_sys::JSON::stringify(log).unwrap().as_string().unwrap()
}

fn both(make: impl Fn() -> (JsValue, JsValue)) -> ((String, String), (String, String)) {
    let (v, log) = make();
    let fast = shown(read_in_js(WHAT, &v).expect("new Function works under node"));
    let fast = (fast, log_of(&log));
    let (v, log) = make();
    let mut reader = JsReader::default();
    let slow = shown(reader.read(WHAT, &v).map(|v| (v, reader.undefined)));
    (fast, (slow, log_of(&log)))
}

#[wasm_bindgen_test]
fn the_js_reader_reads_what_the_rust_reader_reads() {
    let cases = Function::new_no_args(CASES).call0(&JsValue::NULL).unwrap();
    let make_fn: Function = Reflect::get(&cases, &"make".into())
        .unwrap()
        .unchecked_into();
    let n = Reflect::get(&cases, &"length".into())
        .unwrap()
        .as_f64()
        .unwrap() as u32;
    let mut logged = 0;
    for i in 0..n {
        let make = || {
            let pair: Array = make_fn.call1(&cases, &i.into()).unwrap().unchecked_into();
            (pair.get(0), pair.get(1))
        };
        let (fast, slow) = both(make);
        assert_eq!(fast, slow, "case {i}");
        logged += usize::from(fast.1 != "[]");
    }
    // The Proxies and getters did log their operations.
    assert!(logged >= 12, "{logged}");
}

/// A small deterministic generator (xorshift64*), as in tests/wasm.rs.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

const KEYS: [&str; 12] = [
    "algorithm",
    "neighborhood",
    "tie",
    "omega",
    "aco",
    "ants",
    "seed",
    "bogus",
    "__proto__",
    "",
    "a.b",
    "é\u{1F600}",
];

fn random_js(rng: &mut Rng, depth: u32) -> JsValue {
    let numbers = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.5,
        4.0,
        8.0,
        1e21,
        9_007_199_254_740_994.0,
        f64::NAN,
        f64::INFINITY,
        1e-300,
    ];
    let words = ["astar", "lifo", "", "\"q\"\\", "\n", "x"];
    match rng.below(if depth > 3 { 8 } else { 11 }) {
        0 => JsValue::UNDEFINED,
        1 => JsValue::NULL,
        2 => JsValue::from_bool(rng.below(2) == 1),
        3 | 4 => JsValue::from(numbers[rng.below(numbers.len())]),
        5 => JsValue::from_str(words[rng.below(words.len())]),
        6 => js_sys::BigInt::from(rng.next() >> rng.below(64)).into(),
        7 => js_sys::Date::new_0().into(),
        8 => {
            let a = Array::new();
            for _ in 0..rng.below(4) {
                a.push(&random_js(rng, depth + 1));
            }
            a.into()
        }
        _ => random_object(rng, depth + 1),
    }
}

fn random_object(rng: &mut Rng, depth: u32) -> JsValue {
    let o = js_sys::Object::new();
    for _ in 0..rng.below(6) {
        let key = KEYS[rng.below(KEYS.len())];
        Reflect::set(&o, &key.into(), &random_js(rng, depth)).unwrap();
    }
    o.into()
}

#[wasm_bindgen_test]
fn random_values_read_the_same_both_ways() {
    for case in 0..3_000u64 {
        let seed = 0x9e37_79b9_7f4a_7c15 ^ case.wrapping_mul(0x1000_0000_01b3);
        let make = || {
            let mut rng = Rng(seed | 1);
            let v = if rng.below(6) == 0 {
                random_js(&mut rng, 0)
            } else {
                random_object(&mut rng, 0)
            };
            (v, Array::new().into())
        };
        let (fast, slow) = both(make);
        assert_eq!(fast.0, slow.0, "case {case}");
    }
}

fn options_json(s: &Search) -> String {
    js_sys::JSON::stringify(&s.options().unwrap())
        .unwrap()
        .as_string()
        .unwrap()
}

fn thrown<T>(r: Result<T, JsError>) -> String {
    let Err(e) = r else {
        panic!("expected a thrown Error")
    };
    let e: JsValue = e.into();
    String::from(e.dyn_into::<js_sys::Error>().unwrap().message())
}

/// `new Search` keeps the options read from the last text and gives them again when an
/// object reads as the same text: whatever comes between, it gives the options of the
/// object as it is now.
#[wasm_bindgen_test]
fn the_same_options_again_changed_or_not() {
    let grid = JsGrid::empty(6.0, 6.0).unwrap();
    let new =
        |o: &JsValue| Search::new(&grid, 0.0, 0.0, 5.0, 5.0, Some(o.clone().unchecked_into()));
    let parse = |t: &str| js_sys::JSON::parse(t).unwrap();
    let a = parse(r#"{"algorithm":"improved","omega":2,"tie":"lifo"}"#);
    let first = options_json(&new(&a).unwrap());
    assert!(
        first.contains(r#""omega":2"#) && first.contains("lifo"),
        "{first}"
    );
    for _ in 0..3 {
        assert_eq!(options_json(&new(&a).unwrap()), first);
    }
    // An equal object, then the same object changed.
    let b = parse(r#"{"algorithm":"improved","omega":2,"tie":"lifo"}"#);
    assert_eq!(options_json(&new(&b).unwrap()), first);
    Reflect::set(&a, &"omega".into(), &3.0.into()).unwrap();
    let changed = options_json(&new(&a).unwrap());
    assert!(changed.contains(r#""omega":3"#), "{changed}");
    // A refused object in between: the next ones are read as they are.
    Reflect::set(&b, &"bogus".into(), &1.into()).unwrap();
    assert!(thrown(new(&b)).contains("unknown search option `bogus`"));
    assert!(thrown(new(&b)).contains("unknown search option `bogus`"));
    assert_eq!(options_json(&new(&a).unwrap()), changed);
    Reflect::set(&a, &"tie".into(), &JsValue::UNDEFINED).unwrap();
    assert!(thrown(new(&a)).contains("`tie` is undefined"));
    Reflect::set(&a, &"tie".into(), &"lifo".into()).unwrap();
    assert_eq!(options_json(&new(&a).unwrap()), changed);
    // The same text, other types: 2 and 2n both read as 2 (as the Rust reader reads them).
    let big = parse(r#"{"aco":{"seed":2}}"#);
    let s1 = options_json(&new(&big).unwrap());
    let aco = Reflect::get(&big, &"aco".into()).unwrap();
    Reflect::set(&aco, &"seed".into(), &js_sys::BigInt::from(2u64).into()).unwrap();
    assert_eq!(options_json(&new(&big).unwrap()), s1);
    // No options, then the last again.
    assert!(options_json(&Search::new(&grid, 0.0, 0.0, 5.0, 5.0, None).unwrap()).contains("fifo"));
    assert_eq!(options_json(&new(&a).unwrap()), changed);
}

/// A getter that makes a Search of its own while the options are read: both get theirs.
#[wasm_bindgen_test]
fn a_search_made_while_options_are_read_gets_its_own() {
    let grid = JsGrid::empty(6.0, 6.0).unwrap();
    let inner_grid = JsGrid::empty(4.0, 4.0).unwrap();
    let inner_seen = std::rc::Rc::new(std::cell::RefCell::new(Vec::<String>::new()));
    let seen = inner_seen.clone();
    let getter = Closure::<dyn FnMut() -> JsValue>::new(move || {
        // Options that differ from the outer ones, then the outer ones' text again.
        for text in [
            r#"{"algorithm":"bfs"}"#,
            r#"{"tie":"high-g","algorithm":"astar"}"#,
        ] {
            let o = js_sys::JSON::parse(text).unwrap();
            let s = Search::new(&inner_grid, 0.0, 0.0, 3.0, 3.0, Some(o.unchecked_into())).unwrap();
            seen.borrow_mut().push(options_json(&s));
        }
        JsValue::from_str("high-g")
    });
    let outer = js_sys::Object::new();
    Reflect::set(&outer, &"algorithm".into(), &"astar".into()).unwrap();
    let desc = js_sys::Object::new();
    Reflect::set(&desc, &"get".into(), getter.as_ref()).unwrap();
    Reflect::set(&desc, &"enumerable".into(), &JsValue::TRUE).unwrap();
    js_sys::Object::define_property(&outer, &"tie".into(), &desc);
    let plain = js_sys::JSON::parse(r#"{"algorithm":"astar","tie":"high-g"}"#).unwrap();
    let want = options_json(
        &Search::new(
            &grid,
            0.0,
            0.0,
            5.0,
            5.0,
            Some(plain.clone().unchecked_into()),
        )
        .unwrap(),
    );
    for _ in 0..3 {
        let got = Search::new(
            &grid,
            0.0,
            0.0,
            5.0,
            5.0,
            Some(outer.clone().unchecked_into()),
        );
        assert_eq!(options_json(&got.unwrap()), want);
        let again = Search::new(
            &grid,
            0.0,
            0.0,
            5.0,
            5.0,
            Some(plain.clone().unchecked_into()),
        );
        assert_eq!(options_json(&again.unwrap()), want);
    }
    let seen = inner_seen.borrow();
    assert_eq!(seen.len(), 6);
    assert!(
        seen.iter().step_by(2).all(|s| s.contains("bfs")),
        "{seen:?}"
    );
    assert!(
        seen.iter().skip(1).step_by(2).all(|s| *s == want),
        "{seen:?}"
    );
}
