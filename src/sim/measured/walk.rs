//! A measured gait as the model's reference: periodic splines of the table's columns,
//! mapped to q_d(t), q̇_d(t), q̈_d(t) ([`super::segments`]).
//!
//! One walking step of the model is half a gait cycle (T_c = cycle time / 2): at local
//! time t ∈ [0, T_c] the stance leg is at p = 50 t / T_c % of its cycle (0 % is its
//! heel strike) and the swing leg at p + 50 % of its own, the same curves half a cycle
//! later. At t = T_c the swing leg reaches 100 % (heel strike) and the legs swap
//! (eq. 13): the new stance leg starts at 0 % = 100 % of the same periodic curve and
//! the new swing leg at 50 %, so relabel(q_d(T_c)) = q_d(0), and likewise q̇_d and
//! q̈_d (the splines are C² on the cycle): the reference has no jump at the switch.
//!
//! Departures, each needed for that continuity:
//! - the trunk is one segment, so its tilt is taken as the mean of the two legs' rows,
//!   ψ(p) = (ψ_file(p) + ψ_file(p + 50)) / 2, which repeats every half cycle as the
//!   relabeling needs (the file's own ψ, where it does, is unchanged);
//! - where the table has both 0 % and 100 % (they may differ by up to 1°), the spline
//!   passes through their mean at heel strike; every other sample it passes exactly.
//!
//! The ankle column does not enter the model, which has no foot.

use super::spline::PeriodicSpline;
use super::table::GaitTable;
use crate::coords;
use crate::model::{N, UP, directions, pose_of_links};
use crate::reference::Reference;

use super::segments::theta_from_segments;

/// The columns of a table as splines over the cycle (degrees against %).
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredGait {
    hip: PeriodicSpline,
    knee: PeriodicSpline,
    ankle: Option<PeriodicSpline>,
    pelvis: Option<PeriodicSpline>,
    trunk: Option<PeriodicSpline>,
    period_s: f64,
    lengths: [f64; N],
}

/// The joints' world positions and their first two derivatives: ([x, y], [ẋ, ẏ], [ẍ, ÿ]).
pub type Motion2 = [[f64; 2]; 3];

impl MeasuredGait {
    /// Splines through a checked table ([`GaitTable::check`]), for a step of
    /// `period_s` = T_c and the links `lengths`. `None` when the table was not checked
    /// (too few or unordered samples).
    pub fn new(table: &GaitTable, period_s: f64, lengths: [f64; N]) -> Option<Self> {
        let mut pct = table.cycle_pct.clone();
        let both_ends = table.has_both_ends();
        if both_ends {
            pct.pop();
        }
        let spline = |column: &Vec<f64>| -> Option<Option<PeriodicSpline>> {
            if column.is_empty() {
                return Some(None);
            }
            let mut values = column.clone();
            if both_ends {
                let last = values.pop()?;
                values[0] = 0.5 * (values[0] + last);
            }
            PeriodicSpline::new(&pct, &values, 100.0).map(Some)
        };
        Some(Self {
            hip: spline(&table.hip_flexion_deg)??,
            knee: spline(&table.knee_flexion_deg)??,
            ankle: spline(&table.ankle_dorsiflexion_deg)?,
            pelvis: spline(&table.pelvis_tilt_deg)?,
            trunk: spline(&table.trunk_tilt_deg)?,
            period_s,
            lengths,
        })
    }

    /// T_c, s.
    pub fn period(&self) -> f64 {
        self.period_s
    }

    /// The cycle % of the stance and the swing leg at local step time t.
    pub fn cycle_pct_at(&self, t: f64) -> (f64, f64) {
        let p = 50.0 * t / self.period_s;
        (p, p + 50.0)
    }

    /// One column at cycle % p: (value, d/dp, d²/dp²) in degrees and per %.
    pub fn column_at(&self, name: &str, p: f64) -> Option<[f64; 3]> {
        let spline = match name {
            "hip_flexion_deg" => Some(&self.hip),
            "knee_flexion_deg" => Some(&self.knee),
            "ankle_dorsiflexion_deg" => self.ankle.as_ref(),
            "pelvis_tilt_deg" => self.pelvis.as_ref(),
            "trunk_tilt_deg" => self.trunk.as_ref(),
            _ => None,
        }?;
        Some(spline.eval(p))
    }

