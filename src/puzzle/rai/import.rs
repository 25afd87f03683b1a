//! Builds a [`Puzzle`] from the frames of a `.g` scene, following the conventions of the
//! manipulation-puzzle benchmark:
//!
//! - the agent is the frame `ego` (an `ssCylinder` `[h r rounding]`, `joint:transXY`); its
//!   `limits:[xlo xhi ylo yhi]` bound the joint offset from its parent;
//! - movable objects are the frames whose `logical` holds `object`; `obj` is the goal object;
//! - the goal region is the frame `goal`;
//! - static walls are all other frames with a non-zero `contact`, except support surfaces (the
//!   frame `floor` and frames whose `logical` holds `table`);
//! - frames named `sub-goal<N>` are Hum subgoal positions, ordered by N;
//! - everything else (`contact:0` or no contact) is visual only.
//!
//! Two attributes of our own survive a round trip through RAI, which ignores unknown keys:
//! `subgoal_name:'...'` (a model name that differs from the frame name) and
//! `subgoal_object:'...'` (the object a Hum subgoal is tied to).

use std::collections::HashMap;
use std::path::Path;

use nalgebra::Isometry3;

use super::parse::{Frame, Graph, Value};
use super::pose;
use crate::puzzle::error::LoadError;
use crate::puzzle::model::{
    Agent, Color, GoalRegion, HumSubgoal, Object, Puzzle, RoundedBox, Wall,
};
use crate::puzzle::toml_format::{GOAL_OBJECT_COLOR, OBJECT_COLOR, WALL_COLOR};

/// The frame that is the agent.
pub const AGENT_FRAME: &str = "ego";
/// The frame that is the goal region.
pub const GOAL_FRAME: &str = "goal";
/// The frame that is the goal object.
pub const GOAL_OBJECT_FRAME: &str = "obj";
/// Prefix of Hum subgoal frames.
pub const SUBGOAL_PREFIX: &str = "sub-goal";
/// Joint limits used when `ego` has none: meters around its parent.
const DEFAULT_LIMITS: [f64; 4] = [-10.0, 10.0, -10.0, 10.0];

/// An imported puzzle and the problems that were tolerated on the way.
#[derive(Debug, Clone)]
pub struct Imported {
    pub puzzle: Puzzle,
    pub warnings: Vec<String>,
}

fn frame_err(f: &Frame, key: Option<&str>, msg: impl Into<String>) -> LoadError {
    let line = key.and_then(|k| f.get(k)).map_or(f.line, |a| a.line);
    LoadError {
        path: f.file.clone(),
        line: Some(line),
        column: None,
        field: Some(match key {
            Some(k) => format!("frame '{}': {k}", f.name),
            None => format!("frame '{}'", f.name),
        }),
        message: msg.into(),
    }
}

fn numbers<'a>(f: &'a Frame, key: &str) -> Result<Option<&'a [f64]>, LoadError> {
    match f.get(key).map(|a| &a.value) {
        None => Ok(None),
        Some(Value::Numbers(v)) => Ok(Some(v)),
        Some(_) => Err(frame_err(
            f,
            Some(key),
            "expected an array of numbers like [1 2 3]",
        )),
    }
}

fn word<'a>(f: &'a Frame, key: &str) -> Option<&'a str> {
    match f.get(key).map(|a| &a.value) {
        Some(Value::Ident(s)) | Some(Value::Str(s)) => Some(s),
        _ => None,
    }
}

fn has_logical(f: &Frame, flag: &str) -> bool {
    match f.get("logical").map(|a| &a.value) {
        Some(Value::Set(attrs)) => attrs.iter().any(|a| a.key == flag),
        Some(Value::Ident(s)) | Some(Value::Str(s)) => s == flag,
        Some(Value::Words(ws)) => ws.iter().any(|w| w == flag),
        _ => false,
    }
}

fn has_contact(f: &Frame) -> bool {
    match f.get("contact").map(|a| &a.value) {
        Some(Value::Number(x)) => *x != 0.0,
        Some(Value::Flag) => true,
        _ => false,
    }
}

fn shape_kind(f: &Frame) -> Option<&str> {
    word(f, "shape").or_else(|| word(f, "type"))
}

