//! The collision geometry against distances worked out by hand.

use subgoal::geometry::{COLLISION_TOLERANCE, Convex, Grasp, Mover, Obstacle, Vec2, World};
use subgoal::puzzle::{Agent, GoalRegion, Object, Puzzle, RoundedBox, Wall};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

fn rb(center: [f64; 2], size: [f64; 2], radius: f64) -> RoundedBox {
    RoundedBox::axis_aligned(center, size, radius)
}

#[test]
fn disk_to_rounded_box_face_corner_and_inside() {
    let b = Convex::rounded_box(&rb([0.0, 0.0], [1.0, 0.6], 0.1));
    let disk = Convex::disk(0.2);
    // Facing the +x face (x = 0.5) from x = 1.0: gap 0.5 - 0.2.
    let d = disk.distance(Vec2::new(1.0, 0.0), &b, Vec2::ZERO);
    assert!(close(d.distance, 0.3), "{d:?}");
    assert!((d.normal - Vec2::X).length() < 1e-9);
    // Diagonal from the rounded corner: core corner (0.4, 0.2), corner radius 0.1.
    let p = Vec2::new(0.4, 0.2) + Vec2::new(1.0, 1.0).normalize() * 0.5;
    assert!(close(
        disk.distance(p, &b, Vec2::ZERO).distance,
        0.5 - 0.1 - 0.2
    ));
    // Penetrating by 0.05 through the top face (y = 0.3).
    let d = disk.distance(Vec2::new(0.0, 0.45), &b, Vec2::ZERO);
    assert!(close(d.distance, -0.05), "{d:?}");
    assert!((d.normal - Vec2::Y).length() < 1e-9);
    // Center deep inside the box core.
    assert!(close(
        disk.distance(Vec2::new(0.1, 0.1), &b, Vec2::ZERO).distance,
        -(0.1 + 0.1 + 0.2)
    ));
}

#[test]
fn box_to_box_apart_and_overlapping() {
    let a = Convex::rounded_box(&rb([0.0, 0.0], [0.3, 0.3], 0.02));
    let b = Convex::rounded_box(&rb([0.0, 0.0], [1.0, 0.2], 0.0));
    // Side by side along x: faces at 0.15 and 0.5 from their centers.
    assert!(close(
        a.distance(Vec2::ZERO, &b, Vec2::new(1.0, 0.0)).distance,
        1.0 - 0.15 - 0.5
    ));
    // Overlapping by 0.03 along y: |dy| = 0.15 + 0.1 - 0.03.
    assert!(close(
        a.distance(Vec2::ZERO, &b, Vec2::new(0.0, 0.22)).distance,
        -0.03
    ));
    // Rotated by 90 degrees, the long box is tall: face at 0.1 along x.
    let mut tall = rb([0.0, 0.0], [1.0, 0.2], 0.0);
    tall.angle = std::f64::consts::FRAC_PI_2;
    let t = Convex::rounded_box(&tall);
    assert!(close(
        a.distance(Vec2::ZERO, &t, Vec2::new(0.5, 0.0)).distance,
        0.5 - 0.15 - 0.1
    ));
}

fn corridor() -> Puzzle {
    // Two walls leave a gap exactly as wide as the agent (0.4) between y = -0.2 and y = 0.2.
    let wall = |name: &str, y: f64| Wall {
        name: name.into(),
        shape: rb([0.0, y], [0.2, 1.0], 0.0),
        color: [0.5; 3],
    };
    Puzzle {
        name: "corridor".into(),
        description: String::new(),
        agent: Agent {
            radius: 0.2,
            start: [-1.0, 0.0],
            limits: [-2.0, 2.0, -2.0, 2.0],
        },
        goal: GoalRegion {
            center: [1.5, 1.5],
            size: [0.3, 0.3],
            angle: 0.0,
        },
        walls: vec![wall("low", -0.7), wall("high", 0.7)],
        objects: vec![Object {
            name: "cube".into(),
            shape: rb([1.0, -1.0], [0.3, 0.3], 0.02),
            color: [0.0, 0.0, 1.0],
            goal: true,
        }],
        hum_subgoals: vec![],
    }
}

#[test]
fn agent_passes_a_gap_exactly_its_width_but_not_off_center() {
    let p = corridor();
    let w = World::new(&p);
    let objs = [Vec2::new(1.0, -1.0)];
    assert_eq!(w.collision(&objs, Mover::Free, Vec2::new(0.0, 0.0)), None);
    assert!(
        w.sweep_penetration(
            &objs,
            Mover::Free,
            Vec2::new(-1.0, 0.0),
            Vec2::new(1.0, 0.0)
        )
        .is_none()
    );
    // 0.5 mm off center penetrates the lower wall beyond the tolerance.
    assert_eq!(
        w.collision(&objs, Mover::Free, Vec2::new(0.0, -0.0005)),
        Some(Obstacle::Wall(0))
    );
    let hit = w
        .sweep_penetration(
            &objs,
            Mover::Free,
            Vec2::new(-1.0, -0.0005),
            Vec2::new(1.0, -0.0005),
        )
        .expect("must hit");
    assert_eq!(hit.obstacle, Obstacle::Wall(0));
    assert!((hit.distance + 0.0005).abs() < 1e-6, "{hit:?}");
    // Within the tolerance still counts as touching.
    assert_eq!(
        w.collision(
            &objs,
            Mover::Free,
            Vec2::new(0.0, 0.5 * COLLISION_TOLERANCE)
        ),
        None
    );
}

