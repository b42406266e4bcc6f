//! Adaptive control (Slotine and Li), the paper's future work (Section VI): a law that
//! estimates the links' dynamic parameters online and tracks as if it knew them.
//!
//! With e = q − q_d, the reference velocity q̇_r = q̇_d − Λe and s = q̇ − q̇_r = ė + Λe,
//!
//!   τ = Y(q, q̇, q̇_r, q̈_r) p̂ − K_D s − k sat(s/φ),   p̂̇ = −Γ Yᵀ s,
//!
//! where Y p = D_q a + C_q(q, q̇) v + G_q is the regressor of the fifteen link
//! parameters ([`crate::regressor`]), q̈_r = q̈_d − Λė, K_D = diag(`damping`), k =
//! `robust_k` (0 by default: no robust term), φ = `phi` (eq. 48's boundary layer) and
//! Γ = diag(γᵢ p₀ᵢ²) (`adaptation_gain`, relative to the controller model's p₀).
//! p̂(0) = p₀ (Table II): without uncertainty the law starts as a computed-torque law
//! with the servo q̈_r − D_q⁻¹K_D s.
//!
//! **Why V = ½ sᵀ D_q s + ½ p̃ᵀ Γ⁻¹ p̃ does not increase** (p̃ = p̂ − p, p the plant's
//! parameters, on a plant of the model's structure: Table II plus a payload or mass and
//! inertia errors; no disturbance, no friction, no torque limit, the ankle actuated).
//! The plant is D_q q̈ + C_q q̇ + G_q = τ, and Y p = D_q q̈_r + C_q q̇_r + G_q, so
//! D_q ṡ = D_q q̈ − D_q q̈_r = τ − C_q q̇ − G_q − D_q q̈_r = Y p̃ − C_q s − K_D s − k sat(s/φ).
//! Then V̇ = sᵀD_q ṡ + ½ sᵀḊ_q s + p̃ᵀΓ⁻¹p̂̇, that is
//!
//!   V̇ = −sᵀK_D s − k sᵀsat(s/φ) + ½ sᵀ(Ḋ_q − 2C_q)s + p̃ᵀ(Yᵀs + Γ⁻¹p̂̇).
//!
//! Ḋ_q − 2C_q is skew-symmetric (tested in the dynamics suite), and the law makes the
//! last bracket zero, so V̇ = −sᵀK_D s − k sᵀsat(s/φ) ≤ 0. The projection only stops a
//! component that would leave its bound [p_min, p_max] outward, and leaves the term
//! p̃ᵢ(Yᵀs)ᵢ in V̇: at the upper bound p̃ᵢ ≥ 0 (the plant's pᵢ lies inside the bounds)
//! and the stopped rate −Γᵢ(Yᵀs)ᵢ > 0, so the term is ≤ 0; likewise at the lower bound.
//! The projected V̇ is at most −sᵀK_D s. V bounded gives s and p̃ bounded, V̈ bounded
//! gives (Barbalat) s → 0, and s = ė + Λe → 0 gives e → 0: tracking, whether or not p̂
//! reaches p (it does where the gait excites the parameter).
//!
//! At relabeling (eq. 13) the velocities reset to zero as for every law, so V jumps
//! there: the argument holds within a step. The per-leg estimates swap with the legs
//! ([`crate::regressor::relabel`]).

use super::{Command, ControllerParams, sat};
use crate::coords;
use crate::error::{Bounds, ParamError, Range};
use crate::gait::Reference;
use crate::model::{BipedModel, N};
use crate::regressor::{self, NUM_PARAMS, RegressorState};

/// The commanded q̈_r = q̈_d − Λė, the feedback K_D s + k sat(s/φ) (as `switching`,
/// subtracted from the torque) and s = ė + Λe.
#[inline]
pub(super) fn command(
    c: &ControllerParams,
    e: &[f64; N],
    e_dot: &[f64; N],
    r: &Reference,
) -> Command {
    let s: [f64; N] = std::array::from_fn(|i| e_dot[i] + c.lambda[i] * e[i]);
    Command {
        accel: std::array::from_fn(|i| r.q_ddot[i] - c.lambda[i] * e_dot[i]),
        switching: std::array::from_fn(|i| {
            c.damping[i] * s[i] + c.robust_k[i] * sat(s[i] / c.phi[i])
        }),
        sliding_surface: s,
    }
}

