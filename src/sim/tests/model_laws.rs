//! Laws of the model side of the core: the biped's mass distribution and energy from
//! its geometry (eq. 2, 55-57, Table II), the LDLᵀ solve (D x = b), the lumping of a
//! payload (parallel-axis theorem) and the documented parameter bounds. Every expected
//! value is computed here from first principles, not recorded from the code.

use gaitlab_sim::dynamics::solve_spd;
use gaitlab_sim::params::{
    MAX_GRAVITY_MPS2, MAX_INERTIA_KGM2, MAX_INITIAL_ANGLE_DEG, MAX_JOINT_SPEED_RADPS, MAX_LENGTH_M,
    MAX_MASS_KG, MAX_STEPS, substeps_per_step,
};
use gaitlab_sim::plant::ERROR_PCT_RANGE;
use gaitlab_sim::{
    ActuatorParams, BipedModel, LinkParams, ModelParams, N, PlantParams, SimError, SimParams,
};
use nalgebra::{Matrix5, Vector5};

/// Table II: (m, L, d, I) of shank, thigh, torso.
const SHANK: (f64, f64, f64, f64) = (3.02, 0.37, 0.19, 0.28);
const THIGH: (f64, f64, f64, f64) = (6.50, 0.52, 0.26, 1.17);
const TORSO: (f64, f64, f64, f64) = (44.07, 0.75, 0.38, 16.53);
const G: f64 = 9.8;

fn table2_links() -> [(f64, f64, f64, f64); N] {
    [SHANK, THIGH, TORSO, THIGH, SHANK]
}

/// θ from q by the relations above eq. (12): q₀ = θ₁, q₁ = θ₁ − θ₂, q₂ = θ₂ − θ₃,
/// q₃ = θ₃ + θ₄, q₄ = θ₄ − θ₅.
fn theta_of(q: &[f64; N]) -> [f64; N] {
    let t1 = q[0];
    let t2 = t1 - q[1];
    let t3 = t2 - q[2];
    let t4 = q[3] - t3;
    let t5 = t4 - q[4];
    [t1, t2, t3, t4, t5]
}

/// A point and its velocity.
#[derive(Clone, Copy)]
struct Pv {
    p: [f64; 2],
    v: [f64; 2],
}

/// `from` moved by r along link j's direction: up (sin θ, cos θ) for the stance links
/// and the torso, down (sin θ, −cos θ) for the swing links; its velocity is
/// r θ̇ times the direction's derivative.
fn along(from: Pv, r: f64, up: bool, th: f64, w: f64) -> Pv {
    let (s, c) = th.sin_cos();
    let (dir, ddir) = if up {
        ([s, c], [c, -s])
    } else {
        ([s, -c], [c, s])
    };
    Pv {
        p: [from.p[0] + r * dir[0], from.p[1] + r * dir[1]],
        v: [from.v[0] + r * w * ddir[0], from.v[1] + r * w * ddir[1]],
    }
}

/// The five link COMs (with velocities) from the geometry of Fig. 1 / eq. (2):
/// d from the foot end of the stance shank, the knee end of each thigh, the tip end
/// of the swing shank, the hip for the torso.
fn coms(links: &[(f64, f64, f64, f64); N], th: &[f64; N], w: &[f64; N]) -> [Pv; N] {
    let foot = Pv {
        p: [0.0; 2],
        v: [0.0; 2],
    };
    let (l, d) = (links.map(|k| k.1), links.map(|k| k.2));
    let knee = along(foot, l[0], true, th[0], w[0]);
    let hip = along(knee, l[1], true, th[1], w[1]);
    let swing_knee = along(hip, l[3], false, th[3], w[3]);
    [
        along(foot, d[0], true, th[0], w[0]),
        along(knee, d[1], true, th[1], w[1]),
        along(hip, d[2], true, th[2], w[2]),
        along(hip, l[3] - d[3], false, th[3], w[3]),
        along(swing_knee, l[4] - d[4], false, th[4], w[4]),
    ]
}

