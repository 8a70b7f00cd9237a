//! The façade's `Experiment` class and `Search.milp().unwrap()` under `wasm-pack test --node`:
//! the same numbers as the core run natively in the same process, clear errors.
#![cfg(target_arch = "wasm32")]

use cosine_astar::experiment::{Experiment, ExperimentConfig};
use cosine_astar::wasm::experiment::{parse_config, JsExperiment};
use cosine_astar::wasm::{JsGrid, Search};
use wasm_bindgen::{JsCast, JsError, JsValue};
use wasm_bindgen_test::wasm_bindgen_test as test;

fn js(text: &str) -> JsValue {
    js_sys::JSON::parse(text).unwrap()
}

fn opts(text: &str) -> Option<cosine_astar::wasm::OptionsArg> {
    Some(js(text).unchecked_into())
}

fn get(v: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

fn message(e: JsError) -> String {
    let v: JsValue = e.into();
    String::from(v.dyn_into::<js_sys::Error>().unwrap().message())
}

fn new_err(config: JsValue) -> String {
    match JsExperiment::new(config) {
        Ok(_) => panic!("expected an error"),
        Err(e) => message(e),
    }
}

const SMALL: &str = r#"{"size": 20, "rates": [0.2, 0.3], "maps": 3, "seed": 7, "pairs": "random",
  "algorithms": ["bfs", "astar", "improved-strict", "improved-deferred"], "minBatchUs": 0, "batches": 1}"#;

/// Rows as JSON text, times left out (the only thing that may differ). Compared as JS
/// values: both sides were written by serde_json and read by `JSON.parse`.
fn untimed(rows: &JsValue) -> String {
    let rows: js_sys::Array = rows.clone().dyn_into().unwrap();
    for row in rows.iter() {
        let row: js_sys::Object = row.dyn_into().unwrap();
        for key in ["mean_time_us", "time_ratio_vs_astar"] {
            js_sys::Reflect::delete_property(&row, &key.into()).unwrap();
        }
    }
    js_sys::JSON::stringify(&rows).unwrap().as_string().unwrap()
}

