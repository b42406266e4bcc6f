//! A push at the hip of the running simulation ([`crate::push`]): the app's Ctrl+drag.

use super::Simulation;
use crate::coords;
use crate::error::{ParamError, Range};
use crate::model::N;

/// The largest push the simulation takes, N·s: about a running adult's momentum
/// (70 kg at 3 m/s is 210 N·s).
pub const MAX_PUSH_NS: f64 = 200.0;

/// What a push did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HipPush {
    /// The impulse, N·s (x forward, y up).
    pub impulse_ns: [f64; 2],
    /// The hip's velocity just before, m/s.
    pub hip_velocity_before_mps: [f64; 2],
    /// The hip's velocity just after, m/s.
    pub hip_velocity_after_mps: [f64; 2],
}

impl Simulation {
    /// Pushes the hip with `impulse_ns` (N·s, x forward, y up) now: the joint rates
    /// jump as the impulse says ([`crate::push::hip_push`]), the angles stay. An impulse
    /// that is not finite or whose size passes [`MAX_PUSH_NS`] is refused, the state
    /// as it was.
    pub fn push_hip(&mut self, impulse_ns: [f64; 2]) -> Result<HipPush, ParamError> {
        for (axis, v) in ["push.impulse_ns[0]", "push.impulse_ns[1]"]
            .iter()
            .zip(impulse_ns)
        {
            if !v.is_finite() {
                return Err(ParamError::not_finite(*axis, v));
            }
        }
        let size = impulse_ns[0].hypot(impulse_ns[1]);
        Range::between(0.0, MAX_PUSH_NS).in_unit("N·s").check(
            "push.impulse_ns",
            size,
            "the size of the push (a running adult carries about 210 N·s)",
        )?;
        let plant = &self.lp.plant;
        let theta = coords::theta_from_q(&self.state.q);
        let before = coords::theta_from_q(&self.state.q_dot);
        let after = crate::push::hip_push(plant, &theta, &before, impulse_ns)
            .ok_or_else(|| ParamError::unusable("push", "the state is no longer finite"))?;
        let velocity = |rates: &[f64; N]| {
            let v = crate::push::hip_jacobian(plant, &theta) * nalgebra::SVector::from(*rates);
            [v[0], v[1]]
        };
        let push = HipPush {
            impulse_ns,
            hip_velocity_before_mps: velocity(&before),
            hip_velocity_after_mps: velocity(&after),
        };
        self.state.q_dot = coords::q_from_theta(&after);
        self.refresh();
        Ok(push)
    }
}
