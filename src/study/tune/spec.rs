//! The parts of a tuning problem as the flags give them: the objective (a weighted
//! sum of metrics), the bounds of each field, the budget as particles × generations,
//! and each field's map between its range and the swarm's unit coordinate.

use crate::config_keys::{self, FieldPath};
use crate::error::StudyError;
use crate::sweep::METRICS;
use gaitlab_sim::Config;

/// Evaluations when `--budget` is not given.
pub const DEFAULT_BUDGET: usize = 200;
/// Most evaluations one tuning may ask for.
pub const MAX_BUDGET: usize = 100_000;
/// The objective when `--objective` is not given.
pub const DEFAULT_OBJECTIVE: &str = "rms_e=1";
/// Most fields tuned at once.
pub const MAX_PARAMS: usize = 32;

/// A refused tuning, with the flag to blame (`--params`, `--bounds`, ...).
pub type TuneError = crate::flag_error::FlagError;

/// What is minimised: Σ weight · metric over the terms, summed in their order from 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    /// (index into [`METRICS`], weight ≥ 0).
    pub(super) terms: Vec<(usize, f64)>,
}

impl Objective {
    /// Parses `METRIC=WEIGHT[,METRIC=WEIGHT...]`: known metrics, each once, finite
    /// weights ≥ 0, at least one above 0.
    pub fn parse(s: &str) -> Result<Self, StudyError> {
        Self::parse_text(s).map_err(|m| StudyError::spec("objective", m))
    }

    fn parse_text(s: &str) -> Result<Self, String> {
        let names = || METRICS.map(|m| m.0).join(", ");
        let mut terms: Vec<(usize, f64)> = Vec::new();
        for term in s.split(',') {
            let (name, weight) = term.split_once('=').ok_or_else(|| {
                format!("'{term}' must be METRIC=WEIGHT, e.g. rms_e=1,chatter=0.001")
            })?;
            let name = name.trim();
            let index = METRICS
                .iter()
                .position(|m| m.0 == name)
                .ok_or_else(|| format!("unknown metric '{name}'; the metrics are {}", names()))?;
            let weight = match weight.trim().parse::<f64>() {
                Ok(w) if w.is_finite() && w >= 0.0 => w,
                _ => {
                    return Err(format!(
                        "the weight of {name} must be a finite number >= 0 (got '{}')",
                        weight.trim()
                    ));
                }
            };
            if terms.iter().any(|t| t.0 == index) {
                return Err(format!("{name} is given twice"));
            }
            terms.push((index, weight));
        }
        if terms.iter().all(|t| t.1 == 0.0) {
            return Err("at least one weight must be above 0".into());
        }
        Ok(Self { terms })
    }

    /// The objective of a run's metric values ([`crate::sweep::cell_metrics`]).
    pub fn value(&self, metrics: &[f64; METRICS.len()]) -> f64 {
        self.terms
            .iter()
            .fold(0.0, |acc, &(i, w)| acc + w * metrics[i])
    }

    /// `METRIC=WEIGHT,...`, weights in shortest round-trip form.
    pub fn spec(&self) -> String {
        let terms: Vec<String> = self
            .terms
            .iter()
            .map(|&(i, w)| format!("{}={w}", METRICS[i].0))
            .collect();
        terms.join(",")
    }
}

/// `KEY=LO:HI`: the range a tuned field is searched in.
#[derive(Clone, Debug, PartialEq)]
pub struct Bound {
    /// The field's path.
    pub key: String,
    /// Lowest value.
    pub lo: f64,
    /// Highest value, above `lo`.
    pub hi: f64,
}

impl Bound {
    /// Parses `KEY=LO:HI` with finite LO < HI (the key is checked later).
    pub fn parse(s: &str) -> Result<Self, StudyError> {
        Self::parse_text(s).map_err(|m| StudyError::spec("bound", m))
    }

