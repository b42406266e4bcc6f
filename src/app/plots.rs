//! Live plots (egui_plot): tracking errors and torques per joint over a scrolling
//! window, q against q_d, the sliding surface, the disturbance. The buffer is bounded.

use egui::{Color32, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints};

use crate::sim::Sample;
use crate::sim::{JOINT_NAMES, N};

use super::panels::UiSettings;
pub use super::plot_buffer::{MAX_WINDOW_S, PlotBuffer};
pub use super::plot_controls::NARROW_PANEL;
use super::plot_controls::plot_controls;
pub use super::plot_values::{
    grid_steps, nearest_sample, nice_step, plot_csv, readout, run_line_style, y_label_rule,
};
use crate::sim::MetricsAccumulator;

/// One run as the plots see it (the main run or a compared one).
pub struct TrackView<'a> {
    /// Label.
    pub label: String,
    /// Its recent samples.
    pub buffer: &'a PlotBuffer,
    /// Its metrics so far.
    pub running: MetricsAccumulator,
    /// Why it stopped, if it did.
    pub failed: Option<String>,
    /// Its colour.
    pub color: [f32; 4],
}

fn color32(c: [f32; 4]) -> Color32 {
    Color32::from_rgb(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
    )
}

/// The live comparison table: max and RMS error per joint and effort so far.
pub fn comparison_table_ui(ui: &mut Ui, tracks: &[&TrackView<'_>]) {
    egui::Grid::new("comparison table")
        .striped(true)
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            ui.strong("run");
            for i in 0..N {
                ui.strong(format!("RMS e{i} °"));
            }
            ui.strong("max |e| °");
            ui.strong("RMS τ N·m");
            ui.strong("chatter N·m/s");
            ui.strong("peak P W");
            ui.strong("energy J");
            ui.strong("status");
            ui.end_row();
            for t in tracks {
                // a run's colour where it reads on the background, else the text's
                let c = color32(t.color);
                let luma = 0.3 * c.r() as f32 + 0.59 * c.g() as f32 + 0.11 * c.b() as f32;
                let readable = if ui.visuals().dark_mode {
                    luma > 90.0
                } else {
                    luma < 170.0
                };
                let c = if readable {
                    c
                } else {
                    ui.visuals().strong_text_color()
                };
                ui.label(egui::RichText::new(&t.label).color(c).strong());
                for r in t.running.rms_error_rad() {
                    ui.monospace(format!("{:.3}", r.to_degrees()));
                }
                let max = t
                    .running
                    .max_abs_error_rad()
                    .iter()
                    .fold(0.0f64, |a, b| a.max(*b));
                ui.monospace(format!("{:.3}", max.to_degrees()));
                ui.monospace(format!("{:.1}", t.running.rms_torque_total_nm()));
                ui.monospace(format!("{:.0}", t.running.chattering_total_nm_per_s()));
                ui.monospace(format!("{:.0}", t.running.peak_power_w()));
                ui.monospace(format!("{:.1}", t.running.energy_j()));
                match &t.failed {
                    Some(m) => ui
                        .label(egui::RichText::new("stopped").color(Color32::from_rgb(235, 80, 80)))
                        .on_hover_text(m),
                    None => ui.label("ok"),
                };
                ui.end_row();
            }
        });
}

pub use super::colors::JOINT_COLORS;

/// Samples where joint i is at its torque limit, as plot points (t, τ).
fn saturation_points(points: &[&Sample], i: usize) -> Vec<[f64; 2]> {
    points
        .iter()
        .filter(|s| s.saturated[i])
        .map(|s| [s.t_s, s.tau[i]])
        .collect()
}

fn series(points: &[&Sample], f: impl Fn(&Sample) -> f64) -> PlotPoints<'static> {
    PlotPoints::new(points.iter().map(|s| [s.t_s, f(s)]).collect())
}

