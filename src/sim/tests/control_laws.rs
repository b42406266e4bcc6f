//! Laws of the control side of the core (Section IV, eq. 42-50): each test states
//! what the paper's equations or Newton's laws require and checks the code against a
//! value computed independently, never against a recorded output of the code.

use gaitlab_sim::closed_loop::{ClosedLoop, control_torque};
use gaitlab_sim::controller::{ControllerKind, ControllerParams, sat, sign, sliding_surface};
use gaitlab_sim::coords;
use gaitlab_sim::params::{MAX_DISTURBANCE, MAX_GAIN};
use gaitlab_sim::{
    ActuatorParams, BipedModel, Config, DisturbanceParams, ModelParams, N, PlantParams, Reference,
};

/// |a − b| ≤ tol (1 + |b|).
fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

fn assert_all_close(what: &str, a: &[f64; N], b: &[f64; N], tol: f64) {
    for i in 0..N {
        assert!(close(a[i], b[i], tol), "{what}[{i}]: {} vs {}", a[i], b[i]);
    }
}

/// A reference that is not the gait's: every component distinct and nonzero.
fn reference() -> Reference {
    Reference {
        q: [0.1, 0.2, -0.3, 0.05, 0.4],
        q_dot: [0.5, -0.2, 0.1, 0.3, -0.4],
        q_ddot: [1.0, -2.0, 0.5, 3.0, -1.5],
        hip: [0.0; 2],
        swing_tip: [0.0; 2],
        knee_flexion: [0.0; 2],
        pose: BipedModel::paper().pose(&[0.0; N]),
    }
}

const LAMBDA: [f64; N] = [10.0, 5.0, 8.0, 3.0, 12.0];
const K: [f64; N] = [20.0, 15.0, 30.0, 5.0, 8.0];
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

fn smc(kind: ControllerKind, phi: f64) -> ControllerParams {
    ControllerParams {
        kind,
        lambda: LAMBDA,
        k: K,
        phi: [phi; N],
        ..ControllerParams::default()
    }
}

/// sgn of eq. (45), with sgn(0) = 0.
fn sgn(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x.signum() }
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

fn model() -> BipedModel {
    ModelParams::default().build().unwrap()
}

fn lp(
    controller: ControllerParams,
    plant: BipedModel,
    disturbance: DisturbanceParams,
    plant_params: PlantParams,
    actuators: ActuatorParams,
) -> ClosedLoop {
    ClosedLoop::new(
        model(),
        plant,
        controller,
        disturbance,
        plant_params,
        actuators,
    )
}

fn nominal(controller: ControllerParams) -> ClosedLoop {
    lp(
        controller,
        model(),
        DisturbanceParams::default(),
        PlantParams::default(),
        ActuatorParams::default(),
    )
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

/// Collocated partial feedback linearization: for D_q a + h with τ₀ = 0, the passive
/// ankle's acceleration solves row 0 of eq. (7), Σⱼ D_q,0j aⱼ + h₀ = 0, and the other
/// commanded accelerations are kept.
#[test]
fn passive_ankle_acceleration_zeroes_the_ankle_row() {
    let b = nalgebra::Matrix5::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 * 0.3 - 0.4);
    let d = b.transpose() * b + nalgebra::Matrix5::identity() * 2.0;
    let h = [3.0, -1.0, 0.5, 2.0, -0.7];
    let accel = [9.0, 1.5, -2.0, 0.25, 4.0];
    let a = ControllerParams::passive_ankle_accel(&d, &h, &accel);
    assert_eq!(a[1..], accel[1..]);
    let row0: f64 = (0..N).map(|j| d[(0, j)] * a[j]).sum::<f64>() + h[0];
    assert!(row0.abs() < 1e-12, "row 0 of D a + h = {row0}");
}

