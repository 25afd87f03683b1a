//! How far a configuration is from the goal when s(x) cannot tell: the tie-break of
//! `select_node` under Prio.
//!
//! s(x) has three levels of line of sight and distance, so in a puzzle where several movable
//! obstacles stand between the goal object and the goal, every configuration on the way to
//! clearing them scores the same, and the search spreads evenly over all of them. The goal
//! object's **route** orders them instead: the shortest path of the goal object alone among the
//! walls (no agent, no other object: the exact planner on
//! [`CSpace::object_among_walls`]) from where it lies to the goal region. A configuration ranks
//! by how many movable obstacles lie across that route (its **blockers**: fewer first). Among
//! configurations whose routes are both clear, the shorter route ranks first; while obstacles
//! block, moving the goal object nearer is no progress (it wedges the goal object against the
//! first blocker), so those tie and the older configuration goes first.
//!
//! The route's length, not the straight line: in a room whose one exit lies on its far side
//! from the goal, the straight line ranks the room's near corner first, and every expansion
//! there adds more configurations a little nearer still, tied with the rest by s(x) and
//! blockers, so the search stays in the corner. A puzzle with the goal object alone plans no
//! route and keeps the straight line: there the route's length was measured to cost the
//! benchmark's Maze 37 % more search time (a route of the object alone runs where no carry of
//! it fits) and nothing measured gained from it. It does not end plateaus: where the goal
//! object waits at the mouth of a passage it cannot yet be carried through, the search still
//! spends its expansions on the other objects' places (docs/planner.md gives the figures).
//!
//! The route depends only on where the goal object lies, so routes are cached by that
//! position; blockers are counted per configuration, exactly (each segment of the route against
//! the obstacle's C-obstacle for the goal object, with the model's tolerance). Where the goal
//! object has no route within the budget (or its place is not free of the walls alone), the
//! route is the straight segment to the goal region. A puzzle with no object but the goal
//! object never plans a route.

use std::collections::HashMap;

use crate::geometry::{COLLISION_TOLERANCE, Obstacle, Vec2};
use crate::motion::{self, CObstacle, CSpace, ExactConfig, ExactOutcome, Roadmap, exact_path_in};
use crate::state::State;
use crate::stop::Stop;
use crate::task::Task;

/// Tangents the exact planner may expand for one route before it falls back to the straight
/// segment: it bounds what one new position of the goal object can cost the search.
const ROUTE_EXPANSIONS: usize = 20_000;

/// The tie-break of one configuration (see the module doc and [`Progress::cmp_rank`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Movable obstacles across the goal object's route.
    pub blockers: u32,
    /// How far the goal object still has to go, meters: the length of its route (with no
    /// other object, the straight-line distance from its center to the goal region's center).
    pub to_go: f64,
}

impl Progress {
    /// How `self` ranks against `other` (`Less`: before): fewer blockers; with none on either
    /// route, the smaller `to_go`; else a tie.
    pub fn cmp_rank(&self, other: &Progress) -> std::cmp::Ordering {
        self.blockers
            .cmp(&other.blockers)
            .then(if self.blockers == 0 && other.blockers == 0 {
                self.to_go.total_cmp(&other.to_go)
            } else {
                std::cmp::Ordering::Equal
            })
    }
}

/// The cache key of a goal-object position: its exact bits.
fn key(p: Vec2) -> (u64, u64) {
    (p.x.to_bits(), p.y.to_bits())
}

/// One route of the goal object: its polyline, ending at the target, and its length (meters).
#[derive(Debug)]
struct Route {
    path: Vec<Vec2>,
    length: f64,
}

/// The goal object's routes among the walls, cached by its position.
#[derive(Debug)]
pub(super) struct Routes {
    cs: CSpace,
    map: Roadmap,
    /// The point of the goal region a route ends at: its center, or the free point of a 5 x 5
    /// grid over the region nearest the center when the center is not free.
    target: Vec2,
    cache: HashMap<(u64, u64), Route>,
    /// Every other object's C-obstacle for the goal object, with the object at the origin.
    obstacles: Vec<(usize, CObstacle)>,
}

impl Routes {
    /// The route planner of `task` (which has a goal object).
    pub fn new(task: &Task) -> Self {
        let cs = CSpace::object_among_walls(task.world(), task.goal_object(), COLLISION_TOLERANCE);
        let map = Roadmap::new(&cs);
        let g = task.goal();
        let center = Vec2::from(g.center);
        let (s, c) = g.angle.sin_cos();
        let mut grid: Vec<Vec2> = (0..25)
            .map(|k| {
                let (i, j) = ((k % 5) as f64 / 4.0 - 0.5, (k / 5) as f64 / 4.0 - 0.5);
                let (x, y) = (i * g.size[0], j * g.size[1]);
                center + Vec2::new(c * x - s * y, s * x + c * y)
            })
            .collect();
        grid.sort_by(|a, b| (*a - center).length().total_cmp(&(*b - center).length()));
        let target = grid
            .into_iter()
            .find(|p| map.point_free(*p))
            .unwrap_or(center);
        let world = task.world();
        let (g, moved) = (task.goal_object(), world.object_shape(task.goal_object()));
        let obstacles = (0..task.puzzle().objects.len())
            .filter(|&j| j != g)
            .map(|j| {
                let shape = world.object_shape(j);
                let o = CObstacle::of(moved, Vec2::ZERO, shape, Vec2::ZERO, Obstacle::Object(j));
                (j, o)
            })
            .collect();
        Self {
            cs,
            map,
            target,
            cache: HashMap::new(),
            obstacles,
        }
    }

