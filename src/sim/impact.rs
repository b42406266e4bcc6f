//! Heel strike with a rigid impact: the map the paper leaves out (Section III: "the
//! dynamic model of the SSP phase can not be used to compute the instantaneous change
//! in the angular velocities ... This demands the derivation of the dynamic model of
//! the double support phase").
//!
//! ## The extended model
//!
//! Free the stance ankle: seven coordinates q_e = (x_a, y_a, θ₁..θ₅), the ankle's
//! position and the five absolute angles. Link i's centre of mass is
//! p_cᵢ = p_a + Σⱼ cᵢⱼ eⱼ(θⱼ) (eq. 2, [`BipedModel::com_coeff`]), so its velocity is
//! v_cᵢ = ṗ_a + Σⱼ cᵢⱼ e′ⱼ θ̇ⱼ with e′ⱼ = ∂eⱼ/∂θⱼ = (cos θⱼ, −sⱼ sin θⱼ). The kinetic
//! energy T = Σᵢ ½ mᵢ |v_cᵢ|² + ½ Iᵢ θ̇ᵢ² (Iᵢ about the centre of mass, as in D) is
//! ½ q̇_eᵀ D_e q̇_e with
//!
//! ```text
//!        ⎡ M I₂   B    ⎤      M = Σᵢ mᵢ,
//! D_e =  ⎣ Bᵀ     D(θ) ⎦      B = [μ₁ e′₁ … μ₅ e′₅] (2×5), μⱼ = Σᵢ mᵢ cᵢⱼ,
//! ```
//!
//! and D(θ) the pinned model's inertia matrix (eq. 55): with the ankle fixed
//! (ṗ_a = 0) D_e reduces to D.
//!
//! ## The impact
//!
//! The swing tip p_t = p_a + Σⱼ Lⱼ eⱼ over the stance shank, the stance thigh, the
//! swing thigh and the swing shank (j = 1, 2, 4, 5; not the torso) strikes the ground
//! plastically and does not slip. Its velocity is E q̇_e with E = [I₂  J_t],
//! J_t = [L₁e′₁  L₂e′₂  0  L₄e′₄  L₅e′₅]. Over the instant of the impact only the
//! ground's impulse F at the tip is impulsive (gravity, the joint torques and the
//! disturbance are finite), so integrating the extended equations of motion over it:
//!
//! ```text
//! D_e (q̇_e⁺ − q̇_e⁻) = Eᵀ F,      E q̇_e⁺ = 0,
//! ```
//!
//! with q̇_e⁻ = (0, 0, θ̇⁻) (the ankle was pinned). Both are solved at once as one
//! symmetric 9×9 system for q̇_e⁺ and F. The old stance foot must then leave the
//! ground: its vertical rate ẏ_a⁺ ≥ 0; where it is not, the impact is one of double
//! support, which this model cannot take ([`ImpactOutcome::stance_foot_lifts`]).
//! Then the legs are relabeled (eq. 13) on q and on q̇ = T_qθ θ̇⁺.
//!
//! The laws this must keep (tested): the angular momentum of the whole biped about the
//! impact point is the same before and after (the impulse passes through it), the
//! kinetic energy never rises, E q̇_e⁺ = 0, and D_e is symmetric, positive definite and
//! equal to a numerical Lagrangian's.

use nalgebra::{SMatrix, SVector};

use super::model::{BipedModel, N, UP};

/// The extended coordinates: the ankle's x and y, then θ₁..θ₅.
pub const EXTENDED: usize = N + 2;

/// e′ⱼ = ∂eⱼ/∂θⱼ = (cos θⱼ, −sⱼ sin θⱼ), with eⱼ = (sin θⱼ, sⱼ cos θⱼ).
pub(crate) fn direction_rates(theta: &[f64; N]) -> [[f64; 2]; N] {
    std::array::from_fn(|j| [theta[j].cos(), -UP[j] * theta[j].sin()])
}

/// D_e(θ) of the extended model (the module doc): the ankle's coordinates first.
// (θ) => D_e
pub fn extended_mass_matrix(
    model: &BipedModel,
    theta: &[f64; N],
) -> SMatrix<f64, EXTENDED, EXTENDED> {
    let mut d_e = SMatrix::<f64, EXTENDED, EXTENDED>::zeros();
    let total = model.total_mass_kg();
    d_e[(0, 0)] = total;
    d_e[(1, 1)] = total;
    let de = direction_rates(theta);
    for j in 0..N {
        for axis in 0..2 {
            let b = model.gravity_moment[j] * de[j][axis];
            d_e[(axis, 2 + j)] = b;
            d_e[(2 + j, axis)] = b;
        }
    }
    let (sin, cos) = (theta.map(f64::sin), theta.map(f64::cos));
    let d = model.mass_matrix_from_trig(&sin, &cos);
    for j in 0..N {
        for k in 0..N {
            d_e[(2 + j, 2 + k)] = d[(j, k)];
        }
    }
    d_e
}

/// E(θ) = ∂p_t/∂q_e, the swing tip's velocity map (2×7): [I₂  J_t].
// (θ) => E
pub fn swing_tip_jacobian(model: &BipedModel, theta: &[f64; N]) -> SMatrix<f64, 2, EXTENDED> {
    let mut e = SMatrix::<f64, 2, EXTENDED>::zeros();
    e[(0, 0)] = 1.0;
    e[(1, 1)] = 1.0;
    let de = direction_rates(theta);
    for j in [0, 1, 3, 4] {
        let l = model.links[j].length_m;
        e[(0, 2 + j)] = l * de[j][0];
        e[(1, 2 + j)] = l * de[j][1];
    }
    e
}

