//! The plots of the plots panel: a plot against time with the app's conventions,
//! a joint plot (shared or one per joint), its right-click menu.

use egui::{Color32, Ui};
use egui_plot::{Line, Plot, PlotPoints};

use crate::sim::{JOINT_NAMES, N, Sample};

use crate::app::plots::axis_ticks::{
    GRID_SPACING_MIN_PT, X_RULE, Y_RULE, axis_steps, label_spacing,
};
use crate::app::plots::values::{axis_label, plot_csv, readout, run_line_style};
use crate::app::style::colors::JOINT_COLORS;

/// Samples where joint i is at its torque limit, as plot points (t, τ).
pub(in crate::app) fn saturation_points(points: &[&Sample], i: usize) -> Vec<[f64; 2]> {
    points
        .iter()
        .filter(|s| s.saturated[i])
        .map(|s| [s.t_s, s.tau[i]])
        .collect()
}

/// A line's points: the samples' (t, f(s)), min-max decimated into `columns`
/// ([`columns_for`]).
pub(in crate::app) fn series(
    points: &[&Sample],
    columns: usize,
    f: impl Fn(&Sample) -> f64,
) -> PlotPoints<'static> {
    let all: Vec<[f64; 2]> = points.iter().map(|s| [s.t_s, f(s)]).collect();
    PlotPoints::new(crate::app::plots::values::decimate(all, columns))
}

/// The columns of the `k`-th run of a comparison: the main run's `columns`; a
/// compared run, drawn dashed or dotted, a sixth of them (one every 3 pixels). A dash
/// pattern follows the length of the path, and along a dense min-max zigzag that is
/// thousands of dashes and dots: the compared runs' lines were half of compare mode's
/// frame under a software rasterizer (issue 23), and a dashed line needs no bolder
/// weight from overlapping points.
pub(in crate::app) fn run_columns(columns: usize, k: usize) -> usize {
    if k == 0 {
        columns
    } else {
        (columns / 6).max(25)
    }
}

/// The columns of a plot about to take `ui`'s width (less its y axis, 48 points):
/// [`crate::app::plots::values::drawn_columns`].
pub(in crate::app) fn columns_for(ui: &Ui) -> usize {
    crate::app::plots::values::drawn_columns(ui.available_width() - 48.0, ui.pixels_per_point())
}

/// A plot against time with the app's conventions: numeric ticks on the 1-2-5
/// sequence, and the time cursor drawn on every plot of the panel at once.
pub(in crate::app) fn time_plot<'a>(id: &'a str, y_label: &'a str, height: f32) -> Plot<'a> {
    labelled_plot(id, "t [s]", y_label, height)
        .link_cursor(egui::Id::unique("gaitlab time cursor"), [true, false])
}

/// Room kept between a y axis's end labels and its frame's edges, points: half a label
/// line and a little, so that the end labels of two small multiples one above the
/// other do not touch.
const END_LABEL_CLEAR_PT: f64 = 9.0;

/// A time axis's height under a plot's frame: a line of tick labels and the title.
pub const X_AXIS_PT: f32 = 32.0;

/// `plot`, `height` points tall (its time axis under it where `x_axis`), ranged on its
/// y axis to hold `values` between ticks, three or more labelled in view however short
/// it is ([`crate::ticks::aligned_range`]), the end ticks [`END_LABEL_CLEAR_PT`] inside
/// the frame; as egui_plot ranges it where it is too short for three or there is
/// nothing to show. Once the user zooms or drags, the plot keeps their range
/// (egui_plot leaves auto-bounds).
pub(in crate::app) fn aligned_y<'a>(
    plot: Plot<'a>,
    values: impl Iterator<Item = f64>,
    height: f32,
    x_axis: bool,
) -> Plot<'a> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    let frame = f64::from(height - if x_axis { X_AXIS_PT } else { 2.0 });
    let inner = frame - 2.0 * END_LABEL_CLEAR_PT;
    if inner <= 0.0 {
        return plot;
    }
    // egui_plot's margin is a fraction of the range beyond each end
    let margin = END_LABEL_CLEAR_PT / inner;
    match crate::ticks::aligned_range(lo, hi, frame, &Y_RULE, margin) {
        Some((a, b)) => plot
            .set_margin_fraction(egui::vec2(0.05, margin as f32))
            .include_y(a)
            .include_y(b),
        None => plot,
    }
}

