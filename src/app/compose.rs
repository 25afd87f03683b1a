//! What the canvas shows: the puzzle under edit; or a search configuration with its overlays
//! (candidates, density, failed subproblems, tree edges); or the plan being played back.

use super::{EditorApp, Labels};
use crate::render::{Instance, scene};

impl EditorApp {
    /// The shapes the canvas draws now, whether editing is possible, and the text labels.
    pub(super) fn scene_shapes(&self) -> (Vec<Instance>, bool, Labels) {
        let p = self.edit.doc.puzzle();
        let m = 1.0 / self.edit.canvas.view.px_per_m;
        if let Some(d) = self
            .edit
            .demo
            .as_ref()
            .filter(|_| self.edit.demonstrating())
        {
            let trace: Vec<[f64; 2]> = d
                .demo
                .plan()
                .segments
                .iter()
                .flat_map(|s| s.path().iter().copied())
                .collect();
            let path = scene::path(&trace, scene::PLAN_PATH, 2.0, m);
            let pose = d.demo.pose();
            let mut labels = scene::labels(p, Some(&pose));
            labels.extend(
                d.demo
                    .hum_subgoals(d.every_object)
                    .iter()
                    .enumerate()
                    // Below the place, clear of the object's name at its center.
                    .map(|(i, h)| {
                        let at = [h.position[0], h.position[1] - 16.0 * m];
                        (at, format!("H{}", i + 1))
                    }),
            );
            return (scene::puzzle_over(p, Some(&pose), m, path), false, labels);
        }
        if let Some(pb) = self.session.playback.as_ref().filter(|pb| pb.active) {
            let (pose, trace) = pb.pose();
            let path = scene::path(&trace, scene::PLAN_PATH, 3.0, m);
            let labels = scene::labels(p, Some(&pose));
            return (scene::puzzle_over(p, Some(&pose), m, path), false, labels);
        }
        let session = &self.session;
        let stepper = session.stepper.as_ref().filter(|_| session.current(p));
        let Some(st) = stepper else {
            return (scene::puzzle(p, None, m), true, scene::labels(p, None));
        };
        let shown = session.view_node.filter(|n| *n < st.nodes.len());
        let focus = shown.or(st.last_selected).filter(|n| *n < st.nodes.len());
        let mut under = Vec::new();
        let mut over = Vec::new();
        if let Some(n) = focus {
            for pr in &st.proposals[n] {
                if session.overlays.density
                    && let Some(d) = &pr.density
                {
                    under.extend(scene::density(d));
                }
                let pts = scene::points;
                if session.overlays.raw {
                    over.extend(scene::dots(&pts(&pr.raw), scene::RAW_CANDIDATE, 2.5, m));
                }
                if session.overlays.kept {
                    over.extend(scene::dots(&pts(&pr.kept), scene::KEPT_CANDIDATE, 4.0, m));
                }
            }
            if session.overlays.failed {
                let f: Vec<[f64; 2]> = st.failures[n].iter().map(|f| [f.z.x, f.z.y]).collect();
                over.extend(scene::dots(&f, scene::FAILED, 3.5, m));
            }
        }
        if session.overlays.edges {
            for node in &st.nodes {
                if let Some((_, step)) = &node.parent {
                    let c = scene::points(&step.carry);
                    under.extend(scene::path(&c, scene::TREE_EDGE, 1.5, m));
                }
            }
            // The way to the configuration shown, bold.
            let mut at = focus;
            while let Some(n) = at {
                match &st.nodes[n].parent {
                    Some((parent, step)) => {
                        let a = scene::points(&step.approach);
                        let c = scene::points(&step.carry);
                        over.extend(scene::path(&a, scene::APPROACH_PATH, 2.0, m));
                        over.extend(scene::path(&c, scene::CARRY_PATH, 3.0, m));
                        at = Some(*parent);
                    }
                    None => at = None,
                }
            }
        }
        let pose = shown.map(|n| crate::state::Pose::from(st.nodes[n].state.clone()));
        let mut s = scene::puzzle_over(p, pose.as_ref(), m, under);
        s.extend(over);
        let mut labels: Labels = scene::labels(p, pose.as_ref());
        if let Some(n) = shown {
            let a = st.nodes[n].state.agent;
            labels.push(([a.x, a.y], format!("x{n}")));
        }
        (s, shown.is_none(), labels)
    }
}
