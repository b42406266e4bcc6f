//! Joint-angle arcs and joint-torque indicators on the figure, for a class.
//!
//! **Angle arcs.** Each relative angle q_i (coords: q₀ = θ₁, q₁ = θ₁ − θ₂,
//! q₂ = θ₂ − θ₃, q₃ = θ₃ + θ₄, q₄ = θ₄ − θ₅) is drawn as an arc at its joint from a
//! reference direction to a link, measured clockwise from up like θ:
//!
//! | q   | joint       | from                           | to                         |
//! |-----|-------------|--------------------------------|----------------------------|
//! | q₀  | stance foot | up                             | stance shank               |
//! | q₁  | stance knee | stance thigh                   | stance shank, extended     |
//! | q₂  | hip         | torso                          | stance thigh, extended     |
//! | q₃  | hip         | swing thigh                    | torso, extended downwards  |
//! | q₄  | swing knee  | swing thigh, extended          | swing shank                |
//!
//! so the arc's signed sweep is q_i itself (tested against the sample's q).
//!
//! **Torque indicators.** A ring segment around each joint, clockwise from up for a
//! positive τ_i, of sweep 300° · |τ|/(|τ| + 50 N·m): the ankle's 300 N·m fills most of
//! the ring and the swing knee's 10 N·m is still 50°. The disturbance of eq. (50) is
//! a second, thinner ring outside in its own colour.

use glam::DVec2;

use super::pose::WorldPose;
use super::scene::{Rgba, Scene};
use gaitlab_sim::N;

/// The torque at which an indicator is half of its full 300°, N·m.
pub const TORQUE_HALF_NM: f64 = 50.0;

/// One joint's arc: centre (world, m), start direction and signed sweep (rad,
/// clockwise from up), and the ring radius in pixels the torque indicator uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointArc {
    /// The joint, world m.
    pub center: [f64; 2],
    /// Direction the arc starts from, rad clockwise from up.
    pub from_rad: f64,
    /// Signed sweep, rad (equals q_i).
    pub sweep_rad: f64,
    /// Radius of the angle arc, px (the two hip joints differ).
    pub radius_px: f64,
}

/// The angle, clockwise from up, of the direction from `a` to `b`.
fn heading(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).atan2(b[1] - a[1])
}

/// `x` wrapped into (−π, π].
fn wrap(x: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = x.rem_euclid(t);
    if r > std::f64::consts::PI { r - t } else { r }
}

/// The five angle arcs of a posture, q₀..q₄.
pub fn joint_arcs(p: &WorldPose) -> [JointArc; N] {
    let q = &p.pose;
    let shank = heading(q.stance_foot, q.stance_knee);
    let thigh = heading(q.stance_knee, q.hip);
    let torso = heading(q.hip, q.head);
    let swing_thigh = heading(q.hip, q.swing_knee);
    let swing_shank = heading(q.swing_knee, q.swing_tip);
    let arc = |center, from: f64, to: f64, radius_px| JointArc {
        center,
        from_rad: from,
        sweep_rad: wrap(to - from),
        radius_px,
    };
    [
        arc(q.stance_foot, 0.0, shank, 30.0),
        arc(q.stance_knee, thigh, shank, 30.0),
        arc(q.hip, torso, thigh, 30.0),
        arc(q.hip, swing_thigh, torso + std::f64::consts::PI, 44.0),
        arc(q.swing_knee, swing_thigh, swing_shank, 30.0),
    ]
}

/// The sweep of a torque indicator for `tau` N·m: signed, at most 300°.
pub fn torque_sweep_rad(tau: f64) -> f64 {
    let full = 300f64.to_radians();
    if !tau.is_finite() {
        return 0.0;
    }
    tau.signum() * full * tau.abs() / (tau.abs() + TORQUE_HALF_NM)
}

/// Points of an arc (world, m): centre, radius in metres, start, sweep.
pub fn arc_points(center: [f64; 2], radius_m: f64, from: f64, sweep: f64) -> Vec<[f64; 2]> {
    let n = ((sweep.abs() / 0.08).ceil() as usize).clamp(2, 200);
    (0..=n)
        .map(|k| {
            let a = from + sweep * k as f64 / n as f64;
            let d = DVec2::new(a.sin(), a.cos()) * radius_m;
            [center[0] + d.x, center[1] + d.y]
        })
        .collect()
}

