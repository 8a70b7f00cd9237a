//! What a best-first search is told: the filter mode, the tie-break and the heuristic terms.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::grid::Neighborhood;
use crate::heuristic::Heuristic;

/// What the cosine filter does with a neighbour whose cos θ is below c_min.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum FilterMode {
    /// No filter.
    Off,
    /// The paper: the neighbour is dropped for good, so the search may report "no path"
    /// where one exists (it is incomplete).
    #[default]
    Strict,
    /// The neighbour waits in a second queue that is used only when OPEN runs empty:
    /// the search stays complete.
    Deferred,
}

impl FilterMode {
    /// Every filter mode.
    pub const ALL: &'static [FilterMode] =
        &[FilterMode::Off, FilterMode::Strict, FilterMode::Deferred];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            FilterMode::Off => "off",
            FilterMode::Strict => "strict",
            FilterMode::Deferred => "deferred",
        }
    }
}

impl std::str::FromStr for FilterMode {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        crate::error::parse_name(s, "filter mode", FilterMode::ALL, |f| f.name())
    }
}

impl std::str::FromStr for TieBreak {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        crate::error::parse_name(s, "tie-break", TieBreak::ALL, |t| t.name())
    }
}

/// How OPEN orders cells of equal F. This changes which cells are expanded and, for
/// inconsistent heuristics such as H₁, which path is returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "wasm", derive(tsify_next::Tsify))]
#[serde(rename_all = "kebab-case")]
pub enum TieBreak {
    /// The cell that entered OPEN first (a stable sort of the paper's OPEN list).
    #[default]
    Fifo,
    /// The cell that entered OPEN last.
    Lifo,
    /// The larger G first (deeper cells), then first in.
    HighG,
    /// The smaller G first, then first in.
    LowG,
}

impl TieBreak {
    /// Every tie-break.
    pub const ALL: &'static [TieBreak] = &[
        TieBreak::Fifo,
        TieBreak::Lifo,
        TieBreak::HighG,
        TieBreak::LowG,
    ];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            TieBreak::Fifo => "fifo",
            TieBreak::Lifo => "lifo",
            TieBreak::HighG => "high-g",
            TieBreak::LowG => "low-g",
        }
    }
}

/// Which terms make up F in a [`BestFirst`](super::BestFirst) search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BestFirstConfig {
    /// 4- or 8-connected moves.
    pub neighborhood: Neighborhood,
    /// The base estimate H.
    pub heuristic: Heuristic,
    /// Weight w of the CP-A\* term `w·|cross|` added to H; 0 turns it off (CP-A\*'s is
    /// [`crate::heuristic::CROSS_WEIGHT`]).
    pub cross: f64,
    /// ω of H₁ = H − ω·cos θ; 0 turns the cosine term off.
    pub omega: f64,
    /// c_min: neighbours with cos θ below it are filtered (unless `filter` is off).
    pub min_cos: f64,
    /// What the filter does.
    pub filter: FilterMode,
    /// Order among equal F.
    pub tie: TieBreak,
}

impl BestFirstConfig {
    /// Plain A\* with the given neighbourhood and its default heuristic.
    pub fn astar(neighborhood: Neighborhood) -> Self {
        BestFirstConfig {
            neighborhood,
            heuristic: Heuristic::default_for(neighborhood),
            cross: 0.0,
            omega: 0.0,
            min_cos: 0.5,
            filter: FilterMode::Off,
            tie: TieBreak::Fifo,
        }
    }

    /// Checks ω and c_min.
    pub fn validate(&self) -> Result<()> {
        check_cosine_parameters(self.omega, self.min_cos)
    }
}

/// Checks ω (finite, ≥ 0) and c_min (finite, in [−1, 1]).
pub fn check_cosine_parameters(omega: f64, min_cos: f64) -> Result<()> {
    if !omega.is_finite() || omega < 0.0 {
        return Err(Error::Parameter(format!(
            "ω (omega) must be a finite number ≥ 0, got {omega}"
        )));
    }
    if !min_cos.is_finite() || !(-1.0..=1.0).contains(&min_cos) {
        return Err(Error::Parameter(format!(
            "c_min (min-cos) must be a finite number in [-1, 1], got {min_cos}"
        )));
    }
    Ok(())
}
