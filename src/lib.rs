//! cosine-astar: step-wise grid path planners for teaching UAV path planning.
//!
//! It implements the planners of "An Improved A\* Algorithm for UAV Path Planning
//! Problems" (BFS, A\*, CP-A\*, the cosine-filtered improved A\*) and Dijkstra, each as a
//! step-wise search whose state can be read between any two events.
//!
//! ```
//! use cosine_astar::grid::{Grid, Point};
//! use cosine_astar::planner::{solve, Algorithm, PlannerOptions};
//! let (start, goal) = (Point::new(0, 0), Point::new(19, 19));
//! let grid = Grid::random(20, 20, 0.2, 42, &[start, goal]).unwrap();
//! let bfs = solve(&grid, start, goal, &PlannerOptions::new(Algorithm::Bfs)).unwrap();
//! let improved = solve(&grid, start, goal, &PlannerOptions::new(Algorithm::Improved)).unwrap();
//! if let (Some(a), Some(b)) = (bfs.length, improved.length) {
//!     assert!(b >= a);
//! }
//! ```
//!
//! Cargo features: `wasm` (the WebAssembly façade, [`wasm`]) and `cli` (what the
//! `cosine-astar` binary needs), both on by default; with `--no-default-features` the crate
//! is the planner core alone.
#![warn(missing_docs)]

pub mod aco;
pub mod admissible;
pub mod error;
pub mod experiment;
pub mod grid;
pub mod heuristic;
pub mod milp;
pub mod movingai;
pub mod planner;
pub mod search;
#[cfg(feature = "wasm")]
pub mod wasm;

pub use error::{Error, Result};
