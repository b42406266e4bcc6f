//! The gains, disturbance and plant panels, and the presets loaded into them.

use super::*;

#[test]
fn sliders_change_the_parameters() {
    let mut harness = Harness::new_ui_state(
        |ui, (config, same): &mut (Config, bool)| {
            panels::gains_ui(ui, config, same);
            panels::disturbance_ui(ui, config);
        },
        (Config::default(), true),
    );
    harness.run();
    harness
        .get_all_by_label("Kp [1/s²]")
        .next()
        .unwrap()
        .set_value_accesskit(250.0);
    harness.run();
    assert_eq!(
        harness.state().0.controller.kp,
        [250.0; 5],
        "one Kp for all joints"
    );
    harness
        .get_all_by_label("A [N·m]")
        .next()
        .unwrap()
        .set_value_accesskit(25.0);
    harness.run();
    assert_eq!(harness.state().0.disturbance.amplitude_nm, 25.0);
    harness.get_by_label("Disturbance on").click();
    harness.run();
    assert!(harness.state().0.disturbance.enabled);
    // per-joint gains once the link is off
    harness.get_by_label("Same gains for all joints").click();
    harness.run();
    harness
        .get_all_by_label("Kd 4 (swing knee) [1/s]")
        .next()
        .unwrap()
        .set_value_accesskit(33.0);
    harness.run();
    assert_eq!(
        harness.state().0.controller.kd,
        [20.0, 20.0, 20.0, 20.0, 33.0]
    );
}

#[test]
fn presets_load_into_the_panels() {
    let mut adaptive = Config::default();
    adaptive.controller.kind = ControllerKind::Adaptive;
    let configs = gaitlab::sim::config::PRESETS
        .iter()
        .map(|(name, _)| (*name, Config::preset(name).unwrap()))
        .chain([("adaptive", adaptive)]);
    for (name, config) in configs {
        assert!(check_edit(&config).ok(), "{name}");
        let mut harness = Harness::new_ui_state(
            |ui, (c, same): &mut (Config, bool)| {
                panels::gains_ui(ui, c, same);
            },
            (config.clone(), true),
        );
        harness.run();
        // each law shows its own gains
        let shown = |l: &str| harness.query_all_by_label(l).next().is_some();
        match config.controller.kind {
            ControllerKind::Ctc => assert!(shown("Kp [1/s²]") && !shown("λ [1/s]"), "{name}"),
            ControllerKind::SmcSign => assert!(shown("λ [1/s]") && !shown("φ [rad/s]"), "{name}"),
            ControllerKind::SmcBoundaryLayer => {
                assert!(shown("φ [rad/s]") && shown("k [N·m]"), "{name}")
            }
            ControllerKind::Adaptive => assert!(
                shown("K_D [N·m·s/rad]")
                    && shown("Γ (γ) [rel.]")
                    && shown("Λ [1/s]")
                    && !shown("Kp [1/s²]")
                    && !shown("φ [rad/s]"),
                "{name}"
            ),
        }
    }
}

#[test]
fn plant_panel_sets_the_payload_and_shows_model_and_plant() {
    let mut harness = Harness::new_ui_state(
        |ui, config: &mut Config| {
            panels::plant_ui(ui, config);
        },
        Config::default(),
    );
    harness.run();
    harness
        .get_all_by_label("payload [kg]")
        .next()
        .unwrap()
        .set_value_accesskit(20.0);
    harness.run();
    assert_eq!(harness.state().plant.payload_kg, 20.0);
    // the torso's plant mass is shown next to the model's: 44.07 and 64.07 kg
    assert!(harness.query_by_label("44.07").is_some());
    assert!(harness.query_by_label("64.07").is_some());
    assert!(check_edit(harness.state()).ok());
}
