//! The gait panel (Section III).

use egui::{RichText, Ui};

use crate::sim::{GaitParams, JOINT_NAMES};

use super::widgets::{number_marked, reset_and_error};

/// Gait parameters (Section III); shows why an invalid gait is refused. With
/// `periodic` on (the default), x_hip follows L_SL/4, the condition for the relabeled
/// gait to repeat; off, or with a gait that breaks it, a warning gives the jump and a
/// button the fix (`model` builds the gait for that check).
pub fn gait_ui(
    ui: &mut Ui,
    gait: &mut GaitParams,
    model: &crate::sim::ModelParams,
    periodic: &mut bool,
    error: Option<&str>,
    last_valid: Option<&GaitParams>,
) -> bool {
    let mut changed = false;
    let marked = marked_symbol(error, *periodic);
    let refused = |symbol: &str| marked == Some(symbol);
    let lock_changed = ui
        .checkbox(periodic, "Periodic: x_hip = L_SL/4")
        .on_hover_text(
            "Keeps the hip half-travel at a quarter of the step length, so that the relabeling \
             of eq. (13) maps the end of each step onto the start of the next (no jump in the \
             reference at the step change)",
        )
        .changed();
    let length_changed = number_marked(
        ui,
        "L_SL",
        &mut gait.step_length_m,
        0.05..=1.6,
        "m",
        "Step length L_SL, eq. (15); paper default 1.136045 m = 4 x_hip",
        refused("L_SL"),
    );
    changed |= length_changed;
    // the lock acts on an edit of L_SL or when it is turned on (the paper's defaults
    // are 6-digit roundings of L_SL = 4 x_hip and are left as they are)
    if *periodic && (length_changed || lock_changed) {
        gait.hip_half_travel_m = gait.step_length_m / 4.0;
        changed = true;
    }
    changed |= clearance_and_hip_fields(ui, gait, *periodic, &refused);
    let shown = shown_error(error, *periodic, gait);
    if reset_and_error(
        ui,
        "Paper gait",
        "Reset the gait to the defaults of Section III",
        shown.as_deref(),
    ) {
        *gait = GaitParams::default();
        changed = true;
    }
    if let (Some(_), Some(valid)) = (error, last_valid)
        && ui
            .button("Restore the last valid gait")
            .on_hover_text("The gait the simulation is walking: the values before the refused edit")
            .clicked()
    {
        *gait = valid.clone();
        changed = true;
    }
    let defect = model
        .build()
        .and_then(|m| gait.build(&m))
        .ok()
        .and_then(|g| g.periodicity_defect());
    if let Some(d) = defect {
        ui.label(
            RichText::new(format!(
                "The reference jumps {:+.1}° at q{} ({}) at every step change: x_hip ≠ L_SL/4.",
                d.jump_deg, d.joint, JOINT_NAMES[d.joint]
            ))
            .color(egui::Color32::from_rgb(235, 160, 60)),
        );
        if ui
            .button(format!(
                "Set x_hip = {} m",
                crate::app::style::number_text::compact(d.hip_half_travel_m, 6)
            ))
            .on_hover_text(format!("gait.hip_half_travel_m = {}", d.hip_half_travel_m))
            .clicked()
        {
            gait.hip_half_travel_m = d.hip_half_travel_m;
            changed = true;
        }
    }
    changed
}

