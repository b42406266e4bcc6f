//! Closed-loop walking: the controllers' laws, the disturbance, multi-step walking.

use approx::assert_relative_eq;

use gaitlab_sim::{self as sim, Config, N, SimError, coords};

fn preset(name: &str) -> Config {
    Config::preset(name).unwrap()
}

/// CTC on the exact model without disturbance: e'' + K_d e' + K_p e = 0, so with
/// K_p = 100, K_d = 20 every joint follows e(t) = (e₀ + (ė₀ + 10 e₀) t) e^(−10t).
#[test]
fn ctc_error_follows_the_critically_damped_law() {
    let out = sim::run(&preset("case1")).unwrap();
    assert!(out.error.is_none());
    let first = out.samples[0];
    let e0 = first.error;
    let edot0: [f64; N] = std::array::from_fn(|i| first.q_dot[i] - 0.0);
    // the paper's start differs from q_d(0) on the swing hip by 2.54°
    assert_relative_eq!(e0[3].to_degrees(), 2.5422, epsilon = 1e-3);
    assert_eq!(out.samples.len(), 1001, "the whole step is checked");
    let mut worst = 0.0f64;
    for s in &out.samples {
        for i in 0..N {
            let t = s.t_s;
            let expected = (e0[i] + (edot0[i] + 10.0 * e0[i]) * t) * (-10.0 * t).exp();
            worst = worst.max((s.error[i] - expected).abs());
        }
    }
    println!("max deviation from the closed form: {worst:e} rad");
    assert!(
        worst < 1e-9,
        "CTC error deviates from the closed form by {worst:e} rad"
    );
}

/// Under the eq. (50) disturbance, SMC with a boundary layer tracks clearly better
/// than CTC: RMS error below half of CTC's on every joint (the paper's claim).
#[test]
fn smc_tracks_better_than_ctc_under_disturbance() {
    let ctc = sim::metrics::Metrics::from_samples(&sim::run(&preset("case2-ctc")).unwrap().samples);
    let smc = sim::metrics::Metrics::from_samples(&sim::run(&preset("case2-smc")).unwrap().samples);
    for i in 0..N {
        println!(
            "{}: RMS e CTC {:.4}°, SMC {:.4}°",
            sim::JOINT_NAMES[i],
            ctc.rms_error_rad[i].to_degrees(),
            smc.rms_error_rad[i].to_degrees()
        );
        assert!(
            smc.rms_error_rad[i] < 0.5 * ctc.rms_error_rad[i],
            "joint {i}: SMC {} vs CTC {}",
            smc.rms_error_rad[i],
            ctc.rms_error_rad[i]
        );
    }
    // and the disturbance really hurt CTC compared with Case 1
    let case1 = sim::metrics::Metrics::from_samples(&sim::run(&preset("case1")).unwrap().samples);
    assert!(ctc.rms_error_rad[4] > 10.0 * case1.rms_error_rad[4]);
}

/// The disturbance column is A sin(ω t) sgn(q̇ᵢ) with the recorded q̇ (eq. 50).
#[test]
fn disturbance_follows_eq_50() {
    let out = sim::run(&preset("case2-ctc")).unwrap();
    assert_eq!(out.samples.len(), 1001);
    assert_eq!(
        out.samples[0].disturbance, [0.0; N],
        "q̇ = 0 at t = 0 gives sgn = 0"
    );
    let mut nonzero = 0;
    for s in &out.samples {
        for i in 0..N {
            let expected = 10.0 * (6.0 * std::f64::consts::PI * s.t_s).sin() * s.q_dot[i].signum();
            let expected = if s.q_dot[i] == 0.0 { 0.0 } else { expected };
            assert_relative_eq!(s.disturbance[i], expected, epsilon = 1e-9);
            if s.disturbance[i].abs() > 5.0 {
                nonzero += 1;
            }
        }
    }
    assert!(nonzero > 1000);
}

