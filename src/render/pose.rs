//! A posture placed in the world: the stance frame's joints shifted along the ground.

use gaitlab_sim::model::Pose;
use glam::DVec2;

/// One posture in the world frame, with which physical leg is the stance leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldPose {
    /// Joint positions in the world, m.
    pub pose: Pose,
    /// Physical leg (0 or 1) on the ground.
    pub stance_leg: usize,
}

impl WorldPose {
    /// Shifts a stance-frame pose by the stance foot's world x.
    pub fn from_stance_frame(pose: &Pose, stance_x_m: f64, stance_leg: usize) -> Self {
        Self {
            pose: *pose,
            stance_leg,
        }
        .translated(DVec2::new(stance_x_m, 0.0))
    }

    /// The posture moved by `offset` metres.
    pub fn translated(&self, offset: DVec2) -> Self {
        let s = |p: [f64; 2]| (DVec2::from(p) + offset).to_array();
        let q = &self.pose;
        Self {
            pose: Pose {
                stance_foot: s(q.stance_foot),
                stance_knee: s(q.stance_knee),
                hip: s(q.hip),
                head: s(q.head),
                swing_knee: s(q.swing_knee),
                swing_tip: s(q.swing_tip),
            },
            stance_leg: self.stance_leg,
        }
    }

    /// The posture moved down by `dy` metres.
    pub fn lowered(&self, dy: f64) -> Self {
        self.translated(DVec2::new(0.0, -dy))
    }
}