/// A plot with the app's axes: both labelled, ticks on the 1-2-5 sequence written by
/// [`axis_label`], as many as the axis has room for and three wherever they fit
/// ([`axis_steps`]).
pub(crate) fn labelled_plot<'a>(
    id: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    height: f32,
) -> Plot<'a> {
    let (x_spacer, x_format) = axis_rule(X_RULE);
    let (y_spacer, y_format) = axis_rule(Y_RULE);
    let y_axis = egui_plot::AxisHints::new_y()
        .label(y_label)
        .min_thickness(48.0)
        .label_spacing(label_spacing())
        .formatter(y_format);
    let x_axis = egui_plot::AxisHints::new_x()
        .label(x_label)
        .label_spacing(label_spacing())
        .formatter(x_format);
    Plot::new(id)
        .height(height)
        .x_grid_spacer(x_spacer)
        .y_grid_spacer(y_spacer)
        .custom_x_axes(vec![x_axis])
        .custom_y_axes(vec![y_axis])
        .allow_scroll(false)
}

/// egui_plot's grid spacer, as [`egui_plot::uniform_grid_spacer`] makes it.
type GridSpacer = Box<dyn Fn(egui_plot::GridInput) -> Vec<egui_plot::GridMark>>;
/// An axis's tick formatter.
type TickFormatter = Box<dyn Fn(egui_plot::GridMark, &std::ops::RangeInclusive<f64>) -> String>;

/// An axis's grid spacer and tick formatter, which share the labelled step: every
/// label of the axis takes that step's decimals. egui_plot hands each mark the largest
/// step it lies on, so the marks of the strong step (every fourth) read `2` among
/// `1.5` and `2.5` when each took its own step's decimals.
fn axis_rule(rule: crate::ticks::AxisRule) -> (GridSpacer, TickFormatter) {
    let labelled = std::rc::Rc::new(std::cell::Cell::new(f64::NAN));
    let spacer = {
        let labelled = labelled.clone();
        egui_plot::uniform_grid_spacer(move |g: egui_plot::GridInput| {
            let steps = axis_steps(g.bounds, g.base_step_size / GRID_SPACING_MIN_PT, rule);
            labelled.set(steps[1]);
            steps
        })
    };
    // every label of the axis written alike, by its largest magnitude in view
    let format = move |m: egui_plot::GridMark, range: &std::ops::RangeInclusive<f64>| {
        let largest = range.start().abs().max(range.end().abs());
        axis_label(m.value, label_step(m.step_size, labelled.get()), largest)
    };
    (spacer, Box::new(format))
}

/// The step whose decimals a mark on a grid of `mark_step` is written with: the axis's
/// labelled step where the mark is one of its marks (or a coarser step's), else its own
/// (the fine grid's marks, which are not labelled).
fn label_step(mark_step: f64, labelled: f64) -> f64 {
    if labelled.is_finite() && labelled > 0.0 && mark_step >= labelled * (1.0 - 1e-9) {
        labelled
    } else {
        mark_step
    }
}

/// A plot's right-click menu asks for a file.
#[derive(Clone, Debug, PartialEq)]
pub enum PlotFileRequest {
    /// The plot as shown, cropped from a screenshot (rect in points).
    Png {
        /// Where the plot is on the screen.
        rect: egui::Rect,
        /// File stem, e.g. `torque-plot`.
        stem: String,
    },
    /// The plot's data.
    Csv {
        /// File stem.
        stem: String,
        /// The CSV text.
        text: String,
    },
}

/// The right-click menu of a plot: save it as PNG or its data as CSV.
pub(in crate::app) fn plot_menu(
    response: &egui::Response,
    stem: &str,
    csv: impl FnOnce() -> String,
    out: &mut Option<PlotFileRequest>,
) {
    let mut want = None;
    response.context_menu(|ui| {
        if ui.button("Save plot as PNG").clicked() {
            want = Some(0);
            ui.close();
        }
        if ui.button("Save plot data as CSV").clicked() {
            want = Some(1);
            ui.close();
        }
    });
    *out = match want {
        // the plot's frame holds the data; its tick labels and axis titles lie left
        // of it and below
        Some(0) => Some(PlotFileRequest::Png {
            rect: egui::Rect::from_min_max(
                response.rect.min - egui::vec2(72.0, 4.0),
                response.rect.max + egui::vec2(4.0, 36.0),
            ),
            stem: stem.to_string(),
        }),
        Some(_) => Some(PlotFileRequest::Csv {
            stem: stem.to_string(),
            text: csv(),
        }),
        None => out.take(),
    };
}

