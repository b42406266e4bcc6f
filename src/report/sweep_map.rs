//! The figure of `gaitlab sweep --png`: for two swept keys a heat map (viridis, with a
//! colour bar naming the metric and its unit; failed cells grey with a cross), for one
//! a chart of the metric against the key (failed cells as grey crosses on the x
//! axis). Drawn like the report's figures ([`super::figures`]): plotters into an RGB
//! buffer with the shipped DejaVu Sans, encoded as PNG with `image`.

use anyhow::{Result, anyhow};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{FigureAxis, x_rule, y_rule};

use crate::sweep::Axis;

/// What a map shows.
pub struct Map<'a> {
    /// The x axis.
    pub x: &'a Axis,
    /// The y axis, for a heat map.
    pub y: Option<&'a Axis>,
    /// The metric's column name.
    pub metric: &'a str,
    /// Its unit.
    pub unit: &'a str,
    /// Per cell (y outer, x inner): the metric, or None for a failed cell.
    pub values: &'a [Option<f64>],
    /// Width and height in pixels.
    pub size: (u32, u32),
}

pub(crate) const FAILED: RGBColor = RGBColor(175, 175, 175);
pub(crate) const CROSS: RGBColor = RGBColor(90, 90, 90);

/// The viridis colour at `t ∈ [0, 1]`.
pub(crate) fn viridis(t: f64) -> RGBColor {
    let c = colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0));
    RGBColor(c.r, c.g, c.b)
}

fn e(err: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("drawing the map: {err}")
}

/// The lowest and highest of the values, widened when they are equal.
pub(crate) fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if lo > hi {
        (0.0, 1.0)
    } else if lo == hi {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.05 };
        (lo - pad, hi + pad)
    } else {
        (lo, hi)
    }
}

/// Half the spacing of an axis's points (of a one-point axis: a small width).
fn half_step(a: &Axis) -> f64 {
    if a.n > 1 {
        (a.to - a.from).abs() / (a.n - 1) as f64 / 2.0
    } else if a.from != 0.0 {
        a.from.abs() * 0.05
    } else {
        0.5
    }
}

/// The axis's range with half a cell beyond each end point.
fn cell_range(a: &Axis) -> (f64, f64) {
    let h = half_step(a);
    (a.from.min(a.to) - h, a.from.max(a.to) + h)
}

/// The PNG's bytes.
pub fn draw(map: &Map) -> Result<Vec<u8>> {
    let (w, h) = map.size;
    png_of(map.size, |root| {
        // fonts and margins follow the figure's size (1 at 1200 × 900)
        let scale = (f64::from(w.min(h)) / 900.0).clamp(0.25, 4.0);
        let px = |v: f64| ((v * scale).round() as u32).max(1);
        let failed = map.values.iter().filter(|v| v.is_none()).count();
        let what = if map.unit.is_empty() {
            map.metric.to_string()
        } else {
            format!("{} ({})", map.metric, map.unit)
        };
        let mut title = match map.y {
            Some(y) => format!("{what} over {} and {}", map.x.key, y.key),
            None => format!("{what} against {}", map.x.key),
        };
        if failed > 0 {
            title.push_str(&format!("; grey ×: {failed} failed"));
        }
        let root = root
            .titled(&title, ("sans-serif", px(30.0)).into_font())
            .map_err(e)?;
        match map.y {
            Some(y) => heat_map(&root, map, y, &what, &px)?,
            None => line_chart(&root, map, &what, &px)?,
        }
        Ok(())
    })
}

/// Draws a figure of `size` pixels on white with `paint` (the shipped font
/// registered), and encodes it as PNG.
pub(crate) fn png_of(
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<BitMapBackend, Shift>) -> Result<()>,
) -> Result<Vec<u8>> {
    super::figures::register_font();
    let (w, h) = size;
    let mut buf = vec![255u8; (w as usize) * (h as usize) * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        paint(&root)?;
        root.present().map_err(e)?;
    }
    let img = image::RgbImage::from_raw(w, h, buf).ok_or_else(|| anyhow!("figure buffer"))?;
    let mut bytes = std::io::Cursor::new(Vec::new());
    img.write_to(&mut bytes, image::ImageFormat::Png)?;
    Ok(bytes.into_inner())
}

