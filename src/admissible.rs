//! Whether a planner is guaranteed to return a shortest path on a given grid.
//!
//! Every search of the A\* family here keeps a CLOSED set and never reopens a cell, with
//! F = G + H + δ(p), where H is the base heuristic and δ depends on the cell only: the
//! CP-A\* term `w·|cross|` (w = 0.001 by default) or the improved A\*'s `−ω·cos θ`. The path is optimal
//! (exact arithmetic) when
//!
//! 1. H is consistent for the neighbourhood (every H here is, except Manhattan on an
//!    8-connected grid, where a diagonal costs √2 < 2), and
//! 2. the spread of δ over the grid, `max δ − min δ`, is smaller than the smallest
//!    positive difference between two path costs to the same cell, called Δ here.
//!
//! Proof sketch: let n leave OPEN with g(n) > g\*(n). On a shortest path to n, the first
//! cell m not yet closed is in OPEN with g(m) = g\*(m), and by consistency
//! g\*(m) + H(m) ≤ g\*(n) + H(n). So F(n) − F(m) ≥ g(n) − g\*(n) + δ(n) − δ(m) ≥
//! Δ − (max δ − min δ) > 0, and m would have left OPEN first, whatever the tie-break.
//!
//! Δ on a 4-connected grid is 2: every move costs 1 and the grid is bipartite, so all
//! paths to one cell have lengths of the same parity. On an 8-connected grid two path
//! costs differ by 2k + m√2 (the straight moves of two paths to one cell have the same
//! parity) with |m| at most L, the number of moves of a simple path (cells − 1), and
//! |2k + m√2| = 2|2k² − m²| / |2k − m√2| ≥ 2 / (1 + 2√2·L): Δ is tiny on large grids.
//!
//! The cosine filter breaks the argument as soon as it can drop a cell (the cell m above
//! may be the one dropped, or deferred), so a filter that can fire on the grid is never
//! guaranteed optimal, strict or deferred. Whether it can fire, and the spread of
//! −ω·cos θ, are worked out over every cell of the grid's rectangle (blocked or not,
//! the goal excepted), which is conservative and costs O(height), not O(cells).
//!
//! ```
//! use cosine_astar::admissible::admissibility;
//! use cosine_astar::grid::{Grid, Point};
//! use cosine_astar::planner::{Algorithm, PlannerOptions};
//! let grid = Grid::new(208, 393).unwrap();
//! let (s, g) = (Point::new(31, 32), Point::new(123, 327));
//! let cp = admissibility(&grid, s, g, &PlannerOptions::new(Algorithm::CpAstar));
//! assert!(!cp.admissible); // 0.001·|cross| reaches 66 on this grid
//! assert!(admissibility(&grid, s, g, &PlannerOptions::new(Algorithm::Astar)).admissible);
//! ```

use serde::Serialize;

use crate::grid::{Grid, Neighborhood, Point};
use crate::heuristic::{Cosine, Heuristic};
use crate::planner::{Algorithm, PlannerOptions};
use crate::search::FilterMode;

/// The verdict on one planner, grid and pair of endpoints.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[cfg_attr(feature = "wasm", tsify(missing_as_null))]
#[serde(rename_all = "camelCase")]
pub struct Admissibility {
    /// Whether the planner is guaranteed to return a shortest path (when it finds one).
    pub admissible: bool,
    /// Why, in one sentence.
    pub reason: String,
    /// When not guaranteed: a cheap choice that is, on this grid (or `None`).
    pub alternative: Option<String>,
}

impl Admissibility {
    fn yes(reason: impl Into<String>) -> Self {
        Admissibility {
            admissible: true,
            reason: reason.into(),
            alternative: None,
        }
    }

    fn no(reason: impl Into<String>, alternative: impl Into<String>) -> Self {
        Admissibility {
            admissible: false,
            reason: reason.into(),
            alternative: Some(alternative.into()),
        }
    }
}

/// Δ: a lower bound on the positive difference between two path costs to one cell of
/// `grid` (see the module documentation).
pub fn min_cost_gap(grid: &Grid, neighborhood: Neighborhood) -> f64 {
    match neighborhood {
        Neighborhood::Four => 2.0,
        Neighborhood::Eight => {
            let moves = (grid.len() as f64 - 1.0).max(1.0);
            2.0 / (1.0 + 2.0 * std::f64::consts::SQRT_2 * moves)
        }
    }
}

