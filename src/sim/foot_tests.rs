//! The sole's limit on the ankle torque (module doc of `foot`).

use super::*;
use crate::feasibility::GroundReaction;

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

/// The ground reaction with these torques, by a full solve of the plant (what a
/// sample records).
fn reaction(
    plant: &BipedModel,
    theta: &[f64; N],
    theta_dot: &[f64; N],
    tau: &[f64; N],
    dist: &[f64; N],
    fric: &[f64; N],
) -> GroundReaction {
    let terms = plant.eom_terms(theta, theta_dot);
    let applied: [f64; N] = std::array::from_fn(|i| tau[i] + dist[i] + fric[i]);
    let rhs = Vector5::from(coords::tau_theta_from_q(&applied)) - terms.bias;
    let theta_ddot = solve_spd(&terms.mass_matrix, &rhs).unwrap();
    ground_reaction_from_trig(
        plant,
        &theta.map(f64::sin),
        &theta.map(f64::cos),
        theta_dot,
        &theta_ddot,
        applied[0],
    )
}

/// Over many states and torques: where the law's ankle torque keeps the centre of
/// pressure on the sole it is kept; where not, the limited one puts the centre of
/// pressure on the edge it names (to 1e-10 m, on the sole's side), and the normal
/// force is up.
#[test]
fn the_limited_ankle_torque_puts_the_centre_of_pressure_on_the_sole_or_its_edge() {
    let plant = BipedModel::paper();
    let sole = FeasibilityParams::default();
    let mut rng = Lcg(5);
    let mut seen = [0usize; 4];
    for _ in 0..2000 {
        let theta = rng.five(-0.6, 0.6);
        let theta_dot = rng.five(-1.5, 1.5);
        let tau = rng.five(-300.0, 300.0);
        let dist = rng.five(-10.0, 10.0);
        let fric = rng.five(-2.0, 2.0);
        let terms = plant.eom_terms(&theta, &theta_dot);
        let limit = limit_ankle_torque(
            &sole,
            &plant,
            &terms,
            &theta.map(f64::sin),
            &theta.map(f64::cos),
            &theta_dot,
            &tau,
            &dist,
            &fric,
        )
        .unwrap();
        let mut limited = tau;
        limited[0] = limit.tau0_nm;
        let g = reaction(&plant, &theta, &theta_dot, &limited, &dist, &fric);
        let before = reaction(&plant, &theta, &theta_dot, &tau, &dist, &fric);
        match limit.contact {
            SoleContact::Holds => {
                assert_eq!(limit.tau0_nm, tau[0]);
                assert!(g.force_n[1] > 0.0);
                assert!(g.cop_x_m >= -sole.heel_m - 1e-12 && g.cop_x_m <= sole.toe_m + 1e-12);
                seen[0] += 1;
            }
            SoleContact::Heel => {
                assert!(g.force_n[1] > 0.0);
                // on the edge, taken 1e-12 of the torque inside
                assert!((g.cop_x_m + sole.heel_m).abs() < 1e-10, "{}", g.cop_x_m);
                assert!(g.cop_x_m >= -sole.heel_m, "{}", g.cop_x_m);
                assert!(
                    before.force_n[1] <= 0.0 || before.cop_x_m < -sole.heel_m,
                    "the law's was behind the heel: {}",
                    before.cop_x_m
                );
                seen[1] += 1;
            }
            SoleContact::Toe => {
                assert!(g.force_n[1] > 0.0);
                assert!((g.cop_x_m - sole.toe_m).abs() < 1e-10, "{}", g.cop_x_m);
                assert!(g.cop_x_m <= sole.toe_m, "{}", g.cop_x_m);
                assert!(before.force_n[1] <= 0.0 || before.cop_x_m > sole.toe_m);
                seen[2] += 1;
            }
            SoleContact::Lifts => seen[3] += 1,
        }
    }
    assert!(
        seen[..3].iter().all(|&n| n > 50),
        "every case met: {seen:?}"
    );
}

/// F_y is affine in τ₀ with the slope k of the module doc: three full solves lie on
/// one line.
#[test]
fn the_normal_force_is_affine_in_the_ankle_torque() {
    let plant = BipedModel::paper();
    let mut rng = Lcg(9);
    for _ in 0..200 {
        let theta = rng.five(-0.6, 0.6);
        let theta_dot = rng.five(-1.5, 1.5);
        let tau = rng.five(-200.0, 200.0);
        let zero = [0.0; N];
        let at = |t0: f64| {
            let mut t = tau;
            t[0] = t0;
            reaction(&plant, &theta, &theta_dot, &t, &zero, &zero).force_n[1]
        };
        let (f0, f1, f2) = (at(0.0), at(100.0), at(-250.0));
        let k = (f1 - f0) / 100.0;
        assert!((f2 - (f0 - 250.0 * k)).abs() < 1e-9 * (1.0 + f0.abs()));
        assert!(k.abs() > 1e-6, "τ₀ moves the normal force");
    }
}

/// A biped whose links whirl fast enough pulls its centre of mass down harder than
/// gravity: no ankle torque keeps the ground pushing, the foot lifts.
#[test]
fn a_whirling_biped_lifts_its_foot() {
    let plant = BipedModel::paper();
    let theta = [0.0; N];
    let theta_dot = [12.0; N];
    let terms = plant.eom_terms(&theta, &theta_dot);
    let limit = limit_ankle_torque(
        &FeasibilityParams::default(),
        &plant,
        &terms,
        &theta.map(f64::sin),
        &theta.map(f64::cos),
        &theta_dot,
        &[0.0; N],
        &[0.0; N],
        &[0.0; N],
    )
    .unwrap();
    assert_eq!(limit.contact, SoleContact::Lifts);
    assert_eq!(interval(&[(1.0, 1.0), (-1.0, -2.0)]), None);
    assert_eq!(interval(&[(1.0, 1.0), (-1.0, 2.0)]), Some((-1.0, 2.0)));
    assert_eq!(interval(&[(0.0, -1.0)]), None);
    assert_eq!(
        interval(&[(0.0, 1.0)]),
        Some((f64::NEG_INFINITY, f64::INFINITY))
    );
}
