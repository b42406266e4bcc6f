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
            gaitlab::app::plots::plots_ui(ui, &buffer, None, &[], settings);
        },
        panels::UiSettings::default(),
    );
    harness.set_size(egui::vec2(1200.0, 320.0));
    harness.run();
    assert!(harness.query_by_label_contains("Tracking error").is_some());
}

#[test]
fn sim_thread_applies_gains_at_once_steps_and_pauses_on_divergence() {
    let mut config = Config::default();
    config.simulation.steps = 3;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    // Step advances exactly one RK4 step while paused
    handle.send(SimCommand::Step);
    wait_until("one step", Duration::from_secs(5), || {
        handle.read_since(0).1.len() == 2
    });
    // a controller change is taken at once
    let mut smc = config.clone();
    smc.controller.kind = ControllerKind::SmcBoundaryLayer;
    handle.send(SimCommand::SetConfig(Box::new(smc.clone())));
    wait_until("the new controller", Duration::from_secs(5), || {
        handle.read_since(u64::MAX).0.applied.controller.kind == ControllerKind::SmcBoundaryLayer
    });
    // a gait change waits for the next step
    let mut longer = smc.clone();
    longer.gait.max_clearance_m = 0.08;
    handle.send(SimCommand::SetConfig(Box::new(longer.clone())));
    wait_until("the note", Duration::from_secs(5), || {
        handle
            .read_since(u64::MAX)
            .0
            .pending_note
            .is_some_and(|n| n.contains("next step"))
    });
    // ... and the next step walks it: the desired swing foot peaks at the old H_F in
    // the step under way and at the new one in the next
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("the second step's end", Duration::from_secs(30), || {
        handle
            .read_since(u64::MAX)
            .0
            .latest
            .is_some_and(|s| s.step >= 2)
    });
    handle.send(SimCommand::Play(false));
    let (shared, samples) = handle.read_since(0);
    assert_eq!(shared.applied.gait.max_clearance_m, 0.08);
    assert!(shared.pending_note.is_none(), "{:?}", shared.pending_note);
    let peak = |step: usize| {
        let heights: Vec<f64> = samples
            .iter()
            .filter(|s| s.step == step)
            .map(|s| s.swing_tip_des_world[1])
            .collect();
        assert!(
            heights.len() >= 999,
            "step {step}: {} samples",
            heights.len()
        );
        heights.into_iter().fold(f64::NEG_INFINITY, f64::max)
    };
    let (before, after) = (peak(0), peak(1));
    assert!(
        (before - config.gait.max_clearance_m).abs() < 1e-3,
        "step 1 peaks at {before} m"
    );
    assert!((after - 0.08).abs() < 1e-3, "step 2 peaks at {after} m");
    // huge gains with a coarse dt diverge: the thread pauses and says why
    let mut wild = longer.clone();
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

/// "CTC vs SMC" with a 20 kg pack: the thread runs both in lock step, and the live
/// figures show which controller copes.
#[test]
fn comparison_runs_in_lock_step_and_shows_who_copes() {
    let mut config = Config::default();
    config.plant.payload_kg = 20.0;
    config.plant.payload_height_m = 0.5;
    config.simulation.steps = 2;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    let mut smc = config.controller;
    smc.kind = ControllerKind::SmcBoundaryLayer;
    handle.send(SimCommand::SetComparisons(vec![("SMC".into(), smc)]));
    wait_until("the comparison track", Duration::from_secs(5), || {
        handle.read_since(u64::MAX).0.tracks.len() == 1
    });
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("the end of the run", Duration::from_secs(30), || {
        matches!(handle.read_since(u64::MAX).0.status, RunStatus::Finished)
    });
    let (shared, _) = handle.read_since(u64::MAX);
    let main_t = shared.latest.unwrap().t_s;
    let track = &shared.tracks[0];
    assert_eq!(track.latest.unwrap().t_s, main_t, "lock step");
    assert!(track.failed.is_none());
    // the comparison's samples equal a headless run of the same configuration
    let mut c2 = config;
    c2.controller = smc;
    let alone = sim::run(&c2).unwrap();
    let samples = handle.read_tracks_since(&[0]).remove(0);
    assert_eq!(samples.len(), alone.samples.len());
    assert_eq!(samples.last().unwrap().q, alone.samples.last().unwrap().q);
    // who copes: SMC's RMS error is below CTC's on every joint
    let (ctc_rms, smc_rms) = (
        shared.running.rms_error_rad(),
        track.running.rms_error_rad(),
    );
    for i in 0..5 {
        assert!(
            smc_rms[i] < ctc_rms[i],
            "joint {i}: SMC {} CTC {}",
            smc_rms[i],
            ctc_rms[i]
        );
    }
    // the live table shows both runs
    let (b1, b2) = (PlotBuffer::default(), PlotBuffer::default());
    let views = [
        gaitlab::app::plots::TrackView {
            label: "CTC".into(),
            buffer: &b1,
            running: shared.running,
            failed: None,
            color: [1.0; 4],
        },
        gaitlab::app::plots::TrackView {
            label: "SMC".into(),
            buffer: &b2,
            running: track.running.clone(),
            failed: None,
            color: [0.3, 0.8, 0.4, 1.0],
        },
    ];
    let mut harness = Harness::new_ui(|ui| {
        gaitlab::app::plots::comparison_table_ui(ui, &[&views[0], &views[1]]);
    });
    harness.run();
    assert!(harness.query_by_label("SMC").is_some() && harness.query_by_label("CTC").is_some());
    let ctc_cell = format!("{:.3}", ctc_rms[4].to_degrees());
    assert!(
        harness.query_by_label(&ctc_cell).is_some(),
        "table shows {ctc_cell}"
    );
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
    harness.get_by_label("Set x_hip = 0.250000 m").click();
    harness.run();
    assert_eq!(harness.state().0.hip_half_travel_m, 0.25);
    harness.run();
    assert!(
        harness
            .query_by_label_contains("The reference jumps")
            .is_none()
    );
}

/// "Pause at step change": the thread stops right after the relabeling, on the first
/// sample of the new step, with the other leg on the ground; play walks on to the next.
#[test]
fn the_thread_pauses_at_each_step_change_when_asked() {
    let mut config = Config::default();
    config.simulation.steps = 3;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    handle.send(SimCommand::PauseAtStepChange(true));
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    for step in 1..=2usize {
        handle.send(SimCommand::Play(true));
        wait_until(
            "the pause at the step change",
            Duration::from_secs(30),
            || {
                let (shared, _) = handle.read_since(u64::MAX);
                matches!(shared.status, RunStatus::Paused)
                    && shared.latest.is_some_and(|s| s.step == step)
            },
        );
        let latest = handle.read_since(u64::MAX).0.latest.unwrap();
        assert_eq!(latest.step, step);
        assert_eq!(
            latest.stance_leg,
            step % 2,
            "the other leg is on the ground"
        );
        assert!(
            (latest.t_s - (step as f64 + 0.001)).abs() < 1e-9,
            "paused at t = {}",
            latest.t_s
        );
    }
    // off: it walks to the end
    handle.send(SimCommand::PauseAtStepChange(false));
    handle.send(SimCommand::Play(true));
    wait_until("the end of the run", Duration::from_secs(30), || {
        matches!(handle.read_since(u64::MAX).0.status, RunStatus::Finished)
    });
}

/// Help > Lessons: the page turns with Previous and Next (disabled at the ends), shows
/// the lesson's text, what to watch and what to try, and "Start this lesson" asks for
/// the lesson on the page, whose configuration is its preset with its changes.
#[test]
fn the_lesson_page_turns_and_starts_the_lesson_shown() {
    use gaitlab::app::lessons::{LessonAction, lesson_ui};
    let all = gaitlab::lessons::builtin().unwrap();
    let n = all.len();
    let mut harness = Harness::new_ui_state(
        move |ui, state: &mut (usize, Option<LessonAction>)| {
            if let Some(a) = lesson_ui(ui, &all, &mut state.0) {
                state.1 = Some(a);
            }
        },
        (0, None),
    );
    harness.run();
    assert!(
        harness
            .query_by_label(&format!("Lesson 1 of {n}"))
            .is_some()
    );
    assert!(
        harness
            .query_by_label("Computed torque control (Case 1)")
            .is_some()
    );
    assert!(harness.query_by_label("Watch").is_some());
    assert!(harness.query_by_label("Then try").is_some());
    // Previous is disabled on the first page
    harness.get_by_label("< Previous").click();
    harness.run();
    assert_eq!(harness.state().0, 0);
    for _ in 0..4 {
        harness.get_by_label("Next >").click();
        harness.run();
    }
    assert_eq!(harness.state().0, 4);
    assert!(
        harness
            .query_by_label(&format!("Lesson 5 of {n}"))
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("plant.payload_kg = 20")
            .is_some(),
        "the page says what the lesson changes"
    );
    assert_eq!(harness.state().1, None, "turning pages starts nothing");
    harness.get_by_label("Start this lesson").click();
    harness.run();
    assert_eq!(harness.state().1, Some(LessonAction::Start(4)));
    // Next stops at the last page
    for _ in 0..n {
        harness.get_by_label("Next >").click();
        harness.run();
    }
    assert_eq!(harness.state().0, n - 1);
}

/// Compared runs in the plots: one row names each run's line style (the joints keep
/// their colours), and "one plot per joint" draws them as small multiples; every
/// glyph of the panel is in the app's fonts.
#[test]
fn compared_runs_are_told_apart_by_line_style_and_per_joint_plots_draw() {
    use gaitlab::app::plots::TrackView;
    use gaitlab::sim::MetricsAccumulator;
    let config = Config::preset("case2-smc").unwrap();
    let out = sim::run(&config).unwrap();
    let mut a = PlotBuffer::default();
    a.extend(out.samples.iter().copied());
    let ctc = sim::run(&Config::preset("case2-ctc").unwrap()).unwrap();
    let mut b = PlotBuffer::default();
    b.extend(ctc.samples.iter().copied());
    let mut harness = Harness::new_ui_state(
        move |ui, settings: &mut panels::UiSettings| {
            let view = |label: &str, buffer| TrackView {
                label: label.into(),
                buffer,
                running: MetricsAccumulator::default(),
                failed: None,
                color: [0.93, 0.93, 0.93, 1.0],
            };
            let main = view("SMC boundary layer", &a);
            let others = [view("CTC", &b)];
            gaitlab::app::plots::plots_ui(ui, &a, Some(&main), &others, settings);
        },
        panels::UiSettings::default(),
    );
    harness.set_size(egui::vec2(1200.0, 420.0));
    harness.run();
    assert!(harness.query_by_label("——— SMC boundary layer").is_some());
    assert!(harness.query_by_label("– – – CTC").is_some());
    harness.get_by_label("one plot per joint").click();
    harness.run();
    assert!(harness.state().per_joint_plots);
    harness.run();
}

/// The timeline row: while the run plays it says how to scrub; paused, its slider sets
/// the cursor (the end of the record is live), Replay starts from the cursor, and Live
/// asks to go back to the running simulation.
#[test]
fn the_timeline_row_scrubs_replays_and_goes_live() {
    use gaitlab::app::timeline::{Timeline, TimelineRequest, timeline_ui};
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut (Timeline, bool, Option<TimelineRequest>)| {
            let (t, playing, req) = state;
            if let Some(r) = timeline_ui(ui, t, Some((10.0, 70.0)), *playing) {
                *req = Some(r);
            }
        },
        (Timeline::new(), true, None),
    );
    harness.set_size(egui::vec2(1000.0, 60.0));
    harness.run();
    assert!(
        harness
            .query_by_label_contains("pause (Space) to scrub")
            .is_some()
    );
    harness.state_mut().1 = false;
    harness.run();
    harness
        .get(egui_kittest::kittest::By::new().role(egui::accesskit::Role::Slider))
        .set_value_accesskit(25.5);
    harness.run();
    assert_eq!(harness.state().0.cursor, Some(25.5));
    harness.get_by_label("Replay").click();
    harness.run();
    assert!(harness.state().0.replay);
    assert_eq!(
        harness.state().0.cursor,
        Some(25.5),
        "replay starts at the cursor"
    );
    harness.get_by_label("Live").click();
    harness.run();
    assert_eq!(harness.state().0.cursor, None);
    assert!(!harness.state().0.replay);
    assert_eq!(harness.state().2, Some(TimelineRequest::Live));
}

