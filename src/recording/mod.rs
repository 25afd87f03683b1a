//! Rerun recordings of a search and its plan (`--rerun out.rrd`, `subgoal replay`).
//!
//! The recorder is one more consumer of [`SearchEvent`]s; the search knows nothing of it. What
//! a recording holds, by entity path:
//!
//! - `scene/walls`, `scene/objects`, `scene/goal`, `scene/hum` (static): the puzzle at its start.
//! - `search/tree_layout/*`: the whole tree as a layered picture in a 2D view of its own, wide
//!   sibling lists folded into a count; `search/tree`: the path to the selected configuration
//!   and its children as graph nodes (`x0`, `x1`, ...) with directed edges for solved
//!   subproblems. Labels give s(x), the visit count and the number of failed
//!   subproblems; colours the status.
//! - On the sequence timeline `iteration`: `search/selected/*` (the expanded configuration),
//!   `search/candidates/raw` and `search/candidates/kept` (the subgoals), `search/btl_density`
//!   (Btl only), `search/subproblems/solved` (trajectories) and `search/subproblems/failed`
//!   (where they failed, with the reason), and one `log` line per event.
//! - On the timeline `plan_time` (seconds, agent at 1 m/s): `plan/agent`, `plan/objects`
//!   (centers, labelled) and `plan/outlines`, the carried object highlighted, and `plan/trace`.
//!
//! Rerun's 2D views have y pointing down, so every position is logged with y negated: the
//! picture is upright, and a hovered point shows (x, -y).

mod fold;
mod layout;
mod shapes;
mod tree;

use std::path::Path;

use rerun::blueprint::components::{PanelState, PlayState};
use rerun::blueprint::{
    Blueprint, BlueprintActivation, BlueprintPanel, GraphView, Horizontal, SelectionPanel,
    Spatial2DView, TextLogView, TimePanel, Vertical,
};
use rerun::{Color, RecordingStream};

use crate::palette::{self, Rgba};
use crate::plan::Plan;
use crate::puzzle::Puzzle;
use crate::search::{Failure, Method, Node, Proposal, SearchEvent, Status};
use crate::state::State;
use crate::subgoals::DensityGrid;
pub use layout::tidy;
use shapes::{disk, rounded_box, rounded_box_at, to_screen};

/// Errors of writing a recording.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    #[error("{path}: cannot write the recording: {message}")]
    Write { path: String, message: String },
}

/// Trees up to this size are logged at every iteration; larger ones about 200 times in all
/// (and always at the end), which keeps a long search's recording small.
pub const TREE_EVERY_ITERATION: usize = 400;

fn rgb(c: [f64; 3]) -> Color {
    let q = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    Color::from_rgb(q(c[0]), q(c[1]), q(c[2]))
}

/// Points in display coordinates.
fn screen(v: &[crate::geometry::Vec2]) -> Vec<[f32; 2]> {
    v.iter().map(|p| to_screen(p.x, p.y)).collect()
}

/// A colour of the project's palette.
fn pal(c: Rgba) -> Color {
    let [r, g, b, a] = palette::to_u8(c);
    Color::from_unmultiplied_rgba(r, g, b, a)
}

/// Writes one recording.
pub struct Recorder {
    rec: RecordingStream,
    path: String,
    puzzle: Puzzle,
    names: Vec<String>,
    method: Option<Method>,
    iteration: i64,
    last_tree_iteration: i64,
    failed: Vec<usize>,
    solved_strips: Vec<Vec<[f32; 2]>>,
    approach_strips: Vec<Vec<[f32; 2]>>,
    failed_points: Vec<[f32; 2]>,
    failed_labels: Vec<String>,
    solution: Option<usize>,
    /// The configuration expanded last.
    selected: Option<usize>,
    finished: bool,
}

impl Recorder {
    /// Starts a recording into `path` with the default layout and the static scene. `method`
    /// is the search's (`None` for a replayed plan).
    pub fn create(
        path: &Path,
        puzzle: &Puzzle,
        method: Option<Method>,
    ) -> Result<Recorder, RecordError> {
        let err = |m: String| RecordError::Write {
            path: path.display().to_string(),
            message: m,
        };
        let rec = rerun::RecordingStreamBuilder::new("subgoal")
            .recording_name(puzzle.name.clone())
            .save(path)
            .map_err(|e| err(e.to_string()))?;
        let r = Recorder {
            rec,
            path: path.display().to_string(),
            names: puzzle.objects.iter().map(|o| o.name.clone()).collect(),
            puzzle: puzzle.clone(),
            method,
            iteration: 0,
            last_tree_iteration: -1,
            failed: Vec::new(),
            solved_strips: Vec::new(),
            approach_strips: Vec::new(),
            failed_points: Vec::new(),
            failed_labels: Vec::new(),
            solution: None,
            selected: None,
            finished: false,
        };
        r.blueprint()?;
        r.scene()?;
        Ok(r)
    }