/// What the impact did: the rates just after it (before relabeling), the ground's
/// impulse, and the kinetic energy it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpactOutcome {
    /// θ̇⁺, rad/s: the absolute angles' rates just after the impact, old labels.
    pub theta_dot: [f64; N],
    /// (ẋ_a⁺, ẏ_a⁺), m/s: the old stance ankle's velocity just after the impact.
    pub stance_ankle_velocity: [f64; 2],
    /// F = (F_x, F_y), N·s: the ground's impulse on the swing tip.
    pub impulse: [f64; 2],
    /// Kinetic energy just before, J.
    pub kinetic_energy_before: f64,
    /// Kinetic energy just after, J (never more than before).
    pub kinetic_energy_after: f64,
}

impl ImpactOutcome {
    /// Whether the old stance foot leaves the ground (ẏ_a⁺ ≥ 0, to rounding): where it
    /// does not, the impact is of double support, which this model cannot take.
    pub fn stance_foot_lifts(&self) -> bool {
        self.stance_ankle_velocity[1] >= -1e-12
    }

    /// The kinetic energy the impact took, J (≥ 0).
    pub fn energy_lost(&self) -> f64 {
        self.kinetic_energy_before - self.kinetic_energy_after
    }
}

/// One heel strike with an impact, as a run reports it (the summary's `impacts`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct HeelStrikeImpact {
    /// The step that ended there (0-based).
    pub step: usize,
    /// Global time, s.
    pub t_s: f64,
    /// The ground's impulse on the landing foot (F_x, F_y), N·s.
    pub impulse_ns: [f64; 2],
    /// Kinetic energy just before the impact, J.
    pub kinetic_energy_before_j: f64,
    /// Kinetic energy the impact took, J.
    pub kinetic_energy_lost_j: f64,
    /// The old stance ankle's velocity just after (ẋ_a⁺, ẏ_a⁺), m/s: ẏ_a⁺ ≥ 0, it lifts.
    pub stance_ankle_velocity_mps: [f64; 2],
}

/// The impact map: the swing tip of `model` at `theta` strikes the ground plastically
/// with the biped pinned at its stance ankle and moving at `theta_dot` (the module
/// doc's 9×9 system). `None` where the system is singular (the tip's Jacobian loses
/// rank: a posture no heel strike reaches).
// (θ, θ̇⁻) => θ̇⁺, ṗ_a⁺, F, T⁻, T⁺
pub fn impact_map(
    model: &BipedModel,
    theta: &[f64; N],
    theta_dot: &[f64; N],
) -> Option<ImpactOutcome> {
    const SIZE: usize = EXTENDED + 2;
    let d_e = extended_mass_matrix(model, theta);
    let e = swing_tip_jacobian(model, theta);
    let mut before = SVector::<f64, EXTENDED>::zeros();
    for j in 0..N {
        before[2 + j] = theta_dot[j];
    }
    // [D_e  −Eᵀ; E  0] [q̇⁺; F] = [D_e q̇⁻; 0]
    let mut a = SMatrix::<f64, SIZE, SIZE>::zeros();
    let mut rhs = SVector::<f64, SIZE>::zeros();
    let momentum = d_e * before;
    for r in 0..EXTENDED {
        for c in 0..EXTENDED {
            a[(r, c)] = d_e[(r, c)];
        }
        for k in 0..2 {
            a[(r, EXTENDED + k)] = -e[(k, r)];
            a[(EXTENDED + k, r)] = e[(k, r)];
        }
        rhs[r] = momentum[r];
    }
    let x = a.lu().solve(&rhs)?;
    if x.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let after = SVector::<f64, EXTENDED>::from_fn(|r, _| x[r]);
    let kinetic = |v: &SVector<f64, EXTENDED>| 0.5 * v.dot(&(d_e * v));
    Some(ImpactOutcome {
        theta_dot: std::array::from_fn(|j| after[2 + j]),
        stance_ankle_velocity: [after[0], after[1]],
        impulse: [x[EXTENDED], x[EXTENDED + 1]],
        kinetic_energy_before: kinetic(&before),
        kinetic_energy_after: kinetic(&after),
    })
}

/// The angular momentum of the whole biped about the point `about` (stance frame, m),
/// with the stance ankle moving at `ankle_velocity`: Σᵢ mᵢ (p_cᵢ − p) × v_cᵢ + Iᵢ θ̇ᵢ,
/// in kg·m²/s (counter-clockwise positive). What the impact keeps about the swing tip.
// (θ, θ̇, ṗ_a, p) => H_p
pub fn angular_momentum_about(
    model: &BipedModel,
    theta: &[f64; N],
    theta_dot: &[f64; N],
    ankle_velocity: [f64; 2],
    about: [f64; 2],
) -> f64 {
    let p = model.com_positions(theta);
    let de = direction_rates(theta);
    let mut h = 0.0;
    for (i, link) in model.links.iter().enumerate() {
        let mut v = ankle_velocity;
        for j in 0..N {
            v[0] += model.com_coeff[i][j] * de[j][0] * theta_dot[j];
            v[1] += model.com_coeff[i][j] * de[j][1] * theta_dot[j];
        }
        let r = [p[i][0] - about[0], p[i][1] - about[1]];
        // eⱼ × e′ⱼ = −sⱼ: link i turns counter-clockwise at −sᵢ θ̇ᵢ
        h += link.mass_kg * (r[0] * v[1] - r[1] * v[0]) - UP[i] * link.inertia_kgm2 * theta_dot[i];
    }
    h
}

#[cfg(test)]
#[path = "impact_tests.rs"]
mod tests;
