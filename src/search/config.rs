//! The options of the forward search: the seven configurations of the paper's Table I are
//! presets of one [`SearchConfig`].

use crate::lgp::SolveConfig;
use crate::subproblem::SubSolveConfig;

/// Where subgoal candidates come from, or the baseline alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Random positions.
    Rnd,
    /// Bottleneck analysis (paths density).
    Btl,
    /// Human demonstrations stored with the puzzle.
    Hum,
    /// No subgoals: the MBTS-style solver alone, restarted until the budget runs out.
    Mbts,
}

impl Method {
    /// The lower-case name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Method::Rnd => "rnd",
            Method::Btl => "btl",
            Method::Hum => "hum",
            Method::Mbts => "mbts",
        }
    }
}

/// Everything that steers one search.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchConfig {
    pub method: Method,
    /// Filter: keep the candidates whose hypothetical configuration scores best.
    pub filter: bool,
    /// Prio: select configurations by score (else uniformly at random among the least tried).
    pub prio: bool,
    /// Reject: at most two similar configurations.
    pub reject: bool,
    /// Raw candidates generated per object (Rnd, Btl).
    pub candidates: usize,
    /// Size of the random subset of (filtered) candidates tried per object, besides the trivial
    /// subgoal.
    pub subset: usize,
    /// Nudges: besides the trivial subgoal, every proposal for the goal object includes it moved
    /// by each offset of a 7 x 7 grid (0, ±2.5, ±5, ±10 cm). Some passages are only passed by
    /// inching the object a few centimeters per regrasp (the benchmark's Maze).
    pub nudges: bool,
    /// Lattice expansions allowed to `reachable(x, o)`.
    pub reach_budget: usize,
    /// Cell of the Btl grid graph, meters.
    pub btl_cell: f64,
    /// Cell of the similarity discretisation of `rej`, meters.
    pub reject_cell: f64,
    /// The inner solver P(x, g) of every selected configuration.
    pub inner: SolveConfig,
    /// The subproblem solver.
    pub sub: SubSolveConfig,
    /// The baseline's own settings (method Mbts).
    pub mbts: SolveConfig,
}

impl Default for SearchConfig {
    fn default() -> Self {
        Self {
            method: Method::Rnd,
            filter: true,
            prio: true,
            reject: true,
            candidates: 100,
            subset: 4,
            nudges: true,
            reach_budget: 60_000,
            btl_cell: 0.1,
            reject_cell: 0.025,
            inner: SolveConfig {
                max_depth: 2,
                attempts: 1,
                sub: SubSolveConfig::default(),
            },
            sub: SubSolveConfig::default(),
            mbts: SolveConfig::default(),
        }
    }
}

/// The names of the seven configurations of Table I, in its column order.
pub const TABLE1: [&str; 7] = [
    "rnd-fpr", "rnd-fp", "rnd-fr", "rnd-r", "btl-fpr", "hum-r", "mbts",
];

impl SearchConfig {
    /// A configuration of Table I by name (see [`TABLE1`]).
    pub fn preset(name: &str) -> Option<Self> {
        let (method, flags) = match name.split_once('-') {
            Some((m, f)) => (m, f),
            None => (name, ""),
        };
        let method = match method {
            "rnd" => Method::Rnd,
            "btl" => Method::Btl,
            "hum" => Method::Hum,
            "mbts" if flags.is_empty() => Method::Mbts,
            _ => return None,
        };
        if !flags.chars().all(|c| "fpr".contains(c)) {
            return None;
        }
        Some(Self {
            method,
            filter: flags.contains('f'),
            prio: flags.contains('p'),
            reject: flags.contains('r'),
            ..Self::default()
        })
    }

    /// The Table I name of this configuration's switches, e.g. `rnd-fpr`.
    pub fn name(&self) -> String {
        if self.method == Method::Mbts {
            return "mbts".into();
        }
        let mut flags = String::new();
        for (on, c) in [(self.filter, 'f'), (self.prio, 'p'), (self.reject, 'r')] {
            if on {
                flags.push(c);
            }
        }
        if flags.is_empty() {
            self.method.name().to_string()
        } else {
            format!("{}-{flags}", self.method.name())
        }
    }
}
