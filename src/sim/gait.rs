//! Reference gait (Section III): swing-tip and hip paths, inverse kinematics, and the
//! desired joint trajectory q_d(t), q̇_d(t), q̈_d(t).
//!
//! All positions are in the stance frame (origin at the stance foot, y up).
//!
//! - Swing tip X_SL(t): cubic (eq. 14a) through X(0) = −L_SL/2, X(T_c) = L_SL/2 with
//!   zero velocity at both ends (eq. 15, 17, 19). Eq. (14a) lists a fifth condition,
//!   X(T_F) = X_F (eq. 18), which a cubic cannot honour in general: gaitlab keeps the
//!   four end conditions (they make the gait periodic and let the velocities be reset
//!   to zero at each step) and *checks* X_F: a gait whose X_F differs from the cubic's
//!   X_SL(T_F) by more than 1 mm is refused, with the value X_F would need. For the
//!   defaults (T_F = T_c/2, X_F = 0) the cubic meets X_F exactly.
//! - Swing tip Y_SL(t): quintic (eq. 14b), the six conditions of eq. (16)-(19).
//! - Hip X_hip(t): cubic (eq. 20, 21); Y_hip = H_hip (eq. 22).
//! - Torso erect: θ₃ = 0 (eq. 28).
//! - Inverse kinematics (eq. 23-29), with eq. (25) corrected: the printed
//!   α = sin⁻¹(L₀ / (X_hip − X_tip)) is upside down; the angle of the tip-to-hip line
//!   from the vertical is α = sin⁻¹((X_hip − X_tip) / L₀), computed here as
//!   atan2(X_hip − X_tip, Y_hip − Y_tip). β (eq. 24) is computed with the cosine rule,
//!   which stays right when β passes 90° where sin⁻¹ would not. The knees bend
//!   forward (the knee lies on the +x side of the foot-hip line) on both legs.
//! - Velocities and accelerations are analytic: J φ̇ = ṙ, J φ̈ = r̈ − J̇ φ̇ for each leg,
//!   with J the 2×2 Jacobian of the leg, never finite differences.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::coords;
use super::error::ParamError;
use super::gait_tolerances::{below_ground, breaks_period, spans_horizontally};
use super::leg_ik::leg_ik_unchecked;
pub use super::leg_ik::{IkFailure, LegAngles, MIN_KNEE_FLEXION_RAD, leg_ik};
use super::measured::segments::clinical_from_q;
use super::measured::{GaitTable, MeasuredGait};
use super::model::{BipedModel, N, directions, pose_of_links};
use super::params::STEP_PERIOD_RANGE_S;
use super::poly::{Condition, Polynomial};
pub use super::reference::Reference;

/// How far X_F may be from the cubic's X_SL(T_F), in m.
pub const X_F_TOLERANCE_M: f64 = 1e-3;

/// Samples per step used to check conditions 1 and 2 along the gait.
const CHECK_SAMPLES: usize = 2000;

/// Gait parameters of Section III. Defaults: the paper's stance posture at t = 0
/// (q₀ = −10°, q₁ = 15°) and a gait that is periodic under the relabeling.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GaitParams {
    /// Step length L_SL in m (default 1.136045 = 4 x_hip): the swing tip goes from
    /// −L_SL/2 to +L_SL/2 (eq. 15).
    pub step_length_m: f64,
    /// Single-support period T_c in s (default 1.0).
    pub step_period_s: f64,
    /// Maximum clearance H_F of the swing tip in m (default 0.05), eq. (18).
    pub max_clearance_m: f64,
    /// Time T_F of the maximum clearance in s (default 0.5), 0 < T_F < T_c.
    pub max_clearance_time_s: f64,
    /// Position X_F of the maximum clearance in m (default 0), eq. (18). It must agree
    /// with the cubic X_SL(T_F) (see the module docs).
    pub max_clearance_x_m: f64,
    /// Hip half-travel x_hip in m (default 0.284011): X_hip goes from −x_hip to x_hip.
    pub hip_half_travel_m: f64,
    /// Hip height H_hip in m (default 0.835659), eq. (22).
    pub hip_height_m: f64,
    /// Which gait the model walks: `"polynomial"`, the paper's Section III (the
    /// default, from the fields above), or `"table"`, a measured gait's joint angles
    /// from `[gait.table]` (then none of the fields above is read: T_c is half the
    /// table's cycle time, [`GaitParams::period_s`]).
    #[serde(skip_serializing_if = "GaitSource::is_polynomial")]
    pub source: GaitSource,
    /// A measured gait's samples ([`crate::measured`]); kept when `source` is
    /// `"polynomial"`, so that a preset can switch between the two.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub table: Option<GaitTable>,
}