    fn fail(&self, e: impl std::fmt::Display) -> RecordError {
        RecordError::Write {
            path: self.path.clone(),
            message: e.to_string(),
        }
    }

    fn blueprint(&self) -> Result<(), RecordError> {
        let scene = Spatial2DView::new("scene").with_origin("/").with_contents([
            "/scene/**",
            "/search/selected/**",
            "/search/candidates/**",
            "/search/btl_density",
            "/search/subproblems/**",
            "/plan/**",
        ]);
        let right = Vertical::new([
            Spatial2DView::new("search tree")
                .with_origin("/search/tree_layout")
                .into(),
            Horizontal::new([
                GraphView::new("path to the selected configuration")
                    .with_origin("/search/tree")
                    .into(),
                TextLogView::new("log").with_origin("/log").into(),
            ])
            .into(),
        ])
        .with_row_shares([0.6, 0.4]);
        Blueprint::new(
            Horizontal::new([scene.into(), right.into()]).with_column_shares([0.55, 0.45]),
        )
        // Opened at the end of the search (the whole tree, the plan); the time panel scrubs
        // back. The side panels start folded so that the views get the window.
        .with_time_panel(
            TimePanel::new()
                .with_state(PanelState::Expanded)
                .with_timeline("iteration")
                .with_play_state(PlayState::Following),
        )
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_auto_views(false)
        .send(
            &self.rec,
            BlueprintActivation {
                make_active: true,
                make_default: true,
            },
        )
        .map_err(|e| self.fail(e))
    }

    fn scene(&self) -> Result<(), RecordError> {
        let p = &self.puzzle;
        let walls: Vec<Vec<[f32; 2]>> = p.walls.iter().map(|w| rounded_box(&w.shape, 4)).collect();
        let wall_colors: Vec<Color> = p.walls.iter().map(|w| rgb(w.color)).collect();
        let log = |path: &str, a: &dyn rerun::AsComponents| {
            self.rec.log_static(path, a).map_err(|e| self.fail(e))
        };
        log(
            "scene/walls",
            &rerun::LineStrips2D::new(walls)
                .with_colors(wall_colors)
                .with_radii([0.015f32]),
        )?;
        let objects: Vec<Vec<[f32; 2]>> =
            p.objects.iter().map(|o| rounded_box(&o.shape, 4)).collect();
        log(
            "scene/objects",
            &rerun::LineStrips2D::new(objects)
                .with_colors(p.objects.iter().map(|o| rgb(o.color)))
                .with_radii([0.006f32])
                .with_labels(self.names.clone()),
        )?;
        let g = &p.goal;
        let goal_box = crate::puzzle::RoundedBox {
            center: g.center,
            size: g.size,
            radius: 0.0,
            angle: g.angle,
        };
        log(
            "scene/goal",
            &rerun::LineStrips2D::new([rounded_box(&goal_box, 1)])
                .with_colors([pal(palette::GOAL_EDGE)])
                .with_radii([0.01f32])
                .with_labels(["goal"]),
        )?;
        log(
            "scene/agent_start",
            &rerun::LineStrips2D::new([disk(p.agent.start, p.agent.radius, 32)])
                .with_colors([pal(palette::AGENT_START)])
                .with_radii([0.006f32]),
        )?;
        if !p.hum_subgoals.is_empty() {
            let pts: Vec<[f32; 2]> = p
                .hum_subgoals
                .iter()
                .map(|h| to_screen(h.position[0], h.position[1]))
                .collect();
            let labels: Vec<String> = p
                .hum_subgoals
                .iter()
                .enumerate()
                .map(|(i, h)| match &h.object {
                    Some(o) => format!("hum {} ({o})", i + 1),
                    None => format!("hum {}", i + 1),
                })
                .collect();
            log(
                "scene/hum",
                &rerun::Points2D::new(pts)
                    .with_radii([0.04f32])
                    .with_colors([pal(palette::HUM)])
                    .with_labels(labels),
            )?;
        }
        Ok(())
    }

    fn log(&self, path: &str, a: &dyn rerun::AsComponents) -> Result<(), RecordError> {
        self.rec.log(path, a).map_err(|e| self.fail(e))
    }

    fn text(&self, line: String) -> Result<(), RecordError> {
        self.log("log", &rerun::TextLog::new(line))
    }

