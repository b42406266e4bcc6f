//! The Auto-tune window's state ([`TuneState`]) and contents ([`tune_ui`]).

use egui::Color32;

use crate::app::style::number_text::short;
use crate::app::tools::background_job::JobState;
use crate::app::tools::job_controls::job_controls;
use crate::sim::Config;
use crate::sweep::METRICS;
use crate::tune::{self, Evaluation, Tuning};

use super::job::TuneJob;
use super::spec::{MAX_TUNE_STEPS, TuneSpec};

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
    pub error: Option<crate::app::error::AppError>,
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
    ui.add_enabled_ui(!running, |ui| tune_form(ui, state, base));
    let mut action = None;
    let spec = &state.spec;
    job_controls(
        ui,
        &mut state.job,
        &mut state.error,
        running,
        "Searches on the current configuration, on every core",
        |ctx| {
            let t = spec.tuning(base)?;
            let ctx = ctx.clone();
            TuneJob::start(t, move || ctx.request_repaint())
        },
        |ui, job| {
            let best = job.and_then(TuneJob::best_config);
            if ui
                .add_enabled(best.is_some(), egui::Button::new("Apply best"))
                .on_hover_text("Loads the best configuration so far into the app")
                .clicked()
                && let (Some((config, e)), Some(job)) = (best, job)
            {
                action = Some(TuneAction::Apply {
                    config: Box::new(config),
                    what: format!(
                        "the tuned gains {} (objective {})",
                        describe(job.tuning(), &e),
                        crate::app::style::metric_text::objective_text(
                            &state.spec.weights,
                            e.objective
                        )
                    ),
                });
            }
        },
    );
    let Some(job) = &state.job else {
        return action;
    };
    let b = job.tuning().budget();
    ui.label(format!(
        "{} particles × {} generations, minimizing {}",
        b.particles,
        b.generations,
        crate::app::style::metric_text::objective_words(&weights_of(
            &job.tuning().objective().spec()
        ))
    ));
    match job.best() {
        Some(e) => ui.label(format!(
            "best objective so far: {} at evaluation {}: {}",
            crate::app::style::metric_text::objective_text(&state.spec.weights, e.objective),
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

/// The form: the parameters and their ranges, a key to add, the objective's weights,
/// the budget, the seed and the steps per run.
fn tune_form(ui: &mut egui::Ui, state: &mut TuneState, base: &Config) {
    ui.label(egui::RichText::new("Parameters and their ranges").strong());
    egui::Grid::new("tune-params")
        .num_columns(3)
        .show(ui, |ui| {
            for p in &mut state.spec.params {
                ui.checkbox(&mut p.on, p.key.as_str());
                ui.add(egui::DragValue::new(&mut p.lo).prefix("from ").speed(0.01));
                ui.add(egui::DragValue::new(&mut p.hi).prefix("to ").speed(0.01));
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
    // two to a row: the dock beside the viewport is narrow
    egui::Grid::new("tune-weights")
        .num_columns(2)
        .show(ui, |ui| {
            for (i, (name, _, what)) in METRICS.iter().enumerate() {
                let shown = crate::app::style::metric_text::metric_header(name);
                ui.add(
                    egui::DragValue::new(&mut state.spec.weights[i])
                        .prefix(format!("{shown} x "))
                        .range(0.0..=f64::MAX)
                        .speed(0.001)
                        // shortest round-trip: a weight of 0.00001 reads as typed
                        .custom_formatter(|v, _| format!("{v}")),
                )
                .on_hover_text(format!("{what} (column {name} of the CSV)"));
                if i % 2 == 1 {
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
}

/// The weights over [`METRICS`] of an objective's spec (`rms_e=1,energy=0.5`): the
/// job's, which the form may have changed since.
fn weights_of(spec: &str) -> [f64; METRICS.len()] {
    let mut w = [0.0; METRICS.len()];
    for term in spec.split(',') {
        if let Some((name, weight)) = term.split_once('=')
            && let Some(i) = METRICS.iter().position(|m| m.0 == name.trim())
        {
            w[i] = weight.trim().parse().unwrap_or(0.0);
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A job's objective reads back as the weights it was made of, in the app's names.
    #[test]
    fn a_jobs_objective_reads_in_words() {
        let spec = crate::tune::Objective::parse("rms_e=1,energy=0.5")
            .unwrap()
            .spec();
        let w = weights_of(&spec);
        assert_eq!(
            crate::app::style::metric_text::objective_words(&w),
            "1 × Σ RMS e + 0.5 × energy"
        );
        assert_eq!(weights_of("nonsense,=2,rms_e=x"), [0.0; METRICS.len()]);
    }
}
