//! The gait's polynomials meet their boundary conditions.

use super::*;

/// Every polynomial meets each boundary condition it claims (eq. 15-22), and X_SL
/// meets X(T_F) = X_F (eq. 18a) for the defaults.
#[test]
fn polynomials_meet_their_boundary_conditions() {
    let g = paper_gait();
    let p = GaitParams::default();
    let tc = p.step_period_s;
    let eps = 1e-12;
    // eq. (15), (17), (19): X_SL
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(0.0, 0),
        -p.step_length_m / 2.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(tc, 0),
        p.step_length_m / 2.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(0.0, 1),
        0.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().swing_x.eval(tc, 1),
        0.0,
        epsilon = eps
    );
    assert_eq!(
        g.polynomial().unwrap().swing_x.coeffs.len(),
        4,
        "X_SL is a cubic (eq. 14a)"
    );
    // eq. (18a), met by the cubic for T_F = T_c/2, X_F = 0
    assert_relative_eq!(
        g.polynomial()
            .unwrap()
            .swing_x
            .eval(p.max_clearance_time_s, 0),
        p.max_clearance_x_m,
        epsilon = eps
    );
    // eq. (16)-(19): Y_SL
    assert_eq!(
        g.polynomial().unwrap().swing_y.coeffs.len(),
        6,
        "Y_SL is a quintic (eq. 14b)"
    );
    for (t, d, v) in [
        (0.0, 0, 0.0),
        (tc, 0, 0.0),
        (0.0, 1, 0.0),
        (tc, 1, 0.0),
        (p.max_clearance_time_s, 0, p.max_clearance_m),
        (p.max_clearance_time_s, 1, 0.0),
    ] {
        assert_relative_eq!(g.polynomial().unwrap().swing_y.eval(t, d), v, epsilon = eps);
    }
    // H_F is the maximum clearance
    let max_y = times(tc, 1000)
        .map(|t| g.polynomial().unwrap().swing_y.eval(t, 0))
        .fold(f64::MIN, f64::max);
    assert_relative_eq!(max_y, p.max_clearance_m, epsilon = 1e-9);
    // eq. (21): X_hip; eq. (22): Y_hip constant
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(0.0, 0),
        -p.hip_half_travel_m,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(tc, 0),
        p.hip_half_travel_m,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(0.0, 1),
        0.0,
        epsilon = eps
    );
    assert_relative_eq!(
        g.polynomial().unwrap().hip_x.eval(tc, 1),
        0.0,
        epsilon = eps
    );
    for t in times(tc, 50) {
        let (hip, _) = g.cartesian(t);
        assert_eq!(hip[0][1], p.hip_height_m);
        assert_eq!(hip[1][1], 0.0);
    }
}

/// A quintic through asymmetric conditions still meets them (the fit is general).
#[test]
fn polynomial_fit_is_exact_for_other_conditions() {
    let conds = [
        Condition::new(0.0, 0, 0.0),
        Condition::new(0.8, 0, 0.0),
        Condition::new(0.0, 1, 0.0),
        Condition::new(0.8, 1, 0.0),
        Condition::new(0.3, 0, 0.07),
        Condition::new(0.3, 1, 0.0),
    ];
    let p = Polynomial::fit(&conds).unwrap();
    for c in conds {
        assert_relative_eq!(p.eval(c.t, c.derivative), c.value, epsilon = 1e-12);
    }
    // the derivative of the evaluation is the evaluation of the derivative
    let h = 1e-6;
    let fd = (p.eval(0.5 + h, 0) - p.eval(0.5 - h, 0)) / (2.0 * h);
    assert_relative_eq!(fd, p.eval(0.5, 1), epsilon = 1e-8);
}
