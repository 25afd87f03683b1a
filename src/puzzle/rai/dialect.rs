//! The two `.g` dialects of this problem class and the order of the agent's joint limits.
//!
//! - The benchmark's (the paper's scenes, written for robotic before 0.4): `Include 'file'`,
//!   poses as `Q:<t(..) d(..)>`, joint limits as per-dof pairs `[lo0 hi0 lo1 hi1]`.
//! - robotic 0.4's (PyPI `robotic==0.4.2`): `Include: <file>` (`<..>` is a file name, not a
//!   transformation), poses as quoted strings `Q:"t(..) d(..)"` or arrays, joint limits as a
//!   2 x n matrix read row by row: `[lo0 lo1 hi0 hi1]`, or explicitly `[lo0 lo1; hi0 hi1]`.
//!
//! Both read arrays (`Q:[x y z qw qx qy qz]`) the same way; a file may mix constructs of both.

use std::fmt;
use std::str::FromStr;

/// A `.g` dialect to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Dialect {
    /// robotic 0.4's: loads in PyPI `robotic==0.4.2`.
    #[default]
    Robotic,
    /// The benchmark's: `Q:<t(..)>` poses and per-dof limit pairs (robotic 0.4 refuses the
    /// `<..>` poses).
    Benchmark,
}

/// The order of the numbers of a joint's `limits` array.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LimitsOrder {
    /// `[lo0 hi0 lo1 hi1]`: a (lower, upper) pair per dof, the benchmark's order.
    Pairs,
    /// `[lo0 lo1 hi0 hi1]`: all lower bounds, then all upper bounds (robotic 0.4's 2 x n).
    Rows,
}

impl LimitsOrder {
    /// The (lower, upper) bounds of dof `i` of `dofs`, from the first `2 * dofs` numbers.
    pub fn interval(self, limits: &[f64], dofs: usize, i: usize) -> (f64, f64) {
        match self {
            LimitsOrder::Pairs => (limits[2 * i], limits[2 * i + 1]),
            LimitsOrder::Rows => (limits[i], limits[dofs + i]),
        }
    }

    /// The other order.
    pub fn other(self) -> LimitsOrder {
        match self {
            LimitsOrder::Pairs => LimitsOrder::Rows,
            LimitsOrder::Rows => LimitsOrder::Pairs,
        }
    }
}

impl fmt::Display for LimitsOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LimitsOrder::Pairs => "pairs [lo0 hi0 lo1 hi1]",
            LimitsOrder::Rows => "rows [lo0 lo1 hi0 hi1]",
        })
    }
}

impl FromStr for LimitsOrder {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        <LimitsOrder as clap::ValueEnum>::from_str(s, false)
            .map_err(|_| format!("unknown limits order '{s}' (pairs or rows)"))
    }
}

/// Which dialect a read file turned out to be written in, from the constructs it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReadAs {
    /// Only constructs of the benchmark's dialect.
    Benchmark,
    /// Only constructs of robotic 0.4's dialect.
    Robotic,
    /// Constructs of both.
    Mixed,
    /// Nothing that tells the dialects apart (arrays only).
    Plain,
}

impl ReadAs {
    /// Classifies by whether constructs of each dialect were met.
    pub fn from_hints(benchmark: bool, robotic: bool) -> ReadAs {
        match (benchmark, robotic) {
            (true, false) => ReadAs::Benchmark,
            (false, true) => ReadAs::Robotic,
            (true, true) => ReadAs::Mixed,
            (false, false) => ReadAs::Plain,
        }
    }

    /// The limits order this dialect implies, when it implies one.
    pub fn limits_order(self) -> Option<LimitsOrder> {
        match self {
            ReadAs::Benchmark => Some(LimitsOrder::Pairs),
            ReadAs::Robotic => Some(LimitsOrder::Rows),
            ReadAs::Mixed | ReadAs::Plain => None,
        }
    }

    /// A short name for summaries: `benchmark`, `robotic`, `mixed` or `plain`.
    pub fn name(self) -> &'static str {
        match self {
            ReadAs::Benchmark => "benchmark",
            ReadAs::Robotic => "robotic",
            ReadAs::Mixed => "mixed",
            ReadAs::Plain => "plain",
        }
    }
}

impl fmt::Display for ReadAs {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ReadAs::Benchmark => "the benchmark's dialect",
            ReadAs::Robotic => "robotic 0.4's dialect",
            ReadAs::Mixed => "a mix of the benchmark's and robotic 0.4's dialects",
            ReadAs::Plain => "arrays only (either dialect)",
        })
    }
}

/// What the importer may be told about a file.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ImportOptions {
    /// The order of the agent's `limits`; `None` decides by the rule of
    /// [`choose_limits_order`].
    pub limits_order: Option<LimitsOrder>,
}

