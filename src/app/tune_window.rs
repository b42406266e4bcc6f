//! Tools > Auto-tune: `gaitlab tune` in the app. A particle swarm ([`crate::tune`])
//! searches the chosen keys' ranges on the current configuration for the lowest
//! weighted sum of metrics, on a background thread (each generation's runs in
//! parallel); the window shows the evaluations done, the best objective so far, and
//! "Apply best" loads the best configuration. The same seed gives the same search.
//!
//! The job ([`TuneJob`]) and the form ([`TuneSpec`]) need no window; [`tune_ui`] draws
//! the window's contents from plain state ([`TuneState`]).

use std::sync::{Arc, Mutex};

use egui::Color32;

use crate::sim::Config;
use crate::sweep::METRICS;
use crate::tune::{self, Bound, Evaluation, Objective, Outcome, Tuning};

use super::background_job::{BackgroundJob, JobState, Shared};
use super::gain_map::short;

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
    pub fn objective(&self) -> Result<Objective, String> {
        let terms: Vec<String> = METRICS
            .iter()
            .zip(&self.weights)
            .filter(|(_, w)| **w != 0.0)
            .map(|(m, w)| format!("{}={w}", m.0))
            .collect();
        if terms.is_empty() {
            return Err("give at least one metric a weight above 0".into());
        }
        Objective::parse(&terms.join(",")).map_err(|e| format!("objective: {e}"))
    }

    /// The tuning problem on `base` (its steps replaced by [`TuneSpec::steps`]),
    /// checked by [`Tuning::new`].
    pub fn tuning(&self, base: &Config) -> Result<Tuning, String> {
        if !(1..=MAX_TUNE_STEPS).contains(&self.steps) {
            return Err(format!("steps per run must be from 1 to {MAX_TUNE_STEPS}"));
        }
        let on: Vec<&TuneParam> = self.params.iter().filter(|p| p.on).collect();
        if on.is_empty() {
            return Err("tick at least one parameter to tune".into());
        }
        let mut bounds = Vec::with_capacity(on.len());
        for p in &on {
            if !(p.lo.is_finite() && p.hi.is_finite() && p.lo < p.hi) {
                return Err(format!(
                    "{}: the range must be finite numbers LO < HI (got {} to {})",
                    p.key, p.lo, p.hi
                ));
            }
            bounds.push(Bound {
                key: p.key.clone(),
                lo: p.lo,
                hi: p.hi,
            });
        }
        let keys: Vec<String> = on.iter().map(|p| p.key.clone()).collect();
        let mut base = *base;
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
            format!("{what}: {}", e.message)
        })
    }
}

/// What the search has found so far.
#[derive(Default)]
struct Found {
    /// The best feasible evaluation so far (lowest objective, earliest of equals).
    best: Mutex<Option<Evaluation>>,
    outcome: Mutex<Option<Outcome>>,
}

/// A tuning running (or run) on a background thread. Dropping it cancels it.
pub struct TuneJob {
    tuning: Arc<Tuning>,
    job: BackgroundJob<Found>,
}

impl TuneJob {
    /// Starts the search on a background thread; `notify` is called after each
    /// evaluation and at the end (from the worker threads).
    pub fn start(
        tuning: Tuning,
        notify: impl Fn() + Send + Sync + 'static,
    ) -> Result<Self, String> {
        let tuning = Arc::new(tuning);
        let notify = Arc::new(notify);
        let (t, n) = (tuning.clone(), notify.clone());
        let job = BackgroundJob::start(
            "tune",
            Found::default(),
            move |sh: &Shared<Found>| {
                let found = &sh.results;
                let outcome = t.run(sh.stop(), &|e: &Evaluation| {
                    sh.count_one();
                    if e.feasible()
                        && let Ok(mut b) = found.best.lock()
                    {
                        let better = match &*b {
                            None => true,
                            Some(b) => {
                                e.objective < b.objective
                                    || (e.objective == b.objective && e.index < b.index)
                            }
                        };
                        if better {
                            *b = Some(e.clone());
                        }
                    }
                    n();
                });
                if let Ok(mut b) = found.best.lock() {
                    *b = outcome.best().cloned();
                }
                if let Ok(mut o) = found.outcome.lock() {
                    *o = Some(outcome);
                }
            },
            move || notify(),
        )?;
        Ok(Self { tuning, job })
    }

    /// The problem.
    pub fn tuning(&self) -> &Tuning {
        &self.tuning
    }

