//! The control panels: sliders with units and a text field for exact values, and
//! tooltips that quote the paper's symbol and equation. One file per panel
//! (`controller`, `disturbance`, `gait`, `model`, `plant`), their shared widgets
//! (`widgets`), the check before a configuration is sent (`check`) and the UI's own
//! settings (`settings`).

pub(super) mod controls;

mod check;
mod controller;
mod disturbance;
mod gait;
mod ground;
mod hardware;
mod measured_gait;
mod model;
mod plant;
mod settings;
mod widgets;

pub use check::{EditCheck, check_edit, panel_symbol, refusal_text};
pub use controller::gains_ui;
pub use disturbance::disturbance_ui;
pub use gait::gait_ui;
pub use ground::{contact_ui, ground_ui, heel_strike_ui};
pub use hardware::{hardware_ui, rate_label};
pub use measured_gait::{CURVE_COLORS, GaitView, gait_source_ui, measured_gait_ui};
pub use model::model_ui;
pub use plant::plant_ui;
pub use settings::{PRESENTER_LINES, UI_SCALE_RANGE, UiSettings};
pub use widgets::{angle_deg, number, number_marked};
