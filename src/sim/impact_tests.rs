//! The impact map's laws (module doc of `impact`), each over many postures and rates.

use super::*;
use crate::coords;
use crate::gait::GaitParams;

/// A small deterministic generator: the same postures every run.
struct Lcg(u64);

impl Lcg {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn five(&mut self, lo: f64, hi: f64) -> [f64; N] {
        std::array::from_fn(|_| self.uniform(lo, hi))
    }
}

/// Postures around walking ones (absolute angles, rad) and rates (rad/s).
fn cases() -> Vec<([f64; N], [f64; N])> {
    let mut rng = Lcg(7);
    (0..200)
        .map(|_| (rng.five(-0.8, 0.8), rng.five(-3.0, 3.0)))
        .collect()
}

/// The heel strike of the paper's gait: the posture at T_c, absolute angles.
fn heel_strike_posture() -> [f64; N] {
    let model = BipedModel::paper();
    let gait = GaitParams::default().build(&model).unwrap();
    coords::theta_from_q(&gait.reference(gait.period()).q)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / (1.0 + a.abs().max(b.abs()))
}

#[test]
fn the_extended_inertia_is_symmetric_positive_definite_and_holds_d() {
    let model = BipedModel::paper();
    for (theta, _) in cases() {
        let d_e = extended_mass_matrix(&model, &theta);
        assert_eq!(d_e, d_e.transpose(), "symmetric");
        assert!(d_e.cholesky().is_some(), "positive definite at {theta:?}");
        let d = model.dynamics_theta(&theta, &[0.0; N]).mass_matrix;
        for j in 0..N {
            for k in 0..N {
                let (got, want) = (d_e[(2 + j, 2 + k)], d[(j, k)]);
                assert!(
                    (got - want).abs() < 1e-13 * (1.0 + want.abs()),
                    "D_e's lower block is D: {got} vs {want}"
                );
            }
        }
        // the ankle's block: the whole mass
        assert!((d_e[(0, 0)] - model.total_mass_kg()).abs() < 1e-12);
        assert_eq!(d_e[(0, 1)], 0.0);
    }
}

/// ½ q̇_eᵀ D_e q̇_e against a numerical Lagrangian: each centre of mass's velocity by a
/// central difference of its position along the motion, plus the ankle's, and each
/// link's spin; with the ankle fixed it is the pinned model's kinetic energy.
#[test]
fn the_extended_kinetic_energy_is_a_numerical_lagrangians() {
    let model = BipedModel::paper();
    let mut rng = Lcg(11);
    for (theta, theta_dot) in cases() {
        let ankle = [rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)];
        let eps = 1e-6;
        let ahead = model.com_positions(&std::array::from_fn(|j| theta[j] + eps * theta_dot[j]));
        let behind = model.com_positions(&std::array::from_fn(|j| theta[j] - eps * theta_dot[j]));
        let mut numeric = 0.0;
        for i in 0..N {
            let v = [
                ankle[0] + (ahead[i][0] - behind[i][0]) / (2.0 * eps),
                ankle[1] + (ahead[i][1] - behind[i][1]) / (2.0 * eps),
            ];
            let link = model.links[i];
            numeric += 0.5 * link.mass_kg * (v[0] * v[0] + v[1] * v[1])
                + 0.5 * link.inertia_kgm2 * theta_dot[i] * theta_dot[i];
        }
        let d_e = extended_mass_matrix(&model, &theta);
        let mut q_dot = SVector::<f64, EXTENDED>::zeros();
        q_dot[0] = ankle[0];
        q_dot[1] = ankle[1];
        for j in 0..N {
            q_dot[2 + j] = theta_dot[j];
        }
        let analytic = 0.5 * q_dot.dot(&(d_e * q_dot));
        assert!(rel(analytic, numeric) < 1e-8, "{analytic} vs {numeric}");
        // the ankle fixed: D_e reduces to D
        q_dot[0] = 0.0;
        q_dot[1] = 0.0;
        let pinned = 0.5 * q_dot.dot(&(d_e * q_dot));
        let k = model.kinetic_energy(&theta, &theta_dot);
        assert!(rel(pinned, k) < 1e-14, "{pinned} vs {k}");
    }
}

/// E q̇_e is the swing tip's velocity (a central difference of eq. 4's tip).
#[test]
fn the_tip_jacobian_is_the_tips_velocity() {
    let model = BipedModel::paper();
    let eps = 1e-6;
    for (theta, theta_dot) in cases() {
        let e = swing_tip_jacobian(&model, &theta);
        let mut q_dot = SVector::<f64, EXTENDED>::zeros();
        q_dot[0] = 0.3;
        q_dot[1] = -0.2;
        for j in 0..N {
            q_dot[2 + j] = theta_dot[j];
        }
        let v = e * q_dot;
        let ahead = model.swing_tip(&std::array::from_fn(|j| theta[j] + eps * theta_dot[j]));
        let behind = model.swing_tip(&std::array::from_fn(|j| theta[j] - eps * theta_dot[j]));
        for k in 0..2 {
            let numeric = q_dot[k] + (ahead[k] - behind[k]) / (2.0 * eps);
            assert!((v[k] - numeric).abs() < 1e-7, "{} vs {numeric}", v[k]);
        }
    }
}

