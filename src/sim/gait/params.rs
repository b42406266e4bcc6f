//! The gait's parameters as a preset holds them (`[gait]`): Section III's paths, or a
//! measured table.

use serde::{Deserialize, Serialize};

use super::Gait;
use crate::error::ParamError;
use crate::measured::GaitTable;
use crate::model::BipedModel;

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