/// With an unactuated ankle the loop applies τ₀ = 0 and the plant's q̈ (from its own
/// forward dynamics) of the four actuated joints is the law's command; with the ankle
/// actuated every joint follows the command (eq. 37: CTC linearizes exactly).
#[test]
fn passive_ankle_loop_has_zero_ankle_torque_and_tracks_the_actuated_joints() {
    let q = [-0.2, 0.3, -0.4, -0.2, 0.3];
    let q_dot = [0.5, -1.0, 0.2, 1.5, -2.0];
    let r = reference();
    let e: [f64; N] = std::array::from_fn(|i| q[i] - r.q[i]);
    let e_dot: [f64; N] = std::array::from_fn(|i| q_dot[i] - r.q_dot[i]);
    let law = ControllerParams {
        kp: [100.0, 50.0, 400.0, 25.0, 900.0],
        kd: [20.0, 7.0, 40.0, 10.0, 60.0],
        ..ControllerParams::default()
    };
    let want: [f64; N] =
        std::array::from_fn(|i| r.q_ddot[i] - law.kd[i] * e_dot[i] - law.kp[i] * e[i]);
    let m = model();
    for actuated in [true, false] {
        let c = ControllerParams {
            ankle_actuated: actuated,
            ..law
        };
        let l = nominal(c);
        let ev = l.evaluate(0.1, &r, &q, &q_dot, &[0.0; N]);
        let qdd = m.forward_dynamics_q(&q, &q_dot, &ev.tau).unwrap();
        let from = if actuated { 0 } else { 1 };
        for i in from..N {
            assert!(
                close(qdd[i], want[i], 1e-9),
                "actuated={actuated} q̈{i}: {} vs {}",
                qdd[i],
                want[i]
            );
        }
        if actuated {
            assert!(ev.tau[0].abs() > 1.0, "the ankle works when actuated");
        } else {
            assert_eq!(ev.tau[0], 0.0);
            assert!(
                (qdd[0] - want[0]).abs() > 1e-3,
                "a passive ankle does not obey the law"
            );
            assert!(
                close(ev.command.accel[0], qdd[0], 1e-9),
                "the predicted ankle q̈"
            );
        }
        let (cmd, tau) = control_torque(
            &c,
            &m.eom_terms(&coords::theta_from_q(&q), &coords::theta_from_q(&q_dot)),
            &q,
            &q_dot,
            &[0.0; N],
            &r,
        );
        assert_eq!(tau, ev.tau);
        assert_eq!(cmd, ev.command);
        let lean = l
            .stage_accelerations(0.1, &r, &q, &q_dot, &[0.0; N])
            .unwrap()
            .0;
        assert_all_close("stage q̈", &lean, &qdd, 1e-9);
        assert_all_close("loop q̈", &l.accelerations(&ev).unwrap(), &qdd, 1e-9);
    }
}

/// Eq. (50) with the paper's Case 2 values: τ_dist,i = 10 sin(6πt) sgn(q̇ᵢ), sgn(0) = 0;
/// nothing when disabled; nothing on a deselected joint.
#[test]
fn case2_disturbance_is_eq_50() {
    let d = DisturbanceParams::paper_case2();
    assert!(d.enabled);
    assert_eq!(d.amplitude_nm, 10.0);
    assert_eq!(d.frequency_hz, 3.0);
    assert_eq!(d.joints, [true; N]);
    assert!(d.validate().is_ok());
    let q_dot = [1.0, -2.0, 0.0, 0.5, -0.0];
    for t in [1.0 / 12.0, 0.05, 0.3, 0.77] {
        let wave = 10.0 * (6.0 * std::f64::consts::PI * t).sin();
        let want = [wave, -wave, 0.0, wave, 0.0];
        assert_all_close(&format!("τ_dist({t})"), &d.torque(t, &q_dot), &want, 1e-12);
        assert!(close(d.wave(t), wave, 1e-12));
        let off = DisturbanceParams::default();
        assert!(!off.enabled);
        assert_eq!(off.torque(t, &q_dot), [0.0; N]);
        assert_eq!(off.wave(t), 0.0);
        let some = DisturbanceParams {
            joints: [false, true, true, true, false],
            ..d
        };
        assert_all_close(
            "masked",
            &some.torque(t, &q_dot),
            &[0.0, -wave, 0.0, wave, 0.0],
            1e-12,
        );
    }
    // ω = 2π f: zero at every half period of 1/6 s, peak at a quarter period
    assert!(d.wave(1.0 / 6.0).abs() < 1e-12);
    assert!(close(d.wave(1.0 / 12.0), 10.0, 1e-12));
}

