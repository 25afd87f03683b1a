//! Builds a [`Puzzle`] from the frames of a `.g` scene, following the conventions of the
//! manipulation-puzzle benchmark:
//!
//! - the agent is the frame `ego` (an `ssCylinder` `[h r rounding]`, `joint:transXY` or
//!   `transXYPhi`); its `limits` bound the joint offset from its parent, in either order (see
//!   [`choose_limits_order`]);
//! - movable objects are the frames whose `logical` holds `object`; `obj` is the goal object;
//! - the goal region is the frame `goal`;
//! - static walls are all other frames with a non-zero `contact`, except support surfaces (the
//!   frame `floor` and frames whose `logical` holds `table`);
//! - frames named `sub-goal<N>` are Hum subgoal positions, ordered by N;
//! - everything else (`contact:0` or no contact, or no shape) is visual only and ignored,
//!   whatever its pose (a tilted camera included); `-v` lists what was ignored.
//!
//! Frames defined twice are both kept (robotic keeps both); two walls of one name get distinct
//! model names (`name-2`). The agent, the goal region and the goal object must be defined once.
//!
//! Two attributes of our own survive a round trip through RAI, which ignores unknown keys:
//! `subgoal_name:'...'` (a model name that differs from the frame name) and
//! `subgoal_object:'...'` (the object a Hum subgoal is tied to) and `subgoal_grasp:[x y]` (its
//! grasp, docs/puzzle-format.md).

use std::collections::HashSet;
use std::path::Path;

use nalgebra::Isometry3;

use super::dialect::{ImportOptions, LimitsChoice, ReadAs, choose_limits_order};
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
    /// What was read but has no bearing on the puzzle (ignored frames, duplicates, edits).
    pub notes: Vec<String>,
    /// The dialect the file's constructs belong to.
    pub read_as: ReadAs,
    /// How the agent's `limits` were read, when the file has them.
    pub limits: Option<LimitsChoice>,
    /// Which frame each model element came from.
    pub sources: Sources,
}

/// Indices of the frames (in [`Graph::frames`] order, which is the order of robotic's
/// `Config.getFrames()`) that each model element came from, parallel to the puzzle's lists.
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize)]
pub struct Sources {
    pub agent: usize,
    /// The frame whose position the agent's limits are relative to (the joint's parent), if any.
    pub agent_parent: Option<usize>,
    pub goal: usize,
    pub walls: Vec<usize>,
    pub objects: Vec<usize>,
    pub hum: Vec<usize>,
}

