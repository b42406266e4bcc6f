//! When a run cannot go on, and whom to blame: the joint and the quantity that failed
//! (angle, speed, error integral, or the inertia matrix), a fall, or a torque limit hit
//! shortly before.

use super::error::{Quantity, SimError};
use super::integrator::StateVector;
use super::model::{JOINT_NAMES, LinkParams, N};

/// A failure within this many seconds of a joint's torque hitting its limit is
/// reported as caused by the saturation.
pub const SATURATION_BLAME_WINDOW_S: f64 = 0.3;

/// Where and when, for the messages.
#[derive(Clone, Copy, Debug)]
pub struct At {
    /// Global time, s.
    pub t_s: f64,
    /// Step index.
    pub step: usize,
}

fn diverged(at: At, index: usize, quantity: Quantity, what: String) -> SimError {
    SimError::Diverged {
        t_s: at.t_s,
        step: at.step,
        index,
        joint: JOINT_NAMES[index],
        quantity,
        what,
    }
}

/// The first non-finite component of a state (q, q̇, ∫e), joint by joint.
pub fn non_finite(x: &StateVector, at: At) -> Option<SimError> {
    for i in 0..N {
        for (offset, quantity) in [
            (0, Quantity::Angle),
            (N, Quantity::Speed),
            (2 * N, Quantity::ErrorIntegral),
        ] {
            let v = x[offset + i];
            if !v.is_finite() {
                return Some(diverged(at, i, quantity, format!("{quantity} became {v}")));
            }
        }
    }
    None
}

/// Checks a state after a step: finite, no joint faster than `max_speed_radps`, the hip
/// above the ground (`links` of the plant, eq. 2: L₁ cos θ₁ + L₂ cos θ₂).
pub fn check_state(
    x: &StateVector,
    max_speed_radps: f64,
    links: &[LinkParams; N],
    at: At,
) -> Result<(), SimError> {
    if let Some(e) = non_finite(x, at) {
        return Err(e);
    }
    for i in 0..N {
        let speed = x[N + i].abs();
        if speed > max_speed_radps {
            return Err(diverged(
                at,
                i,
                Quantity::Speed,
                format!("speed {speed:.1} rad/s exceeds {max_speed_radps} rad/s"),
            ));
        }
    }
    // θ₁ = q₀, θ₂ = q₀ − q₁
    let hip_y = links[0].length_m * x[0].cos() + links[1].length_m * (x[0] - x[1]).cos();
    if hip_y < 0.0 {
        return Err(SimError::Fell {
            t_s: at.t_s,
            step: at.step,
            hip_height_m: hip_y,
        });
    }
    Ok(())
}

/// A failed factorisation of D at a stage state `x`: blamed on the first non-finite
/// component of `x`, or, with a finite state, on the inertia matrix at the joint of the
/// failing pivot.
pub fn blame_singular(e: SimError, x: &StateVector, at: At) -> SimError {
    match e {
        SimError::SingularInertia { pivot } => non_finite(x, at).unwrap_or_else(|| {
            let i = pivot.min(N - 1);
            diverged(
                at,
                i,
                Quantity::InertiaMatrix,
                format!(
                    "left the model: the inertia matrix is no longer positive definite (row {})",
                    pivot + 1
                ),
            )
        }),
        other => other,
    }
}

