//! The offscreen renderer on whatever adapter the machine has (in CI, Mesa's software Vulkan
//! driver): shapes land on the right pixels, and `subgoal render` writes PNG and GIF files.
//! Without an adapter the tests say so and skip, unless SUBGOAL_REQUIRE_GPU=1 (set by
//! `.ci/run`), where that is a failure.
#![cfg(feature = "gui")]

use std::process::Command;

use subgoal::puzzle::{Agent, GoalRegion, Object, Puzzle, RoundedBox, Wall};
mod common;

use common::renderer;
use subgoal::render::{View, scene};

fn puzzle() -> Puzzle {
    Puzzle {
        name: "pixels".into(),
        description: String::new(),
        agent: Agent {
            radius: 0.2,
            start: [-1.0, -1.0],
            limits: [-2.0, 2.0, -2.0, 2.0],
        },
        goal: GoalRegion {
            center: [1.2, -1.2],
            size: [0.5, 0.5],
            angle: 0.0,
        },
        walls: vec![Wall {
            name: "w".into(),
            shape: RoundedBox::axis_aligned([0.0, 1.0], [3.0, 0.3], 0.05),
            color: [0.8, 0.2, 0.1],
        }],
        objects: vec![Object {
            name: "box".into(),
            shape: RoundedBox::axis_aligned([1.0, 0.0], [0.4, 0.4], 0.02),
            color: [0.1, 0.9, 0.3],
            goal: true,
        }],
        hum_subgoals: Vec::new(),
    }
}

fn near(px: &image::Rgba<u8>, want: [f32; 3], what: &str) {
    for k in 0..3 {
        let w = (want[k] * 255.0).round();
        let got = f32::from(px.0[k]);
        assert!(
            (got - w).abs() <= 3.0,
            "{what}: pixel {:?}, expected {want:?}",
            px.0
        );
    }
}

#[test]
fn walls_objects_and_the_agent_are_at_their_pixels() {
    let Some(mut r) = renderer() else { return };
    let p = puzzle();
    let size = [400u32, 300u32];
    let view = View::fit([-2.0, 2.0, -2.0, 2.0], [400.0, 300.0], 10.0);
    let shapes = scene::puzzle(&p, None, 1.0 / view.px_per_m);
    let img = r.render(&view, size, &shapes).expect("renders");
    assert_eq!(img.dimensions(), (400, 300));
    let at = |w: [f64; 2]| {
        let s = view.to_screen(w, [400.0, 300.0]);
        img.get_pixel(s[0] as u32, s[1] as u32)
    };
    near(at([0.0, 1.0]), [0.8, 0.2, 0.1], "wall center");
    near(at([-1.3, 1.1]), [0.8, 0.2, 0.1], "wall near its end");
    near(at([1.0, 0.0]), [0.1, 0.9, 0.3], "object center");
    let a = scene::AGENT;
    near(at([-1.0, -1.0]), [a[0], a[1], a[2]], "agent center");
    let b = scene::BACKGROUND;
    near(at([0.0, 0.0]), [b[0], b[1], b[2]], "free space");
    near(at([0.0, 1.3]), [b[0], b[1], b[2]], "above the wall");
    near(at([-1.0, -0.5]), [b[0], b[1], b[2]], "beside the agent");
    let g = scene::GOAL_FILL;
    let blend = |k: usize| g[k] * g[3] + b[k] * (1.0 - g[3]);
    near(
        at([1.2, -1.2]),
        [blend(0), blend(1), blend(2)],
        "goal region",
    );
    // The image is the view: the wall's left end is where the view puts it, within a pixel.
    let s = view.to_screen([-1.5, 1.0], [400.0, 300.0]);
    let inside = img.get_pixel(s[0] as u32 + 2, s[1] as u32);
    let outside = img.get_pixel(s[0] as u32 - 2, s[1] as u32);
    near(inside, [0.8, 0.2, 0.1], "just inside the wall's end");
    near(outside, [b[0], b[1], b[2]], "just outside the wall's end");
}

