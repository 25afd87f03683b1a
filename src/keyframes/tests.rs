use super::*;
use crate::geometry::RoundedBox;
use crate::puzzle::{Puzzle, Wall};
use crate::task::Task;

/// `p` turned by `angle` radians about the origin, then moved by `offset`.
fn placed(p: [f64; 2], angle: f64, offset: [f64; 2]) -> [f64; 2] {
    let (s, c) = angle.sin_cos();
    [
        c * p[0] - s * p[1] + offset[0],
        s * p[0] + c * p[1] + offset[1],
    ]
}

/// `p` in the frame `placed` maps from: turned back by `angle` after moving back by `offset`.
fn local(p: Vec2, angle: f64, offset: [f64; 2]) -> Vec2 {
    let q = p - Vec2::from(offset);
    let (s, c) = angle.sin_cos();
    Vec2::new(c * q.x + s * q.y, -s * q.x + c * q.y)
}

/// Asserts that the agent, carrying with `k`'s grasp, is free at `k`'s pick and place.
fn assert_free(world: &World, state: &State, k: &Keyframes) {
    let m = Mover::Carry(k.grasp);
    for at in [k.pick, k.place] {
        assert!(
            world
                .penetration_beyond(&state.objects, m, at, STRICT)
                .is_none(),
            "{k:?}"
        );
    }
}

/// The free cube's arena with a corner of two corridors, turned by `angle` and moved by
/// `offset` (in its own frame): corridor A runs west, exactly as high as the cube (0.3 m,
/// y -0.25..0.05), so the agent (0.4 m) never fits in it; corridor B (x 0..0.5) leads down into
/// its east end from the north. The cube fills A's east end (center (0.35, -0.1)), touching the
/// end wall, and only an agent in B can touch it, from above, with its center at x 0.2..0.3.
fn corner(angle: f64, offset: [f64; 2]) -> Puzzle {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("puzzles/free-cube.toml");
    let mut p = crate::puzzle::load(&path).expect("loads").puzzle;
    let color = p.walls[0].color;
    for (name, center, size) in [
        ("end", [0.55, 0.4], [0.1, 1.6]),
        ("floor", [-0.2, -0.3], [1.6, 0.1]),
        ("block", [-0.5, 0.55], [1.0, 1.0]),
    ] {
        p.walls.push(Wall {
            name: name.into(),
            shape: RoundedBox {
                center: placed(center, angle, offset),
                size,
                radius: 0.0,
                angle,
            },
            color,
        });
    }
    let cube = &mut p.objects[0];
    cube.shape.center = placed([0.35, -0.1], angle, offset);
    cube.shape.angle = angle;
    p.agent.start = placed([0.25, 0.9], angle, offset);
    p
}

/// The keyframes for a region of `corner`, 0.2 m square, centered at `center` in its frame.
fn in_region(angle: f64, offset: [f64; 2], center: [f64; 2]) -> (Task, GoalRegion, Vec<Keyframes>) {
    let task = Task::new(corner(angle, offset));
    let region = GoalRegion {
        center: placed(center, angle, offset),
        size: [0.2, 0.2],
        angle,
    };
    let world = task.world();
    let state = task.start();
    let cube = task.goal_object();
    let prob = Problem::new(world, &state, cube, Place::InRegion(region));
    let found = exact::exact_keyframes(&prob, 4, 1, 2.0 * world.reach(cube), None);
    (task, region, found)
}

#[test]
fn a_region_whose_places_with_the_agent_are_one_point_gets_that_point() {
    for (angle, offset) in [
        (17f64.to_radians(), [0.0137, -0.2]),
        (30f64.to_radians(), [-0.2213, 0.1]),
    ] {
        // Moved west, the cube can be held only by an agent in B, which can push it at most
        // 0.1 m: from x 0.3 at the pick (touching the end wall) to x 0.2 at the place (touching
        // the block). The region reaches east to x 0.25: the places there (the cube at x 0.25,
        // y -0.1 or raised into B by up to 0.1), with that one grasp.
        let (task, region, found) = in_region(angle, offset, [0.15, -0.1]);
        assert!(!found.is_empty(), "angle {angle}: no keyframes");
        let (world, state) = (task.world(), task.start());
        for k in &found {
            let (z, p) = (
                local(k.object_at, angle, offset),
                local(k.pick, angle, offset),
            );
            assert!((z.x - 0.25).abs() < 1e-4, "{z:?}");
            assert!((-0.1 - 1e-4..=1e-4).contains(&z.y), "{z:?}");
            assert!((p - Vec2::new(0.3, 0.25)).length() < 1e-4, "{p:?}");
            assert!(region.contains(k.object_at.to_array()));
            assert_free(world, &state, k);
        }
        // A region 0.5 mm short of that place has none.
        let (_, _, found) = in_region(angle, offset, [0.1495, -0.1]);
        assert!(found.is_empty(), "{found:?}");
    }
}

#[test]
fn a_point_place_whose_grasps_are_one_point_gets_that_grasp() {
    for (angle, offset) in [
        (17f64.to_radians(), [0.0137, -0.2]),
        (30f64.to_radians(), [-0.2213, 0.1]),
    ] {
        // Pushed 0.1 m west, the cube is held only from B, by an agent at x 0.3 at the pick
        // (touching the end wall) and so at x 0.2 at the place (touching the block): one grasp.
        let task = Task::new(corner(angle, offset));
        let (world, state, cube) = (task.world(), task.start(), task.goal_object());
        let z = Vec2::from(placed([0.25, -0.1], angle, offset));
        let found = exact_point_keyframes(world, &state, cube, z, 4);
        assert!(!found.is_empty(), "angle {angle}: no keyframes");
        for k in &found {
            assert!(
                (local(k.pick, angle, offset) - Vec2::new(0.3, 0.25)).length() < 1e-4,
                "{k:?}"
            );
            assert!((k.object_at - z).length() < 1e-9);
            assert_free(world, &state, k);
        }
        // Half a millimetre further west, no grasp works.
        let z = Vec2::from(placed([0.2495, -0.1], angle, offset));
        let found = exact_point_keyframes(world, &state, cube, z, 4);
        assert!(found.is_empty(), "{found:?}");
    }
}
