//! The editor driven through its real UI with egui_kittest (no window): pointer drags and
//! clicks on the canvas, toolbar buttons, keyboard shortcuts and dropped files.
#![cfg(feature = "gui")]

mod common;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui::{Event, Key, Modifiers, PointerButton, Pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use subgoal::app::EditorApp;
use subgoal::app::document::Document;
use subgoal::app::selection::Selected;
use subgoal::app::tools::{Selection, Tool};
use subgoal::search::{ForwardSearch, Preset};

/// A file dropped on the window.
#[derive(Debug)]
struct Dropped(PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

fn tmp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("subgoal-editor-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// A copy of one of the project's puzzles in a temporary folder, so that saves stay there.
fn copy_puzzle(name: &str, dir: &Path) -> PathBuf {
    let to = dir.join(name);
    std::fs::copy(Path::new("puzzles").join(name), &to).expect("copy");
    to
}

fn editor(path: &Path) -> Harness<'static, EditorApp> {
    let (doc, _) = Document::open(path).expect("opens");
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 820.0))
        .build_eframe(|cc| EditorApp::new(cc, doc, None));
    h.run_steps(3);
    h
}

fn screen(h: &Harness<'_, EditorApp>, p: [f64; 2]) -> Pos2 {
    h.state().edit.canvas.to_screen(p)
}

fn press(h: &mut Harness<'_, EditorApp>, at: Pos2, pressed: bool) {
    h.event(Event::PointerButton {
        pos: at,
        button: PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    });
    h.step();
}

fn move_to(h: &mut Harness<'_, EditorApp>, at: Pos2) {
    h.event(Event::PointerMoved(at));
    h.step();
}

/// A primary-button drag on the canvas from `a` to `b` (world meters), in several moves.
fn drag(h: &mut Harness<'_, EditorApp>, a: [f64; 2], b: [f64; 2]) {
    let (sa, sb) = (screen(h, a), screen(h, b));
    move_to(h, sa);
    press(h, sa, true);
    for k in 1..=4 {
        move_to(h, sa + (sb - sa) * (k as f32 / 4.0));
    }
    press(h, sb, false);
    h.run_steps(2);
}

fn click(h: &mut Harness<'_, EditorApp>, at: [f64; 2]) {
    let s = screen(h, at);
    move_to(h, s);
    press(h, s, true);
    press(h, s, false);
    h.run_steps(2);
}

#[test]
fn a_wall_drag_adds_one_wall_with_the_dragged_extent_and_undo_removes_it() {
    let dir = tmp_dir("wall");
    let path = copy_puzzle("free-cube.toml", &dir);
    let mut h = editor(&path);
    let before = h.state().edit.doc.puzzle().clone();
    h.get_by_label("Wall").click();
    h.run_steps(2);
    assert_eq!(h.state().edit.tool, Tool::Wall);
    // Grid points (snap is on, 5 cm steps).
    drag(&mut h, [-1.0, 0.5], [-0.5, 0.8]);
    let p = h.state().edit.doc.puzzle().clone();
    assert_eq!(
        p.walls.len(),
        before.walls.len() + 1,
        "exactly one wall added"
    );
    let w = p.walls.last().expect("a wall");
    assert!((w.shape.center[0] + 0.75).abs() < 1e-9, "{:?}", w.shape);
    assert!((w.shape.center[1] - 0.65).abs() < 1e-9, "{:?}", w.shape);
    assert!((w.shape.size[0] - 0.5).abs() < 1e-9, "{:?}", w.shape);
    assert!((w.shape.size[1] - 0.3).abs() < 1e-9, "{:?}", w.shape);
    assert!(h.state().edit.doc.dirty());
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run_steps(2);
    assert_eq!(
        h.state().edit.doc.puzzle(),
        &before,
        "undo restores the puzzle"
    );
    assert!(!h.state().edit.doc.dirty());
    h.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    h.run_steps(2);
    assert_eq!(
        h.state().edit.doc.puzzle().walls.len(),
        before.walls.len() + 1,
        "redo"
    );
}

