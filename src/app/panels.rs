//! The panels around the canvas: the menu and tool bars, the status bar, and the properties
//! and problems of the puzzle (right); the search panel (left) is in `search_panel`.

use egui::{DragValue, RichText};

use super::action::Action;
use super::editing::Editing;
use super::files::{Purpose, Recent};
use super::stats::FrameStats;
use super::tools::{Selection, Tool};

/// The menu and tool bars; the view switches (grid, snap, step) change `edit.canvas` directly.
pub(super) fn menu_bar(ui: &mut egui::Ui, edit: &mut Editing, recent: &Recent) -> Option<Action> {
    let mut action = None;
    let mut ask = |a: Action| action = Some(a);
    egui::Panel::top("subgoal menu").show(ui, |ui| {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("New").clicked() {
                    ask(Action::New);
                }
                if ui.button("Open...").clicked() {
                    ask(Action::Choose(Purpose::Open));
                }
                ui.menu_button("Open recent", |ui| {
                    if recent.items.is_empty() {
                        ui.label("(none)");
                    }
                    for p in recent.items.clone() {
                        if ui.button(p.display().to_string()).clicked() {
                            ask(Action::Open(p));
                        }
                    }
                });
                ui.separator();
                if ui.button("Save").clicked() {
                    ask(Action::Save);
                }
                if ui.button("Save as...").clicked() {
                    ask(Action::Choose(Purpose::SaveAs));
                }
                ui.separator();
                if ui.button("Open plan...").clicked() {
                    ask(Action::Choose(Purpose::OpenPlan));
                }
                if ui.button("Export view as PNG...").clicked() {
                    ask(Action::Choose(Purpose::ExportPng));
                }
            });
            ui.menu_button("Edit", |ui| {
                if ui
                    .add_enabled(edit.doc.can_undo(), egui::Button::new("Undo"))
                    .clicked()
                {
                    ask(Action::Undo);
                }
                if ui
                    .add_enabled(edit.doc.can_redo(), egui::Button::new("Redo"))
                    .clicked()
                {
                    ask(Action::Redo);
                }
                ui.separator();
                let any = !edit.selection.is_empty();
                for (label, key, a) in [
                    ("Cut", "Ctrl+X", Action::Cut),
                    ("Copy", "Ctrl+C", Action::Copy),
                    ("Duplicate", "Ctrl+D", Action::Duplicate),
                    ("Delete", "Del", Action::DeleteSelection),
                ] {
                    if ui
                        .add_enabled(any, egui::Button::new(label).shortcut_text(key))
                        .clicked()
                    {
                        ask(a);
                    }
                }
                if ui
                    .button("Paste")
                    .on_hover_text("Ctrl+V: paste walls, objects and Hum subgoals copied as TOML")
                    .clicked()
                {
                    ui.ctx()
                        .send_viewport_cmd(egui::ViewportCommand::RequestPaste);
                }
                if ui.button("Select all").clicked() {
                    ask(Action::SelectAll);
                }
            });
            ui.menu_button("View", |ui| {
                if ui.button("Fit to scene").clicked() {
                    ask(Action::Fit);
                }
                ui.checkbox(&mut edit.canvas.grid, "Grid");
                ui.checkbox(&mut edit.canvas.snap, "Snap to grid");
                ui.checkbox(&mut edit.canvas.snap_edges, "Snap to edges");
            });
        });
        ui.horizontal(|ui| {
            for t in Tool::ALL {
                if ui
                    .selectable_label(edit.tool == t, t.label())
                    .on_hover_text(t.tip())
                    .clicked()
                {
                    ask(Action::Tool(t));
                }
            }
            ui.separator();
            if ui
                .add_enabled(edit.doc.can_undo(), egui::Button::new("Undo"))
                .on_hover_text("Undo (Ctrl+Z)")
                .clicked()
            {
                ask(Action::Undo);
            }
            if ui
                .add_enabled(edit.doc.can_redo(), egui::Button::new("Redo"))
                .on_hover_text("Redo (Ctrl+Shift+Z)")
                .clicked()
            {
                ask(Action::Redo);
            }
            ui.separator();
            if ui
                .button("Fit")
                .on_hover_text("Fit the view to the scene (F)")
                .clicked()
            {
                ask(Action::Fit);
            }
            ui.checkbox(&mut edit.canvas.grid, "Grid");
            ui.checkbox(&mut edit.canvas.snap, "Snap");
            ui.checkbox(&mut edit.canvas.snap_edges, "Edges")
                .on_hover_text(
                    "Snap to other shapes' edges, and to one agent diameter beside them (exact-width gaps)",
                );
            let l = ui.label("step");
            ui.add(
                DragValue::new(&mut edit.canvas.step)
                    .range(0.005..=1.0)
                    .speed(0.005)
                    .suffix(" m"),
            )
            .labelled_by(l.id)
            .on_hover_text("Grid step");
        });
    });
    action
}

