//! What the UI and the simulation thread say to each other: the commands, the run's
//! status, and the snapshot the thread publishes ([`Shared`], one [`Track`] per
//! comparison run).

use crate::app::sim_link::sample_ring::{Pending, SampleRing};
use crate::sim::{Config, ControllerParams, GaitParams, MetricsAccumulator, Sample};

/// How fast simulated time runs.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Speed {
    /// Simulated time = wall time × factor (0.05 to 10).
    Factor(f64),
    /// As fast as the CPU allows.
    AsFastAsPossible,
}

/// Commands to the simulation thread, drained once per loop.
#[derive(Clone, Debug)]
pub enum SimCommand {
    /// New parameters: controller and disturbance at once; model and gait from the
    /// next step; integration settings and the initial state on the next reset.
    SetConfig(Box<Config>),
    /// Restart from the initial state with the latest parameters.
    Reset,
    /// Play (true) or pause (false).
    Play(bool),
    /// Advance one RK4 step while paused.
    Step,
    /// Change the speed.
    SetSpeed(Speed),
    /// Pause at every step change (right after the relabeling of eq. 13), or not.
    PauseAtStepChange(bool),
    /// Push the main run's hip with this impulse now (N·s, x forward, y up: the
    /// viewport's Ctrl+drag); a push the simulation refuses comes back as a refusal.
    PushHip([f64; 2]),
    /// Run these beside the main one, in lock step, on the same disturbance and plant
    /// (and gait, unless a run has its own); an empty list ends the comparison. Resets
    /// every run.
    SetComparisons(Vec<Comparison>),
}

/// A run beside the main one: its name, its law, and the gait it walks where not the
/// main run's (the paper's gait beside a person's).
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Shown above its biped and in the plots' legend.
    pub label: String,
    /// Its controller.
    pub controller: ControllerParams,
    /// Its own gait and start, kept when the main run's change; `None`: the main run's.
    pub gait: Option<OwnGait>,
}

/// A compared run's own gait, and the state it starts from (a gait's start is its own:
/// the paper's Case 2 does not start where a person's gait does).
#[derive(Clone, Debug, PartialEq)]
pub struct OwnGait {
    /// The gait.
    pub gait: GaitParams,
    /// `simulation.initial_q_deg`.
    pub initial_q_deg: [f64; crate::sim::N],
    /// `simulation.initial_q_dot_radps`.
    pub initial_q_dot_radps: [f64; crate::sim::N],
}

impl OwnGait {
    /// The gait and start of `config`.
    pub fn of(config: &Config) -> Self {
        Self {
            gait: config.gait.clone(),
            initial_q_deg: config.simulation.initial_q_deg,
            initial_q_dot_radps: config.simulation.initial_q_dot_radps,
        }
    }

    /// `config` walking this gait from this start.
    pub fn apply(&self, config: &mut Config) {
        config.gait = self.gait.clone();
        config.simulation.initial_q_deg = self.initial_q_deg;
        config.simulation.initial_q_dot_radps = self.initial_q_dot_radps;
    }
}

impl Comparison {
    /// The law `controller`, named `label`, on the main run's gait.
    pub fn law(label: impl Into<String>, controller: ControllerParams) -> Self {
        Self {
            label: label.into(),
            controller,
            gait: None,
        }
    }

    /// Each of `laws` on the main run's gait.
    pub fn laws(laws: Vec<(String, ControllerParams)>) -> Vec<Self> {
        laws.into_iter().map(|(l, c)| Self::law(l, c)).collect()
    }
}

/// Samples kept per comparison track: as many as the main run's ([`MAX_RECORDED`], the
/// last 120 s at dt = 1 ms), so that every run exports what the timeline holds (a
/// compared run's CSV held the last 60 s: issue 36.2).
pub const MAX_COMPARE_RECORDED: usize = MAX_RECORDED;

/// What the thread publishes about one comparison run.
#[derive(Clone, Debug)]
pub struct Track {
    /// Label shown beside its biped.
    pub label: String,
    /// The latest sample.
    pub latest: Option<Sample>,
    /// Recent samples, oldest first (shared chunks; empty in what
    /// [`SimHandle::read_since`] returns).
    pub recorded: SampleRing,
    /// Sequence number of the oldest sample in `recorded`.
    pub first_seq: u64,
    /// Why it stopped, if it did.
    pub failed: Option<String>,
    /// Metrics so far.
    pub running: MetricsAccumulator,
}

/// What the simulation is doing.
#[derive(Clone, Debug, PartialEq)]
pub enum RunStatus {
    /// Stepping.
    Playing,
    /// Waiting for play or step.
    Paused,
    /// All requested steps walked.
    Finished,
    /// Stopped by a divergence or fall; the message says what to change.
    Failed(String),
}

