//! Builds the [`Scene`] of the walking biped from simulation data: links, joints,
//! ground with distance ticks, stance-foot marker, and the overlays.

use glam::DVec2;

pub use super::pose::WorldPose;

use super::camera::Camera;
use super::scene::{Rgba, Scene};

/// Colours of one theme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    /// Viewport background.
    pub background: Rgba,
    /// Ground line and ticks.
    pub ground: Rgba,
    /// Torso and joint discs.
    pub torso: Rgba,
    /// The two physical legs (they keep their colour across relabeling).
    pub legs: [Rgba; 2],
    /// Stance-foot marker.
    pub stance_marker: Rgba,
    /// Desired swing-tip path.
    pub desired_path: Rgba,
    /// Actual swing-tip path.
    pub actual_path: Rgba,
    /// Hip path.
    pub hip_path: Rgba,
    /// Centre of mass.
    pub com: Rgba,
    /// The ground's force and the centre of pressure where a real foot holds.
    pub force_ok: Rgba,
    /// What a real foot could not hold (it would slip or tip).
    pub infeasible: Rgba,
    /// The joint-angle arcs and their values.
    pub angle: Rgba,
    /// The joint-torque rings.
    pub torque: Rgba,
    /// The disturbance rings (eq. 50).
    pub disturbance: Rgba,
}

/// sRGB bytes to a colour.
const fn rgb(r: u8, g: u8, b: u8) -> Rgba {
    [r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0]
}

impl Palette {
    /// Dark theme (the default, good on projectors). One colour per meaning, from
    /// the Okabe-Ito set (colour-blind safe) and its lighter kin; any two that can be
    /// on screen together are at least [`MIN_ROLE_DISTANCE`] apart in CIELAB, and each
    /// at least [`MIN_BACKGROUND_DISTANCE`] from the background (tested).
    pub const DARK: Palette = Palette {
        background: [0.08, 0.09, 0.12, 1.0],
        ground: [0.62, 0.64, 0.68, 1.0],
        torso: rgb(235, 235, 235),
        legs: [rgb(230, 159, 0), rgb(86, 180, 233)],
        stance_marker: [0.62, 0.64, 0.68, 1.0],
        desired_path: rgb(0, 158, 115),
        actual_path: rgb(204, 121, 167),
        hip_path: rgb(240, 228, 66),
        com: rgb(213, 94, 0),
        force_ok: rgb(150, 130, 255),
        infeasible: rgb(255, 40, 60),
        angle: rgb(110, 235, 220),
        torque: rgb(255, 215, 150),
        disturbance: rgb(255, 0, 255),
    };

    /// Light theme (presenter mode's), with the same rules.
    pub const LIGHT: Palette = Palette {
        background: [0.97, 0.97, 0.98, 1.0],
        ground: [0.35, 0.36, 0.40, 1.0],
        torso: rgb(40, 41, 51),
        legs: [rgb(230, 140, 0), rgb(0, 114, 178)],
        stance_marker: [0.35, 0.36, 0.40, 1.0],
        desired_path: rgb(0, 140, 100),
        actual_path: rgb(190, 80, 150),
        hip_path: rgb(150, 130, 0),
        com: rgb(160, 50, 0),
        force_ok: rgb(70, 70, 230),
        infeasible: rgb(225, 0, 30),
        angle: rgb(0, 180, 210),
        torque: rgb(150, 90, 20),
        disturbance: rgb(230, 0, 160),
    };

