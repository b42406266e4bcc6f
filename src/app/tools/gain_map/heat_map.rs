//! The heat map: viridis cells, failed ones grey with a cross, tick labels and a
//! colour bar.

use egui::{Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};

use crate::app::style::number_text::short;
use crate::sweep::Sweep;

use super::job::CellView;

fn viridis(t: f64) -> Color32 {
    let c = colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0));
    Color32::from_rgb(c.r, c.g, c.b)
}

const FAILED: Color32 = Color32::from_rgb(175, 175, 175);
const CROSS: Color32 = Color32::from_rgb(90, 90, 90);
/// The grid between the cells, which outlines those not run yet.
const GRID: Color32 = Color32::from_gray(110);

/// The map's cells as a texture ([`heat_map`] draws it): kept between frames, and
/// sent again only when a cell changes.
#[derive(Default)]
pub struct CellImage {
    handle: Option<egui::TextureHandle>,
    texels: Vec<Color32>,
    size: [usize; 2],
}

impl CellImage {
    /// The texture of `size` = (columns, rows) cells, the row of the first y value
    /// first in `texels`: it is flipped here, so that the texture's top row is the
    /// map's top.
    fn texture(
        &mut self,
        ctx: &egui::Context,
        size: [usize; 2],
        texels: Vec<Color32>,
    ) -> egui::TextureId {
        let [nx, ny] = size;
        let flipped: Vec<Color32> = (0..ny)
            .rev()
            .flat_map(|iy| texels[iy * nx..(iy + 1) * nx].iter().copied())
            .collect();
        let changed = self.size != size || self.texels != flipped;
        let image = || egui::ColorImage::new(size, flipped.clone());
        match &mut self.handle {
            Some(h) if changed => h.set(image(), egui::TextureOptions::NEAREST),
            Some(_) => {}
            None => {
                self.handle =
                    Some(ctx.load_texture("gain map cells", image(), egui::TextureOptions::NEAREST))
            }
        }
        self.size = size;
        self.texels = flipped;
        self.handle
            .as_ref()
            .map_or(egui::TextureId::default(), |h| h.id())
    }
}

/// The lines between `shape.0` × `shape.1` cells of `plot` and around them, a point
/// wide, into `mesh`: 2 + nx + ny rectangles, not an outline per cell.
fn grid_lines(mesh: &mut egui::Mesh, plot: Rect, shape: (usize, usize), color: Color32) {
    let (nx, ny) = shape;
    let half = 0.5;
    for ix in 0..=nx {
        let x = plot.left() + plot.width() * ix as f32 / nx as f32;
        let line = Rect::from_min_max(
            Pos2::new(x - half, plot.top() - half),
            Pos2::new(x + half, plot.bottom() + half),
        );
        mesh.add_colored_rect(line, color);
    }
    for iy in 0..=ny {
        let y = plot.top() + plot.height() * iy as f32 / ny as f32;
        let line = Rect::from_min_max(
            Pos2::new(plot.left() - half, y - half),
            Pos2::new(plot.right() + half, y + half),
        );
        mesh.add_colored_rect(line, color);
    }
}

/// Where the map is: its widget's rect, the cells' rect, and the cells' shape and size.
struct MapFrame {
    rect: Rect,
    plot: Rect,
    shape: (usize, usize),
    cell: Vec2,
}

impl MapFrame {
    /// The map of `shape` cells in `rect`: the cells inside room for the tick labels
    /// (left and below) and the colour bar (right).
    fn new(rect: Rect, shape: (usize, usize)) -> Self {
        let plot = Rect::from_min_max(
            Pos2::new(rect.left() + 64.0, rect.top() + 22.0),
            Pos2::new(rect.right() - 110.0, rect.bottom() - 44.0),
        );
        let cell = Vec2::new(
            plot.width() / shape.0 as f32,
            plot.height() / shape.1 as f32,
        );
        Self {
            rect,
            plot,
            shape,
            cell,
        }
    }

