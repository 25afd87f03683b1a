//! `subgoal render`: a puzzle, or its plan as an animation, drawn offscreen by the editor's
//! renderer (no window, any wgpu adapter including a software one).

use std::path::PathBuf;

/// Draw a puzzle as a PNG (with --plan: the plan's end and its path), or a plan as an animated
/// GIF. The plan is checked by the validator first.
///
/// Exits 0 when written, 1 when the plan is invalid, 2 on unreadable input or no graphics
/// adapter.
#[derive(clap::Args)]
#[command(
    after_help = "Examples:\n  subgoal render puzzles/four-blocks.toml --png four-blocks.png\n  subgoal solve puzzles/free-cube.toml --plan-out /tmp/plan.json && subgoal render puzzles/free-cube.toml --plan /tmp/plan.json --gif free-cube.gif"
)]
pub struct Args {
    /// The puzzle (.toml or .g).
    puzzle: PathBuf,
    #[command(flatten)]
    load: super::load::LoadArgs,
    /// A plan for it (JSON, docs/plan-format.md).
    #[arg(long)]
    plan: Option<PathBuf>,
    /// Write a still image.
    #[arg(
        long,
        value_name = "OUT.png",
        conflicts_with = "gif",
        required_unless_present = "gif"
    )]
    png: Option<PathBuf>,
    /// Write the plan as an animation (needs --plan).
    #[arg(long, value_name = "OUT.gif", requires = "plan")]
    gif: Option<PathBuf>,
    /// Image size in pixels, WIDTHxHEIGHT.
    #[arg(long, default_value = "800x600", value_parser = parse_size)]
    size: [u32; 2],
    /// Animation frames per second.
    #[arg(long, default_value_t = 20.0)]
    fps: f64,
    /// Animation speed: meters of agent travel per second.
    #[arg(long, default_value_t = 1.0)]
    speed: f64,
    /// At most this many frames (a long plan is sped up).
    #[arg(long, default_value_t = 400)]
    max_frames: usize,
}

fn parse_size(s: &str) -> Result<[u32; 2], String> {
    let (w, h) = s
        .split_once('x')
        .ok_or_else(|| format!("expected WIDTHxHEIGHT, got '{s}'"))?;
    let n = |v: &str| {
        v.trim()
            .parse::<u32>()
            .ok()
            .filter(|x| (1..=8192).contains(x))
            .ok_or_else(|| format!("expected a size of 1 to 8192 pixels, got '{v}'"))
    };
    Ok([n(w)?, n(h)?])
}

#[cfg(feature = "gui")]
pub fn run(args: Args) -> anyhow::Result<u8> {
    use subgoal::plan::{Plan, validate};
    use subgoal::render;
    let loaded = args.load.load(&args.puzzle)?;
    let p = loaded.puzzle;
    let plan = match &args.plan {
        Some(path) => {
            let plan = Plan::load(path)?;
            if let Err(e) = validate(&p, &plan) {
                out!("invalid plan, not rendered: {e}");
                return Ok(1);
            }
            Some(plan)
        }
        None => None,
    };
    let mut r = render::Offscreen::new()?;
    if let Some(out) = &args.png {
        let img = render::still(&mut r, &p, plan.as_ref(), args.size)?;
        render::write_png(&img, out)?;
        out!(
            "wrote {} ({}x{}, {})",
            out.display(),
            args.size[0],
            args.size[1],
            r.adapter
        );
    }
    if let (Some(out), Some(plan)) = (&args.gif, &plan) {
        let o = render::GifOptions {
            size: args.size,
            fps: args.fps,
            speed: args.speed,
            max_frames: args.max_frames,
        };
        let n = render::write_gif(&mut r, &p, plan, &o, out)?;
        out!("wrote {} ({n} frames, {})", out.display(), r.adapter);
    }
    Ok(0)
}

#[cfg(not(feature = "gui"))]
pub fn run(args: Args) -> anyhow::Result<u8> {
    let _ = (
        args.puzzle,
        args.plan,
        args.png,
        args.gif,
        args.size,
        args.fps,
        args.speed,
        args.max_frames,
    );
    anyhow::bail!("this build of subgoal has no renderer: build it with the `gui` feature")
}
