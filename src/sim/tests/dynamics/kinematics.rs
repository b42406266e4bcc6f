//! The kinematics of eq. (2) and (4), and the coordinate maps.

use super::*;

fn arr(v: &Vector5<f64>) -> [f64; N] {
    [v[0], v[1], v[2], v[3], v[4]]
}

/// Eq. (2) and the model's coefficient table give the same COMs; eq. (4) the same tip.
#[test]
fn kinematics_follow_eq_2_and_4() {
    let model = BipedModel::paper();
    let theta = [0.3, -0.5, 0.1, 0.7, -0.2];
    let a = model.com_positions(&theta);
    let b = com_eq2(&model, &theta);
    for i in 0..N {
        assert_relative_eq!(a[i][0], b[i][0], epsilon = 1e-15);
        assert_relative_eq!(a[i][1], b[i][1], epsilon = 1e-15);
    }
    let (s, c) = (theta.map(f64::sin), theta.map(f64::cos));
    let tip = model.swing_tip(&theta);
    assert_relative_eq!(
        tip[0],
        0.37 * s[0] + 0.52 * s[1] + 0.52 * s[3] + 0.37 * s[4],
        epsilon = 1e-15
    );
    assert_relative_eq!(
        tip[1],
        0.37 * c[0] + 0.52 * c[1] - 0.52 * c[3] - 0.37 * c[4],
        epsilon = 1e-15
    );
}

/// T_qθ and its inverse; R² = I for the relabeling (eq. 13).
#[test]
fn coordinate_maps_invert() {
    let t = t_q_theta();
    assert!((t * t_theta_q() - Matrix5::identity()).abs().max() < 1e-15);
    let r = coords::relabel_matrix();
    assert!((r * r - Matrix5::identity()).abs().max() < 1e-15);
    let q = [0.1, 0.2, -0.3, 0.4, 0.5];
    let twice = coords::relabel(&coords::relabel(&q));
    let by_matrix = arr(&(r * Vector5::from_column_slice(&q)));
    for i in 0..N {
        assert_relative_eq!(twice[i], q[i], epsilon = 1e-15);
        assert_relative_eq!(by_matrix[i], coords::relabel(&q)[i], epsilon = 1e-15);
    }
    // eq. (13) is the absolute-angle swap θ₁ ↔ −θ₅, θ₂ ↔ −θ₄ seen through T.
    let via_theta = coords::q_from_theta(&coords::relabel_theta(&coords::theta_from_q(&q)));
    for i in 0..N {
        assert_relative_eq!(via_theta[i], coords::relabel(&q)[i], epsilon = 1e-15);
    }
}