fn postures() -> Vec<[f64; N]> {
    vec![
        [0.0; N],
        [
            -10f64.to_radians(),
            15f64.to_radians(),
            -25f64.to_radians(),
            -10f64.to_radians(),
            15f64.to_radians(),
        ],
        [0.3, -0.2, 0.5, 1.1, -0.4],
        [-0.7, 0.9, -0.1, 0.4, 1.3],
    ]
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn table2_masses_sum_to_the_total() {
    let m = BipedModel::paper();
    let want = 2.0 * SHANK.0 + 2.0 * THIGH.0 + TORSO.0;
    assert!((m.total_mass_kg() - want).abs() < 1e-12);
    assert!((want - 63.11).abs() < 1e-12);
    assert_eq!(m.gravity_mps2, G);
    let links = ModelParams::default().build().unwrap().links;
    for (link, (mass, len, com, inertia)) in links.iter().zip(table2_links()) {
        assert_eq!(
            *link,
            LinkParams {
                mass_kg: mass,
                length_m: len,
                com_m: com,
                inertia_kgm2: inertia
            }
        );
    }
}

/// Whole-body COM = Σ mᵢ pᵢ / Σ mᵢ with pᵢ from the link geometry. Standing straight
/// (θ = 0) the COM is on the vertical through the foot, at
/// (2 m₁ d₁ + 2 m₂ (L₁ + d₂) + m₃ (L₁ + L₂ + d₃)) / M.
#[test]
fn center_of_mass_is_the_mass_weighted_mean_of_the_links() {
    let m = BipedModel::paper();
    let links = table2_links();
    let total: f64 = links.iter().map(|k| k.0).sum();
    for th in postures() {
        let c = coms(&links, &th, &[0.0; N]);
        let want: [f64; 2] = std::array::from_fn(|a| {
            links
                .iter()
                .zip(&c)
                .map(|(k, pv)| k.0 * pv.p[a])
                .sum::<f64>()
                / total
        });
        let got = m.center_of_mass(&th);
        for a in 0..2 {
            assert!(
                close(got[a], want[a], 1e-12),
                "{th:?} axis {a}: {} vs {}",
                got[a],
                want[a]
            );
        }
        let each = m.com_positions(&th);
        for i in 0..N {
            for a in 0..2 {
                assert!(close(each[i][a], c[i].p[a], 1e-12), "link {i} COM");
            }
        }
    }
    let straight = m.center_of_mass(&[0.0; N]);
    let y = (2.0 * 3.02 * 0.19 + 2.0 * 6.50 * (0.37 + 0.26) + 44.07 * (0.37 + 0.52 + 0.38)) / 63.11;
    assert!(straight[0].abs() < 1e-15, "x = {}", straight[0]);
    assert!(
        (straight[1] - y).abs() < 1e-12,
        "y = {} vs {y}",
        straight[1]
    );
    // leaning the whole body by α rotates the COM about the foot
    let a: f64 = 0.2;
    let lean = m.center_of_mass(&[a, a, a, -a, -a]);
    assert!((lean[0] - y * a.sin()).abs() < 1e-12);
    assert!((lean[1] - y * a.cos()).abs() < 1e-12);
}

/// K = Σ ½ mᵢ |vᵢ|² + ½ Iᵢ θ̇ᵢ² (eq. 55) = ½ q̇ᵀ D_q q̇ (eq. 11), P = g Σ mᵢ yᵢ (eq. 57).
/// The joints of a posture follow the links from the stance foot (Fig. 1, eq. 4):
/// the stance links and the torso point up along (sin θ, cos θ), the swing links down
/// along (sin θ, −cos θ); the same from θ or from its sines and cosines.
#[test]
fn joint_positions_follow_the_links_from_the_foot() {
    let model = ModelParams::default().build().unwrap();
    let l = table2_links().map(|k| k.1);
    for th in postures() {
        let at = |from: [f64; 2], j: usize, up: bool| {
            along(
                Pv {
                    p: from,
                    v: [0.0; 2],
                },
                l[j],
                up,
                th[j],
                0.0,
            )
            .p
        };
        let knee = at([0.0; 2], 0, true);
        let hip = at(knee, 1, true);
        let head = at(hip, 2, true);
        let swing_knee = at(hip, 3, false);
        let tip = at(swing_knee, 4, false);
        let sin = th.map(f64::sin);
        let cos = th.map(f64::cos);
        for pose in [model.pose(&th), model.pose_from_trig(&sin, &cos)] {
            assert_eq!(pose.stance_foot, [0.0; 2]);
            for (name, got, want) in [
                ("stance knee", pose.stance_knee, knee),
                ("hip", pose.hip, hip),
                ("head", pose.head, head),
                ("swing knee", pose.swing_knee, swing_knee),
                ("swing tip", pose.swing_tip, tip),
            ] {
                for c in 0..2 {
                    assert!(
                        close(got[c], want[c], 1e-14),
                        "{name} {th:?}: {got:?} vs {want:?}"
                    );
                }
            }
        }
        assert_eq!(model.swing_tip(&th), model.pose(&th).swing_tip);
    }
}

#[test]
fn total_energy_is_kinetic_plus_potential_from_the_geometry() {
    let m = BipedModel::paper();
    let links = table2_links();
    let rates = [
        [0.5, -1.0, 0.2, 1.5, -2.0],
        [0.0; N],
        [-0.3, 0.7, 1.1, -0.6, 0.9],
    ];
    let qs = [
        [-0.2, 0.3, -0.4, -0.2, 0.3],
        [0.1, 0.05, -0.1, 0.3, 0.6],
        [0.0; N],
    ];
    for q in qs {
        for q_dot in rates {
            let th = theta_of(&q);
            let w = theta_of(&q_dot);
            let c = coms(&links, &th, &w);
            let kinetic: f64 = (0..N)
                .map(|i| {
                    let (mass, _, _, inertia) = links[i];
                    0.5 * mass * (c[i].v[0].powi(2) + c[i].v[1].powi(2))
                        + 0.5 * inertia * w[i] * w[i]
                })
                .sum();
            let potential: f64 = G * (0..N).map(|i| links[i].0 * c[i].p[1]).sum::<f64>();
            let total = m.total_energy_q(&q, &q_dot);
            assert!(
                close(total, kinetic + potential, 1e-12),
                "{q:?} {q_dot:?}: {total} vs {}",
                kinetic + potential
            );
            assert!(close(m.kinetic_energy(&th, &w), kinetic, 1e-12));
            assert!(close(m.potential_energy(&th), potential, 1e-12));
            assert!(close(
                m.total_energy_theta(&th, &w),
                kinetic + potential,
                1e-12
            ));
            let d_q = m.dynamics_q(&q, &q_dot).mass_matrix;
            let v = Vector5::from(q_dot);
            assert!(close(0.5 * v.dot(&(d_q * v)), kinetic, 1e-12), "½ q̇ᵀ D_q q̇");
        }
    }
}

/// A deterministic generator of numbers in [−1, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
    fn matrix(&mut self) -> Matrix5<f64> {
        Matrix5::from_fn(|_, _| self.next())
    }
}

