//! The experiment runner: deterministic apart from times, with the invariants of §V.

// Native only: `wasm-pack test` compiles every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use cosine_astar::aco::AcoOptions;
use cosine_astar::experiment::{
    draw_map, ExpAlgorithm, Experiment, ExperimentConfig, Pairs, Report, Sweep, SweepParam,
    CSV_COLUMNS,
};
use cosine_astar::grid::Point;
use cosine_astar::planner::PlannerOptions;

fn small(pairs: Pairs) -> ExperimentConfig {
    ExperimentConfig {
        size: 24,
        rates: vec![0.1, 0.3, 0.4],
        maps: 12,
        seed: 7,
        pairs,
        options: PlannerOptions {
            aco: AcoOptions {
                ants: 4,
                iterations: 4,
                ..AcoOptions::default()
            },
            ..PlannerOptions::default()
        },
        // The test clock advances 1.5 µs a call: batches of three searches.
        min_batch_us: 4.0,
        ..ExperimentConfig::default()
    }
}

fn run(config: ExperimentConfig, timed: bool) -> Report {
    let mut exp = Experiment::new(config).unwrap();
    let mut t = 0.0;
    let mut clock = move || {
        t += 1.5;
        t
    };
    let clock: Option<&mut dyn FnMut() -> f64> = if timed { Some(&mut clock) } else { None };
    let mut calls = 0;
    let report = exp.run(clock, |done, total| {
        calls += 1;
        assert_eq!(done, calls);
        assert!(done <= total);
    });
    assert_eq!(calls, exp.total());
    report.unwrap()
}

/// The report with its times removed.
fn untimed(mut r: Report) -> Report {
    for row in &mut r.rows {
        row.mean_time_us = None;
        row.time_ratio_vs_astar = None;
    }
    r.description.clear();
    r
}

fn row<'a>(r: &'a Report, rate: f64, algo: &str) -> &'a cosine_astar::experiment::Row {
    r.rows
        .iter()
        .find(|x| x.rate == rate && x.algorithm == algo)
        .unwrap_or_else(|| panic!("no row {rate} {algo}"))
}

#[test]
fn deterministic_apart_from_times() {
    for pairs in [Pairs::Corners, Pairs::Random] {
        let a = run(small(pairs), true);
        let b = run(small(pairs), false);
        assert!(a.rows.iter().all(|r| r.mean_time_us.is_some()));
        assert!(b.rows.iter().all(|r| r.mean_time_us.is_none()));
        assert_eq!(untimed(a.clone()), untimed(b));
        // A different seed gives different maps.
        let c = run(
            ExperimentConfig {
                seed: 8,
                ..small(pairs)
            },
            false,
        );
        assert_ne!(untimed(a), untimed(c));
    }
}

#[test]
fn invariants_of_the_reference_and_the_complete_searches() {
    for pairs in [Pairs::Corners, Pairs::Random] {
        let r = run(small(pairs), false);
        assert_eq!(r.rows.len(), 3 * 6);
        for &rate in &[0.1, 0.3, 0.4] {
            let bfs = row(&r, rate, "bfs");
            assert_eq!(bfs.maps, 12);
            assert_eq!(bfs.success_rate, 1.0);
            assert_eq!(bfs.mean_deviation, Some(0.0));
            assert_eq!(bfs.max_deviation, Some(0.0));
            let astar = row(&r, rate, "astar");
            assert_eq!(astar.success_rate, 1.0);
            assert_eq!(astar.max_deviation, Some(0.0));
            assert_eq!(astar.mean_filtered, 0.0);
            let deferred = row(&r, rate, "improved-deferred");
            assert_eq!(deferred.success_rate, bfs.success_rate);
            assert!(deferred.mean_deviation.unwrap() >= 0.0);
            let strict = row(&r, rate, "improved-strict");
            assert_eq!(
                strict.mean_filtered,
                deferred.mean_filtered.min(strict.mean_filtered)
            );
        }
    }
}

