//! The figures' axes by the app's tick rule ([`crate::ticks`]): the same 1-2-5 steps,
//! three labels wherever three fit, and labels with the decimals their step needs,
//! in place of plotters' own key points and formatter (which printed `0.000` beside
//! `0.005` on a short axis).

use std::ops::Range;

use plotters::coord::combinators::{IntoLogRange, LogCoord};
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;

use crate::ticks::{AxisDirection, AxisRule, finer, nice_step, tick_label, ticks_in};

/// The labels' rule along a figure's x axis, for labels `font_px` pixels high (DejaVu
/// Sans: a digit is 0.64 em wide).
pub fn x_rule(font_px: f64) -> AxisRule {
    AxisRule {
        direction: AxisDirection::X,
        comfortable: 6.0 * font_px,
        char_width: 0.64 * font_px,
        line_height: 1.25 * font_px,
        gap: 0.8 * font_px,
    }
}

/// The labels' rule along a figure's y axis (labels one line apart at least).
pub fn y_rule(font_px: f64) -> AxisRule {
    AxisRule {
        direction: AxisDirection::Y,
        comfortable: 3.0 * font_px,
        ..x_rule(font_px)
    }
}

/// One linear axis of a figure: its range, labelled step, labelled ticks and the
/// finer grid's lines.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureAxis {
    /// The range shown.
    pub range: (f64, f64),
    /// The labelled step ([`AxisRule::labelled_step`]).
    pub step: f64,
    /// The labelled ticks.
    pub ticks: Vec<f64>,
    /// The light grid: the next finer 1-2-5 step, where its lines lie at least 8
    /// pixels apart.
    pub light: Vec<f64>,
}

impl FigureAxis {
    /// The axis showing `range` along `length_px` pixels of plot, its labels by `rule`.
    pub fn new(range: (f64, f64), length_px: f64, rule: AxisRule) -> Self {
        let per_px = (range.1 - range.0).abs() / length_px.max(1.0);
        let step = rule.labelled_step(range, per_px);
        let fine = finer(step);
        let light = if fine / per_px >= 8.0 {
            ticks_in(range, fine)
        } else {
            Vec::new()
        };
        Self {
            range,
            step,
            ticks: ticks_in(range, step),
            light,
        }
    }

    /// The same axis with a step of at least `min` (a count's axis: evaluations).
    pub fn with_min_step(self, min: f64) -> Self {
        if self.step >= min {
            return self;
        }
        Self {
            step: min,
            ticks: ticks_in(self.range, min),
            light: Vec::new(),
            ..self
        }
    }

    /// The label of the tick at `value`.
    pub fn label(&self, value: f64) -> String {
        tick_label(value, self.step)
    }

    /// The coordinate for plotters, with these ticks, labels and grid lines.
    pub fn coord(&self) -> Ticked<RangedCoordf64> {
        Ticked {
            inner: (self.range.0..self.range.1).into(),
            bold: self.ticks.clone(),
            light: self.light.clone(),
            step: Some(self.step),
        }
    }
}

/// A plotters coordinate with the ticks of the app's rule: the inner coordinate's
/// mapping, the given labelled and light ticks, and their labels by [`tick_label`]
/// (a linear axis, `step` given) or [`log_label`] (a logarithmic one). plotters' own
/// key-point wrapper has no formatter, and a formatter closure cannot be given the
/// step.
pub struct Ticked<R> {
    inner: R,
    bold: Vec<f64>,
    light: Vec<f64>,
    step: Option<f64>,
}

/// A logarithmic coordinate over `range` (both ends positive) with [`log_ticks`].
pub fn log_coord(range: (f64, f64)) -> Ticked<LogCoord<f64>> {
    Ticked {
        inner: (range.0..range.1).log_scale().into(),
        bold: log_ticks(range),
        light: Vec::new(),
        step: None,
    }
}

impl<R: Ranged<ValueType = f64>> Ranged for Ticked<R> {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.light.clone()
        } else {
            self.bold.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.inner.range()
    }
}

impl<R: Ranged<ValueType = f64>> ValueFormatter<f64> for Ticked<R> {
    fn format_ext(&self, value: &f64) -> String {
        match self.step {
            Some(step) => tick_label(*value, step),
            None => log_label(*value),
        }
    }
}