/// The run history: closed runs are listed newest first, picking A and B shows their
/// parameter diff and metric deltas, and Restore / Re-run name the entry.
#[test]
fn the_history_holds_two_runs_against_each_other() {
    use gaitlab::app::history::{History, Segment};
    use gaitlab::app::history_window::{HistoryAction, HistoryView, history_ui};
    let mut history = History::default();
    for phi in [1.0, 3.0] {
        let mut c = Config::preset("case2-smc").unwrap();
        c.controller.phi = [phi; 5];
        let out = sim::run(&c).unwrap();
        let mut seg = Segment::new(c, 0);
        for s in &out.samples {
            seg.add(s);
        }
        let id = history.next_id();
        history.push(seg.close(id).unwrap());
    }
    let entries: Vec<_> = history.entries().cloned().collect();
    let mut harness = Harness::new_ui_state(
        move |ui, state: &mut (HistoryView, Option<HistoryAction>)| {
            if let Some(a) = history_ui(ui, &history, &mut state.0) {
                state.1 = Some(a);
            }
        },
        (HistoryView::default(), None),
    );
    harness.set_size(egui::vec2(900.0, 900.0));
    harness.run();
    assert!(harness.query_by_label_contains("Pick A and B").is_some());
    harness.get_by_label("hold #1 as A").click();
    harness.get_by_label("hold #2 as B").click();
    harness.run();
    assert_eq!(
        (harness.state().0.a, harness.state().0.b),
        (Some(1), Some(2))
    );
    assert!(
        harness.query_by_label("controller.phi").is_some(),
        "the diff"
    );
    assert!(
        harness
            .query_by_label("[1.0, 1.0, 1.0, 1.0, 1.0]")
            .is_some()
    );
    // the metric deltas: B's RMS error against A's, as the entries hold them
    let d = entries[1].metrics[5] - entries[0].metrics[5];
    assert!(d > 0.0, "a thicker layer tracks worse");
    assert!(harness.query_by_label(&format!("{d:+.4}")).is_some());
    harness.get_by_label("Restore #1").click();
    harness.run();
    assert_eq!(harness.state().1, Some(HistoryAction::Restore(1)));
    harness.get_by_label("Re-run #2").click();
    harness.run();
    assert_eq!(harness.state().1, Some(HistoryAction::Rerun(2)));
}

