use proptest::prelude::*;

use super::*;
use crate::geometry::Obstacle;
use crate::motion::Polygon;

/// A C-obstacle: the rectangle of half sizes `h` turned by `angle` around `c`, inflated by
/// `radius`.
fn rect(c: Vec2, h: Vec2, angle: f64, radius: f64) -> CObstacle {
    let (s, co) = angle.sin_cos();
    let corners: Vec<Vec2> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .map(|&(u, v)| {
            let (x, y) = (u * h.x, v * h.y);
            c + Vec2::new(co * x - s * y, s * x + co * y)
        })
        .collect();
    CObstacle {
        core: Polygon::hull(&corners),
        radius,
        obstacle: Obstacle::Wall(0),
    }
}

fn square(c: Vec2, half: f64, angle: f64) -> Vec<Vec2> {
    let (s, co) = angle.sin_cos();
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .map(|&(u, v)| c + Vec2::new(co * u - s * v, s * u + co * v) * half)
        .collect()
}

fn shifted(obstacles: &[CObstacle]) -> Vec<Shifted<'_>> {
    Shifted::each(obstacles, Vec2::ZERO)
}

/// The two C-obstacles on either side of the line through `at` along `dir`, each inflated by
/// 0.05 m and `gap / 2` from the line (a strip of free width `gap`; negative: overlapping).
fn strip(at: Vec2, angle: f64, gap: f64) -> Vec<CObstacle> {
    let n = Vec2::new(-angle.sin(), angle.cos());
    let half = Vec2::new(3.0, 1.0);
    [1.0, -1.0]
        .iter()
        .map(|&side| rect(at + n * side * (1.05 + gap / 2.0), half, angle, 0.05))
        .collect()
}

#[test]
fn a_free_region_gives_its_corners_and_a_covered_one_nothing() {
    let region = square(Vec2::new(0.3, -0.2), 0.5, 0.4);
    assert_eq!(free_vertices(&region, &[], 1e-6).len(), 4);
    let cover = [rect(Vec2::new(0.3, -0.2), Vec2::splat(0.6), 0.0, 0.1)];
    assert!(free_vertices(&region, &shifted(&cover), 1e-6).is_empty());
}

#[test]
fn a_strip_exactly_as_wide_as_the_mover_has_vertices_on_its_center_line() {
    for (angle, offset) in [(17f64.to_radians(), 0.0137), (30f64.to_radians(), -0.2213)] {
        let at = Vec2::new(offset, offset / 2.0);
        let obstacles = strip(at, angle, 0.0);
        let region = square(Vec2::ZERO, 0.5, 0.1);
        let found = free_vertices(&region, &shifted(&obstacles), 1e-6);
        assert!(found.len() >= 2, "{angle}: {found:?}");
        let n = Vec2::new(-angle.sin(), angle.cos());
        for p in &found {
            assert!((p - at).dot(n).abs() < 2e-6, "{p:?} off the line");
        }
    }
}

#[test]
fn a_gap_narrower_than_the_mover_beyond_the_tolerance_has_none() {
    // Each side 2e-4 m into the line: beyond a shrink of 1e-4 m.
    let obstacles = strip(Vec2::new(0.05, 0.0), 0.3, -4e-4);
    let region = square(Vec2::ZERO, 0.5, 0.0);
    assert!(free_vertices(&region, &shifted(&obstacles), 1e-4).is_empty());
    // Within it, the strip reappears.
    let obstacles = strip(Vec2::new(0.05, 0.0), 0.3, -1e-4);
    assert!(!free_vertices(&region, &shifted(&obstacles), 1e-4).is_empty());
}