/// Where the reference comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GaitSource {
    /// The cubic and quintic paths of Section III and their inverse kinematics.
    #[default]
    Polynomial,
    /// A measured gait's table of joint angles ([`crate::measured`]).
    Table,
}

impl GaitSource {
    /// Whether it is the paper's polynomial gait.
    pub fn is_polynomial(&self) -> bool {
        *self == Self::Polynomial
    }
}

impl Default for GaitParams {
    fn default() -> Self {
        Self {
            step_length_m: 1.136045,
            step_period_s: 1.0,
            max_clearance_m: 0.05,
            max_clearance_time_s: 0.5,
            max_clearance_x_m: 0.0,
            hip_half_travel_m: 0.284011,
            hip_height_m: 0.835659,
            source: GaitSource::Polynomial,
            table: None,
        }
    }
}

/// Why a gait does not repeat from step to step ([`Gait::periodicity_defect`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodicityDefect {
    /// The joint that jumps most (0-based q index).
    pub joint: usize,
    /// Its jump at each step change, degrees.
    pub jump_deg: f64,
    /// The `gait.hip_half_travel_m` that makes the gait periodic (L_SL / 4).
    pub hip_half_travel_m: f64,
}

impl std::fmt::Display for PeriodicityDefect {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the gait does not repeat from step to step: at every step change q{} ({}) \
             jumps by {:+.2}°; set gait.hip_half_travel_m = {} (x_hip = L_SL/4) to remove it",
            self.joint,
            super::model::JOINT_NAMES[self.joint],
            self.jump_deg,
            self.hip_half_travel_m
        )
    }
}

/// A validated gait: the paper's polynomials or a measured table, and the leg lengths.
#[derive(Clone, Debug, PartialEq)]
pub struct Gait {
    /// The parameters it was built from.
    pub params: GaitParams,
    shape: Shape,
    /// L₁..L₅ in m.
    lengths: [f64; N],
}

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

#[derive(Clone, Debug, PartialEq)]
enum Shape {
    Polynomial(PolynomialPaths),
    Measured(Arc<MeasuredGait>),
}

impl GaitParams {
    /// T_c, s: `step_period_s`, or half the cycle time of a measured gait.
    pub fn period_s(&self) -> f64 {
        match (&self.source, &self.table) {
            (GaitSource::Table, Some(t)) => t.cycle_s / 2.0,
            _ => self.step_period_s,
        }
    }

    /// Whether the measured table is the gait walked.
    pub fn measured_source(&self) -> bool {
        self.source == GaitSource::Table && self.table.is_some()
    }

    /// Checks the parameters against the model and builds the gait.
    pub fn build(&self, model: &BipedModel) -> Result<Gait, ParamError> {
        Gait::new(self.clone(), model)
    }
}

impl Gait {
    /// Builds the gait of `params`: the paper's polynomials (Section III, checked
    /// along the path) or, for `source = "table"`, the measured table's splines. A
    /// table is checked whichever the source.
    pub fn new(params: GaitParams, model: &BipedModel) -> Result<Self, ParamError> {
        if let Some(table) = &params.table {
            table.check().map_err(|d| {
                let at = d.row.map(|r| format!("[{r}]")).unwrap_or_default();
                ParamError::new(format!("gait.table.{}{at}", d.column), d.message)
            })?;
        }
        match params.source {
            GaitSource::Polynomial => Self::polynomial_gait(params, model),
            GaitSource::Table => Self::measured_gait(params, model),
        }
    }