/// The laws of a plastic impact: the tip stops (E q̇⁺ = 0), the angular momentum about
/// the impact point is kept (1e-12 relative), the kinetic energy does not rise, and
/// the impulse is the whole biped's change of linear momentum (its centre of mass's
/// velocity by a central difference, independent of D_e).
#[test]
fn the_impact_stops_the_tip_keeps_the_angular_momentum_and_takes_energy() {
    let model = BipedModel::paper();
    let mut postures: Vec<([f64; N], [f64; N])> = cases();
    let strike = heel_strike_posture();
    let mut rng = Lcg(3);
    postures.extend((0..50).map(|_| (strike, rng.five(-2.0, 2.0))));
    for (theta, theta_dot) in postures {
        let out = impact_map(&model, &theta, &theta_dot).unwrap();
        let e = swing_tip_jacobian(&model, &theta);
        let mut after = SVector::<f64, EXTENDED>::zeros();
        after[0] = out.stance_ankle_velocity[0];
        after[1] = out.stance_ankle_velocity[1];
        for j in 0..N {
            after[2 + j] = out.theta_dot[j];
        }
        let tip_velocity = e * after;
        let scale = 1.0 + theta_dot.iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(
            tip_velocity.norm() < 1e-12 * scale,
            "E q̇⁺ = {tip_velocity:?}"
        );
        let tip = model.swing_tip(&theta);
        let h_before = angular_momentum_about(&model, &theta, &theta_dot, [0.0, 0.0], tip);
        let h_after = angular_momentum_about(
            &model,
            &theta,
            &out.theta_dot,
            out.stance_ankle_velocity,
            tip,
        );
        let h_scale = h_before.abs().max(1.0);
        assert!(
            (h_after - h_before).abs() < 1e-12 * h_scale,
            "H about the tip: {h_before} then {h_after}"
        );
        assert!(
            out.kinetic_energy_after <= out.kinetic_energy_before * (1.0 + 1e-14),
            "T rose: {} then {}",
            out.kinetic_energy_before,
            out.kinetic_energy_after
        );
        assert!(out.energy_lost() >= -1e-12);
        let k = model.kinetic_energy(&theta, &theta_dot);
        assert!(rel(out.kinetic_energy_before, k) < 1e-14);
        // F = M (v_com⁺ − v_com⁻), the centre of mass's velocity by central differences
        let eps = 1e-6;
        let com_velocity = |rates: &[f64; N], ankle: [f64; 2]| {
            let ahead = model.center_of_mass(&std::array::from_fn(|j| theta[j] + eps * rates[j]));
            let behind = model.center_of_mass(&std::array::from_fn(|j| theta[j] - eps * rates[j]));
            [
                ankle[0] + (ahead[0] - behind[0]) / (2.0 * eps),
                ankle[1] + (ahead[1] - behind[1]) / (2.0 * eps),
            ]
        };
        let v0 = com_velocity(&theta_dot, [0.0, 0.0]);
        let v1 = com_velocity(&out.theta_dot, out.stance_ankle_velocity);
        let m = model.total_mass_kg();
        for k in 0..2 {
            let change = m * (v1[k] - v0[k]);
            assert!(
                (out.impulse[k] - change).abs() < 1e-6 * (1.0 + change.abs()),
                "impulse {} vs momentum change {change}",
                out.impulse[k]
            );
        }
    }
}

/// The same map by another route: F = −(E D_e⁻¹ Eᵀ)⁻¹ E q̇⁻, then
/// q̇⁺ = q̇⁻ + D_e⁻¹ Eᵀ F (the Schur complement, two solves), to 1e-10.
#[test]
fn the_impact_equals_the_schur_complements() {
    let model = BipedModel::paper();
    for (theta, theta_dot) in cases() {
        let out = impact_map(&model, &theta, &theta_dot).unwrap();
        let d_e = extended_mass_matrix(&model, &theta);
        let e = swing_tip_jacobian(&model, &theta);
        let inv = d_e.try_inverse().unwrap();
        let mut before = SVector::<f64, EXTENDED>::zeros();
        for j in 0..N {
            before[2 + j] = theta_dot[j];
        }
        let schur = e * inv * e.transpose();
        let f = -(schur.try_inverse().unwrap() * (e * before));
        let after = before + inv * e.transpose() * f;
        for k in 0..2 {
            assert!((f[k] - out.impulse[k]).abs() < 1e-10 * (1.0 + f[k].abs()));
            assert!(
                (after[k] - out.stance_ankle_velocity[k]).abs() < 1e-10 * (1.0 + after[k].abs())
            );
        }
        for j in 0..N {
            assert!((after[2 + j] - out.theta_dot[j]).abs() < 1e-10 * (1.0 + after[2 + j].abs()));
        }
    }
}

/// At rest nothing happens; a biped falling onto its swing tip is stopped there and
/// its old stance foot leaves the ground, one pushed down onto it keeps its old
/// stance foot pressed: a double-support impact, said as such.
#[test]
fn the_old_stance_foot_lifts_only_where_it_should() {
    let model = BipedModel::paper();
    let theta = heel_strike_posture();
    let rest = impact_map(&model, &theta, &[0.0; N]).unwrap();
    assert_eq!(rest.theta_dot, [0.0; N]);
    assert_eq!(rest.impulse, [0.0, 0.0]);
    assert!(rest.stance_foot_lifts());
    // a rigid body falling forward about the stance ankle: every link turns alike
    // (clockwise, θ̇ > 0 for links pointing up, < 0 for those pointing down)
    let forward: [f64; N] = std::array::from_fn(|j| 1.0 * UP[j]);
    let fall = impact_map(&model, &theta, &forward).unwrap();
    assert!(
        fall.impulse[1] > 0.0,
        "the ground pushes up: {:?}",
        fall.impulse
    );
    assert!(fall.stance_foot_lifts(), "{:?}", fall.stance_ankle_velocity);
    assert!(fall.energy_lost() > 0.0);
    // turning backwards onto the rear foot: the rear (stance) ankle would be driven
    // into the ground
    let backward = forward.map(|v| -v);
    let push = impact_map(&model, &theta, &backward).unwrap();
    assert!(
        !push.stance_foot_lifts(),
        "{:?}",
        push.stance_ankle_velocity
    );
}
