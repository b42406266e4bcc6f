//! The third plot's two hardware views ([`crate::sim::sampled`]): one joint's held
//! command against the torque it gets (a zero-order hold's steps, an actuator's lag),
//! and its torque against its speed inside the motor envelope.

use egui::{Color32, Ui};
use egui_plot::{Legend, Line, Points};

use crate::sim::{ActuatorParams, JOINT_NAMES, N, Sample};

use crate::app::plots::series::{
    aligned_y, columns_for, cursor_line, labelled_plot, series, time_plot,
};
use crate::app::style::colors::JOINT_COLORS;

/// Joint `j`'s held command τ_cmd (grey, wide) and the torque τ it gets, against time;
/// a continuous run has no command and says so.
pub fn command_plot(ui: &mut Ui, points: &[&Sample], j: usize, cursor: Option<f64>, height: f32) {
    let j = j.min(N - 1);
    let sampled = points.iter().any(|s| s.hardware.is_some());
    let title = if sampled {
        format!("τ{j} ({}): command and applied", JOINT_NAMES[j])
    } else {
        format!("τ{j} ({}): continuous law, no held command", JOINT_NAMES[j])
    };
    ui.add(egui::Label::new(title).truncate()).on_hover_text(
        "Grey: the law's command, held between control instants and delayed; colour: \
             the torque the joint gets (after the limit and the actuator's lag)",
    );
    let columns = columns_for(ui);
    let command = |s: &Sample| s.hardware.map_or(f64::NAN, |h| h.tau_cmd[j]);
    let values = points
        .iter()
        .flat_map(|s| [s.tau[j], command(s)])
        .filter(|v| v.is_finite());
    aligned_y(
        time_plot("command plot", "τ [N·m]", height),
        values,
        height,
        true,
    )
    .legend(Legend::default())
    .show(ui, |p| {
        cursor_line(p, cursor);
        if sampled {
            p.line(
                Line::new("τ_cmd", series(points, columns, command))
                    .color(Color32::from_gray(170))
                    .width(2.5),
            );
        }
        p.line(
            Line::new("τ", series(points, columns, |s| s.tau[j]))
                .color(JOINT_COLORS[j])
                .width(1.5),
        );
    });
}

/// Joint `j`'s (q̇, τ) over the window, inside its motor envelope (±max speed,
/// ±continuous torque; drawn where set): where the run asks more of the motor than
/// it can give continuously.
pub fn torque_speed_plot(
    ui: &mut Ui,
    points: &[&Sample],
    j: usize,
    actuators: &ActuatorParams,
    height: f32,
) {
    let j = j.min(N - 1);
    let outside = points
        .iter()
        .filter(|s| actuators.outside_envelope(j, s.tau[j], s.q_dot[j]))
        .count();
    let envelope_set =
        actuators.max_speed_radps[j].is_finite() || actuators.continuous_torque_nm[j].is_finite();
    let title = if envelope_set {
        format!(
            "τ{j} against dq{j}/dt ({}): {outside} of {} samples outside the envelope",
            JOINT_NAMES[j],
            points.len()
        )
    } else {
        format!(
            "τ{j} against dq{j}/dt ({}); no envelope set",
            JOINT_NAMES[j]
        )
    };
    ui.add(egui::Label::new(title).truncate()).on_hover_text(
        "The joint's torque against its speed; the box is the motor envelope \
         (Hardware panel: max speed, continuous torque)",
    );
    let step = (points.len() / 2000).max(1);
    let trail: Vec<[f64; 2]> = points
        .iter()
        .step_by(step)
        .map(|s| [s.q_dot[j], s.tau[j]])
        .collect();
    let (speed, torque) = (
        actuators.max_speed_radps[j],
        actuators.continuous_torque_nm[j],
    );
    let values = trail
        .iter()
        .map(|p| p[1])
        .chain([torque, -torque].into_iter().filter(|v| v.is_finite()));
    aligned_y(
        labelled_plot("torque-speed plot", "dq/dt [rad/s]", "τ [N·m]", height),
        values,
        height,
        true,
    )
    .legend(Legend::default())
    .show(ui, |p| {
        if envelope_set {
            let (vx, ty) = (
                if speed.is_finite() { speed } else { 1e3 },
                if torque.is_finite() { torque } else { 1e4 },
            );
            p.line(
                Line::new(
                    "envelope",
                    vec![[-vx, -ty], [vx, -ty], [vx, ty], [-vx, ty], [-vx, -ty]],
                )
                .color(Color32::from_rgb(230, 160, 40))
                .style(egui_plot::LineStyle::dashed_loose())
                .width(1.5),
            );
        }
        p.points(
            Points::new("(dq/dt, τ)", trail)
                .color(JOINT_COLORS[j])
                .radius(1.2),
        );
    });
}
