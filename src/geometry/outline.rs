//! The outline of a convex rounded polygon as segments and arcs, each parametrised on [0, 1]
//! with a Lipschitz bound: for sampling a boundary and for certified searches along it.

use std::f64::consts::TAU;

use super::Vec2;

/// A piece of an outline, parametrised on [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Piece {
    Segment(Vec2, Vec2),
    /// Counter-clockwise from angle `from` through `sweep` radians.
    Arc {
        center: Vec2,
        radius: f64,
        from: f64,
        sweep: f64,
    },
}

impl Piece {
    /// The point at parameter `t` in [0, 1].
    pub fn at(&self, t: f64) -> Vec2 {
        match *self {
            Piece::Segment(a, b) => a + (b - a) * t,
            Piece::Arc {
                center,
                radius,
                from,
                sweep,
            } => {
                let (s, c) = (from + sweep * t).sin_cos();
                center + Vec2::new(c, s) * radius
            }
        }
    }

    /// A bound on |at(t) - at(t')| / |t - t'|.
    pub fn lipschitz(&self) -> f64 {
        match *self {
            Piece::Segment(a, b) => (b - a).length(),
            Piece::Arc { radius, sweep, .. } => radius * sweep,
        }
    }
}

/// The boundary of the convex core `core` (counter-clockwise vertices: one for a disk, two for
/// a stadium) inflated by `r` meters: a segment along each edge, an arc at each vertex, in order
/// counter-clockwise. For an object's core and `r` its radius plus the agent's, the agent
/// centers that touch it (relative to the object's center).
pub fn rounded_outline(core: &[Vec2], r: f64) -> Vec<Piece> {
    let mut normals = Vec::new();
    for i in 0..core.len() {
        let e = core[(i + 1) % core.len()] - core[i];
        if e.length() > 1e-12 {
            normals.push((i, Vec2::new(e.y, -e.x) / e.length()));
        }
    }
    if normals.is_empty() {
        let center = core.first().copied().unwrap_or(Vec2::ZERO);
        return vec![Piece::Arc {
            center,
            radius: r,
            from: 0.0,
            sweep: TAU,
        }];
    }
    let mut out = Vec::new();
    for k in 0..normals.len() {
        let (i, n) = normals[k];
        let (a, b) = (core[i], core[(i + 1) % core.len()]);
        out.push(Piece::Segment(a + n * r, b + n * r));
        let next = normals[(k + 1) % normals.len()].1;
        let mut sweep = n.perp_dot(next).atan2(n.dot(next));
        if sweep < 0.0 {
            sweep += TAU;
        }
        out.push(Piece::Arc {
            center: b,
            radius: r,
            from: n.y.atan2(n.x),
            sweep,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rounded_outline_of_a_box_is_its_rounded_outline() {
        let core = [
            Vec2::new(-0.1, -0.1),
            Vec2::new(0.1, -0.1),
            Vec2::new(0.1, 0.1),
            Vec2::new(-0.1, 0.1),
        ];
        let curve = rounded_outline(&core, 0.2);
        assert_eq!(curve.len(), 8);
        let total: f64 = curve.iter().map(Piece::lipschitz).sum();
        // Four sides of 0.2 and a full circle of radius 0.2.
        assert!((total - (0.8 + TAU * 0.2)).abs() < 1e-12, "{total}");
        // Every point is at distance 0.2 from the square.
        for piece in &curve {
            for k in 0..=10 {
                let p = piece.at(k as f64 / 10.0);
                let d = Vec2::new((p.x.abs() - 0.1).max(0.0), (p.y.abs() - 0.1).max(0.0));
                assert!((d.length() - 0.2).abs() < 1e-12, "{p:?}");
            }
        }
        assert_eq!(rounded_outline(&[Vec2::ZERO], 0.3).len(), 1);
    }
}
