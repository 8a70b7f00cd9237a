//! The paper's experiment (§V) for JavaScript: JS class `Experiment`.
//!
//! A thin layer over [`crate::experiment::Experiment`]: `new Experiment(config)` takes
//! the core's [`ExperimentConfig`] in camelCase (missing fields take the paper's
//! defaults, unknown ones throw), `step()` runs one map, timing each search with
//! `performance.now()`, and `report()` gives the rows with the CLI's JSON keys. The
//! configuration and the report cross the boundary as JSON text: serde_json honours
//! `deny_unknown_fields` (serde-wasm-bindgen does not), and one `JSON.parse` is cheaper
//! than building the objects field by field.

use serde_json::Value;
use wasm_bindgen::prelude::*;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::experiment::{draw_map, Experiment, ExperimentConfig};
use crate::grid::Point;

/// A map where one algorithm found no path (the page's table opens it in the panes).
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
struct Failure {
    rate: f64,
    map_index: u32,
    algorithm: &'static str,
    start: Point,
    goal: Point,
}

/// One map of the experiment, as drawn.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
struct DrawnMapJs {
    text: String,
    start: Point,
    goal: Point,
    bfs_length: f64,
}

// Written by hand (the experiment's types live in the core's experiment module); one key a
// line, so that tests/js/wasm_api.test.mjs can check these keys against what the calls return.
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** The core's ExperimentConfig in camelCase; missing fields take the paper's defaults. */
export interface ExperimentConfig {
  size?: number;
  rates?: number[];
  maps?: number;
  seed?: number | bigint;
  pairs?: 'corners' | 'random';
  algorithms?: ('bfs' | 'dijkstra' | 'astar' | 'cp-astar' | 'improved-strict' | 'improved-deferred' | 'improved-off' | 'aco')[];
  options?: SearchOptions;
  sweep?: ExperimentSweep | null;
  minBatchUs?: number;
  maxRepeats?: number;
  clock?: string;
  batches?: number;
}
/** A sweep of one parameter over values. */
export interface ExperimentSweep {
  param: 'omega' | 'min-cos';
  values: number[];
}
/** One row, with the keys of the CLI's `experiment --format json`. */
export interface ExperimentRow {
  rate: number;
  algorithm: string;
  maps: number;
  success_rate: number;
  mean_expanded: number;
  max_expanded: number;
  mean_time_us: number | null;
  mean_deviation: number | null;
  max_deviation: number | null;
  time_ratio_vs_astar: number | null;
  mean_filtered: number;
  omega?: number;
  min_cos?: number;
}
/** Per row: on how many maps the filter fired, and how many were solved. */
export interface ExperimentRowDetail {
  filterFiredMaps: number;
  found: number;
}
/** Per obstacle rate: maps drawn and redraws of unsolvable ones. */
export interface ExperimentRateSummary {
  rate: number;
  maps: number;
  redraws: number;
}
export interface ExperimentReport {
  description: string;
  rows: ExperimentRow[];
  details: ExperimentRowDetail[];
  rates: ExperimentRateSummary[];
}
/** A map where an algorithm found no path (BFS found one on every map of the experiment). */
export interface ExperimentFailure {
  rate: number;
  mapIndex: number;
  algorithm: string;
  start: { x: number; y: number };
  goal: { x: number; y: number };
}
/** Map `mapIndex` at `rate`, exactly as the experiment drew it: Moving AI text and endpoints. */
export interface ExperimentMap {
  text: string;
  start: { x: number; y: number };
  goal: { x: number; y: number };
  bfsLength: number;
}
"#;

/// What the page's clock is, named in every report made in a browser.
pub const BROWSER_CLOCK: &str = "wall clock, performance.now()";

/// Parses an experiment configuration from JSON text. A missing `clock` names the
/// browser's ([`BROWSER_CLOCK`]); the whole configuration is validated.
///
/// ```
/// use cosine_astar::wasm::experiment::{parse_config, BROWSER_CLOCK};
/// let c = parse_config(r#"{"size": 20, "rates": [0.2], "maps": 3, "pairs": "random"}"#).unwrap();
/// assert_eq!((c.size, c.maps, c.clock.as_str()), (20, 3, BROWSER_CLOCK));
/// let e = parse_config(r#"{"sise": 20}"#).unwrap_err().to_string();
/// assert!(e.contains("unknown experiment config key `sise`"), "{e}");
/// let e = parse_config(r#"{"options": {"omega": "x"}}"#).unwrap_err().to_string();
/// assert!(e.contains("`options.omega`"), "{e}");
/// assert!(parse_config(r#"{"rates": [1.5]}"#).unwrap_err().to_string().contains("[0, 1)"));
/// ```
pub fn parse_config(json: &str) -> Result<ExperimentConfig> {
    let value: Value = serde_json::from_str(json).map_err(|e| {
        let msg = e.to_string();
        // serde_json adds "at line 1 column N", which means nothing for a JS object.
        let msg = msg.split(" at line ").next().unwrap_or(&msg).to_string();
        Error::Parameter(format!("bad experiment config: {msg}"))
    })?;
    config_from_value(value, &[])
}

/// A running experiment (JS class `Experiment`): call `step()` until `finished`.
#[wasm_bindgen(js_name = Experiment)]
#[derive(Debug)]
pub struct JsExperiment {
    inner: Experiment,
    failures: Vec<Failure>,
}

