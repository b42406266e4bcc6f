//! The unrolled LDLᵀ solve: against nalgebra's Cholesky, and an indefinite matrix refused.

use super::*;

proptest! {
    /// The unrolled LDLᵀ solve agrees with nalgebra's Cholesky on the inertia matrices
    /// of random states, and D x = b holds.
    #[test]
    fn ldlt_solve_matches_nalgebra(theta in angles(), b in prop::array::uniform5(-100.0f64..100.0)) {
        let model = BipedModel::paper();
        let d = model.dynamics_theta(&theta, &[0.0; N]).mass_matrix;
        let bv = Vector5::from_column_slice(&b);
        let x = gaitlab_sim::dynamics::solve_spd(&d, &bv).unwrap();
        let reference = d.cholesky().unwrap().solve(&bv);
        let residual = d * Vector5::from_column_slice(&x) - bv;
        for i in 0..N {
            prop_assert!((x[i] - reference[i]).abs() <= 1e-10 * (1.0 + reference[i].abs()));
            prop_assert!(residual[i].abs() <= 1e-9 * (1.0 + b[i].abs()));
        }
    }
}

/// A matrix that is not positive definite is refused, naming the failing row.
#[test]
fn ldlt_refuses_an_indefinite_matrix_by_row() {
    let mut d = Matrix5::<f64>::identity();
    d[(2, 2)] = -1.0;
    let e = gaitlab_sim::dynamics::solve_spd(&d, &Vector5::zeros()).unwrap_err();
    assert_eq!(e, gaitlab_sim::SimError::SingularInertia { pivot: 2 });
    // positive diagonal but indefinite: the failure shows at the second pivot
    let mut d = Matrix5::<f64>::identity();
    d[(0, 1)] = 2.0;
    d[(1, 0)] = 2.0;
    let e = gaitlab_sim::dynamics::solve_spd(&d, &Vector5::zeros()).unwrap_err();
    assert_eq!(e, gaitlab_sim::SimError::SingularInertia { pivot: 1 });
    d[(0, 1)] = f64::NAN;
    d[(1, 0)] = f64::NAN;
    assert!(gaitlab_sim::dynamics::solve_spd(&d, &Vector5::zeros()).is_err());
}