/// Four steps walk forward about 2 L_SL in the world frame, without divergence,
/// with the CTC and the disturbed SMC; the stance foot advances L_SL/2 per step.
#[test]
fn four_steps_walk_forward_two_step_lengths() {
    for name in ["case1", "case2-smc"] {
        let mut config = preset(name);
        config.simulation.steps = 4;
        let out = sim::run(&config).unwrap();
        assert!(out.error.is_none(), "{name}: {:?}", out.error);
        assert_eq!(out.samples.len(), 4 * 1000 + 1);
        assert_eq!(out.step_ends.len(), 4);
        let l = config.gait.step_length_m;
        let first = out.samples.first().unwrap();
        let last = out.samples.last().unwrap();
        let walked = last.hip_world[0] - first.hip_world[0];
        println!(
            "{name}: hip walked {walked:.4} m (2 L_SL = {:.4} m)",
            2.0 * l
        );
        assert!(
            (walked - 2.0 * l).abs() < 0.01 * l,
            "{name}: walked {walked}"
        );
        assert!((last.stance_x_m - 1.5 * l).abs() < 0.01 * l);
        // time stamps and step numbers
        for (k, s) in out.samples.iter().enumerate() {
            assert_relative_eq!(s.t_s, k as f64 * 1e-3, epsilon = 1e-12);
            assert_eq!(s.step, (k.saturating_sub(1)) / 1000);
        }
        assert_restarts_at_rest(&config, &out.samples);
    }
}

/// After each relabeling the walker restarts at rest (eq. 13 on q, q̇ reset to zero,
/// ∫e reset), in the posture the previous step ended in: step k's first sample (one
/// integrator step after the reset, at k·T + dt) is the first sample of a fresh run
/// started at rest from R q(T), R the relabeling of eq. (13), to rounding (the two
/// differ only in the global time k·T added to the stage times). Its rates are
/// q̇(dt) = q̈ dt + O(dt²), not the q̇(T) + q̈ dt a run without the reset would have.
fn assert_restarts_at_rest(config: &Config, samples: &[sim::Sample]) {
    let period = config.gait.step_period_s;
    let dt = config.simulation.dt_s;
    let mut restarts = 0;
    for k in 1..samples.len() {
        let (end, first) = (&samples[k - 1], &samples[k]);
        if first.step == end.step {
            continue;
        }
        restarts += 1;
        assert_eq!(first.step, end.step + 1);
        assert_eq!(first.stance_leg, 1 - end.stance_leg);
        assert_relative_eq!(first.t_s, first.step as f64 * period + dt, epsilon = 1e-9);
        // the new stance foot is where the old swing tip was
        assert_relative_eq!(first.stance_x_m, end.swing_tip_world[0], epsilon = 1e-12);
        let mut fresh = config.clone();
        fresh.simulation.initial_q_deg = coords::relabel(&end.q).map(f64::to_degrees);
        fresh.simulation.initial_q_dot_radps = [0.0; N];
        fresh.simulation.steps = 1;
        let mut from_rest = sim::Simulation::from_config(&fresh).unwrap();
        from_rest.advance().unwrap();
        let want = from_rest.sample();
        for i in 0..N {
            assert_relative_eq!(first.q[i], want.q[i], epsilon = 1e-12);
            assert_relative_eq!(first.q_dot[i], want.q_dot[i], epsilon = 1e-10);
            assert_relative_eq!(first.error[i], want.error[i], epsilon = 1e-12);
            assert_relative_eq!(
                first.tau[i],
                want.tau[i],
                epsilon = 1e-7,
                max_relative = 1e-9
            );
        }
    }
    assert_eq!(
        restarts,
        config.simulation.steps - 1,
        "one restart per relabeling"
    );
}

/// A gait whose step period is T_c = 0.8 s (T_F = T_c/2, so X_F = 0 still holds):
/// steps end at k·T_c, each has T_c/dt samples, the desired hip reaches +x_hip at each
/// step's end, and the hip advances 2 x_hip = L_SL/2 per step in the world.
fn walk_with_period(period: f64) -> (Config, sim::RunOutput) {
    let mut config = preset("case1");
    config.gait.step_period_s = period;
    config.gait.max_clearance_time_s = period / 2.0;
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    (config, out)
}