/// Backward stability of LDLᵀ on SPD matrices: ‖D x − b‖ ≤ ε‖D‖‖x‖ (ε = 1e-13 here),
/// for dense random SPD matrices, for ill-conditioned ones (eigenvalues 1 … 1e-10),
/// and for the biped's own D; forward error against a Cholesky solve where D is well
/// conditioned.
#[test]
fn solve_spd_solves_d_x_equals_b() {
    let mut rng = Lcg(12);
    let mut cases: Vec<Matrix5<f64>> = Vec::new();
    for _ in 0..20 {
        let b = rng.matrix();
        cases.push(b.transpose() * b + Matrix5::identity() * 0.05);
    }
    for spread in [1e-4f64, 1e-8, 1e-10] {
        for _ in 0..5 {
            let qr = rng.matrix().qr();
            let q = qr.q();
            let eig = Vector5::from_fn(|i, _| spread.powf(i as f64 / 4.0));
            cases.push(q * Matrix5::from_diagonal(&eig) * q.transpose());
        }
    }
    let model = BipedModel::paper();
    for _ in 0..10 {
        let th: [f64; N] = std::array::from_fn(|_| rng.next() * 1.5);
        cases.push(model.eom_terms(&th, &[0.0; N]).mass_matrix);
    }
    for (n, d) in cases.iter().enumerate() {
        let d = (d + d.transpose()) * 0.5;
        for _ in 0..3 {
            let b = Vector5::from_fn(|_, _| rng.next() * 10.0);
            let x = Vector5::from(solve_spd(&d, &b).unwrap_or_else(|e| panic!("case {n}: {e}")));
            let r = (d * x - b).amax();
            let scale = d.amax() * x.amax() + b.amax();
            assert!(
                r <= 1e-13 * scale,
                "case {n}: residual {r} at scale {scale}"
            );
            let chol = d.cholesky().unwrap();
            let eig = d.symmetric_eigenvalues();
            let cond = eig.amax() / eig.min();
            if cond < 1e6 {
                let x_ref = chol.solve(&b);
                let err = (x - x_ref).amax();
                assert!(
                    err <= 1e-14 * cond * x_ref.amax(),
                    "case {n}: forward error {err}"
                );
            }
        }
    }
}

