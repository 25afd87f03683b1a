//! Malformed inputs give an error that names the file, line and field; never a panic.

mod common;

use std::path::{Path, PathBuf};

use subgoal::puzzle::{self, LoadError, rai};

fn base_toml() -> String {
    std::fs::read_to_string(common::own("walled-goal")).expect("reads")
}

fn toml_err(text: &str) -> LoadError {
    puzzle::from_toml_str(text, Path::new("bad.toml")).expect_err("must be rejected")
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .expect("needle present")
        + 1
}

#[test]
fn toml_truncated() {
    let t = base_toml();
    let cut = &t[..t.find("size = [0.78").expect("has block_a") + 10];
    let e = toml_err(cut);
    assert_eq!(e.path, PathBuf::from("bad.toml"));
    assert!(e.line.is_some(), "{e}");
    assert!(e.to_string().starts_with("bad.toml:"), "{e}");
}

#[test]
fn toml_wrong_type_names_line_and_field() {
    let t = base_toml().replacen("radius = 0.2", "radius = \"large\"", 1);
    let e = toml_err(&t);
    assert_eq!(e.line, Some(line_of(&t, "radius = \"large\"")), "{e}");
    assert_eq!(e.field.as_deref(), Some("agent.radius"), "{e}");
}

#[test]
fn toml_missing_goal_object() {
    let t = base_toml().replace("goal = true\n", "");
    let e = toml_err(&t);
    assert_eq!(e.field.as_deref(), Some("objects"), "{e}");
    assert!(e.message.contains("no goal object"), "{e}");
}

#[test]
fn toml_nan_and_negative_sizes_name_the_field() {
    let t = base_toml().replacen("size = [0.78, 0.2]", "size = [nan, 0.2]", 1);
    let e = toml_err(&t);
    assert_eq!(e.field.as_deref(), Some("objects[0].size"), "{e}");
    assert_eq!(e.line, Some(line_of(&t, "size = [nan, 0.2]")), "{e}");
    let t = base_toml().replacen("radius = 0.2", "radius = -0.2", 1);
    assert_eq!(toml_err(&t).field.as_deref(), Some("agent.radius"));
    let t = base_toml().replacen("start = [0.0, 0.0]", "start = [inf, 0.0]", 1);
    assert_eq!(toml_err(&t).field.as_deref(), Some("agent.start"));
}

#[test]
fn toml_semantic_errors() {
    // Unknown key, missing version, a future version.
    let t = base_toml().replacen("radius = 0.2", "radius = 0.2\nspeed = 3.0", 1);
    let e = toml_err(&t);
    assert_eq!(e.line, Some(line_of(&t, "speed")), "{e}");
    let t = base_toml().replacen("format = 1\n", "", 1);
    assert_eq!(toml_err(&t).field.as_deref(), Some("format"));
    let t = base_toml().replacen("format = 1", "format = 2", 1);
    assert!(toml_err(&t).message.contains("unsupported format version"));
    // A name used twice.
    let t = base_toml().replacen("name = \"block_b\"", "name = \"block_a\"", 1);
    let e = toml_err(&t);
    assert_eq!(e.field.as_deref(), Some("objects[1].name"), "{e}");
    // The agent starting inside a block.
    let t = base_toml().replacen("start = [0.0, 0.0]", "start = [-1.6, 1.1]", 1);
    let e = toml_err(&t);
    assert!(
        e.message
            .contains("starts in collision with object 'block_a'"),
        "{e}"
    );
    // Two objects overlapping.
    let t = base_toml().replacen("center = [1.2, -1.0]", "center = [-1.3, 1.1]", 1);
    assert!(toml_err(&t).message.contains("starts in collision"));
    // A Hum subgoal for an object that does not exist.
    let t = format!(
        "{}\n[[hum]]\nposition = [0.0, 0.0]\nobject = \"ghost\"\n",
        base_toml()
    );
    assert_eq!(toml_err(&t).field.as_deref(), Some("hum[2].object"));
}

