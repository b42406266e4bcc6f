//! What the app keeps of the runs: the recent samples it plots and draws
//! ([`Recording`]) and the runs closed and being recorded ([`Runs`]).

pub mod history;
pub(super) mod run_samples;

use crate::app::recording::history::{History, Segment};
use crate::app::recording::run_samples::RunSamples;
use crate::app::viewport::input::SwingPathCache;

/// The recent samples of the main run and of each compared one (each run's in one
/// store, [`RunSamples`], that the plots, the timeline and the trail read), and the
/// swing path drawn.
#[derive(Default)]
pub(super) struct Recording {
    /// The main run's samples.
    pub main: RunSamples,
    /// Each compared run's.
    pub tracks: Vec<RunSamples>,
    /// The swing path drawn, while it holds.
    pub swing_path_cache: Option<SwingPathCache>,
}

impl Recording {
    /// Nothing recorded yet.
    pub(super) fn new() -> Self {
        Self::default()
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
