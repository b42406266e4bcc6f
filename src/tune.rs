//! Auto-tuning of controller gains (`gaitlab tune`): argmin's particle swarm searches
//! a box of configuration fields (set by path, as [`crate::sweep`] sets them) for the
//! lowest weighted sum of summary metrics ([`crate::sweep::METRICS`]).
//!
//! # The search
//!
//! Each field's range `LO:HI` is mapped to a coordinate `u ∈ [0, 1]` (on a log scale
//! when LO > 0, so each decade of a gain gets the same share; linearly otherwise) and
//! the swarm flies in the unit box. A budget of B evaluations is P particles × G
//! generations ([`Budget`]); each generation's P runs are independent and run in
//! parallel (rayon), and their results are taken in particle order, so the search is
//! the same for any number of threads. The swarm's random numbers come from a
//! xoshiro256++ generator seeded with `--seed`: the same seed gives the same
//! evaluations, digit for digit. Particle 0 starts at the base configuration's values
//! when they lie in the box (the tuned result is then never worse than the base).
//!
//! # Infeasible runs
//!
//! A run that fails (diverges, falls, loses its inertia, or a configuration that does
//! not validate), or that reaches a torque limit on any sample, is infeasible: its
//! objective is +∞ for the swarm (it is rejected, never ranked against a feasible
//! one), and the convergence CSV leaves its objective empty and says why in `status`.

use std::fmt::Write as _;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use argmin::core::{CostFunction, Error as ArgminError, Executor, PopulationState};
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use rand_xoshiro::Xoshiro256PlusPlus;
use rand_xoshiro::rand_core::{RngCore, SeedableRng};
use rayon::prelude::*;

use crate::config_keys::{self, FieldPath};
use crate::sim::Config;
use crate::sweep::{self, METRICS, Status};

/// Evaluations when `--budget` is not given.
pub const DEFAULT_BUDGET: usize = 200;
/// Most evaluations one tuning may ask for.
pub const MAX_BUDGET: usize = 100_000;
/// The objective when `--objective` is not given.
pub const DEFAULT_OBJECTIVE: &str = "rms_e=1";
/// Most fields tuned at once.
pub const MAX_PARAMS: usize = 32;

/// A refused tuning, with the flag to blame.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneError {
    /// `--params`, `--bounds`, ...
    pub flag: &'static str,
    /// Why, and what to change.
    pub message: String,
}

impl std::fmt::Display for TuneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.flag, self.message)
    }
}

impl std::error::Error for TuneError {}

/// What is minimised: Σ weight · metric over the terms, summed in their order from 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    /// (index into [`METRICS`], weight ≥ 0).
    terms: Vec<(usize, f64)>,
}

