//! The checked tuning problem and its search: argmin's particle swarm over the unit
//! box, each generation's runs in parallel and logged in particle order.

use crate::error::StudyError;
use std::fmt::Write as _;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use argmin::core::{CostFunction, Error as ArgminError, Executor, PopulationState};
use argmin::solver::particleswarm::{Particle, ParticleSwarm};
use rand_xoshiro::Xoshiro256PlusPlus;
use rand_xoshiro::rand_core::{RngCore, SeedableRng};
use rayon::prelude::*;

use super::evaluation::{Evaluation, Outcome, Verdict};
use super::spec::{
    Bound, Budget, MAX_BUDGET, MAX_PARAMS, Objective, Param, TuneError, default_bounds,
};
use crate::config_keys;
use crate::csv_record;
use crate::sweep::{self, METRICS, Status};
use gaitlab_sim::Config;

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
            let path =
                config_keys::resolve(&table, base, key).map_err(|m| err("--params", m.into()))?;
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
            base: base.clone(),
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
                let valid = config_keys::from_table(t).and_then(|c| {
                    c.validated()
                        .map(|_| ())
                        .map_err(|e| StudyError::Config(e.to_string()))
                });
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
    pub fn config(&self, values: &[f64]) -> Result<Config, StudyError> {
        self.config_text(values).map_err(StudyError::Config)
    }

    fn config_text(&self, values: &[f64]) -> Result<Config, String> {
        let fields = self
            .params
            .iter()
            .map(|p| &p.path)
            .zip(values.iter().copied());
        config_keys::with_fields(&self.base, &self.table, fields)
    }

    /// Runs the configuration at `values`; None when `stop` cut it short.
    pub fn evaluate(&self, index: usize, values: &[f64], stop: &AtomicBool) -> Option<Evaluation> {
        self.evaluate_config(index, values, self.config_text(values), stop)
    }

    /// Runs the base configuration itself (`values` empty, `index` 0): for the
    /// comparison the command prints when the base is not among the evaluations.
    pub fn evaluate_base(&self, stop: &AtomicBool) -> Option<Evaluation> {
        self.evaluate_config(0, &[], Ok(self.base.clone()), stop)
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
        let columns = ["evaluation", "objective", "best"]
            .into_iter()
            .chain(self.params.iter().map(|p| p.key.as_str()))
            .chain(METRICS.iter().map(|(name, _, _)| *name))
            .chain(["status"]);
        csv_record::line(columns)
    }

    /// The convergence CSV: one row per evaluation in index order; `objective` and
    /// `best` (the lowest feasible objective up to that row) empty where there is none;
    /// a first line `# interrupted: ...` when stopped.
    pub fn csv(&self, outcome: &Outcome) -> String {
        let mut rows = Vec::with_capacity(outcome.evaluations.len());
        let mut best = f64::INFINITY;
        let number = csv_record::number;
        for e in &outcome.evaluations {
            if e.feasible() && e.objective < best {
                best = e.objective;
            }
            let objective = if e.feasible() {
                e.objective
            } else {
                f64::INFINITY
            };
            let mut fields = vec![e.index.to_string(), number(objective), number(best)];
            fields.extend(e.values.iter().map(f64::to_string));
            match &e.metrics {
                Some(m) => fields.extend(m.iter().map(f64::to_string)),
                None => fields.extend(METRICS.iter().map(|_| String::new())),
            }
            fields.push(e.verdict.label().to_string());
            rows.push(csv_record::line(fields));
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
    pub fn preset_text(&self, best: &Evaluation, source: &str) -> Result<String, StudyError> {
        self.preset_text_of(best, source)
            .map_err(StudyError::Config)
    }

    fn preset_text_of(&self, best: &Evaluation, source: &str) -> Result<String, String> {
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