#[test]
fn a_wall_drawn_over_the_goal_region_is_warned_about_live_and_undo_clears_it() {
    let dir = tmp_dir("warn");
    let path = copy_puzzle("free-cube.toml", &dir);
    let mut h = editor(&path);
    h.run_steps(2);
    assert!(h.state().edit.warnings.is_empty());
    h.get_by_label("Wall").click();
    h.run_steps(2);
    // The goal region is 0.3 m square at (-1.5, 1.5): the wall covers it and more.
    drag(&mut h, [-1.8, 1.2], [-1.2, 1.8]);
    h.run_steps(2);
    let warnings = h.state().edit.warnings.clone();
    assert!(
        warnings.iter().any(|w| w.starts_with("goal: no place")),
        "{warnings:?}"
    );
    let proof = warnings
        .iter()
        .find(|w| w.starts_with("cannot be solved: "))
        .unwrap_or_else(|| panic!("no proof in {warnings:?}"))
        .clone();
    // Shown in the properties panel, and the search is still allowed (warnings are no problems).
    h.get_by_label(&proof);
    assert!(h.state().edit.problems.is_empty());
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run_steps(2);
    assert!(h.state().edit.warnings.is_empty());
}

#[test]
fn a_hum_subgoal_placed_for_the_selected_object_is_saved_to_the_file() {
    let dir = tmp_dir("hum");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    let object = h.state().edit.doc.puzzle().objects[0].clone();
    let hums = h.state().edit.doc.puzzle().hum_subgoals.len();
    click(&mut h, object.shape.center);
    assert_eq!(
        h.state().edit.selection,
        Selected::only(Some(Selection::Object(0)))
    );
    h.key_press(Key::H);
    h.run_steps(2);
    assert_eq!(h.state().edit.tool, Tool::Hum);
    click(&mut h, [0.0, 0.25]);
    let p = h.state().edit.doc.puzzle().clone();
    assert_eq!(p.hum_subgoals.len(), hums + 1);
    let added = p.hum_subgoals.last().expect("added");
    assert_eq!(added.object.as_deref(), Some(object.name.as_str()));
    assert!(added.position[0].abs() < 1e-9 && (added.position[1] - 0.25).abs() < 1e-9);
    h.key_press_modifiers(Modifiers::COMMAND, Key::S);
    h.run_steps(2);
    assert!(
        !h.state().edit.doc.dirty(),
        "saved: {:?}",
        h.state().error()
    );
    let back = subgoal::puzzle::load(&path)
        .expect("the saved file loads")
        .puzzle;
    assert_eq!(back.hum_subgoals, p.hum_subgoals);
}

#[test]
fn step_runs_one_iteration_and_the_tree_lists_the_searched_configurations() {
    let dir = tmp_dir("step");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    h.get_by_label("Step").click();
    until_idle(&mut h, "the step");
    let app = h.state();
    let s = app.session.stepper.as_ref().expect("a search");
    assert_eq!(s.counts.iterations, 1, "one iteration of Alg. 1");
    // The same search, run here directly, reports the same configurations.
    let mut direct = ForwardSearch::new(
        app.edit.doc.puzzle().clone(),
        Preset::RndFpr.config(),
        app.session.seed,
    );
    direct.step();
    assert_eq!(direct.nodes().len(), s.nodes.len());
    assert!(s.nodes.len() > 1, "the first expansion adds configurations");
    for (a, b) in direct.nodes().iter().zip(&s.nodes) {
        assert_eq!(a.state, b.state);
        assert_eq!(a.visits, b.visits);
    }
    let rows: Vec<String> = s
        .nodes
        .iter()
        .enumerate()
        .map(|(n, node)| format!("x{n}  s={:.3}  v={}", node.score, node.visits))
        .collect();
    for r in &rows {
        assert!(
            h.query_by_label_contains(r).is_some(),
            "the tree shows '{r}'"
        );
    }
    // Clicking a configuration shows it on the canvas, where editing stops until Esc.
    h.get_by_label_contains(&rows[1]).click();
    h.run_steps(2);
    assert_eq!(h.state().session.view_node, Some(1));
    let walls = h.state().edit.doc.puzzle().walls.len();
    h.get_by_label("Wall").click();
    h.run_steps(2);
    drag(&mut h, [-1.0, 0.5], [-0.5, 0.8]);
    assert_eq!(
        h.state().edit.doc.puzzle().walls.len(),
        walls,
        "no edits while viewing x1"
    );
    h.key_press(Key::Escape);
    h.run_steps(2);
    assert_eq!(h.state().session.view_node, None);
}