    /// Every object's outline with its center at `at` (puzzle order).
    fn outlines(&self, at: &[[f64; 2]]) -> Vec<Vec<[f32; 2]>> {
        self.puzzle
            .objects
            .iter()
            .zip(at)
            .map(|(o, c)| rounded_box_at(&o.shape, *c, 4))
            .collect()
    }

    fn state(&self, prefix: &str, s: &State) -> Result<(), RecordError> {
        let a = [s.agent.x, s.agent.y];
        self.log(
            &format!("{prefix}/agent"),
            &rerun::LineStrips2D::new([disk(a, self.puzzle.agent.radius, 32)])
                .with_colors([pal(palette::AGENT)])
                .with_radii([0.01f32]),
        )?;
        let at: Vec<[f64; 2]> = s.objects.iter().map(|p| [p.x, p.y]).collect();
        let outlines = self.outlines(&at);
        self.log(
            &format!("{prefix}/objects"),
            &rerun::LineStrips2D::new(outlines)
                .with_colors(self.puzzle.objects.iter().map(|o| rgb(o.color)))
                .with_radii([0.012f32]),
        )
    }

    /// Logs what the iteration that just ended did, and the tree when it is due.
    fn flush_iteration(&mut self, nodes: &[Node], force_tree: bool) -> Result<(), RecordError> {
        if self.iteration > 0 {
            let solved = rerun::LineStrips2D::new(std::mem::take(&mut self.solved_strips))
                .with_colors([pal(palette::CARRY_PATH)])
                .with_radii([0.008f32]);
            self.log("search/subproblems/solved", &solved)?;
            let approach = rerun::LineStrips2D::new(std::mem::take(&mut self.approach_strips))
                .with_colors([pal(palette::APPROACH_PATH)])
                .with_radii([0.004f32]);
            self.log("search/subproblems/approach", &approach)?;
            let failed = rerun::Points2D::new(std::mem::take(&mut self.failed_points))
                .with_colors([pal(palette::FAILED)])
                .with_radii([0.025f32])
                .with_labels(std::mem::take(&mut self.failed_labels));
            self.log("search/subproblems/failed", &failed)?;
        }
        let n = nodes.len();
        let stride = (n / TREE_EVERY_ITERATION).max(1) as i64;
        if force_tree || self.iteration - self.last_tree_iteration >= stride {
            self.tree(nodes)?;
            self.last_tree_iteration = self.iteration;
        }
        Ok(())
    }

    /// Records one event; `nodes` is the search's list after the event.
    pub fn on_event(&mut self, e: &SearchEvent, nodes: &[Node]) -> Result<(), RecordError> {
        if self.failed.len() < nodes.len() {
            self.failed.resize(nodes.len(), 0);
        }
        if let SearchEvent::NodeSelected { node, .. } = e {
            self.flush_iteration(nodes, false)?;
            self.iteration += 1;
            self.selected = Some(*node);
            self.rec.set_time_sequence("iteration", self.iteration);
            if let Some(n) = nodes.get(*node) {
                self.state("search/selected", &n.state)?;
            }
        }
        if self.method == Some(Method::Mbts) && matches!(e, SearchEvent::SolveTried { .. }) {
            // The baseline alone selects nothing: each restart is one iteration.
            self.flush_iteration(nodes, false)?;
            self.iteration += 1;
            self.rec.set_time_sequence("iteration", self.iteration);
        }
        if self.iteration == 0 {
            self.iteration = 1;
            self.rec.set_time_sequence("iteration", 1);
        }
        self.text(e.describe(&self.names))?;
        match e {
            SearchEvent::SubgoalsProposed {
                proposal: Proposal {
                    raw, kept, density, ..
                },
                ..
            } => {
                self.log(
                    "search/candidates/raw",
                    &rerun::Points2D::new(screen(raw))
                        .with_radii([0.015f32])
                        .with_colors([pal(palette::RAW_CANDIDATE)]),
                )?;
                self.log(
                    "search/candidates/kept",
                    &rerun::Points2D::new(screen(kept))
                        .with_radii([0.03f32])
                        .with_colors([pal(palette::KEPT_CANDIDATE)]),
                )?;
                if let Some(d) = density {
                    self.density(d)?;
                }
            }
            SearchEvent::SubproblemSolved { step, .. } => {
                self.approach_strips.push(screen(&step.approach));
                self.solved_strips.push(screen(&step.carry));
            }
            SearchEvent::SubproblemFailed {
                from,
                failure: Failure { object, z, reason },
            } => {
                if let Some(f) = self.failed.get_mut(*from) {
                    *f += 1;
                }
                self.failed_points.push(to_screen(z.x, z.y));
                let name = self.names.get(*object).map_or("?", String::as_str);
                self.failed_labels.push(format!("{name}: {reason}"));
            }
            SearchEvent::Solved { node, .. } => self.solution = Some(*node),
            _ => {}
        }
        Ok(())
    }