    /// The segment angles σ ([`super::segments`]) and their time derivatives at local
    /// step time t: [σ, σ̇, σ̈], rad, rad/s, rad/s².
    pub fn segments(&self, t: f64) -> [[f64; N]; 3] {
        let (p_stance, p_swing) = self.cycle_pct_at(t);
        let zero = [0.0; 3];
        let at = |s: Option<&PeriodicSpline>, p: f64| s.map_or(zero, |s| s.eval(p));
        let (hip_st, hip_sw) = (self.hip.eval(p_stance), self.hip.eval(p_swing));
        let (knee_st, knee_sw) = (self.knee.eval(p_stance), self.knee.eval(p_swing));
        let (pel_st, pel_sw) = (
            at(self.pelvis.as_ref(), p_stance),
            at(self.pelvis.as_ref(), p_swing),
        );
        let (tr_st, tr_sw) = (
            at(self.trunk.as_ref(), p_stance),
            at(self.trunk.as_ref(), p_swing),
        );
        // d/dt = (50 / T_c) d/dp; degrees to radians
        let rate = 50.0 / self.period_s;
        std::array::from_fn(|d| {
            let scale = rate.powi(d as i32) * std::f64::consts::PI / 180.0;
            let stance_thigh = hip_st[d] - pel_st[d];
            let swing_thigh = hip_sw[d] - pel_sw[d];
            let trunk = 0.5 * (tr_st[d] + tr_sw[d]);
            [
                stance_thigh - knee_st[d],
                stance_thigh,
                -trunk,
                swing_thigh,
                swing_thigh - knee_sw[d],
            ]
            .map(|v| v * scale)
        })
    }

    /// θ, θ̇, θ̈ of the desired motion at local step time t.
    pub fn theta(&self, t: f64) -> [[f64; N]; 3] {
        self.segments(t).map(|s| theta_from_segments(&s))
    }

    /// The desired motion at local step time t.
    pub fn reference(&self, t: f64) -> Reference {
        let [theta, theta_dot, theta_ddot] = self.theta(t);
        let (p_stance, p_swing) = self.cycle_pct_at(t);
        let pose = pose_of_links(&self.lengths, &directions(&theta));
        Reference {
            q: coords::q_from_theta(&theta),
            q_dot: coords::q_from_theta(&theta_dot),
            q_ddot: coords::q_from_theta(&theta_ddot),
            hip: pose.hip,
            swing_tip: pose.swing_tip,
            knee_flexion: [self.knee.eval(p_stance)[0], self.knee.eval(p_swing)[0]]
                .map(f64::to_radians),
            pose,
        }
    }

    /// The hip's and the swing ankle's motion at local step time t, in the stance frame.
    pub fn cartesian(&self, t: f64) -> (Motion2, Motion2) {
        let [theta, rate, accel] = self.theta(t);
        let mut hip = [[0.0; 2]; 3];
        let mut tip = [[0.0; 2]; 3];
        for j in [0, 1, 3, 4] {
            let (s, c) = theta[j].sin_cos();
            let l = self.lengths[j];
            let up = UP[j];
            // e = (sin θ, s cos θ), ė = (cos θ, −s sin θ) θ̇, ë = (cos θ, −s sin θ) θ̈ − e θ̇²
            let e = [s, up * c];
            let e1 = [c, -up * s];
            let terms = [
                e,
                [e1[0] * rate[j], e1[1] * rate[j]],
                [
                    e1[0] * accel[j] - e[0] * rate[j] * rate[j],
                    e1[1] * accel[j] - e[1] * rate[j] * rate[j],
                ],
            ];
            for d in 0..3 {
                for k in 0..2 {
                    tip[d][k] += l * terms[d][k];
                    if j < 2 {
                        hip[d][k] += l * terms[d][k];
                    }
                }
            }
        }
        (hip, tip)
    }
}
