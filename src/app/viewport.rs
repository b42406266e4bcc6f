//! The central viewport: the GPU stick figure through an egui-wgpu paint callback,
//! mouse-wheel zoom about the pointer, drag to pan (the [`ViewControl`] camera),
//! distance labels and a legend painted by egui.

use eframe::egui_wgpu::{self, wgpu};
use egui::{Color32, Pos2, Rect, Ui};
use glam::DVec2;

use crate::render::pipeline::StickRenderer;
use crate::render::{FigureInput, Palette, Scene, ViewControl, build_scene};

use super::panels::UiSettings;
use super::viewport_text::{TextLayer, TextRole};

/// The callback that draws a [`Scene`] with the shared [`StickRenderer`].
struct SceneCallback {
    scene: Scene,
    size_points: [f32; 2],
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(renderer) = resources.get_mut::<StickRenderer>() else {
            return Vec::new();
        };
        let ppp = screen.pixels_per_point;
        renderer.prepare(
            device,
            queue,
            &self.scene,
            [self.size_points[0] * ppp, self.size_points[1] * ppp],
            ppp,
        );
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(renderer) = resources.get::<StickRenderer>() else {
            return;
        };
        renderer.paint(pass);
    }
}

fn rgba(c: [f32; 4]) -> Color32 {
    Color32::from_rgba_unmultiplied(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
        (c[3] * 255.0) as u8,
    )
}

/// The viewport's background in a theme. The frame is cleared to it
/// (`GaitlabApp::clear_color`) and the central panel has no fill of its own, so the
/// viewport's pixels are not filled twice: under a software rasterizer (lavapipe) a
/// fill of the viewport costs about as much as everything drawn on it.
pub fn background(dark: bool) -> Color32 {
    rgba(if dark { Palette::DARK } else { Palette::LIGHT }.background)
}

