//! The desired motion at one instant, whichever gait gives it (the paper's
//! polynomials, [`super::gait`], or a measured table, [`super::measured`]).

use super::model::{N, Pose};

/// The desired motion at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// q_d in rad.
    pub q: [f64; N],
    /// q̇_d in rad/s.
    pub q_dot: [f64; N],
    /// q̈_d in rad/s².
    pub q_ddot: [f64; N],
    /// Hip position (X_hip, Y_hip) in the stance frame, m.
    pub hip: [f64; 2],
    /// Swing-tip position (X_SL, Y_SL) in the stance frame, m.
    pub swing_tip: [f64; 2],
    /// Knee flexion of the stance and swing legs, rad.
    pub knee_flexion: [f64; 2],
    /// The desired posture: the joints for q_d in the stance frame, m (as
    /// [`super::model::BipedModel::pose`] gives them for θ of q_d, eq. 2 and 6).
    pub pose: Pose,
}
