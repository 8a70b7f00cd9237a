//! The experiment gives the same numbers natively and in wasm (`wasm-pack test --node`):
//! both must reproduce one fingerprint of a small run's CSV (times left out).

use cosine_astar::aco::AcoOptions;
use cosine_astar::experiment::{Experiment, ExperimentConfig, Pairs};
use cosine_astar::planner::PlannerOptions;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// FNV-1a, 64 bits: a fingerprint that needs no dependency.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

fn csv(pairs: Pairs) -> String {
    let config = ExperimentConfig {
        size: 24,
        rates: vec![0.2, 0.35],
        maps: 6,
        seed: 42,
        pairs,
        options: PlannerOptions {
            aco: AcoOptions {
                ants: 3,
                iterations: 3,
                beta: 2.5, // not whole: exercises libm's pow
                ..AcoOptions::default()
            },
            ..PlannerOptions::default()
        },
        ..ExperimentConfig::default()
    };
    let mut exp = Experiment::new(config).unwrap();
    while exp.step(None).unwrap().is_some() {}
    exp.report().to_csv()
}

#[test]
fn same_numbers_on_every_platform() {
    let corners = csv(Pairs::Corners);
    let random = csv(Pairs::Random);
    // The runs are not trivial: ACO deviates somewhere and the strict filter fails
    // somewhere, so the fingerprint covers those paths of the code too.
    let rows = |text: &str, algorithm: &str| -> Vec<Vec<String>> {
        text.lines()
            .map(|l| l.split(',').map(str::to_string).collect::<Vec<_>>())
            .filter(|f| f[1] == algorithm)
            .collect()
    };
    // CSV columns: rate, algorithm, maps, success_rate, …, max_deviation (8), ….
    let aco_deviates = [&corners, &random]
        .iter()
        .flat_map(|t| rows(t, "aco"))
        .any(|f| f[8].parse::<f64>().is_ok_and(|d| d > 0.0));
    assert!(aco_deviates, "ACO never deviates:\n{corners}\n{random}");
    let strict_fails = rows(&random, "improved-strict")
        .iter()
        .any(|f| f[3].parse::<f64>().is_ok_and(|s| s < 1.0));
    assert!(strict_fails, "the strict filter never fails:\n{random}");
    let got = (fnv1a(corners.as_bytes()), fnv1a(random.as_bytes()));
    assert_eq!(
        got,
        (15783256962160637264, 11877378770391730602),
        "corners:\n{corners}\nrandom:\n{random}"
    );
}
