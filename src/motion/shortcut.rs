//! Path shortcutting: replace runs of waypoints by straight, exactly checked segments.

use super::cspace::CSpace;
use crate::geometry::Vec2;

/// Greedy shortcut: from each kept waypoint, jump to the farthest later waypoint in straight
/// line of free motion. The result is free wherever the input was, and never longer.
pub fn shortcut(cs: &CSpace, path: &[Vec2]) -> Vec<Vec2> {
    let Some(&first) = path.first() else {
        return Vec::new();
    };
    let mut out = vec![first];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut next = i + 1;
        for j in (i + 2..path.len()).rev() {
            if cs.segment_free(path[i], path[j]) {
                next = j;
                break;
            }
        }
        out.push(path[next]);
        i = next;
    }
    out
}

/// Total length of a polyline, meters.
pub fn length(path: &[Vec2]) -> f64 {
    path.windows(2).map(|w| (w[1] - w[0]).length()).sum()
}
