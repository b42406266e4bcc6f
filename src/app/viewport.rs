//! The central viewport: the GPU stick figure through an egui-wgpu paint callback,
//! mouse-wheel zoom about the pointer, drag to pan (the [`ViewControl`] camera),
//! distance labels and a legend painted by egui.

use eframe::egui_wgpu::{self, wgpu};
use egui::{Color32, Pos2, Rect, Ui};
use glam::DVec2;

use crate::render::pipeline::StickRenderer;
use crate::render::{FigureInput, Palette, Scene, ViewControl, build_scene};

use super::panels::UiSettings;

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

/// Draws the viewport and handles zoom and pan. Returns the rect it used.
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
    let scene = build_scene(input, &settings.overlays, camera, size, &palette);
    // world -> screen points
    let to_screen = camera.world_to_pixels(size);
    let screen = |p: [f64; 2]| {
        let q = to_screen.transform_point2(p.into());
        Pos2::new(rect.left() + q.x as f32, rect.top() + q.y as f32)
    };
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, rgba(palette.background));
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback {
            scene,
            size_points: [rect.width(), rect.height()],
        },
    ));
    // distance labels under the ground, every 0.5 m
    let text = rgba(palette.ground);
    let (left, right) = camera.visible_x_m(size);
    let step = if camera.scale_px_per_m > 250.0 {
        0.5
    } else {
        1.0
    };
    let mut x = (left / step).floor() * step;
    while x <= right && (right - left) / step < 200.0 {
        painter.text(
            screen([x, 0.0]) + egui::vec2(0.0, 16.0),
            egui::Align2::CENTER_TOP,
            format!("{x:.1} m"),
            egui::FontId::proportional(12.0),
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
        let dy = if overlaid {
            14.0 + 18.0 * k as f32
        } else {
            14.0
        };
        painter.text(
            screen(*head) - egui::vec2(0.0, dy),
            egui::Align2::CENTER_BOTTOM,
            label,
            egui::FontId::proportional(15.0),
            rgba(*color),
        );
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
            painter.text(
                screen(at),
                egui::Align2::CENTER_CENTER,
                format!("q{i} {:+.1}°", q[i].to_degrees()),
                egui::FontId::proportional(12.0),
                rgba(crate::render::joints::ANGLE_COLOR),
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
        legend.push((
            "ground force, CoP on the sole",
            crate::render::figure::FEASIBLE,
        ));
        legend.push((
            "red: a real foot would slip or tip",
            crate::render::figure::INFEASIBLE,
        ));
    }
    if settings.overlays.joint_angles {
        legend.push(("joint angle q (arc)", crate::render::joints::ANGLE_COLOR));
    }
    if settings.overlays.joint_torques {
        legend.push(("joint torque τ (ring)", crate::render::joints::TORQUE_COLOR));
        legend.push((
            "disturbance τ_dist (thin ring)",
            crate::render::joints::DISTURBANCE_COLOR,
        ));
    }
    // a narrow viewport keeps the HUD and drops the legend (F1 explains the colours)
    if rect.width() < 560.0 {
        legend.clear();
    }
    for (label, color) in legend {
        painter.circle_filled(Pos2::new(rect.left() + 14.0, y + 7.0), 5.0, rgba(color));
        painter.text(
            Pos2::new(rect.left() + 26.0, y),
            egui::Align2::LEFT_TOP,
            label,
            egui::FontId::proportional(13.0),
            text,
        );
        y += 18.0;
    }
    let mut y = rect.top() + 8.0;
    for line in hud {
        painter.text(
            Pos2::new(rect.right() - 10.0, y),
            egui::Align2::RIGHT_TOP,
            line,
            egui::FontId::monospace(13.0),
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
        let backing = egui::Rect::from_min_size(top_left, galley.size()).expand(8.0);
        painter.rect_filled(backing, 4.0, rgba(palette.background).gamma_multiply(0.9));
        painter.galley(top_left, galley, Color32::from_rgb(240, 80, 80));
    }
    painter.text(
        rect.left_bottom() + egui::vec2(8.0, -6.0),
        egui::Align2::LEFT_BOTTOM,
        "wheel: zoom · drag: pan · double-click: reset view",
        egui::FontId::proportional(11.0),
        text.gamma_multiply(0.7),
    );
    rect
}
