//! Semantic checks of a puzzle: what makes a model plannable.
//!
//! The checks run in three phases. Field checks (numbers finite, sizes positive, names unique,
//! colours in range) come first: while one fails, the geometry may be meaningless, so it is the
//! only problem reported. Past them, every model problem is reported: the goal object, the Hum
//! subgoals' objects, and everything that starts in collision. Each problem has a
//! [`ProblemKind`] and a [`Subject`], so that front ends act on it without reading its text.

use std::collections::HashSet;

use super::model::{Puzzle, RoundedBox};
use crate::geometry::{COLLISION_TOLERANCE, Mover, Obstacle, Vec2, World};
use crate::limits::{MAX_HUM_SUBGOALS, MAX_SHAPES, check_coordinate};

/// What kind of problem a [`ModelError`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ProblemKind {
    /// A number, size, name or colour of a field is wrong.
    Field,
    /// Not exactly one object is the goal object.
    GoalObject,
    /// A Hum subgoal names no object of the puzzle.
    HumObject,
    /// Something lies wholly outside what the agent's workspace limits let it reach.
    Workspace,
    /// Something starts in collision (penetration beyond [`COLLISION_TOLERANCE`]).
    Collision,
}

/// The part of the puzzle a problem is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Subject {
    /// The agent (its radius, start or limits).
    Agent,
    /// The goal region.
    Goal,
    /// The wall with this index.
    Wall(usize),
    /// The object with this index.
    Object(usize),
    /// The Hum subgoal with this index.
    Hum(usize),
}

/// A puzzle that is not plannable, and the field at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct ModelError {
    /// Path of the offending field, in the TOML format's terms, e.g. `walls[2].size`.
    pub field: String,
    pub message: String,
    pub kind: ProblemKind,
    /// What it is about, where that is one part of the puzzle (`None` for the set of objects).
    pub subject: Option<Subject>,
}

/// A model problem past the field checks.
fn model_err(
    kind: ProblemKind,
    subject: Option<Subject>,
    field: impl Into<String>,
    message: impl Into<String>,
) -> ModelError {
    ModelError {
        field: field.into(),
        message: message.into(),
        kind,
        subject,
    }
}

/// A field problem; its subject follows from the field's path.
fn err(field: impl Into<String>, message: impl Into<String>) -> ModelError {
    let field = field.into();
    let subject = subject_of_field(&field);
    ModelError {
        field,
        message: message.into(),
        kind: ProblemKind::Field,
        subject,
    }
}

/// The subject of a field path such as `walls[2].size` or `agent.start`.
fn subject_of_field(field: &str) -> Option<Subject> {
    let index = |prefix: &str| -> Option<usize> {
        field.strip_prefix(prefix)?.split(']').next()?.parse().ok()
    };
    if field.starts_with("agent.") {
        Some(Subject::Agent)
    } else if field.starts_with("goal.") {
        Some(Subject::Goal)
    } else if let Some(i) = index("walls[") {
        Some(Subject::Wall(i))
    } else if let Some(i) = index("objects[") {
        Some(Subject::Object(i))
    } else {
        index("hum[").map(Subject::Hum)
    }
}

/// Finite and within [`crate::limits::MAX_COORDINATE`] of the origin, each component.
fn finite2(field: &str, v: [f64; 2]) -> Result<(), ModelError> {
    if !v.iter().all(|x| x.is_finite()) {
        return Err(err(
            field,
            format!("must be finite, got [{}, {}]", v[0], v[1]),
        ));
    }
    bounded(field, &v)
}

/// Every value within [`crate::limits::MAX_COORDINATE`].
fn bounded(field: &str, v: &[f64]) -> Result<(), ModelError> {
    v.iter()
        .try_for_each(|x| check_coordinate(*x))
        .map_err(|m| err(field, m))
}

fn positive2(field: &str, v: [f64; 2]) -> Result<(), ModelError> {
    finite2(field, v)?;
    if v.iter().all(|x| *x > 0.0) {
        Ok(())
    } else {
        Err(err(
            field,
            format!("must be positive, got [{}, {}]", v[0], v[1]),
        ))
    }
}

