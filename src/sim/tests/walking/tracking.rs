//! Tracking: CTC's error law, SMC against CTC, the disturbance, divergence, a passive ankle.

use super::*;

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