/// Steps the harness until the search worker is idle (or panics after two minutes).
fn until_idle(h: &mut Harness<'_, EditorApp>, what: &str) {
    let end = Instant::now() + Duration::from_secs(120);
    h.run_steps(2);
    while h
        .state()
        .session
        .stepper
        .as_ref()
        .is_none_or(|s| s.busy() || s.nodes.is_empty())
    {
        assert!(Instant::now() < end, "{what} did not finish");
        std::thread::sleep(Duration::from_millis(10));
        h.step();
    }
    h.run_steps(3);
}

#[test]
fn a_solved_search_plays_the_optimized_or_raw_plan_and_improve_replaces_it_with_a_better_one() {
    let dir = tmp_dir("improve");
    let path = copy_puzzle("walled-goal.toml", &dir);
    let mut h = editor(&path);
    h.get_by_label("Run").click();
    until_idle(&mut h, "the run");
    let played = |h: &Harness<'_, EditorApp>| {
        h.state()
            .session
            .playback
            .as_ref()
            .map(|p| p.plan.clone())
            .expect("a plan is played back")
    };
    let (raw, optimized) = {
        let s = h.state().session.stepper.as_ref().expect("a search");
        let raw = s.raw_plan().expect("solved").clone();
        (raw, s.optimized.as_ref().expect("optimized").plan.clone())
    };
    assert_eq!(played(&h), optimized, "the optimized plan is played back");
    h.get_by_label("play back the raw plan").click();
    h.run_steps(3);
    assert_eq!(played(&h), raw, "the raw plan, once asked for");
    h.get_by_label("play back the raw plan").click();
    h.run_steps(3);
    assert_eq!(played(&h), optimized);
    // Improve, for a budget set in the panel's field (here directly).
    h.state_mut().session.improve_budget = 4.0;
    h.get_by_label("Improve").click();
    until_idle(&mut h, "the improvement");
    let s = h.state().session.stepper.as_ref().expect("a search");
    let (best, rounds) = s.improved.clone().expect("the improvement reported");
    assert!(rounds >= 1, "at least one round in 4 s");
    let puzzle = h.state().edit.doc.puzzle().clone();
    let q = subgoal::plan::validate(&puzzle, &best).expect("the best plan is valid");
    let o = subgoal::optimize::Quality::of(&optimized);
    assert!(q.carries <= o.carries && q.length <= o.length + 1e-9);
    let improved_lines = s
        .log
        .iter()
        .filter(|l| l.contains("improved in round"))
        .count();
    assert_eq!(
        best != optimized,
        improved_lines > 0,
        "every improvement is logged"
    );
    assert_eq!(played(&h), best, "the best plan is played back");
    assert!(
        h.query_by_label_contains(&format!("after {rounds} rounds"))
            .is_some(),
        "the panel shows the improvement"
    );
}

#[test]
fn unsaved_changes_are_kept_until_the_user_discards_them() {
    let dir = tmp_dir("unsaved");
    let path = copy_puzzle("free-cube.toml", &dir);
    let other = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    h.get_by_label("Wall").click();
    h.run_steps(2);
    drag(&mut h, [-1.0, 0.5], [-0.5, 0.8]);
    let edited = h.state().edit.doc.puzzle().clone();
    assert!(h.state().edit.doc.dirty());
    let drop = |h: &mut Harness<'_, EditorApp>| {
        h.input_mut()
            .dropped_files
            .push(std::sync::Arc::new(Dropped(other.clone())));
        h.run_steps(3);
    };
    drop(&mut h);
    assert!(h.query_by_label("Unsaved changes").is_some(), "asks first");
    h.get_by_label("Cancel").click();
    h.run_steps(2);
    assert_eq!(
        h.state().edit.doc.puzzle(),
        &edited,
        "cancel keeps the edit"
    );
    drop(&mut h);
    h.get_by_label("Discard").click();
    h.run_steps(2);
    assert_eq!(
        h.state().edit.doc.path(),
        Some(other.as_path()),
        "discard opens the file"
    );
    // The file on disk was never touched.
    let on_disk = subgoal::puzzle::load(&path).expect("loads").puzzle;
    assert_ne!(on_disk, edited);
}