    fn parse_text(s: &str) -> Result<Self, String> {
        let form = "must be KEY=LO:HI, e.g. controller.k=1:100";
        let (key, range) = s.split_once('=').ok_or_else(|| form.to_string())?;
        let key = key.trim();
        if key.is_empty() {
            return Err(format!("{form} (the key is missing)"));
        }
        let (lo, hi) = range
            .split_once(':')
            .ok_or_else(|| format!("{form} (got '{range}' after the '=')"))?;
        let number = |what: &str, t: &str| match t.trim().parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(format!("{form}: {what} '{t}' is not a finite number")),
        };
        let (lo, hi) = (number("LO", lo)?, number("HI", hi)?);
        if lo >= hi {
            return Err(format!("{form}: LO ({lo}) must be below HI ({hi})"));
        }
        Ok(Self {
            key: key.to_string(),
            lo,
            hi,
        })
    }
}

/// `--budget`: 1 to [`MAX_BUDGET`] evaluations.
pub fn parse_budget(s: &str) -> Result<usize, StudyError> {
    parse_budget_text(s).map_err(|m| StudyError::spec("budget", m))
}

fn parse_budget_text(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(v) if (1..=MAX_BUDGET).contains(&v) => Ok(v),
        _ => Err(format!(
            "must be a whole number of evaluations from 1 to {MAX_BUDGET}"
        )),
    }
}

/// How a budget is spent: `particles` × `generations` evaluations (at most the
/// budget; what does not fill a whole generation is left unused).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Budget {
    /// Swarm size: a tenth of the budget, 4 to 40 (the budget itself when below 4).
    pub particles: usize,
    /// Generations, the first being the initial swarm.
    pub generations: usize,
}

impl Budget {
    /// The split of `budget` evaluations.
    pub fn of(budget: usize) -> Self {
        let particles = (budget / 10).clamp(4, 40).min(budget).max(1);
        Self {
            particles,
            generations: budget / particles,
        }
    }

    /// Evaluations run.
    pub fn evaluations(self) -> usize {
        self.particles * self.generations
    }
}

/// One tuned field: its path and range.
#[derive(Clone, Debug)]
pub struct Param {
    /// The key as given.
    pub key: String,
    pub(super) path: FieldPath,
    /// Range.
    pub lo: f64,
    /// Range.
    pub hi: f64,
    /// Searched on a log scale (LO > 0).
    pub log: bool,
}

impl Param {
    /// The value at coordinate `u ∈ [0, 1]`; both ends exact.
    pub fn value(&self, u: f64) -> f64 {
        if u <= 0.0 {
            return self.lo;
        }
        if u >= 1.0 {
            return self.hi;
        }
        let v = if self.log {
            (self.lo.ln() + u * (self.hi.ln() - self.lo.ln())).exp()
        } else {
            self.lo + u * (self.hi - self.lo)
        };
        v.clamp(self.lo, self.hi)
    }

    /// The coordinate of `v` (in the range).
    pub fn coordinate(&self, v: f64) -> f64 {
        let u = if self.log {
            (v.ln() - self.lo.ln()) / (self.hi.ln() - self.lo.ln())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        };
        u.clamp(0.0, 1.0)
    }
}

/// The range `key` is searched in when no bound is given: 0.1× to 10× its value in
/// `base` (what [`super::Tuning::new`] uses); refused for an unknown key or a base
/// value of 0.
pub fn default_range(base: &Config, key: &str) -> Result<(f64, f64), TuneError> {
    let table = config_keys::to_table(base);
    let path = config_keys::resolve(&table, base, key).map_err(|e| TuneError {
        flag: "--params",
        message: e.into(),
    })?;
    default_bounds(key, &path.values(&table))
}

/// Bounds [0.1·v, 10·v] around a base value v (for an array: its smallest and largest
/// elements), ordered for negative values; refused for 0 or mixed signs.
pub(super) fn default_bounds(key: &str, values: &[f64]) -> Result<(f64, f64), TuneError> {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if lo > 0.0 {
        Ok((lo / 10.0, hi * 10.0))
    } else if hi < 0.0 {
        Ok((lo * 10.0, hi / 10.0))
    } else {
        Err(TuneError {
            flag: "--bounds",
            message: format!(
                "{key}'s base value is {} (the default range is 0.1x to 10x a nonzero base value); give its range with --bounds {key}=LO:HI",
                if lo == hi {
                    lo.to_string()
                } else {
                    format!("{lo} to {hi}")
                }
            ),
        })
    }
}
