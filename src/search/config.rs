//! The options of the forward search: the seven configurations of the paper's Table I are
//! presets ([`Preset`]) of one [`SearchConfig`].

use std::fmt;
use std::str::FromStr;

use crate::lgp::SolveConfig;
use crate::subproblem::SubSolveConfig;

/// Where subgoal candidates come from, or the baseline alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, clap::ValueEnum)]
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

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = UnknownName;
    fn from_str(s: &str) -> Result<Self, UnknownName> {
        <Method as clap::ValueEnum>::from_str(s, false).map_err(|_| UnknownName {
            kind: "method",
            name: s.to_string(),
            known: "rnd, btl, hum, mbts".to_string(),
        })
    }
}

/// A name that is not one of the known methods or presets; says which are.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {kind} '{name}': expected one of {known}")]
pub struct UnknownName {
    /// What was named: `method` or `configuration`.
    pub kind: &'static str,
    pub name: String,
    /// The known names, comma-separated.
    pub known: String,
}

/// The seven configurations of the paper's Table I, in its column order. Their names (`rnd-fpr`
/// ...) are the method followed by the switches that are on: F(ilter), P(rio), R(eject).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, clap::ValueEnum)]
pub enum Preset {
    /// Rnd+FPR, the default.
    #[value(name = "rnd-fpr")]
    RndFpr,
    /// Rnd+FP: no rejection.
    #[value(name = "rnd-fp")]
    RndFp,
    /// Rnd+FR: no prioritisation.
    #[value(name = "rnd-fr")]
    RndFr,
    /// Rnd+R: neither filter nor prioritisation.
    #[value(name = "rnd-r")]
    RndR,
    /// Btl+FPR.
    #[value(name = "btl-fpr")]
    BtlFpr,
    /// Hum+R.
    #[value(name = "hum-r")]
    HumR,
    /// The MBTS-style baseline alone.
    #[value(name = "mbts")]
    Mbts,
}

impl Preset {
    /// Every preset, in Table I's column order.
    pub const ALL: [Preset; 7] = [
        Preset::RndFpr,
        Preset::RndFp,
        Preset::RndFr,
        Preset::RndR,
        Preset::BtlFpr,
        Preset::HumR,
        Preset::Mbts,
    ];

