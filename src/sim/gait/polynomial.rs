//! The paper's gait (Section III): the cubic and quintic paths fitted to their end
//! conditions, checked along the step, and walked by inverse kinematics.

use super::{Gait, GaitParams, Shape};
use crate::coords;
use crate::error::{ParamError, Range};
use crate::gait_tolerances::{below_ground, spans_horizontally};
use crate::leg_ik::{IkFailure, LegAngles, leg_ik, leg_ik_unchecked};
use crate::model::{BipedModel, directions, pose_of_links};
use crate::params::STEP_PERIOD_RANGE_S;
use crate::poly::{Condition, Polynomial};
use crate::reference::Reference;

/// How far X_F may be from the cubic's X_SL(T_F), in m.
pub const X_F_TOLERANCE_M: f64 = 1e-3;

/// Samples per step used to check conditions 1 and 2 along the gait.
const CHECK_SAMPLES: usize = 2000;
/// The paths of Section III.
#[derive(Clone, Debug, PartialEq)]
pub struct PolynomialPaths {
    /// X_SL(t), eq. (14a).
    pub swing_x: Polynomial,
    /// Y_SL(t), eq. (14b).
    pub swing_y: Polynomial,
    /// X_hip(t), eq. (20).
    pub hip_x: Polynomial,
}

/// The polynomial gait's parameters, checked before any polynomial is fitted: finite,
/// the lengths and T_c positive, x_hip not negative, T_c in its range, no span beyond
/// what the legs reach, and 0 < T_F < T_c.
fn check_params(p: &GaitParams, model: &BipedModel) -> Result<(), ParamError> {
    let finite = [
        ("step_length_m", p.step_length_m),
        ("step_period_s", p.step_period_s),
        ("max_clearance_m", p.max_clearance_m),
        ("max_clearance_time_s", p.max_clearance_time_s),
        ("max_clearance_x_m", p.max_clearance_x_m),
        ("hip_half_travel_m", p.hip_half_travel_m),
        ("hip_height_m", p.hip_height_m),
    ];
    for (name, v) in finite {
        if !v.is_finite() {
            return Err(ParamError::not_finite(format!("gait.{name}"), v));
        }
    }
    let positive = [
        ("step_length_m", p.step_length_m),
        ("step_period_s", p.step_period_s),
        ("max_clearance_m", p.max_clearance_m),
        ("hip_height_m", p.hip_height_m),
    ];
    for (name, v) in positive {
        Range::above(0.0).check(&format!("gait.{name}"), v, "")?;
    }
    Range::at_least(0.0)
        .in_unit("m")
        .check("gait.hip_half_travel_m", p.hip_half_travel_m, "")?;
    let (lo, hi) = STEP_PERIOD_RANGE_S;
    Range::between(lo, hi).in_unit("s").check(
        "gait.step_period_s",
        p.step_period_s,
        "T_c; the paper uses 1",
    )?;
    // Spans no leg can reach are refused before any polynomial is fitted (their
    // fits would overflow); the reachable ones are checked along the path below.
    let leg = model.links[0].length_m + model.links[1].length_m;
    for (name, v, max) in [
        ("hip_half_travel_m", p.hip_half_travel_m, leg),
        ("step_length_m", p.step_length_m, 2.0 * leg),
        ("hip_height_m", p.hip_height_m, leg),
        ("max_clearance_m", p.max_clearance_m, leg),
        ("max_clearance_x_m", p.max_clearance_x_m, 2.0 * leg),
    ] {
        if v.abs() > max {
            return Err(ParamError::unusable(
                format!("gait.{name}"),
                format!(
                    "unreachable: {v} m is more than the legs can span ({max:.4} m, with \
                     legs of {leg:.4} m)"
                ),
            ));
        }
    }
    let tc = p.step_period_s;
    let tf = p.max_clearance_time_s;
    if !(tf > 0.0 && tf < tc) {
        return Err(ParamError::inconsistent(
            "gait.max_clearance_time_s",
            "gait.step_period_s",
            format!("T_F must lie strictly between 0 and T_c = {tc} s (got {tf})"),
        ));
    }
    Ok(())
}

