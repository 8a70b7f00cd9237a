//! The CLI under hostile input and hostile output (issue 9): exit status 2 with one line
//! on stderr, never a panic (101), never unbounded work or memory.

// Native only (and Linux: /dev/full, /dev/zero): `wasm-pack test` compiles every test
// target for wasm32.
#![cfg(all(not(target_arch = "wasm32"), target_os = "linux"))]

use std::fs::{File, OpenOptions};
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cosine-astar"))
}

/// Runs to the end, failing the test if it takes longer than `limit`; stdout and stderr
/// are captured unless `full` names one of them ("stdout", "stderr") to be /dev/full.
fn run_within(mut cmd: Command, limit: Duration, full_one: Option<&str>) -> Output {
    let pick = |name: &str| {
        if full_one == Some(name) {
            Stdio::from(full())
        } else {
            Stdio::piped()
        }
    };
    let mut child = cmd
        .stdout(pick("stdout"))
        .stderr(pick("stderr"))
        .spawn()
        .expect("the binary runs");
    let t0 = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{cmd:?} still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn cli(args: &[&str]) -> Output {
    let mut c = bin();
    c.args(args);
    run_within(c, Duration::from_secs(60), None)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn full() -> File {
    OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full exists on Linux")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "cosine-astar-hardening-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A tiny map with a scenario beside it.
fn scen_files(name: &str) -> PathBuf {
    let dir = scratch(name);
    std::fs::write(
        dir.join("room.map"),
        "type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n",
    )
    .unwrap();
    let scen = dir.join("room.map.scen");
    std::fs::write(&scen, "version 1\n0\troom.map\t4\t3\t0\t0\t3\t2\t5\n").unwrap();
    scen
}

/// Asserts status 2 and a single line on stderr (or nothing, when stderr is the full
/// device itself).
fn assert_fails_in_one_line(o: &Output, what: &str) -> String {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "{what}: {err}");
    assert!(!err.contains("panicked"), "{what}: {err}");
    assert!(
        err.lines().count() <= 1,
        "{what}: more than one line: {err}"
    );
    err
}

#[test]
fn a_full_stdout_or_stderr_exits_2_for_every_subcommand() {
    let scen = scen_files("full");
    let cases: Vec<Vec<&str>> = vec![
        vec!["plan", "--random", "5x5"],
        vec!["plan", "--random", "5x5", "--format", "json"],
        vec!["scen", scen.to_str().unwrap()],
        vec!["scen", scen.to_str().unwrap(), "--format", "text"],
        vec![
            "experiment",
            "--size",
            "8",
            "--rates",
            "0.1",
            "--maps",
            "1",
            "--algos",
            "astar",
            "--clock",
            "wall",
        ],
        vec!["plan", "--help"],
        vec!["--version"],
    ];
    for args in &cases {
        let mut c = bin();
        c.args(args);
        let o = run_within(c, Duration::from_secs(60), Some("stdout"));
        let err = assert_fails_in_one_line(&o, &format!("{args:?} >/dev/full"));
        assert!(err.contains("cannot write to stdout"), "{args:?}: {err}");
    }
    // stderr full: the error message itself cannot be written, the status still says it.
    for args in [
        vec!["plan", "--random", "0x5"],
        vec!["plan", "--rate"],
        vec!["scen", scen.to_str().unwrap()], // its summary goes to stderr
    ] {
        let mut c = bin();
        c.args(&args);
        let o = run_within(c, Duration::from_secs(60), Some("stderr"));
        assert_eq!(o.status.code(), Some(2), "{args:?} 2>/dev/full");
    }
}

#[test]
fn endless_or_huge_inputs_are_refused_at_once_naming_the_limit() {
    let scen = scratch("dev").join("zero.scen");
    // A scenario naming /dev/zero as its map.
    std::fs::write(&scen, "version 1\n0\t/dev/zero\t4\t3\t0\t0\t3\t2\t5\n").unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["plan", "--map", "/dev/zero"],
            "the limit for a .map file",
        ),
        (
            vec!["plan", "--map", "/dev/urandom"],
            "the limit for a .map file",
        ),
        (vec!["scen", "/dev/zero"], "the limit for a .scen file"),
        (
            vec!["scen", scen.to_str().unwrap(), "--map", "/dev/zero"],
            "the limit for a .map file",
        ),
    ];
    for (args, want) in cases {
        let mut c = bin();
        c.args(&args);
        // /dev/zero is read up to the limit (16.8 MB) and no further: well under 20 s.
        let o = run_within(c, Duration::from_secs(20), None);
        let err = assert_fails_in_one_line(&o, &format!("{args:?}"));
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(err.contains("bytes"), "{args:?}: the limit is named: {err}");
    }
    // A file just over the limit is refused, one at the limit is read (and parsed).
    let dir = scratch("big");
    let big = dir.join("big.map");
    let limit = cosine_astar::movingai::MAX_MAP_BYTES as usize;
    std::fs::write(&big, vec![b'.'; limit + 1]).unwrap();
    let o = cli(&["plan", "--map", big.to_str().unwrap()]);
    assert!(assert_fails_in_one_line(&o, "big").contains("larger than"));
    std::fs::write(&big, vec![b'.'; limit]).unwrap();
    let o = cli(&["plan", "--map", big.to_str().unwrap()]);
    let err = assert_fails_in_one_line(&o, "at the limit");
    assert!(
        !err.contains("larger than") && err.contains("line 1"),
        "{err}"
    );
}

