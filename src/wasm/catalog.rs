//! What the page needs to know about the planners, said once, here: every algorithm with its
//! name, label and explanation and the options it reads; every option with its range,
//! default and help text; the tie-breaks, filter modes and heuristics; the palette of the
//! cell states; the limits (grid side, MILP size). JavaScript reads it with `catalog()` and
//! builds its menus, inputs and checks from it, so a new option or range changes here only.
//!
//! Defaults, names and limits come from the core's own constants and enums; the ranges are
//! those [`PlannerOptions::validate`] enforces, and a test below checks that they agree.
//! It crosses as JSON through [`super::convert::to_js`], like every other result, and its
//! TypeScript types (`Catalog`, `CatalogOption`, …) are generated from the structs below.
//! (The file is long because it holds the words the page shows for every planner and
//! option: one place for them is the point.)

use serde::Serialize;
use tsify_next::Tsify;
use wasm_bindgen::prelude::*;

use crate::aco::AcoOptions;
use crate::experiment::{ExpAlgorithm, Pairs};
use crate::grid::{Neighborhood, MAX_SIDE};
use crate::heuristic::Heuristic;
use crate::planner::{Algorithm, PlannerOptions};
use crate::search::{CellState, FilterMode, TieBreak};

/// A value of a menu and its label.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct CatalogChoice {
    /// The value (a name, or a number for the neighbourhood).
    #[tsify(type = "string | number")]
    pub value: CatalogValue,
    /// Its label.
    pub label: &'static str,
}

/// An option's value: a name, a number or a flag.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[serde(untagged)]
pub enum CatalogValue {
    /// A name.
    Text(&'static str),
    /// A number.
    Number(f64),
    /// A flag.
    Flag(bool),
}

/// One planner option.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct CatalogOption {
    /// The key in the page's options (and in `SearchOptions`, unless `path` says otherwise).
    pub key: &'static str,
    /// Where it goes in `SearchOptions`, e.g. `["aco", "seed"]`.
    pub path: Vec<&'static str>,
    /// Label of the control.
    pub label: &'static str,
    /// The name used in messages ("ω", "c_min", "Ants").
    pub short: &'static str,
    /// One-line explanation.
    pub help: &'static str,
    /// `select`, `checkbox` or `number`.
    #[tsify(type = "'select' | 'checkbox' | 'number'")]
    pub kind: &'static str,
    /// The menu of a select.
    pub choices: Option<Vec<CatalogChoice>>,
    /// Numbers: the smallest accepted (null: unbounded).
    pub min: Option<f64>,
    /// Numbers: the largest accepted (null: unbounded).
    pub max: Option<f64>,
    /// The control's step.
    pub step: Option<f64>,
    /// Whole numbers only.
    pub integer: bool,
    /// The default.
    pub default: CatalogValue,
}

/// One planner.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct CatalogAlgorithm {
    /// The name in options and on the command line.
    #[tsify(type = "SearchOptions['algorithm'] & string")]
    pub name: &'static str,
    /// Short label.
    pub label: &'static str,
    /// Full name.
    pub title: &'static str,
    /// What it does, in a sentence or two.
    pub explain: &'static str,
    /// The options it reads.
    pub options: Vec<&'static str>,
    /// What its "expanded" counter counts ("cells" or "ant moves").
    pub work: &'static str,
    /// Whether it has an OPEN list.
    pub has_open: bool,
    /// Its tie-break in words when it has no tie option (BFS, ACO, MILP), else null.
    pub fixed_tie_break: Option<&'static str>,
    /// Whether the workbench offers it in a pane (MILP has a panel of its own).
    pub in_panes: bool,
}

/// A cell state's name and colour.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct CatalogStateColor {
    /// The state's name (as `inspect()` reports it).
    #[tsify(type = "CellStateName")]
    pub name: &'static str,
    /// CSS colour `#rrggbb`.
    pub color: String,
}

