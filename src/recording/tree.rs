//! The search tree in a recording, logged twice:
//!
//! - `search/tree_layout/*`: the whole tree as a layered picture of its own (a 2D view): line
//!   segments for the solved subproblems, a point per configuration in the status colour, and
//!   under each configuration at most [`FOLD_LIMIT`] children (the path to the selected
//!   configuration and the solution are never folded), the others folded into one grey point
//!   labelled `+k`. The layout is stretched to about [`ASPECT`] wide per tall and the points
//!   and lines are sized in UI points, so that a tree of thousands stays legible at the
//!   default zoom.
//! - `search/tree`: a graph of the path from the root to the selected configuration, laid out
//!   as a snake of rows so that a long path fills the view, and the children of that
//!   configuration in rows beneath (the solution's path at the end).

use rerun::Color;
use rerun::components::Radius;

use super::fold::{Item, fold};
use super::{RecordError, Recorder, pal, tidy};

use crate::palette;
use crate::search::Node;

/// Children shown under one configuration in the layered tree before the rest are folded.
pub const FOLD_LIMIT: usize = 5;

/// Children of the focused configuration shown in the graph of its path.
pub const GRAPH_CHILDREN: usize = 24;

/// Width per height the layered tree is stretched to (the view's shape in the default layout).
pub const ASPECT: f32 = 1.2;

/// Positions for the focus graph: the first `path` items (the path from the root) in a snake
/// of rows about as many as its columns (left to right, then right to left, ...), and the rest
/// (the focus's children) in rows of the same width beneath. Graph-view units.
fn snake(path: usize, all: usize) -> Vec<[f32; 2]> {
    let cols = ((path.max(1) as f32).sqrt().ceil() as usize).max(4);
    let (dx, dy) = (180.0, 80.0);
    let rows = path.div_ceil(cols);
    (0..all)
        .map(|k| {
            if k < path {
                let (r, c) = (k / cols, k % cols);
                let c = if r % 2 == 0 { c } else { cols - 1 - c };
                [c as f32 * dx, r as f32 * dy]
            } else {
                let j = k - path;
                let (r, c) = (rows + j / cols, j % cols);
                [c as f32 * dx, r as f32 * dy + dy / 2.0]
            }
        })
        .collect()
}

impl Recorder {
    /// Whether each configuration lies on the path from the root to `to`.
    fn path_to(nodes: &[Node], to: Option<usize>) -> Vec<bool> {
        let mut on = vec![false; nodes.len()];
        let mut at = to;
        while let Some(i) = at {
            if i >= on.len() || on[i] {
                break;
            }
            on[i] = true;
            at = nodes[i].parent.as_ref().map(|p| p.0);
        }
        on
    }

    fn node_label(&self, i: usize, n: &Node) -> String {
        let f = self.failed.get(i).copied().unwrap_or(0);
        if f > 0 {
            format!("x{i} s={} v={} failed {f}", n.score, n.visits)
        } else {
            format!("x{i} s={} v={}", n.score, n.visits)
        }
    }

    fn node_color(n: &Node, on_solution: bool) -> Color {
        if on_solution {
            pal(palette::NODE_SOLUTION)
        } else if n.visits >= 2 {
            pal(palette::NODE_DONE)
        } else if n.visits == 1 {
            pal(palette::NODE_VISITED)
        } else {
            pal(palette::NODE_OPEN)
        }
    }

    /// The configuration the views focus on: the solution once found, else the last selected.
    fn focus(&self, nodes: &[Node]) -> Option<usize> {
        self.solution.or(self.selected).filter(|&i| i < nodes.len())
    }

    /// Logs the layered tree and the graph of the focused path.
    pub(super) fn tree(&self, nodes: &[Node]) -> Result<(), RecordError> {
        let solution = Self::path_to(nodes, self.solution);
        let focus = self.focus(nodes);
        self.layered_tree(nodes, &solution, focus)?;
        self.focus_graph(nodes, &solution, focus)
    }

    /// Points at `at` with their labels, shown or only on hover.
    fn labelled_points(
        &self,
        path: &str,
        at: Vec<[f32; 2]>,
        colors: Vec<Color>,
        radius_ui: f32,
        labels: Vec<String>,
        show: bool,
    ) -> Result<(), RecordError> {
        self.log(
            path,
            &rerun::Points2D::new(at)
                .with_colors(colors)
                .with_radii([Radius::new_ui_points(radius_ui)])
                .with_labels(labels)
                .with_show_labels(show),
        )
    }