fn color(f: &Frame, default: Color) -> Result<Color, LoadError> {
    let Some(c) = numbers(f, "color")? else {
        return Ok(default);
    };
    if c.len() < 3 || c.iter().any(|x| !x.is_finite()) {
        return Err(frame_err(
            f,
            Some("color"),
            "expected [r g b] or [r g b a] with finite numbers",
        ));
    }
    let scale = if c[..3].iter().any(|x| *x > 1.0) {
        255.0
    } else {
        1.0
    };
    Ok([0, 1, 2].map(|i| (c[i] / scale).clamp(0.0, 1.0)))
}

/// World poses of all frames, by name.
fn world_poses(frames: &[Frame]) -> Result<HashMap<&str, Isometry3<f64>>, LoadError> {
    let by_name: HashMap<&str, &Frame> = frames.iter().map(|f| (f.name.as_str(), f)).collect();
    let mut done: HashMap<&str, Isometry3<f64>> = HashMap::new();
    for f in frames {
        // Walk up to the first resolved ancestor, then resolve downwards.
        let mut chain: Vec<&Frame> = Vec::new();
        let mut cur = f;
        loop {
            if done.contains_key(cur.name.as_str()) {
                break;
            }
            if chain.iter().any(|c| c.name == cur.name) {
                return Err(frame_err(
                    f,
                    None,
                    "the parent chain loops back to this frame",
                ));
            }
            chain.push(cur);
            if cur.get("X").is_some() {
                break;
            }
            match cur.parents.as_slice() {
                [] => break,
                [p] => match by_name.get(p.as_str()) {
                    Some(parent) => cur = parent,
                    None => {
                        return Err(frame_err(cur, None, format!("unknown parent frame '{p}'")));
                    }
                },
                _ => return Err(frame_err(cur, None, "a frame has at most one parent")),
            }
        }
        for c in chain.into_iter().rev() {
            let local = |key: &str| -> Result<Option<Isometry3<f64>>, LoadError> {
                match c.get(key).map(|a| &a.value) {
                    None => Ok(None),
                    Some(Value::Numbers(v)) => pose::from_array(v)
                        .map(Some)
                        .map_err(|m| frame_err(c, Some(key), m)),
                    Some(Value::Transform(t)) => pose::from_transform(t)
                        .map(Some)
                        .map_err(|m| frame_err(c, Some(key), m)),
                    Some(_) => Err(frame_err(
                        c,
                        Some(key),
                        "expected a pose: [x y z], [x y z qw qx qy qz] or <t(x y z) d(deg ax ay az)>",
                    )),
                }
            };
            let world = match local("X")? {
                Some(x) => x,
                None => {
                    let parent = c
                        .parents
                        .first()
                        .and_then(|p| done.get(p.as_str()))
                        .copied()
                        .unwrap_or_else(Isometry3::identity);
                    parent * local("Q")?.unwrap_or_else(Isometry3::identity)
                }
            };
            done.insert(c.name.as_str(), world);
        }
    }
    Ok(done)
}

fn planar(f: &Frame, poses: &HashMap<&str, Isometry3<f64>>) -> Result<(f64, f64, f64), LoadError> {
    let p = poses
        .get(f.name.as_str())
        .copied()
        .unwrap_or_else(Isometry3::identity);
    pose::planar(&p).map_err(|m| frame_err(f, None, m))
}

/// The footprint of a frame's shape as a rounded box at the frame's pose.
fn footprint(f: &Frame, poses: &HashMap<&str, Isometry3<f64>>) -> Result<RoundedBox, LoadError> {
    let (x, y, angle) = planar(f, poses)?;
    let kind = shape_kind(f)
        .ok_or_else(|| frame_err(f, Some("shape"), "missing: a colliding frame needs a shape"))?;
    let size = numbers(f, "size")?.ok_or_else(|| frame_err(f, Some("size"), "missing"))?;
    let need = |n: usize| {
        if size.len() < n {
            Err(frame_err(
                f,
                Some("size"),
                format!("a {kind} needs at least {n} numbers, found {}", size.len()),
            ))
        } else {
            Ok(())
        }
    };
    let (sx, sy, r) = match kind {
        "ssBox" => {
            need(4)?;
            (size[0], size[1], size[3])
        }
        "box" => {
            need(3)?;
            (size[0], size[1], 0.0)
        }
        "ssCylinder" | "cylinder" | "capsule" => {
            need(2)?;
            (2.0 * size[1], 2.0 * size[1], size[1])
        }
        "sphere" => {
            need(1)?;
            (2.0 * size[0], 2.0 * size[0], size[0])
        }
        other => {
            return Err(frame_err(
                f,
                Some("shape"),
                format!(
                    "unsupported shape '{other}' (ssBox, box, ssCylinder, cylinder, capsule and sphere are read)"
                ),
            ));
        }
    };
    Ok(RoundedBox {
        center: [x, y],
        size: [sx, sy],
        radius: r,
        angle,
    })
}