/// The palette `search.paint()` uses.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct CatalogPalette {
    /// The cell-state colours by state byte (the `states()` view).
    pub states: Vec<CatalogStateColor>,
    /// The start cell.
    pub start: String,
    /// The goal cell.
    pub goal: String,
    /// "Where A and B differ": cells only the first pane expanded.
    #[serde(rename = "onlyA")]
    pub only_a: String,
    /// Cells only the second pane expanded.
    #[serde(rename = "onlyB")]
    pub only_b: String,
}

/// Sizes the core accepts.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct CatalogLimits {
    /// Largest grid side.
    pub max_side: u32,
    /// Most cells the MILP planner takes.
    pub milp_max_cells: usize,
    /// Obstacle rates of random maps: from this…
    pub min_obstacle_rate: f64,
    /// …up to, not including, this.
    pub max_obstacle_rate_exclusive: f64,
}

/// An algorithm of the experiment and whether it runs by default.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct CatalogExperimentAlgorithm {
    /// Its row name.
    pub name: &'static str,
    /// Whether the default experiment runs it.
    pub default: bool,
}

/// What the experiment offers.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[tsify(missing_as_null)]
pub struct CatalogExperiment {
    /// The algorithms, in row order.
    pub algorithms: Vec<CatalogExperimentAlgorithm>,
    /// Start/goal placements.
    pub pairs: Vec<&'static str>,
}

/// Everything above.
#[derive(Debug, Clone, PartialEq, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
#[tsify(missing_as_null)]
pub struct Catalog {
    /// The crate version.
    pub version: &'static str,
    /// The planners, in menu order.
    pub algorithms: Vec<CatalogAlgorithm>,
    /// Every option.
    pub options: Vec<CatalogOption>,
    /// The tie-breaks, in menu order.
    pub tie_breaks: Vec<CatalogChoice>,
    /// The filter modes, in menu order.
    pub filter_modes: Vec<CatalogChoice>,
    /// The heuristics a pane offers ("" = the neighbourhood's default).
    pub heuristics: Vec<CatalogChoice>,
    /// The cell colours.
    pub palette: CatalogPalette,
    /// The core's limits.
    pub limits: CatalogLimits,
    /// The experiment's algorithms and placements.
    pub experiment: CatalogExperiment,
}

fn tie_label(t: TieBreak) -> &'static str {
    match t {
        TieBreak::Fifo => "FIFO (first in)",
        TieBreak::Lifo => "LIFO (last in)",
        TieBreak::HighG => "high G first",
        TieBreak::LowG => "low G first",
    }
}

fn filter_label(f: FilterMode) -> &'static str {
    match f {
        FilterMode::Strict => "strict (paper)",
        FilterMode::Deferred => "deferred (complete, not always optimal)",
        FilterMode::Off => "off",
    }
}

fn heuristic_label(h: Heuristic) -> &'static str {
    match h {
        Heuristic::Manhattan => "Manhattan",
        Heuristic::Octile => "octile",
        Heuristic::Euclidean => "Euclidean",
        Heuristic::Zero => "zero (Dijkstra)",
    }
}

/// The names of the cell states, by state byte.
pub const STATE_NAMES: [(CellState, &str); 6] = [
    (CellState::Free, "free"),
    (CellState::Blocked, "blocked"),
    (CellState::Open, "open"),
    (CellState::Closed, "closed"),
    (CellState::Filtered, "filtered"),
    (CellState::Path, "path"),
];

fn hex(rgba: [u8; 4]) -> String {
    format!("#{:02x}{:02x}{:02x}", rgba[0], rgba[1], rgba[2])
}

fn text(s: &'static str) -> CatalogValue {
    CatalogValue::Text(s)
}

#[allow(clippy::too_many_arguments)]
fn number(
    key: &'static str,
    path: Vec<&'static str>,
    label: &'static str,
    short: &'static str,
    help: &'static str,
    (min, max, step): (Option<f64>, Option<f64>, f64),
    integer: bool,
    default: f64,
) -> CatalogOption {
    CatalogOption {
        key,
        path,
        label,
        short,
        help,
        kind: "number",
        choices: None,
        min,
        max,
        step: Some(step),
        integer,
        default: CatalogValue::Number(default),
    }
}

