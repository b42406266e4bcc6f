//! The push's laws (module doc of [`super`]).

use super::*;
use crate::impact::angular_momentum_about;
use crate::model::ModelParams;

fn model() -> BipedModel {
    ModelParams::default().build().expect("Table II builds")
}

const THETA: [f64; N] = [0.15, 0.35, -0.05, -0.3, -0.1];
const THETA_DOT: [f64; N] = [0.8, -0.4, 0.2, 1.1, -0.7];

fn hip_velocity(m: &BipedModel, theta: &[f64; N], theta_dot: &[f64; N]) -> [f64; 2] {
    let v = hip_jacobian(m, theta) * SVector::<f64, N>::from(*theta_dot);
    [v[0], v[1]]
}

/// J_h θ̇ is the derivative of the hip's position (model's pose), by central
/// differences along θ̇.
#[test]
fn the_jacobian_is_the_hips_velocity() {
    let m = model();
    let h = 1e-6;
    let at = |s: f64| {
        m.pose(&std::array::from_fn(|i| THETA[i] + s * THETA_DOT[i]))
            .hip
    };
    let (a, b) = (at(h), at(-h));
    let v = hip_velocity(&m, &THETA, &THETA_DOT);
    for axis in 0..2 {
        let numeric = (a[axis] - b[axis]) / (2.0 * h);
        assert!(
            (v[axis] - numeric).abs() < 1e-7,
            "axis {axis}: {} vs {numeric}",
            v[axis]
        );
    }
    // the torso and the swing leg do not move the hip
    let j = hip_jacobian(&m, &THETA);
    for link in 2..N {
        assert_eq!([j[(0, link)], j[(1, link)]], [0.0, 0.0]);
    }
}

/// The angular momentum about the pinned ankle changes by the impulse's moment
/// (p_h − p_a) × P, and a zero push changes nothing.
#[test]
fn the_push_adds_its_moment_to_the_angular_momentum_about_the_ankle() {
    let m = model();
    let impulse = [12.0, -5.0];
    let after = hip_push(&m, &THETA, &THETA_DOT, impulse).expect("D is positive definite");
    let h0 = angular_momentum_about(&m, &THETA, &THETA_DOT, [0.0, 0.0], [0.0, 0.0]);
    let h1 = angular_momentum_about(&m, &THETA, &after, [0.0, 0.0], [0.0, 0.0]);
    let hip = m.pose(&THETA).hip;
    let moment = hip[0] * impulse[1] - hip[1] * impulse[0];
    assert!(
        ((h1 - h0) - moment).abs() < 1e-12 * moment.abs().max(1.0),
        "ΔH {} vs (p_h × P) {moment}",
        h1 - h0
    );
    assert_eq!(
        hip_push(&m, &THETA, &THETA_DOT, [0.0, 0.0]),
        Some(THETA_DOT)
    );
}

/// The hip's velocity changes by Λ⁻¹ P (Λ⁻¹ = J D⁻¹ Jᵀ symmetric, positive definite),
/// and the kinetic energy by P · v⁻ + ½ Pᵀ Λ⁻¹ P.
#[test]
fn the_hip_velocity_and_the_energy_change_as_the_impulse_says() {
    let m = model();
    let d = m.dynamics_theta(&THETA, &[0.0; N]).mass_matrix;
    let j = hip_jacobian(&m, &THETA);
    let inv = j * d.try_inverse().expect("D is invertible") * j.transpose();
    assert!((inv[(0, 1)] - inv[(1, 0)]).abs() < 1e-12);
    assert!(inv[(0, 0)] > 0.0 && inv.determinant() > 0.0);
    for impulse in [[10.0, 0.0], [0.0, 10.0], [-7.5, 3.0]] {
        let after = hip_push(&m, &THETA, &THETA_DOT, impulse).expect("pushes");
        let (v0, v1) = (
            hip_velocity(&m, &THETA, &THETA_DOT),
            hip_velocity(&m, &THETA, &after),
        );
        let p = SVector::<f64, 2>::from(impulse);
        let dv = inv * p;
        for axis in 0..2 {
            assert!(
                (v1[axis] - v0[axis] - dv[axis]).abs() < 1e-12,
                "{impulse:?} axis {axis}"
            );
        }
        let e0 = m.kinetic_energy(&THETA, &THETA_DOT);
        let e1 = m.kinetic_energy(&THETA, &after);
        let expected = impulse[0] * v0[0] + impulse[1] * v0[1] + 0.5 * p.dot(&(inv * p));
        assert!(
            ((e1 - e0) - expected).abs() < 1e-10,
            "{impulse:?}: ΔT {} vs {expected}",
            e1 - e0
        );
    }
}

