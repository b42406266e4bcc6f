//! Whole runs, streamed: the core hands every sample to a [`SampleSink`] as it
//! integrates, so memory does not grow with the run's length. A CSV writer, the
//! summary's statistics, a renderer waiting for one instant, or a [`Recorder`] for
//! short runs in tests are all sinks.

use std::io;

use super::config::{Config, ValidConfig};
use super::error::{ParamError, SimError};
use super::feasibility::{FeasibilityParams, FeasibilitySummary};
use super::foot::SoleContact;
use super::ground::GroundEnd;
use super::impact::HeelStrikeImpact;
use super::metrics::{Metrics, MetricsAccumulator};
use super::state::{Sample, StepEnd};
use super::walking::Simulation;

/// Receives a run as it is integrated. An error from the sink stops the run.
pub trait SampleSink {
    /// The next sample (the first is the initial state at t = 0).
    fn on_sample(&mut self, sample: &Sample) -> io::Result<()>;
    /// The end of a walking step, after its last sample and before relabeling.
    fn on_step_end(&mut self, _end: &StepEnd) -> io::Result<()> {
        Ok(())
    }
    /// A heel strike's impact (`ground.heel_strike = "impact"`), after the sample
    /// just after it.
    fn on_impact(&mut self, _impact: &HeelStrikeImpact) -> io::Result<()> {
        Ok(())
    }
    /// True when the sink has all it needs: the run stops there, normally.
    fn done(&self) -> bool {
        false
    }
}

impl<S: SampleSink + ?Sized> SampleSink for &mut S {
    fn on_sample(&mut self, sample: &Sample) -> io::Result<()> {
        (**self).on_sample(sample)
    }
    fn on_step_end(&mut self, end: &StepEnd) -> io::Result<()> {
        (**self).on_step_end(end)
    }
    fn on_impact(&mut self, impact: &HeelStrikeImpact) -> io::Result<()> {
        (**self).on_impact(impact)
    }
    fn done(&self) -> bool {
        (**self).done()
    }
}

impl<A: SampleSink, B: SampleSink> SampleSink for (A, B) {
    fn on_sample(&mut self, sample: &Sample) -> io::Result<()> {
        self.0.on_sample(sample)?;
        self.1.on_sample(sample)
    }
    fn on_step_end(&mut self, end: &StepEnd) -> io::Result<()> {
        self.0.on_step_end(end)?;
        self.1.on_step_end(end)
    }
    fn on_impact(&mut self, impact: &HeelStrikeImpact) -> io::Result<()> {
        self.0.on_impact(impact)?;
        self.1.on_impact(impact)
    }
    fn done(&self) -> bool {
        self.0.done() && self.1.done()
    }
}

/// A sink that ignores everything (for timing the integration alone).
#[derive(Clone, Copy, Debug, Default)]
pub struct Discard;

impl SampleSink for Discard {
    fn on_sample(&mut self, _: &Sample) -> io::Result<()> {
        Ok(())
    }
}

/// How a streamed run ended.
#[derive(Clone, Debug, PartialEq)]
pub struct RunEnd {
    /// Why it stopped early, if it did.
    pub error: Option<SimError>,
    /// The integrator step used, s.
    pub dt_s: f64,
    /// Samples handed to the sink.
    pub samples: usize,
    /// How the ground ended the run (`ground.contact = "foot"`), if it did: a result,
    /// not an error.
    pub ground_end: Option<GroundEnd>,
}

/// Runs a validated configuration for its `simulation.steps`, handing each sample to
/// `sink` as it goes. A divergence ends the run normally, in [`RunEnd::error`]; only
/// the sink's own error is returned as an error.
pub fn run_streaming(valid: &ValidConfig, sink: &mut impl SampleSink) -> io::Result<RunEnd> {
    let mut sim = Simulation::new(valid);
    sink.on_sample(&sim.sample())?;
    let mut samples = 1;
    let mut error = None;
    while !sim.finished() && !sink.done() {
        match sim.advance() {
            Ok(end) => {
                sink.on_sample(&sim.sample())?;
                samples += 1;
                if let Some(end) = end {
                    sink.on_step_end(&end)?;
                }
                if let Some(impact) = sim.take_impact() {
                    sink.on_impact(&impact)?;
                }
            }
            Err(e) => {
                error = Some(e);
                break;
            }
        }
    }
    Ok(RunEnd {
        error,
        dt_s: sim.dt_s(),
        samples,
        ground_end: sim.ground_end(),
    })
}

