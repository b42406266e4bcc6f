//! The LDLᵀ solve: backward stability, and the row of a bad pivot.

use super::*;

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
