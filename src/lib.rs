//! subgoal: a planner, visualizer and puzzle editor for sequential manipulation puzzles.
//!
//! A disk agent brings a goal box onto a goal region through walls, narrow passages and movable
//! obstacles. This crate holds the core: the puzzle model and its files ([`puzzle`]), the
//! collision geometry ([`geometry`]) and plans with their independent validator ([`plan`]);
//! the planner ([`search`] over [`subproblem`]s, with the [`lgp`] baseline); the benchmark
//! ([`bench`]) and the generator of maze-style scenes ([`pcg`]).
//! Units are meters and radians throughout.

//! # Example
//!
//! ```
//! use subgoal::{plan, puzzle};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let loaded = puzzle::load("puzzles/free-cube.toml".as_ref())?;
//! let plan = plan::Plan::load("tests/data/free-cube-plan.json".as_ref())?;
//! let summary = plan::validate(&loaded.puzzle, &plan)?;
//! assert_eq!(summary.carries, 1);
//! # Ok(())
//! # }
//! ```

#[cfg(feature = "gui")]
pub mod app;
pub mod bench;
pub mod demonstration;
pub mod fsutil;
pub mod geometry;
pub mod improve;
pub mod keyframes;
pub mod lgp;
pub mod limits;
pub mod motion;
pub mod optimize;
pub mod palette;
pub mod pcg;
pub mod plan;
pub mod proof;
pub mod puzzle;
#[cfg(feature = "rerun")]
pub mod recording;
#[cfg(feature = "gui")]
pub mod render;
pub mod search;
pub mod seed;
pub mod state;
pub mod stop;
pub mod subgoals;
pub mod subproblem;
pub mod task;