/// Draws the viewport and handles zoom and pan (its background is the frame's clear
/// colour, [`background`]). Returns the rect it used.
pub fn viewport_ui(
    ui: &mut Ui,
    input: &FigureInput,
    settings: &UiSettings,
    view: &mut ViewControl,
    hud: &[String],
    warning: Option<&str>,
    labels: &[(String, [f32; 4])],
) -> Rect {
    let (rect, response) =
        ui.allocate_exact_size(ui.available_size(), egui::Sense::click_and_drag());
    let size = DVec2::new(rect.width() as f64, rect.height() as f64);
    let palette = if settings.dark {
        Palette::DARK
    } else {
        Palette::LIGHT
    };
    // lanes: fit every lane in the view
    let lanes_m = input
        .companions
        .iter()
        .map(|c| c.lane_offset_m)
        .fold(0.0f64, f64::max);
    // the framing leaves the ground's distance labels their room, however short the
    // viewport (presenter mode at 1024x640)
    view.floor_px = f64::from(RulerLayout::ROOM);
    // zoom with the wheel about the pointer, pan with a drag
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            let about = response
                .hover_pos()
                .map(|p| p - rect.min)
                .map(|v| DVec2::new(v.x as f64, v.y as f64))
                .unwrap_or(size / 2.0);
            view.zoom_about(1.0 + scroll as f64 * 0.002, about, size, lanes_m);
        }
    }
    if response.dragged() {
        let d = response.drag_delta();
        let scale = view.camera(size, lanes_m).scale_px_per_m;
        view.drag(DVec2::new(d.x as f64, d.y as f64), scale);
    }
    if response.double_clicked() {
        view.reset();
    }
    if settings.follow {
        view.look_x_m = input.actual.map(|a| a.pose.hip[0]).unwrap_or(0.0);
    }
    let camera = view.camera(size, lanes_m);
    let mut scene = build_scene(input, &settings.overlays, camera, size, &palette);
    if settings.presenter {
        scene.thicken(super::panels::PRESENTER_LINES);
    }
    // world -> screen points
    let to_screen = camera.world_to_pixels(size);
    let screen = |p: [f64; 2]| {
        let q = to_screen.transform_point2(p.into());
        Pos2::new(rect.left() + q.x as f32, rect.top() + q.y as f32)
    };
    let painter = ui.painter_at(rect);
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback {
            scene,
            size_points: [rect.width(), rect.height()],
        },
    ));
    // distance labels under the ground, every 0.5 m, as close to it as a short
    // viewport needs (1024x640 leaves 22 points under the ground), never cut
    let ruler = RulerLayout::for_room(rect.bottom() - screen([0.0, 0.0]).y);
    let text = rgba(palette.ground);
    // every text of the viewport goes through one layout (viewport_text), kept off
    // the ground line and its ticks (7 points under it)
    let mut layer = TextLayer::default();
    let ground_y = screen([0.0, 0.0]).y;
    layer.reserve(Rect::from_min_max(
        Pos2::new(rect.left(), ground_y - 1.5),
        Pos2::new(rect.right(), ground_y + 7.0),
    ));
    let galley =
        |s: String, font: egui::FontId, color: Color32| painter.layout_no_wrap(s, font, color);
    let (left, right) = camera.visible_x_m(size);
    let step = if camera.scale_px_per_m > 250.0 {
        0.5
    } else {
        1.0
    };
    let mut x = (left / step).floor() * step;
    while ruler.labels && x <= right && (right - left) / step < 200.0 {
        // a label that the viewport's edge would cut is left out
        let at = screen([x, 0.0]);
        if at.x - 20.0 < rect.left() || at.x + 20.0 > rect.right() {
            x += step;
            continue;
        }
        layer.add(
            TextRole::Ruler,
            at + egui::vec2(0.0, ruler.label_dy),
            egui::Align2::CENTER_TOP,
            galley(
                format!("{x:.1} m"),
                egui::FontId::proportional(RulerLayout::LABEL_SIZE),
                text,
            ),
            text,
        );
        x += step;
    }
    // labels of the compared bipeds, above their heads (main first)
    let heads: Vec<[f64; 2]> = input
        .actual
        .iter()
        .map(|a| a.pose.head)
        .chain(
            input
                .companions
                .iter()
                .map(|c| c.pose.lowered(c.lane_offset_m).pose.head),
        )
        .collect();
    let overlaid = input.companions.iter().all(|c| c.lane_offset_m == 0.0);
    for (k, ((label, color), head)) in labels.iter().zip(&heads).enumerate() {
        let name = galley(
            label.clone(),
            egui::FontId::proportional(15.0),
            rgba(*color),
        );
        // overlaid bipeds share a head: their names stack down beside it, a line
        // apart, left of the torso and clear of the HUD at the right (stacked above
        // it, the second and third left the viewport's top on a window 800 pixels high
        // and were left out); in lanes each is above its own
        let (at, align) = if overlaid {
            let row = name.size().y + 2.0;
            (
                screen(*head) + egui::vec2(-16.0, row * k as f32),
                egui::Align2::RIGHT_CENTER,
            )
        } else {
            (
                screen(*head) - egui::vec2(0.0, 14.0),
                egui::Align2::CENTER_BOTTOM,
            )
        };
        layer.add(TextRole::RunLabel, at, align, name, rgba(*color));
    }
    // the joint angles' values beside their arcs
    if settings.overlays.joint_angles
        && let Some(a) = &input.actual
    {
        let px = 1.0 / camera.scale_px_per_m;
        let q: Vec<f64> = crate::render::joints::joint_arcs(a)
            .iter()
            .map(|j| j.sweep_rad)
            .collect();
        for (i, arc) in crate::render::joints::joint_arcs(a).iter().enumerate() {
            let mid = arc.from_rad + 0.5 * arc.sweep_rad;
            let r = (arc.radius_px + 16.0) * px;
            let at = [arc.center[0] + r * mid.sin(), arc.center[1] + r * mid.cos()];
            layer.add(
                TextRole::AngleLabel,
                screen(at),
                egui::Align2::CENTER_CENTER,
                galley(
                    format!("q{i} {:+.1}°", q[i].to_degrees()),
                    egui::FontId::proportional(12.0),
                    rgba(palette.angle),
                ),
                rgba(palette.angle),
            );
        }
    }
    // legend and HUD
    let mut y = rect.top() + 8.0;
    let mut legend = vec![
        ("leg A", palette.legs[0]),
        ("leg B", palette.legs[1]),
        ("desired swing path (dashed)", palette.desired_path),
        ("actual swing path", palette.actual_path),
    ];
    if settings.overlays.ground_reaction && input.ground.is_some() {
        legend.push(("ground force, CoP on the sole", palette.force_ok));
        legend.push(("red: a real foot would slip or tip", palette.infeasible));
    }
    if settings.overlays.joint_angles {
        legend.push(("joint angle q (arc)", palette.angle));
    }
    if settings.overlays.joint_torques {
        legend.push(("joint torque τ (ring)", palette.torque));
        legend.push(("disturbance τ_dist (thin ring)", palette.disturbance));
    }
    // a narrow viewport keeps the HUD and drops the legend (F1 explains the colours)
    if rect.width() < 560.0 {
        legend.clear();
    }
    for (label, color) in legend {
        layer.add_with_dot(
            TextRole::Legend,
            Pos2::new(rect.left() + 26.0, y),
            galley(label.to_string(), egui::FontId::proportional(13.0), text),
            text,
            (Pos2::new(rect.left() + 14.0, y + 7.0), 5.0, rgba(color)),
        );
        y += 18.0;
    }
    let mut y = rect.top() + 8.0;
    for line in hud {
        layer.add(
            TextRole::Hud,
            Pos2::new(rect.right() - 10.0, y),
            egui::Align2::RIGHT_TOP,
            galley(line.clone(), egui::FontId::monospace(13.0), text),
            text,
        );
        y += 17.0;
    }
    if let Some(w) = warning {
        // wrapped to the viewport's width, on a backing panel so it stays readable over
        // the figure and the legend
        let width = (rect.width() - 40.0).max(120.0);
        let galley = ui.painter().layout(
            w.to_string(),
            egui::FontId::proportional(16.0),
            Color32::from_rgb(240, 80, 80),
            width,
        );
        let top_left = egui::pos2(rect.center().x - galley.size().x / 2.0, rect.top() + 40.0);
        layer.add_backed(
            TextRole::Failure,
            top_left,
            galley,
            Color32::from_rgb(240, 80, 80),
            rgba(palette.background).gamma_multiply(0.9),
            8.0,
        );
    }
    // the hint at the bottom, under the labels; where they leave no room, just above
    // the ground at the left, if it stays clear of the biped (within 0.7 m of its
    // hip), else not at all
    let hint = painter.layout_no_wrap(
        "wheel: zoom · drag: pan · double-click: reset view".to_string(),
        egui::FontId::proportional(RulerLayout::HINT_SIZE),
        text.gamma_multiply(0.7),
    );
    let hint_at = if ruler.hint_below {
        Some(rect.left_bottom() + egui::vec2(8.0, -6.0))
    } else {
        let biped_left = input
            .actual
            .map(|a| screen([a.pose.hip[0] - 0.7, 0.0]).x)
            .unwrap_or(rect.right());
        (rect.left() + 8.0 + hint.size().x + 8.0 <= biped_left)
            .then(|| Pos2::new(rect.left() + 8.0, screen([0.0, 0.0]).y - 4.0))
    };
    if let Some(at) = hint_at {
        let color = text.gamma_multiply(0.7);
        layer.add(TextRole::Hint, at, egui::Align2::LEFT_BOTTOM, hint, color);
    }
    layer.paint(&painter, rect);
    rect
}

