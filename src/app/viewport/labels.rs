//! The viewport's texts, each kind added to the one layout ([`TextLayer`]) by its own
//! function: the grounds' distance labels, the runs' names, the joint angles' values,
//! the legend and the HUD, and the hint.

use egui::{Color32, Pos2, Rect};
use glam::DVec2;

use super::Placing;
use super::room;
use crate::app::viewport::ruler::RulerLayout;
use crate::app::viewport::text::{TextLayer, TextRole, angle_label_places, run_label_centers};
use crate::render::{Camera, FigureInput};

/// The main ground's and each lane's, top to bottom: each ground's height (m) and its
/// lane's follow (m).
fn grounds(input: &FigureInput) -> Vec<(f64, f64)> {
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
    grounds_m
}

/// Every ground its distance labels (issue 36, usability 3: a lane's had none), every
/// 0.5, 1, 2 or 5 m as their width needs, as close to it as a short viewport needs
/// (1024x640 leaves 22 points under the ground), each in the room down to the next
/// ground or the viewport's bottom, and none cut; no text over a ground line or its
/// ticks. Returns the main ground's layout.
pub(in crate::app) fn add_rulers(
    layer: &mut TextLayer,
    at: &Placing<'_>,
    input: &FigureInput,
    camera: Camera,
    size: DVec2,
) -> RulerLayout {
    let (rect, screen, text) = (at.rect, at.screen, at.text);
    let ruler = RulerLayout::for_room(rect.bottom() - screen([0.0, 0.0]).y);
    let grounds_m = grounds(input);
    for &(g, _) in &grounds_m {
        let ground_y = screen([0.0, g]).y;
        layer.reserve(Rect::from_min_max(
            Pos2::new(rect.left(), ground_y - 1.5),
            Pos2::new(rect.right(), ground_y + 7.0),
        ));
    }
    let (left, right) = camera.visible_x_m(size);
    let label_font = egui::FontId::proportional(RulerLayout::LABEL_SIZE);
    let widest = format!("-{:.1} m", left.abs().max(right.abs()).ceil());
    let widest = at.galley(widest, label_font.clone(), text).size().x;
    let step = RulerLayout::step_m(camera.scale_px_per_m, widest);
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
            let p = screen([x + shift, g]);
            if p.x - 20.0 >= rect.left() && p.x + 20.0 <= rect.right() {
                layer.add(
                    TextRole::Ruler,
                    p + egui::vec2(0.0, layout.label_dy),
                    egui::Align2::CENTER_TOP,
                    at.galley(format!("{x:.1} m"), label_font.clone(), text),
                    text,
                );
            }
            x += step;
        }
    }
    ruler
}

/// The compared runs' names by their bipeds (main first): overlaid, they stack down
/// left of the heads, clear of the HUD at the right (stacked above, the second and
/// third left the viewport's top on a window 800 pixels high); in lanes each is above
/// its own; each takes the first place clear of the others and of the links.
pub(in crate::app) fn add_run_labels(
    layer: &mut TextLayer,
    at: &Placing<'_>,
    input: &FigureInput,
    labels: &[(String, [f32; 4])],
) {
    let heads: Vec<[f64; 2]> = input
        .actual
        .iter()
        .map(|a| a.pose.head)
        .chain(input.companions.iter().map(|c| c.placed().pose.head))
        .collect();
    let overlaid = input.companions.iter().all(|c| c.lane_offset_m == 0.0);
    for (k, ((label, color), head)) in labels.iter().zip(&heads).enumerate() {
        let color = super::rgba(*color);
        let name = at.galley(label.clone(), egui::FontId::proportional(15.0), color);
        let centers = run_label_centers((at.screen)(*head), name.size(), k, overlaid);
        let align = egui::Align2::CENTER_CENTER;
        layer.add_first_clear(TextRole::RunLabel, &centers, align, name, color);
    }
}