/// Draws the angle arcs (a line along the reference direction, then the arc) and,
/// when given, the torque and disturbance rings; `px` is metres per pixel.
pub fn add_joint_overlays(
    scene: &mut Scene,
    pose: &WorldPose,
    angles: bool,
    torque: Option<(&[f64; N], &[f64; N])>,
    px: f64,
    colors: [Rgba; 3],
) {
    // the palette's angle, torque and disturbance colours
    let [angle_color, torque_color, disturbance_color] = colors;
    let arcs = joint_arcs(pose);
    if angles {
        for a in &arcs {
            let r = a.radius_px * px;
            let d = DVec2::new(a.from_rad.sin(), a.from_rad.cos()) * (r + 6.0 * px);
            // as wide as a projector shows (1.5 and 1.0 were hairlines there)
            scene.line(
                a.center,
                [a.center[0] + d.x, a.center[1] + d.y],
                1.5,
                angle_color,
            );
            scene.polyline(
                &arc_points(a.center, r, a.from_rad, a.sweep_rad),
                2.5,
                angle_color,
            );
        }
    }
    if let Some((tau, dist)) = torque {
        for (i, a) in arcs.iter().enumerate() {
            // the hip holds two joints: q₂ inside, q₃ outside
            let r = if i == 3 { 22.0 } else { 14.0 } * px;
            let t = torque_sweep_rad(tau[i]);
            if t.abs() > 1e-3 {
                scene.polyline(&arc_points(a.center, r, 0.0, t), 2.5, torque_color);
            }
            let d = torque_sweep_rad(dist[i]);
            if d.abs() > 1e-3 {
                scene.polyline(
                    &arc_points(a.center, r + 5.0 * px, 0.0, d),
                    2.0,
                    disturbance_color,
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// On every sample of a walking run (both legs as stance leg), each arc's signed
    /// sweep is the joint's q: the table in the module's doc is right.
    #[test]
    fn each_arc_sweeps_its_joint_angle() {
        let mut c = gaitlab_sim::Config::preset("case2-smc").unwrap();
        c.simulation.steps = 2;
        let out = gaitlab_sim::run(&c).unwrap();
        let mut checked = 0;
        for s in out.samples.iter().step_by(37) {
            let pose = crate::stick::world_pose(s, false);
            let arcs = joint_arcs(&pose);
            for i in 0..N {
                assert!(
                    (arcs[i].sweep_rad - s.q[i]).abs() < 1e-9,
                    "t = {}: q{i} = {}, arc {}",
                    s.t_s,
                    s.q[i],
                    arcs[i].sweep_rad
                );
            }
            checked += 1;
        }
        assert!(checked > 40);
        assert!(out.samples.iter().any(|s| s.stance_leg == 1));
    }

    /// Indicators grow with |τ|, keep its sign, and stay under the full 300°.
    #[test]
    fn torque_indicators_grow_with_the_torque() {
        assert_eq!(torque_sweep_rad(0.0), 0.0);
        assert!((torque_sweep_rad(50.0) - 150f64.to_radians()).abs() < 1e-12);
        assert!((torque_sweep_rad(-50.0) + 150f64.to_radians()).abs() < 1e-12);
        assert!(torque_sweep_rad(10.0) > 45f64.to_radians());
        assert!(torque_sweep_rad(300.0) > torque_sweep_rad(100.0));
        assert!(torque_sweep_rad(1e9) < 300f64.to_radians());
        assert_eq!(torque_sweep_rad(f64::NAN), 0.0);
        let pts = arc_points([1.0, 2.0], 0.5, 0.0, std::f64::consts::FRAC_PI_2);
        let last = pts.last().unwrap();
        assert!((last[0] - 1.5).abs() < 1e-12 && (last[1] - 2.0).abs() < 1e-12);
        assert!((pts[0][0] - 1.0).abs() < 1e-12 && (pts[0][1] - 2.5).abs() < 1e-12);
    }
}
