//! What a file or a run may ask for: every bound the readers and the search enforce, in one
//! place (docs/limits.md gives each its reason).
//!
//! A file beyond a bound is refused with an error naming the file, line and field; a run that
//! reaches a bound stops and says so. None of these bounds is near what a real puzzle needs: the
//! largest benchmark scene has under 200 frames and a few kilobytes.

/// Largest absolute value of a coordinate, size, radius or limit in a puzzle, meters. The
/// motion planners index a 5 cm lattice with 32-bit integers (2^31 x 5 cm is about 1e8 m), and
/// f64 keeps sub-millimetre precision up to about 1e9 m; 1e6 m leaves both far away.
pub const MAX_COORDINATE: f64 = 1e6;

/// Largest puzzle, scene or demonstration file read, bytes (16 MiB), each included file
/// counted on its own.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// Largest plan file read, bytes (64 MiB: over a million points as the project writes them,
/// pretty-printed, about 45 bytes each).
pub const MAX_PLAN_BYTES: u64 = 64 << 20;

/// Most points in one plan, over all its segments.
pub const MAX_PLAN_POINTS: usize = 1_000_000;

/// Most frames of a `.g` scene, its includes expanded.
pub const MAX_FRAMES: usize = 10_000;

/// Deepest `Include` nesting of a `.g` scene; deeper is taken as a cycle.
pub const MAX_INCLUDE_DEPTH: usize = 16;

/// Most files one `.g` scene may read, itself and every include (an include tree of distinct
/// files each included many times would otherwise grow exponentially with its depth).
pub const MAX_INCLUDED_FILES: usize = 256;

/// Deepest nesting of `{ }` sets in a `.g` attribute value.
pub const MAX_NESTING: usize = 32;

/// Most walls plus objects of a puzzle.
pub const MAX_SHAPES: usize = 10_000;

/// Most Hum subgoals of a puzzle or demonstration file.
pub const MAX_HUM_SUBGOALS: usize = 10_000;

/// The search's default cap on configurations kept in the list L (`--max-configurations`).
/// A configuration costs a few hundred bytes (its object positions and the pick-place that
/// reached it, paths included), so the cap bounds the tree at a few hundred megabytes; the
/// benchmark's hardest scene needs under 2,000.
pub const DEFAULT_MAX_CONFIGURATIONS: usize = 200_000;

/// The bound on a coordinate as a check: `Err` with the message when `|x|` is beyond
/// [`MAX_COORDINATE`].
pub fn check_coordinate(x: f64) -> Result<(), String> {
    if x.abs() <= MAX_COORDINATE {
        Ok(())
    } else {
        Err(format!(
            "{x:e} is beyond the bound of {MAX_COORDINATE:e} m on every coordinate and size"
        ))
    }
}
