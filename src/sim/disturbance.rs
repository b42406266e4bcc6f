//! The external disturbance of eq. (50), applied on the plant side only.

use serde::{Deserialize, Serialize};

use super::controller::sign;
use super::error::{ParamError, Range};
use super::model::N;

/// τ_dist,i = A sin(ω t) sgn(q̇ᵢ) (eq. 50), ω = 2π f, t the global time, q̇ᵢ the
/// actual velocity of the same joint, sgn(0) = 0. Defaults: A = 10 N·m, f = 3 Hz
/// (ω = 6π rad/s), every joint enabled, the disturbance itself off (Case 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DisturbanceParams {
    /// Whether the disturbance acts at all (default false; Case 2 turns it on).
    pub enabled: bool,
    /// Amplitude A in N·m (default 10).
    pub amplitude_nm: f64,
    /// Frequency f in Hz (default 3, i.e. ω = 6π rad/s).
    pub frequency_hz: f64,
    /// Which joints q0..q4 it acts on (default all).
    pub joints: [bool; N],
}

impl Default for DisturbanceParams {
    fn default() -> Self {
        Self {
            enabled: false,
            amplitude_nm: 10.0,
            frequency_hz: 3.0,
            joints: [true; N],
        }
    }
}

impl DisturbanceParams {
    /// The paper's Case 2 disturbance, switched on.
    pub fn paper_case2() -> Self {
        Self {
            enabled: true,
            ..Self::default()
        }
    }

    /// Checks the values.
    pub fn validate(&self) -> Result<(), ParamError> {
        Range::at_least(0.0).in_unit("N·m").check(
            "disturbance.amplitude_nm",
            self.amplitude_nm,
            "",
        )?;
        Range::at_least(0.0).in_unit("Hz").check(
            "disturbance.frequency_hz",
            self.frequency_hz,
            "",
        )?;
        use super::params::MAX_DISTURBANCE;
        ParamError::at_most(
            "disturbance.amplitude_nm",
            self.amplitude_nm,
            MAX_DISTURBANCE,
            "N·m",
            "the paper uses 10",
        )?;
        ParamError::at_most(
            "disturbance.frequency_hz",
            self.frequency_hz,
            MAX_DISTURBANCE,
            "Hz",
            "the paper uses 3",
        )?;
        Ok(())
    }

    /// The disturbance torques at global time `t_s` and actual joint rates `q_dot`.
    // (t, q̇) => τ_dist
    pub fn torque(&self, t_s: f64, q_dot: &[f64; N]) -> [f64; N] {
        self.torque_from_wave(self.wave(t_s), q_dot)
    }

    /// The common factor A sin(ωt) of eq. (50) at global time `t_s` (0 when off).
    #[inline]
    pub fn wave(&self, t_s: f64) -> f64 {
        if !self.enabled {
            return 0.0;
        }
        self.amplitude_nm * (std::f64::consts::TAU * self.frequency_hz * t_s).sin()
    }

    /// The torques for a [`Self::wave`] value: wave · sgn(q̇ᵢ) on the selected joints.
    #[inline]
    pub fn torque_from_wave(&self, wave: f64, q_dot: &[f64; N]) -> [f64; N] {
        if !self.enabled {
            return [0.0; N];
        }
        std::array::from_fn(|i| {
            if self.joints[i] {
                wave * sign(q_dot[i])
            } else {
                0.0
            }
        })
    }
}
