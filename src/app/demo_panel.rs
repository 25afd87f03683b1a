//! The demonstration's part of the properties panel: what the agent carries, the plan so far
//! (pick-places, length, the validator's word) and what can be done with it.

use egui::RichText;

use super::action::Action;
use super::editing::Editing;
use super::files::Purpose;

/// The demonstration section, shown while the Demonstrate tool is on.
pub(super) fn demo_section(ui: &mut egui::Ui, edit: &Editing) -> Option<Action> {
    let d = edit.demo.as_ref()?;
    let mut action = None;
    ui.heading("Demonstration");
    ui.label("Drag the agent or use the arrow keys; click an object it touches to pick it, click again to put it down.");
    let p = d.demo.puzzle();
    let holding = d
        .demo
        .carried()
        .map_or_else(|| "nothing".to_string(), |i| p.objects[i].name.clone());
    ui.label(format!("carrying: {holding}"));
    let v = &d.verdict;
    ui.label(format!("{} pick-places, {:.2} m", v.carries, v.length));
    match &v.motion {
        Ok(()) if v.solves => {
            ui.label(RichText::new("valid plan: the goal is reached").strong());
        }
        Ok(()) => {
            ui.label("valid so far; the goal is not reached yet");
        }
        Err(e) => {
            ui.label(
                RichText::new(format!("not valid: {e}"))
                    .color(egui::Color32::from_rgb(180, 20, 20)),
            );
        }
    }
    if let Some(m) = &d.message {
        ui.label(RichText::new(m).italics());
    }
    let mut every = d.every_object;
    if ui
        .checkbox(&mut every, "Places of every object become Hum subgoals")
        .changed()
    {
        action = Some(Action::DemoEveryObject(every));
    }
    let hums = d.demo.hum_subgoals(d.every_object).len();
    ui.horizontal_wrapped(|ui| {
        if ui
            .add_enabled(d.can_undo(), egui::Button::new("Undo step"))
            .on_hover_text("Ctrl+Z in Demonstrate mode")
            .clicked()
        {
            action = Some(Action::DemoUndo);
        }
        if ui.button("Restart").clicked() {
            action = Some(Action::DemoRestart);
        }
        if ui.button("Play back").clicked() {
            action = Some(Action::DemoPlay);
        }
        if ui.button("Save plan...").clicked() {
            action = Some(Action::Choose(Purpose::SavePlan));
        }
    });
    ui.horizontal_wrapped(|ui| {
        if ui
            .add_enabled(
                hums > 0,
                egui::Button::new(format!("Keep {hums} as Hum subgoals")),
            )
            .on_hover_text(
                "Replace the demonstrated objects' Hum subgoals in the puzzle by these places",
            )
            .clicked()
        {
            action = Some(Action::DemoKeep);
        }
        if ui
            .add_enabled(hums > 0, egui::Button::new("Save demo file..."))
            .on_hover_text(
                "For a scene file (.g): the Hum subgoals in a demo file beside it, for --demos",
            )
            .clicked()
        {
            action = Some(Action::Choose(Purpose::SaveDemos));
        }
    });
    ui.separator();
    action
}
