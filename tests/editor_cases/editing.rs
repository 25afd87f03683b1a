//! Editing like a drawing program, through the real UI: rubber band and Shift+click
//! selection, group delete and move, nudging, duplicate, copy / paste between two windows, the
//! rotation handle, edge snapping with the free-width readout, and recovery of autosaved work.

use super::*;

/// The puzzle file's agent diameter, meters.
fn diameter(h: &Harness<'_, EditorApp>) -> f64 {
    2.0 * h.state().edit.doc.puzzle().agent.radius
}

fn shift(h: &mut Harness<'_, EditorApp>, down: bool) {
    let m = if down {
        Modifiers::SHIFT
    } else {
        Modifiers::NONE
    };
    h.event(Event::ModifiersChanged(m));
    h.step();
}

#[test]
fn a_rubber_band_selects_what_it_encloses_shift_click_adds_and_delete_then_undo_restores() {
    let dir = tmp_dir("band");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    let before = h.state().edit.doc.puzzle().clone();
    // The goal corner: two blocks and the goal region lie wholly inside, no wall does.
    drag(&mut h, [0.6, 0.6], [1.995, 1.995]);
    let sel = h.state().edit.selection.clone();
    let want = [Selection::Object(2), Selection::Object(3), Selection::Goal];
    assert_eq!(sel.len(), 3, "{sel:?}");
    assert!(want.iter().all(|&s| sel.contains(s)), "{sel:?}");
    shift(&mut h, true);
    click(&mut h, before.objects[4].shape.center);
    shift(&mut h, false);
    assert_eq!(h.state().edit.selection.len(), 4);
    assert_eq!(
        h.state().edit.selection.primary(),
        Some(Selection::Object(4))
    );
    h.key_press(Key::Delete);
    h.run_steps(2);
    let p = h.state().edit.doc.puzzle().clone();
    let names: Vec<&str> = p.objects.iter().map(|o| o.name.as_str()).collect();
    assert_eq!(names, ["pen_north", "pen_east"], "the goal region stays");
    assert_eq!(p.goal, before.goal);
    assert_eq!(p.walls, before.walls);
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run_steps(2);
    assert_eq!(h.state().edit.doc.puzzle(), &before, "one undo step");
}

#[test]
fn dragging_one_of_a_selection_moves_all_and_arrow_keys_nudge_by_the_grid_step() {
    let dir = tmp_dir("group-move");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    let before = h.state().edit.doc.puzzle().clone();
    click(&mut h, before.objects[0].shape.center);
    shift(&mut h, true);
    click(&mut h, before.objects[1].shape.center);
    shift(&mut h, false);
    // On the grid: pen_north's center is off it, so grab pen_east (on the grid).
    let grab = before.objects[1].shape.center;
    drag(&mut h, grab, [grab[0] + 0.3, grab[1] + 0.2]);
    let p = h.state().edit.doc.puzzle().clone();
    for k in [0, 1] {
        let (a, b) = (before.objects[k].shape.center, p.objects[k].shape.center);
        assert!(
            (b[0] - a[0] - 0.3).abs() < 1e-9 && (b[1] - a[1] - 0.2).abs() < 1e-9,
            "object {k}: {a:?} -> {b:?}"
        );
    }
    assert_eq!(p.objects[2], before.objects[2], "unselected parts stay");
    let step = h.state().edit.canvas.step;
    h.key_press(Key::ArrowLeft);
    h.run_steps(1);
    h.key_press(Key::ArrowUp);
    h.run_steps(2);
    let q = h.state().edit.doc.puzzle().clone();
    for k in [0, 1] {
        let (a, b) = (p.objects[k].shape.center, q.objects[k].shape.center);
        assert!(
            (a[0] - step - b[0]).abs() < 1e-9 && (b[1] - a[1] - step).abs() < 1e-9,
            "{a:?} -> {b:?}"
        );
    }
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run_steps(2);
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run_steps(2);
    assert_eq!(
        h.state().edit.doc.puzzle(),
        &p,
        "each nudge is one undo step"
    );
}

