//! The controller panel: the law, ankle actuation and gains.

use egui::Ui;

use crate::sim::{Config, ControllerKind};

use super::widgets::{number, per_joint};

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
                 SMC boundary layer: sat(s/φ), eq. (48). Adaptive (Slotine-Li): learns the \
                 links' masses, first moments and inertias online (the paper's future work).",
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
        ControllerKind::Adaptive => changed |= adaptive_ui(ui, c, *same),
    }
    changed
}

/// The adaptive law's gains: Λ, K_D, Γ (one value for the fifteen parameters), the
/// robust term and the estimates' bounds.
fn adaptive_ui(ui: &mut Ui, c: &mut crate::sim::ControllerParams, same: bool) -> bool {
    let mut changed = per_joint(
        ui,
        "Λ",
        &mut c.lambda,
        0.1..=50.0,
        "1/s",
        "s = ė + Λe and q̇_r = q̇_d − Λe (Slotine-Li); 10 as SMC's λ",
        same,
    );
    changed |= per_joint(
        ui,
        "K_D",
        &mut c.damping,
        1.0..=300.0,
        "N·m·s/rad",
        "Damping of s: τ = Y p̂ − K_D s; default 60",
        same,
    );
    let mut gamma = c.adaptation_gain[0];
    let uniform = c.adaptation_gain.iter().all(|&g| g == gamma);
    let tip = if uniform {
        "Adaptation gain γ, relative: Γᵢ = γ p₀ᵢ², p̂̇ = −Γ Yᵀ s; default 2; 0 would freeze the estimates"
    } else {
        "The preset gives one γ per parameter; a value here sets all fifteen"
    };
    if number(ui, "Γ (γ)", &mut gamma, 0.01..=50.0, "rel.", tip) {
        c.adaptation_gain = [gamma; crate::sim::regressor::NUM_PARAMS];
        changed = true;
    }
    changed |= per_joint(
        ui,
        "k (robust)",
        &mut c.robust_k,
        0.0..=100.0,
        "N·m",
        "Robust term −k sat(s/φ) (eq. 48's boundary layer); 0: off",
        same,
    );
    if c.robust_k.iter().any(|&k| k > 0.0) {
        changed |= per_joint(
            ui,
            "φ",
            &mut c.phi,
            0.01..=10.0,
            "rad/s",
            "Boundary layer of the robust term, eq. (47)-(48)",
            same,
        );
    }
    changed |= number(
        ui,
        "min estimate",
        &mut c.estimate_min_ratio,
        0.01..=1.0,
        "× model",
        "Lower bound of every estimate, a fraction of the model's value; default 0.2",
    );
    changed |= number(
        ui,
        "max estimate",
        &mut c.estimate_max_ratio,
        1.0..=20.0,
        "× model",
        "Upper bound of every estimate, a multiple of the model's value; default 5",
    );
    changed
}