#[test]
fn every_count_of_experiment_is_bounded() {
    let (values, rates) = ("1,".repeat(101), "0.1,".repeat(101));
    let (values, rates) = (values.trim_end_matches(','), rates.trim_end_matches(','));
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--batches", "4294967295"],
            "batches must be in 1..=100",
        ),
        (vec!["--batches", "0"], "batches must be in 1..=100"),
        (vec!["--batches", "4294967296"], "out of range"),
        (vec!["--maps", "0"], "maps must be in 1..=1000000"),
        (vec!["--maps", "4294967295"], "maps must be in 1..=1000000"),
        (vec!["--size", "5000"], "size must be in 2..=4096"),
        (
            vec!["--min-batch-us", "1e300"],
            "min batch time must be in 0..=1000000",
        ),
        (
            vec!["--min-batch-us", "-1"],
            "min batch time must be in 0..=1000000",
        ),
        (vec!["--ants", "4294967295"], "ants must be in 1..=10000"),
        (
            vec!["--iterations", "0"],
            "iterations must be in 1..=100000",
        ),
        (
            vec!["--sweep", "omega", "--values", values],
            "at most 100 omega values",
        ),
        (vec!["--rates", rates], "at most 100 obstacle rates"),
    ];
    for (args, want) in cases {
        let mut all = vec!["experiment", "--clock", "wall"];
        all.extend(&args);
        let o = cli(&all);
        let err = assert_fails_in_one_line(&o, &format!("{args:?}"));
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

#[test]
fn unsolvable_maps_stop_the_experiment_early_naming_percolation() {
    let t0 = Instant::now();
    let o = cli(&[
        "experiment",
        "--maps",
        "1",
        "--size",
        "300",
        "--rates",
        "0.6",
        "--clock",
        "wall",
    ]);
    let err = assert_fails_in_one_line(&o, "rate 0.6");
    assert!(err.contains("percolation"), "{err}");
    assert!(err.contains("20 maps in a row"), "{err}");
    assert!(t0.elapsed() < Duration::from_secs(30), "{:?}", t0.elapsed());
}

#[test]
fn clap_errors_are_one_line_and_negative_numbers_are_out_of_range() {
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["plan"],
            "the following required arguments were not provided: --map",
        ),
        (vec!["plan", "--rate"], "a value is required for '--rate"),
        (
            vec!["plan", "--random", "5x5", "--bogus"],
            "unexpected argument '--bogus'",
        ),
        (vec!["frobnicate"], "unrecognized subcommand"),
        (
            vec!["plan", "--random", "5x5", "--rate", "-0.1"],
            "obstacle rate must be in [0, 1), got -0.1",
        ),
        (
            vec!["plan", "--random", "5x5", "--rate", "1.5"],
            "obstacle rate must be in [0, 1), got 1.5",
        ),
        (
            vec!["plan", "--random", "5x5", "--seed", "-1"],
            "-1 is out of range: expected a whole number in 0..=18446744073709551615",
        ),
        (
            vec!["plan", "--random", "5x5", "--seed", "18446744073709551616"],
            "is out of range: expected a whole number in 0..=",
        ),
        (
            vec!["plan", "--random", "5x5", "--start", "-1,0"],
            "cell -1,0 is outside every grid",
        ),
        (
            vec!["plan", "--random", "5x5", "--goal", "0,-3"],
            "is outside every grid",
        ),
        (
            vec!["plan", "--random", "5x5", "--omega", "-1"],
            "ω (omega) must be a finite number ≥ 0, got -1",
        ),
        (
            vec!["plan", "--random", "5x5", "--neighborhood", "-4"],
            "neighbourhood must be 4 or 8",
        ),
        (
            vec!["plan", "--random", "99999999999x5"],
            "99999999999x5 is too large: grid sides must be at most 4096",
        ),
        (
            vec!["plan", "--random", "-5x5"],
            "grid sides must be at least 1",
        ),
        (vec!["experiment", "--seed", "-1"], "out of range"),
        (
            vec!["experiment", "--omega", "-1"],
            "ω (omega) must be a finite number ≥ 0",
        ),
        (
            vec!["experiment", "--rates", "-0.2"],
            "obstacle rates must be in [0, 1), got -0.2",
        ),
    ];
    for (args, want) in cases {
        let o = cli(&args);
        let err = assert_fails_in_one_line(&o, &format!("{args:?}"));
        assert!(err.starts_with("error: "), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: want `{want}` in: {err}");
        for d in 0..10 {
            let negative = format!("unexpected argument '-{d}");
            assert!(!err.contains(&negative), "{args:?}: {err}");
        }
    }
}

