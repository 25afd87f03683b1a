//! Subcommands of the `subgoal` binary. Each returns its process exit code; errors meant for
//! people are printed to stderr here, never as panics.

/// `println!` to standard output that ignores write errors: output piped into a reader that
/// has gone (`subgoal solve ... | head`) must not end the run with a panic, so that its files
/// (plans, recordings) are still written.
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// `print!` to standard output that ignores write errors (see `out!`).
macro_rules! out_inline {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($t)*);
    }};
}

/// `eprintln!` to standard error that ignores write errors, for the same reason as `out!`: a
/// closed or gone standard error (`2>&-`, or `2>&1 | head`) must not turn a run into a panic.
macro_rules! err {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($t)*);
    }};
}

mod bench;
mod check;
mod convert;
mod edit;
mod generate;
mod interrupt;
mod load;
mod recording;
mod render;
mod replay;
mod solve;
mod validate;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Exit code for input that cannot be read or is not a valid puzzle or plan.
pub const EXIT_BAD_INPUT: u8 = 2;

#[derive(Parser)]
#[command(name = "subgoal", version, about = "Edit, plan, check and render sequential manipulation puzzles (no subcommand: open the editor)", long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    Edit(edit::Args),
    Render(render::Args),
    Check(check::Args),
    Import(convert::ImportArgs),
    Export(convert::ExportArgs),
    Validate(validate::Args),
    Solve(solve::Args),
    Gen(generate::Args),
    Bench(bench::Args),
    Replay(replay::Args),
}

/// Parses the command line and runs the chosen subcommand.
pub fn run() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { EXIT_BAD_INPUT } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let result = match cli.command {
        None => edit::run(edit::Args::default()),
        Some(c) => match c {
            Command::Edit(a) => edit::run(a),
            Command::Render(a) => render::run(a),
            Command::Check(a) => check::run(a),
            Command::Import(a) => convert::import(a),
            Command::Export(a) => convert::export(a),
            Command::Validate(a) => validate::run(a),
            Command::Solve(a) => solve::run(a),
            Command::Gen(a) => generate::run(a),
            Command::Bench(a) => bench::run(a),
            Command::Replay(a) => replay::run(a),
        },
    };
    match result {
        Ok(code) => ExitCode::from(code),
        Err(e) => {
            err!("error: {e:#}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

/// Prints a file's load warnings to stderr.
pub fn print_warnings(warnings: &[String]) {
    for w in warnings {
        err!("warning: {w}");
    }
}