/// The paths window's form with what it accepted.
type FormState = (
    gaitlab::app::paths_window::PathsForm,
    gaitlab::app::save_paths::SaveContext,
    Vec<gaitlab::app::paths_window::PathRequest>,
);

fn paths_form_harness(state: FormState) -> Harness<'static, FormState> {
    Harness::new_ui_state(
        |ui, (form, ctx, accepted): &mut FormState| {
            if let Some(r) = gaitlab::app::paths_window::paths_form_ui(ui, form, ctx) {
                accepted.push(r);
            }
        },
        state,
    )
}

/// Without a file dialog: the path field holds a free default name, a folder gets it
/// appended, an existing file is replaced only after "Overwrite", and a missing
/// folder is refused in words.
#[test]
fn the_paths_window_takes_a_file_path_and_asks_before_overwriting() {
    use gaitlab::app::paths_window::{PathRequest, PathsForm};
    use gaitlab::app::save_paths::{FileAction, SaveContext};
    let dir = tempfile::tempdir().unwrap();
    let ctx = SaveContext {
        main_label: "CTC".into(),
        compared_labels: vec![],
    };
    let csv = dir.path().join("gaitlab-run-ctc.csv");
    let form = PathsForm::new(FileAction::Csv, dir.path(), &ctx);
    assert_eq!(form.path, csv.display().to_string());
    let mut harness = paths_form_harness((form, ctx.clone(), Vec::new()));
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    let want = PathRequest {
        action: FileAction::Csv,
        path: csv.clone(),
    };
    assert_eq!(
        harness.state().2,
        std::slice::from_ref(&want),
        "a free path: saved at once"
    );
    // the file is there now: Save asks, Cancel keeps it, Overwrite replaces it
    std::fs::write(&csv, b"old").unwrap();
    harness.get_by_label("Save").click();
    harness.run();
    assert_eq!(harness.state().2.len(), 1, "not replaced without asking");
    assert!(harness.query_by_label_contains("already exists").is_some());
    harness.get_by_label("Cancel").click();
    harness.run();
    assert_eq!(harness.state().2.len(), 1);
    assert!(harness.query_by_label_contains("already exists").is_none());
    assert!(harness.query_by_label("Overwrite").is_none());
    harness.get_by_label("Save").click();
    harness.run();
    // editing the path withdraws the question
    let field = harness.get_by_label("Path");
    field.focus();
    harness.run();
    harness.get_by_label("Path").type_text("x");
    harness.run();
    assert!(
        harness.query_by_label("Overwrite").is_none(),
        "an edit withdraws it"
    );
    harness.state_mut().0.path = csv.display().to_string();
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    harness.get_by_label("Overwrite").click();
    harness.run();
    assert_eq!(harness.state().2, [want.clone(), want]);
    // another choice: its default name in the same folder
    harness.get_by_label("Window PNG").click();
    harness.run();
    let png = dir.path().join("gaitlab-window-ctc.png");
    assert_eq!(harness.state().0.path, png.display().to_string());
    // a folder typed: the default name is appended
    harness.state_mut().0.path = dir.path().display().to_string();
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    assert_eq!(
        harness.state().2.last().unwrap(),
        &PathRequest {
            action: FileAction::WindowPng,
            path: png
        }
    );
    // a folder that is not there: refused, in words
    harness.state_mut().0.path = dir.path().join("nope/a.png").display().to_string();
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    assert_eq!(harness.state().2.len(), 3);
    assert!(harness.query_by_label_contains("does not exist").is_some());
    // opening again: the default name moves past the file written
    let again = PathsForm::new(FileAction::Csv, dir.path(), &ctx);
    assert_eq!(
        again.path,
        dir.path()
            .join("gaitlab-run-ctc-2.csv")
            .display()
            .to_string()
    );
}

