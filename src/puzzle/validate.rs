//! Semantic checks of a puzzle: what makes a model plannable.

use std::collections::HashSet;

use super::model::{Puzzle, RoundedBox};
use crate::geometry::{COLLISION_TOLERANCE, Obstacle, Vec2, World};

/// A puzzle that is not plannable, and the field at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field}: {message}")]
pub struct ModelError {
    /// Path of the offending field, in the TOML format's terms, e.g. `walls[2].size`.
    pub field: String,
    pub message: String,
}

fn err(field: impl Into<String>, message: impl Into<String>) -> ModelError {
    ModelError {
        field: field.into(),
        message: message.into(),
    }
}

fn finite2(field: &str, v: [f64; 2]) -> Result<(), ModelError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(err(
            field,
            format!("must be finite, got [{}, {}]", v[0], v[1]),
        ))
    }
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

fn obstacle_name(p: &Puzzle, o: Obstacle) -> String {
    match o {
        Obstacle::Wall(i) => format!("wall '{}'", p.walls[i].name),
        Obstacle::Object(i) => format!("object '{}'", p.objects[i].name),
        Obstacle::Limits => "the workspace limits".to_string(),
    }
}

impl Puzzle {
    /// Checks that the puzzle is plannable: numbers finite, sizes positive, names unique and
    /// non-empty, exactly one goal object, Hum subgoals naming existing objects, the agent start
    /// inside its limits, and nothing starting in collision (penetration beyond
    /// [`COLLISION_TOLERANCE`]). The first problem found is returned.
    pub fn validate(&self) -> Result<(), ModelError> {
        let a = &self.agent;
        if !a.radius.is_finite() || a.radius <= 0.0 {
            return Err(err(
                "agent.radius",
                format!("must be finite and positive, got {}", a.radius),
            ));
        }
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
        match self.objects.iter().filter(|o| o.goal).count() {
            1 => {}
            0 => {
                return Err(err(
                    "objects",
                    "no goal object: mark exactly one object with goal = true",
                ));
            }
            n => {
                return Err(err(
                    "objects",
                    format!("{n} goal objects: exactly one is allowed"),
                ));
            }
        }
        for (i, h) in self.hum_subgoals.iter().enumerate() {
            finite2(&format!("hum[{i}].position"), h.position)?;
            if let Some(name) = &h.object
                && self.object_index(name).is_none()
            {
                return Err(err(
                    format!("hum[{i}].object"),
                    format!("no object named '{name}'"),
                ));
            }
        }
        self.check_start_collisions()
    }

    fn check_start_collisions(&self) -> Result<(), ModelError> {
        let world = World::new(self);
        let objects: Vec<Vec2> = self
            .objects
            .iter()
            .map(|o| Vec2::from(o.shape.center))
            .collect();
        if let Some(hit) = world.collision(
            &objects,
            crate::geometry::Mover::Free,
            Vec2::from(self.agent.start),
        ) {
            return Err(err(
                "agent.start",
                format!(
                    "the agent starts in collision with {} (penetration beyond {COLLISION_TOLERANCE} m)",
                    obstacle_name(self, hit)
                ),
            ));
        }
        for i in 0..self.objects.len() {
            if let Some(hit) = world.object_collision(&objects, i) {
                return Err(err(
                    format!("objects[{i}].center"),
                    format!(
                        "object '{}' starts in collision with {} (penetration beyond {COLLISION_TOLERANCE} m)",
                        self.objects[i].name,
                        obstacle_name(self, hit)
                    ),
                ));
            }
        }
        Ok(())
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
