//! One layout of the viewport's text: the failure message, the HUD, the runs' labels,
//! the legend, the ground's distance labels, the joint angles' values and the hint are
//! gathered first and placed by priority; an item that would leave the viewport or
//! overlap one placed before it is left out, so that no text is drawn over text.

use std::sync::Arc;

use egui::{Color32, Galley, Painter, Pos2, Rect};

/// What a text is, most important first: the order in which the layout places them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum TextRole {
    /// Why the run failed, on its own backing.
    Failure,
    /// The heads-up display: time, step, errors.
    Hud,
    /// The compared runs' names above their heads.
    RunLabel,
    /// The legend's rows (each with its colour dot).
    Legend,
    /// The ground's distance labels.
    Ruler,
    /// The joint angles' values beside their arcs.
    AngleLabel,
    /// How to zoom and pan.
    Hint,
}

/// One text to place: its galley at `pos` (top-left), and what is drawn with it.
struct TextItem {
    role: TextRole,
    pos: Pos2,
    galley: Arc<Galley>,
    color: Color32,
    /// A filled circle drawn with it (a legend row's colour): centre, radius, colour.
    dot: Option<(Pos2, f32, Color32)>,
    /// A backing panel drawn under it, and its colour.
    backing: Option<(Rect, Color32)>,
}

impl TextItem {
    /// What it covers: the text, its dot and its backing.
    fn rect(&self) -> Rect {
        let mut r = Rect::from_min_size(self.pos, self.galley.size());
        if let Some((c, radius, _)) = self.dot {
            r = r.union(Rect::from_center_size(c, egui::Vec2::splat(2.0 * radius)));
        }
        if let Some((b, _)) = self.backing {
            r = r.union(b);
        }
        r
    }
}

/// The viewport's texts, gathered for one layout.
#[derive(Default)]
pub struct TextLayer {
    items: Vec<TextItem>,
    /// What the figure draws that no text may cover (the ground line and its ticks).
    reserved: Vec<Rect>,
}

impl TextLayer {
    /// Keeps every text off `rect`: a text that would cover it is left out, as if it
    /// were a text placed first. At UI scale 2.0 on a 1280x800 window the HUD's last
    /// line was drawn across the ground line and its ticks.
    pub fn reserve(&mut self, rect: Rect) {
        self.reserved.push(rect);
    }

    /// Adds `galley`, anchored at `at` by `align`, in `color`.
    pub fn add(
        &mut self,
        role: TextRole,
        at: Pos2,
        align: egui::Align2,
        galley: Arc<Galley>,
        color: Color32,
    ) {
        let pos = align.anchor_size(at, galley.size()).min;
        self.items.push(TextItem {
            role,
            pos,
            galley,
            color,
            dot: None,
            backing: None,
        });
    }

    /// Adds a legend row: its dot and its text.
    pub fn add_with_dot(
        &mut self,
        role: TextRole,
        pos: Pos2,
        galley: Arc<Galley>,
        color: Color32,
        dot: (Pos2, f32, Color32),
    ) {
        self.add(role, pos, egui::Align2::LEFT_TOP, galley, color);
        if let Some(last) = self.items.last_mut() {
            last.dot = Some(dot);
        }
    }

    /// Adds a text on a backing panel `margin` wider on each side.
    pub fn add_backed(
        &mut self,
        role: TextRole,
        pos: Pos2,
        galley: Arc<Galley>,
        color: Color32,
        backing: Color32,
        margin: f32,
    ) {
        let panel = Rect::from_min_size(pos, galley.size()).expand(margin);
        self.add(role, pos, egui::Align2::LEFT_TOP, galley, color);
        if let Some(last) = self.items.last_mut() {
            last.backing = Some((panel, backing));
        }
    }

    /// Which items the layout keeps, in the order they were added: by role, then in
    /// the order added, each kept if it lies inside `area` and overlaps no reserved
    /// rect and none kept before it (1 point apart at least).
    fn placed(&self, area: Rect) -> Vec<bool> {
        let mut order: Vec<usize> = (0..self.items.len()).collect();
        order.sort_by_key(|&i| self.items[i].role);
        // reserved rects as they are: the ruler's labels sit just clear of the ticks
        let mut kept: Vec<Rect> = self.reserved.iter().map(|r| r.shrink(0.5)).collect();
        let mut keep = vec![false; self.items.len()];
        for i in order {
            let r = self.items[i].rect();
            if area.contains_rect(r) && kept.iter().all(|k| !k.expand(0.5).intersects(r)) {
                kept.push(r.expand(0.5));
                keep[i] = true;
            }
        }
        keep
    }

    /// The rects of the items kept in `area`, as they will be drawn.
    #[cfg(test)]
    pub fn kept_rects(&self, area: Rect) -> Vec<(TextRole, Rect)> {
        self.placed(area)
            .iter()
            .zip(&self.items)
            .filter(|(k, _)| **k)
            .map(|(_, item)| (item.role, item.rect()))
            .collect()
    }

