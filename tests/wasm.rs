//! The JS-facing façade under `wasm-pack test --node`: every function, its errors, the
//! golden record replayed in wasm, stepping against run(), and wasm memory over 10,000
//! searches. (Native `cargo test` compiles this file to nothing; the façade's plain-Rust
//! layer has its own native tests in src/wasm/.)
#![cfg(target_arch = "wasm32")]

#[path = "common/golden.rs"]
#[allow(dead_code)] // the native test uses the rest
mod golden;

use cosine_astar::search::Event;
use cosine_astar::wasm::search::{step_info, EventKind, NO_CELL};
use cosine_astar::wasm::{version, JsGrid, Search, StepInfo};
use js_sys::{Array, Object, Reflect, Uint32Array, Uint8ClampedArray};
use serde_json::Value;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;

const RECORD: &str = include_str!("golden/wasm_events.json");

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

fn num(v: &JsValue, key: &str) -> f64 {
    get(v, key)
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

fn opt_num(v: &JsValue, key: &str) -> Option<f64> {
    let x = get(v, key);
    assert!(!x.is_undefined(), "{key} missing");
    x.as_f64()
}

/// The message of the JS Error that `r` throws; fails if it succeeds or throws a non-Error.
fn thrown<T>(r: Result<T, JsError>) -> String {
    let Err(e) = r else {
        panic!("expected a thrown Error")
    };
    let e: JsValue = e.into();
    let e = e.dyn_into::<js_sys::Error>().expect("a JS Error");
    String::from(e.message())
}

fn to_arg(v: JsValue) -> cosine_astar::wasm::OptionsArg {
    v.unchecked_into()
}

fn js(json: &str) -> JsValue {
    js_sys::JSON::parse(json).unwrap()
}

fn grid16() -> JsGrid {
    JsGrid::random(
        16.0,
        16.0,
        golden::RATE,
        JsValue::from(golden::SEED as f64),
        golden::START.0 as f64,
        golden::START.1 as f64,
        golden::GOAL.0 as f64,
        golden::GOAL.1 as f64,
    )
    .unwrap()
}

fn search(grid: &JsGrid, options: &str) -> Search {
    let (s, g) = (golden::START, golden::GOAL);
    Search::new(
        grid,
        s.0 as f64,
        s.1 as f64,
        g.0 as f64,
        g.1 as f64,
        Some(to_arg(js(options))),
    )
    .unwrap()
}

/// The core event that a `last` object describes.
fn event_from_js(v: &JsValue) -> Event {
    let kind = get(v, "kind").as_string().unwrap();
    let cell = || num(v, "cell") as u32;
    match kind.as_str() {
        "open" => Event::Open {
            cell: cell(),
            parent: opt_num(v, "parent").map(|p| p as u32),
            g: num(v, "g"),
            h: num(v, "h"),
            f: num(v, "f"),
        },
        "expand" => Event::Expand {
            cell: cell(),
            g: num(v, "g"),
            h: num(v, "h"),
            f: num(v, "f"),
        },
        "update" => Event::Update {
            cell: cell(),
            parent: num(v, "parent") as u32,
            g: num(v, "g"),
            h: num(v, "h"),
            f: num(v, "f"),
        },
        "filter" => Event::Filter {
            cell: cell(),
            cos: num(v, "cos"),
        },
        "release" => Event::Release {
            cell: cell(),
            g: num(v, "g"),
            f: num(v, "f"),
        },
        "found" => Event::Found {
            length: num(v, "length"),
            cells: num(v, "cells") as u32,
        },
        "exhausted" => Event::Exhausted,
        "ant-move" => Event::AntMove {
            ant: num(v, "ant") as u32,
            cell: cell(),
        },
        "ant-done" => Event::AntDone {
            ant: num(v, "ant") as u32,
            length: opt_num(v, "length"),
        },
        "iteration" => Event::Iteration {
            index: num(v, "index") as u32,
            best: opt_num(v, "best"),
        },
        other => panic!("unknown event kind {other}"),
    }
}

fn u32s(a: &JsValue) -> Vec<u32> {
    a.dyn_ref::<Uint32Array>().expect("a Uint32Array").to_vec()
}

fn record() -> Value {
    serde_json::from_str(RECORD).unwrap()
}

// ---------------------------------------------------------------- Grid

#[wasm_bindgen_test]
fn grid_empty_random_and_cells() {
    let mut g = JsGrid::empty(7.0, 3.0).unwrap();
    assert_eq!((g.width(), g.height(), g.blocked_count()), (7, 3, 0));
    g.set_blocked(6.0, 2.0, JsValue::TRUE).unwrap();
    assert!(g.is_blocked(6.0, 2.0).unwrap() && !g.is_blocked(5.0, 2.0).unwrap());
    let copy = g.duplicate().unwrap();
    g.set_blocked(6.0, 2.0, JsValue::FALSE).unwrap();
    assert!(copy.is_blocked(6.0, 2.0).unwrap() && !g.is_blocked(6.0, 2.0).unwrap());

    // Same cells as the native build (the record holds the native map text).
    let rec = record();
    assert_eq!(grid16().to_map(), rec["map"].as_str().unwrap());
    let r = JsGrid::random(10.0, 10.0, 0.3, JsValue::from(5.0), 0.0, 0.0, 9.0, 9.0).unwrap();
    assert_eq!(r.blocked_count(), 30);
    assert!(!r.is_blocked(0.0, 0.0).unwrap() && !r.is_blocked(9.0, 9.0).unwrap());
    // A BigInt seed gives the same map as the equal number.
    let big = JsGrid::random(10.0, 10.0, 0.3, JsValue::from(5u64), 0.0, 0.0, 9.0, 9.0).unwrap();
    assert_eq!(big.to_map(), r.to_map());
    let huge = JsGrid::random(10.0, 10.0, 0.3, JsValue::from(u64::MAX), 0.0, 0.0, 9.0, 9.0);
    assert_eq!(huge.unwrap().blocked_count(), 30);
}

#[wasm_bindgen_test]
fn grid_map_text_round_trip() {
    let text = "type octile\nheight 2\nwidth 3\nmap\n.@.\nT..\n";
    let g = JsGrid::from_map(JsValue::from_str(text)).unwrap();
    assert_eq!((g.width(), g.height(), g.blocked_count()), (3, 2, 2));
    let again = JsGrid::from_map(JsValue::from_str(&g.to_map())).unwrap();
    assert_eq!(again.to_map(), g.to_map());
}

#[wasm_bindgen_test]
fn grid_blocked_bits_are_the_cells_row_major_high_bit_first() {
    // 3×3: blocked (1,0), (0,1), (2,2): cells 1, 3, 8 → 0b0101_0000, 0b1000_0000 (padded).
    let text = "type octile\nheight 3\nwidth 3\nmap\n.@.\n@..\n..@\n";
    let g = JsGrid::from_map(JsValue::from_str(text)).unwrap();
    assert_eq!(g.blocked_bits(), vec![0b0101_0000, 0b1000_0000]);
    assert_eq!(JsGrid::empty(16.0, 1.0).unwrap().blocked_bits(), vec![0, 0]);
}

#[wasm_bindgen_test]
fn grid_errors_are_clear_and_leave_it_usable() {
    let msg = thrown(JsGrid::empty(0.0, 5.0));
    assert!(
        msg.contains("width must be an integer in 1..=4096, got 0"),
        "{msg}"
    );
    assert!(thrown(JsGrid::empty(5.0, 4097.0)).contains("height"));
    assert!(thrown(JsGrid::empty(1.5, 5.0)).contains("got 1.5"));
    assert!(thrown(JsGrid::empty(f64::NAN, 5.0)).contains("NaN"));
    let rnd =
        |rate: f64, seed: JsValue, sx: f64| JsGrid::random(5.0, 5.0, rate, seed, sx, 0.0, 4.0, 4.0);
    assert!(thrown(rnd(1.0, 1.into(), 0.0)).contains("obstacle rate must be in [0, 1)"));
    assert!(thrown(rnd(f64::INFINITY, 1.into(), 0.0)).contains("obstacle rate"));
    assert!(thrown(rnd(0.2, (-1).into(), 0.0)).contains("seed"));
    assert!(thrown(rnd(0.2, 0.5.into(), 0.0)).contains("seed"));
    assert!(thrown(rnd(0.2, JsValue::from_str("x"), 0.0)).contains("seed"));
    assert!(thrown(rnd(0.2, 1.into(), 5.0)).contains("outside the 5×5 grid"));
    let bad = thrown(JsGrid::from_map(JsValue::from_str(
        "type octile\nheight 2\nwidth 3\nmap\n.@.\n",
    )));
    assert!(bad.starts_with("line "), "{bad}");
    assert!(thrown(JsGrid::from_map(JsValue::from(3))).contains("must be a string"));
    let mut g = JsGrid::empty(3.0, 3.0).unwrap();
    assert!(thrown(g.is_blocked(3.0, 0.0)).contains("outside the 3×3 grid"));
    assert!(thrown(g.set_blocked(-1.0, 0.0, JsValue::TRUE)).contains("cell x must be an integer"));
    g.set_blocked(1.0, 1.0, JsValue::TRUE).unwrap();
    assert_eq!(g.blocked_count(), 1);
}

// ---------------------------------------------------------------- Search

#[wasm_bindgen_test]
fn search_errors_are_clear_and_leave_everything_usable() {
    let mut grid = JsGrid::empty(8.0, 8.0).unwrap();
    grid.set_blocked(3.0, 3.0, JsValue::TRUE).unwrap();
    let new =
        |sx: f64, gx: f64, opts: &str| Search::new(&grid, sx, 0.0, gx, 3.0, Some(to_arg(js(opts))));
    assert!(thrown(new(8.0, 7.0, "{}")).contains("start (8, 0) is outside the 8×8 grid"));
    assert!(thrown(new(0.0, 3.0, "{}")).contains("goal (3, 3) is on a blocked cell"));
    assert!(thrown(new(-2.0, 7.0, "{}")).contains("start x must be an integer"));
    assert!(thrown(new(0.0, 7.0, r#"{"bogus":1}"#)).contains("unknown search option `bogus`"));
    let nested = thrown(new(0.0, 7.0, r#"{"algorithm":"aco","aco":{"ant":3}}"#));
    assert!(
        nested.contains("unknown search option `aco.ant`"),
        "{nested}"
    );
    assert!(thrown(new(0.0, 7.0, r#"{"algorithm":"a*"}"#)).contains("unknown variant `a*`"));
    assert!(thrown(new(0.0, 7.0, r#"{"neighborhood":6}"#)).contains("must be 4 or 8"));
    assert!(thrown(new(0.0, 7.0, r#"{"minCos":2}"#)).contains("c_min"));
    assert!(thrown(new(0.0, 7.0, r#"{"omega":-1}"#)).contains("ω (omega)"));
    assert!(thrown(new(0.0, 7.0, r#"[1]"#)).contains("options must be a plain object"));
    let nan = Object::new();
    Reflect::set(&nan, &"omega".into(), &f64::NAN.into()).unwrap();
    let msg = thrown(Search::new(
        &grid,
        0.0,
        0.0,
        7.0,
        7.0,
        Some(to_arg(nan.into())),
    ));
    assert!(
        msg.contains("`omega` must be a finite number, got NaN"),
        "{msg}"
    );
    // Defaults for undefined options.
    let mut s = Search::new(&grid, 0.0, 0.0, 7.0, 7.0, None).unwrap();
    assert!(thrown(s.step(Some(-1.0))).contains("step count"));
    assert!(thrown(s.step(Some(0.5))).contains("step count"));
    assert!(thrown(s.seek(f64::NAN)).contains("event index"));
    assert!(thrown(s.inspect(9.0, 0.0)).contains("outside the 8×8 grid"));
    assert!(thrown(s.paint(Some(Object::new().unchecked_into())))
        .contains("ImageData of the grid's size"));
    let msg = thrown(s.image());
    assert!(msg.contains("browser only"), "{msg}");
    // Still usable after every error above.
    let run = s.run().unwrap();
    assert_eq!(get(&run, "found"), JsValue::TRUE);
    assert_eq!(num(&run, "length"), 14.0);
}

#[wasm_bindgen_test]
fn step_reports_what_changed() {
    let grid = JsGrid::empty(5.0, 5.0).unwrap();
    let mut s = Search::new(
        &grid,
        0.0,
        0.0,
        4.0,
        4.0,
        Some(to_arg(js(r#"{"algorithm":"astar"}"#))),
    )
    .unwrap();
    let c = s.step(None).unwrap();
    assert_eq!(num(&c, "events"), 1.0);
    assert_eq!(u32s(&get(&c, "opened")), vec![0]);
    assert!(get(&c, "current").is_null() && get(&c, "found").is_null());
    let last = get(&c, "last");
    assert_eq!(get(&last, "kind"), JsValue::from_str("open"));
    assert!(get(&last, "parent").is_null());
    let c2 = s.step(Some(3.0)).unwrap();
    // The same object, refreshed in place.
    assert!(Object::is(&c, &c2));
    assert_eq!(num(&c, "events"), 3.0);
    assert_eq!(u32s(&get(&c, "closed")), vec![0]);
    assert_eq!(u32s(&get(&c, "opened")), vec![1, 5]);
    assert_eq!(num(&c, "current"), 0.0);
    assert_eq!(get(&get(&c, "last"), "kind"), JsValue::from_str("open"));
    assert_eq!(num(&get(&c, "last"), "cell"), 5.0);
    assert_eq!(num(&get(&c, "last"), "parent"), 0.0);
    let to_json = get(&c, "toJSON").dyn_into::<js_sys::Function>().unwrap();
    let snap = to_json.call0(&c).unwrap();
    assert!(Array::is_array(&get(&snap, "opened")));
    assert_eq!(s.event_index(), 4.0);
    assert_eq!(num(&s.step(Some(0.0)).unwrap(), "events"), 0.0);
    let end = s.step(Some(1e9)).unwrap();
    assert_eq!(get(&end, "finished"), JsValue::TRUE);
    assert_eq!(get(&end, "found"), JsValue::TRUE);
    assert_eq!(get(&get(&end, "last"), "kind"), JsValue::from_str("found"));
    assert_eq!(num(&get(&end, "last"), "length"), 8.0);
    assert_eq!(num(&s.step(None).unwrap(), "events"), 0.0);
}

#[wasm_bindgen_test]
fn states_view_inspect_counters_and_path() {
    let grid = grid16();
    let mut s = search(&grid, r#"{"algorithm":"improved","filter":"deferred"}"#);
    let view = s.states();
    assert_eq!(view.length(), 256);
    let blocked = (0..256).filter(|&i| view.get_index(i) == 1).count() as u32;
    assert_eq!(blocked, grid.blocked_count());
    s.step(Some(30.0)).unwrap();
    // The view is live: it shows the steps done since it was taken.
    let fresh = s.states();
    assert_eq!(view.to_vec(), fresh.to_vec());
    assert!(view.to_vec().contains(&3) && view.to_vec().contains(&2));
    let (sx, sy) = golden::START;
    let info = s.inspect(sx as f64, sy as f64).unwrap();
    assert_eq!(get(&info, "state"), JsValue::from_str("closed"));
    assert_eq!(num(&info, "g"), 0.0);
    assert!(get(&info, "parent").is_null());
    for key in ["h", "cos", "cosTerm", "f", "x", "y"] {
        assert!(get(&info, key).as_f64().is_some(), "{key}");
    }
    let far = s.inspect(15.0, 0.0).unwrap();
    assert!(get(&far, "g").is_null() && get(&far, "f").is_null());
    let c = s.counters().unwrap();
    assert_eq!(num(&c, "events"), 30.0);
    assert!(num(&c, "expanded") >= 1.0 && num(&c, "openSize") >= 1.0);
    assert!(get(&c, "pathLength").is_null() && get(&c, "found").is_null());
    assert_eq!(get(&c, "finished"), JsValue::FALSE);
    assert_eq!(s.path().length(), 0);
    let run = s.run().unwrap();
    let path = s.path().to_vec();
    let pairs = Array::from(&get(&run, "path"));
    assert_eq!(pairs.length() as usize, path.len());
    let first = Array::from(&pairs.get(0));
    assert_eq!(
        (first.get(0).as_f64(), first.get(1).as_f64()),
        (Some(sx as f64), Some(sy as f64))
    );
    assert_eq!(path[0], sy * 16 + sx);
    assert!(num(&run, "micros") >= 0.0);
    let counters = get(&run, "counters");
    assert_eq!(num(&counters, "pathLength"), num(&run, "length"));
    assert_eq!(get(&counters, "found"), JsValue::TRUE);
    // Path cells are painted as state 5 in a freshly taken view.
    let states = s.states().to_vec();
    assert!(path.iter().all(|&c| states[c as usize] == 5));
}

#[wasm_bindgen_test]
fn reset_and_seek_replay_the_same_states() {
    let grid = grid16();
    let mut s = search(&grid, r#"{"algorithm":"improved","filter":"deferred"}"#);
    s.step(Some(57.0)).unwrap();
    let at57 = s.states().to_vec();
    let inspect57 = js_sys::JSON::stringify(&s.inspect(3.0, 7.0).unwrap()).unwrap();
    s.step(Some(40.0)).unwrap();
    assert_eq!(s.seek(57.0).unwrap(), 57.0);
    assert_eq!(s.states().to_vec(), at57);
    assert_eq!(
        js_sys::JSON::stringify(&s.inspect(3.0, 7.0).unwrap()).unwrap(),
        inspect57
    );
    let end = s.seek(1e9).unwrap();
    assert_eq!(end, s.event_index());
    assert_eq!(get(&s.counters().unwrap(), "finished"), JsValue::TRUE);
    s.reset().unwrap();
    assert_eq!(s.event_index(), 0.0);
    let blank = s.states().to_vec();
    assert!(blank.iter().all(|&b| b <= 1));
    assert_eq!(s.seek(57.0).unwrap(), 57.0);
    assert_eq!(s.states().to_vec(), at57);
}

#[wasm_bindgen_test]
fn paint_options_describe_and_version() {
    let grid = JsGrid::empty(3.0, 2.0).unwrap();
    let mut s = Search::new(
        &grid,
        0.0,
        0.0,
        2.0,
        1.0,
        Some(to_arg(js(r#"{"tie":"lifo"}"#))),
    )
    .unwrap();
    s.run().unwrap();
    let image = Object::new();
    let data = Uint8ClampedArray::new_with_length(3 * 2 * 4);
    Reflect::set(&image, &"width".into(), &3.into()).unwrap();
    Reflect::set(&image, &"height".into(), &2.into()).unwrap();
    Reflect::set(&image, &"data".into(), &data).unwrap();
    let back = s.paint(Some(image.clone().unchecked_into())).unwrap();
    assert!(Object::is(&back, &image));
    let px = data.to_vec();
    assert_eq!(&px[0..4], &cosine_astar::wasm::paint::START);
    assert_eq!(&px[20..24], &cosine_astar::wasm::paint::GOAL);
    let path_px = cosine_astar::wasm::paint::PALETTE[5];
    assert!(px.chunks(4).filter(|p| *p == path_px).count() >= 2);
    assert!(s.describe().contains("tie-break lifo"));
    let opts = s.options().unwrap();
    assert_eq!(get(&opts, "algorithm"), JsValue::from_str("astar"));
    assert_eq!(get(&opts, "neighborhood"), JsValue::from(4));
    assert!(get(&opts, "heuristic").is_null());
    assert_eq!((s.width(), s.height()), (3, 2));
    assert_eq!(Array::from(&s.goal()).get(0), JsValue::from(2));
    assert_eq!(version(), env!("CARGO_PKG_VERSION"));
}

// ---------------------------------------------------------------- same as native

#[wasm_bindgen_test]
fn wasm_replays_the_native_golden_record() {
    let rec = record();
    let grid = grid16();
    assert_eq!(grid.to_map(), rec["map"].as_str().unwrap());
    for run in rec["runs"].as_array().unwrap() {
        let options = run["options"].to_string();
        let mut s = search(&grid, &options);
        assert_eq!(s.describe(), run["describe"].as_str().unwrap());
        let mut lines = Vec::new();
        loop {
            let c = s.step(Some(1.0)).unwrap();
            if num(&c, "events") == 0.0 {
                break;
            }
            lines.push(golden::event_line(&event_from_js(&get(&c, "last"))));
        }
        let expected: Vec<&str> = run["events"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l.as_str().unwrap())
            .collect();
        assert_eq!(lines.len(), expected.len(), "{options}: number of events");
        for (i, (got, want)) in lines.iter().zip(&expected).enumerate() {
            assert_eq!(got, want, "{options}: event {i}");
        }
        assert_eq!(
            golden::path_line(&s.path().to_vec()),
            run["path"].as_str().unwrap()
        );
        let c = s.counters().unwrap();
        for (key, want) in run["counters"].as_object().unwrap() {
            assert_eq!(num(&c, key), want.as_f64().unwrap(), "{options}: {key}");
        }
        assert_eq!(get(&c, "found").as_bool(), run["found"].as_bool());
        match run["length"].as_f64() {
            Some(len) => assert!((num(&c, "pathLength") - len).abs() < 1e-9),
            None => assert!(get(&c, "pathLength").is_null()),
        }
    }
}

/// The step-info view of `s` as read from JS, checked to have its length.
fn info(s: &Search) -> Vec<u32> {
    let v = s.step_info().to_vec();
    assert_eq!(v.len(), StepInfo::Len as usize);
    v
}

/// What a `StepChanges` object says, as the numbers of the step-info view.
fn info_of_changes(c: &JsValue) -> Vec<u32> {
    let last = get(c, "last");
    let (kind, cell) = if last.is_null() {
        (EventKind::None as u32, NO_CELL)
    } else {
        let e = event_from_js(&last);
        (EventKind::of(&e) as u32, e.cell().unwrap_or(NO_CELL))
    };
    let found = match get(c, "found").as_bool() {
        None => 0,
        Some(false) => 1,
        Some(true) => 2,
    };
    vec![
        num(c, "events") as u32,
        kind,
        cell,
        opt_num(c, "current").map_or(NO_CELL, |x| x as u32),
        u32::from(get(c, "finished") == JsValue::TRUE),
        found,
    ]
}

#[wasm_bindgen_test]
fn step_one_gives_the_events_of_step_and_the_view_what_step_changes_says() {
    let rec = record();
    let grid = grid16();
    for run in rec["runs"].as_array().unwrap() {
        let options = run["options"].to_string();
        let mut stepped = search(&grid, &options);
        let mut one = search(&grid, &options);
        // Before the first event: nothing done, nothing known.
        assert_eq!(
            info(&one),
            step_info(&Default::default()).to_vec(),
            "{options}"
        );
        let events = run["events"].as_array().unwrap();
        // The one search's StepChanges object, held from a step(0) before the first event:
        // stepOne refreshes it (its lists filled in when read), read here every few events.
        let held = one.step(Some(0.0)).unwrap();
        let json = |c: &JsValue| js_sys::JSON::stringify(c).unwrap();
        for (i, want) in events.iter().enumerate() {
            let c = stepped.step(Some(1.0)).unwrap();
            let kind = one.step_one();
            if i % 3 != 1 {
                assert_eq!(
                    json(&held),
                    json(&c),
                    "{options}: StepChanges after event {i}"
                );
                assert_eq!(u32s(&get(&held, "opened")), u32s(&get(&c, "opened")));
            }
            let view = info(&one);
            // The golden event's kind and cell, through the number and the view.
            let e = event_from_js(&get(&c, "last"));
            assert_eq!(
                golden::event_line(&e),
                want.as_str().unwrap(),
                "{options}: {i}"
            );
            assert_eq!(kind, EventKind::of(&e), "{options}: event {i}");
            assert_eq!(view, info_of_changes(&c), "{options}: event {i}");
            // The StepChanges object of the one search says the same as step(1)'s.
            let c2 = one.step(Some(0.0)).unwrap();
            let mut after = info_of_changes(&c);
            after[StepInfo::Events as usize] = 0;
            assert_eq!(info_of_changes(&c2), after, "{options}: event {i}");
            assert_eq!(
                u32s(&get(&c2, "opened")),
                Vec::<u32>::new(),
                "step(0) clears the lists"
            );
            assert_eq!(info(&one), after, "step(0) refreshes the view");
        }
        // At the end: nothing more, the view says so.
        assert_eq!(one.step_one(), EventKind::None, "{options}");
        let end = info(&one);
        assert_eq!(end[StepInfo::Events as usize], 0);
        assert_eq!(end[StepInfo::Finished as usize], 1);
        assert_eq!(
            end[StepInfo::Found as usize],
            if run["found"].as_bool() == Some(true) {
                2
            } else {
                1
            },
            "{options}"
        );
        assert_eq!(one.path().to_vec(), stepped.path().to_vec());
        assert_eq!(one.states().to_vec(), stepped.states().to_vec());
        // Every other call that moves the search refreshes the view from its record.
        let changes = |s: &mut Search| info_of_changes(&s.step(Some(0.0)).unwrap());
        one.seek(3.0).unwrap();
        let v = info(&one);
        assert_eq!(v, changes(&mut one), "{options}: seek");
        one.reset().unwrap();
        let v = info(&one);
        assert_eq!(v, changes(&mut one), "{options}: reset");
        assert_eq!(v[StepInfo::Kind as usize], EventKind::None as u32);
        one.run().unwrap();
        let v = info(&one);
        assert_eq!(v, changes(&mut one), "{options}: run");
        assert_eq!(v[StepInfo::Finished as usize], 1);
    }
}

#[wasm_bindgen_test]
fn stepping_one_event_at_a_time_ends_like_run() {
    let grid = grid16();
    for options in golden::CASES {
        let mut stepped = search(&grid, options);
        let mut n = 0;
        while get(&stepped.step(None).unwrap(), "finished") != JsValue::TRUE {
            n += 1;
        }
        let mut whole = search(&grid, options);
        let run = whole.run().unwrap();
        let a = js_sys::JSON::stringify(&stepped.counters().unwrap()).unwrap();
        let b = js_sys::JSON::stringify(&get(&run, "counters")).unwrap();
        assert_eq!(a, b, "{options}");
        assert_eq!(stepped.path().to_vec(), whole.path().to_vec(), "{options}");
        assert_eq!(
            stepped.states().to_vec(),
            whole.states().to_vec(),
            "{options}"
        );
        assert_eq!(n + 1, stepped.event_index() as usize);
    }
}

// ---------------------------------------------------------------- memory

fn memory_bytes() -> f64 {
    let memory = wasm_bindgen::memory().unchecked_into::<js_sys::WebAssembly::Memory>();
    memory
        .buffer()
        .unchecked_into::<js_sys::ArrayBuffer>()
        .byte_length() as f64
}

#[wasm_bindgen_test]
fn ten_thousand_searches_do_not_grow_wasm_memory() {
    let algorithms = ["astar", "improved", "bfs", "dijkstra", "cp-astar"];
    // Warm up with the largest searches an 80×80 map allows (every cell reached), so the
    // allocator has seen the high-water mark of each buffer.
    for algorithm in algorithms {
        let grid = JsGrid::empty(80.0, 80.0).unwrap();
        let options = format!(r#"{{"algorithm":"{algorithm}","filter":"deferred","tie":"low-g"}}"#);
        let mut s = Search::new(&grid, 0.0, 0.0, 79.0, 79.0, Some(to_arg(js(&options)))).unwrap();
        s.step(Some(10.0)).unwrap();
        s.run().unwrap();
    }
    // The same 5,000 searches twice: the second pass needs no memory the first did not.
    // (Freed planners are kept for the next search with the same options,
    // `session::POOL_CELLS`, each with the buffers of the largest search it ran; the first
    // pass lets them reach those sizes.)
    let mut after_first = 0.0;
    let mut found = 0;
    for i in 0..10_000u32 {
        let i_map = i % 5_000;
        let rate = 0.10 + 0.05 * f64::from(i_map % 6);
        let grid = JsGrid::random(
            80.0,
            80.0,
            rate,
            JsValue::from(f64::from(i_map)),
            0.0,
            0.0,
            79.0,
            79.0,
        )
        .unwrap();
        let options = format!(
            r#"{{"algorithm":"{}","filter":"deferred"}}"#,
            algorithms[i_map as usize % algorithms.len()]
        );
        let mut s = Search::new(&grid, 0.0, 0.0, 79.0, 79.0, Some(to_arg(js(&options)))).unwrap();
        // Use the whole API once per search, as the page would.
        s.step(Some(10.0)).unwrap();
        let _ = s.states();
        let _ = s.inspect(1.0, 0.0).unwrap();
        if get(&s.run().unwrap(), "found") == JsValue::TRUE {
            found += 1;
        }
        let _ = s.path();
        let _ = s.counters().unwrap();
        if i == 4_999 {
            after_first = memory_bytes();
        }
        // `s` and `grid` drop here: the same as calling free() from JS.
    }
    assert!(found > 5_000, "only {found} maps had a path");
    // A leak of even one allocation per search (dlmalloc's smallest chunk is 16 bytes)
    // would add > 78 KiB over the 5,000 searches of the second pass; one 64 KiB page is
    // allowed for the allocator placing a buffer differently.
    let grown = memory_bytes() - after_first;
    assert!(
        grown <= 65_536.0,
        "wasm memory grew by {grown} bytes over the same 5,000 searches run again"
    );
}

// ---------------------------------------------------------------- hardening (issue 9)

#[wasm_bindgen_test]
fn set_blocked_takes_only_booleans_and_0_or_1() {
    let mut g = JsGrid::empty(4.0, 4.0).unwrap();
    for bad in [
        JsValue::from_str("yes"),
        Object::new().into(),
        Array::new().into(),
        JsValue::from(2.0),
        JsValue::from(0.5),
        JsValue::UNDEFINED,
        JsValue::NULL,
        JsValue::from(f64::NAN),
    ] {
        let msg = thrown(g.set_blocked(1.0, 1.0, bad.clone()));
        assert!(
            msg.contains("setBlocked needs true or false (or 1 or 0)"),
            "{bad:?}: {msg}"
        );
        assert!(!g.is_blocked(1.0, 1.0).unwrap(), "{bad:?} changed the cell");
    }
    g.set_blocked(1.0, 1.0, JsValue::from(1.0)).unwrap();
    assert!(g.is_blocked(1.0, 1.0).unwrap());
    g.set_blocked(1.0, 1.0, JsValue::from(0.0)).unwrap();
    assert!(!g.is_blocked(1.0, 1.0).unwrap());
    g.set_blocked(1.0, 1.0, JsValue::TRUE).unwrap();
    assert_eq!(g.blocked_count(), 1);
}

fn with_key(key: &str, value: &JsValue) -> JsValue {
    let o = Object::new();
    Reflect::set(&o, &key.into(), value).unwrap();
    o.into()
}

#[wasm_bindgen_test]
fn options_must_be_plain_objects_of_json_data() {
    let grid = JsGrid::empty(8.0, 8.0).unwrap();
    let new = |opts: JsValue| Search::new(&grid, 0.0, 0.0, 7.0, 7.0, Some(to_arg(opts)));
    let map: JsValue = js_sys::Map::new().into();
    let date: JsValue = js_sys::Date::new_0().into();
    let regexp: JsValue = js_sys::RegExp::new("a", "").into();
    for (opts, says) in [
        (map.clone(), "got a Map"),
        (date, "got a Date"),
        (regexp, "got a RegExp"),
        (JsValue::from_str("astar"), "got a string"),
        (JsValue::from(4.0), "got a number"),
        (with_key("aco", &Array::new().into()), "`aco`"),
        (with_key("aco", &map), "`aco` must be a plain object"),
        (
            with_key("omega", &js_sys::Function::new_no_args("")),
            "`omega`",
        ),
        (
            with_key("omega", &JsValue::from(f64::INFINITY)),
            "`omega` must be a finite number",
        ),
        (with_key("tie", &JsValue::from(1.0)), "`tie`"),
    ] {
        let Err(e) = new(opts) else {
            panic!("{says}: no error")
        };
        let msg = thrown::<()>(Err(e));
        assert!(msg.contains(says), "{says}: {msg}");
    }
    // Objects without a prototype are plain too.
    let bare: Object = Object::create(&JsValue::NULL.unchecked_into::<Object>());
    Reflect::set(&bare, &"algorithm".into(), &"bfs".into()).unwrap();
    let s = new(bare.into()).unwrap();
    assert!(
        s.describe().to_lowercase().contains("bfs"),
        "{}",
        s.describe()
    );
}

#[wasm_bindgen_test]
fn an_undefined_option_names_itself_and_what_it_needs() {
    let grid = JsGrid::empty(8.0, 8.0).unwrap();
    let new = |opts: JsValue| Search::new(&grid, 0.0, 0.0, 7.0, 7.0, Some(to_arg(opts)));
    let msg = thrown(new(with_key("omega", &JsValue::UNDEFINED)));
    assert!(
        msg.contains("search option `omega` is undefined: it needs a number (default 1)"),
        "{msg}"
    );
    assert!(!msg.contains("unit value"), "{msg}");
    let msg = thrown(new(with_key("algorithm", &JsValue::UNDEFINED)));
    assert!(
        msg.contains("`algorithm` is undefined") && msg.contains("`improved`"),
        "{msg}"
    );
    let aco = with_key("seed", &JsValue::UNDEFINED);
    let msg = thrown(new(with_key("aco", &aco)));
    assert!(msg.contains("`aco.seed` is undefined"), "{msg}");
    // A BigInt seed is still a seed.
    let aco = with_key("seed", &js_sys::BigInt::from(7u64).into());
    let s = new(with_key("aco", &aco)).unwrap();
    assert_eq!(
        get(&get(&s.options().unwrap(), "aco"), "seed").as_f64(),
        Some(7.0)
    );
}

/// A small deterministic generator (xorshift64*), so a failure can be replayed.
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
    fn pick<'a>(&mut self, xs: &[&'a str]) -> &'a str {
        xs[self.below(xs.len())]
    }
}

const KEYS: [&str; 18] = [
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
    "rho",
    "q",
    "tau0",
    "seed",
    "bogus",
    "__proto__",
];
const WORDS: [&str; 12] = [
    "bfs",
    "astar",
    "improved",
    "aco",
    "milp",
    "lifo",
    "deferred",
    "octile",
    "",
    "constructor",
    "toString",
    "x",
];

fn random_js(rng: &mut Rng, depth: u32) -> JsValue {
    let numbers = [
        0.0,
        1.0,
        -1.0,
        0.5,
        4.0,
        8.0,
        3.0,
        1e9,
        f64::NAN,
        f64::INFINITY,
        10_000.0,
    ];
    match rng.below(if depth > 2 { 9 } else { 13 }) {
        0 => JsValue::UNDEFINED,
        1 => JsValue::NULL,
        2 => JsValue::from_bool(rng.below(2) == 1),
        3 | 4 => JsValue::from(numbers[rng.below(numbers.len())]),
        5 | 6 => JsValue::from_str(rng.pick(&WORDS)),
        7 => js_sys::BigInt::from(rng.next() >> rng.below(64)).into(),
        8 => js_sys::Symbol::for_("s").into(),
        9 => js_sys::Map::new().into(),
        10 => js_sys::Date::new_0().into(),
        11 => {
            let a = Array::new();
            for _ in 0..rng.below(3) {
                a.push(&random_js(rng, depth + 1));
            }
            a.into()
        }
        _ => random_object(rng, depth + 1),
    }
}

fn random_object(rng: &mut Rng, depth: u32) -> JsValue {
    let o = Object::new();
    for _ in 0..rng.below(6) {
        let key = rng.pick(&KEYS);
        Reflect::set(&o, &key.into(), &random_js(rng, depth)).unwrap();
    }
    o.into()
}

#[wasm_bindgen_test]
fn random_option_objects_give_a_search_or_a_clear_error() {
    let cases: u64 = option_env!("WASM_FUZZ_CASES")
        .and_then(|n| n.parse().ok())
        .unwrap_or(2_000);
    let grid = JsGrid::random(12.0, 12.0, 0.2, JsValue::from(5.0), 0.0, 0.0, 11.0, 11.0).unwrap();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut made, mut refused) = (0, 0);
    for case in 0..cases {
        let opts = if rng.below(8) == 0 {
            random_js(&mut rng, 0)
        } else {
            random_object(&mut rng, 0)
        };
        let shown = js_sys::JSON::stringify(&opts)
            .ok()
            .and_then(|s| s.as_string())
            .unwrap_or_default();
        match Search::new(&grid, 0.0, 0.0, 11.0, 11.0, Some(to_arg(opts))) {
            Ok(mut s) => {
                made += 1;
                // Bounded work: a valid colony may have 10⁴ ants × 10⁵ iterations.
                s.step(Some(200.0)).unwrap();
                let _ = s.counters().unwrap();
                let _ = s.options().unwrap();
            }
            Err(e) => {
                refused += 1;
                let e: JsValue = e.into();
                let msg = String::from(e.dyn_into::<js_sys::Error>().unwrap().message());
                assert!(
                    !msg.is_empty() && !msg.contains("unit value") && !msg.contains("f64"),
                    "case {case} {shown}: {msg}"
                );
            }
        }
    }
    assert!(
        made > cases / 20 && refused > cases / 4,
        "{made} made, {refused} refused"
    );
}

#[wasm_bindgen_test]
fn out_of_memory_is_a_clear_error_and_leaves_everything_usable() {
    let grid = JsGrid::empty(4096.0, 4096.0).unwrap();
    let mut alive = Vec::new();
    let msg = loop {
        match Search::new(
            &grid,
            0.0,
            0.0,
            4095.0,
            4095.0,
            Some(to_arg(js(r#"{"algorithm":"bfs"}"#))),
        ) {
            Ok(s) => alive.push(s),
            Err(e) => break thrown::<()>(Err(e)),
        }
        assert!(
            alive.len() < 64,
            "4 GB of wasm memory should be exhausted long before"
        );
    };
    assert!(
        msg.starts_with("out of memory: ") && msg.contains("MB needed"),
        "{msg}"
    );
    assert!(alive.len() >= 2, "only {} searches fitted", alive.len());
    // The searches made before are still usable, and so is the grid.
    let last = alive.last_mut().unwrap();
    assert_eq!(last.step(Some(10.0)).map(|_| ()).ok(), Some(()));
    assert!(last.event_index() >= 10.0);
    assert_eq!(grid.width(), 4096);
    // Freeing them makes room again.
    alive.clear();
    let mut s = Search::new(
        &grid,
        0.0,
        0.0,
        4095.0,
        4095.0,
        Some(to_arg(js(r#"{"algorithm":"bfs"}"#))),
    )
    .unwrap();
    s.step(Some(100.0)).unwrap();
}

#[wasm_bindgen_test]
fn results_say_whether_the_path_is_guaranteed_shortest() {
    let verdict = |w: f64, h: f64, opts: &str| {
        let grid = JsGrid::empty(w, h).unwrap();
        let mut s = Search::new(&grid, 0.0, 0.0, w - 1.0, h - 1.0, Some(to_arg(js(opts)))).unwrap();
        let a = s.admissibility().unwrap();
        let run = s.run().unwrap();
        assert_eq!(get(&run, "admissible"), get(&a, "admissible"), "{opts}");
        let reason = get(&a, "reason").as_string().unwrap();
        assert!(!reason.is_empty(), "{opts}");
        (
            get(&a, "admissible").as_bool().unwrap(),
            get(&a, "alternative"),
        )
    };
    assert!(verdict(20.0, 20.0, r#"{"algorithm":"astar"}"#).0);
    assert!(verdict(20.0, 20.0, r#"{"algorithm":"bfs"}"#).0);
    let (ok, alternative) = verdict(20.0, 20.0, r#"{"algorithm":"aco"}"#);
    assert!(!ok && alternative.as_string().is_some());
    let (ok, _) = verdict(
        20.0,
        20.0,
        r#"{"algorithm":"astar","neighborhood":8,"heuristic":"manhattan"}"#,
    );
    assert!(!ok, "Manhattan overestimates on 8-connected grids");
    // CP-A*'s 0.001·|cross| outgrows a tie-breaker on a large grid.
    assert!(!verdict(400.0, 400.0, r#"{"algorithm":"cp-astar"}"#).0);
    let (ok, alternative) = verdict(20.0, 20.0, r#"{"algorithm":"dijkstra"}"#);
    assert!(ok && alternative.is_null());
}

// ---------------------------------------------------------------- results built in JS

/// `run()` and `counters()` build their objects in JS from numbers in wasm memory
/// (`src/wasm/built.rs`); they are exactly the objects of the JSON route (the same keys in
/// the same order, the same values), checked here against `JSON.parse` of the serde JSON of
/// the same results, computed natively by a `Session` on the same grid: before the first
/// event, midway, at the end, for every planner, found and not found, on a grid large
/// enough that wasm memory grows between calls.
#[wasm_bindgen_test]
fn results_built_in_js_are_the_json_results() {
    use cosine_astar::admissible::admissibility;
    use cosine_astar::planner::PlannerOptions;
    use cosine_astar::search::StepSearch;
    use cosine_astar::wasm::convert::{to_json, RunResult, SearchCounters};
    use cosine_astar::wasm::session::{Session, StepRecord};
    let text = |v: &JsValue| String::from(js_sys::JSON::stringify(v).unwrap());
    let parsed = |json: String| text(&js_sys::JSON::parse(&json).unwrap());
    let mut walled = JsGrid::empty(16.0, 16.0).unwrap();
    for x in 0..16 {
        walled
            .set_blocked(f64::from(x), 8.0, JsValue::TRUE)
            .unwrap();
    }
    let grids = [grid16(), walled, JsGrid::empty(300.0, 300.0).unwrap()];
    let mut compared = 0;
    for grid in &grids {
        let (w, h) = (grid.width(), grid.height());
        let (s, g) = if w == 16 {
            (golden::START, golden::GOAL)
        } else {
            ((0, 0), (w - 1, h - 1))
        };
        let (s, g) = if grid.is_blocked(1.0, 8.0).unwrap() {
            ((0, 0), (15, 15))
        } else {
            (s, g)
        };
        for options in golden::CASES {
            let opts: PlannerOptions = serde_json::from_str(options).unwrap();
            if w > 16 && opts.algorithm == cosine_astar::planner::Algorithm::Aco {
                continue;
            }
            let core = grid.core();
            let (sp, gp) = (
                cosine_astar::grid::Point::new(s.0, s.1),
                cosine_astar::grid::Point::new(g.0, g.1),
            );
            let mut native = Session::new(core, sp, gp, opts).unwrap();
            let mut rec = StepRecord::default();
            let mut ours = Search::new(
                grid,
                s.0 as f64,
                s.1 as f64,
                g.0 as f64,
                g.1 as f64,
                Some(to_arg(js(options))),
            )
            .unwrap();
            for k in [0.0, 7.0] {
                ours.step(Some(k)).unwrap();
                native.step(k as u32, &mut rec);
                let c = SearchCounters::of(&native.search().counters(), native.search());
                assert_eq!(
                    text(&ours.counters().unwrap()),
                    parsed(to_json(&c).unwrap()),
                    "{options} after {k}"
                );
            }
            let run = ours.run().unwrap();
            let outcome = native.run(&mut rec);
            let admissible = admissibility(core, sp, gp, native.options()).admissible;
            let want = RunResult::of(&outcome, native.search(), num(&run, "micros"), admissible);
            assert_eq!(text(&run), parsed(to_json(&want).unwrap()), "{options}");
            let c = SearchCounters::of(&native.search().counters(), native.search());
            assert_eq!(
                text(&ours.counters().unwrap()),
                parsed(to_json(&c).unwrap()),
                "{options} at the end"
            );
            // A second run() of a finished search gives the same result again.
            let again = ours.run().unwrap();
            Reflect::set(&again, &"micros".into(), &get(&run, "micros")).unwrap();
            assert_eq!(text(&again), text(&run), "{options}: run again");
            compared += 1;
        }
    }
    assert!(compared >= 24, "{compared}");
    // Both outcomes were seen: a path and none.
    let none = grids[1].core();
    assert!(cosine_astar::planner::plan(
        none,
        cosine_astar::grid::Point::new(0, 0),
        cosine_astar::grid::Point::new(15, 15),
        &PlannerOptions::default()
    )
    .unwrap()
    .run_to_end()
    .length
    .is_none());
}

/// A search shares its grid's cells instead of copying them, and still searches the grid as
/// it was when it was made: an edit of the `Grid` afterwards does not reach the search, nor
/// an edit of the search (`setBlocked`) the `Grid`; a search made after the edit sees it.
/// Searches made one after another on one grid (reusing a freed search's planner) give the
/// events of the first.
#[wasm_bindgen_test]
fn a_search_keeps_the_grid_it_was_made_on() {
    let mut grid = JsGrid::empty(10.0, 10.0).unwrap();
    let mut before = Search::new(&grid, 0.0, 0.0, 9.0, 0.0, None).unwrap();
    for y in 0..9 {
        grid.set_blocked(5.0, f64::from(y), JsValue::TRUE).unwrap();
    }
    let mut after = Search::new(&grid, 0.0, 0.0, 9.0, 0.0, None).unwrap();
    assert_eq!(num(&before.run().unwrap(), "length"), 9.0);
    assert_eq!(num(&after.run().unwrap(), "length"), 27.0);
    assert_eq!(
        before.states().get_index(5),
        5,
        "the old search's grid has no wall"
    );
    // An edit of a search stays in it.
    after.set_blocked(1.0, 1.0, JsValue::TRUE).unwrap();
    assert!(!grid.is_blocked(1.0, 1.0).unwrap());
    grid.set_blocked(5.0, 0.0, JsValue::FALSE).unwrap();
    assert_eq!(num(&after.run().unwrap(), "length"), 27.0);
    drop((before, after));
    // New searches on the same grid, one after the other, step through the same events.
    let trace = |grid: &JsGrid| {
        let mut s = Search::new(
            grid,
            0.0,
            9.0,
            9.0,
            0.0,
            Some(to_arg(js(r#"{"tie":"lifo"}"#))),
        )
        .unwrap();
        let mut events = Vec::new();
        loop {
            let c = s.step(Some(1.0)).unwrap();
            if num(&c, "events") == 0.0 {
                break events;
            }
            events.push(String::from(
                js_sys::JSON::stringify(&get(&c, "last")).unwrap(),
            ));
        }
    };
    let first = trace(&grid);
    assert!(first.len() > 20);
    assert_eq!(trace(&grid), first);
    assert_eq!(trace(&grid.duplicate().unwrap()), first);
}
