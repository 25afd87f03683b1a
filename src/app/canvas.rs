//! The canvas: the scene drawn by our shape pipeline inside an egui paint callback, egui
//! overlays on top (selection, handles, Hum numbers, problems), and the pointer gestures of
//! the editing tools. Pan with the middle or right button or space + drag, zoom at the cursor
//! with the wheel.

use egui::{Color32, Pos2, Rect, Sense, Stroke, StrokeKind};

use super::demo_mode::DemoMode;
use super::document::Document;
use super::group;
use super::problems::Problem;
use super::selection::Selected;
use super::snap;
use super::tools::{self, Selection, Tool};
use crate::puzzle::{
    GOAL_OBJECT_COLOR, HumSubgoal, OBJECT_COLOR, Object, RoundedBox, WALL_COLOR, Wall,
};
use crate::render::{Instance, ShapeRenderer, View, ViewUniform};

/// Smallest side of a box drawn with a tool, meters.
pub const MIN_SIZE: f64 = 0.02;
/// Handle half-size and grab distance, points.
const HANDLE: f32 = 5.0;
/// Distance of the rotation handle beyond a box's top edge, points.
const ROTATE_HANDLE: f64 = 22.0;
/// Angle step of a rotation with Shift held, degrees.
pub const ROTATE_SNAP_DEG: f64 = 15.0;
/// How close an edge must come to a guide to snap to it, points.
const EDGE_SNAP: f64 = 6.0;

/// A pointer gesture in progress.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Drag {
    /// Drawing a new box with a tool, from `start` (world meters, snapped).
    Create {
        tool: Tool,
        start: [f64; 2],
        now: [f64; 2],
    },
    /// Moving the selection by its primary part `sel`; `offset` is that part's center minus
    /// the grab point.
    Move { sel: Selection, offset: [f64; 2] },
    /// Resizing a box; `fixed` is the opposite corner.
    Resize { sel: Selection, fixed: [f64; 2] },
    /// Turning a box about its center with its rotation handle.
    Rotate { sel: Selection },
    /// A rubber band from `start` to `now` (world meters); `add` keeps the selection (Shift).
    Band {
        start: [f64; 2],
        now: [f64; 2],
        add: bool,
    },
}

/// The canvas' own state: the view, the grid, the gesture in progress.
#[derive(Debug, Clone)]
pub struct Canvas {
    pub view: View,
    /// Whether the grid is shown.
    pub grid: bool,
    /// Whether positions snap to the grid.
    pub snap: bool,
    /// Whether moved and drawn edges snap to other shapes' edges (and to one agent diameter
    /// beside them), see [`super::snap`].
    pub snap_edges: bool,
    /// Grid step, meters.
    pub step: f64,
    /// The canvas' rectangle in the last frame, points.
    pub rect: Rect,
    /// The world point under the pointer, meters.
    pub cursor: Option<[f64; 2]>,
    /// Fit the view to the scene at the next frame.
    pub fit_pending: bool,
    drag: Option<Drag>,
}

impl Default for Canvas {
    fn default() -> Self {
        Self {
            view: View::default(),
            grid: true,
            snap: true,
            snap_edges: false,
            step: 0.05,
            rect: Rect::from_min_size(Pos2::ZERO, egui::vec2(1.0, 1.0)),
            cursor: None,
            fit_pending: true,
            drag: None,
        }
    }
}

/// What the canvas draws besides the puzzle: the search's or playback's shapes, and whether
/// the puzzle may be edited (not while a search configuration or a plan is shown).
pub struct Scene<'a> {
    /// The shapes, bottom to top (the puzzle included).
    pub shapes: Vec<Instance>,
    pub editable: bool,
    pub problems: &'a [Problem],
    /// Labels to write at world points (Hum numbers, node names).
    pub labels: Vec<([f64; 2], String)>,
}

/// The paint callback: uploads and draws one frame of shapes.
struct ShapesCallback {
    uniform: ViewUniform,
    shapes: Vec<Instance>,
}