impl Objective {
    /// Parses `METRIC=WEIGHT[,METRIC=WEIGHT...]`: known metrics, each once, finite
    /// weights ≥ 0, at least one above 0.
    pub fn parse(s: &str) -> Result<Self, String> {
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

    /// The objective of a run's metric values ([`sweep::cell_metrics`]).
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
    pub fn parse(s: &str) -> Result<Self, String> {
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
pub fn parse_budget(s: &str) -> Result<usize, String> {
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
    path: FieldPath,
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

/// A checked tuning problem: the base configuration, the fields and their ranges, the
/// objective, the budget and the seed.
#[derive(Clone, Debug)]
pub struct Tuning {
    base: Config,
    table: toml::Table,
    params: Vec<Param>,
    objective: Objective,
    budget: Budget,
    seed: u64,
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

impl Tuning {
    /// Checks the keys against `base` (its `--steps` applied), the bounds (given, or
    /// [0.1·v, 10·v] of a base value v ≠ 0), and that each field at each end of its
    /// range, the others at their base values, is a valid configuration.
    pub fn new(
        base: &Config,
        keys: &[String],
        bounds: &[Bound],
        objective: Objective,
        budget: usize,
        seed: u64,
    ) -> Result<Self, TuneError> {
        let err = |flag, message| TuneError { flag, message };
        if keys.is_empty() {
            return Err(err("--params", "give at least one key".into()));
        }
        if keys.len() > MAX_PARAMS {
            return Err(err(
                "--params",
                format!("{} keys are too many (at most {MAX_PARAMS})", keys.len()),
            ));
        }
        if !(1..=MAX_BUDGET).contains(&budget) {
            return Err(err(
                "--budget",
                format!("must be from 1 to {MAX_BUDGET} evaluations"),
            ));
        }
        let table = config_keys::to_table(base);
        let mut params = Vec::with_capacity(keys.len());
        for (i, key) in keys.iter().enumerate() {
            if keys[..i].contains(key) {
                return Err(err("--params", format!("'{key}' is given twice")));
            }
            let path = config_keys::resolve(&table, base, key).map_err(|m| err("--params", m))?;
            if path.is_integer() {
                return Err(err(
                    "--params",
                    format!("{key} takes whole numbers only; tune searches continuous fields"),
                ));
            }
            let (lo, hi) = match bounds.iter().find(|b| &b.key == key) {
                Some(b) => (b.lo, b.hi),
                None => default_bounds(key, &path.values(&table))?,
            };
            params.push(Param {
                key: key.clone(),
                path,
                lo,
                hi,
                log: lo > 0.0,
            });
        }
        if let Some(b) = bounds.iter().find(|b| !keys.contains(&b.key)) {
            return Err(err(
                "--bounds",
                format!(
                    "'{}' is not one of --params ({}); add it there or drop its bound",
                    b.key,
                    keys.join(",")
                ),
            ));
        }
        let tuning = Self {
            base: *base,
            table,
            params,
            objective,
            budget: Budget::of(budget),
            seed,
        };
        for p in &tuning.params {
            for v in [p.lo, p.hi] {
                let mut t = tuning.table.clone();
                config_keys::set(&mut t, &p.path, v);
                let flag = if bounds.iter().any(|b| b.key == p.key) {
                    "--bounds"
                } else {
                    "--params"
                };
                let valid = config_keys::from_table(t)
                    .and_then(|c| c.validated().map(|_| ()).map_err(|e| e.to_string()));
                if let Err(e) = valid {
                    return Err(err(
                        flag,
                        format!(
                            "{} = {v} (an end of its range {}:{}) is not a valid configuration: {e}; give a range that is, with --bounds {}=LO:HI",
                            p.key, p.lo, p.hi, p.key
                        ),
                    ));
                }
            }
        }
        Ok(tuning)
    }

    /// The tuned fields.
    pub fn params(&self) -> &[Param] {
        &self.params
    }

    /// The objective.
    pub fn objective(&self) -> &Objective {
        &self.objective
    }

    /// The budget's split.
    pub fn budget(&self) -> Budget {
        self.budget
    }

    /// The base configuration.
    pub fn base(&self) -> &Config {
        &self.base
    }

    /// The base configuration's values of the fields, when each is one number within
    /// its range (an array without an index: all elements equal).
    pub fn base_values(&self) -> Option<Vec<f64>> {
        self.params
            .iter()
            .map(|p| {
                let v = p.path.values(&self.table);
                let first = *v.first()?;
                (v.iter().all(|&x| x == first) && (p.lo..=p.hi).contains(&first)).then_some(first)
            })
            .collect()
    }

    /// The configuration with the fields at `values` (set in `--params` order; not
    /// yet validated).
    pub fn config(&self, values: &[f64]) -> Result<Config, String> {
        let mut t = self.table.clone();
        for (p, &v) in self.params.iter().zip(values) {
            config_keys::set(&mut t, &p.path, v);
        }
        config_keys::from_table(t)
    }

    /// Runs the configuration at `values`; None when `stop` cut it short.
    pub fn evaluate(&self, index: usize, values: &[f64], stop: &AtomicBool) -> Option<Evaluation> {
        self.evaluate_config(index, values, self.config(values), stop)
    }

    /// Runs the base configuration itself (`values` empty, `index` 0): for the
    /// comparison the command prints when the base is not among the evaluations.
    pub fn evaluate_base(&self, stop: &AtomicBool) -> Option<Evaluation> {
        self.evaluate_config(0, &[], Ok(self.base), stop)
    }

    fn evaluate_config(
        &self,
        index: usize,
        values: &[f64],
        config: Result<Config, String>,
        stop: &AtomicBool,
    ) -> Option<Evaluation> {
        let infeasible = |metrics, verdict| Evaluation {
            index,
            values: values.to_vec(),
            metrics,
            verdict,
            objective: f64::INFINITY,
        };
        let Some(valid) = config.ok().and_then(|c| c.validated().ok()) else {
            return Some(infeasible(None, Verdict::Failed(Status::Invalid)));
        };
        let (metrics, status) = sweep::run_until_stopped(&valid, stop)?;
        let values_m = sweep::cell_metrics(&metrics);
        let verdict = if status != Status::Ok {
            Verdict::Failed(status)
        } else if metrics.effort.saturated_fraction.iter().any(|&f| f > 0.0) {
            Verdict::TorqueLimit
        } else {
            Verdict::Ok
        };
        let objective = self.objective.value(&values_m);
        if verdict != Verdict::Ok || !objective.is_finite() {
            return Some(infeasible(Some(values_m), verdict));
        }
        Some(Evaluation {
            index,
            values: values.to_vec(),
            metrics: Some(values_m),
            verdict,
            objective,
        })
    }

    /// The search: every evaluation, in order; `on_evaluation` is called with each
    /// as it finishes (from any thread, so not in index order), and `stop` (Ctrl+C)
    /// ends it after the runs in flight are abandoned.
    pub fn run(&self, stop: &AtomicBool, on_evaluation: &(dyn Fn(&Evaluation) + Sync)) -> Outcome {
        let log = Mutex::new(Vec::with_capacity(self.budget.evaluations()));
        let problem = SwarmProblem {
            tuning: self,
            log: &log,
            stop,
            on_evaluation,
            next: AtomicUsize::new(0),
        };
        let d = self.params.len();
        let n = self.budget.particles;
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(self.seed);
        let unit =
            |rng: &mut Xoshiro256PlusPlus| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let mut positions: Vec<Vec<f64>> = (0..n)
            .map(|_| (0..d).map(|_| unit(&mut rng)).collect())
            .collect();
        let velocities: Vec<Vec<f64>> = (0..n)
            .map(|_| (0..d).map(|_| 2.0 * unit(&mut rng) - 1.0).collect())
            .collect();
        let mut first: Vec<Vec<f64>> = positions.iter().map(|u| self.values_at(u)).collect();
        if let Some(base) = self.base_values() {
            positions[0] = self
                .params
                .iter()
                .zip(&base)
                .map(|(p, &v)| p.coordinate(v))
                .collect();
            first[0] = base;
        }
        let Some(costs) = problem.evaluate_batch(&first) else {
            return self.outcome(log, true);
        };
        if self.budget.generations <= 1 {
            return self.outcome(log, false);
        }
        let particles: Vec<Particle<Vec<f64>, f64>> = positions
            .into_iter()
            .zip(costs)
            .zip(velocities)
            .map(|((p, c), v)| Particle::new(p, c, v))
            .collect();
        rng.jump();
        let solver = ParticleSwarm::new((vec![0.0; d], vec![1.0; d]), n).with_rng_generator(rng);
        let result = Executor::new(problem, solver)
            .configure(|state: PopulationState<Particle<Vec<f64>, f64>, f64>| {
                state
                    .population(particles)
                    .max_iters((self.budget.generations - 1) as u64)
            })
            .timer(false)
            .run();
        let interrupted = result.is_err()
            || log
                .lock()
                .map_or(true, |l| l.len() < self.budget.evaluations());
        self.outcome(log, interrupted)
    }

    fn values_at(&self, u: &[f64]) -> Vec<f64> {
        self.params
            .iter()
            .zip(u)
            .map(|(p, &u)| p.value(u))
            .collect()
    }

    fn outcome(&self, log: Mutex<Vec<Evaluation>>, interrupted: bool) -> Outcome {
        Outcome {
            evaluations: log.into_inner().unwrap_or_else(|e| e.into_inner()),
            interrupted,
        }
    }

    /// The convergence CSV's header (no newline): `evaluation,objective,best`, the
    /// tuned keys, the metrics, `status`.
    pub fn csv_header(&self) -> String {
        let mut h = String::from("evaluation,objective,best");
        for p in &self.params {
            let _ = write!(h, ",{}", p.key);
        }
        for (name, _, _) in METRICS {
            let _ = write!(h, ",{name}");
        }
        h.push_str(",status");
        h
    }

    /// The convergence CSV: one row per evaluation in index order; `objective` and
    /// `best` (the lowest feasible objective up to that row) empty where there is none;
    /// a first line `# interrupted: ...` when stopped.
    pub fn csv(&self, outcome: &Outcome) -> String {
        let mut rows = Vec::with_capacity(outcome.evaluations.len());
        let mut best = f64::INFINITY;
        let number = |v: f64| {
            if v.is_finite() {
                v.to_string()
            } else {
                String::new()
            }
        };
        for e in &outcome.evaluations {
            if e.feasible() && e.objective < best {
                best = e.objective;
            }
            let objective = if e.feasible() {
                e.objective
            } else {
                f64::INFINITY
            };
            let mut r = format!("{},{},{}", e.index, number(objective), number(best));
            for v in &e.values {
                let _ = write!(r, ",{v}");
            }
            match &e.metrics {
                Some(m) => m.iter().for_each(|v| {
                    let _ = write!(r, ",{v}");
                }),
                None => METRICS.iter().for_each(|_| r.push(',')),
            }
            let _ = write!(r, ",{}", e.verdict.label());
            rows.push(r);
        }
        let interrupted = outcome.interrupted.then(|| {
            format!(
                "stopped by Ctrl+C after {} of {} evaluations; the best so far is written",
                outcome.evaluations.len(),
                self.budget.evaluations()
            )
        });
        sweep::csv_text(&self.csv_header(), &rows, None, interrupted.as_deref())
    }

    /// The tuned preset: comment lines saying how it was found, then the whole
    /// configuration (its floats in shortest round-trip form, so that reading it back
    /// gives this configuration bit for bit).
    pub fn preset_text(&self, best: &Evaluation, source: &str) -> Result<String, String> {
        let config = self.config(&best.values)?;
        let mut s = format!(
            "# gaitlab tune: the best of {} evaluations (seed {}), from {source} with simulation.steps = {}\n",
            self.budget.evaluations(),
            self.seed,
            self.base.simulation.steps
        );
        let _ = writeln!(
            s,
            "# objective {} = {} (evaluation {})",
            self.objective.spec(),
            best.objective,
            best.index
        );
        for (p, v) in self.params.iter().zip(&best.values) {
            let _ = writeln!(s, "# {} = {v} (searched {}:{})", p.key, p.lo, p.hi);
        }
        s.push_str(&config.to_toml_string());
        Ok(s)
    }
}

/// The range `key` is searched in when no bound is given: 0.1× to 10× its value in
/// `base` (what [`Tuning::new`] uses); refused for an unknown key or a base value of 0.
pub fn default_range(base: &Config, key: &str) -> Result<(f64, f64), TuneError> {
    let table = config_keys::to_table(base);
    let path = config_keys::resolve(&table, base, key).map_err(|message| TuneError {
        flag: "--params",
        message,
    })?;
    default_bounds(key, &path.values(&table))
}

/// Bounds [0.1·v, 10·v] around a base value v (for an array: its smallest and largest
/// elements), ordered for negative values; refused for 0 or mixed signs.
fn default_bounds(key: &str, values: &[f64]) -> Result<(f64, f64), TuneError> {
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

/// The swarm's cost function: a generation's positions, run in parallel, logged in
/// order.
struct SwarmProblem<'a> {
    tuning: &'a Tuning,
    log: &'a Mutex<Vec<Evaluation>>,
    stop: &'a AtomicBool,
    on_evaluation: &'a (dyn Fn(&Evaluation) + Sync),
    /// The index of the next evaluation.
    next: AtomicUsize,
}

impl SwarmProblem<'_> {
    /// Runs a batch of candidate values in parallel; their objectives (+∞ when
    /// infeasible), or None when stopped (the finished ones are logged).
    fn evaluate_batch(&self, candidates: &[Vec<f64>]) -> Option<Vec<f64>> {
        // batches run one after another: the indices follow the swarm's order
        let start = self.next.fetch_add(candidates.len(), Ordering::Relaxed);
        let results: Vec<Option<Evaluation>> = candidates
            .par_iter()
            .enumerate()
            .map(|(i, values)| {
                let e = self.tuning.evaluate(start + i, values, self.stop);
                if let Some(e) = &e {
                    (self.on_evaluation)(e);
                }
                e
            })
            .collect();
        let complete = results.iter().all(Option::is_some);
        let costs = results.iter().flatten().map(|e| e.objective).collect();
        if let Ok(mut log) = self.log.lock() {
            log.extend(results.into_iter().flatten());
        }
        complete.then_some(costs)
    }
}

impl CostFunction for SwarmProblem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, position: &Vec<f64>) -> Result<f64, ArgminError> {
        let mut costs = self.bulk_cost(std::slice::from_ref(position))?;
        costs
            .pop()
            .ok_or_else(|| argmin::core::Error::msg("no cost"))
    }

    fn bulk_cost<P>(&self, positions: &[P]) -> Result<Vec<f64>, ArgminError>
    where
        P: std::borrow::Borrow<Vec<f64>> + argmin::core::SyncAlias,
        f64: argmin::core::SendAlias,
        Self: argmin::core::SyncAlias,
    {
        let candidates: Vec<Vec<f64>> = positions
            .iter()
            .map(|u| self.tuning.values_at(u.borrow()))
            .collect();
        self.evaluate_batch(&candidates)
            .ok_or_else(|| argmin::core::Error::msg("stopped by Ctrl+C"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objectives_parse_and_sum_in_order() {
        let o = Objective::parse("rms_e=1,chatter=0.001").unwrap();
        assert_eq!(o.spec(), "rms_e=1,chatter=0.001");
        let mut m = [0.0; METRICS.len()];
        m[5] = 0.5;
        m[8] = 100.0;
        assert_eq!(o.value(&m), 0.5 + 0.1);
        for bad in [
            "",
            "rms_e",
            "speed=1",
            "rms_e=-1",
            "rms_e=nan",
            "rms_e=0",
            "rms_e=1,rms_e=2",
        ] {
            assert!(Objective::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn bounds_budgets_and_coordinates() {
        assert_eq!(
            Bound::parse("controller.k=1:100").unwrap(),
            Bound {
                key: "controller.k".into(),
                lo: 1.0,
                hi: 100.0
            }
        );
        for bad in ["k", "=1:2", "k=2:1", "k=1:1", "k=1", "k=x:2", "k=1:inf"] {
            assert!(Bound::parse(bad).is_err(), "{bad}");
        }
        assert_eq!(
            Budget::of(200),
            Budget {
                particles: 20,
                generations: 10
            }
        );
        assert_eq!(
            Budget::of(3),
            Budget {
                particles: 3,
                generations: 1
            }
        );
        assert_eq!(Budget::of(24).evaluations(), 24);
        assert!(Budget::of(1001).evaluations() <= 1001);
        for bad in ["0", "100001", "-1", "x"] {
            assert!(parse_budget(bad).is_err(), "{bad}");
        }
        let base = Config::preset("case2-smc").unwrap();
        let t = Tuning::new(
            &base,
            &["controller.k".into()],
            &[],
            Objective::parse(DEFAULT_OBJECTIVE).unwrap(),
            10,
            0,
        )
        .unwrap();
        let p = &t.params()[0];
        assert_eq!((p.lo, p.hi, p.log), (2.0, 200.0, true));
        assert_eq!((p.value(0.0), p.value(1.0)), (2.0, 200.0));
        assert!((p.value(0.5) - 20.0).abs() < 1e-9);
        assert!((p.coordinate(20.0) - 0.5).abs() < 1e-12);
        assert_eq!(t.base_values(), Some(vec![20.0]));
    }
}
