//! Property test: mutated benchmark scenes and puzzle files never make either parser panic;
//! whatever is accepted is a valid puzzle that saves and loads back.

mod common;

use std::path::{Path, PathBuf};

use proptest::prelude::*;
use subgoal::puzzle::{self, Puzzle, rai};

/// One edit of a text: at a relative position, delete some bytes, insert a token, or repeat a
/// slice.
#[derive(Debug, Clone)]
enum Edit {
    Delete(f64, usize),
    Insert(f64, &'static str),
    Repeat(f64, usize),
}

const TOKENS: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    "(",
    ")",
    "<",
    ">",
    ":",
    "=",
    ",",
    "'",
    "\"",
    "#",
    "\n",
    " ",
    "-",
    ".",
    "0",
    "1e308",
    "nan",
    "inf",
    "-1",
    "1e-320",
    "Include 'x.g'",
    "obj",
    "ego",
    "goal",
    "logical:{ object }",
    "contact:1",
    "shape:ssBox",
    "size:[]",
    "Q:<t(1 2",
    "d(90 0 0 1)",
    "X:[0 0 0]",
    "[[walls]]",
    "[[objects]]",
    "goal = true",
    "radius = 0.0",
    "size = [0.0, 0.0]",
    "angle = 1e300",
    "center = [1e300, 0.0]",
    "format = 1",
];

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (0.0..1.0f64, 1usize..40).prop_map(|(p, n)| Edit::Delete(p, n)),
        (0.0..1.0f64, proptest::sample::select(TOKENS)).prop_map(|(p, t)| Edit::Insert(p, t)),
        (0.0..1.0f64, 1usize..60).prop_map(|(p, n)| Edit::Repeat(p, n)),
    ]
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut b = text.as_bytes().to_vec();
    for e in edits {
        let at = |p: f64, len: usize| ((p * len as f64) as usize).min(len);
        match *e {
            Edit::Delete(p, n) => {
                let i = at(p, b.len());
                let j = (i + n).min(b.len());
                b.drain(i..j);
            }
            Edit::Insert(p, t) => {
                let i = at(p, b.len());
                b.splice(i..i, t.bytes());
            }
            Edit::Repeat(p, n) => {
                let i = at(p, b.len());
                let j = (i + n).min(b.len());
                let slice = b[i..j].to_vec();
                b.splice(j..j, slice);
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// Largest difference (radians) a rotation may come back with from a .g file, which stores it
/// as a quaternion: the yaw read back is `atan2` of its cosine and sine, exact only to rounding.
/// Per radian of the yaw written, too: the half angle's sine and cosine, and the whole turns
/// taken off in the comparison, are only as exact as the angle's last bits (a mutated yaw of
/// 8504 rad came back 1e-12 rad off).
const QUATERNION_YAW: f64 = 1e-12;

/// `back` with every angle that is within [`QUATERNION_YAW`] of `p`'s, up to whole turns,
/// replaced by `p`'s, so that only a real difference remains for the comparison: a quaternion
/// keeps no whole turns, so a yaw of -10.07 rad comes back as the same pose at 2.50 rad.
fn yaws_as_in(mut back: Puzzle, p: &Puzzle) -> Puzzle {
    let snap = |b: &mut f64, a: f64| {
        let turn = std::f64::consts::TAU;
        let d = *b - a;
        if (d - turn * (d / turn).round()).abs() <= QUATERNION_YAW * (1.0 + a.abs()) {
            *b = a;
        }
    };
    snap(&mut back.goal.angle, p.goal.angle);
    for (b, a) in back.walls.iter_mut().zip(&p.walls) {
        snap(&mut b.shape.angle, a.shape.angle);
    }
    for (b, a) in back.objects.iter_mut().zip(&p.objects) {
        snap(&mut b.shape.angle, a.shape.angle);
    }
    back
}

/// An accepted puzzle must be valid and survive both formats (TOML exactly, .g up to the
/// rounding of its quaternions).
fn accepted_is_sound(p: &Puzzle) {
    p.validate().expect("accepted puzzles are valid");
    let t = puzzle::to_toml_string(p).expect("writes TOML");
    let back = puzzle::from_toml_str(&t, Path::new("again.toml")).expect("reloads");
    assert_eq!(&back, p);
    for d in [rai::Dialect::Robotic, rai::Dialect::Benchmark] {
        let back =
            rai::import_str(&rai::to_g_string(p, d), Path::new("again.g")).expect("re-imports");
        assert_eq!(&yaws_as_in(back.puzzle, p), p, "{d:?}");
    }
}

fn inputs() -> (Vec<(PathBuf, String)>, Vec<String>) {
    let mut scenes = Vec::new();
    if let Some(dir) = common::benchmarks() {
        for f in common::scenes(&dir) {
            let text = std::fs::read_to_string(&f).expect("reads");
            scenes.push((f, text));
        }
    }
    let tomls = common::own_puzzles()
        .iter()
        .map(|f| std::fs::read_to_string(f).expect("reads"))
        .collect();
    (scenes, tomls)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_g_scenes_never_panic(which in 0usize..64, edits in proptest::collection::vec(edit(), 1..6)) {
        let (scenes, tomls) = inputs();
        if scenes.is_empty() {
            // Without the benchmark folder, mutate exports of the project's own puzzles.
            let p = puzzle::from_toml_str(&tomls[which % tomls.len()], Path::new("own.toml")).expect("own puzzle");
            let text = apply(&rai::to_g_string(&p, rai::Dialect::default()), &edits);
            if let Ok(i) = rai::import_str(&text, Path::new("mutated.g")) { accepted_is_sound(&i.puzzle) }
            return Ok(());
        }
        let (path, text) = &scenes[which % scenes.len()];
        // Keep the real path so that Include resolves.
        let mutated = apply(text, &edits);
        if let Ok(i) = rai::import_str(&mutated, path) { accepted_is_sound(&i.puzzle) }
    }

    #[test]
    fn mutated_toml_puzzles_never_panic(which in 0usize..64, edits in proptest::collection::vec(edit(), 1..6)) {
        let (_, tomls) = inputs();
        let mutated = apply(&tomls[which % tomls.len()], &edits);
        match puzzle::from_toml_str(&mutated, Path::new("mutated.toml")) {
            Ok(p) => accepted_is_sound(&p),
            Err(e) => prop_assert!(e.to_string().starts_with("mutated.toml"), "{}", e),
        }
    }
}

/// A yaw whole turns away from (-pi, pi] (a mutated file found one: -10.07 rad) is a pose the
/// .g file keeps as its quaternion: it comes back as the same wall, at the angle within one
/// turn, and the round trips accept it.
#[test]
fn a_yaw_of_whole_turns_more_comes_back_from_g_as_the_same_pose() {
    let mut p = puzzle::load(&common::own("walled-goal-rotated"))
        .expect("loads")
        .puzzle;
    p.walls[2].shape.angle -= 2.0 * std::f64::consts::TAU;
    accepted_is_sound(&p);
    let g = rai::to_g_string(&p, rai::Dialect::Robotic);
    let back = rai::import_str(&g, Path::new("again.g"))
        .expect("re-imports")
        .puzzle;
    let turned = back.walls[2].shape.angle;
    assert!(turned.abs() <= std::f64::consts::PI + 1e-12, "{turned}");
    let (before, after) = (p.walls[2].shape.angle, turned);
    assert!(
        (before.cos() - after.cos()).abs() < 1e-9,
        "{before} {after}"
    );
    assert!(
        (before.sin() - after.sin()).abs() < 1e-9,
        "{before} {after}"
    );
    assert_eq!(back.walls[2].shape.center, p.walls[2].shape.center);
}

/// A yaw of thousands of radians (as the mutations write) is still the same pose after .g.
#[test]
fn a_yaw_of_thousands_of_radians_comes_back_from_g_as_the_same_pose() {
    let mut p = puzzle::load(&common::own("plate-pocket-20"))
        .expect("loads")
        .puzzle;
    let cube = p.objects.len() - 1;
    p.objects[cube].shape.angle = 8504.0;
    accepted_is_sound(&p);
}