    fn density(&self, d: &DensityGrid) -> Result<(), RecordError> {
        let max = d.density.iter().copied().fold(0.0, f64::max);
        let mut pts = Vec::new();
        let mut colors = Vec::new();
        for j in 0..d.height {
            for i in 0..d.width {
                let v = d.density[j * d.width + i];
                if v > 0.0 && max > 0.0 {
                    let c = d.center(i, j);
                    pts.push(to_screen(c.x, c.y));
                    let f = (v / max).sqrt();
                    colors.push(pal(palette::density(f as f32)));
                }
            }
        }
        self.log(
            "search/btl_density",
            &rerun::Points2D::new(pts)
                .with_colors(colors)
                .with_radii([(d.cell / 2.0) as f32]),
        )
    }

    /// Logs the plan as an animation on `plan_time`.
    pub fn plan(&self, plan: &Plan) -> Result<(), RecordError> {
        let frames = crate::plan::timeline::frames(&self.puzzle, plan, 0.05);
        let mut trace: Vec<[f32; 2]> = Vec::new();
        for f in &frames {
            self.rec.set_duration_secs("plan_time", f.time);
            let agent = f.agent();
            trace.push(to_screen(agent[0], agent[1]));
            self.log(
                "plan/agent",
                &rerun::LineStrips2D::new([disk(agent, self.puzzle.agent.radius, 32)])
                    .with_colors([pal(palette::AGENT)])
                    .with_radii([0.012f32]),
            )?;
            self.log(
                "plan/trace",
                &rerun::LineStrips2D::new([trace.clone()])
                    .with_colors([pal(palette::AGENT)])
                    .with_radii([0.005f32]),
            )?;
            let objects: Vec<[f64; 2]> =
                f.pose.state.objects.iter().map(|o| o.to_array()).collect();
            let centers: Vec<[f32; 2]> = objects.iter().map(|o| to_screen(o[0], o[1])).collect();
            let colors: Vec<Color> = self
                .puzzle
                .objects
                .iter()
                .enumerate()
                .map(|(i, o)| {
                    if f.pose.carried == Some(i) {
                        pal(palette::CARRIED)
                    } else {
                        rgb(o.color)
                    }
                })
                .collect();
            self.log(
                "plan/objects",
                &rerun::Points2D::new(centers)
                    .with_colors(colors.clone())
                    .with_radii([0.02f32])
                    .with_labels(self.names.clone()),
            )?;
            let outlines = self.outlines(&objects);
            let widths: Vec<f32> = (0..outlines.len())
                .map(|i| {
                    if f.pose.carried == Some(i) {
                        0.03
                    } else {
                        0.012
                    }
                })
                .collect();
            self.log(
                "plan/outlines",
                &rerun::LineStrips2D::new(outlines)
                    .with_colors(colors)
                    .with_radii(widths),
            )?;
        }
        Ok(())
    }

    /// Ends the recording: the last iteration and the final tree, the plan's animation when the
    /// search solved the puzzle, a closing log line, and the file flushed and finalised.
    pub fn finish(&mut self, nodes: &[Node], status: &Status) -> Result<(), RecordError> {
        if self.failed.len() < nodes.len() {
            self.failed.resize(nodes.len(), 0);
        }
        if self.iteration == 0 {
            self.iteration = 1;
            self.rec.set_time_sequence("iteration", 1);
        }
        self.flush_iteration(nodes, true)?;
        let line = match status {
            Status::Solved(_) => format!(
                "solved after {} iterations with {} configurations",
                self.iteration,
                nodes.len()
            ),
            Status::Exhausted => format!(
                "not solved: every configuration tried ({} iterations, {} configurations)",
                self.iteration,
                nodes.len()
            ),
            Status::Capped => format!(
                "not solved: stopped at the cap of {} configurations ({} iterations)",
                nodes.len(),
                self.iteration
            ),
            Status::Running => format!(
                "not solved: out of time after {} iterations ({} configurations)",
                self.iteration,
                nodes.len()
            ),
        };
        self.text(line)?;
        if let Status::Solved(plan) = status {
            self.plan(plan)?;
        }
        self.close()
    }

    /// Flushes the file and writes its footer. Called by [`Recorder::finish`], and on drop.
    pub fn close(&mut self) -> Result<(), RecordError> {
        if self.finished {
            return Ok(());
        }
        self.finished = true;
        self.rec.flush_blocking().map_err(|e| self.fail(e))
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        let _ = self.close();
    }
}
