//! The controller panel: the law, ankle actuation and gains.

use egui::Ui;

use crate::sim::{Config, ControllerKind};

use super::widgets::per_joint;

/// Controller choice, ankle actuation and gains. Returns true on a change.
pub fn gains_ui(ui: &mut Ui, config: &mut Config, same: &mut bool) -> bool {
    let c = &mut config.controller;
    let mut changed = false;
    ui.horizontal(|ui| {
        egui::ComboBox::from_label("Controller")
            .selected_text(c.kind.label())
            .show_ui(ui, |ui| {
                for kind in ControllerKind::ALL {
                    changed |= ui
                        .selectable_value(&mut c.kind, kind, kind.label())
                        .changed();
                }
            })
            .response
            .on_hover_text(
                "CTC: computed torque control, eq. (34)-(40). SMC sign: sliding mode, eq. (45). \
                 SMC boundary layer: sat(s/φ), eq. (48).",
            );
    });
    changed |= ui
        .checkbox(&mut c.ankle_actuated, "Ankle actuated (τ_q0)")
        .on_hover_text("The paper actuates all five joints. Off forces τ_q0 = 0: watch it fall.")
        .changed();
    changed |= ui
        .checkbox(same, "Same gains for all joints")
        .on_hover_text("Edit one value for the five joints at once")
        .changed();
    ui.separator();
    match c.kind {
        ControllerKind::Ctc => {
            changed |= per_joint(
                ui,
                "Kp",
                &mut c.kp,
                0.0..=1000.0,
                "1/s²",
                "Proportional gain K_p, eq. (37), (49); paper: 100",
                *same,
            );
            changed |= per_joint(
                ui,
                "Kd",
                &mut c.kd,
                0.0..=200.0,
                "1/s",
                "Derivative gain K_d, eq. (37), (49); paper: 20 (2√K_p: critical damping)",
                *same,
            );
        }
        ControllerKind::SmcSign | ControllerKind::SmcBoundaryLayer => {
            changed |= per_joint(
                ui,
                "λ",
                &mut c.lambda,
                0.0..=50.0,
                "1/s",
                "Sliding surface slope λ, eq. (42); paper: 10",
                *same,
            );
            changed |= per_joint(
                ui,
                "k",
                &mut c.k,
                0.0..=100.0,
                "N·m",
                "Switching gain k, eq. (45), (48); paper: 20",
                *same,
            );
            if c.kind == ControllerKind::SmcBoundaryLayer {
                changed |= per_joint(
                    ui,
                    "φ",
                    &mut c.phi,
                    0.01..=10.0,
                    "rad/s",
                    "Boundary layer thickness φ, eq. (47)-(48); paper: 1",
                    *same,
                );
            }
        }
    }
    changed
}
