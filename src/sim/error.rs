//! Typed errors of the simulation core: a run that cannot go on ([`SimError`]), and
//! a parameter that cannot be used ([`ParamError`], in its own module).

use thiserror::Error;

pub use super::param_error::{Bounds, ParamError, Range};

/// A simulation that cannot go on.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SimError {
    /// The inertia matrix lost positive definiteness at this pivot of its LDLᵀ
    /// factorisation (0-based, the link θ₁..θ₅ of that row): the state is no longer
    /// finite or the model is degenerate.
    #[error(
        "the inertia matrix is not positive definite (pivot {pivot}): the state is no longer finite"
    )]
    SingularInertia {
        /// Row of D where the factorisation failed.
        pivot: usize,
    },
    /// A state component became NaN/inf or a joint speed passed the bound.
    #[error(
        "the simulation diverged at t = {t_s:.4} s (step {step_number}): {joint} (q{index}) {what}; \
         lower the gains, the disturbance amplitude or dt, or raise simulation.max_joint_speed_radps",
        step_number = .step + 1
    )]
    Diverged {
        /// Global time of the first bad state, in s.
        t_s: f64,
        /// Step index (0-based; the message counts steps from 1, as the app does).
        step: usize,
        /// Joint index 0..4.
        index: usize,
        /// Joint name.
        joint: &'static str,
        /// Which quantity of that joint failed.
        quantity: Quantity,
        /// What went wrong, e.g. "speed 512.3 rad/s exceeds 100 rad/s".
        what: String,
    },
    /// The hip went below the ground: the biped fell.
    #[error(
        "the biped fell at t = {t_s:.4} s (step {step_number}): the hip is {hip_height_m:.3} m above the ground; \
         actuate the ankle, raise the gains or lower the disturbance",
        step_number = .step + 1
    )]
    Fell {
        /// Global time, s.
        t_s: f64,
        /// Step index.
        step: usize,
        /// Hip height in the stance frame, m.
        hip_height_m: f64,
    },
    /// Heel strike with an impact (`ground.heel_strike = "impact"`) would drive the
    /// old stance foot into the ground: an impact of double support, which the
    /// single-support model cannot take ([`super::impact`]).
    #[error(
        "heel strike at t = {t_s:.4} s (end of step {step_number}): after the impact the old stance foot \
         would move down at {down_mps:.4} m/s, into the ground; that is a double-support impact, which this \
         model cannot take: use ground.heel_strike = \"reset\" or \"carry\", or a gait that lands with \
         the body moving forward",
        step_number = .step + 1,
        down_mps = -.stance_ankle_rate_mps
    )]
    DoubleSupport {
        /// Global time of the heel strike, s.
        t_s: f64,
        /// The step that ended (0-based).
        step: usize,
        /// The old stance ankle's vertical rate just after the impact, m/s (< 0).
        stance_ankle_rate_mps: f64,
    },
    /// A failure right after a joint's torque hit its actuator limit.
    #[error(
        "the {joint} (q{index}) torque was saturated at its {limit_nm} N·m limit when the run failed \
         at t = {t_s:.4} s (step {step_number}): {failure}; raise actuators.torque_limit_nm[{index}] or ask for \
         less (lower gains, a gentler gait)",
        step_number = .step + 1
    )]
    Saturated {
        /// Global time, s.
        t_s: f64,
        /// Step index.
        step: usize,
        /// Joint index.
        index: usize,
        /// Joint name.
        joint: &'static str,
        /// Its limit, N·m.
        limit_nm: f64,
        /// The failure itself.
        failure: String,
    },
    /// A failure of a run under the adaptive law: the failure itself, and what to
    /// change of that law.
    #[error(
        "{failure}; with the adaptive law, lower controller.adaptation_gain or \
         controller.lambda, raise controller.damping, or narrow the estimates' bounds \
         (controller.estimate_min_ratio, controller.estimate_max_ratio)"
    )]
    Adaptive {
        /// The failure, as any law's run reports it.
        failure: Box<SimError>,
    },
    /// A failure of a run under a sampled controller ([`super::sampled`]): the
    /// failure itself, and the clock as what to change first.
    #[error(
        "{failure}; the controller runs at {rate_hz} Hz with a {delay_s} s delay: raise \
         controller.rate_hz or lower controller.delay_s (or set rate_hz = 0 for the paper's \
         continuous law)"
    )]
    Sampled {
        /// The controller's rate, Hz.
        rate_hz: f64,
        /// Its delay, s.
        delay_s: f64,
        /// The failure, as a continuous law's run reports it.
        failure: Box<SimError>,
    },
}

impl SimError {
    /// The failure itself, whichever law's advice wraps it.
    pub fn root(&self) -> &SimError {
        match self {
            Self::Adaptive { failure } | Self::Sampled { failure, .. } => failure.root(),
            other => other,
        }
    }
}

/// The part of the state that a failure is blamed on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// The joint angle q.
    Angle,
    /// The joint rate q̇.
    Speed,
    /// The SMC error integral ∫e.
    ErrorIntegral,
    /// The inertia matrix D (its factorisation failed with a finite state).
    InertiaMatrix,
}

impl Quantity {
    /// Name in messages.
    pub fn label(self) -> &'static str {
        match self {
            Self::Angle => "angle",
            Self::Speed => "speed",
            Self::ErrorIntegral => "error integral ∫e",
            Self::InertiaMatrix => "inertia matrix",
        }
    }
}

impl std::fmt::Display for Quantity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.label())
    }
}
