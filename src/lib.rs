//! subgoal: a planner, visualizer and puzzle editor for sequential manipulation puzzles.
//!
//! A disk agent brings a goal box onto a goal region through walls, narrow passages and movable
//! obstacles. This crate holds the core: the puzzle model and its files ([`puzzle`]), the
//! collision geometry ([`geometry`]) and plans with their independent validator ([`plan`]).
//! Units are meters and radians throughout.

pub mod fsutil;
pub mod geometry;
pub mod plan;
pub mod puzzle;