/// The largest `|dx1·dy2 − dx2·dy1|` of CP-A\* over the cells of `grid`
/// (`(dx1, dy1) = p − goal`, `(dx2, dy2) = start − goal`). It is linear in p, so its
/// largest size is at a corner of the grid.
pub fn max_cross(grid: &Grid, start: Point, goal: Point) -> f64 {
    let (gx, gy) = (goal.x as i64, goal.y as i64);
    let (dx2, dy2) = (start.x as i64 - gx, start.y as i64 - gy);
    let (w, h) = (grid.width() as i64 - 1, grid.height() as i64 - 1);
    [(0, 0), (w, 0), (0, h), (w, h)]
        .iter()
        .map(|&(x, y)| ((x - gx) * dy2 - dx2 * (y - gy)).unsigned_abs())
        .max()
        .unwrap_or(0) as f64
}

/// The smallest cos θ over the cells of `grid` other than the goal (1 when the grid is
/// that one cell or start = goal), less a few ulps so that it is never above any cell's
/// computed value.
///
/// Along one row the direction from a cell to the goal turns monotonically through less
/// than 180°, so θ is largest at an end of the row or next to where the row crosses the
/// ray from the goal away from the start (θ = 180° there): a few cells a row.
pub fn min_cos(grid: &Grid, start: Point, goal: Point) -> f64 {
    let cone = Cosine::new(start, goal);
    let (w, h) = (grid.width() as i64, grid.height() as i64);
    let (gx, gy) = (goal.x as i64, goal.y as i64);
    let (sx, sy) = (gx - start.x as i64, gy - start.y as i64);
    let mut least = 1.0f64;
    let mut at = |x: i64, y: i64| {
        if (0..w).contains(&x) && (x, y) != (gx, gy) {
            least = least.min(cone.at(Point::new(x as u32, y as u32)));
        }
    };
    for y in 0..h {
        at(0, y);
        at(w - 1, y);
        if y == gy {
            continue; // the goal's row: two constant directions, seen at its two ends
        }
        // The ray goal + t·(goal − start), t > 0, crosses row y at x*.
        if sy != 0 {
            let t = (y - gy) as f64 / sy as f64;
            if t > 0.0 {
                let cross = gx as f64 + t * sx as f64;
                if cross.is_finite() && cross > -2.0 && cross < w as f64 + 1.0 {
                    let x0 = cross.floor() as i64;
                    for x in x0 - 1..=x0 + 2 {
                        at(x, y);
                    }
                }
            }
        }
    }
    // Cells on one ray from the goal share cos θ exactly but not in rounding: a margin
    // of a few ulps keeps the answer at or below every cell's computed value.
    least - 8.0 * f64::EPSILON
}

/// A "nice" number (1, 2 or 5 × 10ᵏ) at most `x`.
fn nice_floor(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 0.0;
    }
    let k = x.log10().floor();
    let p = 10f64.powf(k);
    let m = x / p;
    let lead = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    let v = lead * p;
    if v <= x {
        v
    } else {
        v / 10.0
    }
}

/// The largest "nice" weight w for which `w·|cross|` stays below Δ on `grid` with these
/// endpoints: with it the cross product only breaks ties and CP-A\* stays optimal.
/// `None` when the cross product is 0 everywhere (start, goal and grid on one line).
pub fn tie_breaker_cross_weight(
    grid: &Grid,
    start: Point,
    goal: Point,
    neighborhood: Neighborhood,
) -> Option<f64> {
    let cross = max_cross(grid, start, goal);
    (cross > 0.0).then(|| nice_floor(min_cost_gap(grid, neighborhood) / cross * (1.0 - 1e-6)))
}