impl egui_wgpu::CallbackTrait for ShapesCallback {
    fn prepare(
        &self,
        device: &egui_wgpu::wgpu::Device,
        queue: &egui_wgpu::wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut egui_wgpu::wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<egui_wgpu::wgpu::CommandBuffer> {
        if let Some(r) = resources.get_mut::<ShapeRenderer>() {
            r.prepare(device, queue, &self.uniform, &self.shapes);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut egui_wgpu::wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<ShapeRenderer>() {
            r.paint(pass);
        }
    }
}

/// Where a primary-button drag that starts in this frame was pressed (screen points); `None`
/// when none starts, or space is held (a pan).
fn drag_origin(ui: &egui::Ui, response: &egui::Response, space: bool) -> Option<Pos2> {
    if !response.drag_started_by(egui::PointerButton::Primary) || space {
        return None;
    }
    ui.input(|i| i.pointer.press_origin())
        .or(response.interact_pointer_pos())
}

fn c32(c: crate::render::Rgba) -> Color32 {
    Color32::from_rgba_unmultiplied(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
        (c[3] * 255.0) as u8,
    )
}

impl Canvas {
    fn size(&self) -> [f64; 2] {
        [f64::from(self.rect.width()), f64::from(self.rect.height())]
    }

    /// Screen position (points) of a world point.
    pub fn to_screen(&self, p: [f64; 2]) -> Pos2 {
        let s = self.view.to_screen(p, self.size());
        self.rect.min + egui::vec2(s[0] as f32, s[1] as f32)
    }

    /// World point under a screen position (points).
    pub fn to_world(&self, s: Pos2) -> [f64; 2] {
        let d = s - self.rect.min;
        self.view
            .to_world([f64::from(d.x), f64::from(d.y)], self.size())
    }

    /// `p` on the grid when snapping is on.
    pub fn snapped(&self, p: [f64; 2]) -> [f64; 2] {
        if self.snap && self.step > 0.0 {
            p.map(|v| (v / self.step).round() * self.step)
        } else {
            p
        }
    }

    /// Fits the view to `bounds` (`[x_min, x_max, y_min, y_max]`).
    pub fn fit(&mut self, bounds: [f64; 4]) {
        self.view = View::fit(bounds, self.size(), 24.0);
    }

    /// Shows the canvas in the remaining space of `ui`, handles its gestures and paints it.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        doc: &mut Document,
        tool: Tool,
        selection: &mut Selected,
        demo: Option<&mut DemoMode>,
        scene: Scene<'_>,
    ) {
        let (rect, response) = ui.allocate_exact_size(ui.available_size(), Sense::click_and_drag());
        self.rect = rect;
        if self.fit_pending && rect.width() > 1.0 {
            self.fit(doc.puzzle().bounds());
            self.fit_pending = false;
        }
        self.navigate(ui, &response);
        let pointer = response.hover_pos().or(response.interact_pointer_pos());
        self.cursor = pointer.map(|p| self.to_world(p));
        let demonstrating = demo.is_some();
        if let Some(d) = demo {
            self.drag = None;
            self.demonstrate(ui, &response, d);
        } else if scene.editable {
            self.edit(ui, &response, doc, tool, selection);
        } else {
            self.drag = None;
        }
        let shown = if demonstrating {
            Selected::none()
        } else {
            selection.clone()
        };
        self.paint(ui, rect, doc, &shown, scene);
    }

    fn navigate(&mut self, ui: &egui::Ui, response: &egui::Response) {
        let space = ui.input(|i| i.key_down(egui::Key::Space));
        let pan = response.dragged_by(egui::PointerButton::Middle)
            || response.dragged_by(egui::PointerButton::Secondary)
            || (space && response.dragged_by(egui::PointerButton::Primary));
        if pan {
            let d = response.drag_delta();
            self.view.pan([f64::from(d.x), f64::from(d.y)]);
        }
        if response.hovered() {
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            let factor = f64::from(zoom) * (f64::from(scroll) * 0.002).exp();
            if (factor - 1.0).abs() > 1e-6
                && let Some(p) = response.hover_pos()
            {
                let at = p - self.rect.min;
                self.view
                    .zoom_at(factor, [f64::from(at.x), f64::from(at.y)], self.size());
            }
        }
    }

    /// The handle of a box selection under screen point `s`: the opposite corner, world.
    fn handle_at(
        &self,
        doc: &Document,
        sel: Option<Selection>,
        s: Pos2,
    ) -> Option<(Selection, [f64; 2])> {
        let sel = sel?;
        let b = tools::selected_box(doc.puzzle(), sel)?;
        let c = tools::corners(&b);
        (0..4).find_map(|k| {
            let d = self.to_screen(c[k]) - s;
            (d.x.abs() <= HANDLE + 2.0 && d.y.abs() <= HANDLE + 2.0)
                .then_some((sel, c[(k + 2) % 4]))
        })
    }

    /// Where the rotation handle of a box sits: beyond the middle of its top edge (its local
    /// +y side), world meters; with the middle of that edge.
    pub fn rotation_handle(&self, b: &crate::puzzle::RoundedBox) -> ([f64; 2], [f64; 2]) {
        let (s, c) = b.angle.sin_cos();
        let n = [-s, c];
        let h = b.size[1] / 2.0;
        let out = h + ROTATE_HANDLE / self.view.px_per_m;
        (
            [b.center[0] + n[0] * out, b.center[1] + n[1] * out],
            [b.center[0] + n[0] * h, b.center[1] + n[1] * h],
        )
    }

    /// The box selection whose rotation handle is under screen point `s`.
    fn rotation_handle_at(
        &self,
        doc: &Document,
        sel: Option<Selection>,
        s: Pos2,
    ) -> Option<Selection> {
        let sel = sel?;
        let b = tools::selected_box(doc.puzzle(), sel)?;
        let d = self.to_screen(self.rotation_handle(&b).0) - s;
        (d.length() <= HANDLE + 3.0).then_some(sel)
    }

    /// `p` snapped to the grid (when on), then to other shapes' edges (when on), leaving out
    /// the parts in `moving`.
    fn place_point(&self, doc: &Document, p: [f64; 2], moving: &Selected) -> [f64; 2] {
        let q = self.snapped(p);
        if !self.snap_edges {
            return q;
        }
        let puzzle = doc.puzzle();
        let g = snap::guides(puzzle, moving, 2.0 * puzzle.agent.radius);
        snap::snap_point(&g, q, EDGE_SNAP / self.view.px_per_m)
    }

    /// Where the primary part `sel` of a moving selection goes when dragged to `want` (its
    /// center, world meters): on the grid, then with its edges snapped.
    fn place_moving(
        &self,
        doc: &Document,
        sel: Selection,
        want: [f64; 2],
        moving: &Selected,
    ) -> [f64; 2] {
        let q = self.snapped(want);
        if !self.snap_edges {
            return q;
        }
        let p = doc.puzzle();
        let g = snap::guides(p, moving, 2.0 * p.agent.radius);
        let tol = EDGE_SNAP / self.view.px_per_m;
        match tools::selected_box(p, sel) {
            Some(mut b) => {
                b.center = q;
                let d = snap::snap_box(&g, &b, tol);
                [q[0] + d[0], q[1] + d[1]]
            }
            None => snap::snap_point(&g, q, tol),
        }
    }

    fn edit(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        doc: &mut Document,
        tool: Tool,
        selection: &mut Selected,
    ) {
        let (space, shift) = ui.input(|i| (i.key_down(egui::Key::Space), i.modifiers.shift));
        let tol = 3.0 / self.view.px_per_m;
        let primary = egui::PointerButton::Primary;
        if let Some(o) = drag_origin(ui, response, space) {
            let at = self.to_world(o);
            self.drag = match tool {
                Tool::Wall | Tool::Object | Tool::Goal => {
                    let start = self.place_point(doc, at, &Selected::none());
                    Some(Drag::Create {
                        tool,
                        start,
                        now: start,
                    })
                }
                Tool::Select => self.start_select_drag(doc, selection, o, at, tol, shift),
                _ => None,
            };
        }
        if let (Some(drag), Some(p)) = (self.drag, response.interact_pointer_pos()) {
            let at = self.to_world(p);
            match drag {
                Drag::Create { tool, start, .. } => {
                    let now = self.place_point(doc, at, &Selected::none());
                    self.drag = Some(Drag::Create { tool, start, now });
                }
                Drag::Move { sel, offset } => {
                    let want = [at[0] + offset[0], at[1] + offset[1]];
                    let target = self.place_moving(doc, sel, want, selection);
                    if let Some(c) = tools::selected_center(doc.puzzle(), sel) {
                        let d = [target[0] - c[0], target[1] - c[1]];
                        group::translate(doc.gesture_mut(), selection, d);
                    }
                }
                Drag::Resize { sel, fixed } => {
                    let q = self.place_point(doc, at, &Selected::only(Some(sel)));
                    tools::set_extent(doc.gesture_mut(), sel, fixed, q, MIN_SIZE);
                }
                Drag::Rotate { sel } => {
                    if let Some(b) = tools::selected_box(doc.puzzle(), sel) {
                        let (dx, dy) = (at[0] - b.center[0], at[1] - b.center[1]);
                        if dx.hypot(dy) > 1e-9 {
                            let mut a = dy.atan2(dx) - std::f64::consts::FRAC_PI_2;
                            if shift {
                                let step = ROTATE_SNAP_DEG.to_radians();
                                a = (a / step).round() * step;
                            }
                            let a = a.sin().atan2(a.cos());
                            tools::set_angle(doc.gesture_mut(), sel, a);
                        }
                    }
                }
                Drag::Band { start, add, .. } => {
                    self.drag = Some(Drag::Band {
                        start,
                        now: at,
                        add,
                    })
                }
            }
        }
        if response.drag_stopped() {
            match self.drag.take() {
                Some(Drag::Create { tool, start, now }) => {
                    self.create(doc, selection, tool, start, now);
                }
                Some(Drag::Band { start, now, add }) => {
                    let found = tools::inside(doc.puzzle(), start, now);
                    if !add {
                        *selection = Selected::none();
                    }
                    for s in found {
                        selection.add(s);
                    }
                }
                Some(_) => doc.end_gesture(),
                None => {}
            }
        }
        if response.clicked_by(primary)
            && let Some(p) = response.interact_pointer_pos()
        {
            let at = self.to_world(p);
            match tool {
                Tool::Select | Tool::Wall | Tool::Object | Tool::Goal => {
                    let h = tools::hit(doc.puzzle(), at, tol);
                    match (shift, h) {
                        (true, Some(s)) => selection.toggle(s),
                        (true, None) => {}
                        (false, h) => *selection = Selected::only(h),
                    }
                }
                Tool::Agent => {
                    let c = self.snapped(at);
                    doc.edit(|p| p.agent.start = c);
                    *selection = Selected::only(Some(Selection::Agent));
                }
                Tool::Hum => {
                    let c = self.snapped(at);
                    let object = match selection.primary() {
                        Some(Selection::Object(i)) => {
                            doc.puzzle().objects.get(i).map(|o| o.name.clone())
                        }
                        _ => None,
                    };
                    doc.edit(|p| {
                        p.hum_subgoals.push(HumSubgoal {
                            position: c,
                            object,
                            grasp: None,
                        })
                    });
                }
                Tool::Delete => {
                    if let Some(s) = tools::hit(doc.puzzle(), at, tol) {
                        doc.edit(|p| tools::delete(p, s));
                        *selection = Selected::none();
                    }
                }
                // Handled by `demonstrate`.
                Tool::Demonstrate => {}
            }
        }
    }

    /// The Demonstrate tool's gestures: a drag that starts on the agent drives it (it slides
    /// along what it runs into); a click puts the carried object down, or picks the object
    /// clicked (where the demonstration has it now).
    fn demonstrate(&mut self, ui: &egui::Ui, response: &egui::Response, d: &mut DemoMode) {
        let space = ui.input(|i| i.key_down(egui::Key::Space));
        let primary = egui::PointerButton::Primary;
        let tol = 3.0 / self.view.px_per_m;
        if let Some(o) = drag_origin(ui, response, space) {
            let at = self.to_world(o);
            let a = d.demo.agent();
            let r = d.demo.puzzle().agent.radius;
            if (at[0] - a[0]).hypot(at[1] - a[1]) <= r + tol {
                d.checkpoint();
                d.grab = Some([a[0] - at[0], a[1] - at[1]]);
            }
        }
        if let (Some(g), Some(p)) = (d.grab, response.interact_pointer_pos()) {
            let at = self.to_world(p);
            d.demo.drive([at[0] + g[0], at[1] + g[1]]);
        }
        if response.drag_stopped() && d.grab.take().is_some() {
            d.drop_checkpoint_if_unchanged();
            d.refresh();
        }
        if response.clicked_by(primary)
            && let Some(p) = response.interact_pointer_pos()
        {
            let at = self.to_world(p);
            let pose = d.demo.pose();
            let hit = d
                .demo
                .puzzle()
                .objects
                .iter()
                .enumerate()
                .rev()
                .find(|(i, o)| {
                    let mut b = o.shape;
                    b.center = pose.object(*i).unwrap_or(b.center);
                    tools::in_box(&b, at, tol)
                })
                .map(|(i, _)| i);
            d.click(hit);
        }
    }

    /// The gesture a primary drag with the Select tool starts at screen point `o` (world
    /// `at`): the primary box's rotation handle or a corner handle, else moving what is under
    /// the pointer (with the rest of the selection when it is selected; Shift adds it), else a
    /// rubber band.
    fn start_select_drag(
        &self,
        doc: &mut Document,
        selection: &mut Selected,
        o: Pos2,
        at: [f64; 2],
        tol: f64,
        shift: bool,
    ) -> Option<Drag> {
        let primary = selection.primary();
        if let Some(sel) = self.rotation_handle_at(doc, primary, o) {
            doc.begin_gesture();
            return Some(Drag::Rotate { sel });
        }
        if let Some((sel, fixed)) = self.handle_at(doc, primary, o) {
            doc.begin_gesture();
            return Some(Drag::Resize { sel, fixed });
        }
        let Some(sel) = tools::hit(doc.puzzle(), at, tol) else {
            return Some(Drag::Band {
                start: at,
                now: at,
                add: shift,
            });
        };
        if shift || selection.contains(sel) {
            selection.add(sel);
        } else {
            *selection = Selected::only(Some(sel));
        }
        doc.begin_gesture();
        tools::selected_center(doc.puzzle(), sel).map(|c| Drag::Move {
            sel,
            offset: [c[0] - at[0], c[1] - at[1]],
        })
    }

    /// Adds the box drawn with a tool (nothing when it is smaller than [`MIN_SIZE`]).
    fn create(
        &mut self,
        doc: &mut Document,
        selection: &mut Selected,
        tool: Tool,
        a: [f64; 2],
        b: [f64; 2],
    ) {
        let size = [(a[0] - b[0]).abs(), (a[1] - b[1]).abs()];
        if size[0] < MIN_SIZE || size[1] < MIN_SIZE {
            return;
        }
        let center = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let radius = (0.02f64).min(size[0].min(size[1]) / 2.0);
        let shape = RoundedBox::axis_aligned(center, size, radius);
        match tool {
            Tool::Wall => {
                let n = doc.puzzle().walls.len();
                doc.edit(|p| {
                    let name = tools::fresh_name(p, "wall");
                    p.walls.push(Wall {
                        name,
                        shape,
                        color: WALL_COLOR,
                    })
                });
                *selection = Selected::only(Some(Selection::Wall(n)));
            }
            Tool::Object => {
                let n = doc.puzzle().objects.len();
                doc.edit(|p| {
                    let first = p.objects.is_empty();
                    let name = tools::fresh_name(p, "box");
                    p.objects.push(Object {
                        name,
                        shape,
                        color: if first {
                            GOAL_OBJECT_COLOR
                        } else {
                            OBJECT_COLOR
                        },
                        goal: first,
                    })
                });
                *selection = Selected::only(Some(Selection::Object(n)));
            }
            Tool::Goal => {
                doc.edit(|p| {
                    p.goal.center = center;
                    p.goal.size = size;
                    p.goal.angle = 0.0;
                });
                *selection = Selected::only(Some(Selection::Goal));
            }
            _ => {}
        }
    }

    fn paint(
        &self,
        ui: &egui::Ui,
        rect: Rect,
        doc: &Document,
        selection: &Selected,
        scene: Scene<'_>,
    ) {
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, c32(crate::render::scene::BACKGROUND));
        if self.grid {
            self.paint_grid(&painter, rect);
        }
        let ppp = f64::from(ui.ctx().pixels_per_point());
        let uniform = self.view.uniform(
            [
                f64::from(rect.width()) * ppp,
                f64::from(rect.height()) * ppp,
            ],
            ppp,
        );
        painter.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            ShapesCallback {
                uniform,
                shapes: scene.shapes,
            },
        ));
        let font = egui::FontId::proportional(12.0);
        for (at, text) in &scene.labels {
            // Dark on a light plate, readable over dark objects too.
            let galley = painter.layout_no_wrap(text.clone(), font.clone(), Color32::BLACK);
            let r = egui::Align2::CENTER_CENTER.anchor_size(self.to_screen(*at), galley.size());
            painter.rect_filled(r.expand(1.5), 3.0, Color32::from_white_alpha(190));
            painter.galley(r.min, galley, Color32::BLACK);
        }
        let p = doc.puzzle();
        for pr in scene.problems {
            if let Some(s) = pr.about
                && let Some(c) = tools::selected_center(p, s)
            {
                painter.circle_stroke(
                    self.to_screen(c),
                    12.0,
                    Stroke::new(2.5, c32(crate::render::scene::PROBLEM)),
                );
            }
        }
        let accent = Color32::from_rgb(0, 120, 215);
        for &sel in selection.items() {
            let is_primary = selection.primary() == Some(sel);
            if let Some(b) = tools::selected_box(p, sel) {
                let c = tools::corners(&b).map(|q| self.to_screen(q));
                for k in 0..4 {
                    painter.line_segment([c[k], c[(k + 1) % 4]], Stroke::new(1.5, accent));
                }
                if scene.editable && is_primary {
                    for q in c {
                        let h = Rect::from_center_size(q, egui::vec2(2.0 * HANDLE, 2.0 * HANDLE));
                        painter.rect_filled(h, 1.0, Color32::WHITE);
                        painter.rect_stroke(h, 1.0, Stroke::new(1.5, accent), StrokeKind::Inside);
                    }
                    let (handle, edge) = self.rotation_handle(&b);
                    let (handle, edge) = (self.to_screen(handle), self.to_screen(edge));
                    painter.line_segment([edge, handle], Stroke::new(1.0, accent));
                    painter.circle_filled(handle, HANDLE, Color32::WHITE);
                    painter.circle_stroke(handle, HANDLE, Stroke::new(1.5, accent));
                    if let Some(Drag::Rotate { .. }) = self.drag {
                        painter.text(
                            handle + egui::vec2(10.0, -10.0),
                            egui::Align2::LEFT_BOTTOM,
                            format!("{:.1} deg", b.angle.to_degrees()),
                            font.clone(),
                            Color32::DARK_GRAY,
                        );
                    }
                }
            } else if let Some(c) = tools::selected_center(p, sel) {
                let r = match sel {
                    Selection::Agent => p.agent.radius * self.view.px_per_m,
                    _ => crate::render::scene::HUM_RADIUS * self.view.px_per_m,
                };
                painter.circle_stroke(self.to_screen(c), r as f32 + 3.0, Stroke::new(1.5, accent));
            }
        }
        if let Some(Drag::Band { start, now, .. }) = self.drag {
            let r = Rect::from_two_pos(self.to_screen(start), self.to_screen(now));
            painter.rect_filled(r, 0.0, Color32::from_rgba_unmultiplied(0, 120, 215, 25));
            painter.rect_stroke(r, 0.0, Stroke::new(1.0, accent), StrokeKind::Middle);
        }
        if let Some(Drag::Create { start, now, .. }) = self.drag {
            let r = Rect::from_two_pos(self.to_screen(start), self.to_screen(now));
            painter.rect_stroke(
                r,
                0.0,
                Stroke::new(1.5, Color32::from_rgb(0, 120, 215)),
                StrokeKind::Middle,
            );
            painter.text(
                r.right_bottom() + egui::vec2(4.0, 4.0),
                egui::Align2::LEFT_TOP,
                format!(
                    "{:.3} x {:.3} m",
                    (now[0] - start[0]).abs(),
                    (now[1] - start[1]).abs()
                ),
                font,
                Color32::DARK_GRAY,
            );
        }
    }

    fn paint_grid(&self, painter: &egui::Painter, rect: Rect) {
        let mut step = self.step.max(1e-3);
        while step * self.view.px_per_m < 8.0 {
            step *= 2.0;
        }
        let lo = self.to_world(rect.left_bottom());
        let hi = self.to_world(rect.right_top());
        let minor = Stroke::new(1.0, Color32::from_rgba_unmultiplied(0, 0, 0, 18));
        let major = Stroke::new(1.0, Color32::from_rgba_unmultiplied(0, 0, 0, 45));
        let lines = |a: f64, b: f64| {
            let k0 = (a / step).floor() as i64;
            let k1 = (b / step).ceil() as i64;
            (k0..=k1).take(2000).map(move |k| (k as f64 * step, k))
        };
        for (x, k) in lines(lo[0], hi[0]) {
            let s = self.to_screen([x, 0.0]).x;
            let st = if k % 10 == 0 { major } else { minor };
            painter.line_segment([Pos2::new(s, rect.top()), Pos2::new(s, rect.bottom())], st);
        }
        for (y, k) in lines(lo[1], hi[1]) {
            let s = self.to_screen([0.0, y]).y;
            let st = if k % 10 == 0 { major } else { minor };
            painter.line_segment([Pos2::new(rect.left(), s), Pos2::new(rect.right(), s)], st);
        }
    }
}