    /// Asks it to stop (the runs in flight are abandoned).
    pub fn cancel(&self) {
        self.job.cancel();
    }

    /// (evaluations done, evaluations the budget runs).
    pub fn progress(&self) -> (usize, usize) {
        (self.job.done(), self.tuning.budget().evaluations())
    }

    /// Running, done or cancelled.
    pub fn state(&self) -> JobState {
        self.job.state(|| {
            self.job
                .results()
                .outcome
                .lock()
                .is_ok_and(|o| o.as_ref().is_some_and(|o| !o.interrupted))
        })
    }

    /// Blocks until the thread has ended (for tests and scripts).
    pub fn wait(&self) {
        self.job.wait();
    }

    /// The best feasible evaluation so far.
    pub fn best(&self) -> Option<Evaluation> {
        self.job.results().best.lock().ok().and_then(|b| b.clone())
    }

    /// The whole search, once it has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.job
            .results()
            .outcome
            .lock()
            .ok()
            .and_then(|o| o.clone())
    }

    /// The best configuration so far (its steps those of the search) and its
    /// evaluation.
    pub fn best_config(&self) -> Option<(Config, Evaluation)> {
        let best = self.best()?;
        let config = self.tuning.config(&best.values).ok()?;
        Some((config, best))
    }
}

/// What the window asks the app to do.
#[derive(Clone, Debug, PartialEq)]
pub enum TuneAction {
    /// Load this configuration (the best), with a note for the status bar.
    Apply {
        /// The best configuration (its steps those of the search).
        config: Box<Config>,
        /// What was loaded.
        what: String,
    },
}

/// The Auto-tune window's state.
pub struct TuneState {
    /// The window is open.
    pub open: bool,
    /// The form.
    pub spec: TuneSpec,
    /// The key picked to add.
    pub add: String,
    /// The tuning running or shown.
    pub job: Option<TuneJob>,
    /// Why the last Run was refused.
    pub error: Option<String>,
}

impl TuneState {
    /// A closed window with the default form on `base`.
    pub fn new(base: &Config) -> Self {
        Self {
            open: false,
            spec: TuneSpec::new(base),
            add: "gait.step_length_m".into(),
            job: None,
            error: None,
        }
    }
}

