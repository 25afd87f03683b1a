//! Demonstration files: human-demonstrated (Hum) subgoals for a scene kept beside it, for scenes
//! that carry none themselves (such as the benchmark's `.g` files).
//!
//! ```toml
//! format = 1
//! scene = "p6-wall.g"          # the scene these positions are for (its file name)
//!
//! [[hum]]
//! position = [1.7, -1.3]       # where an object's center should be put, meters
//! object = "obj"               # optional: the object this subgoal is for
//! ```

use std::path::Path;

use serde::Deserialize;

use super::error::LoadError;
use super::model::{HumSubgoal, Puzzle};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    format: u32,
    scene: String,
    #[serde(default)]
    hum: Vec<HumSubgoal>,
}

/// Demonstrations read from a file: the scene's file name and the subgoals, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Demos {
    pub scene: String,
    pub subgoals: Vec<HumSubgoal>,
}

impl Demos {
    /// Reads a demonstration file.
    pub fn load(path: &Path) -> Result<Demos, LoadError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| LoadError::file(path, format!("cannot read: {e}")))?;
        let f: File = toml::from_str(&text).map_err(|e| {
            LoadError::at(
                path,
                &text,
                e.span().map(|s| s.start),
                None,
                e.message().trim_end().to_string(),
            )
        })?;
        if f.format != 1 {
            return Err(LoadError::file(
                path,
                format!(
                    "unsupported format {}: this build reads format = 1",
                    f.format
                ),
            ));
        }
        Ok(Demos {
            scene: f.scene,
            subgoals: f.hum,
        })
    }

    /// Appends the demonstrations to `puzzle`'s Hum subgoals, after checking them against it.
    pub fn apply(&self, puzzle: &mut Puzzle, path: &Path) -> Result<(), LoadError> {
        for (i, h) in self.subgoals.iter().enumerate() {
            if !h.position.iter().all(|v| v.is_finite()) {
                return Err(LoadError {
                    path: path.into(),
                    line: None,
                    column: None,
                    field: Some(format!("hum[{i}].position")),
                    message: "must be finite".into(),
                });
            }
            if let Some(o) = &h.object
                && puzzle.object_index(o).is_none()
            {
                return Err(LoadError {
                    path: path.into(),
                    line: None,
                    column: None,
                    field: Some(format!("hum[{i}].object")),
                    message: format!("the scene has no object named '{o}'"),
                });
            }
        }
        puzzle.hum_subgoals.extend(self.subgoals.iter().cloned());
        Ok(())
    }
}
