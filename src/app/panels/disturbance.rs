//! The disturbance panel (eq. (50)).

use egui::Ui;

use crate::sim::{Config, JOINT_NAMES, N};

use super::widgets::number;

/// The disturbance of eq. (50). Returns true on a change.
pub fn disturbance_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let d = &mut config.disturbance;
    let mut changed = ui
        .checkbox(&mut d.enabled, "Disturbance on")
        .on_hover_text("τ_dist,i = A sin(ωt) sgn(q̇_i), eq. (50), plant side only")
        .changed();
    changed |= number(
        ui,
        "A",
        &mut d.amplitude_nm,
        0.0..=50.0,
        "N·m",
        "Amplitude A of eq. (50); paper: 10 N·m",
    );
    changed |= number(
        ui,
        "f",
        &mut d.frequency_hz,
        0.0..=10.0,
        "Hz",
        "Frequency f = ω/2π of eq. (50); paper: 3 Hz (ω = 6π rad/s)",
    );
    ui.horizontal_wrapped(|ui| {
        for i in 0..N {
            changed |= ui
                .checkbox(&mut d.joints[i], format!("q{i}"))
                .on_hover_text(format!("Disturb the {} (q{i})", JOINT_NAMES[i]))
                .changed();
        }
    });
    changed
}