/// Samples kept for plots and CSV export: the last 120 s at dt = 1 ms.
pub const MAX_RECORDED: usize = 120_000;

/// What the thread publishes.
#[derive(Clone, Debug)]
pub struct Shared {
    /// The latest sample (the state now).
    pub latest: Option<Sample>,
    /// Recorded samples since the last reset, oldest first, at most [`MAX_RECORDED`].
    pub recorded: SampleRing,
    /// Sequence number of the oldest sample in `recorded`; it grows as old samples
    /// are dropped.
    pub first_seq: u64,
    /// Run status.
    pub status: RunStatus,
    /// Simulated seconds per wall second over the last second.
    pub real_time_factor: f64,
    /// Configuration the simulation runs with (after pending changes apply).
    pub applied: Config,
    /// The last configuration the thread accepted (some parts wait for a step or reset).
    pub requested: Config,
    /// What the last configuration sent left waiting (for the next step, for a reset)
    /// or refused: the status bar says each.
    pub pending: Vec<PendingChange>,
    /// Resets so far (the UI clears its buffers when this changes).
    pub generation: u64,
    /// RK4 step in use, s.
    pub dt_s: f64,
    /// Metrics of the main run so far.
    pub running: MetricsAccumulator,
    /// Comparison runs (their `recorded` is left empty in [`SimHandle::read_since`]).
    pub tracks: Vec<Track>,
}

/// What a configuration sent to the simulation thread left waiting, or what it refused
/// (a change the simulation refuses is kept out of the run and said, never dropped).
#[derive(Clone, Debug, PartialEq)]
pub enum PendingChange {
    /// The model, gait or plant change waits for the next step (eq. 13's relabeling).
    NextStep,
    /// The time step, the integrator or the initial state wait for a reset.
    OnReset,
    /// The hardware (rate, delay, sensors, lag) changed: the run restarted on it.
    HardwareRestarted,
    /// The simulation refused this part (`part`: "controller", "disturbance", a
    /// compared run's name and part, ...) for this reason; the run goes on without it.
    Refused {
        /// What was refused.
        part: String,
        /// Why, as the core's validated constructor says it.
        why: String,
    },
}

impl PendingChange {
    /// A refusal of `part` for `why`.
    pub fn refused(part: impl Into<String>, why: impl std::fmt::Display) -> Self {
        Self::Refused {
            part: part.into(),
            why: why.to_string(),
        }
    }

    /// Whether the simulation refused it.
    pub fn is_refusal(&self) -> bool {
        matches!(self, Self::Refused { .. })
    }
}

impl std::fmt::Display for PendingChange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NextStep => f.write_str("model/gait changes apply from the next step"),
            Self::OnReset => f.write_str("dt, the integrator and the initial state apply on reset"),
            Self::HardwareRestarted => f.write_str(
                "the hardware (rate, delay, sensors, lag) applies from the start: the run restarted",
            ),
            Self::Refused { part, why } => write!(f, "{part} not applied: {why}"),
        }
    }
}

/// The status bar's line for `pending`, in order, `; ` between; `None` when empty.
pub fn pending_text(pending: &[PendingChange]) -> Option<String> {
    (!pending.is_empty()).then(|| {
        pending
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("; ")
    })
}

/// What [`SimHandle::read_all`] returns.
pub struct FrameRead {
    /// The small fields.
    pub shared: Shared,
    /// The main run's new samples.
    pub main: Pending,
    /// Each comparison track's new samples.
    pub tracks: Vec<Pending>,
}

/// The small fields of a published snapshot and the main run's samples from `seq` on:
/// pointer copies only.
pub(in crate::app) fn snapshot(guard: &Shared, seq: u64) -> (Shared, Pending) {
    let pending = guard.recorded.since(seq);
    let small = Shared {
        latest: guard.latest,
        recorded: SampleRing::default(),
        first_seq: guard.first_seq,
        status: guard.status.clone(),
        real_time_factor: guard.real_time_factor,
        applied: guard.applied.clone(),
        requested: guard.requested.clone(),
        pending: guard.pending.clone(),
        generation: guard.generation,
        dt_s: guard.dt_s,
        running: guard.running.clone(),
        // the small fields only: never the tracks' sample buffers
        tracks: guard
            .tracks
            .iter()
            .map(|t| Track {
                label: t.label.clone(),
                latest: t.latest,
                recorded: SampleRing::default(),
                first_seq: t.first_seq,
                failed: t.failed.clone(),
                running: t.running.clone(),
            })
            .collect(),
    };
    (small, pending)
}
