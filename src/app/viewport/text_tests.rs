//! Unit tests of `viewport_text`, and of the viewport's texts as the app draws them.

use super::*;
use crate::app::viewport::room::Link;

fn galley(ctx: &egui::Context, text: &str) -> Arc<Galley> {
    ctx.fonts_mut(|f| {
        f.layout_no_wrap(
            text.to_string(),
            egui::FontId::proportional(13.0),
            Color32::WHITE,
        )
    })
}

#[test]
fn lower_roles_give_way_and_nothing_leaves_the_area() {
    let ctx = egui::Context::default();
    let mut out = ctx.run_ui(Default::default(), |ui| {
        let ctx = ui.ctx();
        let area = Rect::from_min_size(Pos2::ZERO, egui::vec2(300.0, 200.0));
        let mut layer = TextLayer::default();
        let at = Pos2::new(100.0, 100.0);
        // an angle label added first still yields to the HUD at the same place
        layer.add(
            TextRole::AngleLabel,
            at,
            egui::Align2::LEFT_TOP,
            galley(ctx, "q1 +12.0°"),
            Color32::WHITE,
        );
        layer.add(
            TextRole::Hud,
            at,
            egui::Align2::LEFT_TOP,
            galley(ctx, "t 1.000 s"),
            Color32::WHITE,
        );
        // one past the right edge
        layer.add(
            TextRole::Legend,
            Pos2::new(290.0, 10.0),
            egui::Align2::LEFT_TOP,
            galley(ctx, "leg A"),
            Color32::WHITE,
        );
        // one elsewhere, kept
        layer.add(
            TextRole::Ruler,
            Pos2::new(10.0, 180.0),
            egui::Align2::LEFT_TOP,
            galley(ctx, "1.0 m"),
            Color32::WHITE,
        );
        // a backing panel counts as covered
        layer.add_backed(
            TextRole::Failure,
            Pos2::new(100.0, 30.0),
            galley(ctx, "diverged"),
            Color32::RED,
            Color32::BLACK,
            8.0,
        );
        layer.add(
            TextRole::Hint,
            Pos2::new(100.0, 25.0),
            egui::Align2::LEFT_TOP,
            galley(ctx, "wheel"),
            Color32::WHITE,
        );
        assert_eq!(
            layer.kept(area),
            vec![false, true, false, true, true, false]
        );
        // the ground's band reserved across the HUD's line: it gives way, and so
        // does the angle label at its place; the others stay
        let mut reserved = TextLayer {
            items: std::mem::take(&mut layer.items),
            reserved: vec![Rect::from_min_max(
                Pos2::new(0.0, 104.0),
                Pos2::new(300.0, 112.0),
            )],
            figure: Vec::new(),
        };
        assert_eq!(
            reserved.kept(area),
            vec![false, false, false, true, true, false]
        );
        layer.items = std::mem::take(&mut reserved.items);
        let kept = layer.kept_rects(area);
        assert_eq!(kept.len(), 3);
        assert_eq!(kept[0].0, TextRole::Hud);
    });
    out.textures_delta.clear();
}