/// Map by map: no planner is ever shorter than BFS (each deviation ≥ 0, not only their
/// mean), and each row's success rate and deviations are what the maps add up to.
#[test]
fn every_map_agrees_with_its_row() {
    for pairs in [Pairs::Corners, Pairs::Random] {
        let mut exp = Experiment::new(small(pairs)).unwrap();
        let nv = exp.variants().len();
        let rates = exp.config().rates.len();
        let mut found = vec![0u32; rates * nv];
        let mut devs: Vec<Vec<f64>> = vec![Vec::new(); rates * nv];
        while let Some(unit) = exp.step(None).unwrap() {
            for (v, result) in unit.results.iter().enumerate() {
                let name = exp.variants()[v].algorithm.name();
                if let Some(l) = result.length {
                    assert!(
                        l >= unit.bfs_length - 1e-9,
                        "{name} found {l} < BFS {} on map {} at {}",
                        unit.bfs_length,
                        unit.map_index,
                        unit.rate
                    );
                    found[unit.rate_index * nv + v] += 1;
                    devs[unit.rate_index * nv + v].push((l - unit.bfs_length) / unit.bfs_length);
                }
            }
        }
        let report = exp.report();
        for (i, row) in report.rows.iter().enumerate() {
            assert_eq!(
                row.success_rate,
                found[i] as f64 / row.maps as f64,
                "{} {}",
                row.rate,
                row.algorithm
            );
            let d = &devs[i];
            let max = d
                .iter()
                .cloned()
                .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
            assert_eq!(row.max_deviation, max, "{} {}", row.rate, row.algorithm);
            if let Some(mean) = row.mean_deviation {
                let want = d.iter().sum::<f64>() / d.len() as f64;
                assert!(
                    (mean - want).abs() < 1e-12,
                    "{} {}",
                    row.rate,
                    row.algorithm
                );
            }
        }
        // Not every planner is optimal everywhere: on these maps someone deviates.
        assert!(
            report
                .rows
                .iter()
                .any(|r| r.max_deviation.is_some_and(|d| d > 0.0)),
            "no row deviates: the check above would pass vacuously"
        );
    }
}

#[test]
fn corners_on_a_square_never_filter_and_random_pairs_do() {
    let corners = run(small(Pairs::Corners), false);
    for (r, d) in corners.rows.iter().zip(&corners.details) {
        assert_eq!(r.mean_filtered, 0.0, "{} {}", r.rate, r.algorithm);
        assert_eq!(d.filter_fired_maps, 0);
    }
    // Same search, same expansions: with no filtering strict and deferred agree.
    for &rate in &[0.1, 0.3, 0.4] {
        let (s, d) = (
            row(&corners, rate, "improved-strict"),
            row(&corners, rate, "improved-deferred"),
        );
        assert_eq!(s.mean_expanded, d.mean_expanded);
        assert_eq!(s.success_rate, 1.0);
    }
    let random = run(small(Pairs::Random), false);
    let fired: u32 = random
        .rows
        .iter()
        .zip(&random.details)
        .filter(|(r, _)| r.algorithm == "improved-strict")
        .map(|(_, d)| d.filter_fired_maps)
        .sum();
    assert!(fired > 0, "the filter never fired with random pairs");
}

#[test]
fn random_pairs_are_far_apart_and_reachable() {
    let config = ExperimentConfig {
        size: 40,
        pairs: Pairs::Random,
        ..ExperimentConfig::default()
    };
    for i in 0..30 {
        let m = draw_map(&config, 0.35, i).unwrap();
        let d = m.start.x.abs_diff(m.goal.x) + m.start.y.abs_diff(m.goal.y);
        assert!(d >= 40, "{} and {} only {d} apart", m.start, m.goal);
        assert!(m.bfs.found);
        assert!(!m.grid.is_blocked(m.grid.id(m.start)));
        assert_eq!(m.grid.blocked_count(), 560);
        assert_eq!(m, draw_map(&config, 0.35, i).unwrap());
    }
    let corners = ExperimentConfig {
        size: 40,
        ..ExperimentConfig::default()
    };
    let m = draw_map(&corners, 0.35, 0).unwrap();
    assert_eq!((m.start, m.goal), (Point::new(0, 0), Point::new(39, 39)));
}

#[test]
fn unreachable_maps_are_redrawn_and_counted() {
    // At 40 % obstacles many 30×30 corner maps are cut: redraws must happen.
    let config = ExperimentConfig {
        size: 30,
        rates: vec![0.40],
        maps: 5,
        algorithms: vec![ExpAlgorithm::BFS],
        ..ExperimentConfig::default()
    };
    let r = run(config, false);
    assert!(r.rates[0].redraws > 0);
    assert_eq!(r.rows[0].success_rate, 1.0);
    // A rate no map survives is an error, not a hang or a panic.
    let hopeless = ExperimentConfig {
        size: 30,
        rates: vec![0.9],
        maps: 1,
        algorithms: vec![ExpAlgorithm::BFS],
        ..ExperimentConfig::default()
    };
    assert!(Experiment::new(hopeless).unwrap().step(None).is_err());
}

