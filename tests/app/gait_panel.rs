//! The gait panel: refused edits, the periodic lock, a measured gait and its warning.

use super::*;

#[test]
fn invalid_gait_is_refused_with_a_message() {
    let mut config = Config::default();
    config.gait.hip_height_m = 0.95;
    let check = check_edit(&config);
    assert!(!check.ok());
    let msg = check.gait_error.clone().expect("a gait error");
    assert!(
        msg.contains("hip_height_m") && msg.contains("unreachable"),
        "{msg}"
    );
    // the gait panel shows it in words
    // by the symbol the panel shows, then the preset key
    assert!(msg.starts_with("H_hip (gait.hip_height_m): "), "{msg}");
    let last_valid = gaitlab::sim::GaitParams::default();
    let mut harness = Harness::new_ui_state(
        move |ui, gait: &mut gaitlab::sim::GaitParams| {
            let mut periodic = true;
            let refused = panels::check_edit(&Config {
                gait: gait.clone(),
                ..Config::default()
            })
            .gait_error;
            panels::gait_ui(
                ui,
                gait,
                &Default::default(),
                &mut periodic,
                refused.as_deref(),
                Some(&last_valid),
            );
        },
        config.gait,
    );
    harness.run();
    assert!(
        harness
            .query_by_label_contains("Not applied: H_hip (gait.hip_height_m)")
            .is_some()
    );
    // the refused value stays in the box until the user restores the last valid gait
    assert_eq!(harness.state().hip_height_m, 0.95);
    harness.get_by_label("Restore the last valid gait").click();
    harness.run();
    assert_eq!(*harness.state(), gaitlab::sim::GaitParams::default());
    harness.run();
    assert!(harness.query_by_label_contains("Not applied").is_none());
    assert!(
        harness
            .query_by_label("Restore the last valid gait")
            .is_none()
    );
    // the model panel refuses a zero mass
    let mut bad = Config::default();
    bad.model.torso.mass_kg = 0.0;
    assert!(
        check_edit(&bad)
            .model_error
            .unwrap()
            .starts_with("torso m (model.torso.mass_kg): ")
    );
    assert!(check_edit(&Config::default()).ok());
}

/// The gait panel's periodic lock: on, an edit of L_SL moves x_hip to L_SL/4 (x_hip's
/// own slider is disabled); off, the same edit leaves x_hip, and the panel says how far
/// the reference jumps and offers the fix, which makes the gait periodic again.
#[test]
fn the_gait_panel_keeps_the_gait_periodic_unless_asked_otherwise() {
    use gaitlab::sim::{GaitParams, ModelParams};
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut (GaitParams, bool)| {
            let (gait, periodic) = state;
            panels::gait_ui(ui, gait, &ModelParams::default(), periodic, None, None);
        },
        (GaitParams::default(), true),
    );
    harness.run();
    // the defaults are periodic to their 6 digits: no warning, x_hip untouched
    assert!(
        harness
            .query_by_label_contains("The reference jumps")
            .is_none()
    );
    assert_eq!(harness.state().0.hip_half_travel_m, 0.284011);
    harness
        .get_all_by_label("L_SL [m]")
        .next()
        .unwrap()
        .set_value_accesskit(0.8);
    harness.run();
    assert_eq!(harness.state().0.step_length_m, 0.8);
    assert_eq!(
        harness.state().0.hip_half_travel_m,
        0.2,
        "the lock moved x_hip"
    );
    assert!(
        harness
            .query_by_label_contains("The reference jumps")
            .is_none()
    );
    // unlocked: the same kind of edit breaks periodicity, and the panel says so
    harness.get_by_label("Periodic: x_hip = L_SL/4").click();
    harness.run();
    assert!(!harness.state().1);
    harness
        .get_all_by_label("L_SL [m]")
        .next()
        .unwrap()
        .set_value_accesskit(1.0);
    harness.run();
    assert_eq!(harness.state().0.hip_half_travel_m, 0.2);
    harness.run();
    assert!(
        harness
            .query_by_label_contains("The reference jumps")
            .is_some(),
        "a warning with the jump"
    );
    assert!(harness.query_by_label_contains("° at q").is_some());
    harness.get_by_label("Set x_hip = 0.25 m").click();
    harness.run();
    assert_eq!(harness.state().0.hip_half_travel_m, 0.25);
    harness.run();
    assert!(
        harness
            .query_by_label_contains("The reference jumps")
            .is_none()
    );
}

/// The gait panel with a measured gait: the source offered, the cycle time, the curves'
/// key, the overlay, and the warning when the swing ankle goes into the ground; the
/// paper's gait passes the same check with no warning.
#[test]
fn the_gait_panel_shows_a_measured_gait_and_its_warning() {
    use gaitlab::sim::gait::GaitSource;
    use gaitlab::sim::measured::builtin_gait;
    let table = builtin_gait("schwartz2008-free").unwrap().unwrap();
    let person = Config::default().walking_table(&table).unwrap();
    let mut harness = Harness::new_ui_state(
        |ui, (c, view, switched): &mut (Config, panels::GaitView, bool)| {
            *switched |= panels::gait_source_ui(ui, &mut c.gait);
            if c.gait.source == GaitSource::Table {
                panels::measured_gait_ui(ui, c, view, Some(30.0));
            }
        },
        (person.clone(), panels::GaitView::default(), false),
    );
    harness.run();
    assert!(
        harness
            .query_by_label_contains("Measured: schwartz2008-free")
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("51 samples of hip flexion")
            .is_some()
    );
    assert!(harness.query_by_label("knee flexion").is_some());
    assert!(
        harness
            .query_by_label_contains("Warning: penetration")
            .is_some(),
        "the ankle goes into the ground"
    );
    let check = harness.state_mut().1.check(&person).unwrap();
    assert!(check.penetration_m > 0.005, "{check:?}");
    harness.get_by_label("Overlay the paper's gait").click();
    harness.run();
    assert!(harness.state().1.overlay_paper);
    assert!(harness.query_by_label("dashed: the paper's").is_some());
    // back to the paper's gait: its own fields, no warning
    harness.get_by_label("Section III").click();
    harness.run();
    assert!(harness.state().2, "the switch is reported");
    assert_eq!(harness.state().0.gait.source, GaitSource::Polynomial);
    assert!(harness.state().0.gait.table.is_some(), "the table is kept");
    assert!(harness.query_by_label_contains("Warning").is_none());
    let paper = harness.state_mut().1.check(&Config::default()).unwrap();
    assert!(paper.switch_height_m.abs() < 1e-9 && paper.penetration_m == 0.0);
}
