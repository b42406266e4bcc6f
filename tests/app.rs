//! The app's pieces without a window: the panels (egui_kittest), the edit checks, the
//! plot buffer, and the background simulation thread.
#![cfg(feature = "gui")]

mod common;
use common::wait_until;

use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

use gaitlab::app::panels::{self, check_edit};
use gaitlab::app::plots::PlotBuffer;
use gaitlab::app::sim_thread::{RunStatus, SimCommand, SimHandle, Speed};
use gaitlab::sim::{self, Config, ControllerKind};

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
    let mut harness = Harness::new_ui_state(
        move |ui, gait: &mut gaitlab::sim::GaitParams| {
            panels::gait_ui(ui, gait, Some(&msg));
        },
        config.gait,
    );
    harness.run();
    assert!(
        harness
            .query_by_label_contains("Not applied: gait.hip_height_m")
            .is_some()
    );
    // the model panel refuses a zero mass
    let mut bad = Config::default();
    bad.model.torso.mass_kg = 0.0;
    assert!(
        check_edit(&bad)
            .model_error
            .unwrap()
            .contains("model.torso.mass_kg")
    );
    assert!(check_edit(&Config::default()).ok());
}

#[test]
fn presets_load_into_the_panels() {
    for (name, _) in gaitlab::sim::config::PRESETS {
        let config = Config::preset(name).unwrap();
        assert!(check_edit(&config).ok(), "{name}");
        let mut harness = Harness::new_ui_state(
            |ui, (c, same): &mut (Config, bool)| {
                panels::gains_ui(ui, c, same);
            },
            (config, true),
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
        }
    }
}

#[test]
fn the_plots_receive_data_and_stay_bounded() {
    let mut config = Config::preset("case2-smc").unwrap();
    config.simulation.steps = 70;
    let out = sim::run(&config).unwrap();
    let mut buffer = PlotBuffer::default();
    buffer.extend(out.samples.iter().copied());
    // bounded to 60 s of samples
    assert!(buffer.len() <= 60_001 + 1, "{}", buffer.len());
    let window = buffer.window(5.0);
    assert!(!window.is_empty() && window.len() <= 1200);
    assert!(window.last().unwrap().t_s - window[0].t_s > 4.9);
    assert!(buffer.current_step().all(|s| s.step == 69));
    // and the plot panel draws them
    let mut harness = Harness::new_ui_state(
        move |ui, settings: &mut panels::UiSettings| {
            gaitlab::app::plots::plots_ui(ui, &buffer, settings);
        },
        panels::UiSettings::default(),
    );
    harness.set_size(egui::vec2(1200.0, 320.0));
    harness.run();
    assert!(harness.query_by_label_contains("Tracking error").is_some());
}

#[test]
fn sim_thread_applies_gains_at_once_steps_and_pauses_on_divergence() {
    let config = Config::default();
    let handle = SimHandle::spawn(config, false, || {}).unwrap();
    // Step advances exactly one RK4 step while paused
    handle.send(SimCommand::Step);
    wait_until("one step", Duration::from_secs(5), || {
        handle.read_since(0).1.len() == 2
    });
    // a controller change is taken at once
    let mut smc = config;
    smc.controller.kind = ControllerKind::SmcBoundaryLayer;
    handle.send(SimCommand::SetConfig(Box::new(smc)));
    wait_until("the new controller", Duration::from_secs(5), || {
        handle.read_since(u64::MAX).0.applied.controller.kind == ControllerKind::SmcBoundaryLayer
    });
    // a gait change waits for the next step
    let mut longer = smc;
    longer.gait.max_clearance_m = 0.08;
    handle.send(SimCommand::SetConfig(Box::new(longer)));
    wait_until("the note", Duration::from_secs(5), || {
        handle
            .read_since(u64::MAX)
            .0
            .pending_note
            .is_some_and(|n| n.contains("next step"))
    });
    // huge gains with a coarse dt diverge: the thread pauses and says why
    let mut wild = longer;
    wild.controller.kind = ControllerKind::Ctc;
    wild.controller.kp = [1e9; 5];
    wild.simulation.dt_s = 0.01;
    handle.send(SimCommand::SetConfig(Box::new(wild)));
    handle.send(SimCommand::Reset);
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("the divergence", Duration::from_secs(10), || {
        matches!(handle.read_since(u64::MAX).0.status, RunStatus::Failed(_))
    });
    let RunStatus::Failed(msg) = handle.read_since(u64::MAX).0.status else {
        unreachable!()
    };
    assert!(
        msg.contains("diverged") && msg.contains("lower the gains"),
        "{msg}"
    );
    // the recorded samples stay finite
    assert!(
        handle
            .recorded()
            .iter()
            .all(|s| s.q.iter().all(|q| q.is_finite()))
    );
}
