//! Tools > Gain map: `gaitlab sweep` in the app. One or two configuration keys are
//! swept over a grid on the current configuration, the cells run on a background
//! thread (rayon, every core), and the chosen metric is drawn as a heat map (viridis,
//! a colour bar with the metric and its unit, failed cells grey with a cross).
//! Clicking a cell loads that cell's configuration into the app.
//!
//! The job ([`MapJob`]) and the form ([`MapSpec`]) need no window; [`gain_map_ui`]
//! draws the window's contents from plain state ([`GainMapState`]).
//!
//! One file per job: `spec` (the form), `job` (the cells on their thread), `state`
//! (the window's state), `ui` (the window's contents), `heat_map` (the drawing).

mod heat_map;
mod job;
mod spec;
mod state;
mod ui;

pub use crate::app::style::number_text::short;
pub use crate::app::tools::background_job::JobState;
pub use job::{CellView, MapJob};
pub use spec::{AxisSpec, MAX_MAP_CELLS, MAX_MAP_STEPS, MapSpec};
pub use state::{GainMapState, MapAction};
pub use ui::gain_map_ui;