/// A pivot that is zero, negative, infinite or NaN means D is not positive definite,
/// and the error names the row where the factorisation met it.
#[test]
fn singular_inertia_reports_its_pivot_row() {
    let b = Vector5::from([1.0, -2.0, 0.5, 3.0, 1.0]);
    for k in 0..N {
        // pivot k of the LDLᵀ factorisation is dₖ = D_kk − Σ L_kj² d_j
        for (what, dkk) in [("zero", 1.0), ("negative", 0.5)] {
            let mut d = Matrix5::identity() * 2.0;
            if k == 0 {
                d[(0, 0)] = if what == "zero" { 0.0 } else { -1.0 };
            } else {
                // rows k−1, k of [[2, c], [c, D_kk]]: pivot k is D_kk − c²/2
                let c = 2.0;
                d[(k, k - 1)] = c;
                d[(k - 1, k)] = c;
                d[(k, k)] = dkk * c * c / 2.0;
            }
            assert_eq!(
                solve_spd(&d, &b),
                Err(SimError::SingularInertia { pivot: k }),
                "{what} pivot {k}"
            );
        }
        for bad in [f64::INFINITY, f64::NAN] {
            let mut d = Matrix5::identity();
            d[(k, k)] = bad;
            assert_eq!(
                solve_spd(&d, &b),
                Err(SimError::SingularInertia { pivot: k }),
                "{bad} at {k}"
            );
        }
    }
    // a dense rank-deficient D: the last pivot is (close to) zero or negative
    let v = Matrix5::from_fn(|i, j| {
        if j < 4 {
            (i as f64 + 1.0).powi(j as i32) * 0.3
        } else {
            0.0
        }
    });
    let mut d = v * v.transpose();
    d[(4, 4)] -= 1.0;
    assert!(matches!(
        solve_spd(&d, &b),
        Err(SimError::SingularInertia { pivot: 4 })
    ));
}

fn field_of(p: &ModelParams) -> Result<(), String> {
    p.build().map(|_| ()).map_err(|e| e.field)
}