/// T_c, the clearance's H_F, T_F and X_F, x_hip (locked while `periodic`) and H_hip,
/// each marked where `refused` names it; true when one changed.
fn clearance_and_hip_fields(
    ui: &mut Ui,
    gait: &mut GaitParams,
    periodic: bool,
    refused: &dyn Fn(&str) -> bool,
) -> bool {
    let mut changed = false;
    changed |= number_marked(
        ui,
        "T_c",
        &mut gait.step_period_s,
        0.3..=3.0,
        "s",
        "Single-support period T_c, eq. (14)",
        refused("T_c"),
    );
    changed |= number_marked(
        ui,
        "H_F",
        &mut gait.max_clearance_m,
        0.005..=0.3,
        "m",
        "Maximum swing-tip clearance H_F, eq. (18)",
        refused("H_F"),
    );
    changed |= number_marked(
        ui,
        "T_F",
        &mut gait.max_clearance_time_s,
        0.01..=2.9,
        "s",
        "Time of maximum clearance T_F, eq. (18), 0 < T_F < T_c",
        refused("T_F"),
    );
    changed |= number_marked(
        ui,
        "X_F",
        &mut gait.max_clearance_x_m,
        -0.8..=0.8,
        "m",
        "Position of maximum clearance X_F, eq. (18); must equal the cubic X_SL(T_F)",
        refused("X_F"),
    );
    ui.add_enabled_ui(!periodic, |ui| {
        changed |= number_marked(
            ui,
            "x_hip",
            &mut gait.hip_half_travel_m,
            0.0..=0.6,
            "m",
            "Hip half-travel x_hip, eq. (21); paper default 0.284011 m (L_SL/4 while \
             'Periodic' is on)",
            refused("x_hip"),
        );
    });

    changed |= number_marked(
        ui,
        "H_hip",
        &mut gait.hip_height_m,
        0.3..=0.95,
        "m",
        "Hip height H_hip, eq. (22); paper default 0.835659 m",
        refused("H_hip"),
    );
    changed
}

/// The field a refusal marks: the one it names (by its symbol, the refusal's first
/// word), except that while x_hip follows L_SL/4 a refused x_hip is the step length's
/// doing, and L_SL, the field the user typed, is marked.
fn marked_symbol(error: Option<&str>, periodic: bool) -> Option<&str> {
    let symbol = error?.split_once(" (")?.0;
    Some(if periodic && symbol == "x_hip" {
        "L_SL"
    } else {
        symbol
    })
}

/// The refusal as the panel says it: while x_hip follows L_SL/4, a refused x_hip is
/// said as the step length the user typed (issue 36.5: "L_SL = 5 is refused with a
/// message naming x_hip").
fn shown_error(error: Option<&str>, periodic: bool, gait: &GaitParams) -> Option<String> {
    let e = error?;
    match e.strip_prefix("x_hip (gait.hip_half_travel_m): ") {
        Some(why) if periodic => Some(format!(
            "L_SL (gait.step_length_m) = {} m: the periodic lock sets x_hip = L_SL/4 = {} m, \
             and x_hip {why}",
            crate::app::style::number_text::compact(gait.step_length_m, 6),
            crate::app::style::number_text::compact(gait.hip_half_travel_m, 6),
        )),
        _ => Some(e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_derived_x_hip_is_said_as_the_step_length() {
        let gait = GaitParams {
            step_length_m: 5.0,
            hip_half_travel_m: 1.25,
            ..GaitParams::default()
        };
        let e = "x_hip (gait.hip_half_travel_m): must be below 0.9 m";
        let shown = shown_error(Some(e), true, &gait).unwrap();
        assert!(
            shown.starts_with("L_SL (gait.step_length_m) = 5 m"),
            "{shown}"
        );
        assert!(
            shown.contains("x_hip = L_SL/4 = 1.25 m") && shown.ends_with("must be below 0.9 m")
        );
        assert_eq!(shown_error(Some(e), false, &gait).as_deref(), Some(e));
        let h = "H_hip (gait.hip_height_m): unreachable";
        assert_eq!(shown_error(Some(h), true, &gait).as_deref(), Some(h));
        assert_eq!(shown_error(None, true, &gait), None);
    }

    #[test]
    fn a_derived_x_hip_marks_the_step_length() {
        let e = "x_hip (gait.hip_half_travel_m): unreachable at t = 0.000 s";
        assert_eq!(marked_symbol(Some(e), true), Some("L_SL"));
        assert_eq!(marked_symbol(Some(e), false), Some("x_hip"));
        let h = "H_hip (gait.hip_height_m): unreachable";
        assert_eq!(marked_symbol(Some(h), true), Some("H_hip"));
        assert_eq!(marked_symbol(None, true), None);
        assert_eq!(marked_symbol(Some("no symbol here"), true), None);
    }
}
