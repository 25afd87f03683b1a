//! The native puzzle file format: TOML, versioned by `format = 1`. See docs/puzzle-format.md.
//!
//! Loading parses, converts to the model and validates it; every error names the file, the
//! line and the field. Saving writes a canonical text that loads back to an equal puzzle, and
//! saving that again gives the same text.

use std::path::Path;

use serde::{Deserialize, Serialize};
use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::error::LoadError;
use super::model::{Agent, Color, GoalRegion, HumSubgoal, Object, Puzzle, RoundedBox, Wall};

/// The format version this build reads and writes.
pub const FORMAT_VERSION: u32 = 1;

/// Default colours for files that leave them out.
pub const WALL_COLOR: Color = [0.6953, 0.515625, 0.453125];
pub const GOAL_OBJECT_COLOR: Color = [0.0, 0.0, 1.0];
pub const OBJECT_COLOR: Color = [1.0, 1.0, 1.0];

/// An array of exactly `N` numbers (serde's own fixed-size arrays let extra entries pass).
fn exact<'de, D: serde::Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
    let v = Vec::<f64>::deserialize(d)?;
    let n = v.len();
    v.try_into().map_err(|_| {
        serde::de::Error::invalid_length(n, &format!("an array of {N} numbers").as_str())
    })
}

/// [`exact`] for an optional field.
fn exact_opt<'de, D: serde::Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    exact(d).map(Some)
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    format: u32,
    name: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    description: String,
    agent: FileAgent,
    goal: FileGoal,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    walls: Vec<FileWall>,
    #[serde(default)]
    objects: Vec<FileObject>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    hum: Vec<FileHum>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileAgent {
    radius: f64,
    #[serde(deserialize_with = "exact")]
    start: [f64; 2],
    #[serde(deserialize_with = "exact")]
    limits: [f64; 4],
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileGoal {
    #[serde(deserialize_with = "exact")]
    center: [f64; 2],
    #[serde(deserialize_with = "exact")]
    size: [f64; 2],
    #[serde(default, skip_serializing_if = "is_zero")]
    angle: f64,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileWall {
    name: String,
    #[serde(deserialize_with = "exact")]
    center: [f64; 2],
    #[serde(deserialize_with = "exact")]
    size: [f64; 2],
    #[serde(default)]
    radius: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    angle: f64,
    #[serde(default = "wall_color", deserialize_with = "exact")]
    color: Color,
}

fn wall_color() -> Color {
    WALL_COLOR
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileObject {
    name: String,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    goal: bool,
    #[serde(deserialize_with = "exact")]
    center: [f64; 2],
    #[serde(deserialize_with = "exact")]
    size: [f64; 2],
    #[serde(default)]
    radius: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    angle: f64,
    #[serde(default, deserialize_with = "exact_opt")]
    color: Option<Color>,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileHum {
    #[serde(deserialize_with = "exact")]
    position: [f64; 2],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    object: Option<String>,
    #[serde(
        default,
        deserialize_with = "exact_opt",
        skip_serializing_if = "Option::is_none"
    )]
    grasp: Option<[f64; 2]>,
}

impl From<File> for Puzzle {
    fn from(f: File) -> Self {
        let rb = |center, size, radius, angle| RoundedBox {
            center,
            size,
            radius,
            angle,
        };
        Puzzle {
            name: f.name,
            description: f.description,
            agent: Agent {
                radius: f.agent.radius,
                start: f.agent.start,
                limits: f.agent.limits,
            },
            goal: GoalRegion {
                center: f.goal.center,
                size: f.goal.size,
                angle: f.goal.angle,
            },
            walls: f
                .walls
                .into_iter()
                .map(|w| Wall {
                    name: w.name,
                    shape: rb(w.center, w.size, w.radius, w.angle),
                    color: w.color,
                })
                .collect(),
            objects: f
                .objects
                .into_iter()
                .map(|o| Object {
                    name: o.name,
                    shape: rb(o.center, o.size, o.radius, o.angle),
                    color: o.color.unwrap_or(if o.goal {
                        GOAL_OBJECT_COLOR
                    } else {
                        OBJECT_COLOR
                    }),
                    goal: o.goal,
                })
                .collect(),
            hum_subgoals: f
                .hum
                .into_iter()
                .map(|h| HumSubgoal {
                    position: h.position,
                    object: h.object,
                    grasp: h.grasp,
                })
                .collect(),
        }
    }
}

impl From<&Puzzle> for File {
    fn from(p: &Puzzle) -> Self {
        File {
            format: FORMAT_VERSION,
            name: p.name.clone(),
            description: p.description.clone(),
            agent: FileAgent {
                radius: p.agent.radius,
                start: p.agent.start,
                limits: p.agent.limits,
            },
            goal: FileGoal {
                center: p.goal.center,
                size: p.goal.size,
                angle: p.goal.angle,
            },
            walls: p
                .walls
                .iter()
                .map(|w| FileWall {
                    name: w.name.clone(),
                    center: w.shape.center,
                    size: w.shape.size,
                    radius: w.shape.radius,
                    angle: w.shape.angle,
                    color: w.color,
                })
                .collect(),
            objects: p
                .objects
                .iter()
                .map(|o| FileObject {
                    name: o.name.clone(),
                    goal: o.goal,
                    center: o.shape.center,
                    size: o.shape.size,
                    radius: o.shape.radius,
                    angle: o.shape.angle,
                    color: Some(o.color),
                })
                .collect(),
            hum: p
                .hum_subgoals
                .iter()
                .map(|h| FileHum {
                    position: h.position,
                    object: h.object.clone(),
                    grasp: h.grasp,
                })
                .collect(),
        }
    }
}

/// Parses and validates TOML puzzle text; `path` is used in error messages only.
pub fn from_toml_str(text: &str, path: &Path) -> Result<Puzzle, LoadError> {
    let (puzzle, problem) = draft_from_toml_str(text, path)?;
    match problem {
        Some(e) => Err(e),
        None => Ok(puzzle),
    }
}

/// Parses TOML puzzle text that may not be plannable yet (a draft saved from the editor):
/// syntax and field errors are errors, and the first validation problem, with its line, comes
/// back beside the puzzle.
pub fn draft_from_toml_str(
    text: &str,
    path: &Path,
) -> Result<(Puzzle, Option<LoadError>), LoadError> {
    let doc = DeTable::parse(text)
        .map_err(|e| LoadError::at(path, text, e.span().map(|s| s.start), None, e.message()))?;
    check_version(&doc, text, path)?;
    let file: File = toml::from_str(text).map_err(|e| {
        let offset = e.span().map(|s| s.start);
        let field = offset.and_then(|o| field_at(doc.get_ref(), o));
        LoadError::at(
            path,
            text,
            offset,
            field,
            e.message().trim_end().to_string(),
        )
    })?;
    let puzzle = Puzzle::from(file);
    let problem = puzzle.validate().err().map(|e| {
        let offset = span_of(doc.get_ref(), &e.field).map(|s| s.start);
        LoadError::at(path, text, offset, Some(e.field.clone()), e.message.clone())
    });
    Ok((puzzle, problem))
}

/// The canonical TOML text of a puzzle. Non-finite numbers cannot be written in TOML's
/// canonical form; call this on validated puzzles.
pub fn to_toml_string(p: &Puzzle) -> Result<String, toml::ser::Error> {
    let mut out = String::from("# subgoal puzzle, see docs/puzzle-format.md\n");
    out.push_str(&toml::to_string(&File::from(p))?);
    Ok(out)
}

fn check_version(doc: &Spanned<DeTable>, text: &str, path: &Path) -> Result<(), LoadError> {
    let entry = doc.get_ref().iter().find(|(k, _)| k.get_ref() == "format");
    let Some((_, v)) = entry else {
        return Err(LoadError::at(
            path,
            text,
            Some(0),
            Some("format".into()),
            format!("missing: a puzzle file starts with `format = {FORMAT_VERSION}`"),
        ));
    };
    let ok = v
        .get_ref()
        .as_integer()
        .is_some_and(|i| i.as_str() == FORMAT_VERSION.to_string());
    if ok {
        Ok(())
    } else {
        Err(LoadError::at(
            path,
            text,
            Some(v.span().start),
            Some("format".into()),
            format!("unsupported format version: this build reads format = {FORMAT_VERSION}"),
        ))
    }
}

/// One step of a field path: a table key or an array index.
enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

fn parse_path(path: &str) -> Vec<Step<'_>> {
    let mut steps = Vec::new();
    for part in path.split('.') {
        let (key, rest) = part.split_once('[').unwrap_or((part, ""));
        if !key.is_empty() {
            steps.push(Step::Key(key));
        }
        for idx in rest.split('[') {
            if let Ok(i) = idx.trim_end_matches(']').parse() {
                steps.push(Step::Index(i));
            }
        }
    }
    steps
}

/// The byte span of the value at a field path such as `walls[2].size`, or of its nearest
/// existing ancestor.
fn span_of(doc: &DeTable, path: &str) -> Option<std::ops::Range<usize>> {
    let mut table = doc;
    let mut current: Option<&Spanned<DeValue>> = None;
    for step in parse_path(path) {
        let next = match (step, current.map(|c| c.get_ref())) {
            (Step::Key(k), None) => table
                .iter()
                .find(|(key, _)| key.get_ref() == k)
                .map(|(_, v)| v),
            (Step::Key(k), Some(DeValue::Table(t))) => {
                table = t;
                t.iter().find(|(key, _)| key.get_ref() == k).map(|(_, v)| v)
            }
            (Step::Index(i), Some(DeValue::Array(a))) => a.get(i),
            _ => None,
        };
        match next {
            Some(v) => current = Some(v),
            None => break,
        }
    }
    current.map(|c| c.span())
}

/// The path of the innermost key or value whose span contains byte `offset`.
fn field_at(doc: &DeTable, offset: usize) -> Option<String> {
    // Table spans need not cover their bodies (a `[table]` header), so search every node and
    // keep the smallest span that contains the offset.
    fn visit(v: &DeValue, path: &str, offset: usize, best: &mut Option<(usize, String)>) {
        match v {
            DeValue::Table(t) => {
                for (k, child) in t.iter() {
                    let p = if path.is_empty() {
                        k.get_ref().to_string()
                    } else {
                        format!("{path}.{}", k.get_ref())
                    };
                    consider(best, offset, k.span(), &p);
                    consider(best, offset, child.span(), &p);
                    visit(child.get_ref(), &p, offset, best);
                }
            }
            DeValue::Array(a) => {
                for (i, child) in a.iter().enumerate() {
                    let p = format!("{path}[{i}]");
                    consider(best, offset, child.span(), &p);
                    visit(child.get_ref(), &p, offset, best);
                }
            }
            _ => {}
        }
    }
    fn consider(
        best: &mut Option<(usize, String)>,
        offset: usize,
        span: std::ops::Range<usize>,
        p: &str,
    ) {
        if span.contains(&offset) && best.as_ref().is_none_or(|(len, _)| span.len() < *len) {
            *best = Some((span.len(), p.to_string()));
        }
    }
    let mut best = None;
    visit(&DeValue::Table(doc.clone()), "", offset, &mut best);
    best.map(|(_, p)| p)
}