/// Where the distance labels and the hint go, given the `room` in points between the
/// ground line and the viewport's bottom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RulerLayout {
    /// Whether the labels fit at all (presenter mode at 1024x640 leaves 15 points:
    /// the ticks stay, the numbers go).
    pub labels: bool,
    /// How far under the ground the labels' tops are (16 points where there is room).
    pub label_dy: f32,
    /// Whether the hint fits under the labels.
    pub hint_below: bool,
}

impl RulerLayout {
    /// The labels' font size, in points.
    pub const LABEL_SIZE: f32 = 12.0;
    /// The hint's.
    pub const HINT_SIZE: f32 = 11.0;

    /// Labels 16 points under the ground where they fit, closer (down to 8, clear of
    /// the ticks) on a short viewport, none where even that would be cut; the hint
    /// under them only if it fits too.
    pub fn for_room(room: f32) -> Self {
        let label_dy = (room - Self::LABEL_SIZE - 4.0).clamp(Self::MIN_LABEL_DY, 16.0);
        let labels_end = label_dy + Self::LABEL_SIZE + 2.0;
        Self {
            labels: labels_end <= room,
            label_dy,
            hint_below: room - labels_end >= Self::HINT_SIZE + 6.0,
        }
    }

    /// The closest the labels come to the ground, in points: the ticks reach 7 below.
    pub const MIN_LABEL_DY: f32 = 8.0;

    /// The room under the ground the camera keeps for the labels, points: the labels
    /// at their closest, and 2 to spare.
    pub const ROOM: f32 = Self::MIN_LABEL_DY + Self::LABEL_SIZE + 2.0;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The labels sit 16 points under the ground with room to spare, closer on a short
    /// viewport and never past its bottom where 22 points are left (1024x640), and not
    /// at all where even that would cut them; the hint goes under them only where it
    /// fits.
    #[test]
    fn the_ruler_fits_the_room_under_the_ground() {
        let roomy = RulerLayout::for_room(60.0);
        assert_eq!(
            roomy,
            RulerLayout {
                labels: true,
                label_dy: 16.0,
                hint_below: true
            }
        );
        // the room the camera keeps is enough
        assert!(RulerLayout::for_room(RulerLayout::ROOM).labels);
        for room in [22.0f32, 25.0, 30.0, 37.0, 60.0] {
            let r = RulerLayout::for_room(room);
            assert!(r.labels, "{room}: {r:?}");
            assert!(r.label_dy >= RulerLayout::MIN_LABEL_DY, "{room}: {r:?}");
            assert!(
                r.label_dy + RulerLayout::LABEL_SIZE <= room,
                "{room}: labels cut, {r:?}"
            );
            if r.hint_below {
                let labels_end = r.label_dy + RulerLayout::LABEL_SIZE;
                assert!(
                    room - labels_end >= RulerLayout::HINT_SIZE + 6.0,
                    "{room}: {r:?}"
                );
            }
        }
        let short = RulerLayout::for_room(22.0);
        assert_eq!(short.label_dy, 8.0);
        assert!(!short.hint_below);
        // presenter mode at 1024x640: no room for numbers that would not be cut
        for room in [10.0f32, 15.0, 21.9] {
            let r = RulerLayout::for_room(room);
            assert!(!r.labels && !r.hint_below, "{room}: {r:?}");
        }
        assert!(!RulerLayout::for_room(37.0).hint_below);
        assert!(RulerLayout::for_room(50.0).hint_below);
    }
}
