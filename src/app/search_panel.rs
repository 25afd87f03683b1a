//! The left panel: the search stepper (configuration, seed, budget, Step / Run / Pause /
//! Reset, counters, overlay switches), the tree of configurations, and the plan's playback.

use egui::{DragValue, RichText};

use super::action::Action;
use super::session::Session;
use super::stepper::tree_rows;
use crate::search::{Preset, Status};

/// The search panel. The settings, the configuration shown and the playback are the
/// session's own and change it directly; Step / Run / Pause / Reset come back as the action.
/// `current`: the search is of the puzzle as it is now; `can_search`: the puzzle has no
/// problems.
pub(super) fn left_panel(
    ui: &mut egui::Ui,
    app: &mut Session,
    current: bool,
    can_search: bool,
    human: Option<(usize, f64)>,
) -> Option<Action> {
    let mut action = None;
    egui::Panel::left("subgoal search")
        .default_size(300.0)
        .show(ui, |ui| {
            ui.heading("Search");
            search_settings(app, ui);
            ui.separator();
            action = search_controls(app, ui, current, can_search);
            if let Some((carries, length)) = human {
                ui.label(format!(
                    "human (demonstrated): {carries} pick-places, {length:.2} m, validated"
                ));
            }
            ui.separator();
            tree(app, ui);
            playback(app, ui);
        });
    action
}

fn search_settings(app: &mut Session, ui: &mut egui::Ui) {
    let before = (app.config.clone(), app.seed);
    let mut preset = Preset::of(&app.config);
    egui::ComboBox::from_label("Method")
        .selected_text(app.config.name())
        .show_ui(ui, |ui| {
            for p in Preset::ALL {
                ui.selectable_value(&mut preset, Some(p), p.name());
            }
        });
    if let Some(p) = preset
        && Some(p) != Preset::of(&app.config)
    {
        let motion = app.config.sub.motion;
        app.config = p.config();
        app.config.sub.motion = motion;
    }
    if app.config.method != crate::search::Method::Mbts {
        ui.horizontal(|ui| {
            ui.checkbox(&mut app.config.filter, "Filter")
                .on_hover_text("keep the candidates whose hypothetical configuration scores best");
            ui.checkbox(&mut app.config.prio, "Prio")
                .on_hover_text("select configurations by score");
            ui.checkbox(&mut app.config.reject, "Reject")
                .on_hover_text("at most two similar configurations");
        });
    }
    ui.horizontal(|ui| {
        let l = ui.label("Seed");
        ui.add(DragValue::new(&mut app.seed)).labelled_by(l.id);
        let l = ui.label("Run budget");
        ui.add(
            DragValue::new(&mut app.run_budget)
                .range(1.0..=86_400.0)
                .speed(1.0)
                .suffix(" s"),
        )
        .labelled_by(l.id)
        .on_hover_text("search time one Run may use before it pauses");
    });
    if (app.config.clone(), app.seed) != before
        && app
            .stepper
            .as_ref()
            .is_some_and(|s| s.counts.iterations > 0)
    {
        ui.label(RichText::new("settings changed: Reset to apply").italics());
    }
}

fn search_controls(
    app: &mut Session,
    ui: &mut egui::Ui,
    current: bool,
    can_search: bool,
) -> Option<Action> {
    let mut action = None;
    let stale = app.stepper.is_some() && !current;
    let running = app.stepper.as_ref().is_some_and(|s| s.running);
    let ended = app
        .stepper
        .as_ref()
        .is_some_and(|s| current && s.status != Status::Running);
    ui.horizontal(|ui| {
        if ui
            .add_enabled(can_search && !running && !ended, egui::Button::new("Step"))
            .on_hover_text("one iteration of Alg. 1")
            .clicked()
        {
            action = Some(Action::Step);
        }
        if running {
            if ui.button("Pause").clicked() {
                action = Some(Action::Pause);
            }
        } else if ui
            .add_enabled(can_search && !ended, egui::Button::new("Run"))
            .clicked()
        {
            action = Some(Action::Run);
        }
        if ui
            .add_enabled(can_search, egui::Button::new("Reset"))
            .on_hover_text("a fresh search of the puzzle as it is now")
            .clicked()
        {
            action = Some(Action::Reset);
        }
    });
    if !can_search {
        ui.label("fix the puzzle's problems to search");
    }
    if stale {
        ui.label(RichText::new("the puzzle changed since this search started").italics());
    }
    if let Some(s) = &app.stepper {
        ui.label(format!(
            "iteration {}   configurations {}   time {:.3} s",
            s.counts.iterations,
            s.nodes.len(),
            s.elapsed.as_secs_f64()
        ));
        ui.label(format!(
            "subproblems {} tried, {} solved",
            s.counts.subproblems, s.counts.solved_subproblems
        ));
        let status = match &s.status {
            Status::Running if s.running => "running".to_string(),
            Status::Running if s.held() => "paused inside an iteration".to_string(),
            Status::Running => "paused".to_string(),
            Status::Solved(p) => format!(
                "solved: {} pick-places, {:.2} m, validated",
                p.carries(),
                p.length()
            ),
            Status::Exhausted => "exhausted: no plan".to_string(),
            Status::Capped => format!(
                "stopped at the cap of {} configurations: no plan",
                s.nodes.len()
            ),
        };
        ui.label(RichText::new(status).strong());
    }
    if let Some(a) = plan_choice(app, ui) {
        action = Some(a);
    }
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut app.overlays.raw, "raw");
        ui.checkbox(&mut app.overlays.kept, "kept");
        ui.checkbox(&mut app.overlays.density, "density");
        ui.checkbox(&mut app.overlays.failed, "failed");
        ui.checkbox(&mut app.overlays.edges, "edges");
    });
    action
}