/// The text the editor put on the clipboard in its last frames, if any.
fn copied(h: &mut Harness<'_, EditorApp>) -> Option<String> {
    for _ in 0..3 {
        h.step();
        let found = h
            .output()
            .platform_output
            .commands
            .iter()
            .find_map(|c| match c {
                egui::OutputCommand::CopyText(t) => Some(t.clone()),
                _ => None,
            });
        if found.is_some() {
            return found;
        }
    }
    None
}

#[test]
fn duplicate_adds_renamed_copies_and_copy_pastes_into_a_second_window() {
    let dir = tmp_dir("copy");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    let before = h.state().edit.doc.puzzle().clone();
    click(&mut h, before.objects[0].shape.center);
    h.key_press_modifiers(Modifiers::COMMAND, Key::D);
    h.run_steps(2);
    let p = h.state().edit.doc.puzzle().clone();
    assert_eq!(p.objects.len(), before.objects.len() + 1);
    let copy = p.objects.last().unwrap();
    assert_ne!(copy.name, before.objects[0].name);
    assert_eq!(copy.shape.size, before.objects[0].shape.size);
    assert!(!copy.goal);
    assert_eq!(
        h.state().edit.selection,
        Selected::only(Some(Selection::Object(p.objects.len() - 1))),
        "the copy is selected"
    );
    // Copy the cube (the goal object) and a wall in one window, paste in another.
    click(&mut h, before.objects[4].shape.center);
    shift(&mut h, true);
    click(&mut h, [0.0, -2.05]);
    shift(&mut h, false);
    h.event(Event::Copy);
    let text = copied(&mut h).expect("the selection went to the clipboard");
    assert!(
        text.contains("[[walls]]") && text.contains("[[objects]]"),
        "{text}"
    );
    let other_dir = tmp_dir("copy-other");
    let other = copy_puzzle("free-cube.toml", &other_dir);
    let mut g = editor(&other);
    let target = g.state().edit.doc.puzzle().clone();
    let at = screen(&g, [-0.5, 0.5]);
    move_to(&mut g, at);
    g.event(Event::Paste(text));
    g.run_steps(2);
    let q = g.state().edit.doc.puzzle().clone();
    assert_eq!(q.walls.len(), target.walls.len() + 1);
    assert_eq!(q.objects.len(), target.objects.len() + 1);
    assert_eq!(
        q.objects.iter().filter(|o| o.goal).count(),
        1,
        "one goal object"
    );
    assert_eq!(
        g.state().edit.selection.len(),
        2,
        "the pasted parts are selected"
    );
    // Centered on the pointer (on the grid).
    let w = q.walls.last().unwrap().shape;
    let o = q.objects.last().unwrap().shape;
    let mid_x = (w.center[0] - w.size[0] / 2.0).min(o.center[0] - o.size[0] / 2.0)
        + (w.center[0] + w.size[0] / 2.0).max(o.center[0] + o.size[0] / 2.0);
    assert!(
        (mid_x / 2.0 + 0.5).abs() <= 0.05 + 1e-9,
        "pasted at {w:?} / {o:?}"
    );
    g.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    g.run_steps(2);
    assert_eq!(g.state().edit.doc.puzzle(), &target);
    // Text that is not a puzzle is refused with its line, and changes nothing.
    g.event(Event::Paste("format = 1\nname = [\n".into()));
    g.run_steps(2);
    let e = g.state().error().unwrap_or_default().to_string();
    assert!(e.contains("clipboard:2"), "names the line: {e}");
    assert_eq!(g.state().edit.doc.puzzle(), &target);
}

#[test]
fn the_rotation_handle_turns_a_box_and_shift_snaps_to_15_degrees() {
    let dir = tmp_dir("rotate");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    let b = h.state().edit.doc.puzzle().objects[4].shape;
    click(&mut h, b.center);
    let handle = {
        let s = h.state();
        s.edit.canvas.rotation_handle(&b).0
    };
    // Drag the handle to 40 degrees clockwise from straight up.
    let r = 0.6;
    let a = (-40f64).to_radians();
    let to = [b.center[0] - r * a.sin(), b.center[1] + r * a.cos()];
    drag(&mut h, handle, to);
    let got = h.state().edit.doc.puzzle().objects[4].shape;
    assert!(
        (got.angle.to_degrees() + 40.0).abs() < 0.5,
        "{}",
        got.angle.to_degrees()
    );
    assert_eq!(got.center, b.center, "turned about its center");
    assert_eq!(got.size, b.size);
    // With Shift: the nearest multiple of 15 degrees, here 75.
    let handle = h.state().edit.canvas.rotation_handle(&got).0;
    let a = 71f64.to_radians();
    let to = [b.center[0] - r * a.sin(), b.center[1] + r * a.cos()];
    shift(&mut h, true);
    drag(&mut h, handle, to);
    shift(&mut h, false);
    let snapped = h.state().edit.doc.puzzle().objects[4]
        .shape
        .angle
        .to_degrees();
    assert!((snapped - 75.0).abs() < 1e-9, "{snapped}");
}

