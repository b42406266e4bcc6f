//! One run of the search, its verdict (feasible or why not), and what a search
//! produced.

use crate::sweep::{METRICS, Status};

/// Why an evaluation is feasible or not: the convergence CSV's `status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Walked every step, no torque at its limit.
    Ok,
    /// Walked every step, but some torque reached its limit.
    TorqueLimit,
    /// The run failed (or did not validate: [`Status::Invalid`]).
    Failed(Status),
}

impl Verdict {
    /// The word in the CSV: `ok`, `torque-limit`, or the failure's (as in a sweep).
    pub fn label(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::TorqueLimit => "torque-limit",
            Self::Failed(s) => s.label(),
        }
    }
}

/// One run of the search.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// Its index, in the order the swarm asked (generation by generation).
    pub index: usize,
    /// The tuned fields' values, in `--params` order.
    pub values: Vec<f64>,
    /// The run's metrics ([`METRICS`] order); None for a configuration that does not
    /// validate.
    pub metrics: Option<[f64; METRICS.len()]>,
    /// Feasible or why not.
    pub verdict: Verdict,
    /// The objective; +∞ when infeasible.
    pub objective: f64,
}

impl Evaluation {
    /// Whether it may be the best.
    pub fn feasible(&self) -> bool {
        self.verdict == Verdict::Ok && self.objective.is_finite()
    }
}

/// What a search produced: every evaluation that finished, in index order.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The evaluations.
    pub evaluations: Vec<Evaluation>,
    /// Whether Ctrl+C stopped it (then some evaluations are missing).
    pub interrupted: bool,
}

impl Outcome {
    /// The best feasible evaluation: the lowest objective, the earliest of equals.
    pub fn best(&self) -> Option<&Evaluation> {
        self.evaluations.iter().filter(|e| e.feasible()).fold(
            None,
            |best: Option<&Evaluation>, e| match best {
                Some(b) if b.objective <= e.objective => Some(b),
                _ => Some(e),
            },
        )
    }
}
