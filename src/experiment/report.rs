//! The rows of an experiment and their table and CSV forms.

use std::fmt::Write as _;

use serde::Serialize;

use super::config::{ExpAlgorithm, SweepParam};
use super::run::{Acc, Experiment};

/// One row of a report. It serialises to exactly the keys `experiment --format json` and
/// the page's `report()` promise (`rate`, `algorithm`, `maps`, `success_rate`, …, see
/// `docs/js-api.md`), plus `omega` or `min_cos` in a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// Obstacle rate.
    pub rate: f64,
    /// Algorithm name (`bfs`, `astar`, `cp-astar`, `improved-strict`, …).
    pub algorithm: String,
    /// Maps searched.
    pub maps: u32,
    /// Share of maps where a path was found (every map has one).
    pub success_rate: f64,
    /// Mean cells expanded, over all maps (ACO: ant moves).
    pub mean_expanded: f64,
    /// Most cells expanded on one map.
    pub max_expanded: u64,
    /// Mean time per search in µs; `None` when untimed.
    pub mean_time_us: Option<f64>,
    /// Mean (L − L_BFS) / L_BFS over maps where both found a path.
    pub mean_deviation: Option<f64>,
    /// Largest such deviation.
    pub max_deviation: Option<f64>,
    /// mean_time_us / A\*'s at the same rate; `None` without A\* or times.
    pub time_ratio_vs_astar: Option<f64>,
    /// Mean cells rejected by the cosine filter.
    pub mean_filtered: f64,
    /// ω of this row, in an ω sweep.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega: Option<f64>,
    /// c_min of this row, in a c_min sweep.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min_cos: Option<f64>,
}

/// What a row does not carry but a reader of the filter question needs.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RowDetail {
    /// Maps on which the filter rejected at least one cell.
    pub filter_fired_maps: u32,
    /// Maps on which a path was found.
    pub found: u32,
}

/// Per obstacle rate.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RateSummary {
    /// The rate.
    pub rate: f64,
    /// Maps done.
    pub maps: u32,
    /// Maps drawn again because BFS could not reach the goal.
    pub redraws: u64,
}

/// The result of an experiment (complete once every step is done).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Report {
    /// [`ExperimentConfig::describe`](super::ExperimentConfig::describe): the tie-break and everything else.
    pub description: String,
    /// One per rate and variant, rate-major.
    pub rows: Vec<Row>,
    /// In the order of `rows`.
    pub details: Vec<RowDetail>,
    /// One per rate.
    pub rates: Vec<RateSummary>,
}

impl Experiment {
    /// The rows so far (all of them once finished).
    pub fn report(&self) -> Report {
        let nv = self.variants.len();
        let mut rows = Vec::new();
        let mut details = Vec::new();
        let mut rates = Vec::new();
        for (ri, &rate) in self.config.rates.iter().enumerate() {
            let accs = &self.acc[ri * nv..(ri + 1) * nv];
            let mean_time = |a: &Acc| (a.timed > 0).then(|| a.time_us / a.timed as f64);
            let astar = self
                .variants
                .iter()
                .position(|v| v.algorithm == ExpAlgorithm::ASTAR)
                .and_then(|i| mean_time(&accs[i]));
            for (variant, a) in self.variants.iter().zip(accs) {
                let per_map = |x: f64| if a.maps > 0 { x / a.maps as f64 } else { 0.0 };
                let t = mean_time(a);
                let param = |p: SweepParam| {
                    self.config
                        .sweep
                        .as_ref()
                        .filter(|s| s.param == p)
                        .and(variant.param)
                };
                rows.push(Row {
                    rate,
                    algorithm: variant.algorithm.name().to_string(),
                    maps: a.maps,
                    success_rate: per_map(a.found as f64),
                    mean_expanded: per_map(a.expanded as f64),
                    max_expanded: a.max_expanded,
                    mean_time_us: t,
                    mean_deviation: (a.dev_n > 0).then(|| a.dev_sum / a.dev_n as f64),
                    max_deviation: (a.dev_n > 0).then_some(a.dev_max),
                    time_ratio_vs_astar: match (t, astar) {
                        (Some(t), Some(base)) if base > 0.0 => Some(t / base),
                        _ => None,
                    },
                    mean_filtered: per_map(a.filtered as f64),
                    omega: param(SweepParam::Omega),
                    min_cos: param(SweepParam::MinCos),
                });
                details.push(RowDetail {
                    filter_fired_maps: a.fired,
                    found: a.found,
                });
            }
            rates.push(RateSummary {
                rate,
                maps: accs.first().map_or(0, |a| a.maps),
                redraws: self.redraws[ri],
            });
        }
        Report {
            description: self.config.describe(),
            rows,
            details,
            rates,
        }
    }
}