#[test]
fn edge_snapping_draws_an_exact_agent_width_gap_and_the_panel_reads_it() {
    let dir = tmp_dir("snap");
    let path = copy_puzzle("free-cube.toml", &dir);
    let mut h = editor(&path);
    h.state_mut().edit.canvas.snap = false;
    h.state_mut().edit.canvas.snap_edges = true;
    h.get_by_label("Wall").click();
    h.run_steps(2);
    let d = diameter(&h);
    // A wall along the south arena wall, its top edge drawn a few mm off one agent diameter
    // above the arena wall's top edge (y = -2.0).
    drag(&mut h, [-1.0, -2.0 + d + 0.003], [0.5, -2.0 + d + 0.2]);
    let p = h.state().edit.doc.puzzle().clone();
    let w = p.walls.last().unwrap().shape;
    let bottom = w.center[1] - w.size[1] / 2.0;
    assert!(
        (bottom - (-2.0 + d)).abs() < 1e-9,
        "bottom edge at {bottom}"
    );
    h.get_by_label("Select").click();
    h.run_steps(2);
    click(&mut h, [0.0, -2.05]);
    shift(&mut h, true);
    click(&mut h, [0.0, bottom + 0.1]);
    shift(&mut h, false);
    assert_eq!(h.state().edit.selection.len(), 2);
    let label = format!("Free width {d:.4} m: the agent ({d:.3} m) fits");
    h.get_by_label(&label);
}

#[test]
fn autosaved_work_is_offered_after_the_window_is_dropped_unsaved_and_restores() {
    let dir = tmp_dir("recover");
    let path = copy_puzzle("free-cube.toml", &dir);
    let config = dir.join("config");
    let _ = std::fs::remove_dir_all(&config);
    let open = |config: &Path| {
        let (doc, _) = Document::open(&path).expect("opens");
        let config = config.to_path_buf();
        let mut h = Harness::builder()
            .with_size(egui::vec2(1280.0, 820.0))
            .build_eframe(move |cc| EditorApp::new(cc, doc, Some(config)));
        h.run_steps(3);
        h
    };
    let mut h = open(&config);
    assert!(h.state().recovery_offer().is_none());
    h.state_mut().set_autosave_every(Duration::ZERO);
    let cube = h.state().edit.doc.puzzle().objects[0].shape.center;
    drag(&mut h, cube, [cube[0] - 0.5, cube[1] + 0.5]);
    h.run_steps(2);
    let edited = h.state().edit.doc.puzzle().clone();
    assert!(h.state().edit.doc.dirty());
    drop(h);
    // The file on disk is untouched; the next window offers the edits.
    let mut h = open(&config);
    let offer = h.state().recovery_offer().expect("an offer").puzzle.clone();
    assert_eq!(offer, edited);
    // Shortcuts wait for the answer: R does not start a demonstration under the dialog.
    h.key_press(Key::R);
    h.run_steps(2);
    assert!(!h.state().edit.demonstrating());
    h.get_by_label("Restore").click();
    h.run_steps(2);
    assert_eq!(h.state().edit.doc.puzzle(), &edited);
    assert!(
        h.state().edit.doc.dirty(),
        "restored work is unsaved until saved"
    );
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run_steps(3);
    drop(h);
    let h = open(&config);
    assert!(
        h.state().recovery_offer().is_none(),
        "saved: nothing to recover"
    );
    assert_eq!(h.state().edit.doc.puzzle(), &edited);
}