    /// Cell `cell`'s rect (the first row at the bottom).
    fn cell_rect(&self, cell: usize) -> Rect {
        let nx = self.shape.0;
        let (ix, iy) = (cell % nx, cell / nx);
        Rect::from_min_size(
            Pos2::new(
                self.plot.left() + ix as f32 * self.cell.x,
                self.plot.bottom() - (iy + 1) as f32 * self.cell.y,
            ),
            self.cell,
        )
    }

    /// The cell under `p`, if any.
    fn cell_at(&self, p: Pos2) -> Option<usize> {
        let (nx, ny) = self.shape;
        self.plot.contains(p).then(|| {
            let ix = (((p.x - self.plot.left()) / self.cell.x) as usize).min(nx - 1);
            let iy = (((self.plot.bottom() - p.y) / self.cell.y) as usize).min(ny - 1);
            iy * nx + ix
        })
    }
}

/// Draws the map; returns the clicked cell and the hovered one.
pub(super) fn heat_map(
    ui: &mut egui::Ui,
    image: &mut CellImage,
    s: &Sweep,
    views: &[CellView],
    metric: &str,
    selected: Option<usize>,
) -> (Option<usize>, Option<usize>) {
    let (nx, ny) = s.shape();
    // as wide as the dock leaves it, 280 to 660 points
    let width = ui.available_width().clamp(280.0, 660.0);
    let height = if ny > 1 { 0.576 * width } else { 170.0 };
    let (rect, response) = ui.allocate_exact_size(Vec2::new(width, height), Sense::click());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, "Gain map"));
    let painter = ui.painter_at(rect);
    let frame = MapFrame::new(rect, (nx, ny));
    let span = crate::report::sweep_map::span(views.iter().filter_map(|v| match v {
        CellView::Value(v) => Some(*v),
        _ => None,
    }));
    // every number of the map in the unit it is shown in: the cells, the colour bar and
    // the hover line read the study's radians as degrees (issue 36.1: the cells printed
    // radians under a `Σ RMS e [°]` heading)
    let scale = crate::app::style::metric_text::metric_shown(metric).scale;
    paint_cells(ui.ctx(), &painter, image, &frame, views, span);
    paint_marks(&painter, &frame, views, span, scale, selected);
    let text = ui.visuals().text_color();
    paint_ticks(&painter, &frame, s, text);
    paint_colour_bar(&painter, &frame, span, scale, metric, text);
    let hovered = response.hover_pos().and_then(|p| frame.cell_at(p));
    let clicked = if response.clicked() {
        response
            .interact_pointer_pos()
            .and_then(|p| frame.cell_at(p))
    } else {
        None
    };
    (clicked, hovered)
}

/// The cells as one texture, a texel each, drawn magnified without filtering: two
/// triangles whatever the map's size. As 1,024 rectangles (even in one mesh) a finished
/// 32 x 32 map made its window's frames 1.6 times the window-less ones under a software
/// rasterizer, and as separate anti-aliased ones 2.4 times (issue 23). Cells not run
/// yet are transparent; the grid over the cells' edges (one mesh) outlines them, and
/// parts the run ones.
fn paint_cells(
    ctx: &egui::Context,
    painter: &egui::Painter,
    image: &mut CellImage,
    frame: &MapFrame,
    views: &[CellView],
    (lo, hi): (f64, f64),
) {
    let texels: Vec<Color32> = views
        .iter()
        .map(|v| match v {
            CellView::Pending => Color32::TRANSPARENT,
            CellView::Failed(_) => FAILED,
            CellView::Value(v) => viridis((v - lo) / (hi - lo)),
        })
        .collect();
    let (nx, ny) = frame.shape;
    let texture = image.texture(ctx, [nx, ny], texels);
    // the texture's first row is the map's top (the highest y)
    painter.image(
        texture,
        frame.plot,
        Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0)),
        Color32::WHITE,
    );
    let mut grid = egui::Mesh::default();
    grid_lines(&mut grid, frame.plot, frame.shape, GRID);
    painter.add(egui::Shape::mesh(grid));
}