#[test]
fn a_step_period_other_than_one_second_sets_the_step_clock() {
    let period = 0.8;
    let (config, out) = walk_with_period(period);
    let dt = config.simulation.dt_s;
    let per_step = (period / dt).round() as usize;
    assert_eq!(per_step, 800);
    assert_relative_eq!(out.dt_s, period / per_step as f64, epsilon = 1e-15);
    assert_eq!(out.samples.len(), 3 * per_step + 1);
    assert_eq!(out.step_ends.len(), 3);
    let x_hip = config.gait.hip_half_travel_m;
    for (k, end) in out.step_ends.iter().enumerate() {
        assert_eq!(end.step, k);
        assert_relative_eq!(end.t_s, (k + 1) as f64 * period, epsilon = 1e-9);
        // the step's last sample: the hip's cubic (eq. 20) at its end, +x_hip
        let last = &out.samples[(k + 1) * per_step];
        assert_eq!(last.step, k);
        assert_relative_eq!(last.t_s, end.t_s, epsilon = 1e-12);
        assert_relative_eq!(
            last.hip_des_world[0] - last.stance_x_m,
            x_hip,
            epsilon = 1e-9
        );
        // and the swing tip's (eq. 14a) at +L_SL/2, on the ground
        let half = config.gait.step_length_m / 2.0;
        assert_relative_eq!(
            last.swing_tip_des_world[0] - last.stance_x_m,
            half,
            epsilon = 1e-9
        );
        assert!(last.swing_tip_des_world[1].abs() < 1e-9);
        assert_relative_eq!(end.swing_tip[0], half, epsilon = 1e-3);
        let first = &out.samples[k * per_step];
        if k == 0 {
            assert_relative_eq!(
                first.hip_des_world[0] - first.stance_x_m,
                -x_hip,
                epsilon = 1e-9
            );
            assert_relative_eq!(
                first.swing_tip_des_world[0] - first.stance_x_m,
                -half,
                epsilon = 1e-9
            );
        }
    }
    for (k, s) in out.samples.iter().enumerate() {
        assert_relative_eq!(s.t_s, k as f64 * dt, epsilon = 1e-9);
        assert_eq!(s.step, k.saturating_sub(1) / per_step);
    }
    let walked = out.samples.last().unwrap().hip_world[0] - out.samples[0].hip_world[0];
    let l = config.gait.step_length_m;
    assert!(
        (walked - 1.5 * l).abs() < 0.01 * l,
        "3 steps walked {walked} m, not 3 L_SL/2"
    );
    assert_restarts_at_rest(&config, &out.samples);
}

/// `set_gait` swaps the reference at once: the next sample's q_d is the new gait's
/// at the current local time, and the integration follows it. A gait with another
/// step period is refused by name and changes nothing.
#[test]
fn a_new_gait_takes_effect_at_once_and_a_new_period_is_refused() {
    let config = preset("case1");
    let model = sim::BipedModel::paper();
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    let old = sim.gait().clone();
    for _ in 0..300 {
        sim.advance().unwrap();
    }
    let higher = sim::GaitParams {
        max_clearance_m: 0.08,
        ..config.gait.clone()
    }
    .build(&model)
    .unwrap();
    let t = sim.local_time();
    assert!((higher.reference(t).q[4] - old.reference(t).q[4]).abs() > 1e-3);
    let other_period = sim::GaitParams {
        step_period_s: 0.8,
        max_clearance_time_s: 0.4,
        ..config.gait
    }
    .build(&model)
    .unwrap();
    let e = sim.set_gait(other_period).unwrap_err();
    assert_eq!(e.field, "gait.step_period_s");
    assert_eq!(sim.gait(), &old);
    assert_eq!(sim.sample().q_des, old.reference(t).q);
    sim.set_gait(higher.clone()).unwrap();
    assert_eq!(sim.gait(), &higher);
    // the closed loop is re-evaluated with the new reference (not left stale)
    let mut fresh = sim.clone();
    fresh.set_controller(*sim.controller()).unwrap();
    assert_eq!(fresh.sample(), sim.sample());
    assert!(!sim.has_pending_change());
    for _ in 0..3 {
        let t = sim.local_time();
        let s = sim.sample();
        let want = higher.reference(t).q;
        for i in 0..N {
            assert_relative_eq!(s.q_des[i], want[i], epsilon = 1e-12);
            assert_relative_eq!(s.error[i], s.q[i] - want[i], epsilon = 1e-12);
        }
        sim.advance().unwrap();
    }
}