/// A failure soon after a saturation is reported as caused by it (the most recent one).
pub fn blame_saturation(
    e: SimError,
    last_saturation_s: &[f64; N],
    torque_limit_nm: &[f64; N],
    at: At,
) -> SimError {
    if matches!(e, SimError::Saturated { .. }) {
        return e;
    }
    let recent = (0..N)
        .filter(|&i| at.t_s - last_saturation_s[i] <= SATURATION_BLAME_WINDOW_S)
        .max_by(|&a, &b| last_saturation_s[a].total_cmp(&last_saturation_s[b]));
    match recent {
        Some(i) => SimError::Saturated {
            t_s: at.t_s,
            step: at.step,
            index: i,
            joint: JOINT_NAMES[i],
            limit_nm: torque_limit_nm[i],
            failure: e.to_string(),
        },
        None => e,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ModelParams;

    const AT: At = At { t_s: 0.5, step: 1 };

    #[test]
    fn blame_names_the_quantity_and_the_joint() {
        let links = ModelParams::default().links();
        let mut x = [0.0; crate::integrator::STATE_LEN];
        x[2 * N + 3] = f64::NAN;
        let Err(SimError::Diverged {
            index, quantity, ..
        }) = check_state(&x, 100.0, &links, AT)
        else {
            panic!("a NaN error integral must stop the run")
        };
        assert_eq!((index, quantity), (3, Quantity::ErrorIntegral));
        let msg = non_finite(&x, AT).unwrap().to_string();
        assert!(msg.contains("swing hip (q3) error integral"), "{msg}");
        x[2 * N + 3] = 0.0;
        x[N + 2] = -150.0;
        let Err(SimError::Diverged {
            index, quantity, ..
        }) = check_state(&x, 100.0, &links, AT)
        else {
            panic!("150 rad/s must stop the run")
        };
        assert_eq!((index, quantity), (2, Quantity::Speed));
        x[N + 2] = 0.0;
        x[0] = 3.0; // the stance shank upside down: the hip below the foot
        assert!(matches!(
            check_state(&x, 100.0, &links, AT),
            Err(SimError::Fell { .. })
        ));
    }

    /// The limits are what they say: a speed exactly at the limit runs on, and the hip
    /// is above the ground by eq. 2, h = L₁ cos θ₁ + L₂ cos θ₂ with θ₂ = q₀ − q₁: a
    /// micro-radian either side of h = 0 decides, and a hip exactly at the ground
    /// (links of length 0) has not fallen.
    #[test]
    fn the_speed_limit_and_the_ground_are_where_eq_2_puts_them() {
        let links = ModelParams::default().links();
        let mut x = [0.0; crate::integrator::STATE_LEN];
        x[N + 2] = -100.0;
        assert!(check_state(&x, 100.0, &links, AT).is_ok());
        let (l1, l2) = (links[0].length_m, links[1].length_m);
        let q0: f64 = 1.0;
        let q1_ground = q0 - (-l1 * q0.cos() / l2).acos();
        x[N + 2] = 0.0;
        x[0] = q0;
        x[1] = q1_ground + 1e-6;
        assert!(check_state(&x, 100.0, &links, AT).is_ok());
        x[1] = q1_ground - 1e-6;
        let Err(SimError::Fell { hip_height_m, .. }) = check_state(&x, 100.0, &links, AT) else {
            panic!("the hip a micro-radian below the ground must stop the run")
        };
        assert!(hip_height_m < 0.0 && hip_height_m > -1e-6, "{hip_height_m}");
        let mut flat = links;
        flat[0].length_m = 0.0;
        flat[1].length_m = 0.0;
        assert!(check_state(&x, 100.0, &flat, AT).is_ok());
    }

    #[test]
    fn a_singular_inertia_is_blamed_on_the_state_then_on_the_pivot() {
        let mut x = [0.0; crate::integrator::STATE_LEN];
        x[N + 4] = f64::INFINITY;
        let e = blame_singular(SimError::SingularInertia { pivot: 0 }, &x, AT);
        assert!(matches!(
            e,
            SimError::Diverged {
                index: 4,
                quantity: Quantity::Speed,
                ..
            }
        ));
        let e = blame_singular(
            SimError::SingularInertia { pivot: 2 },
            &[0.0; crate::integrator::STATE_LEN],
            AT,
        );
        assert!(matches!(
            e,
            SimError::Diverged {
                index: 2,
                quantity: Quantity::InertiaMatrix,
                ..
            }
        ));
    }

    #[test]
    fn saturation_is_blamed_within_its_window_only() {
        let limits = [10.0; N];
        let fell = SimError::Fell {
            t_s: 0.5,
            step: 1,
            hip_height_m: -0.1,
        };
        let mut last = [f64::NEG_INFINITY; N];
        last[1] = 0.1; // 0.4 s before: too long ago
        assert_eq!(blame_saturation(fell.clone(), &last, &limits, AT), fell);
        last[3] = 0.25;
        assert!(matches!(
            blame_saturation(fell, &last, &limits, AT),
            SimError::Saturated { index: 3, .. }
        ));
    }
}
