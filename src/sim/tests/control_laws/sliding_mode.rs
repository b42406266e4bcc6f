//! The sliding-mode laws: sgn and sat, the surface, the switching term, the accelerations.

use super::*;

const E: [f64; N] = [0.02, -0.03, 0.01, 0.04, -0.015];
const E_INT: [f64; N] = [0.001, -0.002, 0.0005, 0.003, -0.001];
/// The sliding surface values the state below is built to have.
const S: [f64; N] = [0.3, -0.8, 1.5, -3.0, 0.1];

/// A state (q, q̇, ∫e) whose sliding surface is exactly [`S`]: from eq. (42),
/// s = ė + 2λe + λ²∫e, so ė = s − 2λe − λ²∫e.
fn state_with_surface() -> ([f64; N], [f64; N], [f64; N]) {
    let r = reference();
    let e_dot: [f64; N] =
        std::array::from_fn(|i| S[i] - 2.0 * LAMBDA[i] * E[i] - LAMBDA[i] * LAMBDA[i] * E_INT[i]);
    let q = std::array::from_fn(|i| r.q[i] + E[i]);
    let q_dot = std::array::from_fn(|i| r.q_dot[i] + e_dot[i]);
    (q, q_dot, E_INT)
}

/// sat of eq. (48), from its definition (with the |x| ≤ 1 the text means).
fn sat_by_definition(x: f64) -> f64 {
    if x.abs() <= 1.0 { x } else { x.signum() }
}

/// sgn(0) = 0, sgn is odd and ±1 elsewhere (eq. 45, 50); sat is the identity on
/// [−1, 1] and sgn outside (eq. 48).
#[test]
fn sign_is_zero_at_zero_and_sat_is_identity_inside_the_unit_band() {
    assert_eq!(sign(0.0), 0.0);
    assert_eq!(sign(-0.0), 0.0);
    for x in [1e-300, 0.3, 1.0, 7.0, f64::INFINITY] {
        assert_eq!(sign(x), 1.0);
        assert_eq!(sign(-x), -1.0);
    }
    for x in [0.0, 0.25, -0.7, 1.0, -1.0, 1.5, -4.0, 1e9] {
        assert_eq!(sat(x), sat_by_definition(x), "sat({x})");
    }
}

/// Eq. (42): s = ė + 2λe + λ²∫e for the command's surface, whatever the law but the
/// adaptive one, whose s is Slotine and Li's ė + Λe.
#[test]
fn sliding_surface_is_eq_42() {
    let (q, q_dot, e_int) = state_with_surface();
    let r = reference();
    let e: [f64; N] = std::array::from_fn(|i| q[i] - r.q[i]);
    let e_dot: [f64; N] = std::array::from_fn(|i| q_dot[i] - r.q_dot[i]);
    assert_all_close(
        "s",
        &sliding_surface(&LAMBDA, &e, &e_dot, &e_int),
        &S,
        1e-12,
    );
    for kind in ControllerKind::ALL {
        let cmd = smc(kind, 1.0).command(&q, &q_dot, &e_int, &r);
        if kind == ControllerKind::Adaptive {
            let s: [f64; N] = std::array::from_fn(|i| e_dot[i] + LAMBDA[i] * e[i]);
            assert_all_close("adaptive s", &cmd.sliding_surface, &s, 1e-12);
        } else {
            assert_all_close("command s", &cmd.sliding_surface, &S, 1e-12);
        }
    }
}

/// Eq. (48): the boundary-layer law's switching term is k·sat(s/φ), for layers thinner
/// (φ = 0.5) and thicker (φ = 2) than the paper's, and a per-joint φ; eq. (45): the
/// sign law's is k·sgn(s), whatever φ.
#[test]
fn switching_term_is_k_sat_s_over_phi() {
    let (q, q_dot, e_int) = state_with_surface();
    let r = reference();
    for phi in [0.5, 2.0] {
        let cmd = smc(ControllerKind::SmcBoundaryLayer, phi).command(&q, &q_dot, &e_int, &r);
        let want: [f64; N] = std::array::from_fn(|i| K[i] * sat_by_definition(S[i] / phi));
        assert_all_close(&format!("k sat(s/{phi})"), &cmd.switching, &want, 1e-11);
    }
    let phis = [0.5, 2.0, 3.0, 0.25, 0.05];
    let mut c = smc(ControllerKind::SmcBoundaryLayer, 1.0);
    c.phi = phis;
    let cmd = c.command(&q, &q_dot, &e_int, &r);
    let want: [f64; N] = std::array::from_fn(|i| K[i] * sat_by_definition(S[i] / phis[i]));
    assert_all_close("k sat(s/φᵢ)", &cmd.switching, &want, 1e-11);
    for phi in [0.5, 2.0] {
        let cmd = smc(ControllerKind::SmcSign, phi).command(&q, &q_dot, &e_int, &r);
        let want: [f64; N] = std::array::from_fn(|i| K[i] * S[i].signum());
        assert_eq!(cmd.switching, want);
    }
}