/// A gait scheduled for the next step (with a new step period) takes over at the
/// relabeling: the current step keeps its 1 s, the following ones last 0.8 s, with dt
/// refitted to fill them. A model that does not build is refused by name and nothing
/// is scheduled.
#[test]
fn a_scheduled_gait_with_a_new_period_starts_at_the_next_step() {
    let mut config = preset("case1");
    config.simulation.steps = 3;
    config.simulation.dt_s = 0.0007; // rounded down to fill the step: 1 s / 1429
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    assert_eq!(sim.substeps_per_step(), 1429);
    for _ in 0..300 {
        sim.advance().unwrap();
    }
    let model = sim::BipedModel::paper();
    let gait = sim::GaitParams {
        step_period_s: 0.8,
        max_clearance_time_s: 0.4,
        ..config.gait
    }
    .build(&model)
    .unwrap();
    let mut bad = config.model;
    bad.thigh.mass_kg = 0.0;
    let e = sim
        .schedule_next_step(bad, config.plant, gait.clone())
        .unwrap_err();
    assert_eq!(e.field, "model.thigh.mass_kg");
    assert!(!sim.has_pending_change());
    sim.schedule_next_step(config.model, config.plant, gait.clone())
        .unwrap();
    assert!(sim.has_pending_change());
    assert_eq!(sim.gait().period(), 1.0);
    let mut ends = Vec::new();
    while !sim.finished() {
        if let Some(end) = sim.advance().unwrap() {
            ends.push(end.t_s);
        }
        if sim.state().step > 0 {
            assert!(!sim.has_pending_change());
            assert_eq!(sim.gait(), &gait);
        }
    }
    assert_eq!(ends.len(), 3);
    for (got, want) in ends.iter().zip([1.0, 1.8, 2.6]) {
        assert_relative_eq!(*got, want, epsilon = 1e-9);
    }
    assert_eq!(sim.substeps_per_step(), 1143);
    assert_relative_eq!(sim.dt_s(), 0.8 / 1143.0, epsilon = 1e-15);
}

/// A new controller, disturbance or actuator limit takes effect at once: the sample
/// right after the change is the one of a run configured with it from the start (at
/// t = 0 the state is the same); an invalid one is refused and changes nothing.
#[test]
fn run_time_changes_take_effect_at_once() {
    let base = preset("case2-ctc");
    let mut other = preset("case2-smc");
    other.disturbance.amplitude_nm = 4.0;
    other.actuators.torque_limit_nm = [300.0, 250.0, 200.0, 150.0, 100.0];
    let mut sim = sim::Simulation::from_config(&base).unwrap();
    let want = sim::Simulation::from_config(&other).unwrap().sample();
    assert_ne!(sim.sample().tau, want.tau);
    let mut bad = other.controller;
    bad.kp[0] = -1.0;
    assert!(sim.set_controller(bad).is_err());
    assert_eq!(sim.controller(), &base.controller);
    sim.set_controller(other.controller).unwrap();
    sim.set_disturbance(other.disturbance).unwrap();
    sim.set_actuators(other.actuators).unwrap();
    assert_eq!(sim.controller(), &other.controller);
    assert_eq!(sim.disturbance(), &other.disturbance);
    assert_eq!(sim.actuators(), &other.actuators);
    assert_eq!(sim.sample(), want);
}

/// The sliding surface column is s = ė + 2λe + λ²∫e; at t = 0 it is 2λe₀.
#[test]
fn sliding_surface_is_reported() {
    let out = sim::run(&preset("case2-smc")).unwrap();
    let s0 = out.samples[0];
    for i in 0..N {
        assert_relative_eq!(s0.sliding_surface[i], 20.0 * s0.error[i], epsilon = 1e-12);
    }
    // the boundary layer keeps |s| within reach of φ after the initial transient
    let late = &out.samples[500..];
    let max_s = late
        .iter()
        .flat_map(|s| s.sliding_surface)
        .fold(0.0f64, |a, b| a.max(b.abs()));
    assert!(max_s < 1.0, "max |s| {max_s}");
}