#[wasm_bindgen(js_class = Experiment)]
impl JsExperiment {
    /// An experiment from a configuration object (the core's ExperimentConfig in
    /// camelCase, e.g. `{ size: 30, rates: [0.2, 0.3], maps: 5, seed: 1, pairs:
    /// 'random', algorithms: ['bfs', 'astar'], options: { omega: 1, minCos: 0.5 } }`).
    /// Throws on an unknown field or a bad value.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "ExperimentConfig")] config: JsValue,
    ) -> std::result::Result<JsExperiment, JsError> {
        let config = config_arg(&config).map_err(super::js_err)?;
        let inner = Experiment::new(config).map_err(super::js_err)?;
        Ok(JsExperiment {
            inner,
            failures: Vec::new(),
        })
    }

    /// Runs the next map (every algorithm on it, each timed with `performance.now()`);
    /// returns false, doing nothing, once every map is done.
    pub fn step(&mut self) -> std::result::Result<bool, JsError> {
        let mut clock = || super::now_ms() * 1000.0;
        let unit = self.inner.step(Some(&mut clock)).map_err(super::js_err)?;
        let Some(unit) = unit else {
            return Ok(false);
        };
        for (variant, r) in self.inner.variants().iter().zip(&unit.results) {
            if r.length.is_none() {
                self.failures.push(Failure {
                    rate: unit.rate,
                    map_index: unit.map_index,
                    algorithm: variant.algorithm.name(),
                    start: unit.start,
                    goal: unit.goal,
                });
            }
        }
        Ok(true)
    }

    /// The maps where an algorithm found no path so far, in the order they were run:
    /// `[{ rate, mapIndex, algorithm, start, goal }]` (every map has a path: BFS found it).
    #[wasm_bindgen(unchecked_return_type = "ExperimentFailure[]")]
    pub fn failures(&self) -> std::result::Result<JsValue, JsError> {
        super::convert::to_js(&self.failures)
    }

    /// Map `index` at obstacle `rate` exactly as this experiment draws it (same seed, same
    /// redraws): `{ text, start, goal, bfsLength }`, `text` in the Moving AI format. Throws
    /// when the rate is not one of the experiment's or the index is out of range.
    #[wasm_bindgen(js_name = drawMap, unchecked_return_type = "ExperimentMap")]
    pub fn draw_map(&self, rate: f64, index: u32) -> std::result::Result<JsValue, JsError> {
        let config = self.inner.config();
        if !config.rates.contains(&rate) {
            return Err(super::js_err(Error::Parameter(format!(
                "rate {rate} is not one of this experiment's ({:?})",
                config.rates
            ))));
        }
        if index >= config.maps {
            return Err(super::js_err(Error::Parameter(format!(
                "map {index} is out of range: this experiment draws {} maps per rate",
                config.maps
            ))));
        }
        let m = draw_map(config, rate, index).map_err(super::js_err)?;
        super::convert::to_js(&DrawnMapJs {
            text: crate::movingai::write_map(&m.grid),
            start: m.start,
            goal: m.goal,
            bfs_length: m.bfs.length.unwrap_or(f64::NAN),
        })
    }

    /// Maps done so far.
    #[wasm_bindgen(getter)]
    pub fn done(&self) -> u32 {
        self.inner.done() as u32
    }

    /// Maps in all (rates × maps per rate).
    #[wasm_bindgen(getter)]
    pub fn total(&self) -> u32 {
        self.inner.total() as u32
    }

    /// Whether every map is done.
    #[wasm_bindgen(getter)]
    pub fn finished(&self) -> bool {
        self.inner.is_finished()
    }

    /// The report so far: `{ description, rows, details, rates }`; `rows` have the CLI's
    /// JSON keys (`rate`, `algorithm`, `success_rate`, `mean_expanded`, …).
    #[wasm_bindgen(unchecked_return_type = "ExperimentReport")]
    pub fn report(&self) -> std::result::Result<JsValue, JsError> {
        super::convert::to_js(&self.inner.report())
    }

    /// The report so far as CSV (the CLI's `--format csv`).
    pub fn csv(&self) -> String {
        self.inner.report().to_csv()
    }

    /// One line naming the tie-break, the maps, the options and the clock.
    pub fn describe(&self) -> String {
        self.inner.config().describe()
    }

    /// The configuration in effect, defaults filled in.
    #[wasm_bindgen(unchecked_return_type = "ExperimentConfig")]
    pub fn config(&self) -> std::result::Result<JsValue, JsError> {
        super::convert::to_js(self.inner.config())
    }
}

/// A JS configuration object read as JSON data ([`super::convert::JsReader`]: plain
/// objects only, every bad key named), then deserialized and checked.
fn config_arg(config: &JsValue) -> Result<ExperimentConfig> {
    if config.is_undefined() || config.is_null() {
        return parse_config("{}");
    }
    let mut reader = super::convert::JsReader::default();
    let value = reader.read("the experiment config", config)?;
    config_from_value(value, &reader.undefined)
}

/// The configuration from JSON data: a missing `clock` names the browser's.
fn config_from_value(mut value: Value, undefined: &[String]) -> Result<ExperimentConfig> {
    let Some(object) = value.as_object_mut() else {
        return Err(Error::Parameter(
            "the experiment config must be a plain object such as { size: 80, rates: [0.1, 0.2], maps: 100 }"
                .into(),
        ));
    };
    if !object.contains_key("clock") {
        object.insert("clock".into(), Value::String(BROWSER_CLOCK.into()));
    }
    let config: ExperimentConfig =
        super::convert::from_value("experiment config key", value, undefined)?;
    config.validate()?;
    Ok(config)
}
