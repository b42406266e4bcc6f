//! Could a real foot hold the paper's gait? The ground's force on the stance foot, the
//! friction it needs and the centre of pressure a flat foot needs, from the integrated
//! state (the paper pins the stance foot and never asks).
//!
//! Conventions (the stance frame of eq. 2: origin at the stance ankle on the ground,
//! x forward in the walking direction, y up; angles positive clockwise, i.e. a link
//! with θ > 0 leans forward):
//! - `F = M a_com − M g`, with `g = (0, −g)` (the plant's g): the force the ground exerts on
//!   the foot, from Newton's law for the whole biped (the foot is massless, and the
//!   only other external force is gravity). `a_com = Σᵢ mᵢ p̈_COMᵢ / M` follows from
//!   eq. (2) twice differentiated: with eⱼ = (sin θⱼ, sⱼ cos θⱼ),
//!   ëⱼ = (cos θⱼ, −sⱼ sin θⱼ) θ̈ⱼ − (sin θⱼ, sⱼ cos θⱼ) θ̇ⱼ², so that
//!   `M a_com = Σⱼ μⱼ ëⱼ` with μⱼ = Σᵢ mᵢ cᵢⱼ, the constants of G
//!   ([`BipedModel::gravity_moment`]); the accelerations are those of the integrated
//!   state, not finite differences.
//! - The foot can only push (`F_y > 0`), only within friction (`|F_x| ≤ μ F_y`), and
//!   carries the ankle torque only while the centre of pressure lies under the sole.
//! - The torque at the stance ankle is everything that acts across joint q₀ (between
//!   the foot and the shank): actuator, disturbance and joint friction,
//!   `τ_ankle = τ₀ + τ_dist,0 + τ_fric,0`, positive clockwise like q₀. The massless
//!   foot is in equilibrium under the ground's force at (x_cop, 0) and the shank's
//!   reaction −τ_ankle, so `x_cop F_y = −τ_ankle` (moments counter-clockwise positive):
//!   **`x_cop = −τ_ankle / F_y`**, metres from the ankle, positive forward. The issue's
//!   `x_cop = τ_ankle / F_y` is the same law with τ_ankle taken counter-clockwise; with
//!   the paper's clockwise angles the minus sign is needed (a biped held still with its
//!   centre of mass ahead of the ankle needs τ₀ < 0 and has its CoP ahead, under the
//!   centre of mass: `tests/feasibility.rs`).

use serde::{Deserialize, Serialize};

use super::error::{Bounds, ParamError, Range};
use super::model::{BipedModel, N, UP};

/// The foot and the ground (the `[feasibility]` table of a preset).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FeasibilityParams {
    /// Friction coefficient μ between sole and ground (0.6: rubber on concrete,
    /// conservatively).
    pub friction_coefficient: f64,
    /// Heel distance behind the ankle, m (positive).
    pub heel_m: f64,
    /// Toe distance ahead of the ankle, m (positive).
    pub toe_m: f64,
}

impl Default for FeasibilityParams {
    fn default() -> Self {
        Self {
            friction_coefficient: 0.6,
            heel_m: 0.07,
            toe_m: 0.18,
        }
    }
}

impl FeasibilityParams {
    /// Refuses what no foot is: μ outside (0, 10], a heel or toe that is negative, NaN
    /// or longer than 1 m.
    pub fn validate(&self) -> Result<(), ParamError> {
        let mu = self.friction_coefficient;
        Range::new(Bounds::AboveAtMost(0.0, 10.0)).check(
            "feasibility.friction_coefficient",
            mu,
            "μ = 0.6 is rubber on concrete",
        )?;
        for (field, v) in [
            ("feasibility.heel_m", self.heel_m),
            ("feasibility.toe_m", self.toe_m),
        ] {
            Range::between(0.0, 1.0).in_unit("m").check(
                field,
                v,
                "from the ankle; the defaults are 0.07 behind, 0.18 ahead",
            )?;
        }
        Ok(())
    }
}

/// The ground's force on the stance foot and what a real foot would need for it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct GroundReaction {
    /// F = M a_com − M g in the world frame (x forward, y up), N.
    pub force_n: [f64; 2],
    /// x_cop = −τ_ankle / F_y, m from the stance ankle, positive forward.
    pub cop_x_m: f64,
}

impl GroundReaction {
    /// |F_x| / F_y: the friction coefficient the foot needs (infinite when it does not
    /// push on the ground).
    pub fn friction_ratio(&self) -> f64 {
        let [fx, fy] = self.force_n;
        if fy > 0.0 {
            fx.abs() / fy
        } else {
            f64::INFINITY
        }
    }

    /// The foot would lift: the ground would have to pull (F_y ≤ 0).
    pub fn lifts(&self) -> bool {
        self.force_n[1] <= 0.0
    }

    /// The foot would slip: it pushes, but needs more friction than μ.
    pub fn slips(&self, p: &FeasibilityParams) -> bool {
        !self.lifts() && self.friction_ratio() > p.friction_coefficient
    }

    /// The foot would tip over its heel or toe: it pushes, but the centre of pressure
    /// lies outside the sole.
    pub fn tips(&self, p: &FeasibilityParams) -> bool {
        !self.lifts() && (self.cop_x_m < -p.heel_m || self.cop_x_m > p.toe_m)
    }