#[test]
fn dropping_a_malformed_file_shows_the_error_and_keeps_the_puzzle() {
    let dir = tmp_dir("bad");
    let path = copy_puzzle("free-cube.toml", &dir);
    let mut h = editor(&path);
    let before = h.state().edit.doc.puzzle().clone();
    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        "format = 1\nname = \"x\"\n[agent]\nradius = \"big\"\n",
    )
    .expect("write");
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(bad.clone())));
    h.run_steps(3);
    let err = h
        .state()
        .error()
        .map(str::to_string)
        .expect("an error is shown");
    assert!(err.contains("bad.toml") && err.contains(":4"), "{err}");
    assert!(
        h.query_by_label_contains("cannot open").is_some(),
        "the error is on screen"
    );
    assert_eq!(h.state().edit.doc.puzzle(), &before);
    assert_eq!(h.state().edit.doc.path(), Some(path.as_path()));
}

fn near(px: &image::Rgba<u8>, want: [f32; 3], what: &str) {
    for k in 0..3 {
        let w = (want[k] * 255.0).round();
        assert!(
            (f32::from(px.0[k]) - w).abs() <= 4.0,
            "{what}: pixel {:?}, expected {want:?}",
            px.0
        );
    }
}

#[test]
fn the_canvas_paint_callback_draws_the_scene_in_the_window() {
    if common::renderer().is_none() {
        return;
    }
    let dir = tmp_dir("paint");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let (doc, _) = Document::open(&path).expect("opens");
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 820.0))
        .wgpu()
        .build_eframe(|cc| EditorApp::new(cc, doc, None));
    h.run_steps(3);
    let img = h.render().expect("renders");
    let p = h.state().edit.doc.puzzle().clone();
    let ppp = h.ctx.pixels_per_point();
    let px = |w: [f64; 2]| {
        let s = h.state().edit.canvas.to_screen(w);
        *img.get_pixel((s.x * ppp) as u32, (s.y * ppp) as u32)
    };
    let a = subgoal::render::scene::AGENT;
    near(&px(p.agent.start), [a[0], a[1], a[2]], "agent");
    let w = &p.walls[0];
    let wc = w.color.map(|c| c as f32);
    near(&px(w.shape.center), wc, "wall");
    // Off the object's center, where its name is written.
    let o = &p.objects[0];
    let (c, sz) = (o.shape.center, o.shape.size);
    let off_label = [c[0] + 0.35 * sz[0], c[1] - 0.35 * sz[1]];
    near(&px(off_label), o.color.map(|c| c as f32), "object");
}

#[test]
fn export_view_as_png_writes_the_canvas() {
    if common::renderer().is_none() {
        return;
    }
    let dir = tmp_dir("export");
    let path = copy_puzzle("free-cube.toml", &dir);
    let mut h = editor(&path);
    h.get_by_label("File").click();
    h.run_steps(2);
    h.get_by_label("Export view as PNG...").click();
    h.run_steps(2);
    h.get_by_label("Export").click();
    h.run_steps(2);
    let out = dir.join("free-cube.png");
    assert!(h.state().error().is_none(), "{:?}", h.state().error());
    let img = image::open(&out).expect("a PNG").to_rgba8();
    let r = h.state().edit.canvas.rect;
    assert_eq!(
        img.dimensions(),
        (r.width().round() as u32, r.height().round() as u32)
    );
    let p = h.state().edit.doc.puzzle().clone();
    let s = h.state().edit.canvas.to_screen(p.agent.start) - r.min;
    let a = subgoal::render::scene::AGENT;
    near(
        img.get_pixel(s.x as u32, s.y as u32),
        [a[0], a[1], a[2]],
        "agent in the export",
    );
}