/// The status bar: the cursor, the zoom, the tool, frame timing and the last notice.
pub(super) fn status_bar(
    ui: &mut egui::Ui,
    edit: &Editing,
    stats: &FrameStats,
    notice: Option<&str>,
) {
    egui::Panel::bottom("subgoal status").show(ui, |ui| {
        ui.horizontal(|ui| {
            match edit.canvas.cursor {
                Some([x, y]) => ui.monospace(format!("x {x:>8.3} m  y {y:>8.3} m")),
                None => ui.monospace("x        - m  y        - m"),
            };
            ui.separator();
            ui.label(format!("{:.0} px/m", edit.canvas.view.px_per_m));
            ui.separator();
            ui.label(format!("tool: {}", edit.tool.label()));
            ui.separator();
            let (interval, cpu) = stats.shown;
            ui.label(format!("frame {interval:.1} ms, cpu {cpu:.1} ms"));
            if let Some(n) = notice {
                ui.separator();
                ui.label(n);
            }
        });
    });
}

/// The puzzle's name and agent radius, the selection's properties and the problems.
pub(super) fn right_panel(ui: &mut egui::Ui, edit: &Editing) -> Option<Action> {
    let mut action = None;
    let edited = |f: &dyn Fn(&mut crate::puzzle::Puzzle)| {
        let mut p = edit.doc.puzzle().clone();
        f(&mut p);
        Action::Edit {
            puzzle: Box::new(p),
            select: edit.selection.primary(),
        }
    };
    egui::Panel::right("subgoal properties")
        .default_size(270.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                if edit.demonstrating()
                    && let Some(a) = super::demo_panel::demo_section(ui, edit)
                {
                    action = Some(a);
                }
                ui.heading("Puzzle");
                let mut name = edit.doc.puzzle().name.clone();
                ui.horizontal(|ui| {
                    let l = ui.label("Name");
                    if ui
                        .text_edit_singleline(&mut name)
                        .labelled_by(l.id)
                        .changed()
                    {
                        action = Some(edited(&|p| p.name = name.clone()));
                    }
                });
                let mut agent_r = edit.doc.puzzle().agent.radius;
                ui.horizontal(|ui| {
                    let l = ui.label("Agent radius");
                    if ui
                        .add(
                            DragValue::new(&mut agent_r)
                                .range(0.01..=5.0)
                                .speed(0.005)
                                .suffix(" m"),
                        )
                        .labelled_by(l.id)
                        .changed()
                    {
                        action = Some(edited(&|p| p.agent.radius = agent_r));
                    }
                });
                ui.separator();
                if let Some(a) = properties(ui, edit) {
                    action = Some(a);
                }
                ui.separator();
                ui.heading(format!("Problems ({})", edit.problems.len()));
                if edit.problems.is_empty() && edit.warnings.is_empty() {
                    ui.label("none: the puzzle can be planned");
                } else if edit.problems.is_empty() {
                    ui.label("none: a search can start");
                }
                for pr in &edit.problems {
                    let r = ui.selectable_label(
                        false,
                        RichText::new(&pr.message).color(egui::Color32::from_rgb(180, 20, 20)),
                    );
                    if r.clicked() && pr.about.is_some() {
                        action = Some(Action::Select(pr.about));
                    }
                }
                if !edit.warnings.is_empty() {
                    ui.separator();
                    ui.heading(format!("Warnings ({})", edit.warnings.len()));
                    for w in &edit.warnings {
                        ui.label(RichText::new(w).color(egui::Color32::from_rgb(170, 100, 0)));
                    }
                }
            });
        });
    action
}

