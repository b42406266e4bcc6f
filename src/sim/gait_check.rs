//! Honesty about the model: what a gait asks of a biped pinned at its stance ankle,
//! with no foot to roll over and no double support. Computed from the gait alone
//! (no simulation): the swing ankle's height over the step, where it is at the switch,
//! the step the angles make with the model's links, and the ground's force under the
//! desired motion with perfect tracking (inverse dynamics, τ = D θ̈_d + C θ̇_d + G).

use serde::Serialize;

use super::config::Config;
use super::coords;
use super::feasibility::{FeasibilityParams, FeasibilitySummary, ground_reaction};
use super::gait::Gait;
use super::model::{BipedModel, N};

/// Beyond this height of the swing ankle at the switch (either sign), m, a warning:
/// both ankles should be on the ground at heel strike.
pub const SWITCH_HEIGHT_LIMIT_M: f64 = 0.02;
/// Beyond this depth of the swing ankle below the ground, m, a warning (about a
/// shoe sole's give).
pub const PENETRATION_LIMIT_M: f64 = 0.005;
/// Instants per step the check samples.
pub const CHECK_SAMPLES: usize = 1000;

/// A height of the swing ankle and when.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct HeightAt {
    /// Height above the ground, m (negative: below it).
    pub height_m: f64,
    /// Local step time, s.
    pub t_s: f64,
    /// The swing leg's % of its own cycle then (50 at the step's start, 100 at its end).
    pub swing_cycle_pct: f64,
}

/// What a gait asks of the pinned-foot model over one step.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct GaitCheck {
    /// T_c, s.
    pub step_period_s: f64,
    /// How far the swing ankle lands ahead of the stance ankle, m: the distance the
    /// stance foot moves each step (for the paper's gait L_SL / 2).
    pub step_length_m: f64,
    /// How far the swing ankle travels over the step, m (for the paper's gait L_SL).
    pub swing_travel_m: f64,
    /// The hip's lowest and highest height over the step, m.
    pub hip_height_range_m: [f64; 2],
    /// The hip's x at the step's start and end, m from the stance ankle.
    pub hip_travel_m: [f64; 2],
    /// The swing ankle's lowest point over the step (the earliest of equal ones).
    pub lowest_swing_ankle: HeightAt,
    /// How deep the swing ankle goes into the ground, m (0 when it never does).
    pub penetration_m: f64,
    /// The swing ankle's height at mid-step (t = T_c / 2, 75 % of its cycle).
    pub mid_swing_clearance_m: f64,
    /// Its highest point over the step (the earliest of equal ones).
    pub highest_swing_ankle: HeightAt,
    /// Its height at the step's start (where the model lifts it at once).
    pub start_height_m: f64,
    /// Its height at the switch, where it becomes the stance ankle (the model puts it
    /// on the ground there).
    pub switch_height_m: f64,
    /// The largest torque each joint needs with perfect tracking, N·m (signed: the
    /// value of largest magnitude).
    pub peak_torque_nm: [f64; N],
    /// The ground's force on the stance foot under the desired motion (times in local
    /// step time).
    pub feasibility: FeasibilitySummary,
    /// What the numbers mean for a real biped, one sentence each.
    pub warnings: Vec<String>,
}

impl GaitCheck {
    /// The check of a configuration whose gait is a measured one (`gait.source =
    /// "table"`); `None` for the paper's gait or a configuration that is not valid.
    pub fn of_measured(config: &Config) -> Option<Self> {
        let model = config.model.build().ok()?;
        let gait = config.gait.build(&model).ok()?;
        gait.measured()?;
        Some(Self::of(&gait, &model, &config.feasibility))
    }

    /// Checks `gait` on `model` with the foot `foot`.
    pub fn of(gait: &Gait, model: &BipedModel, foot: &FeasibilityParams) -> Self {
        let tc = gait.period();
        let mut check = Self {
            step_period_s: tc,
            ..Self::default()
        };
        let start = gait.reference(0.0);
        let end = gait.reference(tc);
        check.step_length_m = end.swing_tip[0];
        check.swing_travel_m = end.swing_tip[0] - start.swing_tip[0];
        check.hip_travel_m = [start.hip[0], end.hip[0]];
        check.start_height_m = start.swing_tip[1];
        check.switch_height_m = end.swing_tip[1];
        check.mid_swing_clearance_m = gait.reference(tc / 2.0).swing_tip[1];
        let mut hip_range = [f64::INFINITY, f64::NEG_INFINITY];
        let mut lowest = HeightAt {
            height_m: f64::INFINITY,
            ..HeightAt::default()
        };
        let mut highest = HeightAt {
            height_m: f64::NEG_INFINITY,
            ..HeightAt::default()
        };
        let mut peak = [0.0_f64; N];
        for i in 0..=CHECK_SAMPLES {
            let t = tc * i as f64 / CHECK_SAMPLES as f64;
            let r = gait.reference(t);
            let at = HeightAt {
                height_m: r.swing_tip[1],
                t_s: t,
                swing_cycle_pct: 50.0 + 50.0 * t / tc,
            };
            if at.height_m < lowest.height_m {
                lowest = at;
            }
            if at.height_m > highest.height_m {
                highest = at;
            }
            hip_range = [hip_range[0].min(r.hip[1]), hip_range[1].max(r.hip[1])];
            let theta = coords::theta_from_q(&r.q);
            let theta_dot = coords::theta_from_q(&r.q_dot);
            let theta_ddot = coords::theta_from_q(&r.q_ddot);
            let d = model.dynamics_theta(&theta, &theta_dot);
            let tau_theta = d.mass_matrix * nalgebra::Vector5::from_column_slice(&theta_ddot)
                + d.coriolis_matrix * nalgebra::Vector5::from_column_slice(&theta_dot)
                + d.gravity;
            let tau_q = coords::tau_q_from_theta(&[
                tau_theta[0],
                tau_theta[1],
                tau_theta[2],
                tau_theta[3],
                tau_theta[4],
            ]);
            for j in 0..N {
                if tau_q[j].abs() > peak[j].abs() {
                    peak[j] = tau_q[j];
                }
            }
            let g = ground_reaction(model, &theta, &theta_dot, &theta_ddot, tau_q[0]);
            check.feasibility.add(&g, t, foot);
        }
        check.hip_height_range_m = hip_range;
        check.lowest_swing_ankle = lowest;
        check.highest_swing_ankle = highest;
        check.penetration_m = if lowest.height_m < 0.0 {
            -lowest.height_m
        } else {
            0.0
        };
        check.peak_torque_nm = peak;
        check.warnings = check.judge(foot);
        check
    }

