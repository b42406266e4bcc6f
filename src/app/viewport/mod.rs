//! The central viewport: the GPU stick figure through an egui-wgpu paint callback,
//! mouse-wheel zoom about the pointer, drag to pan (the [`ViewControl`] camera),
//! distance labels and a legend painted by egui.

pub(super) mod input;
pub(super) mod room;
pub(super) mod ruler;
pub(super) mod text;

use eframe::egui_wgpu::{self, wgpu};
use egui::{Color32, Pos2, Rect, Ui};
use glam::DVec2;

use crate::render::pipeline::StickRenderer;
use crate::render::{FigureInput, Palette, Scene, ViewControl, build_scene};

use crate::app::panels::UiSettings;
use crate::app::viewport::input::{COMPACT_HUD_BELOW, HUD_COMPACT_CHARS, HUD_LONG_CHARS};
use crate::app::viewport::ruler::RulerLayout;
use crate::app::viewport::text::{TextLayer, TextRole};

mod labels;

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
) -> Drawn {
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
    // Ctrl+drag pushes the hip instead of panning
    if !ui.input(|i| i.modifiers.command) {
        steer(ui, &response, rect, view, lanes_m);
    }
    let thickness = if settings.presenter {
        crate::app::panels::PRESENTER_LINES
    } else {
        1.0
    };
    let reach = room::line_reach(thickness);
    let painter = ui.painter_at(rect);
    let text = rgba(palette.ground);
    let hud_font = egui::FontId::monospace(13.0);
    let hud: Vec<_> = hud
        .iter()
        .map(|l| painter.layout_no_wrap(l.clone(), hud_font.clone(), text))
        .collect();
    let legend: Vec<_> = room::legend_rows(settings, input, &palette, rect.width())
        .into_iter()
        .map(|(label, color)| {
            let g =
                painter.layout_no_wrap(label.to_string(), egui::FontId::proportional(13.0), text);
            (g, color)
        })
        .collect();
    if settings.follow {
        let template = painter
            .layout_no_wrap("0".repeat(hud_chars(rect.width())), hud_font.clone(), text)
            .size()
            .x;
        let corners = corners(rect, &hud, template, &legend);
        follow(view, input, rect, lanes_m, reach, corners);
    }
    let camera = view.camera(size, lanes_m);
    let mut scene = build_scene(input, &settings.overlays, camera, size, &palette);
    scene.thicken(thickness);
    // world -> screen points
    let to_screen = camera.world_to_pixels(size);
    let screen = |p: [f64; 2]| {
        let q = to_screen.transform_point2(p.into());
        Pos2::new(rect.left() + q.x as f32, rect.top() + q.y as f32)
    };
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback {
            scene,
            size_points: [rect.width(), rect.height()],
        },
    ));
    let at = Placing {
        rect,
        screen: &screen,
        painter: &painter,
        text,
    };
    // every text of the viewport goes through one layout (viewport_text), kept off
    // the ground lines and their ticks (7 points under them) and the corner texts off
    // the bipeds' links
    let mut layer = TextLayer::default();
    let links = figure_links(&mut layer, &at, input, reach);
    let ruler = labels::add_rulers(&mut layer, &at, input, camera, size);
    labels::add_run_labels(&mut layer, &at, input, labels);
    if settings.overlays.joint_angles {
        labels::add_angle_labels(&mut layer, &at, input, camera, rgba(palette.angle));
    }
    let corners_bottom = labels::add_corner_texts(&mut layer, &at, legend, hud);
    if let Some(w) = warning {
        let ground_y = screen([0.0, 0.0]).y;
        let (galley, top_left) = failure_place(ui, w, rect, &links, corners_bottom, ground_y);
        layer.add_backed(
            TextRole::Failure,
            top_left,
            galley,
            Color32::from_rgb(240, 80, 80),
            rgba(palette.background).gamma_multiply(0.9),
            8.0,
        );
    }
    labels::add_hint(&mut layer, &at, input, ruler.hint_below);
    layer.paint(&painter, rect);
    let to_world_map = camera.pixels_to_world(size);
    let to_world = |p: Pos2| {
        let w = to_world_map.transform_point2(DVec2::new(
            f64::from(p.x - rect.left()),
            f64::from(p.y - rect.top()),
        ));
        [w.x, w.y]
    };
    let push = push_gesture(ui, &response, &at, input, &to_world);
    Drawn { rect, links, push }
}

/// What the viewport's texts are placed with: its rect, the world-to-screen map, the
/// painter that lays them out, and the text colour.
pub(super) struct Placing<'a> {
    /// The viewport.
    pub rect: Rect,
    /// World (m) to screen (points).
    pub screen: &'a dyn Fn([f64; 2]) -> Pos2,
    /// The viewport's painter.
    pub painter: &'a egui::Painter,
    /// The text colour (the ground's).
    pub text: Color32,
}

