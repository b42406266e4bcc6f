//! Gain bounds, a new law at once, recorded runs' size, torque limits, each law's own gains.

use super::*;

/// The documented gain bounds: K_p, K_d, λ, k ≥ 0 and φ > 0, all finite and at most
/// MAX_GAIN; an error names the first offending field and joint.
#[test]
fn controller_gain_bounds() {
    let d = ControllerParams::default();
    // the paper's values (eq. 49 and Section V-B)
    assert_eq!(d.kp, [100.0; N]);
    assert_eq!(d.kd, [20.0; N]);
    assert_eq!(d.lambda, [10.0; N]);
    assert_eq!(d.k, [20.0; N]);
    assert_eq!(d.phi, [1.0; N]);
    assert!(d.ankle_actuated);
    assert!(d.validate().is_ok());
    type Field = fn(&mut ControllerParams) -> &mut [f64; N];
    let fields: [(&str, Field, bool); 5] = [
        ("kp", |c| &mut c.kp, false),
        ("kd", |c| &mut c.kd, false),
        ("lambda", |c| &mut c.lambda, false),
        ("k", |c| &mut c.k, false),
        ("phi", |c| &mut c.phi, true),
    ];
    for (name, field, strict) in fields {
        for i in [0, 3, 4] {
            let at = |v: f64| {
                let mut c = d;
                field(&mut c)[i] = v;
                c.validate()
            };
            for ok in [1e-300, 1.0, MAX_GAIN] {
                assert!(at(ok).is_ok(), "{name}[{i}] = {ok}");
            }
            assert_eq!(at(0.0).is_ok(), !strict, "{name}[{i}] = 0");
            for bad in [-1e-300, -1.0, MAX_GAIN.next_up(), f64::NAN, f64::INFINITY] {
                let e = at(bad).unwrap_err();
                assert_eq!(
                    e.field(),
                    format!("controller.{name}[{i}]"),
                    "{name}[{i}] = {bad}"
                );
            }
        }
    }
}

/// A new control law acts at once: the torque at the current state is the one a run
/// started with that law computes at the same state; an invalid law is refused and the
/// old one kept.
#[test]
fn set_controller_acts_at_once() {
    let mut config = Config::preset("case1").unwrap();
    config.simulation.initial_q_deg[1] += 3.0; // off the reference, so the gains matter
    config.simulation.initial_q_dot_radps[2] = 0.4;
    let mut sim = gaitlab_sim::Simulation::from_config(&config).unwrap();
    let stiffer = ControllerParams {
        kp: [400.0; N],
        kd: [40.0; N],
        ..config.controller
    };
    sim.set_controller(stiffer).unwrap();
    assert_eq!(*sim.controller(), stiffer);
    config.controller = stiffer;
    let fresh = gaitlab_sim::Simulation::from_config(&config).unwrap();
    assert_eq!(sim.sample().tau, fresh.sample().tau);
    let before = sim.sample().tau;
    let bad = ControllerParams {
        phi: [0.0; N],
        ..stiffer
    };
    assert_eq!(
        sim.set_controller(bad).unwrap_err().field(),
        "controller.phi[0]"
    );
    assert_eq!(*sim.controller(), stiffer);
    assert_eq!(sim.sample().tau, before);
}

/// A run kept in memory holds steps × T_c/dt samples; more than MAX_RECORDED_SAMPLES is
/// refused before anything runs (here a run that would stop at once as diverged).
#[test]
fn recorded_runs_are_bounded_by_their_sample_count() {
    let mut config = Config::preset("case1").unwrap();
    config.simulation.max_joint_speed_radps = 1e-3;
    let per_step = 1000; // T_c = 1 s, dt = 1 ms
    assert_eq!(
        config.gait.step_period_s / config.simulation.dt_s,
        per_step as f64
    );
    config.simulation.steps = gaitlab_sim::run::MAX_RECORDED_SAMPLES / per_step + 1;
    assert!(config.validate().is_ok());
    let e = gaitlab_sim::compare::run_in_lock_step(&[config.clone(), config.clone()]).unwrap_err();
    assert_eq!(e.field(), "simulation.steps");
    let e = gaitlab_sim::run(&config).unwrap_err();
    assert_eq!(e.field(), "simulation.steps");
    // the same short-lived run, one step long, runs (and stops as diverged)
    config.simulation.steps = 1;
    let out = gaitlab_sim::compare::run_in_lock_step(&[config.clone()]).unwrap();
    assert!(out[0].error.is_some());
}