#[test]
fn a_rates_maps_do_not_depend_on_the_other_rates() {
    let one = run(
        ExperimentConfig {
            rates: vec![0.3],
            ..small(Pairs::Random)
        },
        false,
    );
    let all = run(small(Pairs::Random), false);
    for r in &one.rows {
        assert_eq!(
            Some(r),
            all.rows
                .iter()
                .find(|x| x.rate == 0.3 && x.algorithm == r.algorithm)
        );
    }
}

#[test]
fn time_ratio_is_against_astar_at_the_same_rate() {
    let r = run(small(Pairs::Corners), true);
    for x in &r.rows {
        let a = row(&r, x.rate, "astar");
        let want = x.mean_time_us.unwrap() / a.mean_time_us.unwrap();
        assert!((x.time_ratio_vs_astar.unwrap() - want).abs() < 1e-12);
    }
    assert_eq!(row(&r, 0.1, "astar").time_ratio_vs_astar, Some(1.0));
    let without = run(
        ExperimentConfig {
            algorithms: vec![ExpAlgorithm::BFS, ExpAlgorithm::IMPROVED_STRICT],
            ..small(Pairs::Corners)
        },
        true,
    );
    assert!(without.rows.iter().all(|x| x.time_ratio_vs_astar.is_none()));
}

#[test]
fn sweeps_vary_only_the_improved_rows() {
    let config = ExperimentConfig {
        algorithms: vec![
            ExpAlgorithm::ASTAR,
            ExpAlgorithm::IMPROVED_STRICT,
            ExpAlgorithm::IMPROVED_DEFERRED,
        ],
        sweep: Some(Sweep {
            param: SweepParam::MinCos,
            values: vec![0.5, 0.9],
        }),
        ..small(Pairs::Corners)
    };
    let r = run(config, false);
    assert_eq!(r.rows.len(), 3 * 5);
    let at = |algo: &str, c: f64| {
        r.rows
            .iter()
            .find(|x| x.rate == 0.3 && x.algorithm == algo && x.min_cos == Some(c))
            .unwrap()
    };
    // c_min 0.5 is below cos 45°: nothing filtered. 0.9 filters, and strict may fail.
    assert_eq!(at("improved-strict", 0.5).mean_filtered, 0.0);
    assert!(at("improved-strict", 0.9).mean_filtered > 0.0);
    assert_eq!(at("improved-deferred", 0.9).success_rate, 1.0);
    assert!(r
        .rows
        .iter()
        .filter(|x| x.algorithm == "astar")
        .all(|x| x.min_cos.is_none()));
    let csv = r.to_csv();
    assert!(csv.starts_with("min_cos,rate,algorithm,"));
    assert_eq!(csv.lines().count(), 1 + 15);
}

#[test]
fn csv_and_table_carry_every_row() {
    let r = run(small(Pairs::Corners), true);
    let csv = r.to_csv();
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), CSV_COLUMNS.join(","));
    for (line, row) in lines.zip(&r.rows) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 11);
        assert_eq!(cells[1], row.algorithm);
        assert_eq!(cells[3].parse::<f64>().unwrap(), row.success_rate);
    }
    let table = r.to_table();
    assert!(table.starts_with("# tie-break fifo;"));
    assert_eq!(table.lines().count(), 3 + r.rows.len());
}