fn g_err(text: &str) -> LoadError {
    let dir = std::env::temp_dir().join(format!("subgoal-malformed-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    rai::import_str(text, &dir.join("bad.g")).expect_err("must be rejected")
}

const SCENE: &str = "world { X:[0 0 .1] }
floor (world) { shape:ssBox, Q:[0 0 -0.05], size:[4.1 4.1 .1 .04], contact:1, logical:{table} }
outwall (world) { shape:ssBox, Q:[0 -2 0.2], size:[4.1 .1 0.4 .04], contact:1 }
egoJoint (world) { Q:[0 0 0.1] }
ego (egoJoint) { shape:ssCylinder, size:[.2 .2 .02], limits:[-4 4 -4 4], joint:transXY, contact:1 }
goal (floor) { shape:ssBox, Q:<t(-1.5 1.5 0)>, size:[0.2 0.2 .1 .005], contact:0, logical:{table} }
obj (floor) { shape:ssBox, Q:[1.5 -0.5 .15], size:[.3 .3 .2 .02], logical={ object }, contact:1 }
";

#[test]
fn g_reference_scene_imports() {
    let dir = std::env::temp_dir();
    let p = rai::import_str(SCENE, &dir.join("ok.g"))
        .expect("valid")
        .puzzle;
    assert_eq!(p.walls.len(), 1);
    assert_eq!(p.objects.len(), 1);
}

#[test]
fn g_truncated() {
    let cut = &SCENE[..SCENE.find("size:[.3").expect("obj size")];
    let e = g_err(cut);
    assert!(e.line.is_some(), "{e}");
    assert!(e.path.ends_with("bad.g"), "{e}");
    let e = g_err(&SCENE[..SCENE.len() - 20]);
    assert!(e.message.contains("before the end of the file"), "{e}");
}

#[test]
fn g_wrong_types_name_frame_and_key() {
    let e = g_err(&SCENE.replace("size:[.3 .3 .2 .02]", "size:'big'"));
    assert_eq!(e.field.as_deref(), Some("frame 'obj': size"), "{e}");
    assert_eq!(e.line, Some(7));
    let e = g_err(&SCENE.replace("Q:[0 -2 0.2]", "Q:[0 -2]"));
    assert_eq!(e.field.as_deref(), Some("frame 'outwall': Q"), "{e}");
    assert_eq!(e.line, Some(3));
    let e = g_err(&SCENE.replace("Q:<t(-1.5 1.5 0)>", "Q:<t(-1.5 x 0)>"));
    assert_eq!(e.field.as_deref(), Some("frame 'goal': Q"), "{e}");
}

#[test]
fn g_missing_goal_object_agent_or_goal() {
    assert!(
        g_err(&SCENE.replace("obj (floor)", "box (floor)"))
            .message
            .contains("no goal object")
    );
    assert!(
        g_err(&SCENE.replace("ego (egoJoint)", "agent (egoJoint)"))
            .message
            .contains("no agent")
    );
    assert!(
        g_err(&SCENE.replace("goal (floor)", "target (floor)"))
            .message
            .contains("no goal region")
    );
}

#[test]
fn g_nan_and_bad_numbers() {
    let e = g_err(&SCENE.replace("size:[.3 .3 .2 .02]", "size:[nan .3 .2 .02]"));
    assert_eq!(e.line, Some(7), "{e}");
    let e = g_err(&SCENE.replace("size:[.3 .3 .2 .02]", "size:[1e999 .3 .2 .02]"));
    assert!(e.field.as_deref().is_some_and(|f| f.contains("obj")), "{e}");
    let e = g_err(&SCENE.replace("size:[.3 .3 .2 .02]", "size:[.3 -.3 .2 .02]"));
    assert!(e.message.contains("positive"), "{e}");
}

#[test]
fn g_missing_include_names_the_including_line() {
    let e = g_err(&format!("Include 'nowhere.g'\n{SCENE}"));
    assert_eq!(e.line, Some(1));
    assert!(e.message.contains("nowhere.g"), "{e}");
}

#[test]
fn g_include_cycle_and_structure_errors() {
    let dir = std::env::temp_dir().join(format!("subgoal-cycle-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("a.g"), "Include 'b.g'\n").expect("writes");
    std::fs::write(dir.join("b.g"), "Include 'a.g'\n").expect("writes");
    let e = rai::import_file(&dir.join("a.g")).expect_err("cycle");
    assert!(e.message.contains("cycle"), "{e}");
    assert!(
        g_err(&SCENE.replace("obj (floor)", "obj (nowhere)"))
            .message
            .contains("unknown parent")
    );
    assert!(
        g_err(&format!("{SCENE}obj (floor) {{ }}\n"))
            .message
            .contains("second frame")
    );
    let tilted = SCENE.replace("Q:[0 -2 0.2]", "Q:<t(0 -2 0.2) d(90 1 0 0)>");
    assert!(g_err(&tilted).message.contains("tilted"));
    let e = g_err(&SCENE.replace(
        "egoJoint (world) { Q:[0 0 0.1] }",
        "egoJoint (world) { Q:[0 0 0.1] } @",
    ));
    assert_eq!(e.line, Some(4), "{e}");
}
