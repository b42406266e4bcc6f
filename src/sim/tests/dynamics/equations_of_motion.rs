//! D, C and G against the Lagrangian (random states), and the printed Appendix B.

use super::*;

/// COM Jacobians ∂p_COMᵢ/∂θⱼ of eq. (2), exact: each coordinate of eq. (2) is
/// a sin θⱼ + b cos θⱼ + (terms free of θⱼ), whose derivative a cos θⱼ − b sin θⱼ is
/// the central difference with the step π/2 (sin(π/2) = 1, no truncation error).
fn com_jacobian(m: &BipedModel, t: &[f64; N]) -> [[[f64; 2]; N]; N] {
    let h = std::f64::consts::FRAC_PI_2;
    let mut jac = [[[0.0; 2]; N]; N];
    for j in 0..N {
        let mut a = *t;
        a[j] += h;
        let mut b = *t;
        b[j] -= h;
        let (pa, pb) = (com_eq2(m, &a), com_eq2(m, &b));
        for i in 0..N {
            jac[i][j] = [(pa[i][0] - pb[i][0]) / 2.0, (pa[i][1] - pb[i][1]) / 2.0];
        }
    }
    jac
}

/// f′(0) by Richardson extrapolation of central differences: D(h) = f′ + f‴h²/6 +
/// O(h⁴), so (4 D(h/2) − D(h)) / 3 = f′ − f⁽⁵⁾h⁴/480 + O(h⁶).
fn richardson(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    let d = |h: f64| (f(h) - f(-h)) / (2.0 * h);
    (4.0 * d(h / 2.0) - d(h)) / 3.0
}

/// COM velocities vᵢ = Σⱼ ∂pᵢ/∂θⱼ θ̇ⱼ (exactly linear in θ̇).
fn com_velocities(m: &BipedModel, t: &[f64; N], w: &[f64; N]) -> [[f64; 2]; N] {
    let jac = com_jacobian(m, t);
    std::array::from_fn(|i| {
        let mut v = [0.0; 2];
        for j in 0..N {
            v[0] += jac[i][j][0] * w[j];
            v[1] += jac[i][j][1] * w[j];
        }
        v
    })
}

/// Lagrangian L = K − P, written from eq. (2) and eq. (53) only.
fn lagrangian(m: &BipedModel, t: &[f64; N], w: &[f64; N]) -> f64 {
    let v = com_velocities(m, t, w);
    let mut k = 0.0;
    for i in 0..N {
        k += 0.5 * m.links[i].mass_kg * (v[i][0] * v[i][0] + v[i][1] * v[i][1])
            + 0.5 * m.links[i].inertia_kgm2 * w[i] * w[i];
    }
    let p: f64 = com_eq2(m, t)
        .iter()
        .zip(&m.links)
        .map(|(c, l)| m.gravity_mps2 * l.mass_kg * c[1])
        .sum();
    k - p
}

/// Generalized momentum ∂L/∂θ̇ⱼ = Σᵢ mᵢ vᵢ·∂pᵢ/∂θⱼ + Iⱼ θ̇ⱼ.
fn momentum(m: &BipedModel, t: &[f64; N], w: &[f64; N]) -> [f64; N] {
    let jac = com_jacobian(m, t);
    let v = com_velocities(m, t, w);
    std::array::from_fn(|j| {
        (0..N)
            .map(|i| m.links[i].mass_kg * (v[i][0] * jac[i][j][0] + v[i][1] * jac[i][j][1]))
            .sum::<f64>()
            + m.links[j].inertia_kgm2 * w[j]
    })
}

