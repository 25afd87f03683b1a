//! Writes a [`Puzzle`] as a `.g` scene in either dialect ([`Dialect`]); importing the result
//! gives back the same puzzle (names, shapes, colours, agent, goal and Hum subgoals).
//!
//! The dialects differ in two lines only: the camera's pose (a quoted transformation for
//! robotic 0.4, `<..>` for the benchmark) and the agent's limits (an explicit 2 x 2 matrix
//! `[xlo ylo; xhi yhi]` for robotic 0.4, per-dof pairs `[xlo xhi ylo yhi]` for the benchmark).
//! Poses are arrays `[x y z]` or `[x y z qw qx qy qz]` in both, which both read exactly.

use std::collections::HashSet;
use std::fmt::Write;

use super::dialect::Dialect;
use super::import::{AGENT_FRAME, GOAL_FRAME, GOAL_OBJECT_FRAME, SUBGOAL_PREFIX};
use super::pose::yaw_quaternion;
use crate::puzzle::model::{Color, Puzzle, RoundedBox};

/// Frame names the exporter itself uses; model names equal to one of them are renamed.
const RESERVED: [&str; 6] = [
    "world",
    "floor",
    "egoJoint",
    AGENT_FRAME,
    GOAL_FRAME,
    GOAL_OBJECT_FRAME,
];

fn num(x: f64) -> String {
    // Rust's shortest round-trip representation: parsing it gives the same f64 back.
    format!("{x:?}")
}

fn arr(xs: &[f64]) -> String {
    let parts: Vec<String> = xs.iter().map(|x| num(*x)).collect();
    format!("[{}]", parts.join(" "))
}

fn pose(center: [f64; 2], z: f64, angle: f64) -> String {
    if angle == 0.0 {
        arr(&[center[0], center[1], z])
    } else {
        let q = yaw_quaternion(angle);
        arr(&[center[0], center[1], z, q[0], q[1], q[2], q[3]])
    }
}

/// A quoted string with `\\` and `\n` escaped, as the reader expects. RAI reads no escapes
/// inside quotes, so a string with an apostrophe (and no double quote) is double-quoted as it
/// is; otherwise it is single-quoted with `\'` escaped.
fn quoted(s: &str) -> String {
    let escaped = s.replace('\\', "\\\\").replace('\n', "\\n");
    if s.contains('\'') && !s.contains('"') {
        return format!("\"{escaped}\"");
    }
    format!("'{}'", escaped.replace('\'', "\\'"))
}

fn is_plain_name(s: &str) -> bool {
    !s.is_empty()
        && s.chars()
            .all(|c| c.is_alphanumeric() || matches!(c, '_' | '-'))
        && !s.starts_with(|c: char| c.is_ascii_digit() || c == '-')
}

/// Chooses frame names: the goal object is `obj`; every other name is kept when it is a plain
/// word that is not reserved and not taken, else replaced by a fresh one. Returns, per model
/// name, the frame name and whether the model name must be recorded with `subgoal_name`.
struct Namer {
    taken: HashSet<String>,
}

impl Namer {
    fn frame_name(&mut self, model: &str, base: &str) -> (String, bool) {
        if is_plain_name(model)
            && !RESERVED.contains(&model)
            && !model.starts_with(SUBGOAL_PREFIX)
            && self.taken.insert(model.to_string())
        {
            return (model.to_string(), false);
        }
        let mut i = 1;
        loop {
            let candidate = format!("{base}{i}");
            if !RESERVED.contains(&candidate.as_str()) && self.taken.insert(candidate.clone()) {
                return (candidate, true);
            }
            i += 1;
        }
    }
}

fn color(c: Color) -> String {
    arr(&c)
}

fn rounded(b: &RoundedBox, height: f64) -> String {
    arr(&[b.size[0], b.size[1], height, b.radius])
}