/// The documented bounds of ModelParams::build: 0 ≤ g ≤ MAX_GRAVITY; 0 < m ≤ MAX_MASS,
/// 0 < L ≤ MAX_LENGTH, 0 < I ≤ MAX_INERTIA; 0 ≤ d ≤ L; all finite. Exactly at a bound
/// is accepted, one ulp beyond is refused by name.
#[test]
fn model_bounds_are_exact() {
    let base = ModelParams::default();
    let g = |v: f64| ModelParams {
        gravity_mps2: v,
        ..base
    };
    for ok in [0.0, 1e-300, MAX_GRAVITY_MPS2] {
        assert_eq!(field_of(&g(ok)), Ok(()), "g = {ok}");
    }
    for bad in [-1e-300, MAX_GRAVITY_MPS2.next_up(), f64::NAN, f64::INFINITY] {
        assert_eq!(
            field_of(&g(bad)),
            Err("model.gravity_mps2".into()),
            "g = {bad}"
        );
    }
    type Pick = fn(&mut ModelParams) -> &mut LinkParams;
    let picks: [(&str, Pick); 3] = [
        ("shank", |p| &mut p.shank),
        ("thigh", |p| &mut p.thigh),
        ("torso", |p| &mut p.torso),
    ];
    type Field = fn(&mut LinkParams) -> &mut f64;
    let fields: [(&str, Field, f64); 3] = [
        ("mass_kg", |l| &mut l.mass_kg, MAX_MASS_KG),
        ("length_m", |l| &mut l.length_m, MAX_LENGTH_M),
        ("inertia_kgm2", |l| &mut l.inertia_kgm2, MAX_INERTIA_KGM2),
    ];
    for (name, pick) in picks {
        for (field, get, max) in fields {
            let with = |v: f64| {
                let mut p = base;
                pick(&mut p).com_m = 0.0; // on the link whatever its length
                *get(pick(&mut p)) = v;
                field_of(&p)
            };
            for ok in [1e-300, max] {
                assert_eq!(with(ok), Ok(()), "{name}.{field} = {ok}");
            }
            for bad in [0.0, -1.0, max.next_up(), f64::NAN, f64::INFINITY] {
                assert_eq!(
                    with(bad),
                    Err(format!("model.{name}.{field}")),
                    "{name}.{field} = {bad}"
                );
            }
        }
        let com = |d: f64| {
            let mut p = base;
            pick(&mut p).com_m = d;
            field_of(&p)
        };
        let mut b = base;
        let len = pick(&mut b).length_m;
        for ok in [0.0, len / 2.0, len] {
            assert_eq!(com(ok), Ok(()), "{name}.com_m = {ok}");
        }
        for bad in [-1e-300, len.next_up(), f64::NAN, f64::INFINITY] {
            assert_eq!(
                com(bad),
                Err(format!("model.{name}.com_m")),
                "{name}.com_m = {bad}"
            );
        }
    }
}

/// Lumping a point payload p at height h above the hip into the torso (m, d, I):
/// mass m + p, COM c = (m d + p h)/(m + p), and the inertia about the hip is conserved,
/// I′ + (m + p) c² = I + m d² + p h² (parallel-axis theorem); mass and inertia errors
/// scale each link by (1 + pct/100); the rest of the biped is unchanged.
#[test]
fn payload_lumping_obeys_the_parallel_axis_theorem() {
    let mp = ModelParams::default();
    let (m, _, d, i) = TORSO;
    for (p, h) in [(10.0, 0.7), (5.0, 0.0), (20.0, 0.75), (3.0, 0.38)] {
        let pp = PlantParams {
            payload_kg: p,
            payload_height_m: h,
            ..PlantParams::default()
        };
        assert!(!pp.is_nominal());
        let plant = pp.build(&mp).unwrap();
        let t = plant.links[2];
        assert!(close(t.mass_kg, m + p, 1e-14));
        assert!(close(t.com_m, (m * d + p * h) / (m + p), 1e-14));
        let about_hip = t.inertia_kgm2 + t.mass_kg * t.com_m * t.com_m;
        assert!(
            close(about_hip, i + m * d * d + p * h * h, 1e-13),
            "p = {p}, h = {h}"
        );
        assert_eq!(t.length_m, TORSO.1);
        let base = mp.links();
        for k in [0, 1, 3, 4] {
            assert_eq!(plant.links[k], base[k]);
        }
        assert!(close(plant.total_mass_kg(), 63.11 + p, 1e-14));
    }
    let mass_error_pct = [10.0, -50.0, 0.0, 200.0, -90.0];
    let inertia_error_pct = [-20.0, 0.0, 500.0, 30.0, 5.0];
    let pp = PlantParams {
        mass_error_pct,
        inertia_error_pct,
        ..PlantParams::default()
    };
    let plant = pp.build(&mp).unwrap();
    for (k, (got, base)) in plant.links.iter().zip(mp.links()).enumerate() {
        assert!(close(
            got.mass_kg,
            base.mass_kg * (1.0 + mass_error_pct[k] / 100.0),
            1e-14
        ));
        assert!(close(
            got.inertia_kgm2,
            base.inertia_kgm2 * (1.0 + inertia_error_pct[k] / 100.0),
            1e-14
        ));
        assert_eq!((got.length_m, got.com_m), (base.length_m, base.com_m));
    }
}

