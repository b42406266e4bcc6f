//! The central viewport: the GPU stick figure through an egui-wgpu paint callback,
//! mouse-wheel zoom, drag to pan, distance labels and a legend painted by egui.

use eframe::egui_wgpu::{self, wgpu};
use egui::{Color32, Pos2, Rect, Ui};

use crate::render::pipeline::StickRenderer;
use crate::render::{Camera, FigureInput, Palette, Scene, build_scene};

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

/// Camera state of the viewport.
#[derive(Clone, Copy, Debug)]
pub struct ViewportCamera {
    /// Zoom relative to the default (1.7 m visible height).
    pub zoom: f64,
    /// Pan offset from the followed point (or the world centre when fixed), m.
    pub pan_m: [f64; 2],
    /// World x the fixed camera looks at.
    pub fixed_x_m: f64,
}

impl Default for ViewportCamera {
    fn default() -> Self {
        Self {
            zoom: 1.0,
            pan_m: [0.0, 0.0],
            fixed_x_m: 0.0,
        }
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
    camera_state: &mut ViewportCamera,
    hud: &[String],
    warning: Option<&str>,
    labels: &[(String, [f32; 4])],
) -> Rect {
    let (rect, response) = ui.allocate_exact_size(ui.available_size(), egui::Sense::drag());
    let size = [rect.width() as f64, rect.height() as f64];
    let palette = if settings.dark {
        Palette::DARK
    } else {
        Palette::LIGHT
    };
    // zoom with the wheel, pan with a drag
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            camera_state.zoom =
                (camera_state.zoom * (1.0 + scroll as f64 * 0.002)).clamp(0.1, 20.0);
        }
    }
    // lanes: fit every lane in the view
    let lanes_m = input
        .companions
        .iter()
        .map(|c| c.lane_offset_m)
        .fold(0.0f64, f64::max);
    let base_scale =
        size[1] / (crate::render::stick::VIEW_HEIGHT_M + lanes_m * 1.15) * camera_state.zoom;
    if response.dragged() {
        let d = response.drag_delta();
        camera_state.pan_m[0] -= d.x as f64 / base_scale;
        camera_state.pan_m[1] += d.y as f64 / base_scale;
    }
    if response.double_clicked() {
        *camera_state = ViewportCamera {
            fixed_x_m: camera_state.fixed_x_m,
            ..Default::default()
        };
    }
    let hip_x = input.actual.map(|a| a.pose.hip[0]).unwrap_or(0.0);
    if settings.follow {
        camera_state.fixed_x_m = hip_x;
    }
    let camera = Camera {
        center_m: [
            camera_state.fixed_x_m + camera_state.pan_m[0],
            crate::render::stick::VIEW_CENTER_Y_M - 0.5 * lanes_m
                + 0.04 * lanes_m
                + camera_state.pan_m[1],
        ],
        scale_px_per_m: base_scale,
    };
    let scene = build_scene(input, &settings.overlays, camera, size, &palette);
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
    let left = camera.to_world([0.0, 0.0], size)[0];
    let right = camera.to_world([size[0], 0.0], size)[0];
    let step = if base_scale > 250.0 { 0.5 } else { 1.0 };
    let mut x = (left / step).floor() * step;
    while x <= right && (right - left) / step < 200.0 {
        let p = camera.to_pixels([x, 0.0], size);
        painter.text(
            Pos2::new(rect.left() + p[0] as f32, rect.top() + p[1] as f32 + 16.0),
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
        let p = camera.to_pixels(*head, size);
        let dy = if overlaid {
            14.0 + 18.0 * k as f32
        } else {
            14.0
        };
        painter.text(
            Pos2::new(rect.left() + p[0] as f32, rect.top() + p[1] as f32 - dy),
            egui::Align2::CENTER_BOTTOM,
            label,
            egui::FontId::proportional(15.0),
            rgba(*color),
        );
    }
    // legend and HUD
    let mut y = rect.top() + 8.0;
    for (label, color) in [
        ("leg A", palette.legs[0]),
        ("leg B", palette.legs[1]),
        ("desired swing path (dashed)", palette.desired_path),
        ("actual swing path", palette.actual_path),
    ] {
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
        painter.text(
            rect.center_top() + egui::vec2(0.0, 40.0),
            egui::Align2::CENTER_TOP,
            w,
            egui::FontId::proportional(17.0),
            Color32::from_rgb(240, 80, 80),
        );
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