/// Largest `estimate_max_ratio`.
pub const MAX_RATIO: f64 = 1e3;

/// Checks the estimate bounds: 0 < min ≤ 1 ≤ max ≤ [`MAX_RATIO`], so that the model's
/// own values (the initial estimate) lie within them.
pub fn validate_bounds(min_ratio: f64, max_ratio: f64) -> Result<(), ParamError> {
    Range::new(Bounds::AboveAtMost(0.0, 1.0)).check(
        "controller.estimate_min_ratio",
        min_ratio,
        "the bounds must hold the model's own values, the initial estimate; the \
         default is 0.2",
    )?;
    Range::between(1.0, MAX_RATIO).check(
        "controller.estimate_max_ratio",
        max_ratio,
        "the bounds must hold the model's own values, the initial estimate; the \
         default is 5",
    )
}

/// The estimate's bounds and gains for one controller model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EstimateLaw {
    /// p₀, the controller model's parameters: the initial estimate.
    pub initial: [f64; NUM_PARAMS],
    /// p_min = `estimate_min_ratio` · p₀.
    pub lower: [f64; NUM_PARAMS],
    /// p_max = `estimate_max_ratio` · p₀.
    pub upper: [f64; NUM_PARAMS],
    /// Γᵢ = γᵢ p₀ᵢ².
    pub gain: [f64; NUM_PARAMS],
}

impl EstimateLaw {
    /// The law of `controller` on `model`.
    pub fn new(controller: &ControllerParams, model: &BipedModel) -> Self {
        let p0 = regressor::physical_parameters(model);
        Self {
            initial: p0,
            lower: p0.map(|p| controller.estimate_min_ratio * p),
            upper: p0.map(|p| controller.estimate_max_ratio * p),
            gain: std::array::from_fn(|i| controller.adaptation_gain[i] * p0[i] * p0[i]),
        }
    }

    /// p̂ held within its bounds.
    pub fn clamp(&self, estimate: &[f64; NUM_PARAMS]) -> [f64; NUM_PARAMS] {
        std::array::from_fn(|i| estimate[i].clamp(self.lower[i], self.upper[i]))
    }

    /// p̂̇ = −Γ Yᵀ s, with the component of an estimate at a bound that points outward
    /// set to zero (the projection).
    pub fn rate(
        &self,
        estimate: &[f64; NUM_PARAMS],
        regressor_t_s: &[f64; NUM_PARAMS],
    ) -> [f64; NUM_PARAMS] {
        std::array::from_fn(|i| {
            let r = -self.gain[i] * regressor_t_s[i];
            if estimate[i] >= self.upper[i] {
                r.min(0.0)
            } else if estimate[i] <= self.lower[i] {
                r.max(0.0)
            } else {
                r
            }
        })
    }
}

