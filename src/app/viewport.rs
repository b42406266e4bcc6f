//! The central viewport: the GPU stick figure through an egui-wgpu paint callback,
//! mouse-wheel zoom about the pointer, drag to pan (the [`ViewControl`] camera),
//! distance labels and a legend painted by egui.

use eframe::egui_wgpu::{self, wgpu};
use egui::{Color32, Pos2, Rect, Ui};
use glam::DVec2;

use crate::render::pipeline::StickRenderer;
use crate::render::{FigureInput, Palette, Scene, ViewControl, build_scene};

use super::panels::UiSettings;
use super::view_input::{COMPACT_HUD_BELOW, HUD_COMPACT_CHARS, HUD_LONG_CHARS};
use super::viewport_room as room;
use super::viewport_ruler::RulerLayout;
use super::viewport_text::{TextLayer, TextRole, angle_label_places, run_label_centers};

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
#[expect(
    clippy::too_many_lines,
    reason = "one screen's layout in order; to split into its parts (issue 35.4)"
)]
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
    let thickness = if settings.presenter {
        super::panels::PRESENTER_LINES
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
        view.look_x_m = input.actual.map(|a| a.pose.hip[0]).unwrap_or(0.0);
        if let Some(a) = &input.actual {
            // the hip where the figure clears the HUD and the legend (viewport_room);
            // the HUD's room is that of its longest lines, so the figure keeps still
            // while lines come and go
            let cam = view.camera(size, lanes_m);
            let chars = if rect.width() < COMPACT_HUD_BELOW {
                HUD_COMPACT_CHARS
            } else {
                HUD_LONG_CHARS
            };
            let template = painter
                .layout_no_wrap("0".repeat(chars), hud_font.clone(), text)
                .size()
                .x;
            let hud_width = hud.iter().map(|g| g.size().x).fold(template, f32::max);
            let hud_corner = (!hud.is_empty()).then(|| room::Corner {
                inner_x: rect.width() - room::HUD_RIGHT_PT - hud_width,
                bottom_y: room::CORNER_TOP_PT + room::HUD_LINE_PT * room::HUD_MAX_LINES as f32,
            });
            let legend_corner = (!legend.is_empty()).then(|| room::Corner {
                inner_x: room::LEGEND_TEXT_PT
                    + legend.iter().map(|(g, _)| g.size().x).fold(0.0, f32::max),
                bottom_y: room::CORNER_TOP_PT + room::LEGEND_ROW_PT * legend.len() as f32,
            });
            let hip_y = cam.to_pixels(a.pose.hip, size).y as f32;
            let scale = cam.scale_px_per_m as f32;
            let x = room::hip_x(rect.width(), hip_y, scale, reach, hud_corner, legend_corner);
            view.look_x_m += f64::from(0.5 * rect.width() - x) / cam.scale_px_per_m;
        }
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
    // distance labels under the ground, every 0.5, 1, 2 or 5 m as their width needs,
    // as close to it as a short viewport needs (1024x640 leaves 22 points under the
    // ground), never cut
    let ruler = RulerLayout::for_room(rect.bottom() - screen([0.0, 0.0]).y);
    // every text of the viewport goes through one layout (viewport_text), kept off
    // the ground line and its ticks (7 points under it)
    let mut layer = TextLayer::default();
    // the main ground and each lane's, top to bottom: its height and its follow's shift
    let mut grounds_m: Vec<(f64, f64)> = std::iter::once((0.0, 0.0))
        .chain(
            input
                .companions
                .iter()
                .map(|c| (-c.lane_offset_m, c.lane_shift_m))
                .filter(|&(y, _)| y < 0.0),
        )
        .collect();
    grounds_m.sort_by(|a, b| b.0.total_cmp(&a.0));
    grounds_m.dedup_by(|a, b| a.0 == b.0);
    for &(g, _) in &grounds_m {
        let ground_y = screen([0.0, g]).y;
        layer.reserve(Rect::from_min_max(
            Pos2::new(rect.left(), ground_y - 1.5),
            Pos2::new(rect.right(), ground_y + 7.0),
        ));
    }
    // and the corner texts off the bipeds' links
    let mut links = Vec::new();
    if let Some(a) = &input.actual {
        links.extend(room::links(&a.pose, screen, reach));
    }
    for c in &input.companions {
        links.extend(room::links(&c.placed().pose, screen, reach));
    }
    for l in &links {
        layer.keep_off_figure(*l);
    }
    let galley =
        |s: String, font: egui::FontId, color: Color32| painter.layout_no_wrap(s, font, color);
    let (left, right) = camera.visible_x_m(size);
    let label_font = egui::FontId::proportional(RulerLayout::LABEL_SIZE);
    let widest = format!("-{:.1} m", left.abs().max(right.abs()).ceil());
    let widest = galley(widest, label_font.clone(), text).size().x;
    let step = RulerLayout::step_m(camera.scale_px_per_m, widest);
    // every ground its distance labels (issue 36, usability 3: a lane's had none),
    // each in the room down to the next ground or the viewport's bottom
    for (k, &(g, shift)) in grounds_m.iter().enumerate() {
        let ground_y = screen([0.0, g]).y;
        let below = grounds_m
            .get(k + 1)
            .map_or(rect.bottom(), |&(next, _)| screen([0.0, next]).y);
        let layout = if k == 0 {
            ruler
        } else {
            RulerLayout::for_room(below - ground_y)
        };
        let (left, right) = (left - shift, right - shift);
        let mut x = (left / step).floor() * step;
        while layout.labels && x <= right && (right - left) / step < 200.0 {
            // a label that the viewport's edge would cut is left out
            let at = screen([x + shift, g]);
            if at.x - 20.0 < rect.left() || at.x + 20.0 > rect.right() {
                x += step;
                continue;
            }
            layer.add(
                TextRole::Ruler,
                at + egui::vec2(0.0, layout.label_dy),
                egui::Align2::CENTER_TOP,
                galley(format!("{x:.1} m"), label_font.clone(), text),
                text,
            );
            x += step;
        }
    }
    // labels of the compared bipeds, above their heads (main first)
    let heads: Vec<[f64; 2]> = input
        .actual
        .iter()
        .map(|a| a.pose.head)
        .chain(input.companions.iter().map(|c| c.placed().pose.head))
        .collect();
    let overlaid = input.companions.iter().all(|c| c.lane_offset_m == 0.0);
    for (k, ((label, color), head)) in labels.iter().zip(&heads).enumerate() {
        let name = galley(
            label.clone(),
            egui::FontId::proportional(15.0),
            rgba(*color),
        );
        // overlaid, the names stack down left of the heads, clear of the HUD at the
        // right (stacked above, the second and third left the viewport's top on a
        // window 800 pixels high); in lanes each is above its own; each takes the
        // first place clear of the others and of the links
        let centers = run_label_centers(screen(*head), name.size(), k, overlaid);
        let align = egui::Align2::CENTER_CENTER;
        layer.add_first_clear(TextRole::RunLabel, &centers, align, name, rgba(*color));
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
            let anchors: Vec<Pos2> = angle_label_places(mid)
                .into_iter()
                .map(|(beyond_px, dir)| {
                    let r = (arc.radius_px + f64::from(beyond_px)) * px;
                    screen([arc.center[0] + r * dir.sin(), arc.center[1] + r * dir.cos()])
                })
                .collect();
            layer.add_first_clear(
                TextRole::AngleLabel,
                &anchors,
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
    let legend_bottom =
        rect.top() + room::CORNER_TOP_PT + room::LEGEND_ROW_PT * legend.len() as f32;
    let mut y = rect.top() + room::CORNER_TOP_PT;
    for (label, color) in legend {
        layer.add_with_dot(
            TextRole::Legend,
            Pos2::new(rect.left() + room::LEGEND_TEXT_PT, y),
            label,
            text,
            (Pos2::new(rect.left() + 14.0, y + 7.0), 5.0, rgba(color)),
        );
        y += room::LEGEND_ROW_PT;
    }
    let mut y = rect.top() + room::CORNER_TOP_PT;
    let hud_lines = hud.len();
    for line in hud {
        layer.add(
            TextRole::Hud,
            Pos2::new(rect.right() - room::HUD_RIGHT_PT, y),
            egui::Align2::RIGHT_TOP,
            line,
            text,
        );
        y += room::HUD_LINE_PT;
    }
    if let Some(w) = warning {
        let ground_y = screen([0.0, 0.0]).y;
        let hud_bottom = rect.top() + room::CORNER_TOP_PT + room::HUD_LINE_PT * hud_lines as f32;
        let corners = (legend_bottom, hud_bottom);
        let (galley, top_left) = failure_place(ui, w, rect, &links, corners, ground_y);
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
    Drawn { rect, links }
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
}