#[test]
fn bad_configurations_are_errors() {
    let bad = [
        ExperimentConfig {
            size: 1,
            ..ExperimentConfig::default()
        },
        ExperimentConfig {
            rates: vec![],
            ..ExperimentConfig::default()
        },
        ExperimentConfig {
            rates: vec![1.0],
            ..ExperimentConfig::default()
        },
        ExperimentConfig {
            maps: 0,
            ..ExperimentConfig::default()
        },
        ExperimentConfig {
            algorithms: vec![],
            ..ExperimentConfig::default()
        },
        ExperimentConfig {
            min_batch_us: f64::NAN,
            ..ExperimentConfig::default()
        },
        ExperimentConfig {
            options: PlannerOptions {
                omega: -1.0,
                ..PlannerOptions::default()
            },
            ..ExperimentConfig::default()
        },
        ExperimentConfig {
            sweep: Some(Sweep {
                param: SweepParam::Omega,
                values: vec![],
            }),
            ..ExperimentConfig::default()
        },
    ];
    for config in bad {
        assert!(Experiment::new(config.clone()).is_err(), "{config:?}");
    }
    assert!("improved".parse::<ExpAlgorithm>().is_ok());
    assert!("improvd"
        .parse::<ExpAlgorithm>()
        .unwrap_err()
        .to_string()
        .contains("improved-strict"));
    let json: ExperimentConfig =
        serde_json::from_str(r#"{"size":30,"pairs":"random","algorithms":["bfs","aco"]}"#).unwrap();
    assert_eq!(json.size, 30);
    assert_eq!(json.maps, 100);
    assert_eq!(json.algorithms, [ExpAlgorithm::BFS, ExpAlgorithm::ACO]);
    // Every algorithm crosses JSON by its name and comes back the same, with the planner
    // and filter its name says.
    for &a in ExpAlgorithm::ALL {
        let text = serde_json::to_string(&a).unwrap();
        assert_eq!(text, format!("\"{}\"", a.name()));
        assert_eq!(serde_json::from_str::<ExpAlgorithm>(&text).unwrap(), a);
        let o = a.options(&PlannerOptions::default());
        assert_eq!(o.algorithm, a.algorithm());
        let planner = a.name().split('-').next().unwrap();
        if a.is_improved() {
            assert_eq!(planner, "improved");
            assert_eq!(a.name(), format!("improved-{}", o.filter.name()));
        } else {
            assert_eq!(a.name(), o.algorithm.name(), "{planner}");
        }
    }
    let e = serde_json::from_str::<ExperimentConfig>(r#"{"algorithms":["astra"]}"#)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unknown algorithm `astra`") && e.contains("improved-deferred"),
        "{e}"
    );
}

fn cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_cosine-astar"))
        .arg("experiment")
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn cli_json_has_exactly_the_issue_keys() {
    let out = cli(&[
        "--size",
        "16",
        "--rates",
        "0.1,0.3",
        "--maps",
        "3",
        "--format",
        "json",
        "--ants",
        "2",
        "--iterations",
        "2",
        "--min-batch-us",
        "0",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Not a terminal: no progress bar.
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<serde_json::Map<String, serde_json::Value>> =
        serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows.len(), 2 * 6);
    for row in &rows {
        let mut keys: Vec<&str> = row.keys().map(|k| k.as_str()).collect();
        keys.sort_unstable();
        let mut want = CSV_COLUMNS.to_vec();
        want.sort_unstable();
        assert_eq!(keys, want);
    }
    let names: Vec<&str> = rows[..6]
        .iter()
        .map(|r| r["algorithm"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "bfs",
            "astar",
            "cp-astar",
            "improved-strict",
            "improved-deferred",
            "aco"
        ]
    );
    assert_eq!(rows[0]["success_rate"], 1.0);
    assert_eq!(rows[0]["mean_deviation"], 0.0);
    assert!(rows[1]["mean_time_us"].as_f64().unwrap() > 0.0);
    // The library gives the same numbers for the same seed.
    let config = ExperimentConfig {
        size: 16,
        rates: vec![0.1, 0.3],
        maps: 3,
        options: PlannerOptions {
            aco: AcoOptions {
                ants: 2,
                iterations: 2,
                seed: 1,
                ..AcoOptions::default()
            },
            ..PlannerOptions::default()
        },
        ..ExperimentConfig::default()
    };
    let lib = run(config, false);
    // serde_json's default float parsing may miss the last bit: compare closely.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
    for (cli_row, lib_row) in rows.iter().zip(&lib.rows) {
        assert_eq!(cli_row["algorithm"], lib_row.algorithm.as_str());
        assert_eq!(cli_row["max_expanded"], lib_row.max_expanded);
        assert!(close(
            cli_row["mean_expanded"].as_f64().unwrap(),
            lib_row.mean_expanded
        ));
        let dev = cli_row["max_deviation"].as_f64().unwrap();
        assert!(close(dev, lib_row.max_deviation.unwrap()));
    }
}

#[test]
fn cli_sweep_and_errors() {
    let out = cli(&[
        "--size",
        "16",
        "--rates",
        "0.2",
        "--maps",
        "2",
        "--format",
        "json",
        "--sweep",
        "omega",
        "--values",
        "0,4",
        "--min-batch-us",
        "0",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    // astar, then improved-strict and improved-deferred for ω 0 and 4.
    assert_eq!(rows.len(), 5);
    assert!(rows[0].get("omega").is_none());
    assert_eq!(rows[1]["omega"], 0.0);
    assert_eq!(rows[2]["omega"], 4.0);
    let out = cli(&[
        "--format",
        "csv",
        "--size",
        "12",
        "--maps",
        "1",
        "--rates",
        "0.1",
        "--min-batch-us",
        "0",
    ]);
    assert!(String::from_utf8_lossy(&out.stdout).starts_with(&CSV_COLUMNS.join(",")));
    for bad in [
        &["--rates", "0.1,1.5"][..],
        &["--algos", "astar,dfs"],
        &["--pairs", "diagonal"],
        &["--size", "1"],
        &["--sweep", "rho"],
    ] {
        let out = cli(bad);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        assert!(!out.stderr.is_empty());
    }
}