/// The plant is nominal exactly when it builds into the model itself; friction does
/// not change the biped's links.
#[test]
fn nominal_means_the_plant_is_the_model() {
    let mp = ModelParams::default();
    let model = mp.build().unwrap();
    let mut cases = vec![PlantParams::default()];
    cases.push(PlantParams {
        payload_kg: 1e-3,
        ..PlantParams::default()
    });
    for k in 0..N {
        let mut a = PlantParams::default();
        a.mass_error_pct[k] = 1.0;
        cases.push(a);
        let mut b = PlantParams::default();
        b.inertia_error_pct[k] = -1.0;
        cases.push(b);
        let mut f = PlantParams::default();
        f.viscous_friction_nms[k] = 2.0;
        f.coulomb_friction_nm[k] = 1.0;
        cases.push(f);
    }
    for pp in cases {
        let plant = pp.build(&mp).unwrap();
        assert_eq!(
            pp.is_nominal(),
            plant.same_as(&model) && plant == model,
            "{pp:?}"
        );
    }
    // a torso whose m·d / m rounds off d (44.07 kg with its COM at 0.37 m): without a
    // payload the plant keeps it bit for bit, no lumping computed
    let mut odd = ModelParams::default();
    odd.torso.com_m = 0.37;
    let m = odd.torso.mass_kg;
    assert_ne!((m * 0.37) / m, 0.37);
    assert_eq!(
        PlantParams::default().build(&odd).unwrap(),
        odd.build().unwrap()
    );
}