fn heat_map(
    root: &DrawingArea<BitMapBackend, Shift>,
    map: &Map,
    y: &Axis,
    what: &str,
    px: &dyn Fn(f64) -> u32,
) -> Result<()> {
    let (w, _) = root.dim_in_pixel();
    let bar_w = px(190.0).min(w / 3);
    let (left, right) = root.split_horizontally(w - bar_w);
    let (lo, hi) = span(map.values.iter().flatten().copied());
    let (left_w, left_h) = left.dim_in_pixel();
    let font = f64::from(px(20.0));
    let x_axis = FigureAxis::new(
        cell_range(map.x),
        f64::from(left_w) - f64::from(2 * px(14.0) + px(110.0)),
        x_rule(font),
    );
    let y_axis = FigureAxis::new(
        cell_range(y),
        f64::from(left_h) - f64::from(2 * px(14.0) + px(70.0)),
        y_rule(font),
    );
    let mut chart = ChartBuilder::on(&left)
        .margin(px(14.0))
        .x_label_area_size(px(70.0))
        .y_label_area_size(px(110.0))
        .build_cartesian_2d(x_axis.coord(), y_axis.coord())
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(&map.x.key)
        .y_desc(&y.key)
        .label_style(("sans-serif", px(20.0)).into_font())
        .axis_desc_style(("sans-serif", px(24.0)).into_font())
        .draw()
        .map_err(e)?;
    let (hx, hy) = (half_step(map.x), half_step(y));
    let (xs, ys) = (map.x.values(), y.values());
    let cells = map.values.iter().enumerate().map(|(cell, v)| {
        let (cx, cy) = (xs[cell % xs.len()], ys[cell / xs.len()]);
        let color = match v {
            Some(v) => viridis((v - lo) / (hi - lo)),
            None => FAILED,
        };
        Rectangle::new([(cx - hx, cy - hy), (cx + hx, cy + hy)], color.filled())
    });
    chart.draw_series(cells).map_err(e)?;
    let crosses = map
        .values
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_none())
        .flat_map(|(cell, _)| {
            let (cx, cy) = (xs[cell % xs.len()], ys[cell / xs.len()]);
            let (ax, ay) = (hx * 0.7, hy * 0.7);
            let style = CROSS.stroke_width(px(2.0));
            [
                PathElement::new(vec![(cx - ax, cy - ay), (cx + ax, cy + ay)], style),
                PathElement::new(vec![(cx - ax, cy + ay), (cx + ax, cy - ay)], style),
            ]
        });
    chart.draw_series(crosses).map_err(e)?;

    // the colour bar
    let bar_axis = FigureAxis::new(
        (lo, hi),
        f64::from(right.dim_in_pixel().1) - f64::from(2 * px(14.0) + px(70.0)),
        y_rule(f64::from(px(18.0))),
    );
    let mut bar = ChartBuilder::on(&right)
        .margin(px(14.0))
        .margin_left(px(4.0))
        .x_label_area_size(px(70.0))
        .y_label_area_size(px(120.0))
        .build_cartesian_2d(0.0..1.0, bar_axis.coord())
        .map_err(e)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(what)
        .label_style(("sans-serif", px(18.0)).into_font())
        .axis_desc_style(("sans-serif", px(22.0)).into_font())
        .draw()
        .map_err(e)?;
    const STEPS: usize = 128;
    bar.draw_series((0..STEPS).map(|i| {
        let (a, b) = (i as f64 / STEPS as f64, (i + 1) as f64 / STEPS as f64);
        Rectangle::new(
            [(0.0, lo + (hi - lo) * a), (1.0, lo + (hi - lo) * b)],
            viridis((a + b) / 2.0).filled(),
        )
    }))
    .map_err(e)?;
    Ok(())
}

fn line_chart(
    root: &DrawingArea<BitMapBackend, Shift>,
    map: &Map,
    what: &str,
    px: &dyn Fn(f64) -> u32,
) -> Result<()> {
    let xs = map.x.values();
    let (x0, x1) = span(xs.iter().copied());
    let (lo, hi) = span(map.values.iter().flatten().copied());
    let pad = (hi - lo) * 0.08;
    let (root_w, root_h) = root.dim_in_pixel();
    let font = f64::from(px(20.0));
    let x_axis = FigureAxis::new(
        (x0, x1),
        f64::from(root_w) - f64::from(2 * px(20.0) + px(120.0)),
        x_rule(font),
    );
    let y_axis = FigureAxis::new(
        (lo - pad, hi + pad),
        f64::from(root_h) - f64::from(2 * px(20.0) + px(70.0)),
        y_rule(font),
    );
    let mut chart = ChartBuilder::on(root)
        .margin(px(20.0))
        .x_label_area_size(px(70.0))
        .y_label_area_size(px(120.0))
        .build_cartesian_2d(x_axis.coord(), y_axis.coord())
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(&map.x.key)
        .y_desc(what)
        .label_style(("sans-serif", px(20.0)).into_font())
        .axis_desc_style(("sans-serif", px(24.0)).into_font())
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    let color = viridis(0.3);
    // segments between neighbouring ok cells; a failed cell breaks the line
    let segments = xs
        .windows(2)
        .zip(map.values.windows(2))
        .filter_map(|(x, v)| match (v[0], v[1]) {
            (Some(a), Some(b)) => Some(PathElement::new(
                vec![(x[0], a), (x[1], b)],
                color.stroke_width(px(3.0)),
            )),
            _ => None,
        });
    chart.draw_series(segments).map_err(e)?;
    let points = xs
        .iter()
        .zip(map.values)
        .filter_map(|(&x, v)| v.map(|v| Circle::new((x, v), px(5.0), color.filled())));
    chart.draw_series(points).map_err(e)?;
    let failed = xs
        .iter()
        .zip(map.values)
        .filter(|(_, v)| v.is_none())
        .map(|(&x, _)| Cross::new((x, lo - pad), px(9.0), CROSS.stroke_width(px(3.0))));
    chart.draw_series(failed).map_err(e)?;
    Ok(())
}
