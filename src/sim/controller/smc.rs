//! Sliding mode control, eq. (42)-(48):
//! τ = D_q (q̈_d − 2λė − λ²e) + C_q q̇ + G_q − k sgn(s) (eq. 44-45), or with the
//! boundary layer − k sat(s/φ) (eq. 47-48).

use super::{Command, ControllerKind, ControllerParams, sat, sign, sliding_surface};
use crate::gait::Reference;
use crate::model::N;

/// The equivalent control's acceleration and the switching term k·u.
#[inline]
pub(super) fn command(
    c: &ControllerParams,
    e: &[f64; N],
    e_dot: &[f64; N],
    e_int: &[f64; N],
    r: &Reference,
) -> Command {
    let s = sliding_surface(&c.lambda, e, e_dot, e_int);
    Command {
        accel: std::array::from_fn(|i| {
            let l = c.lambda[i];
            r.q_ddot[i] - 2.0 * l * e_dot[i] - l * l * e[i]
        }),
        switching: std::array::from_fn(|i| {
            let u = if c.kind == ControllerKind::SmcSign {
                sign(s[i])
            } else {
                sat(s[i] / c.phi[i])
            };
            c.k[i] * u
        }),
        sliding_surface: s,
    }
}