#[test]
fn random_gestures_never_panic_and_undo_all_the_way_restores_the_puzzle() {
    for seed in [7, 11, 23, 42] {
        random_session(seed);
    }
}

/// 120 random tool choices, drags, clicks and keys (seeded), then undo until there is nothing
/// left to undo.
fn random_session(seed: u64) {
    use rand::{Rng, SeedableRng};
    let dir = tmp_dir(&format!("random-{seed}"));
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    let original = h.state().edit.doc.puzzle().clone();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let keys = [Key::Delete, Key::Escape, Key::Backspace];
    for _ in 0..120 {
        let at = |rng: &mut rand_chacha::ChaCha8Rng| {
            [rng.random_range(-2.2..2.2), rng.random_range(-2.2..2.2)]
        };
        match rng.random_range(0..10) {
            0..=1 => {
                let t = Tool::ALL[rng.random_range(0..Tool::ALL.len())];
                h.key_press(t.key());
                h.run_steps(1);
            }
            2..=5 => {
                let (a, b) = (at(&mut rng), at(&mut rng));
                drag(&mut h, a, b);
            }
            6..=7 => {
                let a = at(&mut rng);
                click(&mut h, a);
            }
            8 => {
                h.key_press(keys[rng.random_range(0..keys.len())]);
                h.run_steps(1);
            }
            _ => {
                let m = if rng.random_bool(0.5) {
                    Modifiers::COMMAND
                } else {
                    Modifiers::COMMAND | Modifiers::SHIFT
                };
                h.key_press_modifiers(m, Key::Z);
                h.run_steps(1);
            }
        }
    }
    // Back to editing: in Demonstrate mode Ctrl+Z undoes demonstration steps instead.
    h.key_press(Tool::Select.key());
    h.run_steps(1);
    let mut steps = 0;
    while h.state().edit.doc.can_undo() {
        h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
        h.run_steps(1);
        steps += 1;
    }
    assert!(steps >= 3, "seed {seed}: only {steps} undo steps");
    assert_eq!(
        h.state().edit.doc.puzzle(),
        &original,
        "seed {seed}: every change was undone"
    );
    assert!(!h.state().edit.doc.dirty());
}

#[test]
fn the_properties_panel_deletes_the_selection_and_a_problem_click_selects_its_subject() {
    let dir = tmp_dir("props");
    let path = copy_puzzle("four-blocks.toml", &dir);
    let mut h = editor(&path);
    let before = h.state().edit.doc.puzzle().clone();
    let object = before.objects[1].clone();
    click(&mut h, object.shape.center);
    assert_eq!(
        h.state().edit.selection,
        Selected::only(Some(Selection::Object(1)))
    );
    h.get_by_label("Delete object").click();
    h.run_steps(2);
    let p = h.state().edit.doc.puzzle().clone();
    assert_eq!(p.objects.len(), before.objects.len() - 1);
    assert!(p.objects.iter().all(|o| o.name != object.name));
    assert_eq!(h.state().edit.selection, Selected::none());
    h.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    h.run_steps(2);
    assert_eq!(h.state().edit.doc.puzzle(), &before, "one undo step");
    // Drag the agent onto an object: the problem names the agent, and clicking it selects it.
    drag(&mut h, before.agent.start, before.objects[0].shape.center);
    assert!(
        h.state()
            .edit
            .problems
            .iter()
            .any(|pr| pr.about == Some(Selection::Agent)),
        "{:?}",
        h.state().edit.problems
    );
    // Empty floor: nothing selected.
    click(&mut h, [0.3, -0.4]);
    assert_eq!(h.state().edit.selection, Selected::none());
    let message = h
        .state()
        .edit
        .problems
        .iter()
        .find(|pr| pr.about == Some(Selection::Agent))
        .map(|pr| pr.message.clone())
        .expect("an agent problem");
    h.get_by_label(&message).click();
    h.run_steps(2);
    assert_eq!(
        h.state().edit.selection,
        Selected::only(Some(Selection::Agent))
    );
}

#[path = "editor_cases/editing.rs"]
mod editing;