/// A figure's link keeps the HUD, the legend and the hint off it (and the runs' names
/// and the angles' values, which take their next place), not the ground's labels; a
/// HUD line left out takes the lines under it along, so that the HUD
/// never shows an error without the time above it.
#[test]
fn the_corner_texts_give_way_to_the_figure() {
    let ctx = egui::Context::default();
    let mut out = ctx.run_ui(Default::default(), |ui| {
        let ctx = ui.ctx();
        let area = Rect::from_min_size(Pos2::ZERO, egui::vec2(300.0, 200.0));
        let mut layer = TextLayer::default();
        // a link across the second line's place, and a long diagonal one whose box
        // takes in every line but whose line passes under them
        let link = Rect::from_min_max(Pos2::new(140.0, 30.0), Pos2::new(160.0, 45.0));
        layer.keep_off_figure(Link {
            a: link.left_center(),
            b: link.right_center(),
            reach: 7.5,
        });
        layer.keep_off_figure(Link {
            a: Pos2::new(0.0, 0.0),
            b: Pos2::new(300.0, 400.0),
            reach: 8.5,
        });
        for (k, line) in ["t 1.000 s", "stance leg A", "e0 +0.001°"]
            .iter()
            .enumerate()
        {
            layer.add(
                TextRole::Hud,
                Pos2::new(200.0, 10.0 + 17.0 * k as f32),
                egui::Align2::RIGHT_TOP,
                galley(ctx, line),
                Color32::WHITE,
            );
        }
        for role in [TextRole::Ruler, TextRole::Hint, TextRole::Legend] {
            layer.add(
                role,
                link.center(),
                egui::Align2::CENTER_CENTER,
                galley(ctx, "q2"),
                Color32::WHITE,
            );
        }
        // the second line crosses the link: it and the third go, the first stays;
        // the ground's label stays on the link, the hint and the legend row do not
        assert_eq!(
            layer.kept(area),
            vec![true, false, false, true, false, false]
        );
        // an angle's value on the link takes its next place, clear of the link and
        // of the ground's label; one with no clear place is left out
        let beside = Pos2::new(150.0, 120.0);
        let value = galley(ctx, "q3 +1.0°");
        let role = TextRole::AngleLabel;
        let centre = egui::Align2::CENTER_CENTER;
        layer.add_first_clear(
            role,
            &[link.center(), beside],
            centre,
            value.clone(),
            Color32::WHITE,
        );
        layer.add_first_clear(
            role,
            &[link.center()],
            centre,
            value.clone(),
            Color32::WHITE,
        );
        layer.add_first_clear(role, &[], centre, value, Color32::WHITE);
        assert_eq!(layer.items.len(), 8, "no anchor, no item");
        let placed = layer.placed(area);
        let size = layer.items[6].galley.size();
        assert_eq!(placed[6], Some(beside - size / 2.0));
        assert_eq!(placed[7], None);
        layer.items.truncate(6);
        // off the link, every line stays
        layer.figure.clear();
        assert_eq!(layer.kept(area)[..3], [true, true, true]);
    });
    out.textures_delta.clear();
}

/// The viewport as the app draws it, in a window of `window` pixels at UI `scale`
/// (the viewport about 70 % of its width and 45 % of its height): every overlay on,
/// a failure message, the HUD, and three compared runs overlaid or in lanes. The
/// rects of every text the frame painted, and of the bipeds' links.
fn painted_texts(
    window: [f32; 2],
    scale: f32,
    lanes: bool,
    failure: bool,
) -> (Rect, Vec<(String, Rect)>, Vec<Link>) {
    let size = egui::vec2(0.7 * window[0], 0.45 * window[1]) / scale;
    painted_in(size, scale, lanes, failure, 0.0)
}

/// [`painted_texts`] in a viewport of `size` points, the `k`-th compared biped
/// `k drift_m` metres ahead of the main one (runs that drifted apart).
fn painted_in(
    size: egui::Vec2,
    scale: f32,
    lanes: bool,
    failure: bool,
    drift_m: f64,
) -> (Rect, Vec<(String, Rect)>, Vec<Link>) {
    painted_shifted(size, scale, lanes, failure, drift_m, 0.0)
}

