//! What a run is at one instant: the integrated state, the recorded sample (one CSV
//! row), and the record of a step's end.

use serde::Serialize;

use super::model::{N, Pose};
use super::regressor::NUM_PARAMS;

/// The mutable state of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimState {
    /// Step index, 0-based.
    pub step: usize,
    /// RK4 steps taken within the current step; local time = `substep` · dt.
    pub substep: usize,
    /// Relative angles q in rad.
    pub q: [f64; N],
    /// Relative rates q̇ in rad/s.
    pub q_dot: [f64; N],
    /// ∫e over the current step, rad·s.
    pub error_integral: [f64; N],
    /// The adaptive law's estimate p̂ of the links' parameters
    /// ([`super::regressor`]; for the current roles of the legs). The controller
    /// model's values under the other laws.
    pub estimate: [f64; NUM_PARAMS],
    /// World x of the stance foot in m.
    pub stance_x_m: f64,
    /// Which physical leg (0 or 1) is the stance leg; it flips at each relabeling.
    pub stance_leg: usize,
    /// Global time at which the current step started, s.
    pub step_start_s: f64,
    /// Last time each joint's torque was at its limit, s (−∞: never).
    pub last_saturation_s: [f64; N],
}

/// Everything recorded at one time step: one CSV row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Global time in s.
    pub t_s: f64,
    /// Step index, 0-based.
    pub step: usize,
    /// Which physical leg is the stance leg (0 or 1).
    pub stance_leg: usize,
    /// q in rad.
    pub q: [f64; N],
    /// q_d in rad.
    pub q_des: [f64; N],
    /// q̇ in rad/s.
    pub q_dot: [f64; N],
    /// e = q − q_d in rad.
    pub error: [f64; N],
    /// Joint torques τ_q applied by the actuators (the controller's, clamped to the
    /// actuator limits), N·m.
    pub tau: [f64; N],
    /// Which joints are at their torque limit.
    pub saturated: [bool; N],
    /// Joint friction torques (plant side), N·m.
    pub friction: [f64; N],
    /// Disturbance torques in N·m (plant side).
    pub disturbance: [f64; N],
    /// Sliding surface s (eq. 42).
    pub sliding_surface: [f64; N],
    /// Hip in the world frame, m.
    pub hip_world: [f64; 2],
    /// Swing tip in the world frame, m.
    pub swing_tip_world: [f64; 2],
    /// World x of the stance foot, m.
    pub stance_x_m: f64,
    /// Desired hip and swing tip in the world frame, m.
    pub hip_des_world: [f64; 2],
    /// Desired swing tip in the world frame, m.
    pub swing_tip_des_world: [f64; 2],
    /// The plant's posture: its joints in the stance frame, m (the stance foot at the
    /// origin; add `stance_x_m` for the world). What the figure draws.
    pub pose: Pose,
    /// The desired posture (the joints for q_d) in the stance frame, m.
    pub pose_des: Pose,
    /// Total mechanical energy K + P of the plant, J.
    pub energy_j: f64,
    /// The ground's force on the stance foot, world frame (x forward, y up), N
    /// ([`super::feasibility`]).
    pub grf_n: [f64; 2],
    /// The centre of pressure a flat stance foot needs, m from the stance ankle,
    /// positive forward ([`super::feasibility`]).
    pub cop_x_m: f64,
    /// What the sole gave the ankle (`ground.contact = "foot"`; always holds for the
    /// pinned foot): whether the foot limited the ankle torque ([`super::foot`]).
    pub sole: super::foot::SoleContact,
    /// The adaptive law's estimate p̂ ([`SimState::estimate`]).
    pub estimate: [f64; NUM_PARAMS],
    /// A sampled controller's measurement and command (None: the continuous law;
    /// [`super::sampled`]). `tau` is then the torque the joints get: the held
    /// command after the limit, or the actuators' lagged torque.
    pub hardware: Option<super::sampled::HardwareSample>,
}

impl Sample {
    /// The ground reaction of this sample.
    pub fn ground_reaction(&self) -> super::feasibility::GroundReaction {
        super::feasibility::GroundReaction {
            force_n: self.grf_n,
            cop_x_m: self.cop_x_m,
        }
    }
}

/// State at the end of one step, before relabeling.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StepEnd {
    /// Step index.
    pub step: usize,
    /// Global time, s.
    pub t_s: f64,
    /// e = q − q_d at local t = T_c, rad.
    pub error: [f64; N],
    /// Swing tip in the stance frame at T_c, m.
    pub swing_tip: [f64; 2],
}
