//! A push at the hip: an impulse on the pinned biped (the app's Ctrl+drag).
//!
//! The hip is p_h = p_a + L₁e₁(θ₁) + L₂e₂(θ₂) over the stance shank and thigh (eq. 2's
//! directions eⱼ; the ankle p_a pinned), so its velocity is J_h θ̇ with
//! J_h = [L₁e′₁  L₂e′₂  0  0  0] and e′ⱼ = ∂eⱼ/∂θⱼ. Over the instant of a push only its
//! impulse P (N·s, x forward, y up) and the pin's are impulsive (gravity, the joint
//! torques and the disturbance are finite), and the pin's does no work on the θ's, so
//! integrating D(θ) θ̈ + C θ̇ + G = τ + J_hᵀ F over the instant gives
//!
//! ```text
//! D(θ) (θ̇⁺ − θ̇⁻) = J_hᵀ P,     θ̇⁺ = θ̇⁻ + D⁻¹ J_hᵀ P,
//! ```
//!
//! θ unchanged. Its laws, each tested: the hip's velocity changes by Λ⁻¹ P with
//! Λ⁻¹ = J_h D⁻¹ J_hᵀ (symmetric, positive definite); the angular momentum about the
//! ankle by the moment of the impulse, (p_h − p_a) × P; the kinetic energy by
//! P · v_h⁻ + ½ Pᵀ Λ⁻¹ P. The paper has no push: this is the lab's.

use nalgebra::{SMatrix, SVector};

use super::impact::direction_rates;
use super::model::{BipedModel, N};

/// J_h(θ): the hip's velocity J_h θ̇ (m/s) of the pinned biped.
pub fn hip_jacobian(model: &BipedModel, theta: &[f64; N]) -> SMatrix<f64, 2, N> {
    let mut j = SMatrix::<f64, 2, N>::zeros();
    let de = direction_rates(theta);
    for link in [0, 1] {
        let l = model.links[link].length_m;
        j[(0, link)] = l * de[link][0];
        j[(1, link)] = l * de[link][1];
    }
    j
}

/// θ̇⁺ after an impulse `impulse_ns` (N·s, x forward, y up) on the hip at θ, θ̇⁻
/// (absolute angles, rad and rad/s); `None` where D(θ) is not positive definite (a
/// state that is no longer finite).
pub fn hip_push(
    model: &BipedModel,
    theta: &[f64; N],
    theta_dot: &[f64; N],
    impulse_ns: [f64; 2],
) -> Option<[f64; N]> {
    let d = model.dynamics_theta(theta, &[0.0; N]).mass_matrix;
    let j = hip_jacobian(model, theta);
    let p = SVector::<f64, 2>::from(impulse_ns);
    let change = d.cholesky()?.solve(&(j.transpose() * p));
    Some(std::array::from_fn(|i| theta_dot[i] + change[i]))
}

#[cfg(test)]
#[path = "push_tests.rs"]
mod tests;