    fn judge(&self, foot: &FeasibilityParams) -> Vec<String> {
        let mut warnings = Vec::new();
        let cm = |m: f64| m * 100.0;
        if self.switch_height_m.abs() > SWITCH_HEIGHT_LIMIT_M {
            let (where_, what) = if self.switch_height_m > 0.0 {
                (
                    "above",
                    "the model sets it down at once, so the figure drops by that much at every step",
                )
            } else {
                (
                    "below",
                    "the model lifts it back at once, so the figure rises by that much at every step",
                )
            };
            warnings.push(format!(
                "switch height {:+.1} cm: at heel strike the swing ankle is {:.1} cm {where_} the \
                 ground (beyond ±{:.0} cm) where it becomes the stance ankle; {what}: a pinned \
                 ankle cannot roll over a foot or lift its heel as a person's does",
                cm(self.switch_height_m),
                cm(self.switch_height_m.abs()),
                cm(SWITCH_HEIGHT_LIMIT_M),
            ));
        }
        if self.penetration_m > PENETRATION_LIMIT_M {
            let low = &self.lowest_swing_ankle;
            warnings.push(format!(
                "penetration {:.1} cm: the swing ankle goes {:.1} cm into the ground at t = {:.3} s \
                 ({:.0} % of its cycle); with its stance ankle pinned and no heel rise the model \
                 walks lower than the person did (beyond {:.1} cm a real foot would strike the ground)",
                cm(self.penetration_m),
                cm(self.penetration_m),
                low.t_s,
                low.swing_cycle_pct,
                cm(PENETRATION_LIMIT_M),
            ));
        }
        let f = &self.feasibility;
        let [lift, slip, tip, _] = f.fractions();
        if lift > 0.0 {
            warnings.push(format!(
                "lift: the ground would have to pull the stance foot down in {:.0} % of the step \
                 (lowest F_y {:.0} N at t = {:.3} s)",
                100.0 * lift,
                f.min_grf_y_n.value,
                f.min_grf_y_n.t_s
            ));
        }
        if slip > 0.0 {
            warnings.push(format!(
                "slip: the stance foot needs more friction than μ = {} in {:.0} % of the step \
                 (|F_x|/F_y up to {:.2} at t = {:.3} s)",
                foot.friction_coefficient,
                100.0 * slip,
                f.max_friction_ratio.value,
                f.max_friction_ratio.t_s
            ));
        }
        if tip > 0.0 {
            warnings.push(format!(
                "tip: the centre of pressure leaves the sole ({} m behind to {} m ahead of the \
                 ankle) in {:.0} % of the step, by up to {:.1} cm at t = {:.3} s",
                foot.heel_m,
                foot.toe_m,
                100.0 * tip,
                cm(f.max_cop_overhang_m.value),
                f.max_cop_overhang_m.t_s
            ));
        }
        warnings
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each limit warns beyond it and not at it: the switch height either way, the
    /// penetration, lift, slip and tip from their sample counts.
    #[test]
    fn warnings_start_just_beyond_their_limits() {
        let foot = FeasibilityParams::default();
        let quiet = GaitCheck {
            feasibility: FeasibilitySummary {
                samples: 10,
                ..FeasibilitySummary::default()
            },
            ..GaitCheck::default()
        };
        assert!(quiet.judge(&foot).is_empty());
        for h in [SWITCH_HEIGHT_LIMIT_M, -SWITCH_HEIGHT_LIMIT_M] {
            let at = GaitCheck {
                switch_height_m: h,
                ..quiet.clone()
            };
            assert!(at.judge(&foot).is_empty(), "{h}");
            let beyond = GaitCheck {
                switch_height_m: h * (1.0 + 1e-12),
                ..quiet.clone()
            };
            let w = beyond.judge(&foot);
            assert_eq!(w.len(), 1, "{w:?}");
            assert!(
                w[0].contains(if h > 0.0 { "above" } else { "below" }),
                "{w:?}"
            );
        }
        let at = GaitCheck {
            penetration_m: PENETRATION_LIMIT_M,
            ..quiet.clone()
        };
        assert!(at.judge(&foot).is_empty());
        let beyond = GaitCheck {
            penetration_m: PENETRATION_LIMIT_M.next_up(),
            ..quiet.clone()
        };
        assert!(beyond.judge(&foot)[0].starts_with("penetration 0.5 cm"));
        for (k, word) in [(0, "lift"), (1, "slip"), (2, "tip")] {
            let mut c = quiet.clone();
            let f = &mut c.feasibility;
            match k {
                0 => f.lift_samples = 1,
                1 => f.slip_samples = 1,
                _ => f.tip_samples = 1,
            }
            let w = c.judge(&foot);
            assert_eq!(w.len(), 1, "{w:?}");
            assert!(w[0].starts_with(word), "{w:?}");
            assert!(w[0].contains("10 % of the step"), "{w:?}");
        }
    }
}
