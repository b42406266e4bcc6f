//! From clinical joint angles to the model's coordinates, and back.
//!
//! Segment angles σ are in the world frame (x forward, y up), each measured from the
//! downward vertical, positive when the segment's lower end is forward of its upper
//! end: σ = (stance shank, stance thigh, torso, swing thigh, swing shank).
//!
//! From one leg's clinical angles (degrees in the file, radians here):
//! - thigh: σ = hip flexion − pelvic tilt (anterior tilt turns the pelvis the other
//!   way from flexion, so it takes away from the thigh's forward angle);
//! - shank: σ = its thigh's σ − knee flexion;
//! - torso: upright (σ₃ = 0) unless a trunk tilt ψ is given; a forward lean puts the
//!   torso's lower end (the hip) behind its upper end, so σ₃ = −ψ.
//!
//! The model's absolute angles θ (eq. 2, [`super::super::model::directions`]:
//! eⱼ = (sin θⱼ, sⱼ cos θⱼ), with sⱼ = +1 for the links that point up from their lower
//! joint, the stance shank, stance thigh and torso, and −1 for the swing thigh and
//! shank, which point down from the hip) follow as θ = (−σ₁, −σ₂, −σ₃, σ₄, σ₅): a link
//! that points up leans forward (θ > 0) when its lower end is behind its upper end.
//! Then q = T_qθ θ (eq. 8): q₁ (stance knee) and q₄ (swing knee) are the knee
//! flexions themselves, q₃ − q₂ is the hips' spread.

use crate::coords;
use crate::model::N;

/// One leg's clinical sagittal angles at one instant, rad.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegAngles {
    /// Hip flexion (thigh forward of the pelvis), rad.
    pub hip_flexion: f64,
    /// Knee flexion (shank behind the thigh's line), rad.
    pub knee_flexion: f64,
    /// Anterior pelvic tilt, rad.
    pub pelvis_tilt: f64,
}

impl LegAngles {
    /// The leg's (thigh, shank) segment angles σ, rad.
    pub fn segments(&self) -> (f64, f64) {
        let thigh = self.hip_flexion - self.pelvis_tilt;
        (thigh, thigh - self.knee_flexion)
    }
}

/// Segment angles σ (stance shank, stance thigh, torso, swing thigh, swing shank), rad,
/// of a stance leg, a swing leg and a forward trunk tilt ψ.
pub fn segments_of(stance: &LegAngles, swing: &LegAngles, trunk_tilt: f64) -> [f64; N] {
    let (stance_thigh, stance_shank) = stance.segments();
    let (swing_thigh, swing_shank) = swing.segments();
    [
        stance_shank,
        stance_thigh,
        -trunk_tilt,
        swing_thigh,
        swing_shank,
    ]
}

/// θ of segment angles σ: θ = (−σ₁, −σ₂, −σ₃, σ₄, σ₅) (also for rates and
/// accelerations: the map is linear).
pub fn theta_from_segments(sigma: &[f64; N]) -> [f64; N] {
    [-sigma[0], -sigma[1], -sigma[2], sigma[3], sigma[4]]
}

/// σ of θ (the inverse of [`theta_from_segments`], the same map).
pub fn segments_from_theta(theta: &[f64; N]) -> [f64; N] {
    theta_from_segments(theta)
}

/// The stance and swing legs' clinical angles and the trunk tilt ψ of a posture q
/// (with no pelvis: its tilt is taken as 0, so hip flexion is the thigh's σ).
pub fn clinical_from_q(q: &[f64; N]) -> (LegAngles, LegAngles, f64) {
    let sigma = segments_from_theta(&coords::theta_from_q(q));
    let leg = |thigh: f64, shank: f64| LegAngles {
        hip_flexion: thigh,
        knee_flexion: thigh - shank,
        pelvis_tilt: 0.0,
    };
    (leg(sigma[1], sigma[0]), leg(sigma[3], sigma[4]), -sigma[2])
}