/// The documented plant bounds: 0 ≤ payload ≤ MAX_MASS, 0 ≤ h ≤ L_torso, percentages
/// in ERROR_PCT_RANGE, friction ≥ 0; limits ≥ 0 or inf.
#[test]
fn plant_bounds_are_exact() {
    let mp = ModelParams::default();
    let check = |pp: PlantParams| pp.validate(&mp).map_err(|e| e.field);
    let base = PlantParams::default();
    for ok in [0.0, MAX_MASS_KG] {
        assert_eq!(
            check(PlantParams {
                payload_kg: ok,
                ..base
            }),
            Ok(())
        );
    }
    for bad in [-1e-300, MAX_MASS_KG.next_up(), f64::NAN, f64::INFINITY] {
        assert_eq!(
            check(PlantParams {
                payload_kg: bad,
                ..base
            }),
            Err("plant.payload_kg".into()),
            "{bad}"
        );
    }
    for ok in [0.0, TORSO.1] {
        assert_eq!(
            check(PlantParams {
                payload_height_m: ok,
                ..base
            }),
            Ok(())
        );
    }
    for bad in [-1e-300, TORSO.1.next_up(), f64::NAN] {
        assert_eq!(
            check(PlantParams {
                payload_height_m: bad,
                ..base
            }),
            Err("plant.payload_height_m".into())
        );
    }
    let (lo, hi) = ERROR_PCT_RANGE;
    assert_eq!((lo, hi), (-90.0, 500.0));
    for k in [0, 2, 4] {
        for ok in [lo, hi] {
            let mut a = base;
            a.mass_error_pct[k] = ok;
            a.inertia_error_pct[k] = ok;
            assert_eq!(check(a), Ok(()));
        }
        for bad in [lo.next_down(), hi.next_up(), f64::NAN] {
            let mut a = base;
            a.mass_error_pct[k] = bad;
            assert_eq!(check(a), Err(format!("plant.mass_error_pct[{k}]")));
            let mut b = base;
            b.inertia_error_pct[k] = bad;
            assert_eq!(check(b), Err(format!("plant.inertia_error_pct[{k}]")));
        }
        for ok in [0.0, 1e4] {
            let mut a = base;
            a.viscous_friction_nms[k] = ok;
            a.coulomb_friction_nm[k] = ok;
            assert_eq!(check(a), Ok(()));
        }
        for bad in [-1e-300, 1e4f64.next_up(), f64::NAN] {
            let mut a = base;
            a.viscous_friction_nms[k] = bad;
            assert_eq!(check(a), Err(format!("plant.viscous_friction_nms[{k}]")));
            let mut b = base;
            b.coulomb_friction_nm[k] = bad;
            assert_eq!(check(b), Err(format!("plant.coulomb_friction_nm[{k}]")));
        }
        for ok in [0.0, 5.0, f64::INFINITY] {
            let mut a = ActuatorParams::default();
            a.torque_limit_nm[k] = ok;
            assert!(a.validate().is_ok());
        }
        for bad in [-1e-300, f64::NAN, f64::NEG_INFINITY] {
            let mut a = ActuatorParams::default();
            a.torque_limit_nm[k] = bad;
            assert_eq!(
                a.validate().unwrap_err().field,
                format!("actuators.torque_limit_nm[{k}]")
            );
        }
    }
}

/// The documented run bounds: 0 < dt ≤ T_c with at most MAX_SUBSTEPS steps per walking
/// step; 1 ≤ steps ≤ MAX_STEPS; 0 < max speed ≤ MAX_JOINT_SPEED; |q₀| ≤ 360°;
/// |q̇₀| ≤ max speed. dt is rounded down so that a whole number of steps fills T_c.
#[test]
fn run_bounds_are_exact() {
    let tc = 1.0;
    let check = |p: SimParams| p.validate(tc).map_err(|e| e.field);
    let base = SimParams::default();
    for ok in [tc, 0.001, tc / 1e7] {
        assert_eq!(check(SimParams { dt_s: ok, ..base }), Ok(()), "dt = {ok}");
    }
    for bad in [0.0, -0.001, tc.next_up(), f64::NAN] {
        assert_eq!(
            check(SimParams { dt_s: bad, ..base }),
            Err("simulation.dt_s".into()),
            "dt = {bad}"
        );
    }
    for ok in [1, MAX_STEPS] {
        assert_eq!(check(SimParams { steps: ok, ..base }), Ok(()));
    }
    for bad in [0, MAX_STEPS + 1] {
        assert_eq!(
            check(SimParams { steps: bad, ..base }),
            Err("simulation.steps".into())
        );
    }
    let speed = |v: f64| {
        let mut p = base;
        p.max_joint_speed_radps = v;
        check(p)
    };
    assert_eq!(speed(MAX_JOINT_SPEED_RADPS), Ok(()));
    for bad in [0.0, -1.0, MAX_JOINT_SPEED_RADPS.next_up(), f64::NAN] {
        assert_eq!(
            speed(bad),
            Err("simulation.max_joint_speed_radps".into()),
            "{bad}"
        );
    }
    for k in [0, 4] {
        for ok in [MAX_INITIAL_ANGLE_DEG, -MAX_INITIAL_ANGLE_DEG] {
            let mut p = base;
            p.initial_q_deg[k] = ok;
            assert_eq!(check(p), Ok(()));
        }
        for bad in [MAX_INITIAL_ANGLE_DEG.next_up(), f64::NAN, f64::INFINITY] {
            let mut p = base;
            p.initial_q_deg[k] = bad;
            assert_eq!(check(p), Err(format!("simulation.initial_q_deg[{k}]")));
        }
        for ok in [100.0, -100.0] {
            let mut p = base;
            p.initial_q_dot_radps[k] = ok;
            assert_eq!(check(p), Ok(()));
        }
        for bad in [100f64.next_up(), -100f64.next_up(), f64::NAN] {
            let mut p = base;
            p.initial_q_dot_radps[k] = bad;
            assert_eq!(
                check(p),
                Err(format!("simulation.initial_q_dot_radps[{k}]"))
            );
        }
    }
    // a whole number n of steps fills T_c, with the dt used at most the one asked for
    for (t, dt) in [
        (1.0, 0.001),
        (1.0, 0.003),
        (0.7, 0.0001),
        (2.0, 2.0),
        (1.0, 0.3),
    ] {
        let n = substeps_per_step(t, dt);
        assert!(
            t / n as f64 <= dt * (1.0 + 1e-12),
            "T = {t}, dt = {dt}: n = {n}"
        );
        assert!(
            n == 1 || t / (n - 1) as f64 > dt,
            "T = {t}, dt = {dt}: n = {n} is not the least"
        );
    }
    // absurd values saturate instead of overflowing or wrapping
    assert_eq!(substeps_per_step(1.0, 1e-300), usize::MAX);
    assert_eq!(substeps_per_step(1.0, 0.0), usize::MAX);
    assert_eq!(substeps_per_step(1.0, f64::NAN), 1);
    assert_eq!(substeps_per_step(1.0, 1e300), 1);
}

