//! [`UiSettings`]: the UI's own settings, remembered between runs.

use crate::sim::N;

/// Settings of the UI itself (remembered between runs).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct UiSettings {
    /// Dark theme (true) or light.
    pub dark: bool,
    /// UI scale (zoom factor), for projectors.
    pub ui_scale: f32,
    /// Overlays in the viewport.
    pub overlays: crate::render::Overlays,
    /// Camera follows the hip (true) or stays where it was put.
    pub follow: bool,
    /// Plot window in seconds.
    pub plot_window_s: f64,
    /// Joints shown in the error and torque plots.
    pub joints_shown: [bool; N],
    /// Joint of the q vs q_d plot.
    pub tracking_joint: usize,
    /// Which third plot: 0 q vs q_d, 1 sliding surface, 2 disturbance, 3 feasibility
    /// (centre of pressure and friction ratio against the foot's limits), 4 the
    /// adaptive law's estimates of the first moments μⱼ against the plant's.
    pub third_plot: usize,
    /// Walk without end (true) or `config.simulation.steps` steps.
    pub endless: bool,
    /// One value for all joints in the gains panel.
    pub same_gains: bool,
    /// Speed factor (ignored when `max_speed`).
    pub speed: f64,
    /// As fast as possible.
    pub max_speed: bool,
    /// Trail: a posture every this many ms.
    pub trail_every_ms: f64,
    /// Compared bipeds in lanes (true) or overlaid.
    pub lanes: bool,
    /// The gait panel keeps x_hip = L_SL/4 (a periodic gait).
    pub periodic_gait: bool,
    /// Pause at every step change (for a class: the relabeling, seen).
    pub pause_at_step: bool,
    /// Presenter mode: large, high-contrast light theme.
    pub presenter: bool,
    /// The error, torque, s and disturbance plots as one small plot per joint, each
    /// on its own scale.
    pub per_joint_plots: bool,
    /// The plots' share of the window's height (0.2 to 0.7).
    pub plots_fraction: f32,
    /// The UI scale and theme before presenter mode, given back when it is switched off.
    pub before_presenter: Option<(f32, bool)>,
    /// Unfold the live table on the next frame (a lesson that compares runs asks it;
    /// not saved).
    #[serde(skip)]
    pub open_live_table: bool,
}

/// The UI scales the View menu offers and a saved setting may hold (the guide quotes
/// this range; a test holds it to it).
pub const UI_SCALE_RANGE: std::ops::RangeInclusive<f32> = 0.75..=2.5;

impl Default for UiSettings {
    fn default() -> Self {
        Self {
            dark: true,
            ui_scale: 1.0,
            overlays: Default::default(),
            follow: true,
            plot_window_s: 5.0,
            joints_shown: [true; N],
            tracking_joint: 3,
            third_plot: 0,
            endless: true,
            same_gains: true,
            speed: 1.0,
            max_speed: false,
            trail_every_ms: 100.0,
            lanes: false,
            periodic_gait: true,
            per_joint_plots: false,
            plots_fraction: 0.4,
            pause_at_step: false,
            presenter: false,
            open_live_table: false,
            before_presenter: None,
        }
    }
}

/// The UI scale presenter mode sets.
pub const PRESENTER_SCALE: f32 = 1.4;
/// How much wider the viewport's lines, arcs and rings are in presenter mode.
pub const PRESENTER_LINES: f32 = 1.6;

impl UiSettings {
    /// After the presenter checkbox changed: on, the scale becomes
    /// [`PRESENTER_SCALE`] and the theme light, the scale and theme before kept; off,
    /// both given back.
    pub fn presenter_switched(&mut self) {
        if self.presenter {
            self.before_presenter = Some((self.ui_scale, self.dark));
            self.ui_scale = PRESENTER_SCALE;
            self.dark = false;
        } else if let Some((scale, dark)) = self.before_presenter.take() {
            self.ui_scale = scale;
            self.dark = dark;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Presenter mode sets 1.4 whatever the scale before (2.0 or 1.0) and the light
    /// theme, and gives both back when switched off.
    #[test]
    fn presenter_mode_sets_its_scale_and_gives_the_old_one_back() {
        for (scale, dark) in [(2.0, true), (1.0, false), (1.4, true)] {
            let mut s = UiSettings {
                ui_scale: scale,
                dark,
                ..UiSettings::default()
            };
            s.presenter = true;
            s.presenter_switched();
            assert_eq!((s.ui_scale, s.dark), (PRESENTER_SCALE, false));
            s.presenter = false;
            s.presenter_switched();
            assert_eq!((s.ui_scale, s.dark), (scale, dark));
            assert_eq!(s.before_presenter, None);
        }
    }
}
