//! Integration and run parameters, and the limits that keep every run bounded.

use serde::{Deserialize, Serialize};

use super::error::{ParamError, Range};
use super::integrator::Integrator;
use super::model::N;

/// At most this many integrator steps per walking step: a dt below T_c / 1e7 is
/// refused (it would take hours and, with a reference table, gigabytes).
pub const MAX_SUBSTEPS_PER_STEP: usize = 10_000_000;

/// At most this many walking steps per run (about 11 simulated days at T_c = 1 s).
pub const MAX_STEPS: usize = 1_000_000;

// The model's physical bounds, also named here with the other limits.
pub use super::limits::{MAX_GRAVITY_MPS2, MAX_INERTIA_KGM2, MAX_LENGTH_M, MAX_MASS_KG};

/// Shortest and longest step period T_c, s: the time polynomials of Section III are
/// fitted in seconds, and t⁵ must stay well inside double precision.
pub const STEP_PERIOD_RANGE_S: (f64, f64) = (0.01, 100.0);
/// Largest controller gain K_p, K_d, λ, k, φ (in their units).
pub const MAX_GAIN: f64 = 1e12;
/// Largest disturbance amplitude (N·m) and frequency (Hz).
pub const MAX_DISTURBANCE: f64 = 1e4;
/// Largest friction coefficient (N·m·s/rad viscous, N·m Coulomb).
pub const MAX_FRICTION: f64 = 1e4;
/// Largest initial joint angle, degrees (a full turn).
pub const MAX_INITIAL_ANGLE_DEG: f64 = 360.0;
/// Largest `max_joint_speed_radps`, rad/s.
pub const MAX_JOINT_SPEED_RADPS: f64 = 1e6;

/// Integration and run parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimParams {
    /// Integrator time step in s (default 0.001). If it does not divide T_c, it is
    /// rounded down so that a whole number of steps fills T_c (the summary reports the
    /// one used). At most T_c, at least T_c / 1e7.
    pub dt_s: f64,
    /// The integration scheme (default `rk4`; `semi-implicit-euler` for teaching).
    pub integrator: Integrator,
    /// Number of walking steps (default 1; at most 1,000,000).
    pub steps: usize,
    /// Initial relative angles q0..q4 in degrees (default the paper's −10, 15, −25, −10, 15).
    pub initial_q_deg: [f64; N],
    /// Initial relative rates in rad/s (default 0).
    pub initial_q_dot_radps: [f64; N],
    /// A joint faster than this (rad/s) stops the run as diverged (default 100).
    pub max_joint_speed_radps: f64,
}

impl Default for SimParams {
    fn default() -> Self {
        Self {
            dt_s: 0.001,
            integrator: Integrator::Rk4,
            steps: 1,
            initial_q_deg: [-10.0, 15.0, -25.0, -10.0, 15.0],
            initial_q_dot_radps: [0.0; N],
            max_joint_speed_radps: 100.0,
        }
    }
}

impl SimParams {
    /// Checks the values against the step period T_c.
    pub fn validate(&self, step_period_s: f64) -> Result<(), ParamError> {
        Range::above(0.0).in_unit("s").check(
            "simulation.dt_s",
            self.dt_s,
            "0.001 is the default",
        )?;
        if self.dt_s > step_period_s {
            return Err(ParamError::inconsistent(
                "simulation.dt_s",
                "gait.step_period_s",
                format!(
                    "must be at most T_c = {step_period_s} s (got {}); 0.001 is the default",
                    self.dt_s
                ),
            ));
        }
        if substeps_per_step(step_period_s, self.dt_s) > MAX_SUBSTEPS_PER_STEP {
            return Err(ParamError::inconsistent(
                "simulation.dt_s",
                "gait.step_period_s",
                format!(
                    "{} s is too small: one walking step of T_c = {step_period_s} s would take more \
                     than {MAX_SUBSTEPS_PER_STEP} integrator steps; use dt >= {:e} s (0.001 is the default)",
                    self.dt_s,
                    step_period_s / MAX_SUBSTEPS_PER_STEP as f64
                ),
            ));
        }
        Range::between(1.0, MAX_STEPS as f64).check("simulation.steps", self.steps as f64, "")?;
        let max_speed = self.max_joint_speed_radps;
        Range::above(0.0).in_unit("rad/s").check(
            "simulation.max_joint_speed_radps",
            max_speed,
            "",
        )?;
        ParamError::at_most(
            "simulation.max_joint_speed_radps",
            max_speed,
            MAX_JOINT_SPEED_RADPS,
            "rad/s",
            "faster is not a joint's motion",
        )?;
        for i in 0..N {
            if !self.initial_q_deg[i].is_finite() {
                return Err(ParamError::not_finite(
                    format!("simulation.initial_q_deg[{i}]"),
                    self.initial_q_deg[i],
                ));
            }
            ParamError::at_most(
                format!("simulation.initial_q_deg[{i}]"),
                self.initial_q_deg[i],
                MAX_INITIAL_ANGLE_DEG,
                "degrees",
                "a joint angle is at most a full turn",
            )?;
            let v = self.initial_q_dot_radps[i];
            if !v.is_finite() {
                return Err(ParamError::not_finite(
                    format!("simulation.initial_q_dot_radps[{i}]"),
                    v,
                ));
            }
            if v.abs() > max_speed {
                return Err(ParamError::inconsistent(
                    format!("simulation.initial_q_dot_radps[{i}]"),
                    "simulation.max_joint_speed_radps",
                    format!(
                        "must be at most simulation.max_joint_speed_radps = {max_speed} rad/s in \
                         magnitude (got {v}): the run would stop as diverged at once"
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Integrator steps per walking step for a requested dt: dt is rounded down so that a
/// whole number of steps fills T_c. Saturates (rather than overflowing) for absurd dt:
/// a float's `as usize` gives `usize::MAX` for +∞ and anything above it, and `max(1.0)`
/// has already turned a NaN into 1.
pub fn substeps_per_step(step_period_s: f64, dt_s: f64) -> usize {
    ((step_period_s / dt_s) - 1e-9).ceil().max(1.0) as usize
}