/// A primary-button drag through `points` (world meters), each leg in moves of at most 5 cm.
fn drag_through(h: &mut Harness<'_, EditorApp>, points: &[[f64; 2]]) {
    let Some(first) = points.first() else {
        return;
    };
    let s0 = screen(h, *first);
    move_to(h, s0);
    press(h, s0, true);
    for w in points.windows(2) {
        let n = (((w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])) / 0.05)
            .ceil()
            .max(1.0) as usize;
        for k in 1..=n {
            let t = k as f64 / n as f64;
            let p = [
                w[0][0] + (w[1][0] - w[0][0]) * t,
                w[0][1] + (w[1][1] - w[0][1]) * t,
            ];
            let s = screen(h, p);
            move_to(h, s);
        }
    }
    let last = screen(h, *points.last().unwrap_or(first));
    press(h, last, false);
    h.run_steps(2);
}

fn demo_agent(h: &Harness<'_, EditorApp>) -> [f64; 2] {
    h.state()
        .edit
        .demo
        .as_ref()
        .expect("a demonstration")
        .demo
        .agent()
}

#[test]
fn a_demonstration_by_drag_and_clicks_is_a_valid_plan_and_keeps_its_hum_subgoal() {
    let dir = tmp_dir("demo");
    let path = copy_puzzle("free-cube.toml", &dir);
    let mut h = editor(&path);
    let p = h.state().edit.doc.puzzle().clone();
    h.key_press(Key::R);
    h.run_steps(2);
    assert_eq!(h.state().edit.tool, Tool::Demonstrate);
    let c = p.objects[0].shape.center;
    // Drag the agent past the cube and to its east face; then click the cube.
    let a = demo_agent(&h);
    drag_through(&mut h, &[a, [c[0] + 0.4, c[1] + 0.6], [c[0] + 0.4, c[1]]]);
    click(&mut h, c);
    let d = &h.state().edit.demo.as_ref().unwrap().demo;
    assert_eq!(
        d.carried(),
        Some(0),
        "picked: {:?}",
        h.state().edit.demo.as_ref().unwrap().message
    );
    // Carry it into the goal: the agent stays east of the cube.
    let a = demo_agent(&h);
    let off = [c[0] - a[0], c[1] - a[1]];
    let g = p.goal.center;
    drag_through(
        &mut h,
        &[a, [a[0], g[1] - off[1]], [g[0] - off[0], g[1] - off[1]]],
    );
    click(&mut h, [g[0], g[1]]);
    let mode = h.state().edit.demo.as_ref().unwrap().clone();
    assert_eq!(mode.demo.carried(), None, "put down");
    assert!(mode.verdict.solves, "{:?}", mode.verdict);
    let plan = mode.demo.plan();
    let summary = subgoal::plan::validate(&p, &plan).expect("the validator accepts it");
    assert_eq!(summary.carries, 1);
    // The human plan is shown beside the planner's.
    h.get_by_label_contains("human (demonstrated): 1 pick-places");
    // Undo in Demonstrate mode takes back the place, not a puzzle edit.
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run_steps(2);
    assert_eq!(
        h.state().edit.demo.as_ref().unwrap().demo.carried(),
        Some(0)
    );
    assert_eq!(h.state().edit.doc.puzzle(), &p);
    click(&mut h, [g[0], g[1]]);
    assert!(h.state().edit.demo.as_ref().unwrap().verdict.solves);
    // Keep the place as the puzzle's Hum subgoal; save the plan; both read back.
    h.get_by_label("Keep 1 as Hum subgoals").click();
    h.run_steps(2);
    let hums = h.state().edit.doc.puzzle().hum_subgoals.clone();
    assert_eq!(hums.len(), 1);
    assert_eq!(hums[0].object.as_deref(), Some("cube"));
    assert!(p.goal.contains(hums[0].position), "{hums:?}");
    let plan_file = dir.join("demo-plan.json");
    h.state_mut().apply(subgoal::app::Action::Chosen(
        subgoal::app::files::Purpose::SavePlan,
        plan_file.clone(),
    ));
    let read = subgoal::plan::Plan::load(&plan_file).expect("reads back");
    assert_eq!(read, plan);
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run_steps(2);
    let saved = subgoal::puzzle::load(&path)
        .expect("saved puzzle loads")
        .puzzle;
    assert_eq!(saved.hum_subgoals, hums);
}