/// What lies on the cells: a failed cell's cross, a cell's value (in the unit shown,
/// `scale` times the study's) where the cells are big enough to read, and the
/// selected cell's outline.
fn paint_marks(
    painter: &egui::Painter,
    frame: &MapFrame,
    views: &[CellView],
    (lo, hi): (f64, f64),
    scale: f64,
    selected: Option<usize>,
) {
    let font_small = FontId::proportional(12.0);
    let show_numbers = frame.cell.x >= 44.0 && frame.cell.y >= 16.0;
    for (cell, v) in views.iter().enumerate() {
        let r = frame.cell_rect(cell).shrink(0.5);
        match v {
            CellView::Pending => {}
            CellView::Failed(_) => {
                let m = r.shrink(r.width().min(r.height()) * 0.25);
                let st = Stroke::new(1.5, CROSS);
                painter.line_segment([m.left_top(), m.right_bottom()], st);
                painter.line_segment([m.right_top(), m.left_bottom()], st);
            }
            CellView::Value(v) if show_numbers => {
                let t = (v - lo) / (hi - lo);
                let ink = if t > 0.6 {
                    Color32::BLACK
                } else {
                    Color32::WHITE
                };
                painter.text(
                    r.center(),
                    egui::Align2::CENTER_CENTER,
                    short(*v * scale),
                    font_small.clone(),
                    ink,
                );
            }
            CellView::Value(_) => {}
        }
    }
    if let Some(c) = selected.filter(|&c| c < views.len()) {
        painter.rect_stroke(
            frame.cell_rect(c),
            0.0,
            Stroke::new(2.5, Color32::from_rgb(255, 80, 60)),
            egui::StrokeKind::Inside,
        );
    }
}

/// The axes' tick labels, every k-th point so that they do not overlap, and the keys.
fn paint_ticks(painter: &egui::Painter, frame: &MapFrame, s: &Sweep, text: Color32) {
    let font = FontId::proportional(13.0);
    let (plot, rect) = (frame.plot, frame.rect);
    let every = |cell_px: f32, label_px: f32| ((label_px / cell_px).ceil() as usize).max(1);
    let x = s.x();
    for ix in (0..frame.shape.0).step_by(every(frame.cell.x, 52.0)) {
        let cx = plot.left() + (ix as f32 + 0.5) * frame.cell.x;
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
        for iy in (0..frame.shape.1).step_by(every(frame.cell.y, 18.0)) {
            let cy = plot.bottom() - (iy as f32 + 0.5) * frame.cell.y;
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
            font,
            text,
        );
    }
}

