//! The adaptive law's torque and p̂̇ against the textbook Slotine-Li law.

use super::*;

/// At p̂ = p₀ the law's torque is the textbook Slotine-Li law with the full matrices
/// of eq. (11): τ = D_q q̈_r + C_q(q, q̇) q̇_r + G_q − K_D s − k sat(s/φ), at random
/// states; and its p̂̇ is −Γ Y_qᵀ s with Y_q = Tᵀ Y (the matrix, formed).
#[test]
fn adaptive_torque_is_the_textbook_law() {
    use gaitlab_sim::closed_loop::ClosedLoop;
    let mut rng = Stream(3);
    let model = BipedModel::paper();
    let mut c = Config::default();
    c.controller.kind = ControllerKind::Adaptive;
    c.controller.lambda = [10.0, 5.0, 8.0, 3.0, 12.0];
    c.controller.damping = [60.0, 40.0, 80.0, 30.0, 20.0];
    c.controller.robust_k = [5.0, 0.0, 2.0, 1.0, 3.0];
    c.controller.phi = [0.5; N];
    let lp = ClosedLoop::new(
        model.clone(),
        pack_plant(),
        c.controller,
        c.disturbance,
        c.plant,
        c.actuators,
    );
    let law = EstimateLaw::new(&c.controller, &model);
    let gait = c.gait.build(&model).unwrap();
    for _ in 0..50 {
        let q = rng.vec(-0.6, 0.6);
        let qd = rng.vec(-2.0, 2.0);
        let r = gait.reference(rng.next(0.0, 1.0));
        let ev = lp.evaluate(0.0, &r, &q, &qd, &[0.0; N]);
        let ctl = &c.controller;
        let e: [f64; N] = std::array::from_fn(|i| q[i] - r.q[i]);
        let ed: [f64; N] = std::array::from_fn(|i| qd[i] - r.q_dot[i]);
        let s: [f64; N] = std::array::from_fn(|i| ed[i] + ctl.lambda[i] * e[i]);
        let qr_dot: [f64; N] = std::array::from_fn(|i| r.q_dot[i] - ctl.lambda[i] * e[i]);
        let qr_ddot: [f64; N] = std::array::from_fn(|i| r.q_ddot[i] - ctl.lambda[i] * ed[i]);
        let dq = model.dynamics_q(&q, &qd);
        let full = dq.mass_matrix * Vector5::from(qr_ddot)
            + dq.coriolis_matrix * Vector5::from(qr_dot)
            + dq.gravity;
        for i in 0..N {
            let expect = full[i]
                - ctl.damping[i] * s[i]
                - ctl.robust_k[i] * (s[i] / ctl.phi[i]).clamp(-1.0, 1.0);
            assert!(
                (ev.tau[i] - expect).abs() < 1e-9 * (1.0 + expect.abs()),
                "τ{i}"
            );
        }
        assert_eq!(ev.command.sliding_surface, s);
        // Y_q = Tᵀ Y(θ, θ̇, T⁻¹ q̇_r, T⁻¹ q̈_r), formed, then −Γ Y_qᵀ s
        let theta = gaitlab_sim::coords::theta_from_q(&q);
        let (sin, cos) = (theta.map(f64::sin), theta.map(f64::cos));
        let lengths = model.links.map(|k| k.length_m);
        let y = RegressorState {
            lengths: &lengths,
            gravity_mps2: model.gravity_mps2,
            sin: &sin,
            cos: &cos,
            theta_dot: &gaitlab_sim::coords::theta_from_q(&qd),
        }
        .regressor(
            &gaitlab_sim::coords::theta_from_q(&qr_dot),
            &gaitlab_sim::coords::theta_from_q(&qr_ddot),
        );
        for m in 0..NUM_PARAMS {
            let col: [f64; N] = std::array::from_fn(|j| y[j][m]);
            let yq = gaitlab_sim::coords::tau_q_from_theta(&col);
            let expect = -law.gain[m] * (0..N).map(|j| yq[j] * s[j]).sum::<f64>();
            let got = ev.estimate_rate[m];
            assert!(
                (got - expect).abs() < 1e-9 * (1.0 + expect.abs()),
                "p̂̇{m}: {got} vs {expect}"
            );
        }
    }
}