/// A plot against time with the app's conventions: numeric ticks on the 1-2-5
/// sequence, and the time cursor drawn on every plot of the panel at once.
/// A short plot labels its y axis more densely ([`y_label_rule`]).
fn time_plot<'a>(id: &'a str, y_label: &'a str, height: f32) -> Plot<'a> {
    let (label_factor, spacing) = y_label_rule(height);
    let y_axis = egui_plot::AxisHints::new_y()
        .label(y_label)
        .min_thickness(48.0)
        .label_spacing(spacing);
    Plot::new(id)
        .height(height)
        .x_grid_spacer(egui_plot::uniform_grid_spacer(|g| {
            grid_steps(g.base_step_size, 10.0)
        }))
        .y_grid_spacer(egui_plot::uniform_grid_spacer(move |g| {
            grid_steps(g.base_step_size, label_factor)
        }))
        .x_axis_label("t [s]")
        .custom_y_axes(vec![y_axis])
        .allow_scroll(false)
        .link_cursor(egui::Id::unique("gaitlab time cursor"), [true, false])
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
fn plot_menu(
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
struct JointSeries<'a, 'p> {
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

#[allow(clippy::too_many_arguments)]
fn joint_plot(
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
            let each = ((height - axis_h - spacing * (n - 1.0)) / n).max(30.0);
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
fn cursor_line(p: &mut egui_plot::PlotUi<'_>, cursor: Option<f64>) {
    if let Some(t) = cursor {
        p.vline(
            egui_plot::VLine::new("timeline", t)
                .color(Color32::from_rgb(250, 250, 120))
                .width(1.5),
        );
    }
}

/// Small multiples share one time axis, drawn under the lowest.
fn axes(plot: Plot<'_>, x_axis: bool) -> Plot<'_> {
    if x_axis {
        plot
    } else {
        plot.show_axes([false, true])
    }
}

fn joint_plot_one(
    ui: &mut Ui,
    s: &JointSeries<'_, '_>,
    y_label: &str,
    value: &dyn Fn(&Sample, usize) -> f64,
    height: f32,
    out: &mut Option<PlotFileRequest>,
) {
    let rows: Vec<usize> = (0..N).filter(|&i| s.shown[i]).collect();
    let stem = s.id.replace(' ', "-");
    let unit = s.unit;
    if !s.others.is_empty() {
        // the joints keep their colours, the runs differ by line style (the row
        // above the plots says which is which); the readout names run and joint
        let others = s.others;
        let r = axes(time_plot(s.id, y_label, height), s.x_axis)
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
                            Line::new(format!("{label} · q{i}"), series(pts, |x| value(x, i)))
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
    let r = axes(time_plot(s.id, y_label, height), s.x_axis)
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
                        series(points, |x| value(x, i)),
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

/// The narrowest a plot of the panel gets, in points: its y axis takes 48 of them.
pub const MIN_PLOT_WIDTH: f32 = 170.0;
/// Room left right of each plot, in points, for the half of its last time label that
/// lies past its frame.
const LABEL_MARGIN: f32 = 10.0;
/// Below this height left for the controls and the plots, in points, the controls
/// fold under a header.
pub const SHORT_PANEL: f32 = 240.0;
/// The plots panel; with compared runs, their curves are overlaid in their colours and
/// a live table compares them.
pub fn plots_ui(
    ui: &mut Ui,
    buffer: &PlotBuffer,
    main: Option<&TrackView<'_>>,
    others: &[TrackView<'_>],
    settings: &mut UiSettings,
) -> Option<PlotFileRequest> {
    let mut out = None;
    // the panel keeps its size only if its contents fill it: they are laid out in
    // what is left, and a panel shrinks to its contents
    ui.set_min_height(ui.available_height());
    // the plots are sized from the panel's width, not from what a row above took
    let panel_width = ui.available_width();
    // the live table: each run's errors and effort so far
    let mut all: Vec<&TrackView<'_>> = main.into_iter().collect();
    all.extend(others.iter());
    if !all.is_empty() {
        // on a short panel (a projector at 1024x640 in presenter mode) the table starts
        // folded, so that the plots keep their room
        let roomy = ui.available_height() > 300.0;
        egui::CollapsingHeader::new("Live table")
            .id_salt("live table")
            .default_open(roomy)
            .show(ui, |ui| {
                egui::ScrollArea::horizontal()
                    .id_salt("comparison table scroll")
                    .show(ui, |ui| comparison_table_ui(ui, &all));
            });
    }
    // on a short panel (presenter mode at 1024x640 leaves 165 points below the
    // table) the controls fold under one header, so that the plots keep their height
    if ui.available_height() < SHORT_PANEL {
        egui::CollapsingHeader::new("Plot options")
            .id_salt("plot options")
            .default_open(false)
            .show(ui, |ui| plot_controls(ui, settings, panel_width));
    } else {
        plot_controls(ui, settings, panel_width);
    }
    if !others.is_empty() {
        // which line style is which run (the joints keep their colours)
        ui.horizontal_wrapped(|ui| {
            ui.label("Runs:");
            let names = main
                .into_iter()
                .chain(others.iter())
                .map(|t| t.label.as_str());
            for (k, name) in names.enumerate() {
                ui.label(format!(
                    "{} {name}",
                    ["———", "– – –", "·····", "- - -"][k % 4]
                ));
            }
        });
    }
    let points = buffer.window(settings.plot_window_s);
    // with comparisons: one colour per run (main first), the same joints for all
    let overlay: Vec<(String, Color32, Vec<&Sample>)> = if others.is_empty() {
        Vec::new()
    } else {
        main.into_iter()
            .chain(others.iter())
            .map(|t| {
                (
                    t.label.clone(),
                    color32(t.color),
                    t.buffer.window(settings.plot_window_s),
                )
            })
            .collect()
    };
    let cursor = settings.time_cursor;
    let layout = if settings.per_joint_plots {
        JointLayout::PerJoint
    } else {
        JointLayout::Shared
    };
    let title_h = ui.text_style_height(&egui::TextStyle::Body) + ui.spacing().item_spacing.y;
    let height = (ui.available_height() - 2.0).max(80.0);
    let gap = ui.spacing().item_spacing.x;
    // as many plots as fit at a readable width (three, or fewer on a narrow panel)
    // share the panel, and the row scrolls sideways to the others: none is shown cut
    // at the edge; 10 points are left on the right for the half of the last time
    // label that lies past the plot's frame
    // (after each plot, so that the next one, scrolled to, starts past the edge)
    let room = panel_width - LABEL_MARGIN;
    let pitch_gap = gap + LABEL_MARGIN;
    let fit = (((room + pitch_gap) / (MIN_PLOT_WIDTH + pitch_gap)).floor() as usize).clamp(1, 3);
    let width = ((room - (fit - 1) as f32 * pitch_gap) / fit as f32).max(MIN_PLOT_WIDTH);
    egui::ScrollArea::horizontal()
        .id_salt("plots row")
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.spacing_mut().item_spacing.x = pitch_gap;
                ui.vertical(|ui| {
                    ui.set_width(width);
                    ui.add(egui::Label::new("Tracking error e = q − q_d").truncate());
                    joint_plot(
                        ui,
                        "error plot",
                        "e [deg]",
                        &points,
                        &settings.joints_shown,
                        |s, i| s.error[i].to_degrees(),
                        height - title_h,
                        &overlay,
                        layout,
                        settings.time_cursor,
                        &mut out,
                    );
                });
                ui.vertical(|ui| {
                    ui.set_width(width);
                    ui.add(egui::Label::new("Joint torque τ").truncate());
                    joint_plot(
                        ui,
                        "torque plot",
                        "τ [N·m]",
                        &points,
                        &settings.joints_shown,
                        |s, i| s.tau[i],
                        height - title_h,
                        &overlay,
                        layout,
                        settings.time_cursor,
                        &mut out,
                    );
                });
                ui.vertical(|ui| {
                    ui.set_width(width);
                    match settings.third_plot {
                        0 => {
                            let j = settings.tracking_joint.min(N - 1);
                            ui.add(
                                egui::Label::new(format!("q{j} ({}) against q_d", JOINT_NAMES[j]))
                                    .truncate(),
                            );
                            time_plot("tracking plot", "angle [deg]", height - title_h)
                                .legend(Legend::default())
                                .show(ui, |p| {
                                    cursor_line(p, cursor);
                                    p.line(
                                        Line::new(
                                            "q_d",
                                            series(&points, |s| s.q_des[j].to_degrees()),
                                        )
                                        .color(Color32::from_gray(170))
                                        .width(2.5),
                                    );
                                    p.line(
                                        Line::new("q", series(&points, |s| s.q[j].to_degrees()))
                                            .color(JOINT_COLORS[j])
                                            .width(1.5),
                                    );
                                });
                        }
                        1 => {
                            ui.add(
                                egui::Label::new("Sliding surface s = ė + 2λe + λ²∫e (eq. 42)")
                                    .truncate(),
                            );
                            joint_plot(
                                ui,
                                "surface plot",
                                "s [rad/s]",
                                &points,
                                &settings.joints_shown,
                                |s, i| s.sliding_surface[i],
                                height - title_h,
                                &overlay,
                                layout,
                                settings.time_cursor,
                                &mut out,
                            );
                        }
                        3 => {
                            let foot = settings.foot;
                            ui.add(
                                egui::Label::new("Could a real foot hold it? CoP and |F_x|/F_y")
                                    .truncate(),
                            )
                            .on_hover_text(crate::app::menu::FEASIBILITY_HELP);
                            let (t0, t1) = points
                                .first()
                                .zip(points.last())
                                .map_or((0.0, 1.0), |(a, b)| (a.t_s, b.t_s.max(a.t_s + 1e-3)));
                            let limit = |name: &str, y: f64, color: Color32| {
                                Line::new(name.to_string(), vec![[t0, y], [t1, y]])
                                    .color(color)
                                    .style(egui_plot::LineStyle::dashed_loose())
                                    .width(1.5)
                            };
                            time_plot("feasibility plot", "CoP [m], |F_x|/F_y", height - title_h)
                                .legend(Legend::default())
                                .show(ui, |p| {
                                    cursor_line(p, cursor);
                                    let sole = Color32::from_rgb(150, 150, 160);
                                    p.line(limit("heel", -foot.heel_m, sole));
                                    p.line(limit("toe", foot.toe_m, sole));
                                    p.line(
                                        Line::new("CoP", series(&points, |s| s.cop_x_m))
                                            .color(Color32::from_rgb(60, 200, 90))
                                            .width(1.5),
                                    );
                                    let mu = Color32::from_rgb(230, 160, 40);
                                    p.line(limit("μ", foot.friction_coefficient, mu));
                                    p.line(
                                        Line::new(
                                            "|F_x|/F_y",
                                            series(&points, |s| {
                                                s.ground_reaction().friction_ratio().min(10.0)
                                            }),
                                        )
                                        .color(mu)
                                        .width(1.5),
                                    );
                                });
                        }
                        _ => {
                            ui.add(egui::Label::new("Disturbance τ_dist (eq. 50)").truncate());
                            joint_plot(
                                ui,
                                "disturbance plot",
                                "τ_dist [N·m]",
                                &points,
                                &settings.joints_shown,
                                |s, i| s.disturbance[i],
                                height - title_h,
                                &overlay,
                                layout,
                                settings.time_cursor,
                                &mut out,
                            );
                        }
                    }
                });
            });
        });
    out
}