/// Numeric fields of the selection; the edit or deletion asked for.
fn properties(ui: &mut egui::Ui, edit: &Editing) -> Option<Action> {
    let Some(sel) = edit.selection.primary() else {
        ui.label(
            "Nothing selected. Click a thing with the Select tool; Shift+click or drag a band to select several.",
        );
        return None;
    };
    if edit.selection.len() > 1 {
        multiple(ui, edit);
        ui.separator();
        ui.label("Last selected:");
    }
    let mut p = edit.doc.puzzle().clone();
    let mut select = Some(sel);
    let mut delete = false;
    match sel {
        Selection::Wall(i) if i < p.walls.len() => {
            let l = ui.heading(format!("Wall {}", p.walls[i].name));
            ui.text_edit_singleline(&mut p.walls[i].name)
                .labelled_by(l.id);
            box_fields(ui, &mut p.walls[i].shape);
            delete = ui.button("Delete wall").clicked();
        }
        Selection::Object(i) if i < p.objects.len() => {
            let l = ui.heading(format!("Object {}", p.objects[i].name));
            ui.text_edit_singleline(&mut p.objects[i].name)
                .labelled_by(l.id);
            box_fields(ui, &mut p.objects[i].shape);
            let mut goal = p.objects[i].goal;
            if ui.checkbox(&mut goal, "Goal object").changed() {
                for (k, o) in p.objects.iter_mut().enumerate() {
                    o.goal = goal && k == i;
                }
            }
            let hums = p
                .hum_subgoals
                .iter()
                .filter(|h| h.object.as_deref() == Some(p.objects[i].name.as_str()))
                .count();
            ui.label(format!(
                "{hums} Hum subgoals; the Hum tool adds more for this object"
            ));
            delete = ui.button("Delete object").clicked();
        }
        Selection::Goal => {
            ui.heading("Goal region");
            xy(ui, "Center", &mut p.goal.center);
            xy(ui, "Size", &mut p.goal.size);
            p.goal.size = p.goal.size.map(|v| v.max(0.01));
        }
        Selection::Agent => {
            ui.heading("Agent start");
            xy(ui, "Start", &mut p.agent.start);
            let l = ui.label("Workspace limits [x_min, x_max, y_min, y_max]");
            ui.horizontal(|ui| {
                for v in &mut p.agent.limits {
                    ui.add(DragValue::new(v).speed(0.01)).labelled_by(l.id);
                }
            });
        }
        Selection::Hum(i) if i < p.hum_subgoals.len() => {
            ui.heading(format!("Hum subgoal {}", i + 1));
            xy(ui, "Position", &mut p.hum_subgoals[i].position);
            let names: Vec<String> = p.objects.iter().map(|o| o.name.clone()).collect();
            let current = p.hum_subgoals[i]
                .object
                .clone()
                .unwrap_or_else(|| "(any object)".into());
            egui::ComboBox::from_label("Object")
                .selected_text(current)
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut p.hum_subgoals[i].object, None, "(any object)");
                    for n in names {
                        ui.selectable_value(&mut p.hum_subgoals[i].object, Some(n.clone()), n);
                    }
                });
            ui.horizontal(|ui| {
                if ui
                    .add_enabled(i > 0, egui::Button::new("Earlier"))
                    .clicked()
                {
                    p.hum_subgoals.swap(i, i - 1);
                    select = Some(Selection::Hum(i - 1));
                }
                if ui
                    .add_enabled(i + 1 < p.hum_subgoals.len(), egui::Button::new("Later"))
                    .clicked()
                {
                    p.hum_subgoals.swap(i, i + 1);
                    select = Some(Selection::Hum(i + 1));
                }
            });
            delete = ui.button("Delete subgoal").clicked();
        }
        // The selection no longer exists.
        _ => return Some(Action::Select(None)),
    }
    if delete {
        Some(Action::Delete(sel))
    } else if &p != edit.doc.puzzle() || select != Some(sel) {
        Some(Action::Edit {
            puzzle: Box::new(p),
            select,
        })
    } else {
        None
    }
}

/// The size of a multiple selection and, for two walls or objects, the free width between them
/// beside the agent's diameter.
fn multiple(ui: &mut egui::Ui, edit: &Editing) {
    let items = edit.selection.items();
    ui.heading(format!("{} selected", items.len()));
    ui.label("Drag one to move all; arrow keys nudge by the grid step; Ctrl+D duplicates.");
    if let [a, b] = items {
        let p = edit.doc.puzzle();
        if let Some(w) = super::snap::free_width(p, *a, *b) {
            let d = 2.0 * p.agent.radius;
            let verdict = if w < 0.0 {
                "they overlap".to_string()
            } else if w + 1e-4 >= d {
                format!("the agent ({d:.3} m) fits")
            } else {
                format!("narrower than the agent ({d:.3} m)")
            };
            ui.label(RichText::new(format!("Free width {w:.4} m: {verdict}")).strong());
        }
    }
}

fn xy(ui: &mut egui::Ui, label: &str, v: &mut [f64; 2]) {
    ui.horizontal(|ui| {
        let l = ui.label(label);
        ui.add(
            DragValue::new(&mut v[0])
                .speed(0.005)
                .prefix("x ")
                .suffix(" m"),
        )
        .labelled_by(l.id);
        ui.add(
            DragValue::new(&mut v[1])
                .speed(0.005)
                .prefix("y ")
                .suffix(" m"),
        )
        .labelled_by(l.id);
    });
}

fn box_fields(ui: &mut egui::Ui, b: &mut crate::puzzle::RoundedBox) {
    xy(ui, "Center", &mut b.center);
    xy(ui, "Size", &mut b.size);
    b.size = b.size.map(|v| v.max(0.01));
    let max = b.size[0].min(b.size[1]) / 2.0;
    ui.horizontal(|ui| {
        let l = ui.label("Corner radius");
        ui.add(
            DragValue::new(&mut b.radius)
                .range(0.0..=max)
                .speed(0.002)
                .suffix(" m"),
        )
        .labelled_by(l.id);
    });
    b.radius = b.radius.clamp(0.0, max);
    let mut deg = b.angle.to_degrees();
    ui.horizontal(|ui| {
        let l = ui.label("Angle");
        if ui
            .add(DragValue::new(&mut deg).speed(0.5).suffix(" deg"))
            .labelled_by(l.id)
            .changed()
        {
            b.angle = deg.to_radians();
        }
    });
}
