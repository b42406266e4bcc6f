//! The sampled controller against an independent simulation of its semantics, written
//! here from the words alone: a plain RK4 on (q, q̇, τ_a), the commands kept by
//! their index k, the one acting over integrator step n found by formula, the rates
//! differenced and filtered by hand, and the relabeling of eq. (13) applied to all of
//! it. Only the law (the one seam, `control_torque`) and the model's D, C θ̇ + G are
//! shared.

use gaitlab_sim::closed_loop::control_torque;
use gaitlab_sim::coords::{q_from_theta, relabel, tau_theta_from_q, theta_from_q};
use gaitlab_sim::{Config, VelocityEstimate};
use nalgebra::Vector5;

use super::{preset, trajectory};

const N: usize = 5;

/// The independent run: q after every integrator step.
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
fn independent(config: &Config) -> Vec<[f64; N]> {
    let valid = config.validated().unwrap();
    let model = valid.model().clone();
    let gait = valid.gait().clone();
    let dt = valid.dt_s();
    let substeps = valid.substeps_per_step();
    let c = config.controller;
    let period = 1.0 / c.rate_hz;
    let m = (period / dt).round() as usize;
    let d = (c.delay_s / dt).round() as usize;
    let sensors = config.sensors;
    let delta = if sensors.encoder_counts_per_rev > 0 {
        2.0 * std::f64::consts::PI / sensors.encoder_counts_per_rev as f64
    } else {
        0.0
    };
    let alpha = if sensors.velocity_cutoff_hz > 0.0 {
        1.0 - (-2.0 * std::f64::consts::PI * sensors.velocity_cutoff_hz * period).exp()
    } else {
        1.0
    };
    let lag = 2.0 * std::f64::consts::PI * config.actuators.bandwidth_hz;
    let limit = config.actuators.torque_limit_nm;
    let disturbance = config.disturbance;
    let relabel_tau = |t: [f64; N]| [0.0, t[4], -t[3], -t[2], t[1]];

    let mut q: [f64; N] = config.simulation.initial_q_deg.map(f64::to_radians);
    let mut qd: [f64; N] = config.simulation.initial_q_dot_radps;
    let mut e_int = [0.0; N];
    let mut commands: Vec<[f64; N]> = Vec::new();
    let mut previous = [0.0; N];
    let mut filtered = [0.0; N];
    let mut tau_a = [0.0; N];
    let mut step_start = 0.0;
    let mut out = vec![q];
    let mut n = 0usize;
    for _step in 0..config.simulation.steps {
        for sub in 0..substeps {
            let local = sub as f64 * dt;
            if n.is_multiple_of(m) {
                let k = n / m;
                let r = gait.reference(local);
                let q_m: [f64; N] = std::array::from_fn(|j| {
                    if delta > 0.0 {
                        (q[j] / delta).round() * delta
                    } else {
                        q[j]
                    }
                });
                let y: [f64; N] = match sensors.velocity {
                    VelocityEstimate::Exact => qd,
                    VelocityEstimate::Difference if k == 0 => qd,
                    VelocityEstimate::Difference => std::array::from_fn(|j| {
                        let rate = (q_m[j] - previous[j]) / period;
                        filtered[j] + alpha * (rate - filtered[j])
                    }),
                };
                let terms = model.eom_terms(&theta_from_q(&q_m), &theta_from_q(&y));
                let (_, tau) = control_torque(&c, &terms, &q_m, &y, &e_int, &r);
                assert_eq!(commands.len(), k);
                commands.push(tau);
                for j in 0..N {
                    e_int[j] += period * (q_m[j] - r.q[j]);
                }
                previous = q_m;
                filtered = y;
            }
            let a = if n < d { 0 } else { (n - d) / m };
            let tau_in: [f64; N] =
                std::array::from_fn(|j| commands[a][j].clamp(-limit[j], limit[j]));
            if n == 0 {
                tau_a = tau_in;
            }
            let t0 = step_start + local;
            let f = |t: f64, q: &[f64; N], qd: &[f64; N], ta: &[f64; N]| {
                let applied = if lag > 0.0 { *ta } else { tau_in };
                let dist = disturbance.torque(t, qd);
                let terms = model.eom_terms(&theta_from_q(q), &theta_from_q(qd));
                let total: [f64; N] = std::array::from_fn(|j| applied[j] + dist[j]);
                let rhs = Vector5::from(tau_theta_from_q(&total)) - terms.bias;
                let theta_ddot = terms.mass_matrix.cholesky().unwrap().solve(&rhs);
                let qdd = q_from_theta(&[
                    theta_ddot[0],
                    theta_ddot[1],
                    theta_ddot[2],
                    theta_ddot[3],
                    theta_ddot[4],
                ]);
                let dta: [f64; N] = std::array::from_fn(|j| lag * (tau_in[j] - ta[j]));
                (*qd, qdd, dta)
            };
            let add = |x: &[f64; N], k: &[f64; N], s: f64| -> [f64; N] {
                std::array::from_fn(|j| x[j] + s * k[j])
            };
            let (k1q, k1v, k1a) = f(t0, &q, &qd, &tau_a);
            let (k2q, k2v, k2a) = f(
                t0 + 0.5 * dt,
                &add(&q, &k1q, 0.5 * dt),
                &add(&qd, &k1v, 0.5 * dt),
                &add(&tau_a, &k1a, 0.5 * dt),
            );
            let (k3q, k3v, k3a) = f(
                t0 + 0.5 * dt,
                &add(&q, &k2q, 0.5 * dt),
                &add(&qd, &k2v, 0.5 * dt),
                &add(&tau_a, &k2a, 0.5 * dt),
            );
            let (k4q, k4v, k4a) = f(
                t0 + dt,
                &add(&q, &k3q, dt),
                &add(&qd, &k3v, dt),
                &add(&tau_a, &k3a, dt),
            );
            let combine = |x: &[f64; N], a: &[f64; N], b: &[f64; N], c: &[f64; N], e: &[f64; N]| {
                std::array::from_fn(|j| x[j] + dt / 6.0 * (a[j] + 2.0 * b[j] + 2.0 * c[j] + e[j]))
            };
            q = combine(&q, &k1q, &k2q, &k3q, &k4q);
            qd = combine(&qd, &k1v, &k2v, &k3v, &k4v);
            tau_a = combine(&tau_a, &k1a, &k2a, &k3a, &k4a);
            n += 1;
            out.push(q);
        }
        // the switch (eq. 13): the paper's reset of the rates, ∫e restarted, what the
        // computer and the actuators hold kept on its joints
        q = relabel(&q);
        qd = [0.0; N];
        e_int = [0.0; N];
        for tau in commands.iter_mut() {
            *tau = relabel_tau(*tau);
        }
        tau_a = relabel_tau(tau_a);
        previous = relabel(&previous);
        filtered = relabel(&filtered);
        step_start += gait.period();
    }
    out
}