#[test]
fn experiment_steps_to_the_native_numbers() {
    let mut exp = JsExperiment::new(js(SMALL)).unwrap();
    assert_eq!((exp.done(), exp.total(), exp.finished()), (0, 6, false));
    let mut steps = 0;
    while exp.step().unwrap() {
        steps += 1;
        assert_eq!(exp.done(), steps);
    }
    assert!(exp.finished() && steps == 6);
    assert!(!exp.step().unwrap(), "a finished experiment does nothing");

    let js_report = exp.report().unwrap();
    let text = js_sys::JSON::stringify(&js_report)
        .unwrap()
        .as_string()
        .unwrap();
    let report: serde_json::Value = serde_json::from_str(&text).unwrap();
    let rows = &report["rows"];
    assert_eq!(rows.as_array().unwrap().len(), 8);
    let bfs = &rows[0];
    assert_eq!(bfs["algorithm"], "bfs");
    assert_eq!(bfs["success_rate"], 1.0);
    assert_eq!(bfs["mean_deviation"], 0.0);
    assert!(
        bfs["mean_time_us"].as_f64().unwrap() >= 0.0,
        "timed with performance.now()"
    );
    assert_eq!(report["details"].as_array().unwrap().len(), 8);
    assert!(report["description"]
        .as_str()
        .unwrap()
        .starts_with("tie-break fifo"));
    assert!(exp.describe().contains("performance.now()"));

    // The core, natively in this process, without a clock: the same rows but for times.
    let mut native = Experiment::new(parse_config(SMALL).unwrap()).unwrap();
    while native.step(None).unwrap().is_some() {}
    let native = js(&serde_json::to_string(&native.report().rows).unwrap());
    let page = untimed(&get(&js_report, "rows"));
    assert_eq!(page, untimed(&native));
    assert!(
        page.contains(r#""success_rate":0.6666666666666666"#),
        "strict fails on one map: {page}"
    );

    let csv = exp.csv();
    assert!(
        csv.starts_with("rate,algorithm,maps,success_rate,"),
        "{csv}"
    );
    assert_eq!(csv.lines().count(), 9);
}

#[test]
fn experiment_config_defaults_and_errors() {
    let exp = JsExperiment::new(JsValue::UNDEFINED).unwrap();
    assert_eq!(exp.total(), 600, "the paper's 6 rates × 100 maps");
    let config = exp.config().unwrap();
    assert_eq!(get(&config, "size").as_f64(), Some(80.0));
    assert_eq!(ExperimentConfig::default().maps, 100);

    let e = new_err(js(r#"{"sise": 20}"#));
    assert!(e.contains("unknown experiment config key `sise`"), "{e}");
    let e = new_err(js(r#"{"options": {"omgea": 2}}"#));
    assert!(
        e.contains("unknown experiment config key `options.omgea`"),
        "{e}"
    );
    let e = new_err(js(r#"{"rates": [0.2, 1.2]}"#));
    assert!(e.contains("obstacle rates must be in [0, 1)"), "{e}");
    let e = new_err(js(r#"{"size": 1}"#));
    assert!(e.contains("size must be in 2..="), "{e}");
    let e = new_err(js(r#"{"pairs": "diagonal"}"#));
    assert!(e.contains("unknown variant `diagonal`"), "{e}");
    let e = new_err(js(r#"{"algorithms": ["astra"]}"#));
    assert!(
        e.contains("`algorithms[0]`") && e.contains("unknown algorithm `astra`"),
        "{e}"
    );
    let e = new_err(js("[1, 2]"));
    assert!(e.contains("must be a plain object"), "{e}");
    let e = new_err(JsValue::from_f64(3.0));
    assert!(e.contains("must be a plain object"), "{e}");
    let e = new_err(js_sys::Map::new().into());
    assert!(e.contains("got a Map"), "{e}");
    let undef = js_sys::Object::new();
    js_sys::Reflect::set(&undef, &"maps".into(), &JsValue::UNDEFINED).unwrap();
    let e = new_err(undef.into());
    assert!(
        e.contains("experiment config key `maps` is undefined: it needs a number (default 100)"),
        "{e}"
    );
    let e = new_err(js(r#"{"options": {"aco": [1, 2]}}"#));
    assert!(e.contains("`options.aco`: it needs a plain object"), "{e}");
    // A BigInt seed is a seed, as for the search options.
    let big = js_sys::Object::new();
    js_sys::Reflect::set(&big, &"seed".into(), &js_sys::BigInt::from(5u64).into()).unwrap();
    let exp = JsExperiment::new(big.into()).unwrap();
    assert_eq!(get(&exp.config().unwrap(), "seed").as_f64(), Some(5.0));
}

#[test]
fn milp_model_size_before_and_status_after_solving() {
    let grid = JsGrid::empty(4.0, 3.0).unwrap();
    let mut s = Search::new(&grid, 0.0, 0.0, 3.0, 2.0, opts(r#"{"algorithm": "milp"}"#)).unwrap();
    let before = s.milp().unwrap();
    assert_eq!(get(&before, "variables").as_f64(), Some(34.0));
    assert_eq!(get(&before, "constraints").as_f64(), Some(12.0));
    assert_eq!(
        get(&before, "status").as_string().as_deref(),
        Some("solving")
    );
    assert!(get(&before, "objective").is_null());
    let run = s.run().unwrap();
    assert_eq!(get(&run, "length").as_f64(), Some(5.0));
    let after = s.milp().unwrap();
    assert_eq!(
        get(&after, "status").as_string().as_deref(),
        Some("optimal")
    );
    assert_eq!(get(&after, "objective").as_f64(), Some(5.0));
    assert_eq!(get(&after, "nodes").as_f64(), Some(0.0));
    assert!(get(&after, "solveMs").as_f64().unwrap() >= 0.0);

    let astar = Search::new(&grid, 0.0, 0.0, 3.0, 2.0, opts(r#"{"algorithm": "astar"}"#)).unwrap();
    assert!(astar.milp().unwrap().is_null());

    // A wall with no gap: infeasible, "no path".
    let mut walled = JsGrid::empty(3.0, 3.0).unwrap();
    for y in 0..3 {
        walled
            .set_blocked(1.0, f64::from(y), JsValue::TRUE)
            .unwrap();
    }
    let mut s = Search::new(
        &walled,
        0.0,
        0.0,
        2.0,
        2.0,
        opts(r#"{"algorithm": "milp"}"#),
    )
    .unwrap();
    assert_eq!(get(&s.run().unwrap(), "found").as_bool(), Some(false));
    assert_eq!(
        get(&s.milp().unwrap(), "status").as_string().as_deref(),
        Some("infeasible")
    );

    // Beyond 80×80: a clear error, no panic.
    let big = JsGrid::empty(81.0, 80.0).unwrap();
    let e = match Search::new(&big, 0.0, 0.0, 80.0, 79.0, opts(r#"{"algorithm": "milp"}"#)) {
        Ok(_) => panic!("81×80 must be refused"),
        Err(e) => message(e),
    };
    assert!(e.contains("at most 6400 cells"), "{e}");
}