/// The least height of a small multiple: two comfortable y spacings and the end labels'
/// clearance, which three labels need ([`aligned_y`]). At 30 points, a torque plot of
/// one joint read a single `0` (issue 21.1).
pub const SMALL_MULTIPLE_PT: f32 = 68.0;

/// How the joints of a joint plot are laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointLayout {
    /// One plot with every shown joint on one scale.
    Shared,
    /// One small plot per shown joint, each on its own scale (a 10 N·m switching is
    /// as tall as the ankle's 300 N·m), the time axes linked.
    PerJoint,
}

/// What a joint plot shows.
pub(in crate::app) struct JointSeries<'a, 'p> {
    id: &'a str,
    unit: &'a str,
    points: &'a [&'p Sample],
    shown: &'a [bool; N],
    others: &'a [(String, Color32, Vec<&'p Sample>)],
    /// Whether this plot draws the time axis (the lowest of small multiples does).
    x_axis: bool,
    /// The timeline's cursor, drawn as a vertical line.
    cursor: Option<f64>,
}

#[expect(
    clippy::too_many_arguments,
    reason = "each argument its own quantity of the stage"
)]
pub(in crate::app) fn joint_plot(
    ui: &mut Ui,
    id: &str,
    y_label: &str,
    points: &[&Sample],
    shown: &[bool; N],
    value: impl Fn(&Sample, usize) -> f64,
    height: f32,
    others: &[(String, Color32, Vec<&Sample>)],
    layout: JointLayout,
    cursor: Option<f64>,
    out: &mut Option<PlotFileRequest>,
) {
    let unit = y_label
        .split_once('[')
        .and_then(|(_, u)| u.strip_suffix(']'))
        .unwrap_or("");
    let series_of = JointSeries {
        id,
        unit,
        points,
        shown,
        others,
        x_axis: true,
        cursor,
    };
    let joints: Vec<usize> = (0..N).filter(|&i| shown[i]).collect();
    match layout {
        JointLayout::PerJoint if joints.len() > 1 => {
            let spacing = ui.spacing().item_spacing.y;
            // the lowest plot also holds the time axis
            let axis_h = 30.0;
            let n = joints.len() as f32;
            // each tall enough for three y labels ([`aligned_y`]); the plots
            // panel scrolls down to the others where it is shorter
            let each = ((height - axis_h - spacing * (n - 1.0)) / n).max(SMALL_MULTIPLE_PT);
            for (k, &j) in joints.iter().enumerate() {
                let mut only = [false; N];
                only[j] = true;
                // the unit is in the column's title; the joint names the plot
                let label = format!("q{j}");
                let last = k + 1 == joints.len();
                let sub_id = format!("{id} q{j}");
                joint_plot_one(
                    ui,
                    &JointSeries {
                        id: &sub_id,
                        shown: &only,
                        x_axis: last,
                        ..series_of
                    },
                    &label,
                    &value,
                    if last { each + axis_h } else { each },
                    out,
                );
            }
        }
        _ => joint_plot_one(ui, &series_of, y_label, &value, height, out),
    }
}

/// The timeline's cursor on a plot.
pub(in crate::app) fn cursor_line(p: &mut egui_plot::PlotUi<'_>, cursor: Option<f64>) {
    if let Some(t) = cursor {
        let dark = p.ctx().global_style().visuals.dark_mode;
        p.vline(
            egui_plot::VLine::new("timeline", t)
                .color(crate::app::style::colors::cursor_color(dark))
                .width(1.5),
        );
    }
}