/// [`painted_in`], each lane following its biped by `shift_m` (a run on its own gait).
fn painted_shifted(
    size: egui::Vec2,
    scale: f32,
    lanes: bool,
    failure: bool,
    drift_m: f64,
    shift_m: f64,
) -> (Rect, Vec<(String, Rect)>, Vec<Link>) {
    use crate::render::{Companion, ViewControl};
    use crate::sim::model::BipedModel;
    let sample = crate::app::test_sample(2.0);
    let model = BipedModel::paper();
    let mut input = crate::render::stick::figure_of(&model, &sample);
    let pose = crate::render::stick::world_pose(&sample, false);
    input.companions = (1..3)
        .map(|k| Companion {
            pose: pose.translated(glam::DVec2::new(k as f64 * drift_m, 0.0)),
            tint: [0.5, 0.5, 0.9, 1.0],
            lane_offset_m: if lanes {
                k as f64 * crate::app::layout::LANE_M
            } else {
                0.0
            },
            lane_shift_m: shift_m,
            alpha: 0.6,
        })
        .collect();
    input.ground = Some(crate::render::figure::ground_overlay(
        &sample,
        &crate::sim::FeasibilityParams::default(),
    ));
    let mut settings = crate::app::panels::UiSettings::default();
    let o = &mut settings.overlays;
    (o.ghost, o.swing_paths, o.hip_path, o.trail) = (true, true, true, true);
    (o.com, o.ground_reaction, o.joint_angles, o.joint_torques) = (true, true, true, true);
    settings.lanes = lanes;
    // the app's HUD, short in a viewport narrower than COMPACT_HUD_BELOW, in its
    // longest form (replay, with the relabeling's line)
    let mut shown = sample;
    (shown.step, shown.t_s) = (2, 2.1);
    shown.error = [-6.6e-5, -8.5e-5, 1.9e-5, 5.1e-5, 8.5e-5];
    let gait = crate::app::viewport::input::HudGait {
        step_period_s: 1.0,
        heel_strike: crate::sim::ground::HeelStrike::Reset,
    };
    let compact = size.x < crate::app::viewport::input::COMPACT_HUD_BELOW;
    let hud = crate::app::viewport::input::hud_lines(
        Some(&shown),
        &gait,
        crate::app::viewport::input::HudMode::Replay,
        compact,
    );
    let warning = "the simulation diverged at t = 2.0000 s (step 3): swing hip (q3) speed \
                   512.3 rad/s exceeds 100 rad/s; lower the gains, the disturbance \
                   amplitude or dt, or raise simulation.max_joint_speed_radps";
    let labels: Vec<(String, [f32; 4])> = ["CTC", "SMC boundary layer", "SMC sign"]
        .iter()
        .map(|l| (l.to_string(), [0.9, 0.6, 0.2, 1.0]))
        .collect();
    let mut view = ViewControl {
        look_x_m: sample.hip_world[0],
        ..Default::default()
    };
    let area = std::cell::Cell::new(Rect::NOTHING);
    let links = std::cell::RefCell::new(Vec::new());
    let mut harness = egui_kittest::Harness::builder()
        .with_size(size)
        .with_pixels_per_point(scale)
        .build_ui(|ui| {
            let drawn = crate::app::viewport::viewport_ui(
                ui,
                &input,
                &settings,
                &mut view,
                &hud,
                failure.then_some(warning),
                &labels,
            );
            area.set(drawn.rect);
            *links.borrow_mut() = drawn.links;
        });
    harness.run();
    let mut texts = Vec::new();
    for clipped in &harness.output().shapes {
        collect_texts(&clipped.shape, &mut texts);
    }
    drop(harness);
    (area.get(), texts, links.into_inner())
}

fn collect_texts(shape: &egui::Shape, out: &mut Vec<(String, Rect)>) {
    match shape {
        egui::Shape::Text(t) => out.push((t.galley.text().to_string(), t.visual_bounding_rect())),
        egui::Shape::Vec(v) => v.iter().for_each(|s| collect_texts(s, out)),
        _ => {}
    }
}

/// At 1024x640, 1280x800 and 1600x1000, UI scales 1, 1.4 and 2, three runs overlaid
/// and in lanes, every overlay on and a failure shown: no two texts overlap and none
/// leaves the viewport, and (without the failure) at UI scale 1 on windows 800
/// pixels high or more every run's label is there.
#[test]
fn no_text_is_drawn_over_text_at_any_size_or_scale() {
    for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
        for scale in [1.0, 1.4, 2.0] {
            for lanes in [false, true] {
                let what = format!("{window:?} at {scale}, lanes {lanes}");
                let (area, named, _) = painted_texts(window, scale, lanes, true);
                let texts: Vec<Rect> = named.iter().map(|(_, r)| *r).collect();
                assert!(texts.len() >= 4, "{what}: {} texts", texts.len());
                // without a failure message over them, every run named wherever
                // the window leaves the room (issue 21.3: in compare overlay only
                // the first run was)
                if scale == 1.0 && window[1] >= 800.0 {
                    let (_, named, _) = painted_texts(window, scale, lanes, false);
                    for run in ["CTC", "SMC boundary layer", "SMC sign"] {
                        assert!(
                            named.iter().any(|(t, _)| t == run),
                            "{what}: {run} not labelled"
                        );
                    }
                }
                for (i, a) in texts.iter().enumerate() {
                    assert!(
                        area.expand(1.0).contains_rect(*a),
                        "{what}: {a:?} outside {area:?}"
                    );
                    for b in &texts[i + 1..] {
                        assert!(
                            !a.shrink(0.5).intersects(b.shrink(0.5)),
                            "{what}: {a:?} over {b:?}"
                        );
                    }
                }
            }
        }
    }
}