/// The largest |Δq| between the simulation and the independent run, rad.
fn worst_difference(config: &Config) -> f64 {
    let ours = trajectory(config);
    let theirs = independent(config);
    // the independent run also lists the last step's state, before its relabeling
    assert_eq!(ours.len(), theirs.len());
    ours.iter()
        .zip(&theirs)
        .flat_map(|(a, b)| (0..N).map(move |j| (a[j] - b[j]).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn ctc_at_1_khz_matches_the_independent_simulation() {
    let mut c = preset("case1", 2);
    c.controller.rate_hz = 1000.0;
    let worst = worst_difference(&c);
    assert!(worst < 1e-9, "worst |Δq| {worst:e} rad");
}

#[test]
fn a_delay_across_the_switch_matches_the_independent_simulation() {
    // 250 Hz and a 6 ms delay: one and a half periods in flight, across two relabelings
    let mut c = preset("case2-ctc", 3);
    c.controller.rate_hz = 250.0;
    c.controller.delay_s = 0.006;
    // and a limit that clamps the ankle (its torque reaches about 390 N·m)
    c.actuators.torque_limit_nm = [
        350.0,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    ];
    let worst = worst_difference(&c);
    assert!(worst < 1e-9, "worst |Δq| {worst:e} rad");
}

#[test]
fn smc_with_encoders_a_filter_and_a_lag_matches_the_independent_simulation() {
    let mut c = preset("case2-smc", 2);
    c.controller.rate_hz = 500.0;
    c.controller.delay_s = 0.002;
    c.sensors.encoder_counts_per_rev = 4096;
    c.sensors.velocity = VelocityEstimate::Difference;
    c.sensors.velocity_cutoff_hz = 100.0;
    c.actuators.bandwidth_hz = 60.0;
    let worst = worst_difference(&c);
    // the encoders' rounding amplifies the last bits of the reference's values
    assert!(worst < 1e-8, "worst |Δq| {worst:e} rad");
}

/// As the sample period shrinks with dt, the sampled law tends to the continuous one
/// (the hold's error is first order in T_s).
#[test]
fn a_fast_clock_approaches_the_continuous_law() {
    let mut gaps = Vec::new();
    for dt in [1e-3, 2.5e-4] {
        let mut continuous = preset("case2-smc", 1);
        continuous.simulation.dt_s = dt;
        let mut sampled = continuous.clone();
        sampled.controller.rate_hz = 1.0 / dt;
        let a = trajectory(&continuous);
        let b = trajectory(&sampled);
        let gap = a
            .last()
            .unwrap()
            .iter()
            .zip(b.last().unwrap())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        gaps.push(gap);
    }
    assert!(
        gaps[0] < 2e-3,
        "at 1 kHz the end state is within 0.1° ({gaps:?})"
    );
    assert!(
        gaps[1] < gaps[0] / 2.5,
        "four times the rate, at least 2.5 times closer ({gaps:?})"
    );
}
