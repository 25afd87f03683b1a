//! The puzzle-loading flags every command that reads a puzzle shares.

use std::path::Path;

use subgoal::puzzle::rai::{ImportOptions, LimitsOrder};
use subgoal::puzzle::{self, LoadError, Loaded};

/// How to read a puzzle file.
#[derive(clap::Args, Debug, Default, Clone)]
pub struct LoadArgs {
    /// How a .g file's agent `limits` are ordered: pairs [xlo xhi ylo yhi] (the benchmark's)
    /// or rows [xlo ylo xhi yhi] (robotic 0.4's). Default: decided per file by the rule in
    /// docs/puzzle-format.md.
    #[arg(long, value_enum, value_name = "ORDER")]
    pub limits_order: Option<LimitsOrder>,
}

impl LoadArgs {
    /// Loads `path` and prints its warnings to stderr.
    pub fn load(&self, path: &Path) -> Result<Loaded, LoadError> {
        let opts = ImportOptions {
            limits_order: self.limits_order,
        };
        let loaded = puzzle::load_with(path, &opts)?;
        super::print_warnings(&loaded.warnings);
        Ok(loaded)
    }
}