fn rates() -> impl Strategy<Value = [f64; N]> {
    prop::array::uniform5(-4.0f64..4.0)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// D is symmetric positive definite at any posture.
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(theta in angles()) {
        let model = BipedModel::paper();
        let d = model.dynamics_theta(&theta, &[0.0; N]).mass_matrix;
        prop_assert!((d - d.transpose()).abs().max() < 1e-12);
        let eig = d.symmetric_eigenvalues();
        prop_assert!(eig.min() > 1e-3, "min eigenvalue {}", eig.min());
        // and in relative angles too
        let dq = model.dynamics_q(&coords::q_from_theta(&theta), &[0.0; N]).mass_matrix;
        prop_assert!((dq - dq.transpose()).abs().max() < 1e-12);
        prop_assert!(dq.symmetric_eigenvalues().min() > 1e-4);
    }

    /// Ḋ − 2C is skew-symmetric (Ḋ by central differences along θ̇).
    #[test]
    fn d_dot_minus_2c_is_skew_symmetric(theta in angles(), w in rates()) {
        let model = BipedModel::paper();
        let h = 1e-6;
        let plus: [f64; N] = std::array::from_fn(|i| theta[i] + h * w[i]);
        let minus: [f64; N] = std::array::from_fn(|i| theta[i] - h * w[i]);
        let d_dot = (model.dynamics_theta(&plus, &w).mass_matrix
            - model.dynamics_theta(&minus, &w).mass_matrix) / (2.0 * h);
        let n = d_dot - 2.0 * model.dynamics_theta(&theta, &w).coriolis_matrix;
        prop_assert!((n + n.transpose()).abs().max() < 1e-6, "{}", n + n.transpose());
        // the same holds in relative coordinates (T is constant)
        let q = coords::q_from_theta(&theta);
        let qd = coords::q_from_theta(&w);
        let qp: [f64; N] = std::array::from_fn(|i| q[i] + h * qd[i]);
        let qm: [f64; N] = std::array::from_fn(|i| q[i] - h * qd[i]);
        let dq_dot = (model.dynamics_q(&qp, &qd).mass_matrix - model.dynamics_q(&qm, &qd).mass_matrix) / (2.0 * h);
        let nq = dq_dot - 2.0 * model.dynamics_q(&q, &qd).coriolis_matrix;
        prop_assert!((nq + nq.transpose()).abs().max() < 1e-5);
    }

    /// The Euler-Lagrange residual d/dt ∂L/∂θ̇ − ∂L/∂θ of an independently written
    /// Lagrangian equals D θ̈ + C θ̇ + G. The COM Jacobians are exact, the two outer
    /// derivatives Richardson-extrapolated with h = 1e-3: truncation f⁽⁵⁾h⁴/480 (1.3e-5
    /// N·m measured at h = 1e-2, so about 1e-9 N·m here) and rounding about
    /// 1e-16 · |L| / h ≈ 1e-10 N·m for |L| ~ 1e3 J; measured below 1e-8 N·m over the
    /// cases, so 1e-6 N·m holds with margin and an error of 0.01 N·m in any component
    /// of D θ̈ + C θ̇ + G fails by four orders of magnitude.
    #[test]
    fn equations_of_motion_match_the_lagrangian(theta in angles(), w in rates(), acc in prop::array::uniform5(-10.0f64..10.0)) {
        let model = BipedModel::paper();
        let h = 1e-3;
        // along θ(t) = θ + θ̇ t + ½ θ̈ t²
        let p_at = |t: f64, j: usize| -> f64 {
            let th: [f64; N] = std::array::from_fn(|i| theta[i] + w[i] * t + 0.5 * acc[i] * t * t);
            let om: [f64; N] = std::array::from_fn(|i| w[i] + acc[i] * t);
            momentum(&model, &th, &om)[j]
        };
        let residual: [f64; N] = std::array::from_fn(|j| {
            let dp_dt = richardson(|t| p_at(t, j), h);
            let dl_dtheta = richardson(|e| {
                let mut a = theta;
                a[j] += e;
                lagrangian(&model, &a, &w)
            }, h);
            dp_dt - dl_dtheta
        });
        let dy = model.dynamics_theta(&theta, &w);
        let lhs = dy.mass_matrix * Vector5::from_column_slice(&acc)
            + dy.coriolis_matrix * Vector5::from_column_slice(&w) + dy.gravity;
        for j in 0..N {
            prop_assert!((lhs[j] - residual[j]).abs() < 1e-6,
                "joint {j}: D θ̈ + C θ̇ + G = {} but the Lagrangian gives {} (off by {:e})",
                lhs[j], residual[j], lhs[j] - residual[j]);
        }
    }

    /// D_q = T⁻ᵀ D T⁻¹ (eq. 11a): the kinetic energy is the same in both coordinates,
    /// and D_q is the Hessian of K(q̇).
    #[test]
    fn relative_mass_matrix_is_the_congruence(theta in angles(), w in rates()) {
        let model = BipedModel::paper();
        let q = coords::q_from_theta(&theta);
        let qd = coords::q_from_theta(&w);
        let dq = model.dynamics_q(&q, &qd);
        let ti = t_theta_q();
        let d = model.dynamics_theta(&theta, &w);
        prop_assert!((dq.mass_matrix - ti.transpose() * d.mass_matrix * ti).abs().max() < 1e-10);
        let qv = Vector5::from_column_slice(&qd);
        let k_q = 0.5 * qv.dot(&(dq.mass_matrix * qv));
        prop_assert!((k_q - model.kinetic_energy(&theta, &w)).abs() < 1e-9 * (1.0 + k_q));
        // G_q = ∂P/∂q by central differences
        let h = 1e-6;
        for i in 0..N {
            let mut a = q; a[i] += h;
            let mut b = q; b[i] -= h;
            let fd = (model.potential_energy(&coords::theta_from_q(&a))
                - model.potential_energy(&coords::theta_from_q(&b))) / (2.0 * h);
            prop_assert!((fd - dq.gravity[i]).abs() < 1e-6 * (1.0 + fd.abs()));
        }
    }

    /// C equals the Christoffel-symbol construction of eq. (64)-(65), evaluated with
    /// numerical derivatives of D.
    #[test]
    fn coriolis_matrix_is_built_from_christoffel_symbols(theta in angles(), w in rates()) {
        let model = BipedModel::paper();
        let h = 1e-6;
        let dd: Vec<Matrix5<f64>> = (0..N).map(|k| {
            let mut a = theta; a[k] += h;
            let mut b = theta; b[k] -= h;
            (model.dynamics_theta(&a, &w).mass_matrix - model.dynamics_theta(&b, &w).mass_matrix) / (2.0 * h)
        }).collect();
        let c = model.dynamics_theta(&theta, &w).coriolis_matrix;
        for i in 0..N {
            for j in 0..N {
                let cij: f64 = (0..N).map(|k| 0.5 * (dd[k][(i, j)] + dd[j][(i, k)] - dd[i][(j, k)]) * w[k]).sum();
                prop_assert!((cij - c[(i, j)]).abs() < 1e-6, "C[{i}][{j}] = {} vs {}", c[(i, j)], cij);
            }
        }
    }

    /// The integrator's fast path (D and C θ̇ + G without forming C) equals the
    /// full matrices.
    #[test]
    fn fast_equation_terms_equal_the_full_matrices(theta in angles(), w in rates()) {
        let model = BipedModel::paper();
        let full = model.dynamics_theta(&theta, &w);
        let fast = model.eom_terms(&theta, &w);
        prop_assert!((full.mass_matrix - fast.mass_matrix).abs().max() < 1e-12);
        let bias = full.coriolis_matrix * Vector5::from(w) + full.gravity;
        prop_assert!((bias - fast.bias).abs().max() < 1e-10, "{} vs {}", bias, fast.bias);
    }

    /// Forward dynamics in θ and in q agree: q̈ = T θ̈ under τ_θ = Tᵀ τ_q.
    #[test]
    fn forward_dynamics_agree_in_both_coordinates(theta in angles(), w in rates(), tau in prop::array::uniform5(-50.0f64..50.0)) {
        let model = BipedModel::paper();
        let tt = coords::tau_theta_from_q(&tau);
        let a_theta = model.forward_dynamics_theta(&theta, &w, &tt).unwrap();
        let a_q = model.forward_dynamics_q(&coords::q_from_theta(&theta), &coords::q_from_theta(&w), &tau).unwrap();
        let mapped = coords::q_from_theta(&a_theta);
        for i in 0..N {
            prop_assert!((mapped[i] - a_q[i]).abs() < 1e-8 * (1.0 + a_q[i].abs()));
        }
        // and τ_q = T⁻ᵀ τ_θ inverts τ_θ = Tᵀ τ_q
        let back = coords::tau_q_from_theta(&tt);
        for i in 0..N { prop_assert!((back[i] - tau[i]).abs() < 1e-12 * (1.0 + tau[i].abs())); }
    }
}

