//! Plots for the report, drawn with plotters into an RGB buffer (with the DejaVu Sans
//! font shipped in `assets/fonts`, so no system font library is needed) and encoded as
//! PNG with `image`. The axes take the app's tick rule ([`super::axes`]).

use std::path::Path;
use std::sync::Once;

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use plotters::style::FontStyle;

use super::axes::{FigureAxis, x_rule, y_rule};

/// The font every figure uses.
pub const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

static FONT_ONCE: Once = Once::new();

pub(crate) fn register_font() {
    FONT_ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// One curve.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend entry.
    pub name: String,
    /// Colour (r, g, b).
    pub color: [u8; 3],
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
    /// Drawn thicker (a reference curve).
    pub thick: bool,
}

/// One panel of a figure.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Title above the panel.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
}

/// Figure size in pixels: large fonts and lines, for projectors.
pub const WIDTH: u32 = 1400;

fn range(panel: &Panel) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::MAX, f64::MIN);
    let mut y = (f64::MAX, f64::MIN);
    for s in &panel.series {
        for &(a, b) in &s.points {
            x = (x.0.min(a), x.1.max(a));
            y = (y.0.min(b), y.1.max(b));
        }
    }
    if x.0 > x.1 {
        x = (0.0, 1.0);
    }
    if y.0 > y.1 {
        y = (-1.0, 1.0);
    }
    let pad = ((y.1 - y.0) * 0.08).max(1e-6);
    ((x.0, x.1.max(x.0 + 1e-9)), (y.0 - pad, y.1 + pad))
}

/// Draws panels stacked vertically into a PNG of `WIDTH` × `panel_height · n` pixels.
pub fn draw(path: &Path, title: &str, panels: &[Panel], panel_height: u32) -> Result<(u32, u32)> {
    register_font();
    let (w, h) = (WIDTH, panel_height * panels.len() as u32 + 70);
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let root = root
            .titled(title, ("sans-serif", 34).into_font())
            .map_err(|e| anyhow!("{e}"))?;
        let areas = root.split_evenly((panels.len(), 1));
        for (area, panel) in areas.iter().zip(panels) {
            let (x_range, y_range) = range(panel);
            // the plot inside the margins (14), the label areas and the caption
            let (_, area_h) = area.dim_in_pixel();
            let x_axis = FigureAxis::new(x_range, f64::from(WIDTH) - 28.0 - 96.0, x_rule(20.0));
            let plot_h = f64::from(area_h) - 28.0 - 56.0 - 40.0;
            let y_axis = FigureAxis::new(y_range, plot_h, y_rule(20.0));
            let mut chart = ChartBuilder::on(area)
                .caption(&panel.title, ("sans-serif", 26).into_font())
                .margin(14)
                .x_label_area_size(56)
                .y_label_area_size(96)
                .build_cartesian_2d(x_axis.coord(), y_axis.coord())
                .map_err(|e| anyhow!("{e}"))?;
            chart
                .configure_mesh()
                .x_desc(&panel.x_label)
                .y_desc(&panel.y_label)
                .label_style(("sans-serif", 20).into_font())
                .axis_desc_style(("sans-serif", 22).into_font())
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(|e| anyhow!("{e}"))?;
            for s in &panel.series {
                let color = RGBColor(s.color[0], s.color[1], s.color[2]);
                let width = if s.thick { 6 } else { 3 };
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        color.stroke_width(width),
                    ))
                    .map_err(|e| anyhow!("{e}"))?
                    .label(s.name.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 30, y)], color.stroke_width(5))
                    });
            }
            chart
                .configure_series_labels()
                .label_font(("sans-serif", 20).into_font())
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(|e| anyhow!("{e}"))?;
        }
        root.present().map_err(|e| anyhow!("{e}"))?;
    }
    let img = image::RgbImage::from_raw(w, h, buf).ok_or_else(|| anyhow!("figure buffer"))?;
    let mut bytes = std::io::Cursor::new(Vec::new());
    img.write_to(&mut bytes, image::ImageFormat::Png)?;
    crate::export::write_atomically(path, bytes.get_ref())?;
    Ok((w, h))
}