    /// Draws what the layout keeps in `area`.
    pub fn paint(self, painter: &Painter, area: Rect) {
        let keep = self.placed(area);
        for (item, kept) in self.items.into_iter().zip(keep) {
            if !kept {
                continue;
            }
            if let Some((panel, color)) = item.backing {
                painter.rect_filled(panel, 4.0, color);
            }
            if let Some((c, radius, color)) = item.dot {
                painter.circle_filled(c, radius, color);
            }
            painter.galley(item.pos, item.galley, item.color);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
                layer.placed(area),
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
            };
            assert_eq!(
                reserved.placed(area),
                vec![false, false, false, true, true, false]
            );
            layer.items = std::mem::take(&mut reserved.items);
            let kept = layer.kept_rects(area);
            assert_eq!(kept.len(), 3);
            assert_eq!(kept[0].0, TextRole::Hud);
        });
        out.textures_delta.clear();
    }

    /// The viewport as the app draws it, in a window of `window` pixels at UI `scale`
    /// (the viewport about 70 % of its width and 45 % of its height): every overlay on,
    /// a failure message, the HUD, and three compared runs overlaid or in lanes. The
    /// rects of every text the frame painted.
    fn painted_texts(
        window: [f32; 2],
        scale: f32,
        lanes: bool,
        failure: bool,
    ) -> (Rect, Vec<(String, Rect)>) {
        use crate::render::{Companion, ViewControl};
        use crate::sim::model::BipedModel;
        let sample = crate::app::test_sample(2.0);
        let model = BipedModel::paper();
        let mut input = crate::render::stick::figure_of(&model, &sample);
        let pose = crate::render::stick::world_pose(&sample, false);
        input.companions = (1..3)
            .map(|k| Companion {
                pose,
                tint: [0.5, 0.5, 0.9, 1.0],
                lane_offset_m: if lanes { k as f64 * 1.2 } else { 0.0 },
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
        let hud: Vec<String> = [
            "t 2.000 s  step 3",
            "single support · stance leg A",
            "relabeled (eq. 13): legs swap, rates reset",
            "e0 -6.6e-5°  ankle",
            "e1 -8.5e-5°  stance knee",
            "e2 +1.9e-5°  stance hip",
            "e3 +5.1e-5°  swing hip",
            "e4 +8.5e-5°  swing knee",
        ]
        .map(String::from)
        .to_vec();
        let warning = "the simulation diverged at t = 2.0000 s (step 3): swing hip (q3) speed \
                       512.3 rad/s exceeds 100 rad/s; lower the gains, the disturbance \
                       amplitude or dt, or raise simulation.max_joint_speed_radps";
        let labels: Vec<(String, [f32; 4])> = ["CTC", "SMC boundary layer", "SMC sign"]
            .iter()
            .map(|l| (l.to_string(), [0.9, 0.6, 0.2, 1.0]))
            .collect();
        let size = egui::vec2(0.7 * window[0], 0.45 * window[1]) / scale;
        let mut view = ViewControl {
            look_x_m: sample.hip_world[0],
            ..Default::default()
        };
        let area = std::cell::Cell::new(Rect::NOTHING);
        let mut harness = egui_kittest::Harness::builder()
            .with_size(size)
            .with_pixels_per_point(scale)
            .build_ui(|ui| {
                area.set(super::super::viewport::viewport_ui(
                    ui,
                    &input,
                    &settings,
                    &mut view,
                    &hud,
                    failure.then_some(warning),
                    &labels,
                ));
            });
        harness.run();
        let mut texts = Vec::new();
        for clipped in &harness.output().shapes {
            collect_texts(&clipped.shape, &mut texts);
        }
        drop(harness);
        (area.get(), texts)
    }

    fn collect_texts(shape: &egui::Shape, out: &mut Vec<(String, Rect)>) {
        match shape {
            egui::Shape::Text(t) => {
                out.push((t.galley.text().to_string(), t.visual_bounding_rect()))
            }
            egui::Shape::Vec(v) => v.iter().for_each(|s| collect_texts(s, out)),
            _ => {}
        }
    }

    /// At 1024x640, 1280x800 and 1600x1000, UI scales 1, 1.4 and 2, three runs overlaid
    /// and in lanes, every overlay on and a failure shown: no two texts overlap and none
    /// leaves the viewport, and (without the failure) at UI scale 1 on windows 800
    /// pixels high or more every run's label is there (the scene's HUD keeps its long
    /// lines at every size, where the app's narrow viewports take the short ones).
    #[test]
    fn no_text_is_drawn_over_text_at_any_size_or_scale() {
        for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
            for scale in [1.0, 1.4, 2.0] {
                for lanes in [false, true] {
                    let what = format!("{window:?} at {scale}, lanes {lanes}");
                    let (area, named) = painted_texts(window, scale, lanes, true);
                    let texts: Vec<Rect> = named.iter().map(|(_, r)| *r).collect();
                    assert!(texts.len() >= 4, "{what}: {} texts", texts.len());
                    // without a failure message over them, every run named wherever
                    // the window leaves the room (issue 21.3: in compare overlay only
                    // the first run was)
                    if scale == 1.0 && window[1] >= 800.0 {
                        let (_, named) = painted_texts(window, scale, lanes, false);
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
}