fn model_name(f: &Frame) -> String {
    word(f, "subgoal_name").map_or_else(|| f.name.clone(), str::to_string)
}

fn is_support(f: &Frame) -> bool {
    f.name == "floor" || has_logical(f, "table")
}

/// Which frame each model element came from, to place validation errors.
struct Origins<'a> {
    walls: Vec<&'a Frame>,
    objects: Vec<&'a Frame>,
    hum: Vec<&'a Frame>,
    agent: &'a Frame,
    goal: &'a Frame,
}

/// Builds the puzzle of a parsed scene and validates it. `path` names the scene in errors.
pub fn puzzle_from_graph(g: Graph, path: &Path) -> Result<Imported, LoadError> {
    let mut seen: HashMap<&str, &Frame> = HashMap::new();
    for f in &g.frames {
        if let Some(prev) = seen.insert(f.name.as_str(), f)
            && !f.name.is_empty()
        {
            return Err(frame_err(
                f,
                None,
                format!(
                    "a second frame with this name (the first is at {}:{})",
                    prev.file.display(),
                    prev.line
                ),
            ));
        }
    }
    let poses = world_poses(&g.frames)?;
    let find = |name: &str| g.frames.iter().find(|f| f.name == name);
    let missing = |what: &str| LoadError::file(path, what.to_string());

    let ego = find(AGENT_FRAME).ok_or_else(|| missing("no agent: the scene has no frame 'ego'"))?;
    let radius = match shape_kind(ego) {
        Some("ssCylinder" | "cylinder" | "capsule") => {
            numbers(ego, "size")?.and_then(|s| s.get(1).copied())
        }
        Some("sphere") => numbers(ego, "size")?.and_then(|s| s.first().copied()),
        other => {
            return Err(frame_err(
                ego,
                Some("shape"),
                format!(
                    "the agent must be an ssCylinder, cylinder or sphere, found {}",
                    other.unwrap_or("none")
                ),
            ));
        }
    }
    .ok_or_else(|| {
        frame_err(
            ego,
            Some("size"),
            "the agent's size needs its radius: [height radius ...]",
        )
    })?;
    let (sx, sy, _) = planar(ego, &poses)?;
    let parent_pose = ego
        .parents
        .first()
        .and_then(|p| poses.get(p.as_str()))
        .copied()
        .unwrap_or_else(Isometry3::identity);
    let (px, py, pyaw) = pose::planar(&parent_pose).map_err(|m| frame_err(ego, None, m))?;
    if pyaw.abs() > 1e-9 {
        return Err(frame_err(
            ego,
            Some("limits"),
            "the agent's parent frame is rotated; limits are read for an unrotated parent only",
        ));
    }
    let lim = match numbers(ego, "limits")? {
        None => DEFAULT_LIMITS,
        Some(l) if l.len() >= 4 => [l[0], l[1], l[2], l[3]],
        Some(l) => {
            return Err(frame_err(
                ego,
                Some("limits"),
                format!("expected [xlo xhi ylo yhi], found {} numbers", l.len()),
            ));
        }
    };
    let agent = Agent {
        radius,
        start: [sx, sy],
        limits: [px + lim[0], px + lim[1], py + lim[2], py + lim[3]],
    };

    let goal_frame =
        find(GOAL_FRAME).ok_or_else(|| missing("no goal region: the scene has no frame 'goal'"))?;
    let gb = footprint(goal_frame, &poses)?;
    let goal = GoalRegion {
        center: gb.center,
        size: gb.size,
        angle: gb.angle,
    };

    let mut walls = Vec::new();
    let mut objects = Vec::new();
    let mut hum: Vec<(u64, usize, HumSubgoal, &Frame)> = Vec::new();
    let mut origins = Origins {
        walls: Vec::new(),
        objects: Vec::new(),
        hum: Vec::new(),
        agent: ego,
        goal: goal_frame,
    };
    for (order, f) in g.frames.iter().enumerate() {
        if f.name == AGENT_FRAME || f.name == GOAL_FRAME {
            continue;
        }
        if has_logical(f, "object") {
            let is_goal = f.name == GOAL_OBJECT_FRAME;
            objects.push(Object {
                name: model_name(f),
                shape: footprint(f, &poses)?,
                color: color(
                    f,
                    if is_goal {
                        GOAL_OBJECT_COLOR
                    } else {
                        OBJECT_COLOR
                    },
                )?,
                goal: is_goal,
            });
            origins.objects.push(f);
        } else if let Some(n) = f.name.strip_prefix(SUBGOAL_PREFIX) {
            let (x, y, _) = planar(f, &poses)?;
            let rank = n.parse::<u64>().unwrap_or(u64::MAX);
            let object = word(f, "subgoal_object").map(str::to_string);
            hum.push((
                rank,
                order,
                HumSubgoal {
                    position: [x, y],
                    object,
                },
                f,
            ));
        } else if has_contact(f) && !is_support(f) {
            if shape_kind(f).is_none() {
                continue; // a contact flag without a shape has nothing to collide with
            }
            walls.push(Wall {
                name: model_name(f),
                shape: footprint(f, &poses)?,
                color: color(f, WALL_COLOR)?,
            });
            origins.walls.push(f);
        }
    }
    hum.sort_by_key(|h| (h.0, h.1));
    origins.hum = hum.iter().map(|h| h.3).collect();
    let world = find("world");
    let stem = || {
        path.file_stem()
            .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned())
    };
    let puzzle = Puzzle {
        name: world
            .and_then(|w| word(w, "subgoal_name"))
            .map_or_else(stem, str::to_string),
        description: world
            .and_then(|w| word(w, "subgoal_description"))
            .unwrap_or("")
            .to_string(),
        agent,
        goal,
        walls,
        objects,
        hum_subgoals: hum.into_iter().map(|h| h.2).collect(),
    };
    if puzzle.goal_object().is_none() && !puzzle.objects.iter().any(|o| o.goal) {
        return Err(missing(
            "no goal object: the scene has no frame 'obj' with logical:{ object }",
        ));
    }
    puzzle
        .validate()
        .map_err(|e| locate(&e.field, &e.message, &origins, path))?;
    Ok(Imported {
        puzzle,
        warnings: g.warnings,
    })
}