/// A diverging simulation stops with a message that says when, which joint and what
/// to change; the samples up to that point are kept.
#[test]
fn divergence_is_reported_with_time_and_joint() {
    let mut config = preset("case1");
    config.controller.kp = [4.0e6; N];
    config.controller.kd = [0.0; N];
    config.simulation.dt_s = 0.01;
    let out = sim::run(&config).unwrap();
    let err = out.error.clone().expect("must diverge");
    match &err {
        SimError::Diverged {
            t_s, joint, step, ..
        } => {
            assert!(*t_s > 0.0 && *t_s < 1.0);
            assert!(sim::JOINT_NAMES.contains(joint));
            // in the first step: index 0, and the message counts from 1 as the app does
            assert_eq!(*step, 0);
            assert!(err.to_string().contains("(step 1)"), "{err}");
        }
        other => panic!("expected divergence, got {other:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains("diverged at t =") && msg.contains("lower the gains"),
        "{msg}"
    );
    assert!(!out.samples.is_empty() && out.samples.len() < 101);
    assert!(
        out.samples
            .iter()
            .all(|s| s.q.iter().all(|q| q.is_finite()))
    );
}

/// Without ankle torque (τ_q0 = 0) the biped cannot follow the gait: it falls or
/// drifts far off, and τ_q0 stays zero in the record.
#[test]
fn unactuated_ankle_forces_zero_ankle_torque_and_loses_the_gait() {
    let mut config = preset("case1");
    config.controller.ankle_actuated = false;
    config.simulation.steps = 2;
    let out = sim::run(&config).unwrap();
    assert!(out.samples.iter().all(|s| s.tau[0] == 0.0));
    let worst = out
        .samples
        .iter()
        .map(|s| s.error[0].abs())
        .fold(0.0, f64::max);
    println!(
        "unactuated ankle: {:?}, max |e0| {:.1}°",
        out.error,
        worst.to_degrees()
    );
    assert!(out.error.is_some() || worst > 0.2);
    // the passive ankle drifts off while the four actuated joints keep tracking
    // (collocated partial feedback linearization): a fall that takes visible time
    let step0: Vec<_> = out.samples.iter().filter(|s| s.step == 0).collect();
    let drift_at = step0
        .iter()
        .position(|s| s.error[0].abs() > 0.2)
        .expect("the ankle drifts off in the first step");
    assert!(
        drift_at > 150,
        "the fall should take visible time ({drift_at} ms)"
    );
    let s = step0[drift_at];
    for i in 1..N {
        assert!(
            s.error[i].abs() < 0.02,
            "joint {i} error {} while falling",
            s.error[i]
        );
    }
}

/// A dt that does not divide T_c is rounded down to one that does.
#[test]
fn dt_is_rounded_to_fill_the_step() {
    let mut config = preset("case1");
    config.simulation.dt_s = 0.0007;
    let out = sim::run(&config).unwrap();
    assert_relative_eq!(out.dt_s, 1.0 / 1429.0, epsilon = 1e-15);
    assert_eq!(out.samples.len(), 1430);
    assert_relative_eq!(out.samples.last().unwrap().t_s, 1.0, epsilon = 1e-12);
}

/// The integrator's fast path (θ-space inverse dynamics, D and C θ̇ + G without forming
/// C, unrolled LDLᵀ) gives the same closed loop as the textbook path written with
/// the full matrices D_q, C_q, G_q (eq. 11) — with a plant that differs from the
/// controller's model, so nothing cancels.
#[test]
fn fast_closed_loop_equals_the_full_matrix_closed_loop() {
    let mut config = preset("case2-smc");
    config.simulation.dt_s = 0.002;
    // a plant that differs from the controller's model, so nothing cancels
    config.plant.mass_error_pct[2] = 30.0;
    config.plant.inertia_error_pct[1] = 20.0;
    config.plant.inertia_error_pct[3] = 20.0;
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    assert_relative_eq!(sim.plant().links[2].mass_kg, 44.07 * 1.3, epsilon = 1e-12);
    let gait = sim.gait().clone();
    let (ctl, dist) = (*sim.controller(), *sim.disturbance());
    let model = sim.controller_model().clone();
    let plant = sim.plant().clone();
    type X = [f64; 3 * N];
    let f = |t: f64, x: &X| -> X {
        let q: [f64; N] = std::array::from_fn(|i| x[i]);
        let qd: [f64; N] = std::array::from_fn(|i| x[N + i]);
        let ei: [f64; N] = std::array::from_fn(|i| x[2 * N + i]);
        let r = gait.reference(t);
        let tau = textbook_torque(&ctl, &model.dynamics_q(&q, &qd), &q, &qd, &ei, &r);
        let d = dist.torque(t, &qd);
        let applied: [f64; N] = std::array::from_fn(|i| tau[i] + d[i]);
        let a = plant.forward_dynamics_q(&q, &qd, &applied).unwrap();
        std::array::from_fn(|i| match i / N {
            0 => qd[i],
            1 => a[i - N],
            _ => q[i - 2 * N] - r.q[i - 2 * N],
        })
    };
    let h = sim.dt_s();
    let mut x: X = std::array::from_fn(|i| if i < N { sim.state().q[i] } else { 0.0 });
    let axpy = |x: &X, k: &X, a: f64| -> X { std::array::from_fn(|i| x[i] + a * k[i]) };
    for k in 0..sim.substeps_per_step() {
        let t = k as f64 * h;
        let k1 = f(t, &x);
        let k2 = f(t + h / 2.0, &axpy(&x, &k1, h / 2.0));
        let k3 = f(t + h / 2.0, &axpy(&x, &k2, h / 2.0));
        let k4 = f(t + h, &axpy(&x, &k3, h));
        x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        sim.advance().unwrap();
    }
    for i in 0..N {
        assert_relative_eq!(sim.state().q[i], x[i], epsilon = 1e-9);
        assert_relative_eq!(sim.state().q_dot[i], x[N + i], epsilon = 1e-8);
    }
    // the mismatch matters: the heavier plant ends elsewhere than the exact one
    config.plant = Default::default();
    let exact = sim::run(&config).unwrap().samples.last().unwrap().q;
    let gap = (0..N).map(|i| (x[i] - exact[i]).abs()).fold(0.0, f64::max);
    assert!(
        gap > 1e-4,
        "mismatched plant ended only {gap} rad from the exact one"
    );
}

/// The textbook control law with the full matrices D_q, C_q, G_q (eq. 37, 44, 48): a
/// test oracle, written independently of the product's θ-space evaluation.
fn textbook_torque(
    ctl: &sim::ControllerParams,
    dyn_q: &sim::Dynamics,
    q: &[f64; N],
    q_dot: &[f64; N],
    e_int: &[f64; N],
    r: &sim::Reference,
) -> [f64; N] {
    use sim::ControllerKind::*;
    let e: [f64; N] = std::array::from_fn(|i| q[i] - r.q[i]);
    let ed: [f64; N] = std::array::from_fn(|i| q_dot[i] - r.q_dot[i]);
    let mut accel = [0.0; N];
    let mut switching = [0.0; N];
    // C multiplies q̇, or q̇_r = q̇_d − Λe for the adaptive law (Slotine-Li, at p̂ = p₀)
    let mut velocity = *q_dot;
    for i in 0..N {
        let l = ctl.lambda[i];
        let s = ed[i] + 2.0 * l * e[i] + l * l * e_int[i];
        match ctl.kind {
            Adaptive => {
                let s = ed[i] + l * e[i];
                accel[i] = r.q_ddot[i] - l * ed[i];
                velocity[i] = r.q_dot[i] - l * e[i];
                switching[i] =
                    ctl.damping[i] * s + ctl.robust_k[i] * (s / ctl.phi[i]).clamp(-1.0, 1.0);
            }
            Ctc => accel[i] = r.q_ddot[i] - ctl.kd[i] * ed[i] - ctl.kp[i] * e[i],
            SmcSign | SmcBoundaryLayer => {
                accel[i] = r.q_ddot[i] - 2.0 * l * ed[i] - l * l * e[i];
                let u = if ctl.kind == SmcSign {
                    if s > 0.0 {
                        1.0
                    } else if s < 0.0 {
                        -1.0
                    } else {
                        0.0
                    }
                } else {
                    (s / ctl.phi[i]).clamp(-1.0, 1.0)
                };
                switching[i] = ctl.k[i] * u;
            }
        }
    }
    let a = nalgebra::Vector5::from_column_slice(&accel);
    let v = nalgebra::Vector5::from_column_slice(&velocity);
    let tau = dyn_q.mass_matrix * a + dyn_q.coriolis_matrix * v + dyn_q.gravity;
    std::array::from_fn(|i| tau[i] - switching[i])
}

/// Each step's end record holds the state at the step's last instant: its error is
/// that of the step's last sample (t = (k + 1) T_c, before the relabeling), on every
/// step, under a controller that leaves an error (SMC under the disturbance).
#[test]
fn step_ends_hold_the_last_instant_of_each_step() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    assert_eq!(out.step_ends.len(), 3);
    for end in &out.step_ends {
        let last = out.samples.iter().rfind(|s| s.step == end.step).unwrap();
        assert!(
            (last.t_s - (end.step + 1) as f64).abs() < 1e-9,
            "t {}",
            last.t_s
        );
        assert_eq!(end.t_s, last.t_s);
        assert_eq!(end.error, last.error, "step {}", end.step);
        assert_eq!(end.swing_tip[0] + last.stance_x_m, last.swing_tip_world[0]);
        assert!(
            end.error.iter().any(|e| e.abs() > 1e-6),
            "a nonzero error to compare"
        );
    }
}