/// The printed D (eq. 70-74) is right; the printed G (eq. 80) and C₁₃ (eq. 75) are not.
#[test]
fn printed_appendix_b_entries_where_they_hold_and_where_they_do_not() {
    let model = BipedModel::paper();
    let theta = [0.2, -0.4, 0.15, 0.5, -0.3];
    let w = [1.0, -0.5, 0.7, 2.0, -1.5];
    let dy = model.dynamics_theta(&theta, &w);
    let [m1, m2, m3, m4, m5] = model.links.map(|k| k.mass_kg);
    let [l1, l2, _, l4, l5] = model.links.map(|k| k.length_m);
    let [d1, d2, d3, d4, d5] = model.links.map(|k| k.com_m);
    let [i1, i2, i3, i4, i5] = model.links.map(|k| k.inertia_kgm2);
    let [t1, t2, t3, t4, t5] = theta;
    let g = 9.8;
    let printed_d = [
        [
            i1 + l1 * l1 * (m2 + m3 + m4 + m5) + d1 * d1 * m1,
            l1 * (t1 - t2).cos() * (l2 * (m3 + m4 + m5) + d2 * m2),
            l1 * d3 * m3 * (t1 - t3).cos(),
            l1 * (t1 + t4).cos() * (l4 * m4 + l4 * m5 - d4 * m4),
            l1 * m5 * (t1 + t5).cos() * (l5 - d5),
        ],
        [
            0.0,
            i2 + l2 * l2 * (m3 + m4 + m5) + d2 * d2 * m2,
            l2 * d3 * m3 * (t2 - t3).cos(),
            l2 * (t2 + t4).cos() * (l4 * m4 + l4 * m5 - d4 * m4),
            l2 * m5 * (t2 + t5).cos() * (l5 - d5),
        ],
        [0.0, 0.0, m3 * d3 * d3 + i3, 0.0, 0.0],
        [
            0.0,
            0.0,
            0.0,
            i4 + l4 * l4 * m4 + l4 * l4 * m5 + d4 * d4 * m4 - 2.0 * l4 * d4 * m4,
            l4 * m5 * (t4 - t5).cos() * (l5 - d5),
        ],
        [
            0.0,
            0.0,
            0.0,
            0.0,
            m5 * l5 * l5 - 2.0 * m5 * l5 * d5 + m5 * d5 * d5 + i5,
        ],
    ];
    for i in 0..N {
        for j in i..N {
            assert_relative_eq!(dy.mass_matrix[(i, j)], printed_d[i][j], epsilon = 1e-12);
            assert_relative_eq!(dy.mass_matrix[(j, i)], printed_d[i][j], epsilon = 1e-12);
        }
    }
    // G₁ as printed has L₁·m₅ inside the bracket; the derivation has m₅.
    let g1_printed = -g * t1.sin() * (l1 * (m2 + m3 + m4 + l1 * m5) + d1 * m1);
    let g1_derived = -g * t1.sin() * (l1 * (m2 + m3 + m4 + m5) + d1 * m1);
    assert_relative_eq!(dy.gravity[0], g1_derived, epsilon = 1e-12);
    assert!((dy.gravity[0] - g1_printed).abs() > 1.0);
    // G₃ as printed has m₂; the derivation has m₃.
    assert_relative_eq!(dy.gravity[2], -d3 * g * m3 * t3.sin(), epsilon = 1e-12);
    assert!((dy.gravity[2] - (-d3 * g * m2 * t3.sin())).abs() > 1.0);
    assert_relative_eq!(
        dy.gravity[1],
        -g * t2.sin() * (l2 * (m3 + m4 + m5) + d2 * m2),
        epsilon = 1e-12
    );
    assert_relative_eq!(
        dy.gravity[3],
        g * t4.sin() * (l4 * m4 + l4 * m5 - d4 * m4),
        epsilon = 1e-12
    );
    assert_relative_eq!(
        dy.gravity[4],
        g * m5 * t5.sin() * (l5 - d5),
        epsilon = 1e-12
    );
    // C₁₂ as printed holds; C₁₃ holds with m₃, not the printed m₂.
    let c12 = l1 * w[1] * (t1 - t2).sin() * (l2 * (m3 + m4 + m5) + d2 * m2);
    assert_relative_eq!(dy.coriolis_matrix[(0, 1)], c12, epsilon = 1e-12);
    let c13 = l1 * d3 * m3 * w[2] * (t1 - t3).sin();
    assert_relative_eq!(dy.coriolis_matrix[(0, 2)], c13, epsilon = 1e-12);
    assert!((dy.coriolis_matrix[(0, 2)] - l1 * d3 * m2 * w[2] * (t1 - t3).sin()).abs() > 0.1);
    let c45 = l4 * m5 * w[4] * (t4 - t5).sin() * (l5 - d5);
    assert_relative_eq!(dy.coriolis_matrix[(3, 4)], c45, epsilon = 1e-12);
    let c14 = -l1 * w[3] * (t1 + t4).sin() * (l4 * (m4 + m5) - d4 * m4);
    assert_relative_eq!(dy.coriolis_matrix[(0, 3)], c14, epsilon = 1e-12);
}