/// `controller.k = 200, controller.lambda = 18.7`.
fn describe(tuning: &Tuning, e: &Evaluation) -> String {
    tuning
        .params()
        .iter()
        .zip(&e.values)
        .map(|(p, v)| format!("{} = {}", p.key, short(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The window's contents: the form, Run / Cancel, the progress, the best so far and
/// "Apply best". Returns what "Apply best" asks for.
pub fn tune_ui(ui: &mut egui::Ui, state: &mut TuneState, base: &Config) -> Option<TuneAction> {
    let running = state
        .job
        .as_ref()
        .is_some_and(|j| j.state() == JobState::Running);
    ui.add_enabled_ui(!running, |ui| {
        ui.label(egui::RichText::new("Parameters and their ranges").strong());
        egui::Grid::new("tune-params")
            .num_columns(3)
            .show(ui, |ui| {
                for p in &mut state.spec.params {
                    ui.checkbox(&mut p.on, p.key.as_str());
                    ui.add(
                        egui::DragValue::new(&mut p.lo)
                            .prefix(format!("{} LO ", p.key))
                            .speed(0.01),
                    );
                    ui.add(
                        egui::DragValue::new(&mut p.hi)
                            .prefix(format!("{} HI ", p.key))
                            .speed(0.01),
                    );
                    ui.end_row();
                }
            });
        ui.horizontal(|ui| {
            let keys = crate::config_keys::numeric_keys(base);
            egui::ComboBox::from_label("key to add")
                .selected_text(state.add.as_str())
                .height(320.0)
                .show_ui(ui, |ui| {
                    for k in keys {
                        ui.selectable_value(&mut state.add, k.clone(), k);
                    }
                });
            if ui.button("Add").clicked() {
                let key = state.add.clone();
                state.spec.add_key(base, &key);
            }
            if ui
                .button("Reset ranges")
                .on_hover_text("0.1x to 10x the current values, as gaitlab tune")
                .clicked()
            {
                state.spec.reset_ranges(base);
            }
        });
        let unused = state.spec.unused_keys(base);
        if !unused.is_empty() {
            for why in &unused {
                ui.colored_label(Color32::from_rgb(230, 160, 40), why);
            }
            let gains: Vec<String> = base.controller.kind.gains()[..2]
                .iter()
                .map(|g| format!("controller.{g}"))
                .collect();
            if ui
                .button(format!("Tune {}", gains.join(" and ")))
                .on_hover_text("Tunes two gains the current controller reads, and no other key")
                .clicked()
            {
                state.spec.tune_the_law(base);
            }
        }
        ui.label(egui::RichText::new("Objective: the sum of weight x metric").strong());
        egui::Grid::new("tune-weights")
            .num_columns(4)
            .show(ui, |ui| {
                for (i, (name, unit, what)) in METRICS.iter().enumerate() {
                    ui.add(
                        egui::DragValue::new(&mut state.spec.weights[i])
                            .prefix(format!("{name} x "))
                            .range(0.0..=f64::MAX)
                            .speed(0.001)
                            // shortest round-trip: a weight of 0.00001 reads as typed
                            .custom_formatter(|v, _| format!("{v}")),
                    )
                    .on_hover_text(format!("{what} [{unit}]"));
                    if i % 4 == 3 {
                        ui.end_row();
                    }
                }
            });
        ui.horizontal(|ui| {
            ui.add(
                egui::DragValue::new(&mut state.spec.budget)
                    .prefix("budget ")
                    .range(1..=tune::MAX_BUDGET),
            )
            .on_hover_text("Evaluations: a swarm of a tenth of them (4 to 40 particles)");
            ui.add(egui::DragValue::new(&mut state.spec.seed).prefix("seed "));
            ui.add(
                egui::DragValue::new(&mut state.spec.steps)
                    .prefix("steps per run ")
                    .range(1..=MAX_TUNE_STEPS),
            );
        });
    });
    let mut action = None;
    ui.horizontal(|ui| {
        if ui
            .add_enabled(!running, egui::Button::new("Run"))
            .on_hover_text("Searches on the current configuration, on every core")
            .clicked()
        {
            state.error = None;
            match state.spec.tuning(base) {
                Ok(t) => {
                    let ctx = ui.ctx().clone();
                    match TuneJob::start(t, move || ctx.request_repaint()) {
                        Ok(job) => state.job = Some(job),
                        Err(e) => state.error = Some(e),
                    }
                }
                Err(e) => state.error = Some(e),
            }
        }
        if ui
            .add_enabled(running, egui::Button::new("Cancel"))
            .clicked()
            && let Some(j) = &state.job
        {
            j.cancel();
        }
        let best = state.job.as_ref().and_then(TuneJob::best_config);
        if ui
            .add_enabled(best.is_some(), egui::Button::new("Apply best"))
            .on_hover_text("Loads the best configuration so far into the app")
            .clicked()
            && let (Some((config, e)), Some(job)) = (best, &state.job)
        {
            action = Some(TuneAction::Apply {
                config: Box::new(config),
                what: format!(
                    "the tuned gains {} (objective {})",
                    describe(job.tuning(), &e),
                    short(e.objective)
                ),
            });
        }
    });
    if let Some(e) = &state.error {
        ui.colored_label(Color32::from_rgb(235, 80, 80), format!("Not run: {e}"));
    }
    let Some(job) = &state.job else {
        return action;
    };
    let (done, total) = job.progress();
    let b = job.tuning().budget();
    let note = match job.state() {
        JobState::Running => format!("{done} / {total} evaluations"),
        JobState::Done => format!("{done} / {total} evaluations, done"),
        JobState::Cancelled => format!("cancelled after {done} of {total} evaluations"),
    };
    ui.add(
        egui::ProgressBar::new(done as f32 / total.max(1) as f32)
            .text(note)
            .desired_width(ui.available_width().min(480.0)),
    );
    ui.label(format!(
        "{} particles x {} generations; objective {}",
        b.particles,
        b.generations,
        job.tuning().objective().spec()
    ));
    match job.best() {
        Some(e) => ui.label(format!(
            "best objective so far: {} at evaluation {}: {}",
            e.objective,
            e.index,
            describe(job.tuning(), &e)
        )),
        None => ui.label("no feasible evaluation yet"),
    };
    if let Some(o) = job.outcome() {
        let feasible = o.evaluations.iter().filter(|e| e.feasible()).count();
        ui.label(format!(
            "{feasible} of {} evaluations feasible (the others failed or reached a torque limit)",
            o.evaluations.len()
        ));
    }
    action
}
