//! A foot on the ground (`ground.contact = "foot"`, issue 32.2): the stance foot is a
//! sole from `feasibility.heel_m` behind to `feasibility.toe_m` ahead of the ankle, and
//! the ground pushes only up and only through it. At every evaluation the ankle torque
//! τ₀ is limited to what keeps the centre of pressure under the sole.
//!
//! ## The bound, solved exactly
//!
//! With every other torque fixed, the plant's accelerations are affine in τ₀:
//! θ̈(τ₀) = θ̈* + w (τ₀ − τ₀*), w = D⁻¹ ∂τ_θ/∂τ₀ = D⁻¹ e₁ (eq. 10: τ₀ acts on θ₁ only),
//! and so is the ground's normal force ([`super::feasibility`]: F_y = M a_com,y + M g,
//! M a_com,y = Σⱼ μⱼ (e′ⱼ,y θ̈ⱼ − eⱼ,y θ̇ⱼ²)):
//!
//! ```text
//! F_y(τ₀) = A + k τ₀,   k = Σⱼ μⱼ e′ⱼ,y wⱼ = −Σⱼ μⱼ sⱼ sin θⱼ wⱼ,   A = F_y* − k τ₀*.
//! ```
//!
//! The centre of pressure x_cop = −(τ₀ + ρ)/F_y (ρ = τ_dist,0 + τ_fric,0, what else acts
//! across the ankle) lies on the sole, −heel ≤ x_cop ≤ toe, with F_y > 0, when
//!
//! ```text
//! heel (A + k τ₀) − (τ₀ + ρ) ≥ 0,   (τ₀ + ρ) + toe (A + k τ₀) ≥ 0,   A + k τ₀ > 0:
//! ```
//!
//! three affine inequalities in τ₀, an interval. The law's τ₀* is clamped to it (no
//! iteration): where it asks for more, the foot gives its edge, the heel's
//! (x_cop = −heel, the biped tips back) or the toe's (x_cop = toe, it tips forward).
//! Where the interval is empty the ground would have to pull: the foot lifts.

use nalgebra::Vector5;

use super::coords;
use super::dynamics::{EomTerms, solve_spd};
use super::error::SimError;
use super::feasibility::{FeasibilityParams, ground_reaction_from_trig};
use super::model::{BipedModel, N, UP};

/// What the sole gave at one evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SoleContact {
    /// The law's ankle torque, under the sole (or the foot is pinned).
    #[default]
    Holds,
    /// Limited to the heel's edge: the centre of pressure at the heel.
    Heel,
    /// Limited to the toe's edge: the centre of pressure at the toe.
    Toe,
    /// No ankle torque keeps the ground pushing: the foot lifts.
    Lifts,
}

/// The ankle torque the sole can carry, and what it gave.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnkleLimit {
    /// τ₀ applied, N·m: the law's, or the sole's edge.
    pub tau0_nm: f64,
    /// What the sole gave.
    pub contact: SoleContact,
}

/// The interval of u with a·u + b ≥ 0 for every (a, b) given; `None` where it is empty.
fn interval(constraints: &[(f64, f64)]) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for &(a, b) in constraints {
        if a > 0.0 {
            lo = lo.max(-b / a);
        } else if a < 0.0 {
            hi = hi.min(-b / a);
        } else if b < 0.0 {
            return None;
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// The ankle torque of `tau` limited to the sole of `sole` (module doc), on the plant
/// `plant` with its terms `terms` at sin θ, cos θ, θ̇, under `disturbance` and
/// `friction` (all in q, N·m).
// (θ, θ̇, τ, τ_dist, τ_f, D, Cθ̇ + G) => τ₀, contact
#[expect(
    clippy::too_many_arguments,
    reason = "the state and the torques of one evaluation"
)]
pub fn limit_ankle_torque(
    sole: &FeasibilityParams,
    plant: &BipedModel,
    terms: &EomTerms,
    sin: &[f64; N],
    cos: &[f64; N],
    theta_dot: &[f64; N],
    tau: &[f64; N],
    disturbance: &[f64; N],
    friction: &[f64; N],
) -> Result<AnkleLimit, SimError> {
    let applied: [f64; N] = std::array::from_fn(|i| tau[i] + disturbance[i] + friction[i]);
    let rhs = Vector5::from(coords::tau_theta_from_q(&applied)) - terms.bias;
    let theta_ddot = solve_spd(&terms.mass_matrix, &rhs)?;
    let w = solve_spd(
        &terms.mass_matrix,
        &Vector5::from(coords::tau_theta_from_q(&[1.0, 0.0, 0.0, 0.0, 0.0])),
    )?;
    let fy = ground_reaction_from_trig(plant, sin, cos, theta_dot, &theta_ddot, 0.0).force_n[1];
    let mu = &plant.gravity_moment;
    let k: f64 = (0..N).map(|j| -mu[j] * UP[j] * sin[j] * w[j]).sum();
    let tau0 = tau[0];
    let a = fy - k * tau0;
    let rho = disturbance[0] + friction[0];
    let (heel, toe) = (sole.heel_m, sole.toe_m);
    let bounds = interval(&[
        (heel * k - 1.0, heel * a - rho),
        (1.0 + toe * k, rho + toe * a),
        (k, a),
    ]);
    let Some((lo, hi)) = bounds else {
        return Ok(AnkleLimit {
            tau0_nm: tau0,
            contact: SoleContact::Lifts,
        });
    };
    // an edge is taken 1e-12 inside (about 1e-13 m of centre of pressure), so that the
    // judge of feasibility finds it on the sole after rounding
    let inside = |v: f64| 1e-12 * (1.0 + v.abs());
    let (tau0_nm, contact) = if tau0 > hi {
        (hi - inside(hi), SoleContact::Heel)
    } else if tau0 < lo {
        (lo + inside(lo), SoleContact::Toe)
    } else {
        (tau0, SoleContact::Holds)
    };
    // at the bound F_y = A + k τ₀ may be 0 exactly: the ground cannot give it
    if a + k * tau0_nm <= 0.0 {
        return Ok(AnkleLimit {
            tau0_nm: tau0,
            contact: SoleContact::Lifts,
        });
    }
    Ok(AnkleLimit { tau0_nm, contact })
}

#[cfg(test)]
#[path = "foot_tests.rs"]
mod tests;
