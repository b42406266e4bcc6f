//! The figure of `gaitlab tune`: the best objective so far against the evaluations
//! (a line), each feasible evaluation's objective (points), the infeasible ones as
//! grey crosses along the bottom, and the base configuration's objective as a dashed
//! line when it is feasible. Drawn in the style of the sweep's map
//! ([`super::sweep_map`]); the y axis is logarithmic when every objective is positive.

use anyhow::{Result, anyhow};
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::axes::{FigureAxis, Ticked, log_coord, x_rule, y_rule};
use super::sweep_map::{CROSS, FAILED, png_of, span, viridis};
use crate::tune::{Outcome, Tuning};

fn e(err: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("drawing the convergence: {err}")
}

/// The PNG's bytes, `size` pixels.
pub fn draw(tuning: &Tuning, outcome: &Outcome, size: (u32, u32)) -> Result<Vec<u8>> {
    let points: Vec<(f64, f64)> = outcome
        .evaluations
        .iter()
        .filter(|v| v.feasible())
        .map(|v| (v.index as f64, v.objective))
        .collect();
    let mut best = f64::INFINITY;
    let curve: Vec<(f64, f64)> = outcome
        .evaluations
        .iter()
        .filter_map(|v| {
            if v.feasible() && v.objective < best {
                best = v.objective;
            }
            best.is_finite().then_some((v.index as f64, best))
        })
        .collect();
    let failed: Vec<f64> = outcome
        .evaluations
        .iter()
        .filter(|v| !v.feasible())
        .map(|v| v.index as f64)
        .collect();
    let last = outcome.evaluations.last().map_or(1.0, |v| v.index as f64);
    let base = outcome
        .evaluations
        .first()
        .filter(|v| v.feasible() && tuning.base_values().as_ref() == Some(&v.values))
        .map(|v| v.objective);
    let (lo, hi) = span(points.iter().map(|p| p.1));
    let log = lo > 0.0 && hi / lo > 3.0;
    let (w, h) = size;
    png_of(size, |root| {
        let scale = (f64::from(w.min(h)) / 900.0).clamp(0.25, 4.0);
        let px = |v: f64| ((v * scale).round() as u32).max(1);
        let mut title = format!(
            "objective {}: best {} of {} evaluations",
            tuning.objective().spec(),
            if best.is_finite() {
                short(best)
            } else {
                "none".into()
            },
            outcome.evaluations.len()
        );
        if !failed.is_empty() {
            title.push_str(&format!("; grey ×: {} infeasible", failed.len()));
        }
        let root = root
            .titled(&title, ("sans-serif", px(28.0)).into_font())
            .map_err(e)?;
        // the plot inside the margins (20), the label areas and the title
        let plot_w = f64::from(w) - f64::from(2 * px(20.0) + px(130.0));
        let plot_h = f64::from(h) - f64::from(2 * px(20.0) + px(70.0) + px(50.0));
        let x = FigureAxis::new((0.0, last.max(1.0)), plot_w, x_rule(f64::from(px(20.0))))
            .with_min_step(1.0);
        if log {
            let pad = (hi / lo).powf(0.04);
            let chart = ChartBuilder::on(&root)
                .margin(px(20.0))
                .x_label_area_size(px(70.0))
                .y_label_area_size(px(130.0))
                .build_cartesian_2d(x.coord(), log_coord((lo / pad, hi * pad)))
                .map_err(e)?;
            paint(chart, &points, &curve, &failed, base, lo / pad, &px)
        } else {
            let pad = (hi - lo) * 0.08;
            let y = FigureAxis::new((lo - pad, hi + pad), plot_h, y_rule(f64::from(px(20.0))));
            let chart = ChartBuilder::on(&root)
                .margin(px(20.0))
                .x_label_area_size(px(70.0))
                .y_label_area_size(px(130.0))
                .build_cartesian_2d(x.coord(), y.coord())
                .map_err(e)?;
            paint(chart, &points, &curve, &failed, base, lo - pad, &px)
        }
    })
}

/// A number for a label: four significant digits, no trailing zeros.
fn short(v: f64) -> String {
    let digits = if v == 0.0 {
        4
    } else {
        (3 - v.abs().log10().floor() as i32).clamp(0, 12) as usize
    };
    let s = format!("{v:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The series, on a chart whose y axis is linear or logarithmic.
fn paint<'a, Y>(
    mut chart: ChartContext<'a, BitMapBackend<'a>, Cartesian2d<Ticked<RangedCoordf64>, Y>>,
    points: &[(f64, f64)],
    curve: &[(f64, f64)],
    failed: &[f64],
    base: Option<f64>,
    bottom: f64,
    px: &dyn Fn(f64) -> u32,
) -> Result<()>
where
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc("evaluation")
        .y_desc("objective")
        .label_style(("sans-serif", px(20.0)).into_font())
        .axis_desc_style(("sans-serif", px(24.0)).into_font())
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    let (x0, x1) = {
        let r = chart.x_range();
        (r.start, r.end)
    };
    if let Some(b) = base {
        chart
            .draw_series(DashedLineSeries::new(
                vec![(x0, b), (x1, b)],
                px(10.0),
                px(6.0),
                CROSS.stroke_width(px(2.0)),
            ))
            .map_err(e)?
            .label("base configuration")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], CROSS.stroke_width(2)));
    }
    let dots = viridis(0.75);
    chart
        .draw_series(
            points
                .iter()
                .map(|&(x, y)| Circle::new((x, y), px(4.0), dots.filled())),
        )
        .map_err(e)?
        .label("an evaluation")
        .legend(move |(x, y)| Circle::new((x + 10, y), 4, dots.filled()));
    let line = viridis(0.25);
    // a staircase: the best stays until a better one is found
    let mut steps = Vec::with_capacity(curve.len() * 2);
    for w in curve.windows(2) {
        steps.push(w[0]);
        steps.push((w[1].0, w[0].1));
    }
    if let Some(&last) = curve.last() {
        steps.push(last);
    }
    chart
        .draw_series(LineSeries::new(steps, line.stroke_width(px(3.0))))
        .map_err(e)?
        .label("best so far")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], line.stroke_width(3)));
    chart
        .draw_series(
            failed
                .iter()
                .map(|&x| Cross::new((x, bottom), px(7.0), FAILED.stroke_width(px(2.0)))),
        )
        .map_err(e)?;
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(200, 200, 200))
        .label_font(("sans-serif", px(20.0)).into_font())
        .draw()
        .map_err(e)?;
    Ok(())
}