    /// Whether a flat foot on that ground holds it.
    pub fn feasible(&self, p: &FeasibilityParams) -> bool {
        !self.lifts() && !self.slips(p) && !self.tips(p)
    }
}

/// The ground reaction on `model` (the plant: the real biped) at a state with sin θ
/// and cos θ computed already, θ̇, accelerations θ̈, and total ankle torque
/// `ankle_torque_nm` (positive clockwise, like q₀).
pub fn ground_reaction_from_trig(
    model: &BipedModel,
    sin: &[f64; N],
    cos: &[f64; N],
    theta_dot: &[f64; N],
    theta_ddot: &[f64; N],
    ankle_torque_nm: f64,
) -> GroundReaction {
    // M a_com = Σⱼ μⱼ ëⱼ, ëⱼ = (cos θ, −s sin θ) θ̈ − (sin θ, s cos θ) θ̇²
    let mu = &model.gravity_moment;
    let mut ma = [0.0; 2];
    for j in 0..N {
        let w2 = theta_dot[j] * theta_dot[j];
        ma[0] += mu[j] * (cos[j] * theta_ddot[j] - sin[j] * w2);
        ma[1] -= UP[j] * mu[j] * (sin[j] * theta_ddot[j] + cos[j] * w2);
    }
    let force_n = [ma[0], ma[1] + model.total_mass_kg() * model.gravity_mps2];
    GroundReaction {
        force_n,
        cop_x_m: -ankle_torque_nm / force_n[1],
    }
}

/// [`ground_reaction_from_trig`] from θ.
pub fn ground_reaction(
    model: &BipedModel,
    theta: &[f64; N],
    theta_dot: &[f64; N],
    theta_ddot: &[f64; N],
    ankle_torque_nm: f64,
) -> GroundReaction {
    ground_reaction_from_trig(
        model,
        &theta.map(f64::sin),
        &theta.map(f64::cos),
        theta_dot,
        theta_ddot,
        ankle_torque_nm,
    )
}

/// The worst case of one kind and when it happened.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Worst {
    /// The value (see the field that holds it).
    pub value: f64,
    /// When, s.
    pub t_s: f64,
}

impl Worst {
    fn keep_max(&mut self, value: f64, t_s: f64, first: bool) {
        if first || value > self.value {
            *self = Self { value, t_s };
        }
    }

    fn keep_min(&mut self, value: f64, t_s: f64, first: bool) {
        if first || value < self.value {
            *self = Self { value, t_s };
        }
    }
}

/// Feasibility over a run, accumulated online (fixed size).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct FeasibilitySummary {
    /// Samples judged.
    pub samples: u64,
    /// Samples in which the foot would lift (F_y ≤ 0).
    pub lift_samples: u64,
    /// Samples in which it would slip (|F_x| > μ F_y).
    pub slip_samples: u64,
    /// Samples in which it would tip (CoP outside the sole).
    pub tip_samples: u64,
    /// Samples in which any of the three happens.
    pub infeasible_samples: u64,
    /// The lowest F_y, N (at or below zero the foot lifts).
    pub min_grf_y_n: Worst,
    /// The highest friction ratio |F_x| / F_y over the samples that push.
    pub max_friction_ratio: Worst,
    /// The CoP farthest outside the sole, m beyond the heel or toe (negative: the
    /// closest it came to an edge while inside), over the samples that push.
    pub max_cop_overhang_m: Worst,
    /// The CoP's range over the samples that push, m from the ankle.
    pub cop_min_m: f64,
    /// See `cop_min_m`.
    pub cop_max_m: f64,
}

impl FeasibilitySummary {
    /// Adds one sample at time `t_s`.
    pub fn add(&mut self, g: &GroundReaction, t_s: f64, p: &FeasibilityParams) {
        let first = self.samples == 0;
        let first_pushing = self.samples == self.lift_samples;
        self.samples += 1;
        self.min_grf_y_n.keep_min(g.force_n[1], t_s, first);
        let (lifts, slips, tips) = (g.lifts(), g.slips(p), g.tips(p));
        self.lift_samples += u64::from(lifts);
        self.slip_samples += u64::from(slips);
        self.tip_samples += u64::from(tips);
        self.infeasible_samples += u64::from(lifts || slips || tips);
        if !lifts {
            let overhang = (-p.heel_m - g.cop_x_m).max(g.cop_x_m - p.toe_m);
            self.max_friction_ratio
                .keep_max(g.friction_ratio(), t_s, first_pushing);
            self.max_cop_overhang_m
                .keep_max(overhang, t_s, first_pushing);
            if first_pushing {
                (self.cop_min_m, self.cop_max_m) = (g.cop_x_m, g.cop_x_m);
            } else {
                self.cop_min_m = self.cop_min_m.min(g.cop_x_m);
                self.cop_max_m = self.cop_max_m.max(g.cop_x_m);
            }
        }
    }

    /// Fraction of the samples in which the foot would lift, slip, tip, or any.
    pub fn fractions(&self) -> [f64; 4] {
        let n = self.samples.max(1) as f64;
        [
            self.lift_samples,
            self.slip_samples,
            self.tip_samples,
            self.infeasible_samples,
        ]
        .map(|k| k as f64 / n)
    }
}