#[test]
fn a_pocket_exactly_the_movers_size_is_one_point() {
    // Three walls round the point (0.2, 0.1), each touching it: the free set is that point.
    let c = Vec2::new(0.2, 0.1);
    let obstacles = [
        rect(c + Vec2::new(-0.6, 0.0), Vec2::new(0.5, 1.0), 0.0, 0.1),
        rect(c + Vec2::new(0.6, 0.0), Vec2::new(0.5, 1.0), 0.0, 0.1),
        rect(c + Vec2::new(0.0, -0.6), Vec2::new(1.0, 0.5), 0.0, 0.1),
        rect(c + Vec2::new(0.0, 0.6), Vec2::new(1.0, 0.5), 0.0, 0.1),
    ];
    let region = square(Vec2::ZERO, 0.6, 0.2);
    let found = free_vertices(&region, &shifted(&obstacles), 1e-6);
    assert!(!found.is_empty());
    for p in found {
        assert!((p - c).length() < 1e-5, "{p:?}");
    }
}

#[test]
fn a_region_squeezed_to_a_segment_keeps_to_its_length() {
    // A region 1 m long and 0 wide along x, and two long bars crossing in an X at (2, 0):
    // their outlines cross on the x axis at about x 1.9 and 2.1, beyond the region's end
    // though on its line, and their bounds overlap the region's.
    let region = [
        Vec2::new(-0.5, 0.0),
        Vec2::new(0.5, 0.0),
        Vec2::new(0.5, 0.0),
        Vec2::new(-0.5, 0.0),
    ];
    let bars = [
        rect(Vec2::new(2.0, 0.0), Vec2::new(2.5, 0.02), 0.4, 0.02),
        rect(Vec2::new(2.0, 0.0), Vec2::new(2.5, 0.02), -0.4, 0.02),
    ];
    let found = free_vertices(&region, &shifted(&bars), 1e-6);
    assert!(!found.is_empty());
    assert!(found.iter().all(|p| p.x.abs() <= 0.5 + 1e-9), "{found:?}");
    // A point region is its own only candidate.
    let point = [Vec2::new(0.2, 0.1); 4];
    assert_eq!(
        free_vertices(&point, &[], 1e-6),
        vec![Vec2::new(0.2, 0.1); 4]
    );
}

#[test]
fn a_shifted_obstacle_is_where_its_shift_puts_it() {
    let o = [rect(Vec2::ZERO, Vec2::splat(0.1), 0.0, 0.05)];
    let at = Shifted {
        obstacle: &o[0],
        shift: Vec2::new(2.0, 0.0),
    };
    assert!(at.clearance(Vec2::new(2.0, 0.0)) < 0.0);
    assert!(at.clearance(Vec2::ZERO) > 1.0);
    let region = square(Vec2::new(2.0, 0.0), 0.1, 0.0);
    assert!(free_vertices(&region, &[at], 1e-6).is_empty());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Against a fine grid (which can only miss free points): where the grid finds a free
    /// point, there are vertices; every vertex is in the region and free within the shrink.
    #[test]
    fn vertices_exist_where_a_grid_finds_free_points(
        angle in 0.0..std::f64::consts::PI,
        boxes in proptest::collection::vec(
            ((-0.8..0.8f64, -0.8..0.8f64), (0.05..0.5f64, 0.05..0.5f64), 0.0..3.2f64, 0.0..0.2f64),
            1..6,
        ),
    ) {
        let region = square(Vec2::ZERO, 0.5, angle);
        let obstacles: Vec<CObstacle> = boxes
            .iter()
            .map(|&((x, y), (hx, hy), a, r)| rect(Vec2::new(x, y), Vec2::new(hx, hy), a, r))
            .collect();
        let s = shifted(&obstacles);
        let found = free_vertices(&region, &s, 1e-6);
        for &p in &found {
            prop_assert!(inside_convex(&region, p));
            prop_assert!(s.iter().all(|o| o.clearance(p) >= -1e-6 - 1e-9));
        }
        let n = 80;
        let (sn, cs) = angle.sin_cos();
        let grid_free = (0..=n).any(|i| {
            (0..=n).any(|j| {
                let (u, v) = (i as f64 / n as f64 - 0.5, j as f64 / n as f64 - 0.5);
                let p = Vec2::new(cs * u - sn * v, sn * u + cs * v);
                s.iter().all(|o| o.clearance(p) >= 0.0)
            })
        });
        prop_assert!(!grid_free || !found.is_empty(), "grid free, no vertex");
    }
}