/// Compare mode: the CSV export writes one file per run, `<stem>-<run>.csv`, each with
/// that run's rows in `gaitlab run --csv`'s columns; the window asks before replacing
/// any of them.
#[test]
fn compare_mode_exports_one_csv_per_run() {
    use gaitlab::app::paths_window::PathsForm;
    use gaitlab::app::save_paths::{self, FileAction, SaveContext};
    let mut config = Config::default();
    config.simulation.steps = 1;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    let mut smc = config.controller;
    smc.kind = ControllerKind::SmcBoundaryLayer;
    handle.send(SimCommand::SetComparisons(vec![(
        "SMC boundary layer".into(),
        smc,
    )]));
    wait_until("the comparison track", Duration::from_secs(5), || {
        handle.read_since(u64::MAX).0.tracks.len() == 1
    });
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("the end of the run", Duration::from_secs(30), || {
        matches!(handle.read_since(u64::MAX).0.status, RunStatus::Finished)
    });
    let (shared, _) = handle.read_since(u64::MAX);
    let ctx = SaveContext {
        main_label: shared.applied.controller.kind.label().into(),
        compared_labels: shared.tracks.iter().map(|t| t.label.clone()).collect(),
    };
    let dir = tempfile::tempdir().unwrap();
    let base = dir.path().join(ctx.default_name(FileAction::Csv));
    let paths = ctx.targets(FileAction::Csv, &base);
    assert_eq!(
        paths,
        [
            dir.path().join("gaitlab-run-compare-ctc.csv"),
            dir.path()
                .join("gaitlab-run-compare-smc-boundary-layer.csv")
        ]
    );
    let main = handle.recorded();
    let track = handle.read_tracks_since(&[0]).remove(0);
    assert!(main.len() > 100 && track.len() > 100);
    // the runs differ (else a swapped file would pass)
    assert_ne!(main.last().unwrap().tau, track.last().unwrap().tau);
    let written = save_paths::write_run_csvs(&paths, &[main.clone(), track.clone()]).unwrap();
    assert_eq!(
        written,
        [
            (paths[0].clone(), main.len()),
            (paths[1].clone(), track.len())
        ]
    );
    for (path, samples) in paths.iter().zip([&main, &track]) {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            gaitlab::export::csv_header().join(",")
        );
        let rows: Vec<&str> = lines.collect();
        assert_eq!(rows.len(), samples.len(), "{}", path.display());
        assert_eq!(rows[0], gaitlab::export::csv_row(&samples[0]).join(","));
        assert_eq!(
            *rows.last().unwrap(),
            gaitlab::export::csv_row(samples.last().unwrap()).join(",")
        );
    }
    // a second export: the base moves past both files, and the window asks
    assert_eq!(
        ctx.next_free(FileAction::Csv, &base, &[]),
        dir.path().join("gaitlab-run-compare-2.csv")
    );
    let form = PathsForm {
        path: base.display().to_string(),
        ..PathsForm::new(FileAction::Csv, dir.path(), &ctx)
    };
    let mut harness = paths_form_harness((form, ctx, Vec::new()));
    harness.run();
    assert!(harness.query_by_label_contains("one CSV per run").is_some());
    harness.get_by_label("Save").click();
    harness.run();
    assert!(harness.state().2.is_empty());
    assert!(
        harness
            .query_by_label_contains("gaitlab-run-compare-smc-boundary-layer.csv")
            .is_some()
    );
}