/// The ticks of a logarithmic axis over `range` (both ends positive): the powers of
/// ten where three of them are in view, else 1, 2 and 5 of each decade, else every
/// digit of each decade.
pub fn log_ticks(range: (f64, f64)) -> Vec<f64> {
    let (lo, hi) = (range.0.min(range.1), range.0.max(range.1));
    if !(lo > 0.0 && hi.is_finite()) {
        return Vec::new();
    }
    let decades = (lo.log10().floor() as i32)..=(hi.log10().ceil() as i32);
    let within = |mantissas: &[f64]| -> Vec<f64> {
        decades
            .clone()
            .flat_map(|k| mantissas.iter().map(move |m| m * 10f64.powi(k)))
            .filter(|v| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9))
            .collect()
    };
    for mantissas in [
        &[1.0][..],
        &[1.0, 2.0, 5.0],
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    ] {
        let ticks = within(mantissas);
        if ticks.len() >= 3 {
            return ticks;
        }
    }
    within(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0])
}

/// The label of a tick at `value` on a logarithmic axis: the decimals of its decade
/// (`0.02`, `300`, `5e-4`).
pub fn log_label(value: f64) -> String {
    if !(value > 0.0 && value.is_finite()) {
        return tick_label(value, 1.0);
    }
    tick_label(value, nice_step(10f64.powf(value.log10().floor())))
}

#[cfg(test)]
mod tests {
    use plotters::coord::ranged1d::{BoldPoints, LightPoints};

    use super::*;

    fn distinct(labels: &[String]) {
        for w in labels.windows(2) {
            assert_ne!(w[0], w[1], "{labels:?}");
        }
    }

    /// The figures' sizes: a panel of `paper_figures` (1,290 by about 280 pixels of
    /// plot) and a short one; every axis gets three labels or more, read apart, and
    /// the decimals of the step (the issue's `0, 0, -0` cannot come back).
    #[test]
    fn figure_axes_take_the_rule() {
        let cases = [
            ((0.0, 0.57), 1290.0, x_rule(20.0)),
            ((-0.004, 0.0061), 280.0, y_rule(20.0)),
            ((-412.0, 398.0), 120.0, y_rule(20.0)),
            ((0.0, 40.0), 700.0, x_rule(20.0)),
            ((0.9, 1.1), 90.0, y_rule(18.0)),
        ];
        for (range, length, rule) in cases {
            let axis = FigureAxis::new(range, length, rule);
            assert!(axis.ticks.len() >= 3, "{range:?} on {length}: {axis:?}");
            let labels: Vec<String> = axis.ticks.iter().map(|&v| axis.label(v)).collect();
            distinct(&labels);
            assert!(labels.iter().all(|l| l != "-0"), "{labels:?}");
            let gap = axis.step / ((range.1 - range.0) / length);
            assert!(gap >= rule.room(range, axis.step), "{range:?}: {gap}");
            assert!(axis.light.len() > axis.ticks.len() || axis.light.is_empty());
        }
        let axis = FigureAxis::new((-0.004, 0.0061), 280.0, y_rule(20.0));
        assert_eq!(axis.step, 0.002);
        assert_eq!(axis.label(-0.004), "-0.004");
        assert_eq!(axis.label(0.006), "0.006");
        let coord = axis.coord();
        assert_eq!(coord.range(), -0.004..0.0061);
        assert_eq!(coord.format_ext(&0.002), "0.002");
        assert_eq!(coord.map(&0.0061, (0, 100)), 100);
        let log = log_coord((0.015, 0.6));
        assert_eq!(log.format_ext(&0.05), "0.05");
        assert_eq!(log.key_points(BoldPoints(5)), log_ticks((0.015, 0.6)));
        assert!(log.key_points(LightPoints::new(5, 10)).is_empty());
        // a count's axis keeps whole steps
        let evaluations = FigureAxis::new((0.0, 2.0), 800.0, x_rule(20.0)).with_min_step(1.0);
        assert_eq!(
            (evaluations.step, evaluations.ticks),
            (1.0, vec![0.0, 1.0, 2.0])
        );
        let wide = FigureAxis::new((0.0, 200.0), 800.0, x_rule(20.0));
        assert_eq!(wide.clone().with_min_step(1.0), wide);
    }

    #[test]
    fn log_axes_take_decades_then_1_2_5() {
        assert_eq!(log_ticks((0.004, 30.0)), vec![0.01, 0.1, 1.0, 10.0]);
        assert_eq!(log_ticks((0.015, 0.6)), vec![0.02, 0.05, 0.1, 0.2, 0.5]);
        let close = log_ticks((0.031, 0.069));
        assert_eq!(close.len(), 3, "{close:?}");
        assert!(log_ticks((0.0, 1.0)).is_empty());
        let labels: Vec<String> = log_ticks((1e-5, 1e-1)).into_iter().map(log_label).collect();
        assert_eq!(labels, ["1e-5", "1e-4", "0.001", "0.01", "0.1"]);
        assert_eq!(log_label(300.0), "300");
        assert_eq!(log_label(0.02), "0.02");
        distinct(
            &log_ticks((0.031, 0.069))
                .into_iter()
                .map(log_label)
                .collect::<Vec<_>>(),
        );
    }
}