#[test]
fn a_byte_order_mark_is_accepted_and_echoed_input_is_escaped_and_cut() {
    let dir = scratch("bom");
    let bom = dir.join("bom.map");
    std::fs::write(
        &bom,
        "\u{feff}type octile\nheight 2\nwidth 3\nmap\n...\n...\n",
    )
    .unwrap();
    let o = cli(&["plan", "--map", bom.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["length"], 3.0);

    // A 10 MB header line full of terminal escapes.
    let long = dir.join("long.map");
    let mut text = String::from("type octile\n");
    text += &"\u{1b}[2J\u{7}x".repeat(2_000_000);
    text += "\nheight 2\nwidth 2\nmap\n..\n..\n";
    std::fs::write(&long, text).unwrap();
    let o = cli(&["plan", "--map", long.to_str().unwrap()]);
    let err = assert_fails_in_one_line(&o, "long header");
    assert!(
        err.len() < 600,
        "{} bytes: {}",
        err.len(),
        &err[..600.min(err.len())]
    );
    assert!(!err.contains('\u{1b}') && !err.contains('\u{7}'), "{err:?}");
    assert!(err.contains("\\u{1b}[2J"), "{err}");
    assert!(err.contains('…'), "{err}");

    // Control characters in a scenario field and in a point.
    let scen = dir.join("ctl.scen");
    std::fs::write(
        &scen,
        "version 1\n0\tm.map\t4\t3\t\u{1b}]0;owned\u{7}\t0\t3\t2\t5\n",
    )
    .unwrap();
    let o = cli(&["scen", scen.to_str().unwrap()]);
    let err = assert_fails_in_one_line(&o, "scen control");
    assert!(
        !err.contains('\u{1b}') && err.contains("\\u{1b}"),
        "{err:?}"
    );
    let o = cli(&["plan", "--random", "5x5", "--start", "1,\u{1b}[31m"]);
    let err = assert_fails_in_one_line(&o, "point control");
    assert!(!err.contains('\u{1b}'), "{err:?}");
}

#[test]
fn answers_say_whether_they_are_guaranteed_optimal() {
    // A map where CP-A* with the default cross weight is not optimal: 389 where BFS gives 387.
    let base = [
        "plan", "--random", "208x393", "--rate", "0.2", "--seed", "298799", "--start", "31,32",
        "--goal", "123,327", "--format", "json",
    ];
    let json = |algo: &str, extra: &[&str]| -> Value {
        let mut args = base.to_vec();
        args.extend(["--algo", algo]);
        args.extend(extra);
        let o = cli(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let cp = json("cp-astar", &[]);
    let bfs = json("bfs", &[]);
    assert_eq!(
        (cp["length"].as_f64(), bfs["length"].as_f64()),
        (Some(389.0), Some(387.0))
    );
    assert_eq!(cp["admissible"], false, "{cp}");
    assert!(
        cp["alternative"]
            .as_str()
            .unwrap()
            .contains("--cross-weight auto"),
        "{cp}"
    );
    // The alternative offered works: the weight that stays a tie-breaker on this map.
    let tie = json("cp-astar", &["--cross-weight", "auto"]);
    assert_eq!(tie["length"].as_f64(), Some(387.0), "{tie}");
    assert_eq!(tie["admissible"], true, "{tie}");
    assert!(
        tie["planner"]
            .as_str()
            .unwrap()
            .contains("cross weight 0.00002"),
        "{tie}"
    );
    assert_eq!(bfs["admissible"], true);
    assert_eq!(json("astar", &[])["admissible"], true);
    assert_eq!(json("aco", &[])["admissible"], false);
    let manhattan8 = json(
        "astar",
        &["--neighborhood", "8", "--heuristic", "manhattan"],
    );
    assert_eq!(manhattan8["admissible"], false, "{manhattan8}");
    assert!(manhattan8["alternative"]
        .as_str()
        .unwrap()
        .contains("octile"));

    // The text output carries a warning line when (and only when) it is not guaranteed.
    let text = |algo: &str| {
        let mut args = base[..base.len() - 2].to_vec();
        args.extend(["--algo", algo]);
        String::from_utf8(cli(&args).stdout).unwrap()
    };
    let t = text("cp-astar");
    assert!(
        t.lines()
            .any(|l| l.starts_with("warning:  not guaranteed optimal")),
        "{t}"
    );
    assert!(!text("astar").contains("warning"));

    // scen: per problem, and a summary line on stderr.
    let scen = scen_files("adm");
    let o = cli(&["scen", scen.to_str().unwrap(), "--algo", "aco"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(o.stdout.split(|&b| b == b'\n').next().unwrap()).unwrap();
    assert_eq!(v["admissible"], false);
    assert!(
        stderr(&o).contains("not guaranteed optimal on 1 of 1 problems"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn help_names_the_problem_key_and_every_planner() {
    let o = cli(&["scen", "--help"]);
    let help = String::from_utf8_lossy(&o.stdout);
    assert!(help.contains("problem (0-based index"), "{help}");
    let o = cli(&["plan", "--help"]);
    let help = String::from_utf8_lossy(&o.stdout);
    for name in [
        "bfs", "dijkstra", "astar", "cp-astar", "improved", "aco", "milp",
    ] {
        assert!(help.contains(name), "{name} missing from --algo help");
    }
}

#[test]
fn a_closed_pipe_ends_the_program_quietly() {
    use std::os::unix::process::ExitStatusExt;
    // A reader that has gone: the first write raises SIGPIPE, which ends the program
    // without a message (as `| head` expects), never a panic. The read end is closed
    // before the program starts, so a fast program cannot write before the reader goes.
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let o = bin()
        .args(["plan", "--random", "100x100", "--format", "text"])
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert_eq!(
        o.status.signal(),
        Some(libc_sigpipe()),
        "{:?}: {}",
        o.status,
        stderr(&o)
    );
    assert_eq!(stderr(&o), "");
}

/// SIGPIPE's number on Linux.
fn libc_sigpipe() -> i32 {
    13
}
