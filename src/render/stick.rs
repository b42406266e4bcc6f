//! Scenes of whole runs: a frame at a given time, and stick diagrams (the paper's
//! Fig. 7, 15, 17), used by `gaitlab render` and the report.

use anyhow::{Result, bail};
use glam::DVec2;

use gaitlab_sim::coords;
use gaitlab_sim::{BipedModel, Sample};

use super::camera::Camera;
pub use super::camera::{VIEW_CENTER_Y_M, VIEW_HEIGHT_M};
use super::figure::{FigureInput, Overlays, Palette, WorldPose, build_scene};
use super::scene::Scene;

/// The world posture of a recorded sample (actual, or desired with `desired`): the
/// simulation's own ([`Sample::pose`], [`Sample::pose_des`]), moved to the stance foot.
pub fn world_pose(s: &Sample, desired: bool) -> WorldPose {
    let pose = if desired { &s.pose_des } else { &s.pose };
    WorldPose::from_stance_frame(pose, s.stance_x_m, s.stance_leg)
}

/// What the figure shows of one sample, whoever draws it (the window, `gaitlab
/// render`, the GIF): the actual and desired postures, the centre of mass (of the
/// controller's `model`) and the joint torques; the paths, the trail, the companions
/// and the ground are the caller's to add.
pub fn figure_of(model: &BipedModel, s: &Sample) -> FigureInput {
    let com_stance = model.center_of_mass(&coords::theta_from_q(&s.q));
    FigureInput {
        actual: Some(world_pose(s, false)),
        desired: Some(world_pose(s, true)),
        com: Some([com_stance[0] + s.stance_x_m, com_stance[1]]),
        joint_torques: Some((s.tau, s.disturbance)),
        ..FigureInput::default()
    }
}

/// The figure input at sample `index` of a run: the postures, this step's swing paths
/// so far (actual) and whole (desired), the hip path so far and the COM.
pub fn figure_at(model: &BipedModel, samples: &[Sample], index: usize) -> FigureInput {
    let s = &samples[index];
    let step_start = samples[..=index]
        .iter()
        .rposition(|x| x.step != s.step)
        .map(|i| i + 1)
        .unwrap_or(0);
    let step_end = samples[index..]
        .iter()
        .position(|x| x.step != s.step)
        .map(|i| index + i)
        .unwrap_or(samples.len());
    FigureInput {
        desired_swing_path: samples[step_start..step_end]
            .iter()
            .map(|x| x.swing_tip_des_world)
            .collect(),
        actual_swing_path: samples[step_start..=index]
            .iter()
            .map(|x| x.swing_tip_world)
            .collect(),
        hip_path: samples[..=index].iter().map(|x| x.hip_world).collect(),
        ..figure_of(model, s)
    }
}

/// A camera that follows the hip ([`Camera::follow`]).
pub fn follow_camera(hip_x_m: f64, size_px: [f64; 2]) -> Camera {
    Camera::follow(hip_x_m, size_px)
}

/// The frame at sample `index` of `samples` (at least the samples of that sample's
/// step, as many as the swing paths should show): the actual and desired postures and
/// swing paths, the camera following the hip. The renderer only draws what the
/// simulation produced; `gaitlab render` streams the run to find these samples.
pub fn frame_scene(
    model: &BipedModel,
    samples: &[Sample],
    index: usize,
    size_px: [f64; 2],
    palette: &Palette,
) -> Result<Scene> {
    frame_scene_with(model, samples, index, size_px, palette, None, false)
}

/// [`frame_scene`], with the ground-reaction overlay judged against `foot` when given.
pub fn frame_scene_with(
    model: &BipedModel,
    samples: &[Sample],
    index: usize,
    size_px: [f64; 2],
    palette: &Palette,
    foot: Option<&gaitlab_sim::FeasibilityParams>,
    joints: bool,
) -> Result<Scene> {
    let Some(s) = samples.get(index) else {
        bail!("nothing to draw: no sample {index} among {}", samples.len());
    };
    let mut input = figure_at(model, samples, index);
    if let Some(p) = foot {
        input.ground = Some(super::figure::ground_overlay(s, p));
    }
    let overlays = Overlays {
        ghost: true,
        swing_paths: true,
        hip_path: false,
        trail: false,
        com: false,
        ground_reaction: foot.is_some(),
        joint_angles: joints,
        joint_torques: joints,
    };
    let camera = follow_camera(s.hip_world[0], size_px);
    Ok(build_scene(&input, &overlays, camera, size_px, palette))
}

/// A stick diagram: postures every `every_s` seconds over the recorded samples, with the
/// desired swing-tip path dashed and the actual one solid, framed to fit.
pub fn stick_diagram_scene(
    samples: &[Sample],
    every_s: f64,
    size_px: [f64; 2],
    palette: &Palette,
) -> Result<(Scene, usize)> {
    if samples.len() < 2 {
        bail!("nothing to draw: the run has no samples");
    }
    if every_s.is_nan() || every_s <= 0.0 {
        bail!("--every must be > 0 seconds");
    }
    let dt = samples[1].t_s - samples[0].t_s;
    let stride = ((every_s / dt).round() as usize).max(1);
    let trail: Vec<WorldPose> = samples
        .iter()
        .step_by(stride)
        .map(|s| world_pose(s, false))
        .collect();
    let poses = trail.len();
    let mut min = DVec2::MAX;
    let mut max = DVec2::MIN;
    for p in &trail {
        let q = &p.pose;
        for c in [
            q.stance_foot,
            q.stance_knee,
            q.hip,
            q.head,
            q.swing_knee,
            q.swing_tip,
        ] {
            min = min.min(c.into());
            max = max.max(c.into());
        }
    }
    min.y = min.y.min(-0.05);
    let camera = Camera::fit(min, max, size_px, 0.12);
    // one path piece per step: a NaN point breaks the polyline at each relabeling
    let split = |f: &dyn Fn(&Sample) -> [f64; 2]| -> Vec<[f64; 2]> {
        let mut out = Vec::with_capacity(samples.len() + 8);
        for (i, s) in samples.iter().enumerate() {
            if i > 0 && samples[i - 1].step != s.step {
                out.push([f64::NAN; 2]);
            }
            out.push(f(s));
        }
        out
    };
    let input = FigureInput {
        actual: None,
        desired: None,
        desired_swing_path: split(&|s| s.swing_tip_des_world),
        actual_swing_path: split(&|s| s.swing_tip_world),
        hip_path: Vec::new(),
        trail,
        com: None,
        companions: Vec::new(),
        ground: None,
        joint_torques: None,
    };
    let overlays = Overlays {
        ghost: false,
        swing_paths: true,
        hip_path: false,
        trail: true,
        com: false,
        ground_reaction: false,
        ..Overlays::default()
    };
    Ok((
        build_scene(&input, &overlays, camera, size_px, palette),
        poses,
    ))
}