/// A weight as the reasons write it: plain decimals (`1`, `0.5`, `0.002`) unless it is below
/// 0.001, then in e-notation (`5e-4`), which a student reads more easily than `1e0`.
fn plain_number(x: f64) -> String {
    if x != 0.0 && x.abs() < 1e-3 {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Whether a spread of `spread` keeps F ordered on a grid with gap `gap` (with a margin
/// for rounding).
fn below(spread: f64, gap: f64) -> bool {
    spread < gap * (1.0 - 1e-9) - 1e-12
}

/// Whether [`admissibility`] reads the endpoints under `options` (CP-A\*'s cross term
/// and improved A\*'s cosine both depend on them); when not, its verdict is the same
/// for every pair of endpoints on grids of one size, and a caller running many problems
/// (`cosine-astar scen`) may keep it instead of writing its reason again each time.
pub fn reads_endpoints(options: &PlannerOptions) -> bool {
    matches!(options.algorithm, Algorithm::CpAstar | Algorithm::Improved)
}

/// Whether `options` is guaranteed to return a shortest path from `start` to `goal` on
/// `grid` (see the module documentation for the argument). Costs O(height of the grid).
/// It reads only the grid's width and height, never its cells: the wasm `Search` keeps its
/// last answer by size, endpoints and options (a change here must change that key too).
pub fn admissibility(
    grid: &Grid,
    start: Point,
    goal: Point,
    options: &PlannerOptions,
) -> Admissibility {
    let nb = options.neighborhood;
    let eight = nb == Neighborhood::Eight;
    match options.algorithm {
        Algorithm::Bfs if eight => {
            return Admissibility::no(
                "BFS minimises the number of moves, not their length, on an 8-connected grid",
                "--algo dijkstra (or astar) is optimal there",
            )
        }
        Algorithm::Bfs => {
            return Admissibility::yes("BFS: every move costs 1 on a 4-connected grid")
        }
        Algorithm::Dijkstra => return Admissibility::yes("Dijkstra's algorithm is exact"),
        Algorithm::Milp => {
            return Admissibility::yes(
                "the exact MILP model (optimal when the solver reports \"optimal\")",
            )
        }
        Algorithm::Aco => {
            return Admissibility::no(
                "ACO is a stochastic search with no optimality guarantee",
                "--algo astar is optimal",
            )
        }
        Algorithm::Astar | Algorithm::CpAstar | Algorithm::Improved => {}
    }
    let heuristic = options.heuristic();
    if eight && heuristic == Heuristic::Manhattan {
        return Admissibility::no(
            "the Manhattan heuristic overestimates on an 8-connected grid (a diagonal costs √2 < 2)",
            "--heuristic octile is exact on an open 8-connected grid and admissible",
        );
    }
    let gap = min_cost_gap(grid, nb);
    // Written only into the reasons that name it (a `format!` per call otherwise).
    let gap_text = || {
        if gap >= 0.01 {
            format!("{gap}")
        } else {
            format!("{gap:.2e}")
        }
    };
    let grid_kind = if eight {
        "on this 8-connected grid two path costs to one cell can differ by as little as"
    } else {
        "on a 4-connected grid two path lengths to one cell differ by at least"
    };
    match options.algorithm {
        Algorithm::CpAstar => {
            let gap_text = gap_text();
            let w = options.cross_weight;
            let cross = max_cross(grid, start, goal);
            let spread = w * cross;
            if below(spread, gap) {
                // Two clauses: what the term reaches, and the least gap it stays under.
                let least_gap = if eight {
                    "the least difference between two path costs to one cell on this 8-connected grid"
                } else {
                    "the least difference between two path lengths to one cell on a 4-connected grid"
                };
                return Admissibility::yes(format!(
                    "the cross-product term {w}·|cross| is at most {spread:.4} on this grid, below {gap_text} ({least_gap}), so it only breaks ties"
                ));
            }
            let alternative = match tie_breaker_cross_weight(grid, start, goal, nb) {
                Some(t) => format!(
                    "--cross-weight auto ({} on this grid) keeps the cross product a pure tie-breaker (CP-A* as a tie-breaker); --algo astar is optimal",
                    plain_number(t)
                ),
                None => "--algo astar is optimal".into(),
            };
            Admissibility::no(
                format!(
                    "CP-A*'s term {w}·|cross| reaches {spread:.3} on this grid, and {grid_kind} {gap_text}: it can change which path wins, not only break ties"
                ),
                alternative,
            )
        }
        Algorithm::Improved => {
            let gap_text = gap_text();
            let least = min_cos(grid, start, goal);
            let filter = options.filter;
            let omega = if options.cosine { options.omega } else { 0.0 };
            let spread_off = omega * (1.0 - least);
            let safe_omega = if 1.0 - least > 0.0 {
                nice_floor(gap / (1.0 - least) * (1.0 - 1e-6))
            } else {
                f64::INFINITY
            };
            let keep = if safe_omega.is_finite() {
                format!("--filter off with --omega {} or less keeps improved A* optimal on this grid; --algo astar is optimal", plain_number(safe_omega))
            } else {
                "--filter off keeps improved A* optimal on this grid; --algo astar is optimal"
                    .to_string()
            };
            // cos θ is clamped to [−1, 1], so c_min = −1 never filters.
            if filter != FilterMode::Off && options.min_cos > -1.0 && least < options.min_cos {
                let what = match filter {
                    FilterMode::Strict => "drops",
                    _ => "defers",
                };
                return Admissibility::no(
                    format!(
                        "the {} cosine filter {what} cells of this grid (cos θ falls to {least:.3}, below c_min {}), which can cut off the shortest path",
                        filter.name(),
                        options.min_cos
                    ),
                    keep,
                );
            }
            if omega == 0.0 {
                return Admissibility::yes(if filter == FilterMode::Off {
                    "improved A* with neither the cosine term nor the filter is A*".to_string()
                } else {
                    format!(
                        "no cell of this grid falls below c_min {} (so the filter never fires) and the cosine term is off",
                        options.min_cos
                    )
                });
            }
            // The filter cannot fire here (or is off): −ω·cos θ spreads over ω·(1 − min cos θ).
            if below(spread_off, gap) {
                let filter_text = if filter == FilterMode::Off {
                    "the filter is off"
                } else {
                    "the filter never fires on this grid"
                };
                return Admissibility::yes(format!(
                    "{filter_text} and ω·cos θ spreads over {spread_off:.4} at most, while {grid_kind} {gap_text}"
                ));
            }
            Admissibility::no(
                format!(
                    "ω·cos θ spreads over up to {spread_off:.3} on this grid (ω {omega}, cos θ down to {least:.3}), and {grid_kind} {gap_text}: it can change which path wins"
                ),
                if safe_omega.is_finite() {
                    format!("--omega {} or less keeps it optimal on this grid; --algo astar is optimal", plain_number(safe_omega))
                } else {
                    "--algo astar is optimal".to_string()
                },
            )
        }
        _ => Admissibility::yes(format!(
            "A* with the {} heuristic, which is consistent on a {}-connected grid",
            heuristic.name(),
            u8::from(nb)
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Under options that `reads_endpoints` says are blind to the endpoints, the verdict
    /// is one for every pair (what `scen` relies on to keep it); the two that read them
    /// do change with the pair.
    #[test]
    fn verdicts_blind_to_the_endpoints_hold_for_every_pair() {
        let grid = Grid::new(30, 20).unwrap();
        let pairs = [
            (Point::new(0, 0), Point::new(29, 19)),
            (Point::new(5, 17), Point::new(6, 2)),
            (Point::new(28, 1), Point::new(3, 3)),
            (Point::new(14, 10), Point::new(15, 10)),
        ];
        for &algorithm in Algorithm::ALL {
            for neighborhood in [Neighborhood::Four, Neighborhood::Eight] {
                for heuristic in [None, Some(Heuristic::Manhattan), Some(Heuristic::Zero)] {
                    let options = PlannerOptions {
                        neighborhood,
                        heuristic,
                        ..PlannerOptions::new(algorithm)
                    };
                    let verdicts: Vec<Admissibility> = pairs
                        .iter()
                        .map(|&(s, g)| admissibility(&grid, s, g, &options))
                        .collect();
                    let one = verdicts.windows(2).all(|w| w[0] == w[1]);
                    assert!(
                        one || reads_endpoints(&options),
                        "{options:?}: {verdicts:?}"
                    );
                }
            }
            if reads_endpoints(&PlannerOptions::new(algorithm)) {
                let options = PlannerOptions {
                    neighborhood: Neighborhood::Eight,
                    ..PlannerOptions::new(algorithm)
                };
                let first = admissibility(&grid, pairs[0].0, pairs[0].1, &options);
                assert!(
                    pairs
                        .iter()
                        .any(|&(s, g)| admissibility(&grid, s, g, &options) != first),
                    "{algorithm:?}"
                );
            }
        }
    }

    #[test]
    fn weights_are_written_in_plain_decimals_unless_tiny() {
        assert_eq!(plain_number(1.0), "1");
        assert_eq!(plain_number(0.5), "0.5");
        assert_eq!(plain_number(0.002), "0.002");
        assert_eq!(plain_number(0.001), "0.001");
        assert_eq!(plain_number(5.0e-4), "5e-4");
        assert_eq!(plain_number(2.0e-5), "2e-5");
        assert_eq!(plain_number(20.0), "20");
    }

    #[test]
    fn the_reasons_read_as_sentences_a_student_reads() {
        // Lesson 1's open field: strict improved A* (c_min 0.5) and the weight offered.
        let grid = Grid::new(48, 48).unwrap();
        let (s, g) = (Point::new(10, 36), Point::new(37, 14));
        let v = admissibility(&grid, s, g, &PlannerOptions::new(Algorithm::Improved));
        assert!(!v.admissible);
        let alt = v.alternative.unwrap();
        assert!(
            alt.starts_with("--filter off with --omega 1 or less"),
            "{alt}"
        );
        assert!(!alt.contains("e0") && !alt.contains("e-1"), "{alt}");
        // CP-A* as a tie-breaker on a small grid: what the term reaches, then the gap.
        let grid = Grid::new(20, 20).unwrap();
        let (s, g) = (Point::new(0, 0), Point::new(19, 12));
        let v = admissibility(&grid, s, g, &PlannerOptions::new(Algorithm::CpAstar));
        assert!(v.admissible, "{v:?}");
        assert_eq!(
            v.reason,
            format!(
                "the cross-product term 0.001·|cross| is at most {:.4} on this grid, below 2 (the least difference between two path lengths to one cell on a 4-connected grid), so it only breaks ties",
                0.001 * max_cross(&grid, s, g)
            )
        );
    }

    #[test]
    fn nice_floor_picks_one_two_five() {
        assert_eq!(nice_floor(3.0e-5), 2.0e-5);
        assert_eq!(nice_floor(7.9), 5.0);
        assert_eq!(nice_floor(1.0), 1.0);
        assert_eq!(nice_floor(0.0), 0.0);
    }

    #[test]
    fn min_cos_matches_a_scan_of_every_cell() {
        let cases = [
            (7, 5, (0, 0), (6, 4)),
            (9, 9, (0, 0), (4, 4)),
            (9, 9, (4, 4), (0, 8)),
            (12, 3, (11, 2), (5, 1)),
            (1, 6, (0, 0), (0, 3)),
            (10, 10, (3, 7), (3, 2)),
            (10, 10, (2, 5), (8, 5)),
            (13, 11, (12, 0), (1, 9)),
        ];
        for (w, h, s, g) in cases {
            let grid = Grid::new(w, h).unwrap();
            let (s, g) = (Point::new(s.0, s.1), Point::new(g.0, g.1));
            let cone = Cosine::new(s, g);
            let mut scan = 1.0f64;
            for y in 0..h {
                for x in 0..w {
                    if (x, y) != (g.x, g.y) {
                        scan = scan.min(cone.at(Point::new(x, y)));
                    }
                }
            }
            let m = min_cos(&grid, s, g);
            assert!(
                m <= scan && scan - m < 1e-14,
                "{w}×{h} {s} → {g}: {m} vs {scan}"
            );
        }
    }

    #[test]
    fn max_cross_matches_a_scan_of_every_cell() {
        let grid = Grid::new(11, 7).unwrap();
        let (s, g) = (Point::new(2, 5), Point::new(9, 1));
        let mut scan = 0.0f64;
        for y in 0..7 {
            for x in 0..11 {
                let c = crate::heuristic::cross_product(Point::new(x, y), s, g);
                scan = scan.max(c.round());
            }
        }
        assert_eq!(max_cross(&grid, s, g), scan);
    }
}
