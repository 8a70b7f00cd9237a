//! Writes or checks the golden event record that `tests/wasm.rs` replays in wasm: the
//! same map and options must give the same events and result natively and in wasm.
//!
//! The record is checked in. If it is missing, or `GOLDEN_UPDATE=1` is set, this test
//! writes it; otherwise any difference fails the test.
#![cfg(not(target_arch = "wasm32"))] // native only; tests/wasm.rs is the wasm suite

#[path = "common/golden.rs"]
mod golden;

use std::path::Path;

use cosine_astar::grid::{Grid, Point};
use cosine_astar::movingai::write_map;
use cosine_astar::planner::{plan, PlannerOptions};
use cosine_astar::search::StepSearch;
use serde_json::{json, Value};

fn record() -> Value {
    let (start, goal) = (
        Point::new(golden::START.0, golden::START.1),
        Point::new(golden::GOAL.0, golden::GOAL.1),
    );
    let grid = Grid::random(
        golden::WIDTH,
        golden::HEIGHT,
        golden::RATE,
        golden::SEED,
        &[start, goal],
    )
    .unwrap();
    let runs: Vec<Value> = golden::CASES
        .iter()
        .map(|case| {
            let options: PlannerOptions = serde_json::from_str(case).unwrap();
            let mut search = plan(&grid, start, goal, &options).unwrap();
            let events: Vec<String> = search.by_ref().map(|e| golden::event_line(&e)).collect();
            let c = search.counters();
            json!({
                "options": serde_json::from_str::<Value>(case).unwrap(),
                "describe": options.describe(),
                "found": search.length().is_some(),
                "length": search.length(),
                "path": golden::path_line(search.path()),
                "counters": {
                    "events": c.events, "expanded": c.expanded, "opened": c.opened,
                    "updated": c.updated, "filtered": c.filtered, "released": c.released,
                    "openSize": c.open_size, "maxOpen": c.max_open,
                },
                "events": events,
            })
        })
        .collect();
    json!({
        "about": "Native event record replayed by tests/wasm.rs; rewrite with GOLDEN_UPDATE=1 cargo test --test golden",
        "width": golden::WIDTH, "height": golden::HEIGHT, "rate": golden::RATE, "seed": golden::SEED,
        "start": [start.x, start.y], "goal": [goal.x, goal.y],
        "map": write_map(&grid),
        "runs": runs,
    })
}

#[test]
fn native_events_match_the_golden_record() {
    let text = serde_json::to_string_pretty(&record()).unwrap() + "\n";
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(golden::PATH);
    // Writing the record is an explicit command; a missing record fails.
    if std::env::var_os("GOLDEN_UPDATE").is_some() {
        std::fs::write(&path, &text).unwrap();
        eprintln!("wrote {}", path.display());
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "cannot read {} ({e}); write it with GOLDEN_UPDATE=1 cargo test --test golden",
            golden::PATH
        )
    });
    assert!(
        on_disk == text,
        "{} differs from what the planners do now; if the change is intended, rerun with GOLDEN_UPDATE=1",
        golden::PATH
    );
}

#[test]
fn the_record_covers_every_kind_of_event_and_outcome() {
    let rec = record();
    let lines: Vec<&str> = rec["runs"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|r| r["events"].as_array().unwrap())
        .map(|l| l.as_str().unwrap())
        .collect();
    for kind in [
        "open",
        "expand",
        "update",
        "filter",
        "release",
        "found",
        "exhausted",
    ] {
        assert!(
            lines.iter().any(|l| l.starts_with(kind)),
            "no `{kind}` event in the record"
        );
    }
    assert!(rec["runs"].as_array().unwrap().len() == golden::CASES.len());
}
