//! The Auto-tune form ([`TuneSpec`]): the keys and their ranges, the weights, the
//! budget, checked into a tuning problem.

use crate::app::error::{AppError, AppResult};
use crate::sim::Config;
use crate::sweep::METRICS;
use crate::tune::{self, Bound, Objective, Tuning};

/// The keys offered first (others can be added).
pub const DEFAULT_KEYS: [&str; 5] = [
    "controller.k",
    "controller.lambda",
    "controller.phi",
    "controller.kp",
    "controller.kd",
];

/// Most steps a run may walk in the app.
pub const MAX_TUNE_STEPS: usize = 10_000;

/// One key of the form: tuned or not, and its range.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneParam {
    /// The key.
    pub key: String,
    /// Tuned.
    pub on: bool,
    /// Lowest value.
    pub lo: f64,
    /// Highest value.
    pub hi: f64,
}

/// What the Auto-tune window asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct TuneSpec {
    /// The keys, tuned or not.
    pub params: Vec<TuneParam>,
    /// A weight per metric ([`METRICS`] order); 0 leaves it out.
    pub weights: [f64; METRICS.len()],
    /// Evaluations.
    pub budget: usize,
    /// The swarm's seed.
    pub seed: u64,
    /// Steps each run walks.
    pub steps: usize,
}

/// A key's default range on `base`, as the CLI's (0.1x to 10x its value), or 0 to 1
/// where that has none.
fn range_of(base: &Config, key: &str) -> (f64, f64) {
    tune::default_range(base, key).unwrap_or((0.0, 1.0))
}

impl TuneSpec {
    /// The default form on `base`: the keys of [`DEFAULT_KEYS`] with the CLI's default
    /// ranges, two gains of its law tuned (K_p and K_d for CTC, k and λ for SMC; see
    /// [`TuneSpec::tune_the_law`]), `rms_e` weighted 1, a budget of 40, seed 0, 1 step.
    pub fn new(base: &Config) -> Self {
        let params = DEFAULT_KEYS
            .iter()
            .map(|k| {
                let (lo, hi) = range_of(base, k);
                TuneParam {
                    key: k.to_string(),
                    on: false,
                    lo,
                    hi,
                }
            })
            .collect();
        let mut weights = [0.0; METRICS.len()];
        if let Some(i) = METRICS.iter().position(|m| m.0 == "rms_e") {
            weights[i] = 1.0;
        }
        let mut spec = Self {
            params,
            weights,
            budget: 40,
            seed: 0,
            steps: 1,
        };
        spec.tune_the_law(base);
        spec
    }

    /// Tunes the first two gains that the law of `base` reads
    /// ([`crate::sim::ControllerKind::gains`]: K_p and K_d for CTC, λ and k for both
    /// SMC laws) and no other key: tuning a gain the law ignores finds nothing.
    pub fn tune_the_law(&mut self, base: &Config) {
        let gains = &base.controller.kind.gains()[..2];
        for g in gains {
            self.add_key(base, &format!("controller.{g}"));
        }
        for p in &mut self.params {
            p.on = gains.iter().any(|g| p.key == format!("controller.{g}"));
        }
    }

    /// Why a tuned key changes nothing on `base` (a gain its law does not read), one
    /// line per such key.
    pub fn unused_keys(&self, base: &Config) -> Vec<String> {
        self.params
            .iter()
            .filter(|p| p.on)
            .filter_map(|p| crate::config_keys::unused_gain(base, &p.key))
            .collect()
    }

    /// Adds `key`, tuned, with its default range, unless it is listed already.
    pub fn add_key(&mut self, base: &Config, key: &str) {
        if self.params.iter().any(|p| p.key == key) {
            return;
        }
        let (lo, hi) = range_of(base, key);
        self.params.push(TuneParam {
            key: key.to_string(),
            on: true,
            lo,
            hi,
        });
    }

    /// Every range back to 0.1x to 10x the value in `base`.
    pub fn reset_ranges(&mut self, base: &Config) {
        for p in &mut self.params {
            (p.lo, p.hi) = range_of(base, &p.key);
        }
    }

    /// The objective, `METRIC=WEIGHT,...` over the weights above 0.
    pub fn objective(&self) -> AppResult<Objective> {
        let terms: Vec<String> = METRICS
            .iter()
            .zip(&self.weights)
            .filter(|(_, w)| **w != 0.0)
            .map(|(m, w)| format!("{}={w}", m.0))
            .collect();
        if terms.is_empty() {
            return Err(AppError::field(
                "objective",
                "give at least one metric a weight above 0",
            ));
        }
        Objective::parse(&terms.join(",")).map_err(|e| AppError::field("objective", e.to_string()))
    }

    /// The tuning problem on `base` (its steps replaced by [`TuneSpec::steps`]),
    /// checked by [`Tuning::new`].
    pub fn tuning(&self, base: &Config) -> AppResult<Tuning> {
        if !(1..=MAX_TUNE_STEPS).contains(&self.steps) {
            return Err(AppError::field(
                "steps per run",
                format!("must be from 1 to {MAX_TUNE_STEPS}"),
            ));
        }
        let on: Vec<&TuneParam> = self.params.iter().filter(|p| p.on).collect();
        if on.is_empty() {
            return Err(AppError::field(
                "parameters",
                "tick at least one parameter to tune",
            ));
        }
        let mut bounds = Vec::with_capacity(on.len());
        for p in &on {
            if !(p.lo.is_finite() && p.hi.is_finite() && p.lo < p.hi) {
                return Err(AppError::field(
                    p.key.clone(),
                    format!(
                        "the range must be finite numbers LO < HI (got {} to {})",
                        p.lo, p.hi
                    ),
                ));
            }
            bounds.push(Bound {
                key: p.key.clone(),
                lo: p.lo,
                hi: p.hi,
            });
        }
        let keys: Vec<String> = on.iter().map(|p| p.key.clone()).collect();
        let mut base = base.clone();
        base.simulation.steps = self.steps;
        Tuning::new(
            &base,
            &keys,
            &bounds,
            self.objective()?,
            self.budget,
            self.seed,
        )
        .map_err(|e| {
            let what = match e.flag {
                "--budget" => "budget",
                "--bounds" => "range",
                _ => "parameters",
            };
            AppError::field(what, e.message)
        })
    }
}
