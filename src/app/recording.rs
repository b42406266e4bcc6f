//! What the app keeps of the runs: the recent samples it plots and draws
//! ([`Recording`]) and the runs closed and being recorded ([`Runs`]).

use crate::render::WorldPose;

use super::history::{History, Segment};
use super::plots::PlotBuffer;
use super::timeline::TimelineBuffer;
use super::view_input::SwingPathCache;

/// The recent samples of the main run and of each compared one: the plots' buffers,
/// the timeline's, the trail of poses, the swing path drawn.
#[derive(Default)]
pub(super) struct Recording {
    /// The main run's recent samples (the plots).
    pub buffer: PlotBuffer,
    /// Each compared run's.
    pub track_buffers: Vec<PlotBuffer>,
    /// Every 10 ms of the last 120 s of the main run.
    pub timeline_buffer: TimelineBuffer,
    /// The same of each compared run.
    pub track_timelines: Vec<TimelineBuffer>,
    /// The poses left behind.
    pub trail: Vec<WorldPose>,
    /// When the last pose of the trail was left.
    pub trail_last_t: f64,
    /// The swing path drawn, while it holds.
    pub swing_path_cache: Option<SwingPathCache>,
}

impl Recording {
    /// Nothing recorded yet.
    pub(super) fn new() -> Self {
        Self {
            trail_last_t: f64::NEG_INFINITY,
            ..Self::default()
        }
    }
}

/// The closed runs, and the run being recorded (since the last reset or parameter
/// change: what the live table shows).
pub(super) struct Runs {
    /// The closed runs.
    pub history: History,
    /// The run being recorded.
    pub segment: Segment,
}