/// The desired posture drawn beside the walker is the posture of q_d at the current
/// time: the same angles as the sample's q_des, and its hip and swing tip are the
/// gait's Cartesian paths (the IK round trip), at every substep checked.
#[test]
fn the_desired_pose_is_the_posture_of_q_d_now() {
    let mut config = preset("case1");
    config.simulation.steps = 2;
    let model = config.model.build().unwrap();
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    let mut checked = 0;
    let mut k = 0;
    while !sim.finished() {
        if k % 37 == 0 || sim.state().substep <= 1 {
            let s = sim.sample();
            let pose = sim.desired_pose();
            assert_eq!(
                pose,
                model.pose(&coords::theta_from_q(&s.q_des)),
                "t = {}",
                s.t_s
            );
            for c in 0..2 {
                let hip = s.hip_des_world[c] - if c == 0 { s.stance_x_m } else { 0.0 };
                let tip = s.swing_tip_des_world[c] - if c == 0 { s.stance_x_m } else { 0.0 };
                assert!((pose.hip[c] - hip).abs() < 1e-9, "t = {}", s.t_s);
                assert!((pose.swing_tip[c] - tip).abs() < 1e-9, "t = {}", s.t_s);
            }
            checked += 1;
        }
        sim.advance().unwrap();
        k += 1;
    }
    // every 37th of the 2000 steps (55), and the first substeps of the two steps
    // (k = 1 and 1001; k = 0 is a 37th)
    assert_eq!(checked, 57);
}