fn check_box(prefix: &str, b: &RoundedBox) -> Result<(), ModelError> {
    finite2(&format!("{prefix}.center"), b.center)?;
    positive2(&format!("{prefix}.size"), b.size)?;
    let r = b.radius;
    let max = b.size[0].min(b.size[1]) / 2.0;
    if !r.is_finite() || r < 0.0 || r > max {
        return Err(err(
            format!("{prefix}.radius"),
            format!(
                "must be finite, at least 0 and at most half the smaller size ({max}), got {r}"
            ),
        ));
    }
    if !b.angle.is_finite() {
        return Err(err(
            format!("{prefix}.angle"),
            format!("must be finite, got {}", b.angle),
        ));
    }
    Ok(())
}

fn check_color(field: &str, c: [f64; 3]) -> Result<(), ModelError> {
    if c.iter().all(|x| x.is_finite() && (0.0..=1.0).contains(x)) {
        Ok(())
    } else {
        Err(err(
            field,
            format!("components must lie in [0, 1], got {c:?}"),
        ))
    }
}

impl Puzzle {
    /// How people call an obstacle of this puzzle: `wall 'w1'`, `object 'cube'`, or the
    /// workspace limits. An index out of range is named as such, never a panic.
    pub fn obstacle_name(&self, o: Obstacle) -> String {
        let name = |v: Option<&str>| v.unwrap_or("?").to_string();
        match o {
            Obstacle::Wall(i) => {
                format!(
                    "wall '{}'",
                    name(self.walls.get(i).map(|w| w.name.as_str()))
                )
            }
            Obstacle::Object(i) => format!(
                "object '{}'",
                name(self.objects.get(i).map(|o| o.name.as_str()))
            ),
            Obstacle::Limits => "the workspace limits".to_string(),
        }
    }

