//! The disturbance of eq. (50): its torque, its bounds, and one set during a run.

use super::*;
use gaitlab_sim::closed_loop::StageInput;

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
        assert_eq!(e.field(), "disturbance.amplitude_nm", "A = {bad}");
        let e = with(10.0, bad).validate().unwrap_err();
        assert_eq!(e.field(), "disturbance.frequency_hz", "f = {bad}");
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
            .stage_accelerations(&StageInput {
                t_s: t,
                r: &r,
                q: &q,
                q_dot: &q_dot,
                e_int: &[0.0; N],
                estimate: &l.initial_estimate(),
            })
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
                    l.stage_accelerations(&StageInput {
                        t_s: t,
                        r: &r,
                        q: &q,
                        q_dot: &q_dot,
                        e_int: &[0.0; N],
                        estimate: &l.initial_estimate(),
                    })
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
