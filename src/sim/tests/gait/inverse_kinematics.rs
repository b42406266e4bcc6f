//! The inverse kinematics: the round trip, posture rules, an obtuse foot angle, the reach limits.

use super::*;

/// IK then forward kinematics returns the hip and the swing tip; the torso stays at
/// 0; both knees bend forward (positive flexion, knee ahead of the foot-hip line).
#[test]
fn inverse_kinematics_round_trips_and_keeps_posture_rules() {
    let model = BipedModel::paper();
    let g = paper_gait();
    for t in times(1.0, 200) {
        let r = g.reference(t);
        let theta = coords::theta_from_q(&r.q);
        assert!(theta[2].abs() < 1e-15, "torso θ₃ = {} at t = {t}", theta[2]);
        let pose = model.pose(&theta);
        assert_relative_eq!(pose.hip[0], r.hip[0], epsilon = 1e-12);
        assert_relative_eq!(pose.hip[1], r.hip[1], epsilon = 1e-12);
        assert_relative_eq!(pose.swing_tip[0], r.swing_tip[0], epsilon = 1e-12);
        assert_relative_eq!(pose.swing_tip[1], r.swing_tip[1], epsilon = 1e-12);
        // knees bend one way: q₁ (stance knee) and q₄ (swing knee) stay positive
        assert!(
            r.q[1] > 0.0 && r.q[4] > 0.0,
            "knee flexion {} {} at {t}",
            r.q[1],
            r.q[4]
        );
        // the knee lies on the +x side of the line from the ground point to the hip
        let side = |a: [f64; 2], b: [f64; 2], k: [f64; 2]| {
            // sign of the cross product (b − a) × (k − a); negative = to the right (+x)
            (b[0] - a[0]) * (k[1] - a[1]) - (b[1] - a[1]) * (k[0] - a[0])
        };
        assert!(side(pose.stance_foot, pose.hip, pose.stance_knee) < 0.0);
        assert!(side(pose.swing_tip, pose.hip, pose.swing_knee) < 0.0);
    }
}

/// The leg IK solves the leg's geometry for a triangle with β > 90°, where the
/// printed sin⁻¹ of eq. (24) would pick the wrong angle.
#[test]
fn leg_ik_handles_obtuse_angle_at_the_foot() {
    // lower 0.37, upper 0.52, reach 0.3: β > 90° since 0.52² > 0.37² + 0.3²
    let r = [0.1, (0.3f64 * 0.3 - 0.1 * 0.1).sqrt()];
    let reach = r[0].hypot(r[1]);
    assert_relative_eq!(reach, 0.3, epsilon = 1e-15);
    let ik = leg_ik(r, [0.0; 2], [0.0; 2], 0.37, 0.52).unwrap();
    let p = [
        0.37 * ik.angle[0].sin() + 0.52 * ik.angle[1].sin(),
        0.37 * ik.angle[0].cos() + 0.52 * ik.angle[1].cos(),
    ];
    assert!(0.52f64.powi(2) > 0.37f64.powi(2) + reach * reach);
    assert_relative_eq!(p[0], r[0], epsilon = 1e-12);
    assert_relative_eq!(p[1], r[1], epsilon = 1e-12);
    // β, the angle at the foot between the lower link and the foot-hip line, is obtuse
    let beta = ik.angle[0] - r[0].atan2(r[1]);
    assert!(beta > std::f64::consts::FRAC_PI_2, "β = {beta}");
    assert_relative_eq!(ik.reach, 0.3, epsilon = 1e-15);
}

/// The reach limits of the leg IK, at and around each bound: a leg reaches up to
/// (not including) the span with the knee bent 1°, and down to (not including)
/// |L_upper − L_lower| + 1e-9.
#[test]
fn leg_ik_reach_limits_hold_at_their_bounds() {
    use gaitlab_sim::gait::{IkFailure, MIN_KNEE_FLEXION_RAD};
    let (lower, upper) = (0.37f64, 0.52f64);
    let max =
        (lower * lower + upper * upper + 2.0 * lower * upper * MIN_KNEE_FLEXION_RAD.cos()).sqrt();
    let ik = |reach: f64| leg_ik([0.0, reach], [0.0; 2], [0.0; 2], lower, upper);
    assert_eq!(ik(max).unwrap_err(), IkFailure::TooFar);
    let inside = ik(max * (1.0 - 1e-12)).unwrap();
    assert!((inside.knee_flexion - MIN_KNEE_FLEXION_RAD).abs() < 1e-4);
    let min = (upper - lower).abs() + 1e-9;
    assert_eq!(ik(min).unwrap_err(), IkFailure::TooClose);
    assert_eq!(ik(min - 1e-10).unwrap_err(), IkFailure::TooClose);
    assert!(ik(min + 1e-9).is_ok());
    assert_eq!(ik(f64::NAN).unwrap_err(), IkFailure::TooFar);
}
