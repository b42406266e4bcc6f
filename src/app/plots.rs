//! Live plots (egui_plot): tracking errors and torques per joint over a scrolling
//! window, q against q_d, the sliding surface, the disturbance. The buffer is bounded.

use std::collections::VecDeque;

use egui::{Color32, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints};

use crate::sim::simulate::Sample;
use crate::sim::{JOINT_NAMES, N};

use super::panels::UiSettings;

/// Joint colours in the plots.
pub const JOINT_COLORS: [Color32; N] = [
    Color32::from_rgb(230, 85, 70),
    Color32::from_rgb(90, 180, 90),
    Color32::from_rgb(80, 150, 240),
    Color32::from_rgb(240, 180, 40),
    Color32::from_rgb(190, 100, 220),
];

/// Longest window kept, s.
pub const MAX_WINDOW_S: f64 = 60.0;

/// Points drawn per series at most (the buffer is decimated to this).
const MAX_POINTS: usize = 1200;

/// A bounded buffer of recent samples.
#[derive(Default)]
pub struct PlotBuffer {
    samples: VecDeque<Sample>,
}

impl PlotBuffer {
    /// Appends new samples and drops the ones older than [`MAX_WINDOW_S`].
    pub fn extend(&mut self, new: impl IntoIterator<Item = Sample>) {
        self.samples.extend(new);
        if let Some(last) = self.samples.back().map(|s| s.t_s) {
            while self
                .samples
                .front()
                .is_some_and(|s| s.t_s < last - MAX_WINDOW_S)
            {
                self.samples.pop_front();
            }
        }
    }

    /// Empties the buffer (on reset).
    pub fn clear(&mut self) {
        self.samples.clear();
    }

    /// Number of samples held.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Whether the buffer is empty.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// The samples in the last `window_s` seconds, decimated to at most MAX_POINTS.
    pub fn window(&self, window_s: f64) -> Vec<&Sample> {
        let Some(last) = self.samples.back().map(|s| s.t_s) else {
            return Vec::new();
        };
        let start = self.samples.partition_point(|s| s.t_s < last - window_s);
        let n = self.samples.len() - start;
        let stride = n.div_ceil(MAX_POINTS).max(1);
        self.samples.range(start..).step_by(stride).collect()
    }

    /// The samples of the current walking step (for the swing-tip path).
    pub fn current_step(&self) -> impl Iterator<Item = &Sample> {
        let step = self.samples.back().map(|s| s.step);
        let start = self
            .samples
            .iter()
            .rposition(|s| Some(s.step) != step)
            .map(|i| i + 1)
            .unwrap_or(0);
        self.samples.range(start..)
    }

    /// All samples held.
    pub fn iter(&self) -> impl Iterator<Item = &Sample> {
        self.samples.iter()
    }
}

fn series(points: &[&Sample], f: impl Fn(&Sample) -> f64) -> PlotPoints<'static> {
    PlotPoints::new(points.iter().map(|s| [s.t_s, f(s)]).collect())
}

fn joint_plot(
    ui: &mut Ui,
    id: &str,
    y_label: &str,
    points: &[&Sample],
    shown: &[bool; N],
    value: impl Fn(&Sample, usize) -> f64,
    height: f32,
) {
    Plot::new(id)
        .height(height)
        .x_axis_label("t [s]")
        .y_axis_label(y_label)
        .allow_scroll(false)
        .show(ui, |p| {
            for i in 0..N {
                if shown[i] {
                    p.line(
                        Line::new(
                            format!("q{i} {}", JOINT_NAMES[i]),
                            series(points, |s| value(s, i)),
                        )
                        .color(JOINT_COLORS[i])
                        .width(1.5),
                    );
                }
            }
        });
}

/// The plots panel.
pub fn plots_ui(ui: &mut Ui, buffer: &PlotBuffer, settings: &mut UiSettings) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Joints:");
        for i in 0..N {
            ui.checkbox(
                &mut settings.joints_shown[i],
                egui::RichText::new(format!("q{i} {}", JOINT_NAMES[i])).color(JOINT_COLORS[i]),
            )
            .on_hover_text(format!("Show q{i} ({}) in the plots", JOINT_NAMES[i]));
        }
        ui.separator();
        ui.add(
            egui::Slider::new(&mut settings.plot_window_s, 1.0..=MAX_WINDOW_S)
                .text("window [s]")
                .logarithmic(true),
        )
        .on_hover_text("How many seconds the plots show");
        ui.separator();
        egui::ComboBox::from_label("third plot")
            .selected_text(
                ["q vs q_d", "sliding surface s", "disturbance τ_dist"][settings.third_plot.min(2)],
            )
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut settings.third_plot, 0, "q vs q_d");
                ui.selectable_value(&mut settings.third_plot, 1, "sliding surface s");
                ui.selectable_value(&mut settings.third_plot, 2, "disturbance τ_dist");
            });
        if settings.third_plot == 0 {
            egui::ComboBox::from_label("joint")
                .selected_text(format!(
                    "q{} {}",
                    settings.tracking_joint,
                    JOINT_NAMES[settings.tracking_joint.min(N - 1)]
                ))
                .show_ui(ui, |ui| {
                    for i in 0..N {
                        ui.selectable_value(
                            &mut settings.tracking_joint,
                            i,
                            format!("q{i} {}", JOINT_NAMES[i]),
                        );
                    }
                });
        }
    });
    let points = buffer.window(settings.plot_window_s);
    let height = (ui.available_height() - 8.0).max(80.0);
    let width = ui.available_width() / 3.0 - 8.0;
    ui.horizontal(|ui| {
        ui.vertical(|ui| {
            ui.set_width(width);
            ui.label("Tracking error e = q − q_d");
            joint_plot(
                ui,
                "error plot",
                "e [deg]",
                &points,
                &settings.joints_shown,
                |s, i| s.error[i].to_degrees(),
                height - 18.0,
            );
        });
        ui.vertical(|ui| {
            ui.set_width(width);
            ui.label("Joint torque τ");
            joint_plot(
                ui,
                "torque plot",
                "τ [N·m]",
                &points,
                &settings.joints_shown,
                |s, i| s.tau[i],
                height - 18.0,
            );
        });
        ui.vertical(|ui| {
            ui.set_width(width);
            match settings.third_plot {
                0 => {
                    let j = settings.tracking_joint.min(N - 1);
                    ui.label(format!("q{j} ({}) against q_d", JOINT_NAMES[j]));
                    Plot::new("tracking plot")
                        .legend(Legend::default())
                        .height(height - 18.0)
                        .x_axis_label("t [s]")
                        .y_axis_label("angle [deg]")
                        .allow_scroll(false)
                        .show(ui, |p| {
                            p.line(
                                Line::new("q_d", series(&points, |s| s.q_des[j].to_degrees()))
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
                    ui.label("Sliding surface s = ė + 2λe + λ²∫e (eq. 42)");
                    joint_plot(
                        ui,
                        "surface plot",
                        "s [rad/s]",
                        &points,
                        &settings.joints_shown,
                        |s, i| s.sliding_surface[i],
                        height - 18.0,
                    );
                }
                _ => {
                    ui.label("Disturbance τ_dist (eq. 50)");
                    joint_plot(
                        ui,
                        "disturbance plot",
                        "τ_dist [N·m]",
                        &points,
                        &settings.joints_shown,
                        |s, i| s.disturbance[i],
                        height - 18.0,
                    );
                }
            }
        });
    });
}
