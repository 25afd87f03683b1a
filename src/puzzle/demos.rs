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
//! grasp = [0.35, 0.0]          # optional: object center minus agent center when put there
//! ```

use std::path::Path;

use serde::Deserialize;

use super::error::LoadError;
use super::model::{HumSubgoal, Puzzle};
use crate::limits::{MAX_HUM_SUBGOALS, check_coordinate};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    format: u32,
    scene: String,
    #[serde(default)]
    hum: Vec<Entry>,
}

/// One `[[hum]]` entry, with where its position was written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    position: toml::Spanned<Vec<f64>>,
    #[serde(default)]
    object: Option<String>,
    #[serde(default)]
    grasp: Option<toml::Spanned<Vec<f64>>>,
}

/// Demonstrations read from a file: the scene's file name and the subgoals, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Demos {
    pub scene: String,
    pub subgoals: Vec<HumSubgoal>,
}

impl Demos {
    /// Reads a demonstration file (see [`Demos::from_toml_str`]).
    pub fn load(path: &Path) -> Result<Demos, LoadError> {
        Self::from_toml_str(&super::read_text(path)?, path)
    }

    /// Parses a demonstration file's text: at most [`MAX_HUM_SUBGOALS`] subgoals, every
    /// position finite and within [`crate::limits::MAX_COORDINATE`]; `path` is used in error
    /// messages only.
    pub fn from_toml_str(text: &str, path: &Path) -> Result<Demos, LoadError> {
        let f: File = toml::from_str(text).map_err(|e| {
            LoadError::at(
                path,
                text,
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
        if f.hum.len() > MAX_HUM_SUBGOALS {
            return Err(LoadError::in_field(
                path,
                "hum",
                format!(
                    "{} subgoals, more than the {MAX_HUM_SUBGOALS} accepted",
                    f.hum.len()
                ),
            ));
        }
        let mut subgoals = Vec::with_capacity(f.hum.len());
        for (i, h) in f.hum.into_iter().enumerate() {
            let position = pair(&h.position, &format!("hum[{i}].position"), text, path)?;
            let grasp = match &h.grasp {
                None => None,
                Some(g) => Some(pair(g, &format!("hum[{i}].grasp"), text, path)?),
            };
            subgoals.push(HumSubgoal {
                position,
                object: h.object,
                grasp,
            });
        }
        Ok(Demos {
            scene: f.scene,
            subgoals,
        })
    }

    /// The demo file text of these subgoals, with `comment` (one or more lines, no `#`) on top;
    /// it reads back with [`Demos::from_toml_str`] to equal demonstrations.
    pub fn to_toml_string(&self, comment: &str) -> String {
        let mut out = String::new();
        for line in comment.lines() {
            out.push_str(&format!("# {line}\n"));
        }
        out.push_str("format = 1\n");
        out.push_str(&format!("scene = {}\n", toml_string(&self.scene)));
        for h in &self.subgoals {
            out.push_str(&format!(
                "\n[[hum]]\nposition = [{:?}, {:?}]\n",
                h.position[0], h.position[1]
            ));
            if let Some(o) = &h.object {
                out.push_str(&format!("object = {}\n", toml_string(o)));
            }
            if let Some(g) = h.grasp {
                out.push_str(&format!("grasp = [{:?}, {:?}]\n", g[0], g[1]));
            }
        }
        out
    }

    /// Appends the demonstrations to `puzzle`'s Hum subgoals, after checking them against it.
    pub fn apply(&self, puzzle: &mut Puzzle, path: &Path) -> Result<(), LoadError> {
        for (i, h) in self.subgoals.iter().enumerate() {
            if !h.position.iter().all(|v| v.is_finite()) {
                return Err(LoadError::in_field(
                    path,
                    format!("hum[{i}].position"),
                    "must be finite",
                ));
            }
            if let Some(o) = &h.object
                && puzzle.object_index(o).is_none()
            {
                return Err(LoadError::in_field(
                    path,
                    format!("hum[{i}].object"),
                    format!("the scene has no object named '{o}'"),
                ));
            }
        }
        puzzle.hum_subgoals.extend(self.subgoals.iter().cloned());
        Ok(())
    }
}

/// A `[x, y]` field of a `[[hum]]` entry: exactly two finite numbers within
/// [`crate::limits::MAX_COORDINATE`], else an error at its line naming `field`.
fn pair(
    v: &toml::Spanned<Vec<f64>>,
    field: &str,
    text: &str,
    path: &Path,
) -> Result<[f64; 2], LoadError> {
    let at = Some(v.span().start);
    let err = |message: String| LoadError::at(path, text, at, Some(field.to_string()), message);
    let Ok(xy) = <[f64; 2]>::try_from(v.get_ref().as_slice()) else {
        let n = v.get_ref().len();
        return Err(err(format!("expected an array of 2 numbers, found {n}")));
    };
    let bad = xy.iter().find_map(|x| {
        if x.is_finite() {
            check_coordinate(*x).err()
        } else {
            Some(format!("must be finite, got {x}"))
        }
    });
    match bad {
        Some(message) => Err(err(message)),
        None => Ok(xy),
    }
}

/// `s` as a TOML basic string.
fn toml_string(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_text_reads_back_to_equal_subgoals_with_their_grasps() {
        let d = Demos {
            scene: "a \"quoted\" scene.g".into(),
            subgoals: vec![
                HumSubgoal {
                    position: [1.25, -0.5],
                    object: Some("obj".into()),
                    grasp: Some([-0.35, 1e-7]),
                },
                HumSubgoal {
                    position: [0.0, 2.0],
                    object: None,
                    grasp: None,
                },
            ],
        };
        let text = d.to_toml_string("recorded\nby a test");
        let back = Demos::from_toml_str(&text, Path::new("t.toml")).expect("reads back");
        assert_eq!(back, d);
        let bad = text.replace("grasp = [-0.35, 1e-7]", "grasp = [1.0]");
        let e = Demos::from_toml_str(&bad, Path::new("t.toml")).unwrap_err();
        assert!(e.to_string().contains("hum[0].grasp"), "{e}");
    }
}
