//! Equations of motion D(θ)θ̈ + C(θ, θ̇)θ̇ + G(θ) = τ_θ (eq. 1) in absolute angles,
//! and their transformation to relative angles (eq. 7, 11).
//!
//! Derivation (Appendix A-B, redone from the kinematics rather than copied):
//! with p_COMᵢ = Σⱼ cᵢⱼ eⱼ(θⱼ), eⱼ = (sin θⱼ, sⱼ cos θⱼ), the COM velocity is
//! v_COMᵢ = Σⱼ cᵢⱼ θ̇ⱼ e′ⱼ, e′ⱼ = (cos θⱼ, −sⱼ sin θⱼ), so K = ½ θ̇ᵀ D θ̇ with
//!
//! - Dⱼₖ = Mⱼₖ (e′ⱼ·e′ₖ) + δⱼₖ Iⱼ,  e′ⱼ·e′ₖ = cos(θⱼ − sⱼsₖ θₖ),  Mⱼₖ = Σᵢ mᵢ cᵢⱼ cᵢₖ;
//! - the Christoffel symbols of eq. (65) (∂e′ⱼ/∂θⱼ = −eⱼ, e′ⱼ·eⱼ = 0) collapse in
//!   eq. (64) to Cⱼₖ = −Mⱼₖ (eₖ·e′ⱼ) θ̇ₖ, that is Cⱼₖ = Mⱼₖ sin(θⱼ − θₖ) θ̇ₖ for two
//!   links of the same orientation and −Mⱼₖ sin(θⱼ + θₖ) θ̇ₖ otherwise, Cⱼⱼ = 0;
//! - P = g Σᵢ mᵢ y_COMᵢ, Gⱼ = ∂P/∂θⱼ = −g sⱼ μⱼ sin θⱼ, μⱼ = Σᵢ mᵢ cᵢⱼ.
//!
//! Departures from the printed Appendix B (all found by the tests against the
//! Lagrangian): C₁₃, C₂₃, C₃₁, C₃₂ (eq. 75-77) print m₂ where the derivation gives m₃;
//! G₁ (eq. 80) prints L₁(m₂ + m₃ + m₄ + L₁m₅) where it is L₁(m₂ + m₃ + m₄ + m₅);
//! G₃ (eq. 80) prints m₂ where it is m₃. D (eq. 70-74) agrees with the derivation.
//! Appendix C (D_q, C_q, G_q) is not transcribed at all: those matrices are computed
//! from eq. (11) as printed, D_q = T⁻ᵀ D T⁻¹, C_q = T⁻ᵀ C T⁻¹, G_q = T⁻ᵀ G.

use nalgebra::{Matrix5, Vector5};

use super::coords;
use super::error::SimError;
use super::model::{BipedModel, N, UP};

/// D, C and G at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dynamics {
    /// Inertia matrix D (5×5, symmetric positive definite).
    pub mass_matrix: Matrix5<f64>,
    /// Coriolis/centrifugal matrix C, such that Ḋ − 2C is skew-symmetric.
    pub coriolis_matrix: Matrix5<f64>,
    /// Gravity torque vector G.
    pub gravity: Vector5<f64>,
}

impl BipedModel {
    /// D, C and G in absolute angles.
    // (θ, θ̇) => D, C, G
    pub fn dynamics_theta(&self, theta: &[f64; N], theta_dot: &[f64; N]) -> Dynamics {
        let sin = theta.map(f64::sin);
        let cos = theta.map(f64::cos);
        let mut d = Matrix5::zeros();
        let mut c = Matrix5::zeros();
        let mut g = Vector5::zeros();
        for j in 0..N {
            d[(j, j)] = self.coupling[j][j] + self.links[j].inertia_kgm2;
            g[j] = -self.gravity_mps2 * UP[j] * self.gravity_moment[j] * sin[j];
            for k in 0..N {
                if k == j {
                    continue;
                }
                let m = self.coupling[j][k];
                let sigma = UP[j] * UP[k];
                // e′ⱼ·e′ₖ and eₖ·e′ⱼ
                let dot_dd = cos[j] * cos[k] + sigma * sin[j] * sin[k];
                let dot_ed = sin[k] * cos[j] - sigma * cos[k] * sin[j];
                d[(j, k)] = m * dot_dd;
                c[(j, k)] = -m * dot_ed * theta_dot[k];
            }
        }
        Dynamics {
            mass_matrix: d,
            coriolis_matrix: c,
            gravity: g,
        }
    }

