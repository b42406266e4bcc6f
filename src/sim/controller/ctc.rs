//! Computed torque control, eq. (34)-(37): τ = D_q (q̈_d − K_d ė − K_p e) + C_q q̇ + G_q.

use super::{Command, ControllerParams, sliding_surface};
use crate::gait::Reference;
use crate::model::N;

/// The commanded acceleration q̈_d − K_d ė − K_p e; no switching. The sliding
/// surface of eq. (42) is reported for the plots (λ reads nothing else here).
#[inline]
pub(super) fn command(
    c: &ControllerParams,
    e: &[f64; N],
    e_dot: &[f64; N],
    e_int: &[f64; N],
    r: &Reference,
) -> Command {
    Command {
        accel: std::array::from_fn(|i| r.q_ddot[i] - c.kd[i] * e_dot[i] - c.kp[i] * e[i]),
        switching: [0.0; N],
        sliding_surface: sliding_surface(&c.lambda, e, e_dot, e_int),
    }
}