/// The documented bounds: 0 ≤ A ≤ MAX_DISTURBANCE, 0 ≤ f ≤ MAX_DISTURBANCE, finite.
#[test]
fn disturbance_bounds_are_inclusive() {
    let base = DisturbanceParams::paper_case2();
    let with = |a: f64, f: f64| {
        let mut d = base;
        d.amplitude_nm = a;
        d.frequency_hz = f;
        d
    };
    for ok in [0.0, 1e-300, 10.0, MAX_DISTURBANCE] {
        assert!(with(ok, 3.0).validate().is_ok(), "A = {ok}");
        assert!(with(10.0, ok).validate().is_ok(), "f = {ok}");
    }
    for bad in [
        -1e-300,
        -1.0,
        MAX_DISTURBANCE.next_up(),
        f64::NAN,
        f64::INFINITY,
    ] {
        let e = with(bad, 3.0).validate().unwrap_err();
        assert_eq!(e.field, "disturbance.amplitude_nm", "A = {bad}");
        let e = with(10.0, bad).validate().unwrap_err();
        assert_eq!(e.field, "disturbance.frequency_hz", "f = {bad}");
    }
}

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
                    e.field,
                    format!("controller.{name}[{i}]"),
                    "{name}[{i}] = {bad}"
                );
            }
        }
    }
}

/// A disturbance set after construction acts exactly as eq. (50) says, and moves the
/// plant by D_q⁻¹ τ_dist (eq. 7): D_q (q̈_with − q̈_without) = τ_dist. Setting it again
/// (a different amplitude at the same instant) takes effect at once.
#[test]
fn a_disturbance_set_later_acts_by_its_torque() {
    let q = [-0.2, 0.3, -0.4, -0.2, 0.3];
    let q_dot = [0.5, -1.0, 0.0, 1.5, -2.0];
    let r = reference();
    let t = 0.37;
    for kind in ControllerKind::ALL {
        let c = ControllerParams {
            kind,
            ..ControllerParams::default()
        };
        let mut l = nominal(c);
        let ev0 = l.evaluate(t, &r, &q, &q_dot, &[0.0; N]);
        assert_eq!(ev0.disturbance, [0.0; N]);
        let a0 = l.accelerations(&ev0).unwrap();
        let s0 = l
            .stage_accelerations(t, &r, &q, &q_dot, &[0.0; N])
            .unwrap()
            .0;
        let d_q = model().dynamics_q(&q, &q_dot).mass_matrix;
        for amplitude in [10.0, 4.0] {
            let dist = DisturbanceParams {
                amplitude_nm: amplitude,
                ..DisturbanceParams::paper_case2()
            };
            l.set_disturbance(dist);
            assert_eq!(*l.disturbance(), dist);
            let ev = l.evaluate(t, &r, &q, &q_dot, &[0.0; N]);
            let wave = amplitude * (6.0 * std::f64::consts::PI * t).sin();
            let want: [f64; N] = std::array::from_fn(|i| wave * sgn(q_dot[i]));
            assert_all_close("τ_dist", &ev.disturbance, &want, 1e-12);
            assert_eq!(
                ev.tau, ev0.tau,
                "the controller does not see the disturbance"
            );
            for (what, a, base) in [
                ("evaluate", l.accelerations(&ev).unwrap(), a0),
                (
                    "stage",
                    l.stage_accelerations(t, &r, &q, &q_dot, &[0.0; N])
                        .unwrap()
                        .0,
                    s0,
                ),
            ] {
                let dqdd = nalgebra::Vector5::from_fn(|i, _| a[i] - base[i]);
                let tau = d_q * dqdd;
                for i in 0..N {
                    assert!(
                        (tau[i] - want[i]).abs() < 1e-8 * (1.0 + amplitude),
                        "{kind:?} {what} A={amplitude}: D_q Δq̈ [{i}] = {} vs {}",
                        tau[i],
                        want[i]
                    );
                }
            }
        }
    }
}

fn payload_plant() -> PlantParams {
    PlantParams {
        payload_kg: 8.0,
        payload_height_m: 0.6,
        ..PlantParams::default()
    }
}