impl Placing<'_> {
    /// `s` laid out on one line in `font` and `color`.
    pub fn galley(
        &self,
        s: String,
        font: egui::FontId,
        color: Color32,
    ) -> std::sync::Arc<egui::Galley> {
        self.painter.layout_no_wrap(s, font, color)
    }
}

/// Zoom with the wheel about the pointer, pan with a drag, reset on a double click.
fn steer(ui: &Ui, response: &egui::Response, rect: Rect, view: &mut ViewControl, lanes_m: f64) {
    let size = DVec2::new(rect.width() as f64, rect.height() as f64);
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
}

/// The HUD's room in characters: that of its longest lines, so that the figure keeps
/// still while lines come and go.
fn hud_chars(width: f32) -> usize {
    if width < COMPACT_HUD_BELOW {
        HUD_COMPACT_CHARS
    } else {
        HUD_LONG_CHARS
    }
}

/// The HUD's and the legend's corners, which the figure clears: the HUD at least
/// `template` wide.
fn corners(
    rect: Rect,
    hud: &[std::sync::Arc<egui::Galley>],
    template: f32,
    legend: &[(std::sync::Arc<egui::Galley>, [f32; 4])],
) -> (Option<room::Corner>, Option<room::Corner>) {
    let hud_width = hud.iter().map(|g| g.size().x).fold(template, f32::max);
    let hud_corner = (!hud.is_empty()).then(|| room::Corner {
        inner_x: rect.width() - room::HUD_RIGHT_PT - hud_width,
        bottom_y: room::CORNER_TOP_PT + room::HUD_LINE_PT * room::HUD_MAX_LINES as f32,
    });
    let legend_corner = (!legend.is_empty()).then(|| room::Corner {
        inner_x: room::LEGEND_TEXT_PT + legend.iter().map(|(g, _)| g.size().x).fold(0.0, f32::max),
        bottom_y: room::CORNER_TOP_PT + room::LEGEND_ROW_PT * legend.len() as f32,
    });
    (hud_corner, legend_corner)
}

/// The camera on the hip, where the figure clears the HUD and the legend
/// ([`room::hip_x`]).
fn follow(
    view: &mut ViewControl,
    input: &FigureInput,
    rect: Rect,
    lanes_m: f64,
    reach: f32,
    corners: (Option<room::Corner>, Option<room::Corner>),
) {
    view.look_x_m = input.actual.map(|a| a.pose.hip[0]).unwrap_or(0.0);
    if let Some(a) = &input.actual {
        let size = DVec2::new(rect.width() as f64, rect.height() as f64);
        let cam = view.camera(size, lanes_m);
        let hip_y = cam.to_pixels(a.pose.hip, size).y as f32;
        let scale = cam.scale_px_per_m as f32;
        let (hud_corner, legend_corner) = corners;
        let x = room::hip_x(rect.width(), hip_y, scale, reach, hud_corner, legend_corner);
        view.look_x_m += f64::from(0.5 * rect.width() - x) / cam.scale_px_per_m;
    }
}

/// The bipeds' links on the screen (the main one's first), which the corner texts keep
/// off, given to `layer`.
fn figure_links(
    layer: &mut TextLayer,
    at: &Placing<'_>,
    input: &FigureInput,
    reach: f32,
) -> Vec<room::Link> {
    let mut links = Vec::new();
    if let Some(a) = &input.actual {
        links.extend(room::links(&a.pose, at.screen, reach));
    }
    for c in &input.companions {
        links.extend(room::links(&c.placed().pose, at.screen, reach));
    }
    for l in &links {
        layer.keep_off_figure(*l);
    }
    links
}

/// The failure message's galley and top-left corner, clear of the biped (issue 36,
/// usability 4: across the viewport's top, its backing hid the legend and the torso):
/// at the left under the legend, else at the right under the HUD, where either leaves
/// it 220 points or more beside the biped and room above the ground; else at the left
/// from the top, over the legend (whose rows give way) but not the biped; else, in a
/// viewport too narrow for that, across its width under its top, as before.
fn failure_place(
    ui: &Ui,
    text: &str,
    rect: Rect,
    links: &[room::Link],
    corners_bottom: (f32, f32),
    ground_y: f32,
) -> (std::sync::Arc<egui::Galley>, Pos2) {
    let red = Color32::from_rgb(240, 80, 80);
    let font = egui::FontId::proportional(16.0);
    let layout = |width: f32| {
        ui.painter()
            .layout(text.to_string(), font.clone(), red, width)
    };
    // the main biped's links come first, five of them
    let main = || links.iter().take(5);
    let figure_left = main()
        .map(|l| l.a.x.min(l.b.x) - l.reach)
        .fold(rect.right(), f32::min);
    let figure_right = main()
        .map(|l| l.a.x.max(l.b.x) + l.reach)
        .fold(rect.left(), f32::max);
    let (legend_bottom, hud_bottom) = corners_bottom;
    let left_width = figure_left - rect.left() - 40.0;
    let right_width = rect.right() - figure_right - 40.0;
    let fits = |galley: &egui::Galley, top: f32| top + galley.size().y + 8.0 <= ground_y - 12.0;
    let candidates = [
        (left_width, rect.left() + 16.0, legend_bottom + 16.0, false),
        (right_width, figure_right + 24.0, hud_bottom + 16.0, true),
        (left_width, rect.left() + 16.0, rect.top() + 16.0, false),
    ];
    for (width, x, top, right) in candidates {
        if width < 220.0 {
            continue;
        }
        let galley = layout(width);
        if fits(&galley, top) {
            let x = if right {
                rect.right() - 16.0 - galley.size().x
            } else {
                x
            };
            return (galley, Pos2::new(x, top));
        }
    }
    // wrapped to the viewport's width, on a backing panel so it stays readable over
    // the figure and the legend
    let galley = layout((rect.width() - 40.0).max(120.0));
    let top_left = egui::pos2(rect.center().x - galley.size().x / 2.0, rect.top() + 40.0);
    (galley, top_left)
}

