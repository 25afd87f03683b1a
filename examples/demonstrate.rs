//! Records a demonstration by driving the editor's real UI with egui_kittest input events (no
//! window): the agent is dragged with the pointer along a route, objects are clicked to pick
//! and to put them down, and the result is saved as a demo file (and a plan) through the
//! editor's own Save commands.
//!
//! The route is a plan file (docs/plan-format.md) read as waypoints: for each move the agent is
//! dragged through the path's points; for each carry the object is clicked, the agent dragged
//! through the path, and clicked again. The grasps in the file are not used: the editor's
//! demonstration picks the object where the agent touches it, and slides the agent along
//! what it runs into, so the recorded places are what the demonstration did, not the file's.
//!
//! ```text
//! cargo run --release --features gui --example demonstrate -- SCENE.g ROUTE.json OUT-demos.toml [OUT-plan.json]
//! ```

use std::path::PathBuf;

use anyhow::{Context, bail};
use egui::{Event, Modifiers, PointerButton, Pos2};
use egui_kittest::Harness;
use subgoal::app::files::Purpose;
use subgoal::app::{Action, EditorApp, document::Document};
use subgoal::plan::{Plan, Segment};

/// Longest pointer move while dragging, meters.
const POINTER_STEP: f64 = 0.02;

fn screen(h: &Harness<'_, EditorApp>, p: [f64; 2]) -> Pos2 {
    h.state().edit.canvas.to_screen(p)
}

fn button(h: &mut Harness<'_, EditorApp>, at: Pos2, pressed: bool) {
    h.event(Event::PointerButton {
        pos: at,
        button: PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    });
    h.step();
}

fn pointer(h: &mut Harness<'_, EditorApp>, at: Pos2) {
    h.event(Event::PointerMoved(at));
    h.step();
}

fn agent(h: &Harness<'_, EditorApp>) -> [f64; 2] {
    h.state()
        .edit
        .demo
        .as_ref()
        .map_or([f64::NAN; 2], |d| d.demo.agent())
}

/// Drags the agent from where it is through `points`.
fn drive(h: &mut Harness<'_, EditorApp>, points: &[[f64; 2]]) {
    let start = screen(h, agent(h));
    pointer(h, start);
    button(h, start, true);
    let mut at = agent(h);
    for &p in points {
        let n = ((p[0] - at[0]).hypot(p[1] - at[1]) / POINTER_STEP)
            .ceil()
            .max(1.0) as usize;
        for k in 1..=n {
            let t = k as f64 / n as f64;
            let q = [at[0] + (p[0] - at[0]) * t, at[1] + (p[1] - at[1]) * t];
            let s = screen(h, q);
            pointer(h, s);
        }
        at = p;
    }
    let end = screen(h, at);
    button(h, end, false);
    h.run_steps(2);
}

/// Clicks object `name` where the demonstration has it now.
fn click_object(h: &mut Harness<'_, EditorApp>, name: &str) -> anyhow::Result<()> {
    let d = &h
        .state()
        .edit
        .demo
        .as_ref()
        .context("no demonstration")?
        .demo;
    let i = d
        .puzzle()
        .object_index(name)
        .with_context(|| format!("no object {name}"))?;
    let c = d.pose().object(i).context("no position")?;
    let s = screen(h, c);
    pointer(h, s);
    button(h, s, true);
    button(h, s, false);
    h.run_steps(2);
    Ok(())
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scene, route, out, rest @ ..] = args.as_slice() else {
        bail!("usage: demonstrate SCENE ROUTE.json OUT-demos.toml [OUT-plan.json]");
    };
    let route = Plan::load(route.as_ref())?;
    let (doc, _) = Document::open(scene.as_ref())?;
    let mut h = Harness::builder()
        .with_size(egui::vec2(1400.0, 1000.0))
        .build_eframe(|cc| {
            // A scripted pointer: every move counts as a drag, however small.
            cc.egui_ctx
                .options_mut(|o| o.input_options.max_click_dist = 0.25);
            EditorApp::new(cc, doc, None)
        });
    h.run_steps(3);
    h.key_press(egui::Key::R);
    h.run_steps(2);
    for (k, seg) in route.segments.iter().enumerate() {
        match seg {
            Segment::Move { path } => drive(&mut h, path),
            Segment::Carry { object, path, .. } => {
                click_object(&mut h, object)?;
                let mode = h.state().edit.demo.as_ref().context("no demonstration")?;
                if mode.demo.carried().is_none() {
                    bail!(
                        "segment {k}: {object} was not picked: {}",
                        mode.message.clone().unwrap_or_default()
                    );
                }
                drive(&mut h, path);
                click_object(&mut h, object)?;
            }
        }
    }
    let mode = h.state().edit.demo.clone().context("no demonstration")?;
    let v = &mode.verdict;
    println!(
        "demonstration: {} pick-places, {:.2} m, valid: {}, reaches the goal: {}",
        v.carries,
        v.length,
        v.motion.is_ok(),
        v.solves
    );
    for (i, h) in mode.demo.hum_subgoals(mode.every_object).iter().enumerate() {
        println!(
            "  H{} {} at ({:.4}, {:.4})",
            i + 1,
            h.object.as_deref().unwrap_or("-"),
            h.position[0],
            h.position[1]
        );
    }
    if !v.solves {
        bail!("the demonstration does not reach the goal: {:?}", v.motion);
    }
    h.state_mut()
        .apply(Action::Chosen(Purpose::SaveDemos, PathBuf::from(out)));
    if let Some(plan_out) = rest.first() {
        h.state_mut()
            .apply(Action::Chosen(Purpose::SavePlan, PathBuf::from(plan_out)));
    }
    h.run_steps(2);
    if let Some(e) = h.state().error() {
        bail!("{e}");
    }
    println!("{}", h.state().notice().unwrap_or_default());
    Ok(())
}