/// The corner texts (HUD, legend, hint) keep off the bipeds' links at every size,
/// scale and lane setting above, and in the app's own viewport at UI scale 2.0 on
/// a 1024x640 window (256 x 79 points, where the HUD lay over the torso):
/// the figure moves aside for the HUD, and the HUD keeps its first line at least.
#[test]
fn the_corner_texts_keep_off_the_figure() {
    let hud_first = "t 2.100 s  step 3  · replay";
    let mut cases = Vec::new();
    for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
        for scale in [1.0, 1.4, 2.0] {
            let size = egui::vec2(0.7 * window[0], 0.45 * window[1]) / scale;
            cases.push((format!("{window:?} at {scale}"), size, scale));
        }
    }
    cases.push((
        "the app's viewport at 2.0 on 1024x640".into(),
        // the harness's 8-point margins leave the app's 256 x 79
        egui::vec2(272.0, 95.0),
        2.0,
    ));
    let mut whole_huds = 0;
    for (what, size, scale) in cases {
        for lanes in [false, true] {
            let what = format!("{what}, lanes {lanes}");
            let (area, named, links) = painted_in(size, scale, lanes, false, 0.0);
            assert!(links.len() >= 15, "{what}: {} links", links.len());
            // the main biped moved aside, not out of the viewport (a short one
            // frames it up to the head, for the ground's labels)
            for l in &links[..5] {
                assert!(
                    area.x_range().contains(l.a.x) && area.x_range().contains(l.b.x),
                    "{what}: {l:?} beyond {area:?}"
                );
            }
            let corner = |t: &str| {
                t.starts_with("t ")
                    || t.starts_with("stance")
                    || t.starts_with("single")
                    || t.starts_with("relabeled")
                    || (t.starts_with('e') && t.contains('°'))
                    || t.starts_with("wheel")
                    || t.starts_with("leg ")
                    || t.contains("path")
                    || t.contains("ring")
                    || t.contains("ground force")
                    || t.contains("joint angle")
                    || t.contains("real foot")
            };
            for (t, r) in named.iter().filter(|(t, _)| corner(t)) {
                for l in &links {
                    assert!(!l.covers(*r), "{what}: {t:?} at {r:?} over {l:?}");
                }
            }
            assert!(
                named.iter().any(|(t, _)| t == hud_first),
                "{what}: no HUD: {named:?}"
            );
            let errors = named
                .iter()
                .filter(|(t, _)| t.starts_with('e') && t.contains('°'))
                .count();
            // a viewport as tall as the HUD, the ground under it, shows it whole
            // (in a shorter one, or one zoomed out for lanes, the ground's band
            // cuts its last lines)
            if !lanes && area.height() >= 180.0 {
                assert_eq!(errors, 5, "{what}: {named:?}");
                whole_huds += 1;
            }
        }
    }
    assert_eq!(whole_huds, 7);
}

/// Three runs overlaid and in lanes, their bipeds drifted apart by 2 to 30 cm a run
/// (issue 36.3: the third name went once they separated), at 1024x640, 1280x800 and
/// 1600x1000, UI scale 1: every run keeps its name, on no link and over no text.
#[test]
fn every_run_keeps_its_name_when_the_bipeds_separate() {
    let names = ["CTC", "SMC boundary layer", "SMC sign"];
    for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
        let size = egui::vec2(0.7 * window[0], 0.45 * window[1]);
        for lanes in [false, true] {
            for drift_m in [0.0, 0.02, 0.05, 0.1, 0.3] {
                let what = format!("{window:?}, lanes {lanes}, drift {drift_m} m");
                let (_, named, links) = painted_in(size, 1.0, lanes, false, drift_m);
                for run in names {
                    let Some((_, r)) = named.iter().find(|(t, _)| t == run) else {
                        panic!("{what}: {run} not labelled: {named:?}");
                    };
                    for l in &links {
                        assert!(!l.covers(*r), "{what}: {run} at {r:?} over {l:?}");
                    }
                    for (t, other) in &named {
                        assert!(
                            t == run || !r.shrink(0.5).intersects(other.shrink(0.5)),
                            "{what}: {run} over {t:?}"
                        );
                    }
                }
            }
        }
    }
}