/// The colour bar at the right, its three values in the unit shown, its heading the
/// metric's.
fn paint_colour_bar(
    painter: &egui::Painter,
    frame: &MapFrame,
    (lo, hi): (f64, f64),
    scale: f64,
    metric: &str,
    text: Color32,
) {
    let font = FontId::proportional(13.0);
    let plot = frame.plot;
    let bar = Rect::from_min_max(
        Pos2::new(plot.right() + 18.0, plot.top()),
        Pos2::new(plot.right() + 34.0, plot.bottom()),
    );
    let n = 48;
    let mut bands = egui::Mesh::default();
    for i in 0..n {
        let t0 = i as f32 / n as f32;
        let t1 = (i + 1) as f32 / n as f32;
        bands.add_colored_rect(
            Rect::from_min_max(
                Pos2::new(bar.left(), bar.bottom() - t1 * bar.height()),
                Pos2::new(bar.right(), bar.bottom() - t0 * bar.height() + 0.5),
            ),
            viridis(((t0 + t1) / 2.0) as f64),
        );
    }
    painter.add(egui::Shape::mesh(bands));
    for (t, v) in [(0.0, lo), (0.5, (lo + hi) / 2.0), (1.0, hi)] {
        painter.text(
            Pos2::new(bar.right() + 4.0, bar.bottom() - t * bar.height()),
            egui::Align2::LEFT_CENTER,
            short(v * scale),
            font.clone(),
            text,
        );
    }
    painter.text(
        Pos2::new(bar.center().x, frame.rect.top() + 2.0),
        egui::Align2::CENTER_TOP,
        crate::app::style::metric_text::metric_header(metric),
        font,
        text,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::tools::gain_map::MapSpec;
    use crate::sim::Config;

    #[test]
    fn the_grid_is_a_line_per_cell_edge_on_the_edges() {
        let plot = Rect::from_min_max(Pos2::new(10.0, 20.0), Pos2::new(330.0, 180.0));
        let mut mesh = egui::Mesh::default();
        grid_lines(&mut mesh, plot, (32, 16), GRID);
        // 33 vertical and 17 horizontal lines, four vertices each
        assert_eq!(mesh.vertices.len(), 4 * (33 + 17));
        let bounds = mesh.calc_bounds();
        assert!((bounds.left() - 9.5).abs() < 1e-4 && (bounds.right() - 330.5).abs() < 1e-4);
        assert!((bounds.top() - 19.5).abs() < 1e-4 && (bounds.bottom() - 180.5).abs() < 1e-4);
        // the second vertical line is on the first cell's right edge, a point wide
        let second = egui::Rect::from_points(
            &mesh.vertices[4..8]
                .iter()
                .map(|v| v.pos)
                .collect::<Vec<_>>(),
        );
        assert!((second.center().x - 20.0).abs() < 1e-4);
        assert!((second.width() - 1.0).abs() < 1e-4);
    }

    /// Painted shapes of a map of `n` × `n` cells not run yet.
    fn pending_map_shapes(n: usize) -> usize {
        let base = Config::default();
        let mut spec = MapSpec::new(&base);
        spec.use_y = true;
        (spec.x.n, spec.y.n) = (n, n);
        let sweep = spec.sweep(&base).unwrap();
        let views = vec![CellView::Pending; n * n];
        let ctx = egui::Context::default();
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            heat_map(ui, &mut CellImage::default(), &sweep, &views, "rms_e", None);
        });
        out.textures_delta.clear();
        out.shapes.len()
    }

    /// The map's cost does not grow with its cells while they wait: a 32 × 32 map
    /// painted an outline per cell, 1,024 shapes (issue 23).
    /// A cell's number and its hover line say the same value in the same unit: 0.00882
    /// rad of Σ RMS e is 0.505 ° in both (issue 36.1).
    #[test]
    fn a_cells_number_and_its_hover_are_one_unit() {
        let base = Config::default();
        let mut spec = MapSpec::new(&base);
        spec.use_y = false;
        spec.x.n = 3;
        let sweep = spec.sweep(&base).unwrap();
        let views = vec![
            CellView::Value(0.00882),
            CellView::Value(0.02),
            CellView::Value(0.05),
        ];
        let ctx = egui::Context::default();
        let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
            heat_map(ui, &mut CellImage::default(), &sweep, &views, "rms_e", None);
        });
        out.textures_delta.clear();
        let texts: Vec<String> = out
            .shapes
            .iter()
            .filter_map(|c| match &c.shape {
                egui::Shape::Text(t) => Some(t.galley.text().to_string()),
                _ => None,
            })
            .collect();
        assert!(texts.iter().any(|t| t == "0.505"), "{texts:?}");
        assert!(
            !texts.iter().any(|t| t == "0.00882"),
            "no radians: {texts:?}"
        );
        let hover = super::super::ui::describe_cell(&sweep, &views, 0, "rms_e");
        assert!(hover.ends_with("Σ RMS e = 0.505 °"), "{hover}");
    }

    #[test]
    fn a_waiting_map_paints_its_grid_as_one_shape() {
        let (small, big) = (pending_map_shapes(2), pending_map_shapes(32));
        assert!(
            big <= small + 30,
            "{big} shapes for 32 x 32 against {small} for 2 x 2"
        );
    }
}