/// Whatever the loop's shortcuts, the plant moves by its own equations of motion
/// (eq. 7): q̈ = D_q,plant⁻¹(τ + τ_dist + τ_f − C_q q̇ − G_q), with the applied τ the
/// law's clamped to ±limit, friction −b q̇ − c sgn q̇; and the loop's energy is the
/// plant's K + P. A plant that is not the controller's model (other links, other
/// gravity) is never taken for it.
#[test]
fn the_plant_obeys_its_own_equations_of_motion() {
    let q = [-0.2, 0.3, -0.4, -0.2, 0.3];
    let q_dot = [0.5, -1.0, 0.0, 1.5, -2.0];
    let r = reference();
    let t = 0.37;
    let e_int = [0.01, -0.02, 0.0, 0.03, 0.01];
    let mp = ModelParams::default();
    let heavier = payload_plant().build(&mp).unwrap();
    let moon = ModelParams {
        gravity_mps2: 1.62,
        ..mp
    }
    .build()
    .unwrap();
    let friction = PlantParams {
        viscous_friction_nms: [0.3, 0.0, 1.0, 0.2, 0.5],
        coulomb_friction_nm: [1.0, 2.0, 0.5, 0.0, 1.5],
        ..PlantParams::default()
    };
    let limits = ActuatorParams {
        torque_limit_nm: [30.0, f64::INFINITY, 5.0, 10.0, 2.0],
    };
    let free = ActuatorParams::default();
    let on = DisturbanceParams::paper_case2();
    let off = DisturbanceParams::default();
    let cases: [(
        &str,
        BipedModel,
        PlantParams,
        ActuatorParams,
        DisturbanceParams,
        bool,
    ); 6] = [
        ("nominal", model(), PlantParams::default(), free, off, true),
        ("payload", heavier, payload_plant(), free, on, false),
        ("gravity", moon, PlantParams::default(), free, on, false),
        ("friction", model(), friction, free, on, true),
        ("limits", model(), friction, limits, on, true),
        (
            "payload limits",
            payload_plant().build(&mp).unwrap(),
            payload_plant(),
            limits,
            off,
            false,
        ),
    ];
    for kind in ControllerKind::ALL {
        for actuated in [true, false] {
            let c = ControllerParams {
                kind,
                ankle_actuated: actuated,
                ..ControllerParams::default()
            };
            let unlimited = nominal(c).evaluate(t, &r, &q, &q_dot, &e_int).tau;
            for (name, plant, pp, act, dist, same) in cases.clone() {
                let l = lp(c, plant.clone(), dist, pp, act);
                assert_eq!(l.plant_is_model(), same, "{name}");
                let ev = l.evaluate(t, &r, &q, &q_dot, &e_int);
                let what = format!("{kind:?} actuated={actuated} {name}");
                // the applied torque: the law's, clamped
                for i in 0..N {
                    let lim = act.torque_limit_nm[i];
                    assert_eq!(ev.tau[i], unlimited[i].clamp(-lim, lim), "{what} τ{i}");
                    assert_eq!(ev.saturated[i], unlimited[i].abs() > lim, "{what} sat{i}");
                }
                let fric: [f64; N] = std::array::from_fn(|i| {
                    -pp.viscous_friction_nms[i] * q_dot[i]
                        - pp.coulomb_friction_nm[i] * sgn(q_dot[i])
                });
                assert_all_close(&format!("{what} friction"), &ev.friction, &fric, 1e-14);
                let applied: [f64; N] =
                    std::array::from_fn(|i| ev.tau[i] + ev.disturbance[i] + ev.friction[i]);
                let want = plant.forward_dynamics_q(&q, &q_dot, &applied).unwrap();
                assert_all_close(
                    &format!("{what} q̈"),
                    &l.accelerations(&ev).unwrap(),
                    &want,
                    1e-9,
                );
                let (stage, sat) = l.stage_accelerations(t, &r, &q, &q_dot, &e_int).unwrap();
                assert_all_close(&format!("{what} stage q̈"), &stage, &want, 1e-9);
                assert_eq!(sat, ev.saturated, "{what}");
                let energy = plant.total_energy_q(&q, &q_dot);
                assert!(close(l.energy(&ev), energy, 1e-12), "{what} energy");
            }
        }
    }
}

/// Replacing the models re-decides whether the plant is the controller's model.
#[test]
fn set_models_rechecks_the_plant() {
    let mut l = nominal(ControllerParams::default());
    assert!(l.plant_is_model());
    let heavier = payload_plant().build(&ModelParams::default()).unwrap();
    l.set_models(model(), heavier.clone());
    assert!(!l.plant_is_model());
    let q = [-0.2, 0.3, -0.4, -0.2, 0.3];
    let q_dot = [0.5, -1.0, 0.2, 1.5, -2.0];
    let ev = l.evaluate(0.0, &reference(), &q, &q_dot, &[0.0; N]);
    let want = heavier.forward_dynamics_q(&q, &q_dot, &ev.tau).unwrap();
    assert_all_close("q̈", &l.accelerations(&ev).unwrap(), &want, 1e-9);
    l.set_models(heavier.clone(), heavier);
    assert!(l.plant_is_model());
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
        sim.set_controller(bad).unwrap_err().field,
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
    assert_eq!(e.field, "simulation.steps");
    let e = gaitlab_sim::run(&config).unwrap_err();
    assert_eq!(e.field, "simulation.steps");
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
        assert_eq!(e.field, "simulation.steps");
        assert!(
            e.message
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