/// Relabeling (eq. 13) moves every per-leg plant parameter with its leg: the link
/// errors swap links 1↔5 and 2↔4, the joint frictions knee↔knee and hip↔hip with the
/// ankle kept, and relabeling twice gives the plant back.
#[test]
fn relabeling_moves_the_plant_parameters_with_their_legs() {
    let p = gaitlab_sim::PlantParams {
        payload_kg: 3.0,
        payload_height_m: 0.2,
        mass_error_pct: [1.0, 2.0, 3.0, 4.0, 5.0],
        inertia_error_pct: [6.0, 7.0, 8.0, 9.0, 10.0],
        viscous_friction_nms: [0.1, 0.2, 0.3, 0.4, 0.5],
        coulomb_friction_nm: [1.1, 1.2, 1.3, 1.4, 1.5],
    };
    let r = p.relabeled();
    assert_eq!(r.mass_error_pct, [5.0, 4.0, 3.0, 2.0, 1.0]);
    assert_eq!(r.inertia_error_pct, [10.0, 9.0, 8.0, 7.0, 6.0]);
    assert_eq!(r.viscous_friction_nms, [0.1, 0.5, 0.4, 0.3, 0.2]);
    assert_eq!(r.coulomb_friction_nm, [1.1, 1.5, 1.4, 1.3, 1.2]);
    assert_eq!((r.payload_kg, r.payload_height_m), (3.0, 0.2));
    assert_eq!(r.relabeled(), p);
}

/// A new run length and divergence bound are both taken, and a bad one is refused
/// with the field, keeping the old.
#[test]
fn run_limits_are_set_together_and_checked() {
    let config = gaitlab_sim::Config::default();
    let mut sim = gaitlab_sim::Simulation::from_config(&config).unwrap();
    sim.set_run_limits(7, 123.0).unwrap();
    assert_eq!(
        (sim.params().steps, sim.params().max_joint_speed_radps),
        (7, 123.0)
    );
    assert_eq!(sim.params().dt_s, config.simulation.dt_s, "dt is kept");
    let e = sim.set_run_limits(0, 50.0).unwrap_err();
    assert!(e.field.contains("steps"), "{e}");
    assert_eq!(sim.params().steps, 7);
}
