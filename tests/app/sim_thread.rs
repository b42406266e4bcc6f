//! The background simulation thread: gains, steps, divergence, lock-step comparison, pauses.

use super::*;
use gaitlab::app::sim_link::thread::{PendingChange, Shared, pending_text};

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
            .pending
            .contains(&PendingChange::NextStep)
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
    assert!(shared.pending.is_empty(), "{:?}", shared.pending);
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
    handle.send(SimCommand::SetComparisons(vec![Comparison::law(
        "SMC", smc,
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

/// A new controller rate restarts the run on that clock (its samples carry the
/// measurement and the command), and a continuous comparison beside a lagged main run
/// still builds: it takes no sensors and no lag.
#[test]
fn a_hardware_change_restarts_the_run_on_its_clock() {
    let mut config = Config::default();
    config.simulation.steps = 2;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    let mut sampled = config.clone();
    sampled.controller.rate_hz = 250.0;
    sampled.actuators.bandwidth_hz = 30.0;
    handle.send(SimCommand::SetConfig(Box::new(sampled.clone())));
    wait_until("the restart", Duration::from_secs(5), || {
        handle
            .read_since(u64::MAX)
            .0
            .pending
            .contains(&PendingChange::HardwareRestarted)
    });
    let mut continuous = sampled.controller;
    continuous.rate_hz = 0.0;
    handle.send(SimCommand::SetComparisons(vec![Comparison::law(
        "continuous",
        continuous,
    )]));
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("a step walked", Duration::from_secs(30), || {
        handle
            .read_since(u64::MAX)
            .0
            .latest
            .is_some_and(|s| s.step >= 1)
    });
    handle.send(SimCommand::Play(false));
    let (shared, samples) = handle.read_since(0);
    assert_eq!(shared.applied.controller.rate_hz, 250.0);
    assert!(samples.iter().all(|s| s.hardware.is_some()));
    assert_eq!(shared.tracks.len(), 1, "the continuous comparison runs");
    let track = &shared.tracks[0];
    assert!(track.failed.is_none(), "{:?}", track.failed);
    assert!(
        track
            .latest
            .is_some_and(|s| s.hardware.is_none() && s.step >= 1)
    );
}

/// A compared run keeps as many samples as the main run: past 60 s of simulated time
/// both hold every sample from t = 0 (the compared one kept the last 60 s: issue 36.2),
/// so that each run's CSV export holds what the timeline draws.
#[test]
fn a_compared_run_keeps_as_much_as_the_main_run() {
    let mut config = Config::default();
    config.simulation.steps = 80;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    handle.send(SimCommand::SetComparisons(vec![Comparison::law(
        "CTC again",
        config.controller,
    )]));
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("65 s walked", Duration::from_secs(240), || {
        handle
            .read_since(u64::MAX)
            .0
            .latest
            .is_some_and(|s| s.t_s >= 65.0)
    });
    handle.send(SimCommand::Play(false));
    let main = handle.recorded();
    let compared = handle.read_tracks_since(&[0]).remove(0);
    assert!(main.len() > 65_000, "{} samples", main.len());
    assert!(
        compared.len() + 100 >= main.len(),
        "compared {} against main {}",
        compared.len(),
        main.len()
    );
    assert_eq!(compared[0].t_s, 0.0, "from the start");
}

/// Paper > Lab: a person's gait with the paper's beside it: a compared run with its own
/// gait walks that gait (its samples are a headless run of the paper's Case 2), the
/// main run the measured one.
#[test]
fn a_compared_run_walks_its_own_gait() {
    let paper = Config::preset("case2-smc").unwrap();
    let table = gaitlab::sim::measured::builtin_gait(gaitlab::sim::measured::GAITS[0].0)
        .unwrap()
        .unwrap();
    let mut person = paper.walking_table(&table).unwrap();
    person.simulation.steps = 2;
    let handle = SimHandle::spawn(person.clone(), false, || {}).unwrap();
    handle.send(SimCommand::SetComparisons(vec![Comparison {
        label: "the paper's gait".into(),
        controller: person.controller,
        gait: Some(gaitlab::app::sim_link::thread::OwnGait::of(&paper)),
    }]));
    wait_until("the comparison track", Duration::from_secs(5), || {
        handle.read_since(u64::MAX).0.tracks.len() == 1
    });
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("the end of the run", Duration::from_secs(60), || {
        matches!(handle.read_since(u64::MAX).0.status, RunStatus::Finished)
    });
    let (shared, _) = handle.read_since(u64::MAX);
    assert!(
        shared.tracks[0].failed.is_none(),
        "{:?}",
        shared.tracks[0].failed
    );
    let mut alone = paper.clone();
    alone.simulation.steps = 2;
    let alone = sim::run(&alone).unwrap();
    let compared = handle.read_tracks_since(&[0]).remove(0);
    let n = compared.len().min(alone.samples.len());
    assert!(n > 100, "{n} samples");
    assert_eq!(
        compared[n - 1].q,
        alone.samples[n - 1].q,
        "the paper's gait"
    );
    let main = sim::run(&person).unwrap();
    let recorded = handle.recorded();
    assert_eq!(recorded.last().unwrap().q, main.samples.last().unwrap().q);
    assert_ne!(
        compared[n - 1].q,
        recorded[n - 1].q,
        "two gaits, two bipeds"
    );
}

/// Each part of a configuration the simulation refuses comes back as a refusal that
/// names the part and says why, and the run keeps the old value of that part (issue
/// 35.3: before, `let _ =` dropped them); a compared run that cannot be built is said,
/// not left out in silence.
#[test]
fn every_refused_change_comes_back_as_a_refusal_and_the_run_keeps_the_old_value() {
    let config = Config::default();
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    let refusal_of = |part: &str| {
        let part = part.to_string();
        move |shared: &Shared| {
            shared.pending.iter().find_map(|p| match p {
                PendingChange::Refused { part: q, why } if *q == part => Some(why.clone()),
                _ => None,
            })
        }
    };
    type Edit = fn(&mut Config);
    let cases: [(&str, Edit, &str); 6] = [
        ("controller", |c| c.controller.kp[1] = -1.0, "kp[1]"),
        (
            "disturbance",
            |c| c.disturbance.amplitude_nm = -4.0,
            "amplitude",
        ),
        (
            "actuators",
            |c| c.actuators.torque_limit_nm[2] = -1.0,
            "torque_limit",
        ),
        ("run limits", |c| c.simulation.steps = 0, "steps"),
        ("model/gait", |c| c.model.shank.mass_kg = -2.0, "mass"),
        ("hardware", |c| c.actuators.bandwidth_hz = -5.0, "bandwidth"),
    ];
    for (part, edit, names) in cases {
        let mut bad = config.clone();
        edit(&mut bad);
        handle.send(SimCommand::SetConfig(Box::new(bad.clone())));
        let find = refusal_of(part);
        wait_until(part, Duration::from_secs(5), || {
            find(&handle.read_since(u64::MAX).0).is_some()
        });
        let shared = handle.read_since(u64::MAX).0;
        let why = find(&shared).unwrap();
        assert!(why.contains(names), "{part}: {why}");
        let text = pending_text(&shared.pending).unwrap();
        assert!(text.contains(&format!("{part} not applied: ")), "{text}");
        assert_eq!(shared.requested, bad, "{part}: what was asked is kept");
        assert_eq!(shared.applied.controller, config.controller, "{part}");
        assert_eq!(shared.applied.disturbance, config.disturbance, "{part}");
        // the same edit sent again is refused again (the old value still runs)
        assert_eq!(
            shared.pending.iter().filter(|p| p.is_refusal()).count(),
            1,
            "{part}"
        );
    }
    // a good configuration clears them
    handle.send(SimCommand::SetConfig(Box::new(config.clone())));
    wait_until("no refusal", Duration::from_secs(5), || {
        handle.read_since(u64::MAX).0.pending.is_empty()
    });
    // a compared run whose law cannot be built is said with its name
    let mut bad_law = config.controller;
    bad_law.lambda[0] = -3.0;
    handle.send(SimCommand::SetComparisons(vec![
        Comparison::law("good", config.controller),
        Comparison::law("broken", bad_law),
    ]));
    let find = refusal_of("compared run broken");
    wait_until("the broken run said", Duration::from_secs(5), || {
        find(&handle.read_since(u64::MAX).0).is_some()
    });
    let shared = handle.read_since(u64::MAX).0;
    assert_eq!(shared.tracks.len(), 1, "the good one runs");
    assert_eq!(shared.tracks[0].label, "good");
}

/// The ground's heel strike applies from the next heel strike on: Case 2 under an
/// impact stops at its first with the double-support reason, said as the run's status.
#[test]
fn the_heel_strike_chosen_applies_at_the_next_heel_strike() {
    let mut config = Config::preset("case2-ctc").unwrap();
    config.simulation.steps = 3;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    config.ground.heel_strike = Some(gaitlab::sim::ground::HeelStrike::Impact);
    handle.send(SimCommand::SetConfig(Box::new(config)));
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("the double-support stop", Duration::from_secs(30), || {
        matches!(&handle.read_since(u64::MAX).0.status,
            RunStatus::Failed(m) if m.contains("double-support impact"))
    });
    let shared = handle.read_since(u64::MAX).0;
    assert!((shared.latest.unwrap().t_s - 1.0).abs() < 1e-9);
}

/// The viewport's Ctrl+drag push reaches the simulation: the next step's rates are
/// the pushed ones (against the same run unpushed, from the same state, the forward
/// rate of the stance leg's links jumps), and a push the simulation refuses comes back
/// as a refusal that names it.
#[test]
fn a_push_reaches_the_simulation_and_a_bad_one_is_refused() {
    let config = Config::default();
    let pushed = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    let calm = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    for handle in [&pushed, &calm] {
        for _ in 0..5 {
            handle.send(SimCommand::Step);
        }
        wait_until("five steps", Duration::from_secs(5), || {
            handle.read_since(0).1.len() == 6
        });
    }
    pushed.send(SimCommand::PushHip([20.0, 0.0]));
    for handle in [&pushed, &calm] {
        handle.send(SimCommand::Step);
        wait_until("the sixth step", Duration::from_secs(5), || {
            handle.read_since(0).1.len() == 7
        });
    }
    let (a, b) = (
        pushed.read_since(u64::MAX).0.latest.unwrap(),
        calm.read_since(u64::MAX).0.latest.unwrap(),
    );
    assert_eq!(a.t_s, b.t_s);
    // a forward push at the hip tips the stance shank forward: θ₁ = q₀ turns faster
    assert!(
        a.q_dot[0] > b.q_dot[0] + 0.1,
        "pushed {:?} vs calm {:?}",
        a.q_dot,
        b.q_dot
    );
    pushed.send(SimCommand::PushHip([f64::NAN, 0.0]));
    wait_until("the push's refusal", Duration::from_secs(5), || {
        pushed.read_since(u64::MAX).0.pending.iter().any(|p| {
            matches!(p, PendingChange::Refused { part, why } if part == "push" && why.contains("push.impulse_ns[0]"))
        })
    });
    let text = pending_text(&pushed.read_since(u64::MAX).0.pending).unwrap();
    assert!(text.contains("push not applied: "), "{text}");
}