/// Small multiples share one time axis, drawn under the lowest.
pub(in crate::app) fn axes(plot: Plot<'_>, x_axis: bool) -> Plot<'_> {
    if x_axis {
        plot
    } else {
        plot.show_axes([false, true])
    }
}

pub(in crate::app) fn joint_plot_one(
    ui: &mut Ui,
    s: &JointSeries<'_, '_>,
    y_label: &str,
    value: &dyn Fn(&Sample, usize) -> f64,
    height: f32,
    out: &mut Option<PlotFileRequest>,
) {
    let rows: Vec<usize> = (0..N).filter(|&i| s.shown[i]).collect();
    let columns = columns_for(ui);
    let stem = s.id.replace(' ', "-");
    let unit = s.unit;
    if !s.others.is_empty() {
        // the joints keep their colours, the runs differ by line style (the row
        // above the plots says which is which); the readout names run and joint
        let others = s.others;
        let values = others
            .iter()
            .flat_map(|(_, _, pts)| pts.iter().flat_map(|p| rows.iter().map(|&i| value(p, i))));
        let plot = aligned_y(time_plot(s.id, y_label, height), values, height, s.x_axis);
        let r = axes(plot, s.x_axis)
            .label_formatter(|pos| {
                let t = match pos {
                    egui_plot::HoverPosition::NearDataPoint { position, .. }
                    | egui_plot::HoverPosition::Elsewhere { position } => position.x,
                };
                let mut text = String::new();
                for (label, _, pts) in others {
                    let r = readout(pts, t, &rows, value, unit)?;
                    if text.is_empty() {
                        text = r.lines().next().unwrap_or_default().to_string();
                    }
                    for line in r.lines().skip(1) {
                        text.push_str(&format!("\n{label}: {line}"));
                    }
                }
                Some(text)
            })
            .show(ui, |p| {
                cursor_line(p, s.cursor);
                for (k, (label, _, pts)) in s.others.iter().enumerate() {
                    for &i in &rows {
                        p.line(
                            Line::new(
                                format!("{label} · q{i}"),
                                series(pts, run_columns(columns, k), |x| value(x, i)),
                            )
                            .color(JOINT_COLORS[i])
                            .style(run_line_style(k))
                            .width(1.5),
                        );
                    }
                }
            });
        let first = &s.others[0].2;
        plot_menu(
            &r.response,
            &stem,
            || plot_csv(first, &rows, value, unit),
            out,
        );
        return;
    }
    let mark_saturation = s.id.starts_with("torque plot");
    let points = s.points;
    let values = points
        .iter()
        .flat_map(|p| rows.iter().map(|&i| value(p, i)));
    let plot = aligned_y(time_plot(s.id, y_label, height), values, height, s.x_axis);
    let r = axes(plot, s.x_axis)
        .label_formatter(|pos| {
            let t = match pos {
                egui_plot::HoverPosition::NearDataPoint { position, .. }
                | egui_plot::HoverPosition::Elsewhere { position } => position.x,
            };
            readout(points, t, &rows, value, unit)
        })
        .show(ui, |p| {
            cursor_line(p, s.cursor);
            for &i in &rows {
                if mark_saturation {
                    let sat = saturation_points(points, i);
                    if !sat.is_empty() {
                        p.points(
                            egui_plot::Points::new(format!("q{i} saturated"), sat)
                                .color(Color32::from_rgb(255, 60, 60))
                                .shape(egui_plot::MarkerShape::Cross)
                                .radius(3.0),
                        );
                    }
                }
                p.line(
                    Line::new(
                        format!("q{i} {}", JOINT_NAMES[i]),
                        series(points, columns, |x| value(x, i)),
                    )
                    .color(JOINT_COLORS[i])
                    .width(1.5),
                );
            }
        });
    plot_menu(
        &r.response,
        &stem,
        || plot_csv(points, &rows, value, unit),
        out,
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ticks::tick_label;

    #[test]
    fn an_axis_writes_its_labels_with_its_labelled_step() {
        // 0.5 apart, every fourth on the strong step of 2
        let label = |v: f64, mark: f64| tick_label(v, label_step(mark, 0.5));
        assert_eq!(
            [label(1.5, 0.5), label(2.0, 2.0), label(4.0, 2.0)],
            ["1.5", "2.0", "4.0"]
        );
        // the fine grid keeps its own step; an axis not yet spaced, the mark's
        assert_eq!(label_step(0.1, 0.5), 0.1);
        assert_eq!(label_step(2.0, f64::NAN), 2.0);
    }
}