/// The limit is inclusive: a run of exactly `MAX_RECORDED_SAMPLES` samples (one step of
/// one integrator step each, plus t = 0) is kept, alone and side by side; one more
/// sample is refused. The count is the run's own: `recorded_samples` equals the
/// number of samples a short run keeps.
#[test]
fn recorded_runs_may_hold_exactly_the_limit() {
    use gaitlab_sim::run::{MAX_RECORDED_SAMPLES, recorded_samples};
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 2;
    config.simulation.dt_s = 0.01;
    let valid = config.validated().unwrap();
    let out = gaitlab_sim::run(&config).unwrap();
    assert!(out.error.is_none());
    assert_eq!(out.samples.len(), 201);
    assert_eq!(recorded_samples(&valid), out.samples.len());

    // dt = T_c: one integrator step per walking step; the run stops at once as diverged
    config.simulation.dt_s = config.gait.step_period_s;
    config.simulation.max_joint_speed_radps = 1e-3;
    config.simulation.steps = MAX_RECORDED_SAMPLES - 1;
    assert_eq!(
        recorded_samples(&config.validated().unwrap()),
        MAX_RECORDED_SAMPLES
    );
    assert!(gaitlab_sim::run(&config).unwrap().error.is_some());
    assert!(
        gaitlab_sim::compare::run_in_lock_step(&[config.clone()]).unwrap()[0]
            .error
            .is_some()
    );
    config.simulation.steps = MAX_RECORDED_SAMPLES;
    for e in [
        gaitlab_sim::run(&config).unwrap_err(),
        gaitlab_sim::compare::run_in_lock_step(&[config]).unwrap_err(),
    ] {
        assert_eq!(e.field(), "simulation.steps");
        assert!(
            e.message()
                .starts_with(&format!("{} samples", MAX_RECORDED_SAMPLES + 1)),
            "{e}"
        );
    }
}

/// The actuator limit clamps beyond it and only beyond it: a torque exactly at ±limit
/// passes unchanged and is not counted as saturated.
#[test]
fn torque_limits_clamp_only_beyond_the_limit() {
    let a = ActuatorParams {
        torque_limit_nm: [50.0; N],
        ..ActuatorParams::default()
    };
    let mut tau = [50.0, -50.0, 49.9, -50.1, 80.0];
    let saturated = a.apply(&mut tau);
    assert_eq!(saturated, [false, false, false, true, true]);
    assert_eq!(tau, [50.0, -50.0, 49.9, -50.0, 50.0]);
}

/// Each law reads the gains it names and no other: on case 2 (the disturbance of
/// eq. 50 keeps the errors away from 0), scaling a gain it reads changes the torques
/// of one step, and scaling any other leaves every torque and angle bit for bit as it
/// was.
#[test]
fn each_law_reads_its_own_gains_and_no_other() {
    let all = [
        "kp",
        "kd",
        "lambda",
        "k",
        "phi",
        "damping",
        "adaptation_gain",
        "robust_k",
    ];
    let mut checked = 0;
    for kind in ControllerKind::ALL {
        let mut base = Config::preset("case2-smc").unwrap();
        base.controller.kind = kind;
        // the adaptive law's robust term is off by default: on, so that φ counts
        base.controller.robust_k = [5.0; N];
        base.simulation.steps = 1;
        let reference = gaitlab_sim::run(&base).unwrap().samples;
        for gain in all {
            let mut c = base.clone();
            let g = &mut c.controller;
            let field: &mut [f64] = match gain {
                "kp" => &mut g.kp,
                "kd" => &mut g.kd,
                "lambda" => &mut g.lambda,
                "k" => &mut g.k,
                "damping" => &mut g.damping,
                "adaptation_gain" => &mut g.adaptation_gain,
                "robust_k" => &mut g.robust_k,
                _ => &mut g.phi,
            };
            field.iter_mut().for_each(|v| *v *= 1.5);
            let run = gaitlab_sim::run(&c).unwrap().samples;
            assert_eq!(run.len(), reference.len());
            let same = run
                .iter()
                .zip(&reference)
                .all(|(a, b)| a.tau == b.tau && a.q == b.q);
            let read = kind.gains().contains(&gain);
            assert_eq!(same, !read, "{} and {gain}", kind.label());
            checked += 1;
        }
    }
    assert_eq!(checked, 32);
}
