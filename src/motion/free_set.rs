//! The free part of a convex polygon among C-obstacles, by its vertices: an explicit answer to
//! "where in this region does the mover fit", however thin the answer is.
//!
//! The free set F = R minus the interiors of the C-obstacles (convex polygons inflated by a
//! radius: their outlines are segments and arcs) is closed. Every bounded component of F has a
//! vertex: a corner of R, a point where an edge of R crosses an obstacle's outline, or a point
//! where two obstacles' outlines cross (a component bounded by a single convex outline would be
//! that outline's unbounded outside). So F is empty exactly when none of these candidates is in
//! F. Tangencies (a passage exactly as wide as the mover, a pocket exactly its size) are
//! crossings that rounding may miss, so the C-obstacles are first shrunk by a small `shrink`:
//! a free point then has a disk of radius `shrink` of free points around it, and the shrunk
//! outlines cross properly at its component's vertices. Those vertices are within `shrink` of
//! free in the unshrunk model.

use std::f64::consts::TAU;

use super::CObstacle;
use crate::geometry::{Piece, Vec2, rounded_outline};

/// Slack for rounding in the containment tests, meters.
const ROUNDING: f64 = 1e-9;

/// A C-obstacle translated by `shift` (meters): the positions where the mover, offset by
/// `-shift` from the point the set is about, overlaps an obstacle.
#[derive(Debug, Clone, Copy)]
pub struct Shifted<'a> {
    pub obstacle: &'a CObstacle,
    pub shift: Vec2,
}

impl<'a> Shifted<'a> {
    /// Every obstacle of `obstacles`, shifted by `shift`.
    pub fn each(obstacles: &'a [CObstacle], shift: Vec2) -> Vec<Self> {
        obstacles
            .iter()
            .map(|obstacle| Shifted { obstacle, shift })
            .collect()
    }

    /// Signed clearance of `p`: negative inside.
    pub fn clearance(&self, p: Vec2) -> f64 {
        self.obstacle.core.signed_distance(p - self.shift) - self.obstacle.radius
    }

    /// The outline pieces, shrunk by `shrink` (to the bare core when the radius is smaller).
    fn pieces(&self, shrink: f64) -> Vec<Piece> {
        let core: Vec<Vec2> = self
            .obstacle
            .core
            .vertices()
            .iter()
            .map(|&v| v + self.shift)
            .collect();
        rounded_outline(&core, (self.obstacle.radius - shrink).max(0.0))
    }
}

/// The vertices of the part of the convex polygon `region` (corners counter-clockwise, at least
/// three) outside every obstacle shrunk by `shrink` meters (see the module doc), each inside
/// `region` and with clearance at least `-(shrink + 1e-9)` from every unshrunk obstacle. Empty
/// exactly when no point of `region` is free (up to `shrink`). Obstacles whose inflated bounds
/// miss the region's bounds are skipped. Unordered, possibly with repeats.
pub fn free_vertices(region: &[Vec2], obstacles: &[Shifted], shrink: f64) -> Vec<Vec2> {
    if region.len() < 3 || region.iter().any(|v| !v.is_finite()) {
        return Vec::new();
    }
    let (lo, hi) = bounds_of(region);
    let near: Vec<&Shifted> = obstacles
        .iter()
        .filter(|o| {
            let (a, b) = o.obstacle.core.bounds();
            let r = Vec2::splat(o.obstacle.radius);
            let (a, b) = (a + o.shift - r, b + o.shift + r);
            a.x <= hi.x && a.y <= hi.y && b.x >= lo.x && b.y >= lo.y
        })
        .collect();
    // Curves: the region's edges (curve 0), then each obstacle's outline pieces.
    let mut curves: Vec<Vec<Piece>> = vec![
        (0..region.len())
            .map(|i| Piece::Segment(region[i], region[(i + 1) % region.len()]))
            .collect(),
    ];
    for o in &near {
        let pieces: Vec<Piece> = o
            .pieces(shrink)
            .into_iter()
            .filter(|p| overlaps(piece_bounds(p), (lo, hi)))
            .collect();
        curves.push(pieces);
    }
    let mut candidates: Vec<Vec2> = region.to_vec();
    for i in 0..curves.len() {
        for j in i + 1..curves.len() {
            for a in &curves[i] {
                let ba = piece_bounds(a);
                for b in &curves[j] {
                    if overlaps(ba, piece_bounds(b)) {
                        crossings(a, b, &mut candidates);
                    }
                }
            }
        }
    }
    let slack = shrink + ROUNDING;
    // The bounds too: for a region squeezed to a segment or a point, the edges alone do not
    // bound it along its length.
    let (blo, bhi) = (lo - Vec2::splat(ROUNDING), hi + Vec2::splat(ROUNDING));
    candidates.retain(|&p| {
        p.is_finite()
            && p.cmpge(blo).all()
            && p.cmple(bhi).all()
            && inside_convex(region, p)
            && near.iter().all(|o| o.clearance(p) >= -slack)
    });
    candidates
}

