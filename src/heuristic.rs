//! Distance estimates to the goal, the cross-product tie-breaker and the paper's cosine term.

use serde::{Deserialize, Serialize};

use crate::grid::{Neighborhood, Point};

/// The base estimate H(n) of the distance from a cell to the goal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum Heuristic {
    /// |dx| + |dy|: exact on an empty 4-connected grid.
    Manhattan,
    /// max + (√2 − 1)·min: exact on an empty 8-connected grid.
    Octile,
    /// Straight-line distance: admissible for both neighbourhoods, weaker than the above.
    Euclidean,
    /// Always 0: turns A\* into Dijkstra's algorithm.
    Zero,
}

impl Heuristic {
    /// Every heuristic.
    pub const ALL: &'static [Heuristic] = &[
        Heuristic::Manhattan,
        Heuristic::Octile,
        Heuristic::Euclidean,
        Heuristic::Zero,
    ];

    /// The tightest admissible choice for a neighbourhood: Manhattan for 4, octile for 8.
    pub fn default_for(neighborhood: Neighborhood) -> Heuristic {
        match neighborhood {
            Neighborhood::Four => Heuristic::Manhattan,
            Neighborhood::Eight => Heuristic::Octile,
        }
    }

    /// H from `p` to `goal`.
    ///
    /// ```
    /// use cosine_astar::{grid::Point, heuristic::Heuristic};
    /// let (a, b) = (Point::new(0, 0), Point::new(3, 4));
    /// assert_eq!(Heuristic::Manhattan.estimate(a, b), 7.0);
    /// assert_eq!(Heuristic::Euclidean.estimate(a, b), 5.0);
    /// ```
    #[inline]
    pub fn estimate(self, p: Point, goal: Point) -> f64 {
        let dx = p.x.abs_diff(goal.x) as f64;
        let dy = p.y.abs_diff(goal.y) as f64;
        match self {
            Heuristic::Manhattan => dx + dy,
            Heuristic::Octile => dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy),
            Heuristic::Euclidean => (dx * dx + dy * dy).sqrt(),
            Heuristic::Zero => 0.0,
        }
    }

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Heuristic::Manhattan => "manhattan",
            Heuristic::Octile => "octile",
            Heuristic::Euclidean => "euclidean",
            Heuristic::Zero => "zero",
        }
    }
}

impl std::str::FromStr for Heuristic {
    type Err = crate::Error;
    fn from_str(s: &str) -> crate::Result<Self> {
        crate::error::parse_name(s, "heuristic", Heuristic::ALL, |h| h.name())
    }
}

/// The weight of the cross-product tie-breaker of CP-A\*.
pub const CROSS_WEIGHT: f64 = 0.001;

/// The CP-A\* term `0.001·|dx1·dy2 − dx2·dy1|`, with `(dx1, dy1) = p − goal` and
/// `(dx2, dy2) = start − goal`: it grows with the distance of `p` from the line SE.
///
/// ```
/// use cosine_astar::{grid::Point, heuristic::cross_term};
/// let (s, e) = (Point::new(0, 0), Point::new(10, 0));
/// assert_eq!(cross_term(Point::new(5, 0), s, e), 0.0);
/// assert!((cross_term(Point::new(5, 2), s, e) - 0.02).abs() < 1e-12);
/// ```
#[inline]
pub fn cross_term(p: Point, start: Point, goal: Point) -> f64 {
    CROSS_WEIGHT * cross_product(p, start, goal)
}

/// `|dx1·dy2 − dx2·dy1|`, the unweighted CP-A\* term (see [`cross_term`]).
#[inline]
pub fn cross_product(p: Point, start: Point, goal: Point) -> f64 {
    let (dx1, dy1) = (p.x as f64 - goal.x as f64, p.y as f64 - goal.y as f64);
    let (dx2, dy2) = (
        start.x as f64 - goal.x as f64,
        start.y as f64 - goal.y as f64,
    );
    (dx1 * dy2 - dx2 * dy1).abs()
}

/// cos θ, θ the angle between AE (from `p` to the goal) and SE (start to goal), the
/// quantity of the paper's Eq. (6).
///
/// It is 1 where an angle is undefined (at the goal itself, or when start = goal), so
/// the goal is never filtered and the term never produces NaN.
///
/// ```
/// use cosine_astar::{grid::Point, heuristic::cos_theta};
/// let (s, e) = (Point::new(0, 0), Point::new(4, 0));
/// assert_eq!(cos_theta(Point::new(2, 0), s, e), 1.0);
/// assert!(cos_theta(Point::new(4, 3), s, e).abs() < 1e-12); // AE ⟂ SE
/// assert_eq!(cos_theta(Point::new(6, 0), s, e), -1.0); // beyond the goal
/// ```
#[inline]
pub fn cos_theta(p: Point, start: Point, goal: Point) -> f64 {
    Cosine::new(start, goal).at(p)
}

/// cos θ for the cells of one search, with SE and its length worked out once (the search
/// asks for it at every opened cell).
///
/// ```
/// use cosine_astar::{grid::Point, heuristic::{cos_theta, Cosine}};
/// let (s, e) = (Point::new(0, 0), Point::new(9, 4));
/// let cone = Cosine::new(s, e);
/// assert_eq!(cone.at(Point::new(3, 3)), cos_theta(Point::new(3, 3), s, e));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cosine {
    goal: Point,
    sx: f64,
    sy: f64,
    se_norm: f64,
}

impl Cosine {
    /// The cone of the search from `start` to `goal`.
    pub fn new(start: Point, goal: Point) -> Cosine {
        let (sx, sy) = (
            goal.x as f64 - start.x as f64,
            goal.y as f64 - start.y as f64,
        );
        Cosine {
            goal,
            sx,
            sy,
            se_norm: (sx * sx + sy * sy).sqrt(),
        }
    }

    /// cos θ at `p` (1 where the angle is undefined).
    #[inline]
    pub fn at(&self, p: Point) -> f64 {
        let (ax, ay) = (
            self.goal.x as f64 - p.x as f64,
            self.goal.y as f64 - p.y as f64,
        );
        let norms = (ax * ax + ay * ay).sqrt() * self.se_norm;
        if norms == 0.0 {
            1.0
        } else {
            ((ax * self.sx + ay * self.sy) / norms).clamp(-1.0, 1.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn octile_is_exact_on_an_open_grid() {
        let h = Heuristic::Octile.estimate(Point::new(0, 0), Point::new(3, 1));
        assert!((h - (2.0 + std::f64::consts::SQRT_2)).abs() < 1e-12);
    }

    #[test]
    fn cosine_marks_the_sixty_degree_cone() {
        // S = (0, 5), E = (10, 5): SE points right. A cell at 60° from E, seen along AE.
        let (s, e) = (Point::new(0, 5), Point::new(10, 5));
        let c = cos_theta(Point::new(7, 0), s, e); // AE = (3, 5): angle ≈ 59°
        assert!(c > 0.5 && c < 0.52, "{c}");
        let c = cos_theta(Point::new(8, 0), s, e); // AE = (2, 5): angle ≈ 68°
        assert!(c < 0.5, "{c}");
        assert_eq!(cos_theta(e, s, e), 1.0);
        assert_eq!(cos_theta(s, s, s), 1.0);
    }
}
