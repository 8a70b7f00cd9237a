//! The `cosine-astar` binary as a user runs it: JSON shape, scenarios, and exit status 2
//! with a clear message for every bad input.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use std::path::PathBuf;
use std::process::{Command, Output};

use serde_json::Value;

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cosine-astar"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A scratch directory for files a test writes.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cosine-astar-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn plan_json_has_the_documented_keys() {
    let o = cli(&[
        "plan", "--random", "30x20", "--rate", "0.2", "--seed", "5", "--algo", "improved",
        "--format", "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    for key in ["found", "length", "expanded", "filtered", "micros", "path"] {
        assert!(v.get(key).is_some(), "missing {key} in {v}");
    }
    if v["found"].as_bool().unwrap() {
        let path = v["path"].as_array().unwrap();
        assert_eq!(path[0], serde_json::json!([0, 0]));
        assert_eq!(path.last().unwrap(), &serde_json::json!([29, 19]));
        assert_eq!(v["length"].as_f64().unwrap() as usize, path.len() - 1);
    } else {
        assert!(v["length"].is_null());
    }
}

#[test]
fn plan_agrees_across_planners_and_saves_the_map() {
    let dir = scratch("save");
    let saved = dir.join("m.map");
    let mut lengths = Vec::new();
    for algo in ["bfs", "astar", "improved"] {
        let o = cli(&[
            "plan",
            "--random",
            "40x40",
            "--rate",
            "0.25",
            "--seed",
            "11",
            "--algo",
            algo,
            "--format",
            "json",
            "--save",
            saved.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
        lengths.push(v["length"].clone());
    }
    assert_eq!(lengths[0], lengths[1]);
    assert_eq!(lengths[0], lengths[2]);
    // The saved map plans the same way when read back.
    let o = cli(&[
        "plan",
        "--map",
        saved.to_str().unwrap(),
        "--algo",
        "bfs",
        "--format",
        "json",
    ]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["length"], lengths[0]);
}

#[test]
fn text_output_draws_small_maps_and_names_the_tie_break() {
    let o = cli(&[
        "plan", "--random", "12x6", "--rate", "0", "--algo", "astar", "--tie", "high-g",
    ]);
    let out = stdout(&o);
    assert!(out.contains("tie-break high-g"), "{out}");
    assert!(out.contains("length 16.0000"), "{out}");
    assert!(out.lines().any(|l| l.starts_with('S')), "{out}");
}

#[test]
fn scen_runs_every_problem() {
    let dir = scratch("scen");
    std::fs::write(
        dir.join("room.map"),
        "type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n",
    )
    .unwrap();
    let scen = dir.join("room.map.scen");
    std::fs::write(
        &scen,
        "version 1\n0\troom.map\t4\t3\t0\t0\t3\t2\t5\n0\troom.map\t4\t3\t0\t1\t3\t1\t5\n",
    )
    .unwrap();
    let o = cli(&["scen", scen.to_str().unwrap(), "--neighborhood", "8"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    for (i, v) in lines.iter().enumerate() {
        assert_eq!(v["problem"], i);
        assert!(v.get("line").is_none(), "the key is `problem` now");
        assert_eq!(v["admissible"], true, "A* with octile on 8 is optimal");
        for key in [
            "start",
            "goal",
            "found",
            "length",
            "reference",
            "expanded",
            "micros",
        ] {
            assert!(v.get(key).is_some(), "missing {key}");
        }
        let (len, reference) = (
            v["length"].as_f64().unwrap(),
            v["reference"].as_f64().unwrap(),
        );
        assert!((len - reference).abs() < 1e-6, "{len} vs {reference}");
    }
    assert!(stderr(&o).contains("2 problems"), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("2 equal to the reference length"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bad_input_exits_with_status_2_and_a_clear_message() {
    let dir = scratch("bad");
    let bad_map = dir.join("bad.map");
    std::fs::write(&bad_map, "type octile\nheight 2\nwidth 2\nmap\n..\n.?\n").unwrap();
    let scen = dir.join("x.scen");
    std::fs::write(&scen, "version 1\n0\tbad-size.map\t9\t9\t0\t0\t1\t1\t1.4\n").unwrap();
    std::fs::write(
        dir.join("bad-size.map"),
        "type octile\nheight 2\nwidth 2\nmap\n..\n..\n",
    )
    .unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["plan", "--random", "0x5"], "at least 1"),
        (vec!["plan", "--random", "5000x5"], "at most 4096"),
        (
            vec!["plan", "--random", "5x5", "--rate", "1"],
            "obstacle rate",
        ),
        (
            vec!["plan", "--random", "5x5", "--start", "7,1"],
            "start (7, 1) is outside",
        ),
        (vec!["plan", "--random", "5x5", "--goal", "a,b"], "X,Y"),
        (
            vec!["plan", "--random", "5x5", "--omega", "inf"],
            "ω (omega)",
        ),
        (vec!["plan", "--random", "5x5", "--min-cos", "2"], "c_min"),
        (
            vec!["plan", "--random", "5x5", "--neighborhood", "6"],
            "4 or 8",
        ),
        (
            vec!["plan", "--random", "5x5", "--filter", "loose"],
            "expected one of off, strict, deferred",
        ),
        (
            vec!["plan", "--map", "/no/such.map"],
            "cannot read /no/such.map",
        ),
        (
            vec!["plan", "--map", bad_map.to_str().unwrap()],
            "line 6: unknown terrain `?`",
        ),
        (
            vec!["scen", scen.to_str().unwrap()],
            "as 9×9, but the map is 2×2",
        ),
        (vec!["scen", "/no/such.scen"], "cannot read"),
        (vec!["plan"], "--map"),
    ];
    for (args, want) in cases {
        let o = cli(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(want), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{args:?}");
    }
    // A start on a wall of a loaded map.
    let walled = dir.join("walled.map");
    std::fs::write(&walled, "type octile\nheight 2\nwidth 2\nmap\n@.\n..\n").unwrap();
    let o = cli(&["plan", "--map", walled.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("start (0, 0) is on a blocked cell"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn help_explains_every_option() {
    let o = cli(&["plan", "--help"]);
    let help = stdout(&o);
    for flag in [
        "--map",
        "--random",
        "--rate",
        "--seed",
        "--start",
        "--goal",
        "--algo",
        "--neighborhood",
        "--heuristic",
        "--tie",
        "--omega",
        "--min-cos",
        "--filter",
        "--save",
        "--format",
    ] {
        assert!(help.contains(flag), "{flag} missing from help");
    }
}