impl Gait {
    fn paths(&self) -> &PolynomialPaths {
        match &self.shape {
            Shape::Polynomial(p) => p,
            Shape::Measured(_) => unreachable!("only the polynomial gait's checks read its paths"),
        }
    }

    /// Fits the polynomials and checks conditions 1 and 2 of Section III along the gait.
    pub(super) fn polynomial_gait(
        params: GaitParams,
        model: &BipedModel,
    ) -> Result<Self, ParamError> {
        let p = &params;
        check_params(p, model)?;
        let tc = p.step_period_s;
        let tf = p.max_clearance_time_s;
        let half = p.step_length_m / 2.0;
        // (bounded T_c and spans: the end conditions always determine the cubics)
        let cubic = |field: &str, from: f64, to: f64| {
            Polynomial::fit(&[
                Condition::new(0.0, 0, from),
                Condition::new(tc, 0, to),
                Condition::new(0.0, 1, 0.0),
                Condition::new(tc, 1, 0.0),
            ])
            .ok_or_else(|| {
                ParamError::unusable(
                    format!("gait.{field}"),
                    format!("the cubic of eq. (14a)/(20) cannot be fitted with T_c = {tc} s"),
                )
            })
        };
        let swing_x = cubic("step_length_m", -half, half)?;
        let swing_y = Polynomial::fit(&[
            Condition::new(0.0, 0, 0.0),
            Condition::new(tc, 0, 0.0),
            Condition::new(0.0, 1, 0.0),
            Condition::new(tc, 1, 0.0),
            Condition::new(tf, 0, p.max_clearance_m),
            Condition::new(tf, 1, 0.0),
        ])
        .ok_or_else(|| {
            ParamError::unusable(
                "gait.max_clearance_time_s",
                "the quintic Y_SL cannot be fitted; move T_F towards T_c/2",
            )
        })?;
        let hip_x = cubic(
            "hip_half_travel_m",
            -p.hip_half_travel_m,
            p.hip_half_travel_m,
        )?;

        let x_at_tf = swing_x.eval(tf, 0);
        if (x_at_tf - p.max_clearance_x_m).abs() > X_F_TOLERANCE_M {
            return Err(ParamError::inconsistent(
                "gait.max_clearance_x_m",
                "gait.max_clearance_time_s",
                format!(
                    "the cubic swing path X_SL of eq. (14a) passes x = {x_at_tf:.6} m at T_F = {tf} s, \
                     so X_F = {} m cannot be met; set max_clearance_x_m = {x_at_tf:.6} (or move \
                     max_clearance_time_s)",
                    p.max_clearance_x_m
                ),
            ));
        }
        let lengths = model.links.map(|k| k.length_m);
        let gait = Self {
            params,
            shape: Shape::Polynomial(PolynomialPaths {
                swing_x,
                swing_y,
                hip_x,
            }),
            lengths,
        };
        gait.check_along_path()?;
        Ok(gait)
    }

    fn check_along_path(&self) -> Result<(), ParamError> {
        let tc = self.params.step_period_s;
        for i in 0..=CHECK_SAMPLES {
            let t = tc * i as f64 / CHECK_SAMPLES as f64;
            let y = self.paths().swing_y.eval(t, 0);
            if below_ground(y) {
                return Err(ParamError::unusable(
                    "gait.max_clearance_time_s",
                    format!(
                        "the swing tip would go {:.1} mm below the ground at t = {t:.3} s; move T_F \
                         (max_clearance_time_s) closer to T_c/2 = {} s",
                        -y * 1e3,
                        tc / 2.0
                    ),
                ));
            }
            if let Err((leg, failure, reach)) = self.try_reference(t) {
                let (lower, upper) = match leg {
                    Leg::Stance => (self.lengths[0], self.lengths[1]),
                    Leg::Swing => (self.lengths[4], self.lengths[3]),
                };
                let leg_name = match leg {
                    Leg::Stance => "stance",
                    Leg::Swing => "swing",
                };
                let message = match failure {
                    IkFailure::TooFar => format!(
                        "unreachable at t = {t:.3} s: the {leg_name} leg would need to span {reach:.4} m \
                         but it is {:.4} m long with the knee bent at least 1° (conditions 1 and 2 of \
                         Section III); lower hip_height_m or shorten step_length_m / hip_half_travel_m",
                        lower + upper
                    ),
                    IkFailure::TooClose => format!(
                        "unreachable at t = {t:.3} s: the {leg_name} hip-to-tip distance {reach:.4} m is \
                         below |L_thigh − L_shank| = {:.4} m (condition 1 of Section III); raise hip_height_m",
                        (upper - lower).abs()
                    ),
                };
                let field = match failure {
                    IkFailure::TooClose => "gait.hip_height_m",
                    IkFailure::TooFar if self.hip_can_fix(t, leg) => "gait.hip_height_m",
                    IkFailure::TooFar => match leg {
                        Leg::Stance => "gait.hip_half_travel_m",
                        Leg::Swing => "gait.step_length_m",
                    },
                };
                return Err(ParamError::unusable(field, message));
            }
        }
        Ok(())
    }