fn select(
    key: &'static str,
    label: &'static str,
    help: &'static str,
    choices: Vec<CatalogChoice>,
    default: CatalogValue,
) -> CatalogOption {
    CatalogOption {
        key,
        path: vec![key],
        label,
        short: label,
        help,
        kind: "select",
        choices: Some(choices),
        min: None,
        max: None,
        step: None,
        integer: false,
        default,
    }
}

/// The options every planner reads, in the order the controls show them.
pub fn options() -> Vec<CatalogOption> {
    let d = PlannerOptions::default();
    let aco = AcoOptions::default();
    let neighborhoods = [Neighborhood::Four, Neighborhood::Eight]
        .iter()
        .map(|&n| CatalogChoice {
            value: CatalogValue::Number(f64::from(u8::from(n))),
            label: match n {
                Neighborhood::Four => "4-connected",
                Neighborhood::Eight => "8-connected",
            },
        })
        .collect();
    vec![
        select(
            "neighborhood",
            "Neighbourhood",
            "4: up/down/left/right (the paper's). 8: diagonals too, cost √2, no corner cutting.",
            neighborhoods,
            CatalogValue::Number(f64::from(u8::from(d.neighborhood))),
        ),
        select(
            "heuristic",
            "Heuristic H",
            "Estimate of the distance to the goal E. Auto: Manhattan for 4, octile for 8 (both exact on an empty grid).",
            heuristics(),
            text(d.heuristic.map_or("", Heuristic::name)),
        ),
        select(
            "tie",
            "Tie-break",
            "Which of several cells with equal F leaves OPEN first. It changes what is expanded — and, with H₁, the path.",
            tie_breaks(),
            text(d.tie.name()),
        ),
        CatalogOption {
            key: "cosine",
            path: vec!["cosine"],
            label: "Cosine term",
            short: "cosine term",
            help: "H₁ = H − ω·cos θ (Eq. 7): cells near the line S→E get a smaller F.",
            kind: "checkbox",
            choices: None,
            min: None,
            max: None,
            step: None,
            integer: false,
            default: CatalogValue::Flag(d.cosine),
        },
        number(
            "omega",
            vec!["omega"],
            "ω (weight)",
            "ω",
            "Weight of the cosine term. On a 4-grid, 1 only reorders ties (see why); larger can reorder cells of different F and trade optimality.",
            (Some(0.0), None, 0.1),
            false,
            d.omega,
        ),
        number(
            "crossWeight",
            vec!["crossWeight"],
            "Cross weight w",
            "the cross weight",
            "CP-A* adds w·|cross(P−E, S−E)| to H. 0.001 is the usual choice; it stays a tie-breaker while w·|cross| < 2.",
            (Some(0.0), Some(1.0), 0.001),
            false,
            d.cross_weight,
        ),
        number(
            "minCos",
            vec!["minCos"],
            "c_min",
            "c_min",
            "Keep a neighbour only if cos θ ≥ c_min. 0.5 = the paper's 60°; −1 keeps everything.",
            (Some(-1.0), Some(1.0), 0.05),
            false,
            d.min_cos,
        ),
        select(
            "filter",
            "Filter",
            "strict: a filtered cell is gone (the paper; may miss paths). deferred: it waits until OPEN is empty (complete). off: no filter.",
            filter_modes(),
            text(d.filter.name()),
        ),
        number(
            "ants",
            vec!["aco", "ants"],
            "Ants",
            "Ants",
            "Ants per iteration; each walks from S until it reaches E or gets stuck.",
            (Some(1.0), Some(10_000.0), 1.0),
            true,
            f64::from(aco.ants),
        ),
        number(
            "iterations",
            vec!["aco", "iterations"],
            "Iterations",
            "Iterations",
            "Rounds of ants; pheromone evaporates and is laid after each round.",
            (Some(1.0), Some(100_000.0), 1.0),
            true,
            f64::from(aco.iterations),
        ),
        number(
            "alpha",
            vec!["aco", "alpha"],
            "α (pheromone)",
            "α (pheromone)",
            "Weight of the pheromone τ in an ant's choice τ^α · η^β.",
            (Some(0.0), Some(20.0), 0.5),
            false,
            aco.alpha,
        ),
        number(
            "beta",
            vec!["aco", "beta"],
            "β (heuristic)",
            "β (heuristic)",
            "Weight of η = 1 / (1 + c + H(next) − H(here)), one over one plus the step's cost beyond its progress towards E: how strongly ants head for E.",
            (Some(0.0), Some(20.0), 0.5),
            false,
            aco.beta,
        ),
        number(
            "rho",
            vec!["aco", "rho"],
            "ρ (evaporation)",
            "ρ (evaporation)",
            "Share of pheromone that evaporates after each iteration (0–1).",
            (Some(0.0), Some(1.0), 0.05),
            false,
            aco.rho,
        ),
        number(
            "acoSeed",
            vec!["aco", "seed"],
            "Ant seed",
            "Ant seed",
            "Seed of the ants' random choices: the same seed gives the same run here and in the CLI.",
            // JavaScript's Number.MAX_SAFE_INTEGER: larger numbers do not cross as integers.
            (Some(0.0), Some(crate::wasm::args::MAX_SAFE_INTEGER - 1.0), 1.0),
            true,
            aco.seed as f64,
        ),
    ]
}

