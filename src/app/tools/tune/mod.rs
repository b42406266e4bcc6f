//! Tools > Auto-tune: `gaitlab tune` in the app. A particle swarm ([`crate::tune`])
//! searches the chosen keys' ranges on the current configuration for the lowest
//! weighted sum of metrics, on a background thread (each generation's runs in
//! parallel); the window shows the evaluations done, the best objective so far, and
//! "Apply best" loads the best configuration. The same seed gives the same search.
//!
//! The job ([`TuneJob`]) and the form ([`TuneSpec`]) need no window; [`tune_ui`] draws
//! the window's contents from plain state ([`TuneState`]).
//!
//! One file per job: `spec` (the form), `job` (the search on its thread), `ui` (the
//! window's state and contents).

mod job;
mod spec;
mod ui;

pub use job::TuneJob;
pub use spec::{DEFAULT_KEYS, MAX_TUNE_STEPS, TuneParam, TuneSpec};
pub use ui::{TuneAction, TuneState, tune_ui};