/// A state that is no longer finite has no push.
#[test]
fn a_non_finite_state_has_no_push() {
    let m = model();
    let mut theta = THETA;
    theta[1] = f64::NAN;
    assert_eq!(hip_push(&m, &theta, &THETA_DOT, [1.0, 0.0]), None);
}

fn case1() -> crate::walking::Simulation {
    let config = crate::Config::preset("case1").expect("case1");
    crate::walking::Simulation::from_config(&config).expect("case1 validates")
}

/// The running simulation's push: the angles stay, the hip's velocity jumps by
/// Λ⁻¹ P, the time does not move, and the law catches the biped again.
#[test]
fn a_push_on_the_running_biped_jumps_its_rates_and_the_law_recovers() {
    let mut sim = case1();
    for _ in 0..200 {
        sim.advance().expect("walks");
    }
    let before = sim.sample();
    let impulse = [15.0, 0.0];
    let push = sim.push_hip(impulse).expect("a push of 15 N·s is taken");
    let after = sim.sample();
    assert_eq!(after.q, before.q);
    assert_eq!(after.t_s, before.t_s);
    assert_ne!(after.q_dot, before.q_dot);
    let m = model();
    let theta = crate::coords::theta_from_q(&before.q);
    let d = m.dynamics_theta(&theta, &[0.0; N]).mass_matrix;
    let j = hip_jacobian(&m, &theta);
    let dv =
        j * d.try_inverse().expect("invertible") * j.transpose() * SVector::<f64, 2>::from(impulse);
    let v_before = hip_velocity(&m, &theta, &crate::coords::theta_from_q(&before.q_dot));
    let v_after = hip_velocity(&m, &theta, &crate::coords::theta_from_q(&after.q_dot));
    for axis in 0..2 {
        assert!((push.hip_velocity_before_mps[axis] - v_before[axis]).abs() < 1e-12);
        assert!((push.hip_velocity_after_mps[axis] - v_after[axis]).abs() < 1e-12);
        assert!((v_after[axis] - v_before[axis] - dv[axis]).abs() < 1e-9);
    }
    assert!(push.hip_velocity_after_mps[0] > push.hip_velocity_before_mps[0] + 0.1);
    assert_eq!(push.impulse_ns, impulse);
    // beside the same run unpushed: the push moves the joints away, and the law
    // brings them back within the step
    let mut calm = case1();
    for _ in 0..200 {
        calm.advance().expect("walks");
    }
    let apart = |a: &crate::Sample, b: &crate::Sample| {
        (0..N).fold(0.0f64, |m, i| m.max((a.q[i] - b.q[i]).abs()))
    };
    let mut worst: f64 = 0.0;
    for _ in 0..600 {
        sim.advance().expect("the law holds a 15 N·s push");
        calm.advance().expect("walks");
        worst = worst.max(apart(&sim.sample(), &calm.sample()));
    }
    let end = apart(&sim.sample(), &calm.sample());
    assert!(worst > 1e-3, "the push moved nothing: {worst} rad");
    assert!(end < 0.05 * worst, "not recovered: {end} of {worst} rad");
}

/// A push that is not finite, or bigger than MAX_PUSH_NS, is refused and the state is
/// as it was.
#[test]
fn a_push_out_of_range_is_refused_with_the_state_unchanged() {
    let mut sim = case1();
    sim.advance().expect("walks");
    let before = sim.sample();
    for bad in [
        [f64::NAN, 0.0],
        [0.0, f64::INFINITY],
        [crate::MAX_PUSH_NS + 1.0, 0.0],
        [150.0, 150.0],
    ] {
        let e = sim.push_hip(bad).expect_err("refused");
        assert!(e.field().starts_with("push.impulse_ns"), "{e}");
        assert_eq!(sim.sample().q_dot, before.q_dot);
    }
    assert!(
        sim.push_hip([crate::MAX_PUSH_NS, 0.0]).is_ok(),
        "the limit itself is taken"
    );
}