/// The tie-breaks, labelled.
pub fn tie_breaks() -> Vec<CatalogChoice> {
    TieBreak::ALL
        .iter()
        .map(|&t| CatalogChoice {
            value: text(t.name()),
            label: tie_label(t),
        })
        .collect()
}

/// The filter modes, labelled, the paper's first.
pub fn filter_modes() -> Vec<CatalogChoice> {
    [FilterMode::Strict, FilterMode::Deferred, FilterMode::Off]
        .iter()
        .map(|&f| CatalogChoice {
            value: text(f.name()),
            label: filter_label(f),
        })
        .collect()
}

/// The heuristics a pane offers: "" (auto: the neighbourhood's default), then each base
/// heuristic (the zero heuristic is Dijkstra, a planner of its own).
pub fn heuristics() -> Vec<CatalogChoice> {
    let mut out = vec![CatalogChoice {
        value: text(""),
        label: "auto",
    }];
    out.extend(
        Heuristic::ALL
            .iter()
            .filter(|&&h| h != Heuristic::Zero)
            .map(|&h| CatalogChoice {
                value: text(h.name()),
                label: heuristic_label(h),
            }),
    );
    out
}

fn algorithm_info(a: Algorithm) -> CatalogAlgorithm {
    let best_first = ["neighborhood", "heuristic", "tie"];
    let (label, title, explain, options): (_, _, _, Vec<&'static str>) = match a {
        Algorithm::Bfs => (
            "BFS",
            "Breadth-first search",
            "Expands cells in the order they were found. Fewest steps on a 4-grid: the paper's reference.",
            vec!["neighborhood"],
        ),
        Algorithm::Dijkstra => (
            "Dijkstra",
            "Dijkstra's algorithm",
            "A* with H = 0: expands by cost from S. The reference for 8-connected grids.",
            vec!["neighborhood", "tie"],
        ),
        Algorithm::Astar => (
            "A*",
            "A* (F = G + H)",
            "Expands the OPEN cell with the lowest F = G + H. Optimal with an admissible H.",
            best_first.to_vec(),
        ),
        Algorithm::CpAstar => (
            "CP-A*",
            "A* with the cross-product tie-breaker",
            "Adds w·|cross(P−E, S−E)| to H to prefer cells near the line S→E. With w = 0.001, only a tie-breaker while the term stays below 2 (corner to corner: 4-grids up to 45×45); on larger maps it can return a longer path.",
            [&best_first[..], &["crossWeight"]].concat(),
        ),
        Algorithm::Improved => (
            "Improved A*",
            "The paper's improved A*",
            "F = G + H − ω·cos θ, and neighbours with cos θ < c_min are filtered (§IV-B).",
            [&best_first[..], &["cosine", "omega", "minCos", "filter"]].concat(),
        ),
        Algorithm::Aco => (
            "ACO",
            "Ant colony optimisation",
            "Ants walk at random, biased by pheromone and by distance to E; the best path of all ants wins. No optimality guarantee.",
            vec!["neighborhood", "ants", "iterations", "alpha", "beta", "rho", "acoSeed"],
        ),
        Algorithm::Milp => (
            "MILP",
            "The paper's exact model (§III-B)",
            "One 0/1 variable per move between adjacent free cells, flow conservation at every free cell, minimise the path cost; solved by the microlp simplex.",
            vec!["neighborhood"],
        ),
    };
    CatalogAlgorithm {
        name: a.name(),
        label,
        title,
        explain,
        options,
        work: if a == Algorithm::Aco {
            "ant moves"
        } else {
            "cells"
        },
        has_open: a != Algorithm::Aco,
        fixed_tie_break: match a {
            Algorithm::Bfs => Some("FIFO queue"),
            Algorithm::Aco => Some("none (random, seeded)"),
            Algorithm::Milp => Some("the solver's"),
            _ => None,
        },
        in_panes: a != Algorithm::Milp,
    }
}