/// The lesson window's folder row: Open and Built-in are asked for by name, with the
/// folder as typed (the app reads it with `lessons::from_dir`, tested in
/// tests/lessons.rs).
#[test]
fn the_lesson_folder_row_opens_a_teachers_folder() {
    use gaitlab::app::lessons::{LessonAction, lesson_folder_ui};
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut (String, Vec<LessonAction>)| {
            if let Some(a) = lesson_folder_ui(ui, &mut state.0) {
                state.1.push(a);
            }
        },
        ("assets/lessons".to_string(), Vec::new()),
    );
    harness.run();
    harness
        .get(egui_kittest::kittest::By::new().role(egui::accesskit::Role::TextInput))
        .set_text_value_accesskit("/home/teacher/lessons");
    harness.run();
    assert_eq!(harness.state().0, "/home/teacher/lessons");
    harness.get_by_label("Open").click();
    harness.run();
    harness.get_by_label("Built-in").click();
    harness.run();
    assert_eq!(
        harness.state().1,
        vec![LessonAction::OpenFolder, LessonAction::BuiltIn]
    );
}

/// At the widths the plots panel has in a 1024x640 window (678 points), a 1280x800
/// one (934) and a 1024x640 one in presenter mode (446), nothing of its controls lies
/// past its right edge: the rows wrap whole widgets (a slider with its value and
/// label, a combo box with its label), and on the narrow panel the joints go by
/// number. The plots that fit (three, or two at 446) share the width; the others lie
/// wholly past the edge, in the row that scrolls, none cut. Before, at 1024x640, the
/// plot window's slider ran past the edge and the third plot was cut.
#[test]
fn the_plots_panel_fits_its_width() {
    use egui_kittest::kittest::NodeT;
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    for (width, plots_in_view) in [(678.0f32, 3), (934.0, 3), (446.0, 2)] {
        let mut buffer = PlotBuffer::default();
        buffer.extend(out.samples.iter().copied());
        let mut harness = Harness::new_ui_state(
            move |ui, (settings, right): &mut (panels::UiSettings, f32)| {
                *right = ui.max_rect().right();
                gaitlab::app::plots::plots_ui(ui, &buffer, None, &[], settings);
            },
            (panels::UiSettings::default(), 0.0),
        );
        harness.set_size(egui::vec2(width + 16.0, 315.0));
        // a compound widget learns its width in the first frame
        harness.run_steps(3);
        let right = harness.state().1;
        assert!((right - width).abs() < 20.0, "the panel's edge at {right}");
        let short = width < gaitlab::app::plots::NARROW_PANEL;
        assert_eq!(harness.query_by_label("q1 stance knee").is_none(), short);
        assert_eq!(harness.query_by_label("q1").is_some(), short);
        let plots_top = harness.get_by_label_contains("Tracking error").rect().top();
        let (mut controls, mut in_view, mut past) = (0, 0, 0);
        for node in harness.root().children_recursive() {
            let ak = node.accesskit_node();
            let Some(b) = ak.bounding_box() else {
                continue;
            };
            let what = format!("{:?} {:?} ends at {}", ak.role(), ak.label(), b.x1);
            if (b.y1 as f32) <= plots_top {
                controls += 1;
                assert!(
                    b.x1 as f32 <= right + 0.5,
                    "at {width} points, {what} past {right}"
                );
            } else if b.y1 - b.y0 > 100.0 {
                // a plot's frame
                if b.x1 as f32 <= right + 0.5 {
                    in_view += 1;
                } else {
                    // its y axis, 48 points left of its frame, too
                    assert!(
                        b.x0 as f32 - 48.0 >= right,
                        "at {width} points, a plot is cut: {what}"
                    );
                    past += 1;
                }
            }
        }
        assert!(controls > 8, "{controls} controls");
        assert_eq!(
            (in_view, past),
            (plots_in_view, 3 - plots_in_view),
            "at {width}"
        );
    }
}

