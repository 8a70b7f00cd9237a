//! `Search.openList` under `wasm-pack test --node`: the JS object is the core's list field
//! for field (null tie keys as null), its first entry is the cell the next `expand` event
//! takes, a limit cuts it, bad limits throw, and planners without OPEN give null.
#![cfg(target_arch = "wasm32")]

use cosine_astar::grid::{Grid, Point};
use cosine_astar::planner::{plan, Algorithm, PlannerOptions};
use cosine_astar::search::{FilterMode, StepSearch, TieBreak};
use cosine_astar::wasm::{JsGrid, Search};
use js_sys::Reflect;
use serde_json::Value;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;

const W: u32 = 14;
const H: u32 = 10;
const RATE: f64 = 0.2;
const SEED: u64 = 7;
const START: (u32, u32) = (1, 8);
const GOAL: (u32, u32) = (12, 1);

fn json(v: &JsValue) -> Value {
    let text = js_sys::JSON::stringify(v).unwrap().as_string().unwrap();
    serde_json::from_str(&text).unwrap()
}

fn search(options: &str) -> Search {
    let grid = JsGrid::random(
        W as f64,
        H as f64,
        RATE,
        JsValue::from(SEED as f64),
        START.0 as f64,
        START.1 as f64,
        GOAL.0 as f64,
        GOAL.1 as f64,
    )
    .unwrap();
    let options = js_sys::JSON::parse(options).unwrap();
    Search::new(
        &grid,
        START.0 as f64,
        START.1 as f64,
        GOAL.0 as f64,
        GOAL.1 as f64,
        Some(options.unchecked_into()),
    )
    .unwrap()
}

#[wasm_bindgen_test]
fn open_list_matches_the_core_and_the_next_expansion() {
    let (start, goal) = (Point::new(START.0, START.1), Point::new(GOAL.0, GOAL.1));
    let grid = Grid::random(W, H, RATE, SEED, &[start, goal]).unwrap();
    for (options, js_options) in [
        (
            PlannerOptions {
                filter: FilterMode::Deferred,
                tie: TieBreak::HighG,
                neighborhood: cosine_astar::grid::Neighborhood::Eight,
                ..PlannerOptions::new(Algorithm::Improved)
            },
            r#"{"algorithm":"improved","filter":"deferred","tie":"high-g","neighborhood":8}"#,
        ),
        (
            PlannerOptions::new(Algorithm::Astar),
            r#"{"algorithm":"astar"}"#,
        ),
        (
            PlannerOptions::new(Algorithm::Bfs),
            r#"{"algorithm":"bfs"}"#,
        ),
    ] {
        let mut js = search(js_options);
        let mut core = plan(&grid, start, goal, &options).unwrap();
        let mut expansions = 0;
        loop {
            let list = js.open_list(None).unwrap();
            // Through JSON.parse, so that numbers compare as JS numbers (0 and 0.0 alike).
            let native = serde_json::to_string(&core.open_list(usize::MAX).unwrap()).unwrap();
            let native = json(&js_sys::JSON::parse(&native).unwrap());
            assert_eq!(json(&list), native, "{js_options}");
            let cut = json(&js.open_list(Some(2.0)).unwrap());
            let all = native["entries"].as_array().unwrap();
            assert_eq!(
                cut["entries"].as_array().unwrap()[..],
                all[..all.len().min(2)]
            );
            if core.next().is_none() {
                break;
            }
            let changes = js.step(Some(1.0)).unwrap();
            let last = Reflect::get(&changes, &JsValue::from_str("last")).unwrap();
            let last = json(&last);
            if last["kind"] == "expand" {
                assert_eq!(last["cell"], all[0]["cell"], "{js_options}");
                assert_eq!(last["f"], all[0]["f"], "{js_options}");
                expansions += 1;
            }
        }
        assert!(expansions > 5, "{js_options}");
    }
}

#[wasm_bindgen_test]
fn open_list_nulls_and_errors() {
    let mut s = search(r#"{"algorithm":"improved","tie":"fifo"}"#);
    s.step(Some(6.0)).unwrap();
    let list = json(&s.open_list(None).unwrap());
    let first = &list["entries"][0];
    assert!(first["tieKey"].is_null(), "{first}");
    assert_eq!(list["order"], "f");
    assert_eq!(list["tie"], "fifo");
    for bad in [-1.0, 1.5, f64::NAN] {
        let Err(e) = s.open_list(Some(bad)) else {
            panic!("limit {bad} accepted")
        };
        let e: JsValue = e.into();
        let message = String::from(e.dyn_into::<js_sys::Error>().unwrap().message());
        assert!(message.contains("open list limit"), "{message}");
    }
    // Still usable after the errors.
    assert!(s.open_list(Some(1.0)).is_ok());
    let aco = search(r#"{"algorithm":"aco"}"#);
    assert!(aco.open_list(None).unwrap().is_null());
}