/// The catalog.
pub fn catalog() -> Catalog {
    use super::paint::{GOAL, PALETTE, START};
    Catalog {
        version: env!("CARGO_PKG_VERSION"),
        algorithms: Algorithm::ALL.iter().map(|&a| algorithm_info(a)).collect(),
        options: options(),
        tie_breaks: tie_breaks(),
        filter_modes: filter_modes(),
        heuristics: heuristics(),
        palette: CatalogPalette {
            states: STATE_NAMES
                .iter()
                .map(|&(s, name)| CatalogStateColor {
                    name,
                    color: hex(PALETTE[s as usize]),
                })
                .collect(),
            start: hex(START),
            goal: hex(GOAL),
            only_a: hex(super::paint::ONLY_A),
            only_b: hex(super::paint::ONLY_B),
        },
        limits: CatalogLimits {
            max_side: MAX_SIDE,
            milp_max_cells: crate::milp::MAX_CELLS,
            min_obstacle_rate: 0.0,
            max_obstacle_rate_exclusive: 1.0,
        },
        experiment: CatalogExperiment {
            algorithms: ExpAlgorithm::ALL
                .iter()
                .map(|&a| CatalogExperimentAlgorithm {
                    name: a.name(),
                    default: ExpAlgorithm::DEFAULT.contains(&a),
                })
                .collect(),
            pairs: [Pairs::Corners, Pairs::Random]
                .iter()
                .map(|p| p.name())
                .collect(),
        },
    }
}