    /// A measured gait: the table's splines, T_c = half its cycle time (checked with
    /// the table).
    fn measured_gait(params: GaitParams, model: &BipedModel) -> Result<Self, ParamError> {
        let tc = params.period_s();
        let Some(table) = &params.table else {
            return Err(ParamError::new(
                "gait.source",
                "\"table\" needs the samples in [gait.table] (gaitlab gait import FILE.csv writes them)",
            ));
        };
        let lengths = model.links.map(|k| k.length_m);
        let measured = MeasuredGait::new(table, tc, lengths).ok_or_else(|| {
            ParamError::new("gait.table.cycle_pct", "the samples do not make a spline")
        })?;
        Ok(Self {
            shape: Shape::Measured(Arc::new(measured)),
            params,
            lengths,
        })
    }

    /// The paper's polynomial paths (Section III), or `None` for a measured gait.
    pub fn polynomial(&self) -> Option<&PolynomialPaths> {
        match &self.shape {
            Shape::Polynomial(p) => Some(p),
            Shape::Measured(_) => None,
        }
    }

    /// The measured gait, or `None` for the paper's.
    pub fn measured(&self) -> Option<&MeasuredGait> {
        match &self.shape {
            Shape::Polynomial(_) => None,
            Shape::Measured(m) => Some(m),
        }
    }

    /// Any gait of the model as one leg's clinical cycle, `samples` instants from 0 % to
    /// 100 % (at least 21): the leg that stands in step 0 gives 0-50 % (stance, hip
    /// flexion = its thigh's σ, knee = q₁), the swing leg of the same step 50-100 % (the
    /// gait is the same every step in the model's labels: hip = σ₄, knee = q₄). There is no
    /// pelvis (tilt 0); the trunk column is written when the torso leans anywhere; the
    /// ankle column only for a measured gait that had one.
    pub fn clinical_table(&self, samples: usize) -> GaitTable {
        let gait = self;
        let samples = samples.max(21);
        let tc = gait.period();
        let mut table = GaitTable {
            cycle_s: 2.0 * tc,
            ..GaitTable::default()
        };
        for i in 0..samples {
            let pct = 100.0 * i as f64 / (samples - 1) as f64;
            let (leg, trunk) = if pct <= 50.0 {
                let (stance, _, trunk) = clinical_from_q(&gait.reference(tc * pct / 50.0).q);
                (stance, trunk)
            } else {
                let (_, swing, trunk) =
                    clinical_from_q(&gait.reference(tc * (pct - 50.0) / 50.0).q);
                (swing, trunk)
            };
            table.cycle_pct.push(pct);
            table.hip_flexion_deg.push(leg.hip_flexion.to_degrees());
            table.knee_flexion_deg.push(leg.knee_flexion.to_degrees());
            table.trunk_tilt_deg.push(trunk.to_degrees());
            if let Some(ankle) = gait
                .measured()
                .and_then(|m| m.column_at("ankle_dorsiflexion_deg", pct))
            {
                table.ankle_dorsiflexion_deg.push(ankle[0]);
            }
        }
        if table.trunk_tilt_deg.iter().all(|v| v.abs() < 1e-12) {
            table.trunk_tilt_deg.clear();
        }
        table
    }

    /// Whether the joint rates carry across the switch (eq. 13 applied to q̇ as to q):
    /// a measured gait's, which are not zero at heel strike. The paper's gait has zero
    /// rates at both ends of a step, and the walk resets q̇ to zero there.
    pub fn keeps_rates_at_switch(&self) -> bool {
        self.measured().is_some()
    }

    fn paths(&self) -> &PolynomialPaths {
        match &self.shape {
            Shape::Polynomial(p) => p,
            Shape::Measured(_) => unreachable!("only the polynomial gait's checks read its paths"),
        }
    }

