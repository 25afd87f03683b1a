//! `subgoal gen`: write procedurally generated maze-style puzzles.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Context;
use subgoal::pcg::{GenConfig, Placement, generate};

/// Generate maze-style puzzles like the paper's PCG scenes, as TOML files.
///
/// A 10 x 10 grid of 0.4 m cells in a 4 x 4 m arena with static blocks, the goal object, one or
/// more obstacle objects, the agent and a goal region. Only scenes solvable at the grid level are
/// kept. Each is labelled occluded (an obstacle hides the goal object from the agent) or not, in
/// its description and in DIR/index.csv. Scene i of a seed is the same whatever --count is.
#[derive(clap::Args)]
#[command(after_help = "Example:\n  subgoal gen --count 360 --seed 1 --out /tmp/pcg")]
pub struct Args {
    /// How many scenes.
    #[arg(long, default_value_t = 360)]
    count: u64,
    /// Seed of the whole set.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Output folder (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Obstacle objects besides the goal object, 1 to 8.
    #[arg(long, default_value_t = 1)]
    obstacles: usize,
    /// Where obstacles go: random (anywhere free; a third of the scenes occluded), or route
    /// (on the shortest route the puzzle would take without them, so each is in the way).
    #[arg(long, default_value = "random", value_parser = ["random", "route"])]
    placement: String,
    /// Index of the first scene.
    #[arg(long, default_value_t = 0)]
    first: u64,
}

pub fn run(args: Args) -> anyhow::Result<u8> {
    let cfg = GenConfig {
        obstacles: args.obstacles,
        placement: if args.placement == "route" {
            Placement::Route
        } else {
            Placement::Random
        },
        ..GenConfig::default()
    };
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let mut index = String::from("name,file,seed,index,obstacles,blocks,occluded,carry_steps\n");
    let mut occluded = 0;
    for i in args.first..args.first + args.count {
        let tag = if args.placement == "route" { "r" } else { "k" };
        let name = format!("pcg-{}-{tag}{}-{i:03}", args.seed, args.obstacles);
        let g = generate(args.seed, i, &name, &cfg)?;
        let file = format!("{name}.toml");
        subgoal::puzzle::save_toml(&g.puzzle, &args.out.join(&file))?;
        occluded += usize::from(g.occluded);
        let _ = writeln!(
            index,
            "{name},{file},{},{i},{},{},{},{}",
            args.seed, args.obstacles, g.blocks, g.occluded, g.carry_steps
        );
    }
    let index_path = args.out.join("index.csv");
    subgoal::fsutil::write_atomic(&index_path, index.as_bytes())
        .with_context(|| format!("cannot write {}", index_path.display()))?;
    out!(
        "wrote {} scenes to {} ({occluded} occluded, {} in sight) and {}",
        args.count,
        args.out.display(),
        args.count as usize - occluded,
        index_path.display()
    );
    Ok(0)
}