/// The outcome of reading a `limits` array.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitsChoice {
    pub order: LimitsOrder,
    /// Why this order: for notes and warnings.
    pub reason: String,
    /// Both orders were plausible and the choice fell to the tie rule (worth a warning).
    pub ambiguous: bool,
}

/// Decides the order of a `limits` array of `dofs` dofs (at least `2 * dofs` numbers) whose
/// joint sits at `q` (the joint's offset from its parent). A reading is plausible when every
/// interval has positive width and holds `q`. The rule, in turn:
/// 1. an explicit matrix (`[lo; hi]`) is rows;
/// 2. when exactly one order is plausible, that one;
/// 3. when both are, the order the file's dialect implies; in a mixed or plain file, pairs
///    (the order of every published scene of this problem class), flagged as ambiguous;
/// 4. when neither is, the first order whose intervals are not empty (lower <= upper), else
///    pairs; the puzzle's validation then says what is wrong.
pub fn choose_limits_order(
    limits: &[f64],
    dofs: usize,
    q: &[f64],
    matrix: bool,
    dialect: ReadAs,
) -> LimitsChoice {
    if matrix {
        return LimitsChoice {
            order: LimitsOrder::Rows,
            reason: "written as a matrix [lo; hi]".into(),
            ambiguous: false,
        };
    }
    let holds = |order: LimitsOrder, strict: bool| {
        (0..dofs).all(|i| {
            let (lo, hi) = order.interval(limits, dofs, i);
            if strict {
                lo < hi && q.get(i).is_none_or(|x| lo <= *x && *x <= hi)
            } else {
                lo <= hi
            }
        })
    };
    let pairs = holds(LimitsOrder::Pairs, true);
    let rows = holds(LimitsOrder::Rows, true);
    let (order, reason, ambiguous) = match (pairs, rows) {
        (true, false) | (false, true) => {
            let order = if pairs {
                LimitsOrder::Pairs
            } else {
                LimitsOrder::Rows
            };
            (
                order,
                format!(
                    "only as {order} do the intervals have positive width and hold the joint's position"
                ),
                false,
            )
        }
        (true, true) => match dialect.limits_order() {
            Some(order) => (
                order,
                format!("both orders fit; {dialect} implies {order}"),
                false,
            ),
            None => (
                LimitsOrder::Pairs,
                "both orders fit and the file's dialect does not tell; read as pairs, the \
                 benchmark's order (--limits-order overrides)"
                    .to_string(),
                true,
            ),
        },
        (false, false) => {
            let first = dialect.limits_order().unwrap_or(LimitsOrder::Pairs);
            let order = if holds(first, false) || !holds(first.other(), false) {
                first
            } else {
                first.other()
            };
            (
                order,
                format!("neither order holds the joint's position; read as {order}"),
                false,
            )
        }
    };
    LimitsChoice {
        order,
        reason,
        ambiguous,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetric_benchmark_limits_read_as_pairs_in_any_dialect() {
        // As rows, [-4 4 -4 4] is x in [-4, -4] and y in [4, 4]: zero width.
        for d in [
            ReadAs::Benchmark,
            ReadAs::Robotic,
            ReadAs::Mixed,
            ReadAs::Plain,
        ] {
            let c = choose_limits_order(&[-4.0, 4.0, -4.0, 4.0], 2, &[0.5, 0.5], false, d);
            assert_eq!(c.order, LimitsOrder::Pairs, "{d}");
            assert!(!c.ambiguous);
        }
    }

    #[test]
    fn rows_when_only_rows_hold_the_start() {
        let c = choose_limits_order(
            &[-4.0, -3.0, 4.0, 3.0],
            2,
            &[0.0, 0.0],
            false,
            ReadAs::Plain,
        );
        assert_eq!(c.order, LimitsOrder::Rows);
        assert_eq!(
            LimitsOrder::Rows.interval(&[-4.0, -3.0, 4.0, 3.0], 2, 1),
            (-3.0, 3.0)
        );
    }

    #[test]
    fn ties_follow_the_dialect_then_pairs() {
        // Pairs: x [-1, 2], y [1, 3]; rows: x [-1, 1], y [2, 3]. The start (0, 2.5) is in both.
        let l = [-1.0, 2.0, 1.0, 3.0];
        let q = [0.0, 2.5];
        let pick = |d| choose_limits_order(&l, 2, &q, false, d);
        assert_eq!(pick(ReadAs::Robotic).order, LimitsOrder::Rows);
        assert_eq!(pick(ReadAs::Benchmark).order, LimitsOrder::Pairs);
        assert!(pick(ReadAs::Plain).ambiguous);
        assert_eq!(pick(ReadAs::Plain).order, LimitsOrder::Pairs);
        assert_eq!(
            choose_limits_order(&l, 2, &q, true, ReadAs::Benchmark).order,
            LimitsOrder::Rows
        );
    }
}