/// Once solved: the optimized plan's quality, the anytime improvement (Improve for a budget,
/// Pause, and its best plan's quality), and the choice of the plan played back (the best one,
/// or the search's own).
fn plan_choice(app: &mut Session, ui: &mut egui::Ui) -> Option<Action> {
    let mut action = None;
    let Some(s) = &mut app.stepper else {
        return None;
    };
    let o = s.optimized.as_deref()?;
    s.raw_plan()?;
    ui.label(format!(
        "optimized: {} pick-places, {:.2} m (in {:.3} s)",
        o.optimized.carries,
        o.optimized.length,
        o.time.as_secs_f64()
    ));
    ui.horizontal(|ui| {
        if s.improving {
            if ui.button("Pause").clicked() {
                action = Some(Action::Pause);
            }
        } else if ui
            .button("Improve")
            .on_hover_text("keep looking for plans with fewer pick-places, then shorter")
            .clicked()
        {
            action = Some(Action::Improve);
        }
        ui.add(
            egui::DragValue::new(&mut app.improve_budget)
                .range(0.0..=3600.0)
                .suffix(" s"),
        );
    });
    if let Some((p, rounds)) = &s.improved {
        ui.label(format!(
            "improved: {} pick-places, {:.2} m after {rounds} rounds",
            p.carries(),
            p.length()
        ));
    }
    if ui
        .checkbox(&mut s.show_raw, "play back the raw plan")
        .changed()
        && let Some(plan) = s.plan().cloned()
    {
        app.playback = Some(super::playback::Playback::new(&s.puzzle, plan));
    }
    action
}

fn tree(app: &mut Session, ui: &mut egui::Ui) {
    let Some(s) = &app.stepper else {
        ui.label("Step or Run to search the puzzle.");
        return;
    };
    ui.label(RichText::new("Configurations (click to show)").strong());
    let rows = tree_rows(&s.nodes);
    let names: Vec<String> = s.puzzle.objects.iter().map(|o| o.name.clone()).collect();
    let mut clicked = None;
    let row_h = ui.text_style_height(&egui::TextStyle::Body) + 2.0;
    egui::ScrollArea::vertical()
        .id_salt("subgoal tree")
        .max_height(ui.available_height() * 0.55)
        .auto_shrink([false, true])
        .show_rows(ui, row_h, rows.len(), |ui, range| {
            for &(n, depth) in &rows[range] {
                let node = &s.nodes[n];
                let via = node.parent.as_ref().map_or(String::new(), |(_, step)| {
                    format!(
                        " <- {}",
                        names.get(step.grasp.object).map_or("?", String::as_str)
                    )
                });
                let text = format!(
                    "{}x{n}  s={:.3}  v={}{via}",
                    "  ".repeat(depth.min(40)),
                    node.score,
                    node.visits
                );
                let shown = app.view_node == Some(n);
                if ui.selectable_label(shown, text).clicked() {
                    clicked = Some(n);
                }
            }
        });
    if let Some(n) = clicked {
        app.view_node = if app.view_node == Some(n) {
            None
        } else {
            Some(n)
        };
        if let Some(pb) = &mut app.playback {
            pb.active = false;
        }
    }
    let s = app.stepper.as_ref().expect("checked above");
    if let Some(n) = app.view_node.filter(|n| *n < s.nodes.len()) {
        ui.label(format!("x{n}: {} failed subproblems", s.failures[n].len()));
        egui::ScrollArea::vertical()
            .id_salt("subgoal failures")
            .max_height(100.0)
            .show(ui, |ui| {
                for f in &s.failures[n] {
                    ui.label(format!(
                        "{} to ({:.2}, {:.2}): {}",
                        names.get(f.object).map_or("?", String::as_str),
                        f.z.x,
                        f.z.y,
                        f.reason
                    ));
                }
            });
        if ui.button("Back to editing (Esc)").clicked() {
            app.view_node = None;
        }
    }
    egui::CollapsingHeader::new("Log").show(ui, |ui| {
        egui::ScrollArea::vertical()
            .id_salt("subgoal log")
            .max_height(160.0)
            .stick_to_bottom(true)
            .show(ui, |ui| {
                for l in s.log.iter().rev().take(200).rev() {
                    ui.label(RichText::new(l).small());
                }
            });
    });
}

fn playback(app: &mut Session, ui: &mut egui::Ui) {
    let Some(pb) = &mut app.playback else {
        return;
    };
    ui.separator();
    ui.label(RichText::new("Plan").strong());
    ui.horizontal(|ui| {
        ui.checkbox(&mut pb.active, "Show");
        let label = if pb.playing { "Pause" } else { "Play" };
        if ui.button(label).clicked() {
            if !pb.playing && pb.time >= pb.duration() {
                pb.time = 0.0;
            }
            pb.playing = !pb.playing;
            pb.active = true;
        }
        let l = ui.label("speed");
        ui.add(
            DragValue::new(&mut pb.speed)
                .range(0.1..=20.0)
                .speed(0.05)
                .suffix("x"),
        )
        .labelled_by(l.id);
    });
    let d = pb.duration();
    if ui
        .add(
            egui::Slider::new(&mut pb.time, 0.0..=d)
                .suffix(" s")
                .text("time"),
        )
        .changed()
    {
        pb.active = true;
    }
    ui.label(format!(
        "{} segments, {:.2} m, {} carries",
        pb.plan.segments.len(),
        pb.plan.length(),
        pb.plan.carries()
    ));
    if pb.active {
        app.view_node = None;
    }
}