/// Eq. (44) and (37): the commanded accelerations are q̈_d − 2λė − λ²e (SMC) and
/// q̈_d − K_d ė − K_p e (CTC, with e = q − q_d), and CTC has no switching term.
#[test]
fn commanded_accelerations_are_eq_44_and_eq_37() {
    let (q, q_dot, e_int) = state_with_surface();
    let r = reference();
    let e: [f64; N] = std::array::from_fn(|i| q[i] - r.q[i]);
    let e_dot: [f64; N] = std::array::from_fn(|i| q_dot[i] - r.q_dot[i]);
    for kind in [ControllerKind::SmcSign, ControllerKind::SmcBoundaryLayer] {
        let cmd = smc(kind, 1.0).command(&q, &q_dot, &e_int, &r);
        let want: [f64; N] = std::array::from_fn(|i| {
            r.q_ddot[i] - 2.0 * LAMBDA[i] * e_dot[i] - LAMBDA[i] * LAMBDA[i] * e[i]
        });
        assert_all_close("SMC accel", &cmd.accel, &want, 1e-12);
    }
    let ctc = ControllerParams {
        kp: [100.0, 50.0, 400.0, 25.0, 900.0],
        kd: [20.0, 7.0, 40.0, 10.0, 60.0],
        ..ControllerParams::default()
    };
    let cmd = ctc.command(&q, &q_dot, &e_int, &r);
    let want: [f64; N] =
        std::array::from_fn(|i| r.q_ddot[i] - ctc.kd[i] * e_dot[i] - ctc.kp[i] * e[i]);
    assert_all_close("CTC accel", &cmd.accel, &want, 1e-12);
    assert_eq!(cmd.switching, [0.0; N]);
}

/// Eq. (48) in the torque: τ = τ_eq − k sat(s/φ), so the torque of the loop minus the
/// torque of the same law with k = 0 is −k sat(s/φ), at φ = 0.5 and φ = 2.
#[test]
fn applied_torque_differs_from_the_equivalent_control_by_minus_k_sat() {
    let (q, q_dot, e_int) = state_with_surface();
    let r = reference();
    for phi in [0.5, 2.0] {
        let c = smc(ControllerKind::SmcBoundaryLayer, phi);
        let eq = ControllerParams { k: [0.0; N], ..c };
        let tau = nominal(c).evaluate(0.0, &r, &q, &q_dot, &e_int).tau;
        let tau_eq = nominal(eq).evaluate(0.0, &r, &q, &q_dot, &e_int).tau;
        let got: [f64; N] = std::array::from_fn(|i| tau[i] - tau_eq[i]);
        let want: [f64; N] = std::array::from_fn(|i| -K[i] * sat_by_definition(S[i] / phi));
        assert_all_close(&format!("τ − τ_eq at φ = {phi}"), &got, &want, 1e-9);
    }
}

/// Eq. (47)-(48): inside the boundary layer the switching term is a finite gain k/φ on
/// s, so the disturbance of eq. (50) keeps |s| of order φ·A/k: the tracking error band
/// after the first step grows with φ.
#[test]
fn tracking_error_band_grows_with_the_boundary_layer() {
    let rms_after_first_step = |phi: f64| {
        let mut config = Config::preset("case2-smc").unwrap();
        config.simulation.steps = 2;
        config.controller.phi = [phi; N];
        let out = gaitlab_sim::run(&config).unwrap();
        assert_eq!(out.error, None);
        let later: Vec<_> = out.samples.iter().filter(|s| s.step == 1).collect();
        assert!(later.len() > 900);
        let sum: f64 = later
            .iter()
            .map(|s| s.error.iter().map(|e| e * e).sum::<f64>())
            .sum();
        (sum / later.len() as f64).sqrt()
    };
    let errs = [0.25, 1.0, 4.0].map(rms_after_first_step);
    assert!(
        errs[0] < errs[1] && errs[1] < errs[2],
        "RMS error for φ = 0.25, 1, 4: {errs:?}"
    );
}