/// The catalog for JavaScript: algorithms, options (ranges, defaults, help), tie-breaks,
/// filter modes, heuristics, palette and limits, as plain objects and arrays.
#[wasm_bindgen(js_name = catalog, unchecked_return_type = "Catalog")]
pub fn catalog_js() -> Result<JsValue, JsError> {
    super::convert::to_js(&catalog())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{Grid, Point};

    /// Options with one field set from a number, as the page would send it.
    fn with(key: &str, v: f64) -> PlannerOptions {
        let mut o = PlannerOptions::new(Algorithm::Improved);
        match key {
            "omega" => o.omega = v,
            "minCos" => o.min_cos = v,
            "crossWeight" => o.cross_weight = v,
            "ants" => o.aco.ants = v as u32,
            "iterations" => o.aco.iterations = v as u32,
            "alpha" => o.aco.alpha = v,
            "beta" => o.aco.beta = v,
            "rho" => o.aco.rho = v,
            "acoSeed" => o.aco.seed = v as u64,
            _ => panic!("no number option {key}"),
        }
        o
    }

    #[test]
    fn ranges_are_the_ones_validate_enforces() {
        // The bounds the core itself checks (the others are the page's choice: α, β ≤ 20,
        // the seed within a double's exact integers).
        let core_min = [
            "omega",
            "minCos",
            "crossWeight",
            "ants",
            "iterations",
            "alpha",
            "beta",
            "rho",
        ];
        let core_max = ["minCos", "crossWeight", "ants", "iterations", "rho"];
        for o in options().iter().filter(|o| o.kind == "number") {
            let (min, max) = (o.min.unwrap(), o.max);
            assert!(with(o.key, min).validate().is_ok(), "{}: min {min}", o.key);
            if let Some(max) = max {
                assert!(with(o.key, max).validate().is_ok(), "{}: max {max}", o.key);
            }
            let eps = if o.integer { 1.0 } else { 1e-9 };
            if core_min.contains(&o.key) {
                assert!(
                    with(o.key, min - eps).validate().is_err(),
                    "{}: below min",
                    o.key
                );
            }
            if core_max.contains(&o.key) {
                assert!(
                    with(o.key, max.unwrap() + eps).validate().is_err(),
                    "{}: above max",
                    o.key
                );
            } else if o.key != "acoSeed" && o.key != "alpha" && o.key != "beta" {
                assert!(max.is_none(), "{}: a max the core does not enforce", o.key);
            }
        }
    }

    #[test]
    fn defaults_are_the_cores() {
        let opts = options();
        let get = |k: &str| opts.iter().find(|o| o.key == k).unwrap().default.clone();
        let d = PlannerOptions::default();
        assert_eq!(get("omega"), CatalogValue::Number(d.omega));
        assert_eq!(get("minCos"), CatalogValue::Number(d.min_cos));
        assert_eq!(get("crossWeight"), CatalogValue::Number(d.cross_weight));
        assert_eq!(get("tie"), CatalogValue::Text(d.tie.name()));
        assert_eq!(get("filter"), CatalogValue::Text(d.filter.name()));
        assert_eq!(get("cosine"), CatalogValue::Flag(d.cosine));
        assert_eq!(get("neighborhood"), CatalogValue::Number(4.0));
        assert_eq!(get("ants"), CatalogValue::Number(f64::from(d.aco.ants)));
        // Every select's default is one of its choices.
        for o in &opts {
            if let Some(c) = &o.choices {
                assert!(c.iter().any(|c| c.value == o.default), "{}", o.key);
            }
        }
    }

    #[test]
    fn every_algorithm_plans_with_the_options_it_lists() {
        let grid = Grid::new(6, 6).unwrap();
        let keys: Vec<&str> = options().iter().map(|o| o.key).collect();
        for a in catalog().algorithms {
            let algorithm: Algorithm = a.name.parse().unwrap();
            assert!(a.options.iter().all(|k| keys.contains(k)), "{}", a.name);
            let opts = PlannerOptions::new(algorithm);
            assert!(
                crate::planner::plan(&grid, Point::new(0, 0), Point::new(5, 5), &opts).is_ok(),
                "{}",
                a.name
            );
            // The tie option is listed exactly when the planner orders OPEN by F.
            assert_eq!(
                a.options.contains(&"tie"),
                opts.best_first().is_some(),
                "{}",
                a.name
            );
            assert_eq!(a.options.contains(&"tie"), a.fixed_tie_break.is_none());
        }
    }

    #[test]
    fn palette_is_paints_by_state_byte() {
        let c = catalog();
        for (i, (state, name)) in STATE_NAMES.iter().enumerate() {
            assert_eq!(*state as usize, i);
            assert_eq!(c.palette.states[i].name, *name);
            let rgba = super::super::paint::color(i as u8);
            assert_eq!(c.palette.states[i].color, hex(rgba));
        }
        assert_eq!(c.palette.start, "#009e73");
        assert_eq!(c.limits.milp_max_cells, 6400);
    }
}