/// A step records every joint that is at its torque limit during the step, at the
/// step's start time: a step that starts at the limit (the sample before it) has
/// that joint's last saturation at the sample's time, also where the torque leaves
/// the limit within the step.
#[test]
fn a_step_that_starts_at_a_limit_records_its_time() {
    let mut config = preset("case1");
    config.actuators.torque_limit_nm = [300.0, 200.0, f64::INFINITY, f64::INFINITY, f64::INFINITY];
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    let (mut checked, mut leaves) = (0, 0);
    while !sim.finished() {
        let before = sim.sample();
        sim.advance().unwrap();
        let after = sim.sample();
        for i in 0..N {
            if before.saturated[i] {
                let last = sim.state().last_saturation_s[i];
                assert!(
                    (last - before.t_s).abs() < 1e-12,
                    "joint {i} at t = {}: {last}",
                    before.t_s
                );
                checked += 1;
                leaves += !after.saturated[i] as usize;
            }
        }
    }
    assert!(
        checked > 10 && leaves > 0,
        "{checked} steps at a limit, {leaves} leaving it"
    );
}

/// The postures a sample carries are forward kinematics (eq. 2) of its q and q_d, on
/// the links' lengths (which a payload or a mass error leaves alone), in the stance
/// frame; the hip and swing tip recorded in the world are theirs, moved to the foot.
#[test]
fn a_samples_postures_are_the_kinematics_of_q_and_q_des() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 2;
    config.plant.payload_kg = 15.0;
    config.plant.mass_error_pct = [10.0, -5.0, 20.0, 0.0, 5.0];
    let model = config.model.build().unwrap();
    let out = sim::run(&config).unwrap();
    for s in out.samples.iter().step_by(97) {
        assert_eq!(
            s.pose,
            model.pose(&coords::theta_from_q(&s.q)),
            "t = {}",
            s.t_s
        );
        assert_eq!(s.pose_des, model.pose(&coords::theta_from_q(&s.q_des)));
        assert_eq!(s.pose.stance_foot, [0.0, 0.0]);
        assert_eq!(s.hip_world, [s.stance_x_m + s.pose.hip[0], s.pose.hip[1]]);
        assert_eq!(
            s.swing_tip_world,
            [s.stance_x_m + s.pose.swing_tip[0], s.pose.swing_tip[1]]
        );
    }
}