#[test]
fn sweep_finds_a_corner_cut_between_far_apart_vertices() {
    let p = corridor();
    let w = World::new(&p);
    let objs = [Vec2::new(1.0, -1.0)];
    // A diagonal line passing the upper wall's top-right corner (0.1, 1.2) at 0.1995 m: the
    // agent (radius 0.2) cuts the corner by 0.5 mm, midway between vertices 1.6 m apart that
    // are both free.
    let corner = Vec2::new(0.1, 1.2);
    let dir = Vec2::new(1.0, -1.0).normalize();
    let n = Vec2::new(1.0, 1.0).normalize();
    let a = corner + n * 0.1995 - dir * 0.8;
    let b = corner + n * 0.1995 + dir * 0.8;
    assert_eq!(w.collision(&objs, Mover::Free, a), None);
    assert_eq!(w.collision(&objs, Mover::Free, b), None);
    let hit = w
        .sweep_penetration(&objs, Mover::Free, a, b)
        .expect("the corner is cut");
    assert_eq!(hit.obstacle, Obstacle::Wall(1));
    assert!((hit.distance + 0.0005).abs() < 1e-6, "{hit:?}");
    assert!((hit.at - (corner + n * 0.1995)).length() < 1e-4, "{hit:?}");
    // Moved out by a millimeter, the same sweep is free.
    let (a2, b2) = (a + n * 0.001, b + n * 0.001);
    assert!(w.sweep_penetration(&objs, Mover::Free, a2, b2).is_none());
}

#[test]
fn carried_object_is_part_of_the_mover() {
    let p = corridor();
    let w = World::new(&p);
    let cube_at = Vec2::new(-0.55, 0.0);
    let objs = [cube_at];
    let agent = Vec2::new(-0.9, 0.0);
    assert!(w.touches(agent, 0, cube_at));
    let grasp = Mover::Carry(Grasp {
        object: 0,
        offset: cube_at - agent,
    });
    // Cube ahead, level with the agent: the 0.3 cube and the 0.4 agent both fit the gap.
    assert!(
        w.sweep_penetration(&objs, grasp, agent, Vec2::new(1.0, 0.0))
            .is_none()
    );
    // Cube carried above the agent (stacked across the gap): it hits the upper wall.
    let above = Mover::Carry(Grasp {
        object: 0,
        offset: Vec2::new(0.0, 0.35),
    });
    let hit = w
        .sweep_penetration(&objs, above, Vec2::new(-1.0, 0.0), Vec2::new(1.0, 0.0))
        .expect("hits");
    assert!(hit.carried_part);
    assert_eq!(hit.obstacle, Obstacle::Wall(1));
}

#[test]
fn line_of_sight_is_blocked_by_walls_and_objects_but_not_ignored_ones() {
    let p = corridor();
    let w = World::new(&p);
    let objs = [Vec2::new(0.0, -1.5)];
    assert!(w.line_of_sight(&objs, Vec2::new(-1.0, 0.0), Vec2::new(1.0, 0.0), &[]));
    assert!(!w.line_of_sight(&objs, Vec2::new(-1.0, 0.7), Vec2::new(1.0, 0.7), &[]));
    assert!(!w.line_of_sight(&objs, Vec2::new(-1.0, -1.5), Vec2::new(1.0, -1.5), &[]));
    assert!(w.line_of_sight(&objs, Vec2::new(-1.0, -1.5), Vec2::new(1.0, -1.5), &[0]));
    let c = w
        .clearance(&objs, Mover::Free, Vec2::new(-1.0, 0.0))
        .expect("has obstacles");
    // Nearest is the lower wall's corner (-0.1, -0.2).
    assert!(close(c.sd.distance, 0.85f64.sqrt() - 0.2), "{c:?}");
    assert_eq!(c.obstacle, Obstacle::Wall(0));
}

#[test]
fn point_distance_to_rotated_rounded_boxes_agrees_with_parry() {
    use parry2d_f64::math::Pose;
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
    for _ in 0..2000 {
        let size: [f64; 2] = [rng.random_range(0.05..1.5), rng.random_range(0.05..1.5)];
        let radius = rng.random_range(0.0..size[0].min(size[1]) / 2.0);
        let angle = rng.random_range(-4.0..4.0);
        let shape = Convex::rounded_box(&RoundedBox {
            center: [0.0, 0.0],
            size,
            radius,
            angle,
        });
        let at = Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
        let p = at + Vec2::new(rng.random_range(-1.2..1.2), rng.random_range(-1.2..1.2));
        let ours = shape.point_distance(at, p);
        let parry = shape.to_parry();
        let proj = parry.project_point(&Pose::new(at, angle), p, false);
        let len = (p - proj.point).length();
        let theirs = if proj.is_inside { -len } else { len };
        assert!(
            (ours.distance - theirs).abs() < 1e-7,
            "{size:?} r {radius} angle {angle}: ours {} parry {theirs}",
            ours.distance
        );
        // Moving along the normal changes the distance at unit rate.
        let step = shape.point_distance(at, p + ours.normal * 1e-6);
        assert!((step.distance - ours.distance - 1e-6).abs() < 1e-8 || ours.distance.abs() < 1e-6);
    }
}