fn frame_err(f: &Frame, key: Option<&str>, msg: impl Into<String>) -> LoadError {
    let attr = key.and_then(|k| f.get(k));
    let line = attr.map_or(f.line, |a| a.line);
    let file = attr
        .and_then(|a| a.file.clone())
        .unwrap_or_else(|| f.file.clone());
    LoadError {
        path: file,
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
        Some(Value::Numbers(v)) | Some(Value::Matrix { values: v, .. }) => Ok(Some(v)),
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
    if !(3..=4).contains(&c.len()) || c.iter().any(|x| !x.is_finite()) {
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

/// The local pose `key` (`Q` or `X`) of a frame: an array, or a transformation string in
/// either dialect (`<..>` or quoted).
fn local_pose(f: &Frame, key: &str) -> Result<Option<Isometry3<f64>>, LoadError> {
    match f.get(key).map(|a| &a.value) {
        None => Ok(None),
        Some(Value::Numbers(v)) => pose::from_array(v)
            .map(Some)
            .map_err(|m| frame_err(f, Some(key), m)),
        Some(Value::Transform(t)) | Some(Value::Str(t)) => pose::from_transform(t)
            .map(Some)
            .map_err(|m| frame_err(f, Some(key), m)),
        Some(_) => Err(frame_err(
            f,
            Some(key),
            "expected a pose: [x y z], [x y z qw qx qy qz], \"t(x y z) d(deg ax ay az)\" or <t(x y z) d(deg ax ay az)>",
        )),
    }
}

/// The index of the frame a parent name refers to: the first frame of that name, as in robotic.
fn parent_index(frames: &[Frame], f: &Frame) -> Result<Option<usize>, LoadError> {
    match f.parents.as_slice() {
        [] => Ok(None),
        [p] => frames
            .iter()
            .position(|c| &c.name == p)
            .map(Some)
            .ok_or_else(|| frame_err(f, None, format!("unknown parent frame '{p}'"))),
        _ => Err(frame_err(f, None, "a frame has at most one parent")),
    }
}

/// World poses of all frames, by index. Only the frames the puzzle uses must be planar.
fn world_poses(frames: &[Frame]) -> Result<Vec<Isometry3<f64>>, LoadError> {
    let mut done: Vec<Option<Isometry3<f64>>> = vec![None; frames.len()];
    for start in 0..frames.len() {
        // Walk up to the first resolved ancestor, then resolve downwards.
        let mut chain: Vec<usize> = Vec::new();
        let mut cur = start;
        loop {
            if done[cur].is_some() {
                break;
            }
            if chain.contains(&cur) {
                return Err(frame_err(
                    &frames[start],
                    None,
                    "the parent chain loops back to this frame",
                ));
            }
            chain.push(cur);
            if frames[cur].get("X").is_some() {
                break;
            }
            match parent_index(frames, &frames[cur])? {
                None => break,
                Some(p) => cur = p,
            }
        }
        for c in chain.into_iter().rev() {
            let f = &frames[c];
            let world = match local_pose(f, "X")? {
                Some(x) => x,
                None => {
                    let parent = parent_index(frames, f)?
                        .and_then(|p| done[p])
                        .unwrap_or_else(Isometry3::identity);
                    parent * local_pose(f, "Q")?.unwrap_or_else(Isometry3::identity)
                }
            };
            done[c] = Some(world);
        }
    }
    Ok(done
        .into_iter()
        .map(|p| p.unwrap_or_else(Isometry3::identity))
        .collect())
}

fn planar(f: &Frame, pose: &Isometry3<f64>) -> Result<(f64, f64, f64), LoadError> {
    pose::planar(pose).map_err(|m| frame_err(f, None, m))
}

/// The footprint of a frame's shape as a rounded box at the frame's pose.
fn footprint(f: &Frame, pose: &Isometry3<f64>) -> Result<RoundedBox, LoadError> {
    let (x, y, angle) = planar(f, pose)?;
    let kind = shape_kind(f)
        .ok_or_else(|| frame_err(f, Some("shape"), "missing: a colliding frame needs a shape"))?;
    let size = numbers(f, "size")?.ok_or_else(|| frame_err(f, Some("size"), "missing"))?;
    // How many numbers each shape's size has, at least and at most, and what they are.
    let need = |lo: usize, hi: usize, what: &str| {
        if (lo..=hi).contains(&size.len()) {
            Ok(())
        } else {
            let count = if lo == hi {
                format!("{lo}")
            } else {
                format!("{lo} to {hi}")
            };
            Err(frame_err(
                f,
                Some("size"),
                format!(
                    "a {kind}'s size has {count} numbers {what}, found {}",
                    size.len()
                ),
            ))
        }
    };
    let (sx, sy, r) = match kind {
        "ssBox" => {
            need(4, 4, "[x y z corner-radius]")?;
            (size[0], size[1], size[3])
        }
        "box" => {
            need(3, 3, "[x y z]")?;
            (size[0], size[1], 0.0)
        }
        "ssCylinder" | "cylinder" | "capsule" => {
            need(2, 3, "[height radius] (an ssCylinder may add its rounding)")?;
            (2.0 * size[1], 2.0 * size[1], size[1])
        }
        "sphere" => {
            need(1, 1, "[radius]")?;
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

/// The one frame of a role (agent, goal region, goal object); a second one is an error.
fn one_frame<'a>(g: &'a Graph, name: &str) -> Result<Option<(usize, &'a Frame)>, LoadError> {
    let mut found = g.frames.iter().enumerate().filter(|(_, f)| f.name == name);
    let first = found.next();
    if let (Some((_, a)), Some((_, b))) = (first, found.next()) {
        return Err(frame_err(
            b,
            None,
            format!(
                "a second frame with this name (the first is at {}:{}); the puzzle needs one",
                a.file.display(),
                a.line
            ),
        ));
    }
    Ok(first)
}

/// The dialect of a read graph: its reader's hints and the kind of its poses.
fn read_as(g: &Graph) -> ReadAs {
    let mut benchmark = !g.hints.benchmark.is_empty();
    let mut robotic = !g.hints.robotic.is_empty();
    for f in &g.frames {
        for a in f.attrs.iter().filter(|a| a.key == "Q" || a.key == "X") {
            match a.value {
                Value::Transform(_) => benchmark = true,
                Value::Str(_) => robotic = true,
                _ => {}
            }
        }
    }
    ReadAs::from_hints(benchmark, robotic)
}

/// A model name not yet taken: the frame's, or the frame's with `-2`, `-3`, ... appended.
fn unique_name(base: String, taken: &mut HashSet<String>) -> String {
    if taken.insert(base.clone()) {
        return base;
    }
    (2..)
        .map(|i| format!("{base}-{i}"))
        .find(|n| taken.insert(n.clone()))
        .unwrap_or(base)
}

/// The agent's number of joint dofs from its `joint` type (transXYPhi has three).
fn joint_dofs(ego: &Frame) -> usize {
    match word(ego, "joint") {
        Some("transXYPhi") => 3,
        _ => 2,
    }
}

/// Builds the puzzle of a parsed scene and validates it. `path` names the scene in errors.
pub fn puzzle_from_graph(g: Graph, path: &Path) -> Result<Imported, LoadError> {
    puzzle_from_graph_with(g, path, &ImportOptions::default())
}

/// [`puzzle_from_graph`] with options (the order of the agent's limits).
pub fn puzzle_from_graph_with(
    mut g: Graph,
    path: &Path,
    opts: &ImportOptions,
) -> Result<Imported, LoadError> {
    let poses = world_poses(&g.frames)?;
    let dialect = read_as(&g);
    let mut notes = std::mem::take(&mut g.notes);
    let mut warnings = std::mem::take(&mut g.warnings);
    let missing = |what: &str| LoadError::file(path, what.to_string());

    let (ego_i, ego) = one_frame(&g, AGENT_FRAME)?
        .ok_or_else(|| missing("no agent: the scene has no frame 'ego'"))?;
    let radius = match shape_kind(ego) {
        Some("ssCylinder" | "cylinder" | "capsule" | "sphere") => {
            footprint(ego, &poses[ego_i])?.radius
        }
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
    };
    let (sx, sy, _) = planar(ego, &poses[ego_i])?;
    let parent_i = parent_index(&g.frames, ego)?;
    let parent_pose = parent_i.map_or_else(Isometry3::identity, |p| poses[p]);
    let (px, py, pyaw) = pose::planar(&parent_pose).map_err(|m| frame_err(ego, None, m))?;
    if pyaw.abs() > 1e-9 {
        return Err(frame_err(
            ego,
            Some("limits"),
            "the agent's parent frame is rotated; limits are read for an unrotated parent only",
        ));
    }
    let dofs = joint_dofs(ego);
    let (lim, limits_choice) = match ego.get("limits").map(|a| &a.value) {
        None => (DEFAULT_LIMITS, None),
        Some(v) => {
            let (l, matrix) = match v {
                Value::Numbers(l) => (l.as_slice(), false),
                Value::Matrix { values, .. } => (values.as_slice(), true),
                _ => {
                    return Err(frame_err(
                        ego,
                        Some("limits"),
                        "expected an array of numbers like [-4 4 -4 4]",
                    ));
                }
            };
            if l.len() < 2 * dofs {
                return Err(frame_err(
                    ego,
                    Some("limits"),
                    format!(
                        "a {}-dof joint needs {} numbers ([xlo xhi ylo yhi] or [xlo ylo xhi yhi]), found {}",
                        dofs,
                        2 * dofs,
                        l.len()
                    ),
                ));
            }
            let q = [sx - px, sy - py];
            let choice = match opts.limits_order {
                Some(order) => LimitsChoice {
                    order,
                    reason: "set by --limits-order".into(),
                    ambiguous: false,
                },
                None => choose_limits_order(l, dofs, &q, matrix, dialect),
            };
            let (x0, x1) = choice.order.interval(l, dofs, 0);
            let (y0, y1) = choice.order.interval(l, dofs, 1);
            let at = ego.get("limits").map_or(ego.line, |a| a.line);
            let msg = format!(
                "{}:{at}: frame 'ego': limits read as {}: {}",
                ego.file.display(),
                choice.order,
                choice.reason
            );
            if choice.ambiguous {
                warnings.push(msg);
            } else {
                notes.push(msg);
            }
            ([x0, x1, y0, y1], Some(choice))
        }
    };
    let agent = Agent {
        radius,
        start: [sx, sy],
        limits: [px + lim[0], px + lim[1], py + lim[2], py + lim[3]],
    };

    let (goal_i, goal_frame) = one_frame(&g, GOAL_FRAME)?
        .ok_or_else(|| missing("no goal region: the scene has no frame 'goal'"))?;
    let gb = footprint(goal_frame, &poses[goal_i])?;
    let goal = GoalRegion {
        center: gb.center,
        size: gb.size,
        angle: gb.angle,
    };
    one_frame(&g, GOAL_OBJECT_FRAME)?;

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
    let mut sources = Sources {
        agent: ego_i,
        agent_parent: parent_i,
        goal: goal_i,
        ..Sources::default()
    };
    let mut taken: HashSet<String> = HashSet::new();
    let place = |f: &Frame| format!("{}:{}: frame '{}'", f.file.display(), f.line, f.name);
    for (order, f) in g.frames.iter().enumerate() {
        if order == ego_i || order == goal_i {
            continue;
        }
        if has_logical(f, "object") {
            let is_goal = f.name == GOAL_OBJECT_FRAME;
            objects.push(Object {
                name: unique_name(model_name(f), &mut taken),
                shape: footprint(f, &poses[order])?,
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
            sources.objects.push(order);
        } else if let Some(n) = f.name.strip_prefix(SUBGOAL_PREFIX) {
            let (x, y, _) = planar(f, &poses[order])?;
            let rank = n.parse::<u64>().unwrap_or(u64::MAX);
            let object = word(f, "subgoal_object").map(str::to_string);
            let grasp = match numbers(f, "subgoal_grasp")? {
                None => None,
                Some(&[x, y]) => Some([x, y]),
                Some(v) => {
                    return Err(frame_err(
                        f,
                        Some("subgoal_grasp"),
                        format!("expected 2 numbers, found {}", v.len()),
                    ));
                }
            };
            hum.push((
                rank,
                order,
                HumSubgoal {
                    position: [x, y],
                    object,
                    grasp,
                },
                f,
            ));
        } else if has_contact(f) && !is_support(f) && shape_kind(f).is_some() {
            walls.push(Wall {
                name: unique_name(model_name(f), &mut taken),
                shape: footprint(f, &poses[order])?,
                color: color(f, WALL_COLOR)?,
            });
            origins.walls.push(f);
            sources.walls.push(order);
        } else {
            let why = if is_support(f) {
                "a support surface"
            } else if shape_kind(f).is_none() {
                "no shape"
            } else {
                "no contact: visual only"
            };
            notes.push(format!("{}: ignored ({why})", place(f)));
        }
    }
    hum.sort_by_key(|h| (h.0, h.1));
    origins.hum = hum.iter().map(|h| h.3).collect();
    sources.hum = hum.iter().map(|h| h.1).collect();
    let world = g.frames.iter().find(|f| f.name == "world");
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
        warnings,
        notes,
        read_as: dialect,
        limits: limits_choice,
        sources,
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
