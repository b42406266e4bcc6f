//! The integrator's fast path against the textbook closed loop with the full matrices.

use super::*;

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