/// Several validated configurations in lock step: one integrator step of each in
/// turn, so that at any moment all are at the same simulated time; run `k` streams to
/// `sinks[k]`.
pub fn run_in_lock_step_streaming<S: SampleSink>(
    valid: &[ValidConfig],
    sinks: &mut [S],
) -> io::Result<Vec<RunEnd>> {
    assert_eq!(valid.len(), sinks.len(), "one sink per configuration");
    let mut sims: Vec<Simulation> = valid.iter().map(Simulation::new).collect();
    let mut ends: Vec<RunEnd> = sims
        .iter()
        .map(|s| RunEnd {
            error: None,
            dt_s: s.dt_s(),
            samples: 1,
            ground_end: None,
        })
        .collect();
    for (sim, sink) in sims.iter().zip(sinks.iter_mut()) {
        sink.on_sample(&sim.sample())?;
    }
    loop {
        let mut active = false;
        for ((sim, end), sink) in sims.iter_mut().zip(&mut ends).zip(sinks.iter_mut()) {
            if end.error.is_some() || sim.finished() {
                continue;
            }
            active = true;
            match sim.advance() {
                Ok(step_end) => {
                    sink.on_sample(&sim.sample())?;
                    end.samples += 1;
                    if let Some(e) = step_end {
                        sink.on_step_end(&e)?;
                    }
                    if let Some(impact) = sim.take_impact() {
                        sink.on_impact(&impact)?;
                    }
                    end.ground_end = sim.ground_end();
                }
                Err(e) => end.error = Some(e),
            }
        }
        if !active {
            return Ok(ends);
        }
    }
}

/// The statistics of a run that its summary needs, in constant memory (plus one
/// record per step): the metrics, the first and last samples, the step ends.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunStats {
    /// Tracking and effort, accumulated.
    pub metrics: MetricsAccumulator,
    /// Whether a real foot would hold the ground reactions, accumulated.
    pub feasibility: FeasibilitySummary,
    /// The foot and ground they are judged against.
    pub feasibility_params: FeasibilityParams,
    /// The first sample.
    pub first: Option<Sample>,
    /// The latest sample.
    pub last: Option<Sample>,
    /// The state at the end of each completed step.
    pub step_ends: Vec<StepEnd>,
    /// Each heel strike's impact (`ground.heel_strike = "impact"` only).
    pub impacts: Vec<HeelStrikeImpact>,
    /// Samples in which the sole limited the ankle torque (`ground.contact = "foot"`).
    pub foot_limited_samples: u64,
    /// What a sampled run asks of its motors (samples of a sampled run only; judged
    /// against the default envelope unless set, [`Self::for_config`]).
    pub hardware: super::hardware_stats::HardwareStats,
}

impl RunStats {
    /// Statistics judged against a configuration's foot and motor envelope.
    pub fn for_config(config: &super::Config) -> Self {
        Self {
            feasibility_params: config.feasibility,
            hardware: super::hardware_stats::HardwareStats::new(config.actuators),
            ..Self::default()
        }
    }

    /// Statistics whose feasibility is judged against `feasibility` (the default
    /// judges against the default foot).
    pub fn judging(feasibility: FeasibilityParams) -> Self {
        Self {
            feasibility_params: feasibility,
            ..Self::default()
        }
    }
}

impl SampleSink for RunStats {
    fn on_sample(&mut self, s: &Sample) -> io::Result<()> {
        self.metrics.add(s);
        self.feasibility
            .add(&s.ground_reaction(), s.t_s, &self.feasibility_params);
        if s.hardware.is_some() {
            self.hardware.add(s);
        }
        if s.sole != SoleContact::Holds {
            self.foot_limited_samples += 1;
        }
        if self.first.is_none() {
            self.first = Some(*s);
        }
        self.last = Some(*s);
        Ok(())
    }
    fn on_step_end(&mut self, end: &StepEnd) -> io::Result<()> {
        self.step_ends.push(*end);
        Ok(())
    }
    fn on_impact(&mut self, impact: &HeelStrikeImpact) -> io::Result<()> {
        self.impacts.push(*impact);
        Ok(())
    }
}