/// Turns a model field path (`walls[3].size`) into the frame and key it came from.
fn locate(field: &str, message: &str, o: &Origins, path: &Path) -> LoadError {
    let index = |prefix: &str| -> Option<(usize, &str)> {
        let rest = field.strip_prefix(prefix)?.strip_prefix('[')?;
        let (i, tail) = rest.split_once(']')?;
        Some((i.parse().ok()?, tail.trim_start_matches('.')))
    };
    let key_of = |tail: &str| match tail {
        "center" | "start" => "Q",
        "size" | "radius" => "size",
        "color" => "color",
        "limits" => "limits",
        _ => "",
    };
    let hit = if let Some((i, tail)) = index("walls") {
        o.walls.get(i).map(|f| (*f, key_of(tail)))
    } else if let Some((i, tail)) = index("objects") {
        o.objects.get(i).map(|f| (*f, key_of(tail)))
    } else if let Some((i, tail)) = index("hum") {
        o.hum.get(i).map(|f| (*f, key_of(tail)))
    } else if let Some(tail) = field.strip_prefix("agent.") {
        Some((o.agent, key_of(tail)))
    } else {
        field
            .strip_prefix("goal.")
            .map(|tail| (o.goal, key_of(tail)))
    };
    match hit {
        Some((f, key)) => frame_err(f, (!key.is_empty()).then_some(key), message),
        None => LoadError::file(path, format!("{field}: {message}")),
    }
}