/// The joint angles' values beside their arcs, each at the first place around its
/// joint clear of the links and of the other texts.
pub(in crate::app) fn add_angle_labels(
    layer: &mut TextLayer,
    at: &Placing<'_>,
    input: &FigureInput,
    camera: Camera,
    color: Color32,
) {
    let Some(a) = &input.actual else {
        return;
    };
    let px = 1.0 / camera.scale_px_per_m;
    for (i, arc) in crate::render::joints::joint_arcs(a).iter().enumerate() {
        let mid = arc.from_rad + 0.5 * arc.sweep_rad;
        let anchors: Vec<Pos2> = angle_label_places(mid)
            .into_iter()
            .map(|(beyond_px, dir)| {
                let r = (arc.radius_px + f64::from(beyond_px)) * px;
                (at.screen)([arc.center[0] + r * dir.sin(), arc.center[1] + r * dir.cos()])
            })
            .collect();
        let value = format!("q{i} {:+.1}°", arc.sweep_rad.to_degrees());
        let galley = at.galley(value, egui::FontId::proportional(12.0), color);
        layer.add_first_clear(
            TextRole::AngleLabel,
            &anchors,
            egui::Align2::CENTER_CENTER,
            galley,
            color,
        );
    }
}

/// The legend's rows at the top left and the HUD's lines at the top right. Returns
/// where each ends (the legend's bottom, the HUD's), points.
pub(in crate::app) fn add_corner_texts(
    layer: &mut TextLayer,
    at: &Placing<'_>,
    legend: Vec<(std::sync::Arc<egui::Galley>, [f32; 4])>,
    hud: Vec<std::sync::Arc<egui::Galley>>,
) -> (f32, f32) {
    let rect = at.rect;
    let top = rect.top() + room::CORNER_TOP_PT;
    let legend_bottom = top + room::LEGEND_ROW_PT * legend.len() as f32;
    let hud_bottom = top + room::HUD_LINE_PT * hud.len() as f32;
    let mut y = top;
    for (label, color) in legend {
        layer.add_with_dot(
            TextRole::Legend,
            Pos2::new(rect.left() + room::LEGEND_TEXT_PT, y),
            label,
            at.text,
            (
                Pos2::new(rect.left() + 14.0, y + 7.0),
                5.0,
                super::rgba(color),
            ),
        );
        y += room::LEGEND_ROW_PT;
    }
    let mut y = top;
    for line in hud {
        layer.add(
            TextRole::Hud,
            Pos2::new(rect.right() - room::HUD_RIGHT_PT, y),
            egui::Align2::RIGHT_TOP,
            line,
            at.text,
        );
        y += room::HUD_LINE_PT;
    }
    (legend_bottom, hud_bottom)
}

/// The hint at the bottom, under the labels (`below`: the ruler leaves it room); where
/// they leave no room, just above the ground at the left, if it stays clear of the
/// biped (within 0.7 m of its hip), else not at all.
pub(in crate::app) fn add_hint(
    layer: &mut TextLayer,
    at: &Placing<'_>,
    input: &FigureInput,
    below: bool,
) {
    let (rect, screen) = (at.rect, at.screen);
    let color = at.text.gamma_multiply(0.7);
    let hint = at.galley(
        "wheel: zoom · drag: pan · Ctrl+drag: push the hip · double-click: reset view".to_string(),
        egui::FontId::proportional(RulerLayout::HINT_SIZE),
        color,
    );
    let hint_at = if below {
        Some(rect.left_bottom() + egui::vec2(8.0, -6.0))
    } else {
        let biped_left = input
            .actual
            .map(|a| screen([a.pose.hip[0] - 0.7, 0.0]).x)
            .unwrap_or(rect.right());
        (rect.left() + 8.0 + hint.size().x + 8.0 <= biped_left)
            .then(|| Pos2::new(rect.left() + 8.0, screen([0.0, 0.0]).y - 4.0))
    };
    if let Some(p) = hint_at {
        layer.add(TextRole::Hint, p, egui::Align2::LEFT_BOTTOM, hint, color);
    }
}
