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

mod params;
mod polynomial;

use std::sync::Arc;

use super::coords;
use super::error::ParamError;
use super::gait_tolerances::breaks_period;
pub use super::leg_ik::{IkFailure, LegAngles, MIN_KNEE_FLEXION_RAD, leg_ik};
use super::measured::segments::clinical_from_q;
use super::measured::{GaitTable, MeasuredGait};
use super::model::{BipedModel, N};
pub use super::reference::Reference;
pub use params::{GaitParams, GaitSource};
pub use polynomial::{PolynomialPaths, X_F_TOLERANCE_M};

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

#[derive(Clone, Debug, PartialEq)]
enum Shape {
    Polynomial(PolynomialPaths),
    Measured(Arc<MeasuredGait>),
}
impl Gait {
    /// Builds the gait of `params`: the paper's polynomials (Section III, checked
    /// along the path) or, for `source = "table"`, the measured table's splines. A
    /// table is checked whichever the source.
    pub fn new(params: GaitParams, model: &BipedModel) -> Result<Self, ParamError> {
        if let Some(table) = &params.table {
            table.check().map_err(|d| {
                let at = d.row.map(|r| format!("[{r}]")).unwrap_or_default();
                ParamError::unusable(format!("gait.table.{}{at}", d.column), d.message)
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
            return Err(ParamError::inconsistent(
                "gait.source",
                "gait.table",
                "\"table\" needs the samples in [gait.table] (gaitlab gait import FILE.csv writes them)",
            ));
        };
        let lengths = model.links.map(|k| k.length_m);
        let measured = MeasuredGait::new(table, tc, lengths).ok_or_else(|| {
            ParamError::unusable("gait.table.cycle_pct", "the samples do not make a spline")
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
        self.polynomial_reference(t)
    }
}