    /// Fits the polynomials and checks conditions 1 and 2 of Section III along the gait.
    fn polynomial_gait(params: GaitParams, model: &BipedModel) -> Result<Self, ParamError> {
        let p = &params;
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
                return Err(ParamError::new(
                    format!("gait.{name}"),
                    "must be a finite number",
                ));
            }
        }
        let positive = [
            ("step_length_m", p.step_length_m),
            ("step_period_s", p.step_period_s),
            ("max_clearance_m", p.max_clearance_m),
            ("hip_height_m", p.hip_height_m),
        ];
        for (name, v) in positive {
            if v <= 0.0 {
                return Err(ParamError::new(
                    format!("gait.{name}"),
                    format!("must be > 0 (got {v})"),
                ));
            }
        }
        if p.hip_half_travel_m < 0.0 {
            return Err(ParamError::new(
                "gait.hip_half_travel_m",
                format!("must be >= 0 (got {})", p.hip_half_travel_m),
            ));
        }
        let (lo, hi) = STEP_PERIOD_RANGE_S;
        if !(lo..=hi).contains(&p.step_period_s) {
            return Err(ParamError::new(
                "gait.step_period_s",
                format!(
                    "T_c must be from {lo} to {hi} s (got {}); the paper uses 1",
                    p.step_period_s
                ),
            ));
        }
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
                return Err(ParamError::new(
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
            return Err(ParamError::new(
                "gait.max_clearance_time_s",
                format!("T_F must lie strictly between 0 and T_c = {tc} s (got {tf})"),
            ));
        }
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
                ParamError::new(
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
            ParamError::new(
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
            return Err(ParamError::new(
                "gait.max_clearance_x_m",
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
                return Err(ParamError::new(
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
                return Err(ParamError::new(field, message));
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

    /// Step period T_c in s.
    pub fn period(&self) -> f64 {
        self.params.period_s()
    }

    /// Hip and swing-tip paths at time t: ([x, y], [ẋ, ẏ], [ẍ, ÿ]) each.
    pub fn cartesian(&self, t: f64) -> ([[f64; 2]; 3], [[f64; 2]; 3]) {
        let paths = match &self.shape {
            Shape::Polynomial(p) => p,
            Shape::Measured(m) => return m.cartesian(t),
        };
        let hx = paths.hip_x.eval3(t);
        let sx = paths.swing_x.eval3(t);
        let sy = paths.swing_y.eval3(t);
        let hip = [
            [hx[0], self.params.hip_height_m],
            [hx[1], 0.0],
            [hx[2], 0.0],
        ];
        let tip = [[sx[0], sy[0]], [sx[1], sy[1]], [sx[2], sy[2]]];
        (hip, tip)
    }

    /// How far the reference jumps at a step change: relabel(q_d(T_c)) − q_d(0) per
    /// joint, rad (eq. 13 maps the end of a step to the start of the next; a periodic
    /// gait makes this zero). The desired rates are zero at both ends of every gait
    /// (eq. 14-22), so the velocity reset adds no jump of its own.
    pub fn step_change_jump(&self) -> [f64; N] {
        let end = coords::relabel(&self.reference(self.period()).q);
        let start = self.reference(0.0).q;
        std::array::from_fn(|i| end[i] - start[i])
    }

    /// When the gait does not repeat from step to step (a reference jump above
    /// `PERIODIC_JUMP_DEG` = 0.01° at the step change): the joint with the largest
    /// jump, the jump in degrees, and the hip half-travel x_hip = L_SL / 4 that removes
    /// it (the other parameters kept; the condition of the default gait).
    pub fn periodicity_defect(&self) -> Option<PeriodicityDefect> {
        let jump = self.step_change_jump();
        let (joint, worst) = (0..N)
            .map(|i| (i, jump[i]))
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))?;
        breaks_period(worst.to_degrees()).then(|| PeriodicityDefect {
            joint,
            jump_deg: worst.to_degrees(),
            hip_half_travel_m: self.params.step_length_m / 4.0,
        })
    }

    /// The desired joint motion at local step time t ∈ [0, T_c].
    ///
    /// The legs reach at every one of the samples checked when the gait was built;
    /// between two of them, or outside [0, T_c] where the polynomials are
    /// extrapolated, a leg just out of reach takes the nearest posture (never a panic).
    // (t) => q_d, q̇_d, q̈_d
    pub fn reference(&self, t: f64) -> Reference {
        if let Shape::Measured(m) = &self.shape {
            return m.reference(t);
        }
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