/// Runs `subgoal render PUZZLE --plan PLAN` with more arguments; asserts the exit code.
fn render(puzzle: &str, plan: &str, more: &[&std::ffi::OsStr], code: i32) {
    let o = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args(["render", puzzle, "--plan", plan])
        .args(more)
        .output()
        .expect("runs");
    assert_eq!(
        o.status.code(),
        Some(code),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn render_writes_a_png_and_a_gif_of_a_plan() {
    if renderer().is_none() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("subgoal-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (png, gif, other) = (
        dir.join("free-cube.png"),
        dir.join("free-cube.gif"),
        dir.join("other.png"),
    );
    let os = std::ffi::OsStr::new;
    let (cube, plan) = ("puzzles/free-cube.toml", "tests/data/free-cube-plan.json");
    render(
        cube,
        plan,
        &[os("--png"), png.as_os_str(), os("--size"), os("320x240")],
        0,
    );
    let img = image::open(&png).expect("a PNG").to_rgba8();
    assert_eq!(img.dimensions(), (320, 240));
    let gif_args = [
        os("--gif"),
        gif.as_os_str(),
        os("--size"),
        os("160x120"),
        os("--fps"),
        os("10"),
    ];
    render(cube, plan, &gif_args, 0);
    use image::AnimationDecoder;
    let file = std::io::BufReader::new(std::fs::File::open(&gif).expect("gif"));
    let frames = image::codecs::gif::GifDecoder::new(file)
        .expect("a GIF")
        .into_frames()
        .collect_frames()
        .expect("frames decode");
    assert!(frames.len() > 2, "{} frames", frames.len());
    // The first and last frames differ: the plan moves things.
    assert_ne!(
        frames[0].buffer().as_raw(),
        frames[frames.len() - 1].buffer().as_raw()
    );
    // A plan for another puzzle is refused, and nothing is written.
    render(
        "puzzles/four-blocks.toml",
        plan,
        &[os("--png"), other.as_os_str()],
        1,
    );
    assert!(!other.exists());
}

/// The pixels where two pictures of one size differ, as (x, y).
fn differing(a: &image::RgbaImage, b: &image::RgbaImage) -> Vec<(u32, u32)> {
    a.enumerate_pixels()
        .filter(|(x, y, p)| b.get_pixel(*x, *y) != *p)
        .map(|(x, y, _)| (x, y))
        .collect()
}

#[test]
fn stills_are_labelled_with_object_names_and_hum_numbers() {
    let Some(mut r) = renderer() else { return };
    let size = [400u32, 300u32];
    let mut named = |name: &str| {
        let mut p = puzzle();
        p.objects[0].name = name.into();
        subgoal::render::still(&mut r, &p, None, size).expect("renders")
    };
    let (unnamed, short, long) = (named(""), named("box"), named("a long name"));
    // The name is written at the object and nowhere else: the pixels it changes are a small
    // cluster, wider for a longer name.
    let d_short = differing(&unnamed, &short);
    let d_long = differing(&unnamed, &long);
    assert!(d_short.len() > 20, "{} pixels", d_short.len());
    let span = |d: &[(u32, u32)]| {
        let xs = d.iter().map(|p| p.0);
        xs.clone().max().unwrap_or(0) - xs.min().unwrap_or(0)
    };
    assert!(span(&d_short) < 40 && span(&d_long) > span(&d_short));
    let cx = d_short.iter().map(|p| p.0).sum::<u32>() / d_short.len() as u32;
    let cx_long = d_long.iter().map(|p| p.0).sum::<u32>() / d_long.len() as u32;
    assert!(cx.abs_diff(cx_long) <= 3, "both centered on the object");
    // A Hum subgoal gets its number, the object its name, where they are.
    let mut p = puzzle();
    p.hum_subgoals.push(subgoal::puzzle::HumSubgoal {
        position: [-1.0, 0.4],
        object: None,
        grasp: None,
    });
    assert_eq!(
        scene::labels(&p, None),
        vec![
            ([1.0, 0.0], "box".to_string()),
            ([-1.0, 0.4], "1".to_string())
        ]
    );
}