/// The columns of [`Report::to_csv`], the JSON keys in order.
pub const CSV_COLUMNS: [&str; 11] = [
    "rate",
    "algorithm",
    "maps",
    "success_rate",
    "mean_expanded",
    "max_expanded",
    "mean_time_us",
    "mean_deviation",
    "max_deviation",
    "time_ratio_vs_astar",
    "mean_filtered",
];

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

impl Report {
    /// The sweep parameter's JSON key, if the rows carry one.
    fn sweep_key(&self) -> Option<&'static str> {
        if self.rows.iter().any(|r| r.omega.is_some()) {
            Some("omega")
        } else if self.rows.iter().any(|r| r.min_cos.is_some()) {
            Some("min_cos")
        } else {
            None
        }
    }

    /// Comma-separated values with a header of the JSON keys (and the swept
    /// parameter first in a sweep); empty cells for missing values.
    pub fn to_csv(&self) -> String {
        let key = self.sweep_key();
        let mut s = String::new();
        if let Some(k) = key {
            s += k;
            s += ",";
        }
        s += &CSV_COLUMNS.join(",");
        s += "\n";
        for r in &self.rows {
            if key.is_some() {
                s += &opt(r.omega.or(r.min_cos));
                s += ",";
            }
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{},{},{},{}",
                r.rate,
                r.algorithm,
                r.maps,
                r.success_rate,
                r.mean_expanded,
                r.max_expanded,
                opt(r.mean_time_us),
                opt(r.mean_deviation),
                opt(r.max_deviation),
                opt(r.time_ratio_vs_astar),
                r.mean_filtered
            );
        }
        s
    }

    /// A table for people: the description, then one line per row. Deviations are in
    /// percent; "fired" is the share of maps where the filter rejected a cell.
    pub fn to_table(&self) -> String {
        let key = self.sweep_key();
        let mut s = String::new();
        let _ = writeln!(s, "# {}", self.description);
        let redraws: Vec<String> = self
            .rates
            .iter()
            .map(|r| format!("{:.0}%: {}", r.rate * 100.0, r.redraws))
            .collect();
        let _ = writeln!(
            s,
            "# maps redrawn (goal unreachable): {}",
            redraws.join(", ")
        );
        let pcol = key.map_or(String::new(), |k| format!("{k:>8} "));
        let _ = writeln!(
            s,
            "{:>5} {:<18} {pcol}{:>5} {:>8} {:>9} {:>7} {:>10} {:>8} {:>10} {:>10} {:>9} {:>6}",
            "rate",
            "algorithm",
            "maps",
            "success",
            "mean exp",
            "max exp",
            "mean µs",
            "vs A*",
            "mean dev%",
            "max dev%",
            "filtered",
            "fired"
        );
        let f = |v: Option<f64>, scale: f64, digits: usize| {
            v.map_or("-".to_string(), |x| format!("{:.*}", digits, x * scale))
        };
        for (r, d) in self.rows.iter().zip(&self.details) {
            let p = match key {
                Some(_) => format!("{:>8} ", f(r.omega.or(r.min_cos), 1.0, 2)),
                None => String::new(),
            };
            let _ = writeln!(
                s,
                "{:>5} {:<18} {p}{:>5} {:>8.3} {:>9.1} {:>7} {:>10} {:>8} {:>10} {:>10} {:>9.1} {:>5.0}%",
                format!("{:.0}%", r.rate * 100.0),
                r.algorithm,
                r.maps,
                r.success_rate,
                r.mean_expanded,
                r.max_expanded,
                f(r.mean_time_us, 1.0, 1),
                f(r.time_ratio_vs_astar, 1.0, 3),
                f(r.mean_deviation, 100.0, 4),
                f(r.max_deviation, 100.0, 3),
                r.mean_filtered,
                if r.maps > 0 {
                    100.0 * d.filter_fired_maps as f64 / r.maps as f64
                } else {
                    0.0
                }
            );
        }
        s
    }
}
