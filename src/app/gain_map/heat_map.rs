//! The heat map: viridis cells, failed ones grey with a cross, tick labels and a
//! colour bar.

use egui::{Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};

use crate::app::number_text::short;
use crate::sweep::Sweep;

use super::job::CellView;

fn viridis(t: f64) -> Color32 {
    let c = colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0));
    Color32::from_rgb(c.r, c.g, c.b)
}

const FAILED: Color32 = Color32::from_rgb(175, 175, 175);
const CROSS: Color32 = Color32::from_rgb(90, 90, 90);

/// Draws the map; returns the clicked cell and the hovered one.
pub(super) fn heat_map(
    ui: &mut egui::Ui,
    s: &Sweep,
    views: &[CellView],
    metric: &str,
    selected: Option<usize>,
) -> (Option<usize>, Option<usize>) {
    let (nx, ny) = s.shape();
    // a fixed size: the window follows its contents
    let width = 660.0;
    let height = if ny > 1 { 380.0 } else { 170.0 };
    let (rect, response) = ui.allocate_exact_size(Vec2::new(width, height), Sense::click());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, "Gain map"));
    let painter = ui.painter_at(rect);
    let text = ui.visuals().text_color();
    let font = FontId::proportional(13.0);
    let plot = Rect::from_min_max(
        Pos2::new(rect.left() + 64.0, rect.top() + 22.0),
        Pos2::new(rect.right() - 110.0, rect.bottom() - 44.0),
    );
    let (cw, ch) = (plot.width() / nx as f32, plot.height() / ny as f32);
    let cell_rect = |cell: usize| {
        let (ix, iy) = (cell % nx, cell / nx);
        Rect::from_min_size(
            Pos2::new(
                plot.left() + ix as f32 * cw,
                plot.bottom() - (iy + 1) as f32 * ch,
            ),
            Vec2::new(cw, ch),
        )
    };
    let (lo, hi) = crate::report::sweep_map::span(views.iter().filter_map(|v| match v {
        CellView::Value(v) => Some(*v),
        _ => None,
    }));
    let font_small = FontId::proportional(12.0);
    let show_numbers = cw >= 44.0 && ch >= 16.0;
    // the filled cells in one mesh without feathering (they are axis-aligned): a
    // 32 x 32 map of separate anti-aliased rectangles made the window's frames 2.4
    // times the idle ones under a software rasterizer (issue 23)
    let mut cells = egui::Mesh::default();
    for (cell, v) in views.iter().enumerate() {
        let r = cell_rect(cell).shrink(0.5);
        match v {
            CellView::Pending => {}
            CellView::Failed(_) => cells.add_colored_rect(r, FAILED),
            CellView::Value(v) => cells.add_colored_rect(r, viridis((v - lo) / (hi - lo))),
        }
    }
    painter.add(egui::Shape::mesh(cells));
    // then what lies on the cells
    for (cell, v) in views.iter().enumerate() {
        let r = cell_rect(cell).shrink(0.5);
        match v {
            CellView::Pending => {
                painter.rect_stroke(
                    r,
                    0.0,
                    Stroke::new(1.0, Color32::from_gray(110)),
                    egui::StrokeKind::Inside,
                );
            }
            CellView::Failed(_) => {
                let m = r.shrink(r.width().min(r.height()) * 0.25);
                let st = Stroke::new(1.5, CROSS);
                painter.line_segment([m.left_top(), m.right_bottom()], st);
                painter.line_segment([m.right_top(), m.left_bottom()], st);
            }
            CellView::Value(v) => {
                let t = (v - lo) / (hi - lo);
                if show_numbers {
                    let ink = if t > 0.6 {
                        Color32::BLACK
                    } else {
                        Color32::WHITE
                    };
                    painter.text(
                        r.center(),
                        egui::Align2::CENTER_CENTER,
                        short(*v),
                        font_small.clone(),
                        ink,
                    );
                }
            }
        }
    }
    if let Some(c) = selected.filter(|&c| c < views.len()) {
        painter.rect_stroke(
            cell_rect(c),
            0.0,
            Stroke::new(2.5, Color32::from_rgb(255, 80, 60)),
            egui::StrokeKind::Inside,
        );
    }
    // tick labels: every k-th point, so that they do not overlap
    let every = |cell_px: f32, label_px: f32| ((label_px / cell_px).ceil() as usize).max(1);
    let x = s.x();
    let kx = every(cw, 52.0);
    for ix in (0..nx).step_by(kx) {
        let cx = plot.left() + (ix as f32 + 0.5) * cw;
        painter.text(
            Pos2::new(cx, plot.bottom() + 4.0),
            egui::Align2::CENTER_TOP,
            short(x.value(ix)),
            font.clone(),
            text,
        );
    }
    painter.text(
        Pos2::new(plot.center().x, rect.bottom() - 4.0),
        egui::Align2::CENTER_BOTTOM,
        &x.key,
        font.clone(),
        text,
    );
    if let Some(y) = s.y() {
        let ky = every(ch, 18.0);
        for iy in (0..ny).step_by(ky) {
            let cy = plot.bottom() - (iy as f32 + 0.5) * ch;
            painter.text(
                Pos2::new(plot.left() - 6.0, cy),
                egui::Align2::RIGHT_CENTER,
                short(y.value(iy)),
                font.clone(),
                text,
            );
        }
        painter.text(
            Pos2::new(plot.left(), rect.top() + 2.0),
            egui::Align2::LEFT_TOP,
            format!("{} (up)", y.key),
            font.clone(),
            text,
        );
    }
    // the colour bar, angles in degrees
    let shown = crate::app::metric_text::metric_shown(metric);
    let bar = Rect::from_min_max(
        Pos2::new(plot.right() + 18.0, plot.top()),
        Pos2::new(plot.right() + 34.0, plot.bottom()),
    );
    let n = 48;
    for i in 0..n {
        let t0 = i as f32 / n as f32;
        let t1 = (i + 1) as f32 / n as f32;
        painter.rect_filled(
            Rect::from_min_max(
                Pos2::new(bar.left(), bar.bottom() - t1 * bar.height()),
                Pos2::new(bar.right(), bar.bottom() - t0 * bar.height() + 0.5),
            ),
            0.0,
            viridis(((t0 + t1) / 2.0) as f64),
        );
    }
    for (t, v) in [(0.0, lo), (0.5, (lo + hi) / 2.0), (1.0, hi)] {
        painter.text(
            Pos2::new(bar.right() + 4.0, bar.bottom() - t * bar.height()),
            egui::Align2::LEFT_CENTER,
            short(v * shown.scale),
            font.clone(),
            text,
        );
    }
    painter.text(
        Pos2::new(bar.center().x, rect.top() + 2.0),
        egui::Align2::CENTER_TOP,
        crate::app::metric_text::metric_header(metric),
        font,
        text,
    );
    let at = |p: Pos2| {
        plot.contains(p).then(|| {
            let ix = (((p.x - plot.left()) / cw) as usize).min(nx - 1);
            let iy = (((plot.bottom() - p.y) / ch) as usize).min(ny - 1);
            iy * nx + ix
        })
    };
    let hovered = response.hover_pos().and_then(at);
    let clicked = if response.clicked() {
        response.interact_pointer_pos().and_then(at)
    } else {
        None
    };
    (clicked, hovered)
}
