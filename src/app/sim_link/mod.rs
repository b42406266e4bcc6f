//! The app's link to the simulation thread ([`SimLink`]): the handle, the
//! configuration edited and the one last sent, why an edit was refused, the runs beside
//! the main one, and how far the UI has read.

pub mod messages;
pub mod sample_ring;
pub(super) mod sync;
pub mod thread;
pub(super) mod worker;

use crate::app::sim_link::messages::Comparison;
use crate::sim::Config;

use thread::SimHandle;

/// Steps used when "endless" is on.
pub(super) const ENDLESS_STEPS: usize = 1_000_000;

/// The simulation thread as the app sees it: what it was sent, what it published.
pub(super) struct SimLink {
    /// The thread's handle.
    pub sim: SimHandle,
    /// The configuration being edited.
    pub config: Config,
    /// The configuration last sent.
    pub last_sent: Config,
    /// Why the edited gait is refused, if it is.
    pub gait_error: Option<String>,
    /// Why the edited model is refused, if it is.
    pub model_error: Option<String>,
    /// Controllers running beside the main one.
    pub comparisons: Vec<Comparison>,
    /// The main run's samples read so far.
    pub cursor: u64,
    /// Each compared run's samples read so far.
    pub track_cursors: Vec<u64>,
    /// The generation (resets) of the samples read.
    pub generation: u64,
    /// The latest snapshot read.
    pub latest: Option<thread::Shared>,
}

impl SimLink {
    /// The link to `sim`, started on `config` with `comparisons` beside it.
    pub(super) fn new(sim: SimHandle, config: Config, comparisons: Vec<Comparison>) -> Self {
        Self {
            sim,
            last_sent: config.clone(),
            config,
            gait_error: None,
            model_error: None,
            comparisons,
            cursor: 0,
            track_cursors: Vec::new(),
            generation: 0,
            latest: None,
        }
    }
}
