//! Headless rendering: the PNG shows the figure where forward kinematics puts it.
//!
//! Needs a wgpu adapter (Mesa's lavapipe will do). Without one these tests skip with a
//! loud message, unless GAITLAB_REQUIRE_GPU=1 (set by CI), where they fail.
#![cfg(feature = "gui")]

mod common;

use gaitlab::render::headless::Headless;
use gaitlab::render::{Palette, stick};
use gaitlab::sim::{self, Config};

/// The headless renderer, or `None` after saying on the terminal that `test` is skipped.
fn gpu(test: &str) -> Option<Headless> {
    match Headless::new() {
        Ok(h) => Some(h),
        Err(e) => {
            common::skip(
                &format!("render::{test}"),
                common::Need::Gpu,
                &format!("no wgpu adapter ({e:#})"),
                &format!("for Mesa's software GPU: {}", common::DEBIAN_GPU),
            );
            None
        }
    }
}

fn close(px: &image::Rgba<u8>, c: [f32; 4], tol: i32) -> bool {
    (0..3).all(|k| (px[k] as i32 - (c[k] * 255.0).round() as i32).abs() <= tol)
}

#[test]
fn frame_shows_the_links_where_forward_kinematics_puts_them() {
    let Some(mut gpu) = gpu("frame_shows_the_links_where_forward_kinematics_puts_them") else {
        return;
    };
    let config = Config::preset("case1").unwrap();
    let (w, h) = (800u32, 600u32);
    let size = [w as f64, h as f64];
    let palette = Palette::DARK;
    let (model, window, index) = gaitlab::cli::render::frame_samples(&config, 0.3).unwrap();
    assert!((window[index].t_s - 0.3).abs() < 1e-12);
    let scene = stick::frame_scene(&model, &window, index, size, &palette).unwrap();
    let img = gpu.render(&scene, w, h).unwrap();
    assert_eq!(img.dimensions(), (w, h));
    // the posture at t = 0.3 s from the same run, projected with the scene's camera
    let model = config.model.build().unwrap();
    let out = sim::run(&config).unwrap();
    let s = &out.samples[300];
    // forward kinematics of q (eq. 2), not the sample's own pose
    let pose = fk_world_pose(&model, s);
    assert_eq!(
        pose,
        stick::world_pose(s, false),
        "the simulation's pose is q's"
    );
    let cam = scene.camera;
    let at = |p: [f64; 2]| {
        let q = cam.to_pixels(p, size);
        *img.get_pixel(q[0].round() as u32, q[1].round() as u32)
    };
    let mid = |a: [f64; 2], b: [f64; 2]| [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
    let p = &pose.pose;
    // stance leg in leg A's colour (stance_leg = 0 in the first step), swing leg in B's
    let stance = at(mid(p.stance_foot, p.stance_knee));
    let swing = at(mid(p.swing_knee, p.swing_tip));
    let torso = at(mid(p.hip, p.head));
    assert!(
        close(&stance, palette.legs[0], 3),
        "stance shank pixel {stance:?}"
    );
    assert!(
        close(&swing, palette.legs[1], 3),
        "swing shank pixel {swing:?}"
    );
    assert!(close(&torso, palette.torso, 3), "torso pixel {torso:?}");
    // joints are discs of the link colours
    assert!(close(&at(p.hip), palette.torso, 3));
    // background far from the figure (upper corners)
    for (x, y) in [(5, 5), (w - 5, 5), (w / 8, h / 4)] {
        let px = img.get_pixel(x, y);
        assert!(
            close(px, palette.background, 2),
            "background at ({x}, {y}) is {px:?}"
        );
    }
    // the ground line crosses the image at y = 0
    let g = cam.to_pixels([pose.pose.hip[0] - 0.7, 0.0], size);
    assert!(close(
        img.get_pixel(g[0] as u32, g[1].round() as u32),
        palette.ground,
        30
    ));
}

#[test]
fn stick_diagram_holds_the_requested_number_of_poses() {
    let Some(mut gpu) = gpu("stick_diagram_holds_the_requested_number_of_poses") else {
        return;
    };
    let config = Config::preset("case2-smc").unwrap();
    let model = config.model.build().unwrap();
    let out = sim::run(&config).unwrap();
    let (w, h) = (1000u32, 500u32);
    let palette = Palette::LIGHT;
    let (scene, poses) =
        stick::stick_diagram_scene(&out.samples, 0.1, [w as f64, h as f64], &palette).unwrap();
    // 1001 samples every 100 samples: t = 0, 0.1, ..., 1.0
    assert_eq!(poses, 11);
    let img = gpu.render(&scene, w, h).unwrap();
    // every pose's torso is drawn: check a pixel near the top of each torso
    let size = [w as f64, h as f64];
    let mut seen = 0;
    for s in out.samples.iter().step_by(100) {
        let p = fk_world_pose(&model, s).pose;
        let top = [
            p.hip[0] + 0.9 * (p.head[0] - p.hip[0]),
            p.hip[1] + 0.9 * (p.head[1] - p.hip[1]),
        ];
        let q = scene.camera.to_pixels(top, size);
        let px = img.get_pixel(q[0].round() as u32, q[1].round() as u32);
        if !close(px, palette.background, 8) {
            seen += 1;
        }
    }
    assert_eq!(seen, 11, "torsos drawn: {seen} of 11");
    // both the dashed desired and the solid actual swing paths are in the picture
    let count = |c: [f32; 4]| img.pixels().filter(|p| close(p, c, 40)).count();
    assert!(count(palette.desired_path) > 50, "desired path pixels");
    assert!(count(palette.actual_path) > 50, "actual path pixels");
}

/// The ground-reaction overlay: the CoP dot where the sample puts it, green on the
/// sole and red off it (with a red line back to the sole), the arrow along F.
#[test]
fn ground_reaction_overlay_shows_the_cop_and_the_force() {
    let Some(mut gpu) = gpu("ground_reaction_overlay_shows_the_cop_and_the_force") else {
        return;
    };
    use gaitlab::render::figure::GRF_M_PER_N;
    use gaitlab::render::{FigureInput, GroundOverlay, Overlays, build_scene};
    let (w, h) = (800u32, 400u32);
    let size = [w as f64, h as f64];
    let palette = Palette::DARK;
    let (feasible, infeasible) = (palette.force_ok, palette.infeasible);
    let camera = stick::follow_camera(0.0, size);
    let overlays = Overlays {
        ghost: false,
        swing_paths: false,
        hip_path: false,
        trail: false,
        com: false,
        ground_reaction: true,
        ..Overlays::default()
    };
    let px = 1.0 / camera.scale_px_per_m;
    for (cop, on_sole, holds) in [(0.1, true, true), (-0.3, false, true), (0.05, true, false)] {
        let ground = GroundOverlay {
            ankle_x_m: 0.2,
            force_n: [200.0, 600.0],
            cop_x_m: cop,
            heel_m: 0.07,
            toe_m: 0.18,
            cop_on_sole: on_sole,
            force_holds: holds,
        };
        let input = FigureInput {
            ground: Some(ground),
            ..FigureInput::default()
        };
        let scene = build_scene(&input, &overlays, camera, size, &palette);
        let img = gpu.render(&scene, w, h).unwrap();
        let at = |p: [f64; 2]| {
            let q = camera.to_pixels(p, size);
            *img.get_pixel(q[0].round() as u32, q[1].round() as u32)
        };
        let dot = [0.2 + cop, -7.0 * px];
        let want = if on_sole { feasible } else { infeasible };
        assert!(
            close(&at(dot), want, 3),
            "CoP {cop}: dot pixel {:?}",
            at(dot)
        );
        // the arrow, halfway along F from the dot
        let mid = [dot[0] + 100.0 * GRF_M_PER_N, dot[1] + 300.0 * GRF_M_PER_N];
        let arrow = if holds { feasible } else { infeasible };
        assert!(
            close(&at(mid), arrow, 3),
            "CoP {cop}: arrow pixel {:?}",
            at(mid)
        );
        // off the sole, the red line back to the heel
        let back = [0.2 + (cop - 0.07) / 2.0, -7.0 * px];
        assert_eq!(
            close(&at(back), infeasible, 3),
            !on_sole,
            "line pixel {:?}",
            at(back)
        );
    }
}

/// `render --gif`: a 4 s clip at 640x360 and 25 fps decodes to 100 frames of that size,
/// stays under 4 MB, and the same input gives the same bytes; its first frame is the
/// PNG frame at the clip's start.
#[test]
fn a_gif_clip_has_its_frames_and_is_deterministic() {
    let Some(mut gpu) = gpu("a_gif_clip_has_its_frames_and_is_deterministic") else {
        return;
    };
    use image::AnimationDecoder;
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 5;
    let palette = Palette::DARK;
    use gaitlab::gif_export::gif_bytes;
    use gaitlab::render::gif::GifOptions;
    let opts = GifOptions {
        from: 0.0,
        to: 4.0,
        fps: 25,
        size: [640, 360],
        palette,
        foot: None,
        joints: false,
    };
    let mut reported = Vec::new();
    let (frames, bytes, _) = gif_bytes(&config, &opts, &mut |done, total| {
        reported.push((done, total));
        true
    })
    .unwrap();
    assert_eq!(frames, 100);
    // progress after every frame, in order
    assert_eq!(reported, (1..=100).map(|k| (k, 100)).collect::<Vec<_>>());
    assert!(bytes.len() < 4 << 20, "{} bytes", bytes.len());
    let decoded: Vec<image::Frame> =
        image::codecs::gif::GifDecoder::new(std::io::Cursor::new(&bytes))
            .unwrap()
            .into_frames()
            .collect_frames()
            .unwrap();
    assert_eq!(decoded.len(), 100);
    assert!(
        decoded
            .iter()
            .all(|f| f.buffer().dimensions() == (640, 360))
    );
    let (num, den) = decoded[1].delay().numer_denom_ms();
    assert_eq!(num as f64 / den as f64, 40.0, "25 fps is 40 ms a frame");
    // determinism, on a short clip with the ground overlay (the full one takes 18 s)
    let short_opts = GifOptions {
        from: 0.9,
        to: 1.3,
        size: [320, 180],
        foot: Some(config.feasibility),
        joints: true,
        ..opts
    };
    let short = |_| gif_bytes(&config, &short_opts, &mut |_, _| true).unwrap().1;
    assert!(
        short(0) == short(1),
        "the same clip twice gave different bytes"
    );
    // the joint overlays change the frames
    let plain = gif_bytes(
        &config,
        &GifOptions {
            joints: false,
            ..short_opts
        },
        &mut |_, _| true,
    )
    .unwrap()
    .1;
    assert!(plain != short(2));
    // a cancelled clip stops at once and says so
    let mut seen = 0;
    let e = gif_bytes(&config, &short_opts, &mut |done, _| {
        seen = done;
        done < 3
    })
    .unwrap_err()
    .to_string();
    assert_eq!(seen, 3);
    assert!(e.contains("cancelled after 3 of 10 frames"), "{e}");
    // the first frame is the frame at t = 0, up to the GIF's 256-colour palette
    let (model, window, index) = gaitlab::cli::render::frame_samples(&config, 0.0).unwrap();
    let scene = stick::frame_scene(&model, &window, index, [640.0, 360.0], &palette).unwrap();
    let png = gpu.render(&scene, 640, 360).unwrap();
    let first = decoded[0].buffer();
    let differ = png
        .pixels()
        .zip(first.pixels())
        .filter(|(a, b)| (0..3).any(|k| (a[k] as i32 - b[k] as i32).abs() > 24))
        .count();
    assert!(
        differ < 640 * 360 / 100,
        "{differ} pixels differ from the PNG frame"
    );
}

/// File › Export animation: the form refuses what cannot be drawn with what to change,
/// the job renders on its own thread with progress and writes a GIF with the frames
/// asked for (the overlays that are on); Cancel stops it and writes nothing.
#[test]
fn the_apps_animation_export_writes_the_clip_and_can_be_cancelled() {
    use gaitlab::app::windows::animation::{AnimationForm, AnimationJob};
    use gaitlab::render::Overlays;
    let config = Config::preset("case2-smc").unwrap();
    let overlays = Overlays {
        joint_angles: true,
        ..Overlays::default()
    };
    let bad = |f: AnimationForm| {
        f.check(&config, Palette::DARK, &overlays)
            .unwrap_err()
            .to_string()
    };
    let form = AnimationForm {
        from_s: 0.5,
        to_s: 1.3,
        fps: 10,
        width: 320,
        height: 180,
        ..AnimationForm::default()
    };
    assert!(
        bad(AnimationForm {
            to_s: 0.5,
            ..form.clone()
        })
        .contains("after T0")
    );
    assert!(
        bad(AnimationForm {
            fps: 0,
            ..form.clone()
        })
        .contains("1 to 50")
    );
    assert!(
        bad(AnimationForm {
            to_s: 900.0,
            ..form.clone()
        })
        .contains("frames, more than")
    );
    assert!(
        bad(AnimationForm {
            path: " ".into(),
            ..form.clone()
        })
        .contains("file name")
    );
    let (opts, run) = form.check(&config, Palette::DARK, &overlays).unwrap();
    assert!(
        opts.joints && opts.foot.is_some(),
        "the overlays that are on"
    );
    assert_eq!(run.simulation.steps, 2, "the run reaches T1");
    let Some(_gpu) = gpu("the_apps_animation_export_writes_the_clip_and_can_be_cancelled") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("walk.gif");
    let job = AnimationJob::start(run.clone(), opts, path.clone(), || {}).unwrap();
    let outcome = loop {
        if let Some(o) = job.finished() {
            break o;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let bytes = outcome.unwrap();
    assert_eq!(job.done.load(std::sync::atomic::Ordering::Relaxed), 8);
    use image::AnimationDecoder;
    let file = std::fs::read(&path).unwrap();
    assert_eq!(file.len(), bytes);
    let frames = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(&file))
        .unwrap()
        .into_frames()
        .collect_frames()
        .unwrap();
    assert_eq!(frames.len(), 8);
    // cancelled at once: an error that says so, no file
    let other = dir.path().join("cancelled.gif");
    let job = AnimationJob::start(run, opts, other.clone(), || {}).unwrap();
    job.cancel.store(true, std::sync::atomic::Ordering::Relaxed);
    let outcome = loop {
        if let Some(o) = job.finished() {
            break o;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let why = outcome.unwrap_err();
    assert!(
        matches!(&why, gaitlab::app::AppError::Failed(m) if m.contains("cancelled")),
        "{why}"
    );
    assert!(!other.exists());
}

/// The posture of `s` by forward kinematics of its q (eq. 2), in the world.
fn fk_world_pose(model: &sim::BipedModel, s: &sim::Sample) -> gaitlab::render::WorldPose {
    let pose = model.pose(&sim::coords::theta_from_q(&s.q));
    gaitlab::render::WorldPose::from_stance_frame(&pose, s.stance_x_m, s.stance_leg)
}
