//! Absolute angles θ and relative joint angles q (eq. 6, 8, 10, 11), and the
//! relabeling of the legs at the end of a step (eq. 12, 13).
//!
//! q₀ = θ₁ (ankle), q₁ = θ₁ − θ₂ (stance knee), q₂ = θ₂ − θ₃ (stance hip),
//! q₃ = θ₃ + θ₄ (swing hip), q₄ = θ₄ − θ₅ (swing knee).

use nalgebra::Matrix5;

use super::model::N;

/// T_qθ of eq. (8): q = T_qθ θ.
pub fn t_q_theta() -> Matrix5<f64> {
    Matrix5::new(
        1.0, 0.0, 0.0, 0.0, 0.0, //
        1.0, -1.0, 0.0, 0.0, 0.0, //
        0.0, 1.0, -1.0, 0.0, 0.0, //
        0.0, 0.0, 1.0, 1.0, 0.0, //
        0.0, 0.0, 0.0, 1.0, -1.0,
    )
}

/// T_qθ⁻¹: θ = T_qθ⁻¹ q (the relations printed above eq. 12).
pub fn t_theta_q() -> Matrix5<f64> {
    Matrix5::new(
        1.0, 0.0, 0.0, 0.0, 0.0, //
        1.0, -1.0, 0.0, 0.0, 0.0, //
        1.0, -1.0, -1.0, 0.0, 0.0, //
        -1.0, 1.0, 1.0, 1.0, 0.0, //
        -1.0, 1.0, 1.0, 1.0, -1.0,
    )
}

/// Relabeling matrix of eq. (13): q(0) of the next step = R q(T) of the previous one.
/// It swaps the legs (link 1 ↔ 5, 2 ↔ 4) and R² = I.
pub fn relabel_matrix() -> Matrix5<f64> {
    Matrix5::new(
        1.0, -1.0, -1.0, -1.0, 1.0, //
        0.0, 0.0, 0.0, 0.0, 1.0, //
        0.0, 0.0, 0.0, -1.0, 0.0, //
        0.0, 0.0, -1.0, 0.0, 0.0, //
        0.0, 1.0, 0.0, 0.0, 0.0,
    )
}

/// q = T_qθ θ (also for velocities and accelerations).
pub fn q_from_theta(theta: &[f64; N]) -> [f64; N] {
    let t = theta;
    [t[0], t[0] - t[1], t[1] - t[2], t[2] + t[3], t[3] - t[4]]
}

/// θ = T_qθ⁻¹ q (also for velocities and accelerations).
pub fn theta_from_q(q: &[f64; N]) -> [f64; N] {
    let t1 = q[0];
    let t2 = t1 - q[1];
    let t3 = t2 - q[2];
    let t4 = q[3] - t3;
    let t5 = t4 - q[4];
    [t1, t2, t3, t4, t5]
}

/// τ_θ = T_qθᵀ τ_q (eq. 10), written out (T_qθ is sparse; equal to the matrix
/// product, tested).
#[inline]
pub fn tau_theta_from_q(tau_q: &[f64; N]) -> [f64; N] {
    let t = tau_q;
    [t[0] + t[1], -t[1] + t[2], -t[2] + t[3], t[3] + t[4], -t[4]]
}

/// τ_q = T_qθ⁻ᵀ τ_θ (eq. 10), written out (equal to the matrix product, tested).
#[inline]
pub fn tau_q_from_theta(tau_theta: &[f64; N]) -> [f64; N] {
    let t = tau_theta;
    [
        t[0] + t[1] + t[2] - t[3] - t[4],
        -t[1] - t[2] + t[3] + t[4],
        -t[2] + t[3] + t[4],
        t[3] + t[4],
        -t[4],
    ]
}

/// Relabels a relative-angle vector at the end of a step, eq. (13).
pub fn relabel(q: &[f64; N]) -> [f64; N] {
    [q[0] - q[1] - q[2] - q[3] + q[4], q[4], -q[3], -q[2], q[1]]
}

/// Relabels absolute angles: θ₁ ← −θ₅, θ₂ ← −θ₄, θ₃ ← θ₃, θ₄ ← −θ₂, θ₅ ← −θ₁.
pub fn relabel_theta(theta: &[f64; N]) -> [f64; N] {
    [-theta[4], -theta[3], theta[2], -theta[1], -theta[0]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector5;

    #[test]
    fn written_out_torque_maps_equal_the_matrix_products() {
        let x = [1.25, -0.5, 3.0, 0.75, -2.0];
        let v = Vector5::from_column_slice(&x);
        let a = t_q_theta().transpose() * v;
        let b = t_theta_q().transpose() * v;
        assert_eq!(tau_theta_from_q(&x), [a[0], a[1], a[2], a[3], a[4]]);
        assert_eq!(tau_q_from_theta(&x), [b[0], b[1], b[2], b[3], b[4]]);
    }
}