    /// Whether lowering the hip alone would help at time t (the horizontal span fits).
    fn hip_can_fix(&self, t: f64, leg: Leg) -> bool {
        let paths = self.paths();
        let (dx, lower, upper) = match leg {
            Leg::Stance => (paths.hip_x.eval(t, 0), self.lengths[0], self.lengths[1]),
            Leg::Swing => (
                paths.hip_x.eval(t, 0) - paths.swing_x.eval(t, 0),
                self.lengths[4],
                self.lengths[3],
            ),
        };
        spans_horizontally(dx, lower, upper)
    }

    /// The paper's gait's q_d at t: the checked IK, or the nearest posture where a leg
    /// is just out of reach ([`Gait::reference`]).
    pub(super) fn polynomial_reference(&self, t: f64) -> Reference {
        self.try_reference(t).unwrap_or_else(|_| {
            self.reference_with(t, |r, rd, rdd, a, b| Ok(leg_ik_unchecked(r, rd, rdd, a, b)))
                .unwrap_or_else(|_| unreachable!("the unchecked IK never fails"))
        })
    }

    fn try_reference(&self, t: f64) -> Result<Reference, (Leg, IkFailure, f64)> {
        self.reference_with(t, leg_ik)
    }

    fn reference_with(
        &self,
        t: f64,
        ik: impl Fn([f64; 2], [f64; 2], [f64; 2], f64, f64) -> Result<LegAngles, IkFailure>,
    ) -> Result<Reference, (Leg, IkFailure, f64)> {
        let (hip, tip) = self.cartesian(t);
        let l = self.lengths;
        // Stance leg: foot (0, 0) to hip; shank L₁ then thigh L₂; θ₁ = φ₁, θ₂ = φ₂.
        let stance = ik(hip[0], hip[1], hip[2], l[0], l[1])
            .map_err(|f| (Leg::Stance, f, hip[0][0].hypot(hip[0][1])))?;
        // Swing leg: tip to hip; shank L₅ then thigh L₄, pointing up; θ₅ = −φ₁, θ₄ = −φ₂.
        let rel = |k: usize| [hip[k][0] - tip[k][0], hip[k][1] - tip[k][1]];
        let swing = ik(rel(0), rel(1), rel(2), l[4], l[3])
            .map_err(|f| (Leg::Swing, f, rel(0)[0].hypot(rel(0)[1])))?;
        let theta_of = |s: [f64; 2], w: [f64; 2]| [s[0], s[1], 0.0, -w[1], -w[0]];
        let theta = theta_of(stance.angle, swing.angle);
        let theta_dot = theta_of(stance.rate, swing.rate);
        let theta_ddot = theta_of(stance.accel, swing.accel);
        let q = coords::q_from_theta(&theta);
        Ok(Reference {
            q,
            q_dot: coords::q_from_theta(&theta_dot),
            q_ddot: coords::q_from_theta(&theta_ddot),
            hip: hip[0],
            swing_tip: tip[0],
            knee_flexion: [stance.knee_flexion, swing.knee_flexion],
            // from q_d itself, as a sample's posture is drawn from q
            pose: pose_of_links(&l, &directions(&coords::theta_from_q(&q))),
        })
    }
}

#[derive(Clone, Copy, Debug)]
enum Leg {
    Stance,
    Swing,
}