/// Points of the curve `curve` (pieces, e.g. the agent positions touching an object) outside
/// every obstacle shrunk by `shrink` meters: where it crosses their outlines (the ends of its
/// free arcs, exactly), in curve order, and apart from those, points about `spacing` meters apart
/// along it (none for a spacing of 0). Each has clearance at least `-(shrink + 1e-9)` from every
/// unshrunk obstacle.
pub fn free_curve_points(
    curve: &[Piece],
    obstacles: &[Shifted],
    shrink: f64,
    spacing: f64,
) -> (Vec<Vec2>, Vec<Vec2>) {
    let (lo, hi) = curve.iter().map(piece_bounds).fold(
        (Vec2::splat(f64::INFINITY), Vec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), (a, b)| (lo.min(a), hi.max(b)),
    );
    let near: Vec<(&Shifted, Vec<Piece>)> = obstacles
        .iter()
        .map(|o| (o, o.pieces(shrink)))
        .filter(|(_, pieces)| pieces.iter().any(|p| overlaps(piece_bounds(p), (lo, hi))))
        .collect();
    let mut crossed = Vec::new();
    for a in curve {
        let ba = piece_bounds(a);
        for (_, pieces) in &near {
            for b in pieces {
                if overlaps(ba, piece_bounds(b)) {
                    crossings(a, b, &mut crossed);
                }
            }
        }
    }
    let mut samples = Vec::new();
    if spacing > 0.0 {
        for a in curve {
            let n = (a.lipschitz() / spacing).ceil().clamp(1.0, 1e4) as usize;
            samples.extend((0..n).map(|k| a.at(k as f64 / n as f64)));
        }
    }
    let slack = shrink + ROUNDING;
    let free = |p: &Vec2| p.is_finite() && near.iter().all(|(o, _)| o.clearance(*p) >= -slack);
    crossed.retain(free);
    samples.retain(free);
    (crossed, samples)
}

/// Whether `p` is inside the counter-clockwise convex polygon `poly` (within rounding).
fn inside_convex(poly: &[Vec2], p: Vec2) -> bool {
    (0..poly.len()).all(|i| {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let e = b - a;
        e.perp_dot(p - a) >= -ROUNDING * e.length().max(1.0)
    })
}

fn bounds_of(points: &[Vec2]) -> (Vec2, Vec2) {
    points.iter().fold(
        (Vec2::splat(f64::INFINITY), Vec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    )
}

/// Bounds of a piece (of the whole circle, for an arc), grown by the rounding slack.
fn piece_bounds(p: &Piece) -> (Vec2, Vec2) {
    let (lo, hi) = match *p {
        Piece::Segment(a, b) => (a.min(b), a.max(b)),
        Piece::Arc { center, radius, .. } => {
            (center - Vec2::splat(radius), center + Vec2::splat(radius))
        }
    };
    (lo - Vec2::splat(ROUNDING), hi + Vec2::splat(ROUNDING))
}

fn overlaps(a: (Vec2, Vec2), b: (Vec2, Vec2)) -> bool {
    a.0.x <= b.1.x && a.0.y <= b.1.y && b.0.x <= a.1.x && b.0.y <= a.1.y
}

/// Whether the angle of `p` around an arc's `center` lies within its sweep.
fn on_arc(p: Vec2, center: Vec2, from: f64, sweep: f64) -> bool {
    if sweep >= TAU - 1e-12 {
        return true;
    }
    let d = p - center;
    let rel = (d.y.atan2(d.x) - from).rem_euclid(TAU);
    rel <= sweep + 1e-12 || rel >= TAU - 1e-12
}

/// The points where pieces `a` and `b` cross, appended to `out`.
fn crossings(a: &Piece, b: &Piece, out: &mut Vec<Vec2>) {
    match (*a, *b) {
        (Piece::Segment(p0, p1), Piece::Segment(q0, q1)) => {
            let (d, e) = (p1 - p0, q1 - q0);
            let den = d.perp_dot(e);
            if den.abs() <= 1e-300 {
                return;
            }
            let w = q0 - p0;
            let (s, t) = (w.perp_dot(e) / den, w.perp_dot(d) / den);
            let eps = 1e-12;
            if (-eps..=1.0 + eps).contains(&s) && (-eps..=1.0 + eps).contains(&t) {
                out.push(p0 + d * s.clamp(0.0, 1.0));
            }
        }
        (Piece::Segment(p0, p1), Piece::Arc { .. }) => segment_arc(p0, p1, b, out),
        (Piece::Arc { .. }, Piece::Segment(q0, q1)) => segment_arc(q0, q1, a, out),
        (
            Piece::Arc {
                center: c0,
                radius: r0,
                from: f0,
                sweep: s0,
            },
            Piece::Arc {
                center: c1,
                radius: r1,
                from: f1,
                sweep: s1,
            },
        ) => {
            let d = c1 - c0;
            let dist = d.length();
            if dist <= 1e-15 || dist > r0 + r1 || dist < (r0 - r1).abs() {
                return;
            }
            let along = (dist * dist + r0 * r0 - r1 * r1) / (2.0 * dist);
            let h = (r0 * r0 - along * along).max(0.0).sqrt();
            let u = d / dist;
            let m = c0 + u * along;
            for p in [m + u.perp() * h, m - u.perp() * h] {
                if on_arc(p, c0, f0, s0) && on_arc(p, c1, f1, s1) {
                    out.push(p);
                }
            }
        }
    }
}

fn segment_arc(p0: Vec2, p1: Vec2, arc: &Piece, out: &mut Vec<Vec2>) {
    let Piece::Arc {
        center,
        radius,
        from,
        sweep,
    } = *arc
    else {
        return;
    };
    let d = p1 - p0;
    let f = p0 - center;
    let a = d.dot(d);
    if a <= 1e-300 {
        return;
    }
    let b = 2.0 * f.dot(d);
    let c = f.dot(f) - radius * radius;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return;
    }
    let root = disc.sqrt();
    for t in [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)] {
        if (-1e-12..=1.0 + 1e-12).contains(&t) {
            let p = p0 + d * t.clamp(0.0, 1.0);
            if on_arc(p, center, from, sweep) {
                out.push(p);
            }
        }
    }
}

#[cfg(test)]
mod tests;