    /// Checks that the puzzle is plannable: numbers finite, sizes positive, names unique and
    /// non-empty, exactly one goal object, Hum subgoals naming existing objects, the agent start
    /// inside its limits, and nothing starting in collision (penetration beyond
    /// [`COLLISION_TOLERANCE`]). The first of [`Puzzle::problems`] is returned.
    pub fn validate(&self) -> Result<(), ModelError> {
        match self.problems().into_iter().next() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Every problem that keeps the puzzle from being planned, in the order of the checks: a
    /// field problem alone (the first found; the shapes may be meaningless while it stands),
    /// else the goal object, every Hum subgoal naming no object, and everything that starts in
    /// collision (each overlapping pair of objects once). Empty for a plannable puzzle.
    pub fn problems(&self) -> Vec<ModelError> {
        if let Err(e) = self.check_fields() {
            return vec![e];
        }
        let mut out = Vec::new();
        match self.objects.iter().filter(|o| o.goal).count() {
            1 => {}
            0 => out.push(model_err(
                ProblemKind::GoalObject,
                None,
                "objects",
                "no goal object: mark exactly one object with goal = true",
            )),
            n => out.push(model_err(
                ProblemKind::GoalObject,
                None,
                "objects",
                format!("{n} goal objects: exactly one is allowed"),
            )),
        }
        for (i, h) in self.hum_subgoals.iter().enumerate() {
            if let Some(name) = &h.object
                && self.object_index(name).is_none()
            {
                out.push(model_err(
                    ProblemKind::HumObject,
                    Some(Subject::Hum(i)),
                    format!("hum[{i}].object"),
                    format!("no object named '{name}'"),
                ));
            }
        }
        self.outside_workspace(&mut out);
        self.start_collisions(&mut out);
        out
    }

    /// The goal object and the goal region where they lie wholly beyond reach, added to `out`:
    /// then the puzzle cannot be solved. The agent's disk covers the limits grown by its
    /// radius, and the goal object must overlap that to be picked; the goal object's center
    /// reaches the limits grown by the radius and the object's circumradius. (Walls and other
    /// objects beyond reach are only warned about: see [`Puzzle::advice`].)
    fn outside_workspace(&self, out: &mut Vec<ModelError>) {
        let Some(g) = self.goal_object() else {
            return;
        };
        let o = &self.objects[g];
        let limits = format!("{:?}", self.agent.limits);
        if self.beyond_reach(o.shape.aabb(), self.agent.radius) {
            out.push(model_err(
                ProblemKind::Workspace,
                Some(Subject::Object(g)),
                format!("objects[{g}].center"),
                format!(
                    "the goal object '{}' lies wholly outside the agent's reach (agent.limits {limits} grown by the radius): it can never be picked",
                    o.name
                ),
            ));
        }
        let s = o.shape.size;
        if self.beyond_reach(self.goal.aabb(), self.agent.radius + s[0].hypot(s[1]) / 2.0) {
            out.push(model_err(
                ProblemKind::Workspace,
                Some(Subject::Goal),
                "goal.center",
                format!(
                    "the goal region lies wholly outside where the goal object's center can be carried (agent.limits {limits} grown by the radius and the object's circumradius)"
                ),
            ));
        }
    }

    /// Whether the box `b` (`[x_min, x_max, y_min, y_max]`) misses the agent's limits grown
    /// by `by` meters on every side.
    pub(crate) fn beyond_reach(&self, b: [f64; 4], by: f64) -> bool {
        let [x0, x1, y0, y1] = self.agent.limits;
        b[1] < x0 - by || b[0] > x1 + by || b[3] < y0 - by || b[2] > y1 + by
    }

    /// The field checks, in order; the first failure.
    fn check_fields(&self) -> Result<(), ModelError> {
        let a = &self.agent;
        if !a.radius.is_finite() || a.radius <= 0.0 {
            return Err(err(
                "agent.radius",
                format!("must be finite and positive, got {}", a.radius),
            ));
        }
        bounded("agent.radius", &[a.radius])?;
        finite2("agent.start", a.start)?;
        let [x0, x1, y0, y1] = a.limits;
        if !a.limits.iter().all(|v| v.is_finite()) || x0 > x1 || y0 > y1 {
            return Err(err(
                "agent.limits",
                format!(
                    "must be finite [x_min, x_max, y_min, y_max] with min <= max, got {:?}",
                    a.limits
                ),
            ));
        }
        bounded("agent.limits", &a.limits)?;
        let shapes = self.walls.len() + self.objects.len();
        if shapes > MAX_SHAPES {
            return Err(err(
                "objects",
                format!("{shapes} walls and objects, more than the {MAX_SHAPES} accepted"),
            ));
        }
        if self.hum_subgoals.len() > MAX_HUM_SUBGOALS {
            return Err(err(
                "hum",
                format!(
                    "{} Hum subgoals, more than the {MAX_HUM_SUBGOALS} accepted",
                    self.hum_subgoals.len()
                ),
            ));
        }
        if !a.within_limits(a.start) {
            return Err(err("agent.start", "lies outside agent.limits"));
        }
        finite2("goal.center", self.goal.center)?;
        positive2("goal.size", self.goal.size)?;
        if !self.goal.angle.is_finite() {
            return Err(err("goal.angle", "must be finite"));
        }

        let mut names = HashSet::new();
        for (i, w) in self.walls.iter().enumerate() {
            let f = format!("walls[{i}]");
            check_name(&f, &w.name, &mut names)?;
            check_box(&f, &w.shape)?;
            check_color(&format!("{f}.color"), w.color)?;
        }
        for (i, o) in self.objects.iter().enumerate() {
            let f = format!("objects[{i}]");
            check_name(&f, &o.name, &mut names)?;
            check_box(&f, &o.shape)?;
            check_color(&format!("{f}.color"), o.color)?;
        }
        for (i, h) in self.hum_subgoals.iter().enumerate() {
            finite2(&format!("hum[{i}].position"), h.position)?;
            if let Some(g) = h.grasp {
                finite2(&format!("hum[{i}].grasp"), g)?;
            }
        }
        Ok(())
    }

    /// Everything that starts in collision, added to `out`.
    fn start_collisions(&self, out: &mut Vec<ModelError>) {
        let world = World::new(self);
        let objects: Vec<Vec2> = self
            .objects
            .iter()
            .map(|o| Vec2::from(o.shape.center))
            .collect();
        if let Some(hit) = world.collision(&objects, Mover::Free, Vec2::from(self.agent.start)) {
            out.push(model_err(
                ProblemKind::Collision,
                Some(Subject::Agent),
                "agent.start",
                format!(
                    "the agent starts in collision with {} (penetration beyond {COLLISION_TOLERANCE} m)",
                    self.obstacle_name(hit)
                ),
            ));
        }
        for i in 0..self.objects.len() {
            let Some(hit) = world.object_collision(&objects, i) else {
                continue;
            };
            // Each overlapping pair of objects once: the earlier object reported it.
            if matches!(hit, Obstacle::Object(j) if j < i && world.object_collision(&objects, j) == Some(Obstacle::Object(i)))
            {
                continue;
            }
            out.push(model_err(
                ProblemKind::Collision,
                Some(Subject::Object(i)),
                format!("objects[{i}].center"),
                format!(
                    "object '{}' starts in collision with {} (penetration beyond {COLLISION_TOLERANCE} m)",
                    self.objects[i].name,
                    self.obstacle_name(hit)
                ),
            ));
        }
    }
}

fn check_name<'a>(
    field: &str,
    name: &'a str,
    seen: &mut HashSet<&'a str>,
) -> Result<(), ModelError> {
    if name.trim().is_empty() {
        return Err(err(format!("{field}.name"), "must not be empty"));
    }
    if !seen.insert(name) {
        return Err(err(
            format!("{field}.name"),
            format!("the name '{name}' is used twice"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn four_blocks() -> Puzzle {
        crate::puzzle::load("puzzles/four-blocks.toml".as_ref())
            .expect("loads")
            .puzzle
    }

    #[test]
    fn a_plannable_puzzle_has_no_problems() {
        let p = four_blocks();
        assert!(p.problems().is_empty());
        assert_eq!(p.validate(), Ok(()));
    }

    #[test]
    fn a_field_problem_is_reported_alone_with_its_subject() {
        let mut p = four_blocks();
        p.walls[2].shape.size[0] = -1.0;
        p.agent.start = p.objects[0].shape.center;
        let all = p.problems();
        assert_eq!(all.len(), 1, "{all:?}");
        assert_eq!(all[0].kind, ProblemKind::Field);
        assert_eq!(all[0].subject, Some(Subject::Wall(2)));
        assert_eq!(all[0].field, "walls[2].size");
        assert_eq!(p.validate(), Err(all[0].clone()));
    }

    #[test]
    fn model_problems_are_all_reported_each_pair_once() {
        let mut p = four_blocks();
        p.agent.start = p.objects[0].shape.center;
        p.objects[2].shape.center = p.objects[1].shape.center;
        for o in &mut p.objects {
            o.goal = false;
        }
        p.hum_subgoals.push(crate::puzzle::HumSubgoal {
            position: [0.0, 0.0],
            object: Some("nothing".into()),
            grasp: None,
        });
        let all = p.problems();
        let kinds: Vec<(ProblemKind, Option<Subject>)> =
            all.iter().map(|e| (e.kind, e.subject)).collect();
        let hum = p.hum_subgoals.len() - 1;
        assert_eq!(
            kinds,
            [
                (ProblemKind::GoalObject, None),
                (ProblemKind::HumObject, Some(Subject::Hum(hum))),
                (ProblemKind::Collision, Some(Subject::Agent)),
                (ProblemKind::Collision, Some(Subject::Object(1))),
            ],
            "{all:?}"
        );
        // The first problem is what `validate` reports.
        assert_eq!(p.validate(), Err(all[0].clone()));
        let other = format!("object '{}'", p.objects[2].name);
        assert!(all[3].message.contains(&other), "{all:?}");
    }

    #[test]
    fn obstacle_names_never_panic() {
        let p = four_blocks();
        assert_eq!(p.obstacle_name(Obstacle::Wall(99)), "wall '?'");
        assert_eq!(p.obstacle_name(Obstacle::Limits), "the workspace limits");
    }
}
