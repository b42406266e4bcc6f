//! The JSON summary of a run (`gaitlab run --summary`), and a run streamed to its CSV
//! while its statistics accumulate.

use std::path::Path;

use anyhow::{Context, Result};
use serde::Serialize;

use super::{AtomicFile, CsvSink};
use crate::sim::metrics::Metrics;
use crate::sim::model::N;
use crate::sim::{Config, ControllerKind};
use crate::sim::{RunOutput, RunStats, SampleSink, SimError, StepEnd};

/// The JSON summary of a run.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// "completed", or the reason the run stopped.
    pub outcome: String,
    /// True when every requested step was walked.
    pub completed: bool,
    /// RK4 step used, s.
    pub dt_s: f64,
    /// Steps requested.
    pub steps: usize,
    /// Simulated time covered, s.
    pub duration_s: f64,
    /// Per-joint metrics (tracking and effort) over every sample.
    pub metrics: Metrics,
    /// The state at the end of each completed step.
    pub step_ends: Vec<StepEnd>,
    /// Each heel strike's impact: the ground's impulse and the kinetic energy it took
    /// (`ground.heel_strike = "impact"` only; left out otherwise).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub impacts: Vec<crate::sim::impact::HeelStrikeImpact>,
    /// Total mechanical energy at the first and last samples, J.
    pub energy_start_j: f64,
    /// See `energy_start_j`.
    pub energy_end_j: f64,
    /// World x of the hip at the first and last samples, m.
    pub hip_x_start_m: f64,
    /// See `hip_x_start_m`.
    pub hip_x_end_m: f64,
    /// Joint order of every per-joint array.
    pub joints: [&'static str; N],
    /// Whether a real foot would hold the run (with `--feasibility`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feasibility: Option<FeasibilityReport>,
    /// What the measured gait asks of the pinned-foot model (runs of a measured gait
    /// only; [`crate::sim::gait_check`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gait: Option<crate::sim::gait_check::GaitCheck>,
    /// What the adaptive law learnt: initial, final and true value of every estimate
    /// (adaptive runs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<crate::sim::estimates::EstimateReport>,
    /// The controller on a computer: its clock, sensors and actuators, and what the run
    /// asked of the motors (sampled runs only; [`crate::sim::sampled`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hardware: Option<HardwareReport>,
    /// How a foot on the ground held (`ground.contact = "foot"` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ground: Option<GroundReport>,
    /// The parameters used.
    pub config: Config,
}

/// The summary's `ground` section: a run with a foot (`ground.contact = "foot"`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroundReport {
    /// `"foot"`.
    pub contact: &'static str,
    /// Whether the run ended on the ground: the biped fell, or its foot lifted or
    /// slipped.
    pub fell: bool,
    /// When, s (`None`: it walked every step).
    pub fell_at_s: Option<f64>,
    /// What the ground could not give first: `tip-toe`, `tip-heel`, `slip`, `lift`
    /// (`None`: nothing, or the biped did not fall).
    pub cause: Option<crate::sim::ground::FallCause>,
    /// Samples in which the sole limited the ankle torque.
    pub limited_samples: u64,
}

impl Summary {
    /// With a foot (`ground.contact = "foot"`): the `ground` section, from the run's
    /// statistics and how the ground ended it; a run the ground ended is not completed
    /// and its outcome says why (it is a result, not an error: exit 0).
    pub fn with_ground(
        mut self,
        config: &Config,
        stats: &RunStats,
        end: Option<crate::sim::ground::GroundEnd>,
    ) -> Self {
        if config.ground.contact != crate::sim::ground::Contact::Foot {
            return self;
        }
        if let Some(end) = end {
            self.completed = false;
            self.outcome = end.to_string();
        }
        self.ground = Some(GroundReport {
            contact: "foot",
            fell: end.is_some(),
            fell_at_s: end.map(|e| e.t_s),
            cause: end.and_then(|e| e.cause),
            limited_samples: stats.foot_limited_samples,
        });
        self
    }
}

/// The hardware part of a summary: the clock, the sensors and the actuators the run
/// had, and the motor figures ([`crate::sim::hardware_stats`]).
#[derive(Clone, Debug, Serialize)]
pub struct HardwareReport {
    /// The controller's rate, Hz.
    pub rate_hz: f64,
    /// Its delay, s.
    pub delay_s: f64,
    /// Integrator steps per control period.
    pub period_steps: u64,
    /// The sensors.
    pub sensors: crate::sim::SensorParams,
    /// The actuators (limits, bandwidth, rotor, envelope).
    pub actuators: crate::sim::ActuatorParams,
    /// Whether the controller's model includes the rotors.
    pub knows_rotor: bool,
    /// Per joint: peaks, RMS torque, positive work per step, samples beyond the
    /// envelope.
    #[serde(flatten)]
    pub figures: crate::sim::hardware_stats::HardwareFigures,
}

impl HardwareReport {
    /// The report of a sampled run's statistics (None for a continuous run).
    pub fn of(config: &Config, stats: &RunStats, dt_s: f64) -> Option<Self> {
        let c = &config.controller;
        c.is_sampled().then(|| Self {
            rate_hz: c.rate_hz,
            delay_s: c.delay_s,
            period_steps: (1.0 / (c.rate_hz * dt_s)).round() as u64,
            sensors: config.sensors,
            actuators: config.actuators,
            knows_rotor: c.knows_rotor,
            figures: stats.hardware.figures(),
        })
    }
}