/// The `.g` text of a puzzle in `dialect`.
pub fn to_g_string(p: &Puzzle, dialect: Dialect) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# {} (written by subgoal in {}; the model's units are meters)",
        p.name.replace('\n', " "),
        match dialect {
            Dialect::Robotic => "robotic 0.4's dialect",
            Dialect::Benchmark => "the benchmark's dialect",
        }
    );
    for line in p.description.lines() {
        let _ = writeln!(out, "# {line}");
    }
    let _ = writeln!(out);
    let desc = if p.description.is_empty() {
        String::new()
    } else {
        format!(", subgoal_description:{}", quoted(&p.description))
    };
    let _ = writeln!(
        out,
        "world {{ X:[0 0 0.1], subgoal_name:{}{desc} }}",
        quoted(&p.name)
    );
    let (center, size) = floor_extent(p);
    let _ = writeln!(
        out,
        "floor (world) {{ shape:ssBox, Q:{}, size:[{} {} 0.1 0.04], color:[0.7686 0.6863 0.6471], contact:1, logical:{{ table }} }}",
        arr(&[center[0], center[1], -0.05]),
        num(size[0]),
        num(size[1])
    );
    let _ = writeln!(out);

    let mut namer = Namer {
        taken: RESERVED.iter().map(|s| s.to_string()).collect(),
    };
    for w in &p.walls {
        let (frame, renamed) = namer.frame_name(&w.name, "wall");
        let extra = if renamed {
            format!(", subgoal_name:{}", quoted(&w.name))
        } else {
            String::new()
        };
        let _ = writeln!(
            out,
            "{frame} (world) {{ shape:ssBox, Q:{}, size:{}, color:{}, contact:1{extra} }}",
            pose(w.shape.center, 0.2, w.shape.angle),
            rounded(&w.shape, 0.4),
            color(w.color)
        );
    }
    let _ = writeln!(out);

    let [x0, x1, y0, y1] = p.agent.limits;
    let _ = writeln!(out, "egoJoint (world) {{ Q:[0 0 0.1] }}");
    let _ = writeln!(
        out,
        "{AGENT_FRAME} (egoJoint) {{ shape:ssCylinder, Q:{}, size:[0.2 {} 0.02], color:[0.96875 0.7421875 0.30859375], logical:{{ gripper }}, limits:{}, sampleUniform:1, joint:transXY, contact:1 }}",
        arr(&[p.agent.start[0], p.agent.start[1], 0.0]),
        num(p.agent.radius),
        match dialect {
            Dialect::Robotic => format!("[{} {}; {} {}]", num(x0), num(y0), num(x1), num(y1)),
            Dialect::Benchmark => arr(&[x0, x1, y0, y1]),
        }
    );
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{GOAL_FRAME} (world) {{ shape:ssBox, Q:{}, size:[{} {} 0.1 0.005], color:[1 0.3 0.3 0.9], contact:0, logical:{{ table }} }}",
        pose(p.goal.center, 0.0, p.goal.angle),
        num(p.goal.size[0]),
        num(p.goal.size[1])
    );
    let _ = writeln!(out);

    for o in &p.objects {
        let (frame, renamed) = if o.goal {
            (GOAL_OBJECT_FRAME.to_string(), o.name != GOAL_OBJECT_FRAME)
        } else {
            namer.frame_name(&o.name, "obj")
        };
        let extra = if renamed {
            format!(", subgoal_name:{}", quoted(&o.name))
        } else {
            String::new()
        };
        let _ = writeln!(
            out,
            "{frame} (world) {{ shape:ssBox, Q:{}, size:{}, color:{}, logical:{{ object }}, joint:rigid, contact:1{extra} }}",
            pose(o.shape.center, 0.15, o.shape.angle),
            rounded(&o.shape, 0.2),
            color(o.color)
        );
    }
    if !p.hum_subgoals.is_empty() {
        let _ = writeln!(out);
    }
    for (i, h) in p.hum_subgoals.iter().enumerate() {
        let extra = h
            .object
            .as_ref()
            .map_or(String::new(), |o| format!(", subgoal_object:{}", quoted(o)));
        let extra = match h.grasp {
            Some(g) => format!("{extra}, subgoal_grasp:{}", arr(&g)),
            None => extra,
        };
        let _ = writeln!(
            out,
            "{SUBGOAL_PREFIX}{} (world) {{ shape:ssBox, Q:{}, size:[0.1 0.1 0.1 0.005], color:[0.3 0.3 0.3 0.9], contact:0{extra} }}",
            i + 1,
            arr(&[h.position[0], h.position[1], 0.0])
        );
    }
    let _ = writeln!(out);
    let camera = match dialect {
        Dialect::Robotic => "\"t(0 0 20) d(180 0 0 1)\"",
        Dialect::Benchmark => "<t(0 0 20) d(180 0 0 1)>",
    };
    let _ = writeln!(
        out,
        "camera_gl (world) {{ Q:{camera}, shape:camera, width:600, height:600 }}"
    );
    out
}

/// The floor under everything: the bounding box of the walls, objects, goal and agent start
/// (the floor is a support surface only; the importer ignores it).
fn floor_extent(p: &Puzzle) -> ([f64; 2], [f64; 2]) {
    let mut lo = p.agent.start;
    let mut hi = p.agent.start;
    // Grows the box by a rotated rectangle's axis-aligned bounds.
    let mut grow = |c: [f64; 2], size: [f64; 2], angle: f64| {
        let (s, co) = angle.sin_cos();
        let half = [
            (co.abs() * size[0] + s.abs() * size[1]) / 2.0,
            (s.abs() * size[0] + co.abs() * size[1]) / 2.0,
        ];
        for k in 0..2 {
            lo[k] = lo[k].min(c[k] - half[k]);
            hi[k] = hi[k].max(c[k] + half[k]);
        }
    };
    for b in p
        .walls
        .iter()
        .map(|w| &w.shape)
        .chain(p.objects.iter().map(|o| &o.shape))
    {
        grow(b.center, b.size, b.angle);
    }
    grow(p.goal.center, p.goal.size, p.goal.angle);
    let center = [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0];
    (center, [hi[0] - lo[0], hi[1] - lo[1]])
}
