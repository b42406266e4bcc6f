//! The passive ankle: collocated partial feedback linearization and zero ankle torque.

use super::*;
use gaitlab_sim::closed_loop::StageInput;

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
            .stage_accelerations(&StageInput {
                t_s: 0.1,
                r: &r,
                q: &q,
                q_dot: &q_dot,
                e_int: &[0.0; N],
                estimate: &l.initial_estimate(),
            })
            .unwrap()
            .0;
        assert_all_close("stage q̈", &lean, &qdd, 1e-9);
        assert_all_close("loop q̈", &l.accelerations(&ev).unwrap(), &qdd, 1e-9);
    }
}