    /// The colours that can be on screen together, by name (the ground and the
    /// stance marker, one grey, apart).
    pub fn roles(&self) -> [(&'static str, Rgba); 12] {
        [
            ("torso", self.torso),
            ("leg A", self.legs[0]),
            ("leg B", self.legs[1]),
            ("desired swing path", self.desired_path),
            ("actual swing path", self.actual_path),
            ("hip path", self.hip_path),
            ("centre of mass", self.com),
            ("ground force", self.force_ok),
            ("infeasible", self.infeasible),
            ("joint angle", self.angle),
            ("joint torque", self.torque),
            ("disturbance", self.disturbance),
        ]
    }
}

/// The least CIELAB distance (CIE76 ΔE) between two colours on screen together: 25,
/// about twice what tells two flat patches apart at a glance.
pub const MIN_ROLE_DISTANCE: f64 = 25.0;
/// The least CIELAB distance of a colour from the background.
pub const MIN_BACKGROUND_DISTANCE: f64 = 40.0;

/// CIELAB (D65) of an sRGB colour.
pub fn cielab(c: Rgba) -> [f64; 3] {
    let lin = |v: f32| {
        let v = f64::from(v);
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    let (r, g, b) = (lin(c[0]), lin(c[1]), lin(c[2]));
    let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    let f = |t: f64| {
        if t > 216.0 / 24389.0 {
            t.cbrt()
        } else {
            (24389.0 / 27.0 * t + 16.0) / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIE76 ΔE between two colours.
pub fn delta_e(a: Rgba, b: Rgba) -> f64 {
    let (p, q) = (cielab(a), cielab(b));
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

/// Which overlays to draw.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Overlays {
    /// The desired posture as a translucent ghost.
    pub ghost: bool,
    /// The desired and actual swing-tip paths.
    pub swing_paths: bool,
    /// The hip path.
    pub hip_path: bool,
    /// A stick-diagram trail of past postures.
    pub trail: bool,
    /// The whole-body centre of mass.
    pub com: bool,
    /// The ground's force on the stance foot as an arrow from the centre of pressure,
    /// the sole as a bar from heel to toe, and the centre of pressure as a dot on it
    /// (red where a real foot could not hold it: [`gaitlab_sim::feasibility`]).
    pub ground_reaction: bool,
    /// Each joint angle q as an arc at its joint ([`super::joints`]).
    #[serde(default)]
    pub joint_angles: bool,
    /// Each joint torque τ as a ring segment around its joint, the disturbance as a
    /// thinner one outside ([`super::joints`]).
    #[serde(default)]
    pub joint_torques: bool,
}

impl Default for Overlays {
    fn default() -> Self {
        Self {
            ghost: true,
            swing_paths: true,
            hip_path: false,
            trail: false,
            com: false,
            ground_reaction: true,
            joint_angles: false,
            joint_torques: false,
        }
    }
}

/// What the ground-reaction overlay draws, in the world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundOverlay {
    /// World x of the stance ankle, m.
    pub ankle_x_m: f64,
    /// The ground's force on the stance foot (x forward, y up), N.
    pub force_n: [f64; 2],
    /// The centre of pressure, m from the ankle (positive forward).
    pub cop_x_m: f64,
    /// The sole: heel behind and toe ahead of the ankle, m.
    pub heel_m: f64,
    /// See `heel_m`.
    pub toe_m: f64,
    /// The CoP lies on the sole (and the foot pushes).
    pub cop_on_sole: bool,
    /// The foot pushes within friction.
    pub force_holds: bool,
}

/// Metres of arrow per newton of ground reaction (the biped's weight, about 620 N,
/// is a 0.31 m arrow).
pub const GRF_M_PER_N: f64 = 0.0005;

/// What one frame shows.
#[derive(Clone, Debug, Default)]
pub struct FigureInput {
    /// The actual posture.
    pub actual: Option<WorldPose>,
    /// The desired posture (ghost).
    pub desired: Option<WorldPose>,
    /// Desired swing-tip path of the current step, world.
    pub desired_swing_path: Vec<[f64; 2]>,
    /// Actual swing-tip path of the current step, world.
    pub actual_swing_path: Vec<[f64; 2]>,
    /// Hip path so far, world.
    pub hip_path: Vec<[f64; 2]>,
    /// Past postures for the stick diagram.
    pub trail: Vec<WorldPose>,
    /// Whole-body centre of mass, world.
    pub com: Option<[f64; 2]>,
    /// Other bipeds (side-by-side comparison), drawn behind the main one.
    pub companions: Vec<Companion>,
    /// The ground reaction of the main biped's latest sample.
    pub ground: Option<GroundOverlay>,
    /// The main biped's joint torques and disturbance torques, N·m (for the torque
    /// indicators).
    pub joint_torques: Option<([f64; gaitlab_sim::N], [f64; gaitlab_sim::N])>,
}

/// A compared biped: its posture, a tint for its torso, and a vertical offset (lanes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Companion {
    /// The posture, world frame.
    pub pose: WorldPose,
    /// Torso colour (matches its plot lines and label).
    pub tint: Rgba,
    /// Shift down by this many metres (0 when overlaid).
    pub lane_offset_m: f64,
    /// Shift right by this many metres: a lane that follows its own biped (a run on its
    /// own gait, walking at its own pace); its ground's ticks move with it, so that they
    /// measure its own distance. 0 for a lane on the main run's gait.
    pub lane_shift_m: f64,
    /// Opacity (about 0.5 overlaid, 1 in lanes).
    pub alpha: f32,
}

/// Link width in pixels.
pub const LINK_RADIUS_PX: f32 = 5.0;
/// Joint disc radius in pixels.
pub const JOINT_RADIUS_PX: f32 = 6.5;

fn faded(c: Rgba, alpha: f32) -> Rgba {
    [c[0], c[1], c[2], c[3] * alpha]
}

fn add_figure(
    scene: &mut Scene,
    p: &WorldPose,
    palette: &Palette,
    radius: f32,
    alpha: f32,
    joints: bool,
) {
    let stance = faded(palette.legs[p.stance_leg.min(1)], alpha);
    let swing = faded(palette.legs[1 - p.stance_leg.min(1)], alpha);
    let torso = faded(palette.torso, alpha);
    let q = &p.pose;
    // swing leg first (behind), then torso, then stance leg
    scene.line(q.hip, q.swing_knee, radius, swing);
    scene.line(q.swing_knee, q.swing_tip, radius, swing);
    scene.line(q.hip, q.head, radius * 1.4, torso);
    scene.line(q.stance_foot, q.stance_knee, radius, stance);
    scene.line(q.stance_knee, q.hip, radius, stance);
    if joints {
        for (c, col) in [
            (q.swing_knee, swing),
            (q.swing_tip, swing),
            (q.stance_knee, stance),
            (q.stance_foot, stance),
            (q.hip, torso),
            (q.head, torso),
        ] {
            scene.disc(c, JOINT_RADIUS_PX, col);
        }
    }
}

impl Companion {
    /// Its posture where it is drawn: in its lane, shifted by the lane's follow.
    pub fn placed(&self) -> WorldPose {
        self.pose
            .translated(DVec2::new(self.lane_shift_m, -self.lane_offset_m))
    }
}

/// A ground line at height `ground.0` across `visible` (m), its ticks every 0.1 m
/// (zoomed in) or 0.5 m of a distance shifted by `ground.1` (a lane that follows its
/// biped), longer at the half and whole metres: the main biped's and each lane's.
fn add_ground(
    scene: &mut Scene,
    ground: (f64, f64),
    visible: (f64, f64),
    camera: Camera,
    palette: &Palette,
) {
    let (y_m, shift_m) = ground;
    let (left, right) = (visible.0 - shift_m, visible.1 - shift_m);
    scene.line(
        [left - 1.0 + shift_m, y_m],
        [right + 1.0 + shift_m, y_m],
        1.5,
        palette.ground,
    );
    scene.line([left - 1.0, y_m], [right + 1.0, y_m], 1.5, palette.ground);
    let px = 1.0 / camera.scale_px_per_m;
    let step = if camera.scale_px_per_m > 120.0 {
        0.1
    } else {
        0.5
    };
    let first = (left / step).floor() as i64;
    let last = (right / step).ceil() as i64;
    if last - first < 2000 {
        for i in first..=last {
            let x = i as f64 * step;
            let major = x.round();
            let len_px = if (x - major).abs() < 1e-9 {
                14.0
            } else if ((x * 2.0).round() - x * 2.0).abs() < 1e-9 {
                9.0
            } else {
                5.0
            };
            let at = x + shift_m;
            scene.line([at, y_m], [at, y_m - len_px * px], 1.0, palette.ground);
        }
    }
}

/// Builds the scene for a viewport of `size_px` pixels.
pub fn build_scene(
    input: &FigureInput,
    overlays: &Overlays,
    camera: Camera,
    size_px: impl Into<DVec2>,
    palette: &Palette,
) -> Scene {
    let mut scene = Scene::new(palette.background, camera);
    let (left, right) = camera.visible_x_m(size_px);
    add_ground(&mut scene, (0.0, 0.0), (left, right), camera, palette);
    let px = 1.0 / camera.scale_px_per_m;
    if overlays.trail {
        for p in &input.trail {
            add_figure(&mut scene, p, palette, 2.0, 0.45, false);
        }
    }
    if overlays.hip_path && input.hip_path.len() > 1 {
        scene.polyline(&input.hip_path, 1.5, palette.hip_path);
    }
    if overlays.swing_paths {
        if input.desired_swing_path.len() > 1 {
            scene.dashed(&input.desired_swing_path, 0.02, 1.5, palette.desired_path);
        }
        if input.actual_swing_path.len() > 1 {
            scene.polyline(&input.actual_swing_path, 1.5, palette.actual_path);
        }
    }
    if overlays.ghost
        && let Some(d) = &input.desired
    {
        add_figure(&mut scene, d, palette, LINK_RADIUS_PX * 0.8, 0.35, false);
    }
    for c in &input.companions {
        // every lane its ground and its scale (issue 36, usability 3)
        if c.lane_offset_m > 0.0 {
            let ground = (-c.lane_offset_m, c.lane_shift_m);
            add_ground(&mut scene, ground, (left, right), camera, palette);
        }
        let p = c.placed();
        let tinted = Palette {
            torso: c.tint,
            ..*palette
        };
        add_figure(
            &mut scene,
            &p,
            &tinted,
            LINK_RADIUS_PX * 0.85,
            c.alpha,
            c.alpha > 0.9,
        );
    }
    if let Some(a) = &input.actual {
        // stance-foot marker: a bar under the foot
        let under = DVec2::new(a.pose.stance_foot[0], -4.0 * px);
        let half = DVec2::new(12.0 * px, 0.0);
        scene.line(under - half, under + half, 3.0, palette.stance_marker);
        add_figure(&mut scene, a, palette, LINK_RADIUS_PX, 1.0, true);
        let torques = input
            .joint_torques
            .as_ref()
            .filter(|_| overlays.joint_torques)
            .map(|(t, d)| (t, d));
        if overlays.joint_angles || torques.is_some() {
            super::joints::add_joint_overlays(
                &mut scene,
                a,
                overlays.joint_angles,
                torques,
                px,
                [palette.angle, palette.torque, palette.disturbance],
            );
        }
    }
    if overlays.ground_reaction
        && let Some(g) = &input.ground
    {
        add_ground_reaction(&mut scene, g, px, palette);
    }
    if overlays.com
        && let Some(c) = input.com
    {
        scene.disc(c, 7.0, palette.com);
        scene.disc(c, 3.0, palette.background);
    }
    scene
}

/// The sole just under the ground line, the CoP on it (beyond it when the foot would
/// tip), and the ground's force as an arrow from the CoP; `px` is metres per pixel.
fn add_ground_reaction(scene: &mut Scene, g: &GroundOverlay, px: f64, palette: &Palette) {
    let y = -7.0 * px;
    let x0 = g.ankle_x_m;
    scene.line(
        [x0 - g.heel_m, y],
        [x0 + g.toe_m, y],
        3.0,
        faded(palette.ground, 0.9),
    );
    let (ok, bad) = (palette.force_ok, palette.infeasible);
    let cop_colour = if g.cop_on_sole { ok } else { bad };
    // a CoP far off the sole is drawn at the sole's end plus 0.5 m at most, so that it
    // stays in view
    let cop = g.cop_x_m.clamp(-g.heel_m - 0.5, g.toe_m + 0.5);
    let at = DVec2::new(x0 + cop, y);
    if !g.cop_on_sole {
        // off the sole: a thin line from the nearest end of the sole to the CoP
        let end = if cop < 0.0 { -g.heel_m } else { g.toe_m };
        scene.line([x0 + end, y], at, 1.0, bad);
    }
    let arrow_colour = if g.force_holds { ok } else { bad };
    let f = DVec2::from(g.force_n) * GRF_M_PER_N;
    if f.length() > 4.0 * px {
        let tip = at + f;
        scene.line(at, tip, 2.5, arrow_colour);
        let back = -f.normalize() * (12.0 * px);
        let side = back.perp() * 0.5;
        scene.line(tip, tip + back + side, 2.5, arrow_colour);
        scene.line(tip, tip + back - side, 2.5, arrow_colour);
    }
    scene.disc(at, 6.0, cop_colour);
}

/// The ground-reaction overlay of a sample, judged against the foot `p`.
pub fn ground_overlay(
    s: &gaitlab_sim::Sample,
    p: &gaitlab_sim::FeasibilityParams,
) -> GroundOverlay {
    let g = s.ground_reaction();
    GroundOverlay {
        ankle_x_m: s.stance_x_m,
        force_n: g.force_n,
        cop_x_m: g.cop_x_m,
        heel_m: p.heel_m,
        toe_m: p.toe_m,
        cop_on_sole: !g.lifts() && !g.tips(p),
        force_holds: !g.lifts() && !g.slips(p),
    }
}