    /// The Table I name, e.g. `rnd-fpr`.
    pub fn name(self) -> &'static str {
        match self {
            Preset::RndFpr => "rnd-fpr",
            Preset::RndFp => "rnd-fp",
            Preset::RndFr => "rnd-fr",
            Preset::RndR => "rnd-r",
            Preset::BtlFpr => "btl-fpr",
            Preset::HumR => "hum-r",
            Preset::Mbts => "mbts",
        }
    }

    /// The method and the switches Filter, Prio, Reject.
    fn switches(self) -> (Method, bool, bool, bool) {
        match self {
            Preset::RndFpr => (Method::Rnd, true, true, true),
            Preset::RndFp => (Method::Rnd, true, true, false),
            Preset::RndFr => (Method::Rnd, true, false, true),
            Preset::RndR => (Method::Rnd, false, false, true),
            Preset::BtlFpr => (Method::Btl, true, true, true),
            Preset::HumR => (Method::Hum, false, false, true),
            Preset::Mbts => (Method::Mbts, false, false, false),
        }
    }

    /// The search configuration: the defaults with this preset's method and switches.
    pub fn config(self) -> SearchConfig {
        let (method, filter, prio, reject) = self.switches();
        SearchConfig {
            method,
            filter,
            prio,
            reject,
            ..SearchConfig::default()
        }
    }

    /// The preset whose method and switches `cfg` has, if any (the baseline ignores the
    /// switches).
    pub fn of(cfg: &SearchConfig) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| {
            let (method, filter, prio, reject) = p.switches();
            method == cfg.method
                && (method == Method::Mbts
                    || (filter, prio, reject) == (cfg.filter, cfg.prio, cfg.reject))
        })
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Preset {
    type Err = UnknownName;
    fn from_str(s: &str) -> Result<Self, UnknownName> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| UnknownName {
                kind: "configuration",
                name: s.to_string(),
                known: Preset::ALL.map(Preset::name).join(", "),
            })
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
    /// Nudges: besides the trivial subgoal, every proposal includes the object moved a little
    /// along its own axes: the goal object by each offset of a 7 x 7 grid (0, ±2.5, ±5, ±10 cm),
    /// since some passages are only passed by inching it a few centimeters per regrasp (the
    /// benchmark's Maze); every other object by ±2.5, ±5, ±10 cm along one axis at a time, since
    /// an obstacle may have to be pushed a few centimeters into a pocket that random places
    /// almost never hit.
    pub nudges: bool,
    /// Expansions allowed to `reachable(x, o)` (tangents for the exact planner, lattice nodes
    /// for the lattice).
    pub reach_budget: usize,
    /// Cell of the Btl grid graph, meters.
    pub btl_cell: f64,
    /// Cell of the similarity discretisation of `rej`, meters.
    pub reject_cell: f64,
    /// The inner solver P(x, g) of every selected configuration.
    pub inner: SolveConfig,
    /// The baseline's own skeleton search (method Mbts).
    pub mbts: SolveConfig,
    /// Every subproblem's settings, the motion planner among them (`sub.motion`), shared by the
    /// subproblems of Alg. 1, of the inner solver and of the baseline.
    pub sub: SubSolveConfig,
    /// Once the original problem from x0 has failed, prove from the walls alone whether the
    /// puzzle cannot be solved ([`crate::proof::prove_unsolvable`]); a proven puzzle ends the
    /// search at once.
    pub prove: bool,
    /// The most configurations the list L may hold; reaching it ends the search as
    /// [`Status::Capped`](crate::search::Status::Capped). At least 1 (x0).
    pub max_configurations: usize,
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
            },
            mbts: SolveConfig::default(),
            sub: SubSolveConfig::default(),
            max_configurations: crate::limits::DEFAULT_MAX_CONFIGURATIONS,
            prove: true,
        }
    }
}

impl SearchConfig {
    /// The configuration `subgoal solve` and the Python `solve` build from their switches:
    /// `method` with Filter, Prio and Reject on or off, motion by `planner`, all else default.
    pub fn with_switches(
        method: Method,
        filter: bool,
        prio: bool,
        reject: bool,
        planner: crate::motion::Planner,
    ) -> SearchConfig {
        let mut cfg = SearchConfig {
            method,
            filter,
            prio,
            reject,
            ..SearchConfig::default()
        };
        cfg.sub.motion.planner = planner;
        cfg
    }

    /// The name of this configuration's method and switches, e.g. `rnd-fpr` (the preset's name
    /// where it is one; `btl-r` for Btl without Filter and Prio; `mbts` for the baseline).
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

impl From<Preset> for SearchConfig {
    fn from(p: Preset) -> Self {
        p.config()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn preset_names_round_trip_and_match_their_switches() {
        for p in Preset::ALL {
            assert_eq!(p.to_string().parse::<Preset>(), Ok(p));
            assert_eq!(p.config().name(), p.name());
            assert_eq!(Preset::of(&p.config()), Some(p));
        }
    }

    #[test]
    fn unknown_names_are_errors_that_list_the_known_ones() {
        let e = "rnd-x".parse::<Preset>().unwrap_err();
        assert!(e.to_string().contains("rnd-fpr, rnd-fp"), "{e}");
        assert!("Rnd".parse::<Method>().is_err());
        assert_eq!("btl".parse::<Method>(), Ok(Method::Btl));
    }

    #[test]
    fn switches_outside_table1_name_no_preset() {
        let cfg = SearchConfig {
            method: Method::Btl,
            filter: false,
            prio: false,
            ..SearchConfig::default()
        };
        assert_eq!(cfg.name(), "btl-r");
        assert_eq!(Preset::of(&cfg), None);
    }
}