    /// The goal object's route from `from` and its length, planned on first use. Not cut short by
    /// a stop, so that the cache holds only finished routes: [`ROUTE_EXPANSIONS`] bounds it.
    fn planned(&mut self, from: Vec2) -> &Route {
        let stop = Stop::never();
        let (cs, map, target) = (&self.cs, &self.map, self.target);
        self.cache.entry(key(from)).or_insert_with(|| {
            let cfg = ExactConfig {
                max_expansions: ROUTE_EXPANSIONS,
            };
            let path = match exact_path_in(map, cs, from, target, &cfg, &stop) {
                ExactOutcome::Found(path) => path,
                _ => vec![from, target],
            };
            let length = motion::length(&path);
            Route { path, length }
        })
    }

    /// The progress of configuration `x`.
    pub fn progress(&mut self, task: &Task, x: &State) -> Progress {
        let g = task.goal_object();
        if x.objects.len() < 2 {
            // Nothing can block: no route needed, and the straight line is the distance.
            let to_go = (x.objects[g] - Vec2::from(task.goal().center)).length();
            return Progress { blockers: 0, to_go };
        }
        self.planned(x.objects[g]);
        let Route {
            path: route,
            length,
        } = &self.cache[&key(x.objects[g])];
        // Each obstacle's C-obstacle is built once at the origin and the route shifted to it.
        let blockers = self
            .obstacles
            .iter()
            .filter(|(j, o)| {
                let at = x.objects[*j];
                let keep = o.radius - COLLISION_TOLERANCE;
                route
                    .windows(2)
                    .any(|w| !o.core.segment_at_least(w[0] - at, w[1] - at, keep))
            })
            .count() as u32;
        // The route's length: the way the goal object still has to go round the walls.
        Progress {
            blockers,
            to_go: *length,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::puzzle;

    fn three_rows() -> Task {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("puzzles/three-rows.toml");
        Task::new(puzzle::load(&path).expect("loads").puzzle)
    }

    fn index(task: &Task, name: &str) -> usize {
        let objects = &task.puzzle().objects;
        objects.iter().position(|o| o.name == name).expect("named")
    }

    #[test]
    fn every_plugged_gap_on_the_route_is_a_blocker_until_its_box_is_out() {
        let task = three_rows();
        let mut routes = Routes::new(&task);
        let mut x = task.start();
        assert_eq!(routes.progress(&task, &x).blockers, 3);
        // Out of its gap, beside the route: one fewer each time.
        let aside = [
            ("box1", Vec2::new(-1.2, -1.5)),
            ("box2", Vec2::new(-1.2, -0.4)),
            ("box3", Vec2::new(1.2, 0.75)),
        ];
        for (k, (name, at)) in aside.into_iter().enumerate() {
            x.objects[index(&task, name)] = at;
            assert_eq!(
                routes.progress(&task, &x).blockers,
                2 - k as u32,
                "{name} put aside"
            );
        }
        // Back across the route, in the middle of the second room.
        x.objects[index(&task, "box1")] = Vec2::new(0.0, -0.4);
        assert_eq!(routes.progress(&task, &x).blockers, 1);
    }

    #[test]
    fn the_route_goes_round_the_walls_so_a_box_beside_a_row_blocks_nothing() {
        let task = three_rows();
        let mut routes = Routes::new(&task);
        let mut x = task.start();
        // The goal object far to the east of the first gap: the straight line to the goal
        // crosses the east half of the first row, the route goes through the gap.
        let cube = task.goal_object();
        x.objects[cube] = Vec2::new(1.5, -1.6);
        for name in ["box1", "box2", "box3"] {
            x.objects[index(&task, name)] = Vec2::new(-1.6, -1.6);
        }
        // Just north of the east half of the first row, on the straight line only.
        x.objects[index(&task, "box1")] = Vec2::new(1.05, -0.6);
        let p = routes.progress(&task, &x);
        assert_eq!(p.blockers, 0, "{p:?}");
        let route = routes.planned(x.objects[cube]).path.clone();
        assert!(
            route.len() > 2,
            "the route bends through the gap: {route:?}"
        );
        // The distance to go is the route's, longer than the straight line.
        let along: f64 = route.windows(2).map(|w| (w[1] - w[0]).length()).sum();
        assert!(
            (p.to_go - along).abs() < 1e-12,
            "{} against {along}",
            p.to_go
        );
        let straight = (x.objects[cube] - Vec2::new(0.0, 1.65)).length();
        assert!(p.to_go > straight + 0.1, "{} against {straight}", p.to_go);
    }

    #[test]
    fn blocked_configurations_tie_and_clear_ones_rank_by_distance() {
        let p = |blockers, to_go| Progress { blockers, to_go };
        use std::cmp::Ordering::*;
        assert_eq!(p(1, 5.0).cmp_rank(&p(2, 1.0)), Less);
        assert_eq!(p(2, 5.0).cmp_rank(&p(2, 1.0)), Equal);
        assert_eq!(p(0, 1.0).cmp_rank(&p(0, 2.0)), Less);
        assert_eq!(p(0, 3.0).cmp_rank(&p(1, 0.5)), Less);
    }
}