/// On a short plots panel (presenter mode at 1024x640) the plots' controls start
/// folded under "Plot options", so that the plots keep their height; unfolded, they
/// are all there. A panel of ordinary height shows them without a header.
#[test]
fn a_short_plots_panel_folds_its_controls() {
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 2;
    let out = sim::run(&config).unwrap();
    for (height, short) in [(200.0f32, true), (320.0, false)] {
        let mut buffer = PlotBuffer::default();
        buffer.extend(out.samples.iter().copied());
        let mut harness = Harness::new_ui_state(
            move |ui, settings: &mut panels::UiSettings| {
                gaitlab::app::plots::plots_ui(ui, &buffer, None, &[], settings);
            },
            panels::UiSettings::default(),
        );
        harness.set_size(egui::vec2(700.0, height + 16.0));
        harness.run();
        assert_eq!(harness.query_by_label("Plot options").is_some(), short);
        assert_eq!(
            harness.query_by_label("one plot per joint").is_none(),
            short
        );
        let plot_top = harness.get_by_label_contains("Tracking error").rect().top();
        if short {
            assert!(plot_top < 60.0, "the plots start high: {plot_top}");
            harness.get_by_label("Plot options").click();
            harness.run();
            harness.get_by_label("one plot per joint").click();
            harness.run();
            assert!(harness.state().per_joint_plots);
        }
    }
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