/// What [`viewport_ui`] drew, and where.
pub struct Drawn {
    /// The viewport.
    pub rect: Rect,
    /// The bipeds' links on the screen, which the corner texts keep off.
    pub links: Vec<room::Link>,
    /// A push the user gave the hip this frame (Ctrl+drag released), N·s.
    pub push: Option<[f64; 2]>,
}

/// N·s of push per metre of Ctrl+drag, from the hip to the pointer: a quarter metre
/// gives 15 N·s, which Case 1's law catches.
pub const PUSH_NS_PER_M: f64 = 60.0;

/// The impulse of a Ctrl+drag from the hip to `pointer` (world, m): along the drag,
/// [`PUSH_NS_PER_M`] a metre, at most the simulation's [`crate::sim::MAX_PUSH_NS`].
pub fn push_impulse(hip: [f64; 2], pointer: [f64; 2]) -> [f64; 2] {
    let d = [pointer[0] - hip[0], pointer[1] - hip[1]];
    let size = PUSH_NS_PER_M * d[0].hypot(d[1]);
    let scale = if size > crate::sim::MAX_PUSH_NS {
        crate::sim::MAX_PUSH_NS / size
    } else {
        1.0
    };
    [PUSH_NS_PER_M * d[0] * scale, PUSH_NS_PER_M * d[1] * scale]
}

/// The Ctrl+drag push: while it lasts, an arrow from the main biped's hip to the
/// pointer with the impulse it will give; when released, that impulse.
fn push_gesture(
    ui: &Ui,
    response: &egui::Response,
    at: &Placing<'_>,
    input: &FigureInput,
    to_world: &dyn Fn(Pos2) -> [f64; 2],
) -> Option<[f64; 2]> {
    let ctrl = ui.input(|i| i.modifiers.command);
    let hip = input.actual.as_ref()?.pose.hip;
    let pointer = response
        .interact_pointer_pos()
        .or_else(|| ui.input(|i| i.pointer.latest_pos()))?;
    if !ctrl || !(response.dragged() || response.drag_stopped()) {
        return None;
    }
    let impulse = push_impulse(hip, to_world(pointer));
    let from = (at.screen)(hip);
    let color = Color32::from_rgb(250, 170, 40);
    at.painter
        .arrow(from, pointer - from, egui::Stroke::new(3.0, color));
    at.painter.text(
        pointer + egui::vec2(8.0, -8.0),
        egui::Align2::LEFT_BOTTOM,
        format!("push {:.1} N·s", impulse[0].hypot(impulse[1])),
        egui::FontId::proportional(14.0),
        color,
    );
    response.drag_stopped().then_some(impulse)
}

#[cfg(test)]
mod push_tests {
    use super::*;

    /// A drag gives PUSH_NS_PER_M a metre along it, clamped to the simulation's most.
    #[test]
    fn a_drag_gives_its_length_in_newton_seconds_up_to_the_most() {
        let p = push_impulse([1.0, 0.8], [1.25, 0.8]);
        assert!((p[0] - 15.0).abs() < 1e-12 && p[1] == 0.0, "{p:?}");
        let p = push_impulse([0.0, 1.0], [-0.1, 0.9]);
        assert!(
            (p[0] + 6.0).abs() < 1e-12 && (p[1] + 6.0).abs() < 1e-12,
            "{p:?}"
        );
        let far = push_impulse([0.0, 0.0], [30.0, 40.0]);
        assert!(
            (far[0].hypot(far[1]) - crate::sim::MAX_PUSH_NS).abs() < 1e-9,
            "{far:?}"
        );
        assert!(
            (far[1] / far[0] - 4.0 / 3.0).abs() < 1e-12,
            "along the drag: {far:?}"
        );
    }
}