/// The adaptive law at one state: the command, τ_q = T⁻ᵀ Y_θ(θ, θ̇, T⁻¹q̇_r, T⁻¹q̈_r) p̂ −
/// K_D s − k sat(s/φ) (τ₀ = 0 for an unactuated ankle; before the actuator limits),
/// and the projected p̂̇ = −Γ Y_θᵀ T⁻¹ s. `sin`, `cos` and `theta_dot` are those of
/// the state (q, `q_dot`).
// (state, ref, p̂) => command, τ, p̂̇
#[expect(
    clippy::too_many_arguments,
    reason = "each argument its own quantity of the stage"
)]
#[inline]
pub fn control(
    controller: &ControllerParams,
    model: &BipedModel,
    estimate: &[f64; NUM_PARAMS],
    sin: &[f64; N],
    cos: &[f64; N],
    theta_dot: &[f64; N],
    q: &[f64; N],
    q_dot: &[f64; N],
    r: &Reference,
) -> (Command, [f64; N], [f64; NUM_PARAMS]) {
    let command = controller.command(q, q_dot, &[0.0; N], r);
    let s = command.sliding_surface;
    let v_q: [f64; N] = std::array::from_fn(|i| q_dot[i] - s[i]);
    let lengths = model.links.map(|k| k.length_m);
    let y = RegressorState {
        lengths: &lengths,
        gravity_mps2: model.gravity_mps2,
        sin,
        cos,
        theta_dot,
    };
    let v = coords::theta_from_q(&v_q);
    let a = coords::theta_from_q(&command.accel);
    let beta = regressor::base_parameters(&lengths, estimate);
    let id_q = coords::tau_q_from_theta(&y.apply(&beta, &v, &a));
    let tau = controller.finish(&id_q, &command);
    let yts = y.transpose_apply(&v, &a, &coords::theta_from_q(&s));
    let rate = EstimateLaw::new(controller, model).rate(estimate, &yts);
    (command, tau, rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> EstimateLaw {
        EstimateLaw::new(&ControllerParams::default(), &BipedModel::paper())
    }

    /// Inside its bounds a rate is −Γ Yᵀ s; at a bound (exactly at it, or beyond) the
    /// outward part is stopped and the inward part kept.
    #[test]
    fn the_projection_stops_only_the_outward_rate_at_a_bound() {
        let l = law();
        let m = 4; // the stance thigh's first moment
        let (lo, hi, mid) = (l.lower[m], l.upper[m], l.initial[m]);
        let push = |v: f64| {
            let mut y = [0.0; NUM_PARAMS];
            y[m] = v;
            y
        };
        let at = |v: f64| {
            let mut p = l.initial;
            p[m] = v;
            p
        };
        // Yᵀs = −1: the raw rate is +Γ, upward; +1: downward
        let up = l.gain[m];
        assert_eq!(l.rate(&at(mid), &push(-1.0))[m], up);
        assert_eq!(l.rate(&at(mid), &push(1.0))[m], -up);
        for upper in [hi, hi * 1.01] {
            assert_eq!(l.rate(&at(upper), &push(-1.0))[m], 0.0, "held at the top");
            assert_eq!(l.rate(&at(upper), &push(1.0))[m], -up, "free to come down");
        }
        for lower in [lo, lo * 0.99] {
            assert_eq!(l.rate(&at(lower), &push(1.0))[m], 0.0, "held at the bottom");
            assert_eq!(l.rate(&at(lower), &push(-1.0))[m], up, "free to go up");
        }
        // the other components are untouched
        assert!(
            l.rate(&at(hi), &push(-1.0))
                .iter()
                .enumerate()
                .all(|(i, &r)| i == m || r == 0.0)
        );
    }

    /// The bounds are the ratios times the model's values, Γ is γ p₀², and a clamp
    /// holds an estimate within the bounds (and leaves one inside as it is).
    #[test]
    fn bounds_gains_and_clamp() {
        let l = law();
        let p0 = crate::regressor::physical_parameters(&BipedModel::paper());
        for i in 0..NUM_PARAMS {
            assert_eq!(l.initial[i], p0[i]);
            assert_eq!(l.lower[i], 0.2 * p0[i]);
            assert_eq!(l.upper[i], 5.0 * p0[i]);
            assert_eq!(l.gain[i], 2.0 * p0[i] * p0[i]);
        }
        let mut p = p0;
        p[0] = 100.0 * p0[0];
        p[1] = 0.01 * p0[1];
        let c = l.clamp(&p);
        assert_eq!(c[0], l.upper[0]);
        assert_eq!(c[1], l.lower[1]);
        assert_eq!(&c[2..], &p0[2..]);
    }

    /// The bounds must hold the model's own values: ratios at 1 pass, beyond fail.
    #[test]
    fn bounds_that_exclude_the_model_are_refused() {
        assert!(validate_bounds(1.0, 1.0).is_ok());
        assert!(validate_bounds(0.2, MAX_RATIO).is_ok());
        assert!(validate_bounds(1.0 + 1e-12, 5.0).is_err());
        assert!(validate_bounds(0.0, 5.0).is_err());
        assert!(validate_bounds(f64::NAN, 5.0).is_err());
        assert!(validate_bounds(0.2, 1.0 - 1e-12).is_err());
        assert!(validate_bounds(0.2, MAX_RATIO * 1.001).is_err());
        assert!(validate_bounds(0.2, f64::INFINITY).is_err());
    }
}