    /// `solution`: whether each configuration is on the solution's path; `focus`: see
    /// [`Recorder::focus`].
    fn layered_tree(
        &self,
        nodes: &[Node],
        solution: &[bool],
        focus: Option<usize>,
    ) -> Result<(), RecordError> {
        let parent: Vec<Option<usize>> = nodes
            .iter()
            .map(|n| n.parent.as_ref().map(|p| p.0))
            .collect();
        let selected = Self::path_to(nodes, self.selected);
        let keep: Vec<bool> = solution
            .iter()
            .zip(&selected)
            .map(|(a, b)| *a || *b)
            .collect();
        let folded = fold(&parent, &keep, FOLD_LIMIT);
        let raw = tidy(&folded.parent, 1.0, 1.0);
        let width = raw.iter().map(|p| p[0]).fold(0.0f32, f32::max) + 1.0;
        let depth = raw.iter().map(|p| p[1]).fold(0.0f32, f32::max) + 1.0;
        // Stretch the shorter side so that the picture is about ASPECT wide per tall.
        let (sx, sy) = if width / depth > ASPECT {
            (1.0, width / (ASPECT * depth))
        } else {
            (ASPECT * depth / width, 1.0)
        };
        let pos: Vec<[f32; 2]> = raw.iter().map(|p| [p[0] * sx, p[1] * sy]).collect();
        let mut strips = Vec::new();
        let mut strip_colors = Vec::new();
        let mut strip_radii = Vec::new();
        for (i, p) in folded.parent.iter().enumerate() {
            let Some(p) = *p else { continue };
            let on = matches!(folded.items[i], Item::Node(c) if solution[c]);
            strips.push(vec![pos[p], pos[i]]);
            strip_colors.push(pal(if on {
                palette::NODE_SOLUTION
            } else {
                palette::NODE_DONE
            }));
            strip_radii.push(Radius::new_ui_points(if on { 1.5 } else { 0.5 }));
        }
        self.log(
            "search/tree_layout/edges",
            &rerun::LineStrips2D::new(strips)
                .with_colors(strip_colors)
                .with_radii(strip_radii),
        )?;
        let (mut pts, mut colors, mut labels) = (Vec::new(), Vec::new(), Vec::new());
        let (mut fold_pts, mut fold_labels) = (Vec::new(), Vec::new());
        let (mut mark_pts, mut mark_labels) = (Vec::new(), Vec::new());
        for (k, item) in folded.items.iter().enumerate() {
            match *item {
                Item::Node(i) => {
                    let n = &nodes[i];
                    pts.push(pos[k]);
                    colors.push(Self::node_color(n, solution[i]));
                    labels.push(self.node_label(i, n));
                    if i == 0 || Some(i) == focus {
                        mark_pts.push(pos[k]);
                        mark_labels.push(format!("x{i}"));
                    }
                }
                Item::Fold { children, total } => {
                    fold_pts.push(pos[k]);
                    fold_labels.push(if total > children {
                        format!("+{children} ({total})")
                    } else {
                        format!("+{children}")
                    });
                }
            }
        }
        self.labelled_points("search/tree_layout/nodes", pts, colors, 3.5, labels, false)?;
        let grey = vec![pal(palette::APPROACH_PATH)];
        self.labelled_points(
            "search/tree_layout/folds",
            fold_pts,
            grey,
            2.5,
            fold_labels,
            true,
        )?;
        let ink = vec![pal(palette::EDGE)];
        self.labelled_points(
            "search/tree_layout/marks",
            mark_pts,
            ink,
            5.0,
            mark_labels,
            true,
        )
    }

    /// The path from the root to the focused configuration and that configuration's first
    /// [`GRAPH_CHILDREN`] children, as graph nodes with directed edges.
    fn focus_graph(
        &self,
        nodes: &[Node],
        solution: &[bool],
        focus: Option<usize>,
    ) -> Result<(), RecordError> {
        let focus = focus.or((!nodes.is_empty()).then_some(0));
        let on_path = Self::path_to(nodes, focus);
        let mut shown: Vec<usize> = (0..nodes.len()).filter(|&i| on_path[i]).collect();
        if let Some(f) = focus {
            shown.extend(
                (f + 1..nodes.len())
                    .filter(|&c| nodes[c].parent.as_ref().map(|p| p.0) == Some(f))
                    .take(GRAPH_CHILDREN),
            );
        }
        let local: Vec<Option<usize>> = shown
            .iter()
            .map(|&i| {
                let p = nodes[i].parent.as_ref().map(|p| p.0)?;
                shown.iter().position(|&s| s == p)
            })
            .collect();
        let pos = snake(on_path.iter().filter(|&&b| b).count(), shown.len());
        let ids: Vec<String> = shown.iter().map(|i| format!("x{i}")).collect();
        self.log(
            "search/tree",
            &rerun::GraphNodes::new(ids.clone())
                .with_positions(pos)
                .with_labels(shown.iter().map(|&i| self.node_label(i, &nodes[i])))
                .with_colors(
                    shown
                        .iter()
                        .map(|&i| Self::node_color(&nodes[i], solution[i])),
                ),
        )?;
        let edges: Vec<(String, String)> = local
            .iter()
            .enumerate()
            .filter_map(|(k, p)| p.map(|p| (ids[p].clone(), ids[k].clone())))
            .collect();
        self.log(
            "search/tree",
            &rerun::GraphEdges::new(edges).with_directed_edges(),
        )
    }
}