/// Keeps every sample: for short runs (tests, the report's figures).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recorder {
    /// The samples, in order.
    pub samples: Vec<Sample>,
    /// The step ends, in order.
    pub step_ends: Vec<StepEnd>,
    /// The heel strikes' impacts, in order (`ground.heel_strike = "impact"` only).
    pub impacts: Vec<HeelStrikeImpact>,
}

impl SampleSink for Recorder {
    fn on_sample(&mut self, s: &Sample) -> io::Result<()> {
        self.samples.push(*s);
        Ok(())
    }
    fn on_step_end(&mut self, end: &StepEnd) -> io::Result<()> {
        self.step_ends.push(*end);
        Ok(())
    }
    fn on_impact(&mut self, impact: &HeelStrikeImpact) -> io::Result<()> {
        self.impacts.push(*impact);
        Ok(())
    }
}

/// A whole run kept in memory.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutput {
    /// One sample per time step, from t = 0 to the end (or to the divergence).
    pub samples: Vec<Sample>,
    /// The state at the end of each completed step.
    pub step_ends: Vec<StepEnd>,
    /// The heel strikes' impacts (`ground.heel_strike = "impact"` only).
    pub impacts: Vec<HeelStrikeImpact>,
    /// How the ground ended the run (`ground.contact = "foot"`), if it did.
    pub ground_end: Option<GroundEnd>,
    /// Why the run stopped early, if it did.
    pub error: Option<SimError>,
    /// The integrator step used, s.
    pub dt_s: f64,
}

impl RunOutput {
    /// The run's metrics.
    pub fn metrics(&self) -> Metrics {
        Metrics::from_samples(&self.samples)
    }
}

/// At most this many samples are kept by [`run`] (about 260 MB); longer runs stream.
pub const MAX_RECORDED_SAMPLES: usize = 600_000;

/// The samples a recorded run of `valid` keeps: the one at t = 0 and one per
/// integrator step, `substeps_per_step · steps + 1` (saturating).
pub fn recorded_samples(valid: &ValidConfig) -> usize {
    super::params::substeps_per_step(valid.gait().period(), valid.config().simulation.dt_s)
        .saturating_mul(valid.config().simulation.steps)
        .saturating_add(1)
}

/// Refuses, as `simulation.steps`, a recording of more than [`MAX_RECORDED_SAMPLES`]
/// samples; `instead` says what to do (stream the run, or the comparison).
pub fn check_recordable(samples: usize, instead: &str) -> Result<(), ParamError> {
    if samples > MAX_RECORDED_SAMPLES {
        return Err(ParamError::unusable(
            "simulation.steps",
            format!(
                "{samples} samples are too many to keep in memory (at most \
                 {MAX_RECORDED_SAMPLES}); {instead}"
            ),
        ));
    }
    Ok(())
}

/// Runs a configuration and keeps every sample. Refuses a run longer than
/// [`MAX_RECORDED_SAMPLES`] samples: stream those with [`run_streaming`].
pub fn run(config: &Config) -> Result<RunOutput, ParamError> {
    let valid = config.validated()?;
    let total = recorded_samples(&valid);
    check_recordable(
        total,
        "stream the run instead (gaitlab run streams its CSV)",
    )?;
    let mut rec = Recorder {
        samples: Vec::with_capacity(total),
        step_ends: Vec::new(),
        impacts: Vec::new(),
    };
    #[expect(
        clippy::expect_used,
        reason = "a Recorder's on_sample never returns an error"
    )]
    let end = run_streaming(&valid, &mut rec).expect("a recorder never fails");
    Ok(RunOutput {
        samples: rec.samples,
        step_ends: rec.step_ends,
        impacts: rec.impacts,
        ground_end: end.ground_end,
        error: end.error,
        dt_s: end.dt_s,
    })
}