    /// D_q, C_q and G_q in relative angles, eq. (11), from q and q̇.
    // (q, q̇) => D_q, C_q, G_q
    pub fn dynamics_q(&self, q: &[f64; N], q_dot: &[f64; N]) -> Dynamics {
        let theta = coords::theta_from_q(q);
        let theta_dot = coords::theta_from_q(q_dot);
        coords::to_relative(&self.dynamics_theta(&theta, &theta_dot))
    }

    /// Kinetic energy K = ½ θ̇ᵀ D θ̇ (eq. 55), in J.
    pub fn kinetic_energy(&self, theta: &[f64; N], theta_dot: &[f64; N]) -> f64 {
        let d = self.dynamics_theta(theta, theta_dot).mass_matrix;
        let w = Vector5::from_column_slice(theta_dot);
        0.5 * w.dot(&(d * w))
    }

    /// Potential energy P = g Σ mᵢ y_COMᵢ (eq. 57, 67), in J, zero at foot level.
    pub fn potential_energy(&self, theta: &[f64; N]) -> f64 {
        let p = self.com_positions(theta);
        self.gravity_mps2
            * p.iter()
                .zip(&self.links)
                .map(|(pi, link)| link.mass_kg * pi[1])
                .sum::<f64>()
    }

    /// Total mechanical energy K + P in J, from absolute angles.
    pub fn total_energy_theta(&self, theta: &[f64; N], theta_dot: &[f64; N]) -> f64 {
        self.kinetic_energy(theta, theta_dot) + self.potential_energy(theta)
    }

    /// Total mechanical energy K + P in J, from relative angles.
    pub fn total_energy_q(&self, q: &[f64; N], q_dot: &[f64; N]) -> f64 {
        self.total_energy_theta(&coords::theta_from_q(q), &coords::theta_from_q(q_dot))
    }

    /// Forward dynamics in absolute angles: θ̈ = D⁻¹(τ_θ − Cθ̇ − G), by Cholesky.
    // (θ, θ̇, τ_θ) => θ̈
    pub fn forward_dynamics_theta(
        &self,
        theta: &[f64; N],
        theta_dot: &[f64; N],
        tau_theta: &[f64; N],
    ) -> Result<[f64; N], SimError> {
        let dyn_ = self.dynamics_theta(theta, theta_dot);
        solve_equations_of_motion(&dyn_, theta_dot, tau_theta)
    }

    /// Forward dynamics in relative angles: q̈ = D_q⁻¹(τ_q − C_q q̇ − G_q), by Cholesky.
    // (q, q̇, τ_q) => q̈
    pub fn forward_dynamics_q(
        &self,
        q: &[f64; N],
        q_dot: &[f64; N],
        tau_q: &[f64; N],
    ) -> Result<[f64; N], SimError> {
        let dyn_ = self.dynamics_q(q, q_dot);
        solve_equations_of_motion(&dyn_, q_dot, tau_q)
    }
}

/// Solves D x = τ − C v − G with a Cholesky factorisation of D.
pub fn solve_equations_of_motion(
    dyn_: &Dynamics,
    velocity: &[f64; N],
    tau: &[f64; N],
) -> Result<[f64; N], SimError> {
    let v = Vector5::from_column_slice(velocity);
    let rhs = Vector5::from_column_slice(tau) - dyn_.coriolis_matrix * v - dyn_.gravity;
    let chol = dyn_
        .mass_matrix
        .cholesky()
        .ok_or(SimError::SingularInertia)?;
    let x = chol.solve(&rhs);
    Ok([x[0], x[1], x[2], x[3], x[4]])
}