/// The feasibility part of a summary: how often, and how badly, a flat foot on that
/// ground would lift, slip or tip ([`crate::sim::feasibility`]).
#[derive(Clone, Debug, Serialize)]
pub struct FeasibilityReport {
    /// Fraction of the samples in which the foot would lift (F_y ≤ 0).
    pub lift_fraction: f64,
    /// ... slip (|F_x| > μ F_y).
    pub slip_fraction: f64,
    /// ... tip (the CoP outside the sole).
    pub tip_fraction: f64,
    /// ... do any of the three.
    pub infeasible_fraction: f64,
    /// The counts and the worst cases with their times.
    #[serde(flatten)]
    pub summary: crate::sim::FeasibilitySummary,
    /// The foot and ground judged against.
    pub params: crate::sim::FeasibilityParams,
}

impl FeasibilityReport {
    /// The report of accumulated statistics.
    pub fn from_stats(stats: &RunStats) -> Self {
        let [
            lift_fraction,
            slip_fraction,
            tip_fraction,
            infeasible_fraction,
        ] = stats.feasibility.fractions();
        Self {
            lift_fraction,
            slip_fraction,
            tip_fraction,
            infeasible_fraction,
            summary: stats.feasibility,
            params: stats.feasibility_params,
        }
    }
}

impl Summary {
    /// Builds the summary of a run kept in memory.
    pub fn new(config: &Config, out: &RunOutput) -> Self {
        let mut stats = RunStats::for_config(config);
        for s in &out.samples {
            let _ = stats.on_sample(s);
        }
        stats.step_ends = out.step_ends.clone();
        stats.impacts = out.impacts.clone();
        Self::from_stats(config, &stats, out.error.as_ref(), out.dt_s).with_ground(
            config,
            &stats,
            out.ground_end,
        )
    }

    /// Builds the summary of a streamed run from its statistics.
    pub fn from_stats(
        config: &Config,
        stats: &RunStats,
        error: Option<&SimError>,
        dt_s: f64,
    ) -> Self {
        let (first, last) = (stats.first.as_ref(), stats.last.as_ref());
        Self {
            outcome: error
                .map(|e| e.to_string())
                .unwrap_or_else(|| "completed".into()),
            completed: error.is_none(),
            dt_s,
            steps: config.simulation.steps,
            duration_s: last.map(|s| s.t_s).unwrap_or(0.0),
            metrics: stats.metrics.metrics(),
            step_ends: stats.step_ends.clone(),
            impacts: stats.impacts.clone(),
            ground: None,
            energy_start_j: first.map(|s| s.energy_j).unwrap_or(f64::NAN),
            energy_end_j: last.map(|s| s.energy_j).unwrap_or(f64::NAN),
            hip_x_start_m: first.map(|s| s.hip_world[0]).unwrap_or(f64::NAN),
            hip_x_end_m: last.map(|s| s.hip_world[0]).unwrap_or(f64::NAN),
            joints: crate::sim::JOINT_NAMES,
            feasibility: None,
            // only a measured gait is checked: a polynomial one need not be built again
            gait: if config.gait.source.is_polynomial() {
                None
            } else {
                crate::sim::gait_check::GaitCheck::of_measured(config)
            },
            adaptive: match (first, last) {
                (Some(a), Some(b)) if config.controller.kind == ControllerKind::Adaptive => {
                    crate::sim::estimates::EstimateReport::new(config, a, b).ok()
                }
                _ => None,
            },
            hardware: HardwareReport::of(config, stats, dt_s),
            config: config.clone(),
        }
    }

    /// The summary `gaitlab run --summary` writes of a streamed run (its ground
    /// section, and its feasibility section when `feasibility`).
    pub fn of_run(
        config: &Config,
        stats: &RunStats,
        end: &crate::sim::RunEnd,
        feasibility: bool,
    ) -> Self {
        let mut summary = Self::from_stats(config, stats, end.error.as_ref(), end.dt_s)
            .with_ground(config, stats, end.ground_end);
        if feasibility {
            summary.feasibility = Some(FeasibilityReport::from_stats(stats));
        }
        summary
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serializes")
    }
}

/// Runs a validated configuration, streaming its CSV to `csv` (atomically, if given)
/// while the summary's statistics accumulate: memory stays constant whatever the
/// run's length. Returns the statistics and how the run ended.
pub fn run_to_files(
    valid: &crate::sim::ValidConfig,
    csv: Option<&Path>,
    effort: bool,
) -> Result<(RunStats, crate::sim::RunEnd)> {
    run_to_files_with(valid, csv, effort, false)
}

/// [`run_to_files`], with the feasibility columns in the CSV when `feasibility`.
pub fn run_to_files_with(
    valid: &crate::sim::ValidConfig,
    csv: Option<&Path>,
    effort: bool,
    feasibility: bool,
) -> Result<(RunStats, crate::sim::RunEnd)> {
    let mut stats = RunStats::for_config(valid.config());
    match csv {
        Some(path) => {
            let file = AtomicFile::create(path)?;
            let columns = super::Columns::for_run(valid.config(), effort, feasibility);
            let mut sink = (CsvSink::with(file, columns)?, &mut stats);
            let end = crate::sim::run_streaming(valid, &mut sink)
                .with_context(|| format!("writing CSV {}", path.display()))?;
            let (csv_sink, _) = sink;
            csv_sink
                .finish()
                .with_context(|| format!("writing CSV {}", path.display()))?
                .commit()
                .with_context(|| format!("writing CSV {}", path.display()))?;
            Ok((stats, end))
        }
        None => {
            let end = crate::sim::run_streaming(valid, &mut stats)?;
            Ok((stats, end))
        }
    }
}
