//! Energy conservation under RK4, and the same motion in θ and in q.

use super::*;

type State = [f64; 2 * N];

/// One step of the product's RK4 ([`Integrator::Rk4`], its tableau as data) on a
/// (position, velocity) system; the integrator's third block (∫e) stays zero.
fn rk4(f: &dyn Fn(&State) -> State, x: &State, h: f64) -> State {
    use gaitlab_sim::integrator::{STATE_LEN, StateVector};
    let widen =
        |x: &State| -> StateVector { std::array::from_fn(|i| if i < 2 * N { x[i] } else { 0.0 }) };
    let g = |x: &StateVector| -> StateVector { widen(&f(&std::array::from_fn(|i| x[i]))) };
    let x0 = widen(x);
    let k1 = g(&x0);
    let x1 = Integrator::Rk4
        .step(&x0, &k1, h, |_, x| -> Result<StateVector, ()> { Ok(g(x)) })
        .unwrap();
    assert!(x1[2 * N..STATE_LEN].iter().all(|&v| v == 0.0));
    std::array::from_fn(|i| x1[i])
}

fn passive_theta(model: &BipedModel) -> impl Fn(&State) -> State + '_ {
    move |x: &State| {
        let th: [f64; N] = std::array::from_fn(|i| x[i]);
        let w: [f64; N] = std::array::from_fn(|i| x[N + i]);
        let a = model.forward_dynamics_theta(&th, &w, &[0.0; N]).unwrap();
        std::array::from_fn(|i| if i < N { w[i] } else { a[i - N] })
    }
}

fn max_energy_drift(model: &BipedModel, x0: State, h: f64, t_end: f64) -> f64 {
    let f = passive_theta(model);
    let energy = |x: &State| {
        model.total_energy_theta(
            &std::array::from_fn(|i| x[i]),
            &std::array::from_fn(|i| x[N + i]),
        )
    };
    let e0 = energy(&x0);
    let mut x = x0;
    let mut drift = 0.0f64;
    for _ in 0..(t_end / h).round() as usize {
        x = rk4(&f, &x, h);
        drift = drift.max((energy(&x) - e0).abs());
    }
    drift
}

/// Zero torque: K + P is conserved by RK4 to within 1e-7 J over 0.5 s at dt = 1 ms
/// (measured 4.8e-8 J, about 1e-10 of the 639 J), and halving dt shrinks the drift
/// about 16× (RK4 is fourth order; measured 15.7).
#[test]
fn passive_motion_conserves_energy_with_fourth_order_drift() {
    let model = BipedModel::paper();
    let x0: State = [0.1, -0.2, 0.05, 0.3, -0.4, 0.5, -1.0, 0.2, 1.5, -2.0];
    let fine = max_energy_drift(&model, x0, 1e-3, 0.5);
    assert!(fine < 1e-7, "drift {fine} J at dt = 1 ms");
    let half = max_energy_drift(&model, x0, 5e-4, 0.5);
    let ratio = fine / half;
    println!("energy drift over 0.5 s: dt=1ms {fine:e} J, dt=0.5ms {half:e} J, ratio {ratio:.1}");
    assert!(
        (12.0..20.0).contains(&ratio),
        "drift ratio {ratio} is not about 16"
    );
}

/// Simulating in θ and in q gives the same motion (same torques, mapped by eq. 10).
#[test]
fn simulating_in_theta_or_q_gives_the_same_motion() {
    let model = BipedModel::paper();
    let tau_q = [5.0, -3.0, 2.0, 1.0, -0.5];
    let tau_theta = coords::tau_theta_from_q(&tau_q);
    let f_theta = |x: &State| -> State {
        let th: [f64; N] = std::array::from_fn(|i| x[i]);
        let w: [f64; N] = std::array::from_fn(|i| x[N + i]);
        let a = model.forward_dynamics_theta(&th, &w, &tau_theta).unwrap();
        std::array::from_fn(|i| if i < N { w[i] } else { a[i - N] })
    };
    let f_q = |x: &State| -> State {
        let q: [f64; N] = std::array::from_fn(|i| x[i]);
        let qd: [f64; N] = std::array::from_fn(|i| x[N + i]);
        let a = model.forward_dynamics_q(&q, &qd, &tau_q).unwrap();
        std::array::from_fn(|i| if i < N { qd[i] } else { a[i - N] })
    };
    let th0 = [-0.17, -0.43, 0.0, -0.2, -0.5];
    let w0 = [0.3, -0.2, 0.1, 0.5, -0.4];
    let mut xt: State = std::array::from_fn(|i| if i < N { th0[i] } else { w0[i - N] });
    let (q0, qd0) = (coords::q_from_theta(&th0), coords::q_from_theta(&w0));
    let mut xq: State = std::array::from_fn(|i| if i < N { q0[i] } else { qd0[i - N] });
    for _ in 0..500 {
        xt = rk4(&f_theta, &xt, 1e-3);
        xq = rk4(&f_q, &xq, 1e-3);
    }
    let th_from_q = coords::theta_from_q(&std::array::from_fn(|i| xq[i]));
    for i in 0..N {
        assert_relative_eq!(xt[i], th_from_q[i], epsilon = 1e-9);
    }
}