/// "Joint angles (arcs with values)" at the three sizes, UI scale 1 and 1.4, overlaid
/// and in lanes: all five values are drawn (issue 36.4: q3's never was), each off every
/// link (q0's lay over the shank, q2's on the torso) and off every other text.
#[test]
fn every_joint_angle_value_is_shown_off_the_links() {
    for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
        for scale in [1.0, 1.4] {
            for lanes in [false, true] {
                let what = format!("{window:?} at {scale}, lanes {lanes}");
                let size = egui::vec2(0.7 * window[0], 0.45 * window[1]) / scale;
                let (_, named, links) = painted_in(size, scale, lanes, false, 0.0);
                for i in 0..5 {
                    let Some((t, r)) = named.iter().find(|(t, _)| t.starts_with(&format!("q{i} ")))
                    else {
                        panic!("{what}: no value of q{i}: {named:?}");
                    };
                    assert!(t.ends_with('°'), "{what}: {t}");
                    for l in &links {
                        assert!(!l.covers(*r), "{what}: {t} at {r:?} over {l:?}");
                    }
                    for (u, other) in &named {
                        assert!(
                            u == t || !r.shrink(0.5).intersects(other.shrink(0.5)),
                            "{what}: {t} over {u:?}"
                        );
                    }
                }
            }
        }
    }
}

/// Compare lanes at the three sizes: every lane's ground has its distance labels
/// (issue 36, usability 3: only the main run's had them), and a lane that follows its
/// own biped, 3 m behind, labels its own distance: 3 m less than the main ground's
/// label straight above it.
#[test]
fn every_lane_has_its_scale() {
    let distance = |t: &str| t.strip_suffix(" m").and_then(|v| v.parse::<f64>().ok());
    for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
        let size = egui::vec2(0.7 * window[0], 0.45 * window[1]);
        for shift_m in [0.0, 3.0] {
            let what = format!("{window:?}, lanes following by {shift_m} m");
            let (_, named, _) = painted_shifted(size, 1.0, true, false, 0.0, shift_m);
            let mut rows: Vec<(f32, Vec<(f32, f64)>)> = Vec::new();
            for (t, r) in &named {
                let Some(d) = distance(t) else { continue };
                match rows
                    .iter_mut()
                    .find(|(y, _)| (y - r.center().y).abs() < 2.0)
                {
                    Some((_, row)) => row.push((r.center().x, d)),
                    None => rows.push((r.center().y, vec![(r.center().x, d)])),
                }
            }
            rows.sort_by(|a, b| a.0.total_cmp(&b.0));
            assert_eq!(
                rows.len(),
                3,
                "{what}: a row of labels per ground: {rows:?}"
            );
            for (_, row) in &rows {
                assert!(row.len() >= 2, "{what}: {rows:?}");
            }
            // the main ground's distance at a lane label's x (its labels' own scale),
            // less the lane's follow, is the lane's label
            let main = &rows[0].1;
            let ((x0, d0), (x1, d1)) = (main[0], main[main.len() - 1]);
            let main_at = |x: f32| d0 + f64::from(x - x0) * (d1 - d0) / f64::from(x1 - x0);
            for (_, lane) in &rows[1..] {
                for (x, d) in lane {
                    let above = main_at(*x);
                    assert!(
                        (above - shift_m - d).abs() < 0.05,
                        "{what}: {d} under {above}: {rows:?}"
                    );
                }
            }
        }
    }
}

/// A run that diverged, every overlay on, at the three sizes: its message is shown,
/// off the biped, and beside it the HUD's first line and (at 1280x800 and 1600x1000,
/// where it fits under the legend's eleven rows) the whole legend (issue 36,
/// usability 4: across the top, its backing hid the legend and the torso).
#[test]
fn the_failure_message_leaves_the_legend_and_the_biped() {
    for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
        let what = format!("{window:?}");
        let (_, with, links) = painted_texts(window, 1.0, false, true);
        let (_, without, _) = painted_texts(window, 1.0, false, false);
        let failure = with
            .iter()
            .find(|(t, _)| t.contains("diverged"))
            .unwrap_or_else(|| panic!("{what}: no failure message"));
        for l in &links[..5] {
            assert!(!l.covers(failure.1), "{what}: the message over {l:?}");
        }
        let legend = |named: &[(String, Rect)]| -> Vec<String> {
            named
                .iter()
                .map(|(t, _)| t.clone())
                .filter(|t| t.starts_with("leg ") || t.contains("path") || t.contains("force"))
                .collect()
        };
        if window[0] >= 1280.0 {
            assert_eq!(legend(&with), legend(&without), "{what}: the legend");
        }
        assert!(!legend(&without).is_empty());
        assert!(
            with.iter().any(|(t, _)| t.starts_with("t 2.100 s")),
            "{what}: the HUD"
        );
    }
}
