//! Live plots (egui_plot): tracking errors and torques per joint over a scrolling
//! window, q against q_d, the sliding surface, the disturbance. The buffer is bounded.

pub(super) mod axis_ticks;
pub mod buffer;
pub(super) mod comparison_table;
pub mod controls;
pub(super) mod hardware;
pub(super) mod panel;
pub(super) mod series;
pub mod timeline;
pub mod values;

use egui::{Color32, Ui};
use egui_plot::{Legend, Line};

use crate::sim::{JOINT_NAMES, N, Sample};

use crate::app::panels::UiSettings;
pub use crate::app::plots::buffer::{MAX_WINDOW_S, PlotBuffer};
use crate::app::plots::comparison_table::color32;
pub use crate::app::plots::comparison_table::{TrackView, comparison_table_ui};
pub use crate::app::plots::controls::NARROW_PANEL;
use crate::app::plots::controls::plot_controls;
pub use crate::app::plots::series::{JointLayout, PlotFileRequest};
use crate::app::plots::series::{
    SMALL_MULTIPLE_PT, X_AXIS_PT, aligned_y, columns_for, cursor_line, joint_plot, series,
    time_plot,
};
pub use crate::app::plots::values::{nearest_sample, nice_step, plot_csv, readout, run_line_style};
pub use crate::app::style::colors::JOINT_COLORS;

/// The narrowest a plot is laid out, points: narrower, the plots stack.
pub const MIN_PLOT_WIDTH: f32 = 170.0;
/// Room left right of each plot, in points, for the half of its last time label that
/// lies past its frame.
const LABEL_MARGIN: f32 = 10.0;
/// Below this height left for the controls and the plots, in points, the controls
/// fold under a header.
pub const SHORT_PANEL: f32 = 240.0;
/// The plots panel's contents (the timeline, then [`plots_ui`]) in one vertical
/// scroll that fills the panel. Where a plot with its three labels is taller than what
/// the panel leaves it, the whole panel scrolls, so that each plot can be scrolled
/// into it whole: at UI scale 2.0 a 1024x640 window is 512x320 points, and its
/// 160-point plots panel held the timeline and the folded headers above a plots row
/// shorter than one plot.
pub fn panel_scroll<R>(ui: &mut Ui, contents: impl FnOnce(&mut Ui) -> R) -> R {
    // bars beside the contents, not floating over them: the plots row's bar lay over
    // the plots' time axes at UI scale 2.0
    ui.spacing_mut().scroll = egui::style::ScrollStyle::solid();
    egui::ScrollArea::vertical()
        .id_salt("plots panel")
        .auto_shrink([false, false])
        .show(ui, contents)
        .inner
}

/// What the plots are drawn against in a frame, from the configuration being edited
/// and the timeline (passed to [`plots_ui`], never saved with the settings).
#[derive(Clone, Debug)]
pub struct PlotContext {
    /// The sole the feasibility plot draws the centre of pressure against.
    pub foot: crate::sim::FeasibilityParams,
    /// The actuators the torque-speed plot draws the envelope of.
    pub actuators: crate::sim::ActuatorParams,
    /// The plant's first moments μⱼ with leg A and with leg B on the ground, that the
    /// estimates plot holds the adaptive law's estimates against (zero where the plant
    /// does not build).
    pub plant_first_moments: [[f64; N]; 2],
    /// The model's link lengths, m, that turn an estimate into first moments.
    pub link_lengths_m: [f64; N],
    /// The timeline's cursor, drawn on every plot while scrubbing.
    pub time_cursor: Option<f64>,
    /// The model and plant the first moments are of (they are worked out again only
    /// when these change, not every frame).
    moments_of: Option<(crate::sim::ModelParams, crate::sim::PlantParams)>,
}

impl Default for PlotContext {
    /// The paper's default case's, no cursor; the first moments worked out on the first
    /// [`PlotContext::update`].
    fn default() -> Self {
        Self {
            foot: Default::default(),
            actuators: Default::default(),
            plant_first_moments: [[0.0; N]; 2],
            link_lengths_m: crate::sim::ModelParams::default()
                .links()
                .map(|k| k.length_m),
            time_cursor: None,
            moments_of: None,
        }
    }
}

impl PlotContext {
    /// This frame's context: `config`'s sole, actuators and links, and the cursor.
    pub fn update(&mut self, config: &crate::sim::Config, time_cursor: Option<f64>) {
        self.foot = config.feasibility;
        self.actuators = config.actuators;
        self.link_lengths_m = config.model.links().map(|k| k.length_m);
        self.time_cursor = time_cursor;
        let of = (config.model, config.plant);
        if self.moments_of != Some(of) {
            self.plant_first_moments = plant_first_moments(config);
            self.moments_of = Some(of);
        }
    }
}

/// The plots panel; with compared runs, their curves are overlaid in their colours and
/// a live table compares them.
pub fn plots_ui(
    ui: &mut Ui,
    buffer: &PlotBuffer,
    main: Option<&TrackView<'_>>,
    others: &[TrackView<'_>],
    settings: &mut UiSettings,
    context: &PlotContext,
) -> Option<PlotFileRequest> {
    // the panel keeps its size only if its contents fill it: they are laid out in
    // what is left, and a panel shrinks to its contents
    ui.set_min_height(ui.available_height());
    // the plots are sized from the panel's width, not from what a row above took
    let panel_width = ui.available_width();
    let mut all: Vec<&TrackView<'_>> = main.into_iter().collect();
    all.extend(others.iter());
    live_table(ui, &all, settings);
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
        runs_legend(ui, &all);
    }
    let points = buffer.window(settings.plot_window_s);
    // with comparisons: one colour per run (main first), the same joints for all
    let overlay: Vec<(String, Color32, Vec<&Sample>)> = if others.is_empty() {
        Vec::new()
    } else {
        all.iter()
            .map(|t| {
                (
                    t.label.clone(),
                    color32(t.color),
                    t.buffer.window(settings.plot_window_s),
                )
            })
            .collect()
    };
    let title_h = ui.text_style_height(&egui::TextStyle::Body) + ui.spacing().item_spacing.y;
    // tall enough for three labels on a plot's y axis ([`aligned_y`]): on a shorter
    // panel (two compared runs in presenter mode at 1024x640 left 40 points, and two
    // labels) the panel scrolls down ([`panel_scroll`])
    let least = title_h + X_AXIS_PT + SMALL_MULTIPLE_PT + 4.0;
    let height = (ui.available_height() - 2.0).max(least);
    let gap = ui.spacing().item_spacing.x;
    let (width, pitch_gap) = row_widths(panel_width, gap);
    let row = PlotRow {
        points: &points,
        overlay: &overlay,
        layout: if settings.per_joint_plots {
            JointLayout::PerJoint
        } else {
            JointLayout::Shared
        },
        height: height - title_h,
        context,
    };
    let mut out = None;
    // sideways to the plots past the edge; the panel scrolls down to what is below
    // its edge ([`panel_scroll`])
    egui::ScrollArea::horizontal()
        .id_salt("plots row")
        .show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.spacing_mut().item_spacing.x = pitch_gap;
                ui.vertical(|ui| {
                    ui.set_width(width);
                    ui.add(egui::Label::new("Tracking error e = q − q_d").truncate());
                    let value = |s: &Sample, i: usize| s.error[i].to_degrees();
                    row.joints(ui, "error plot", "e [deg]", settings, value, &mut out);
                });
                ui.vertical(|ui| {
                    ui.set_width(width);
                    ui.add(egui::Label::new("Joint torque τ").truncate());
                    let value = |s: &Sample, i: usize| s.tau[i];
                    row.joints(ui, "torque plot", "τ [N·m]", settings, value, &mut out);
                });
                ui.vertical(|ui| {
                    ui.set_width(width);
                    third_plot(ui, &row, settings, &mut out);
                });
            });
        });
    out
}

/// The live table, each run's errors and effort so far: on a short panel (a projector
/// at 1024x640 in presenter mode) it starts folded, so that the plots keep their room.
fn live_table(ui: &mut Ui, all: &[&TrackView<'_>], settings: &mut UiSettings) {
    if all.is_empty() {
        return;
    }
    let roomy = ui.available_height() > 300.0;
    let unfold = std::mem::take(&mut settings.open_live_table);
    egui::CollapsingHeader::new("Live table")
        .id_salt("live table")
        .default_open(roomy)
        .open(unfold.then_some(true))
        .show(ui, |ui| {
            egui::ScrollArea::horizontal()
                .id_salt("comparison table scroll")
                .show(ui, |ui| comparison_table_ui(ui, all));
        });
}

/// Which line style is which run (the joints keep their colours).
fn runs_legend(ui: &mut Ui, all: &[&TrackView<'_>]) {
    ui.horizontal_wrapped(|ui| {
        ui.label("Runs:");
        for (k, t) in all.iter().enumerate() {
            ui.label(format!(
                "{} {}",
                ["———", "– – –", "·····", "- - -"][k % 4],
                t.label
            ));
        }
    });
}

/// A plot's width and the gap after it in a row `panel_width` wide: as many plots as
/// fit at a readable width (three, or fewer on a narrow panel) share the panel, and
/// the row scrolls sideways to the others, so that none is shown cut at the edge; 10
/// points are left on the right for the half of the last time label that lies past
/// the plot's frame (after each plot, so that the next one, scrolled to, starts past
/// the edge).
fn row_widths(panel_width: f32, gap: f32) -> (f32, f32) {
    let room = panel_width - LABEL_MARGIN;
    let pitch_gap = gap + LABEL_MARGIN;
    let fit = (((room + pitch_gap) / (MIN_PLOT_WIDTH + pitch_gap)).floor() as usize).clamp(1, 3);
    let width = ((room - (fit - 1) as f32 * pitch_gap) / fit as f32).max(MIN_PLOT_WIDTH);
    (width, pitch_gap)
}

/// What the plots of a row share: the main run's samples in the window, the compared
/// runs', the joints' layout and the plots' height (under their titles).
struct PlotRow<'a> {
    points: &'a [&'a Sample],
    overlay: &'a [(String, Color32, Vec<&'a Sample>)],
    layout: JointLayout,
    height: f32,
    /// What the plots are drawn against this frame.
    context: &'a PlotContext,
}

impl PlotRow<'_> {
    /// A plot of `value` for every joint shown.
    fn joints(
        &self,
        ui: &mut Ui,
        id: &str,
        y_label: &str,
        settings: &UiSettings,
        value: impl Fn(&Sample, usize) -> f64,
        out: &mut Option<PlotFileRequest>,
    ) {
        joint_plot(
            ui,
            id,
            y_label,
            self.points,
            &settings.joints_shown,
            value,
            self.height,
            self.overlay,
            self.layout,
            self.context.time_cursor,
            out,
        );
    }
}

/// The third plot, the one chosen: q against q_d, the sliding surface, feasibility,
/// the adaptive estimates, the commanded and applied torque, torque against speed, or
/// the disturbance.
fn third_plot(
    ui: &mut Ui,
    row: &PlotRow<'_>,
    settings: &UiSettings,
    out: &mut Option<PlotFileRequest>,
) {
    let (context, cursor) = (row.context, row.context.time_cursor);
    match settings.third_plot {
        0 => tracking_plot(ui, row, settings.tracking_joint.min(N - 1), cursor),
        1 => {
            ui.add(egui::Label::new("Sliding surface s = ė + 2λe + λ²∫e (eq. 42)").truncate());
            let value = |s: &Sample, i: usize| s.sliding_surface[i];
            row.joints(ui, "surface plot", "s [rad/s]", settings, value, out);
        }
        5 => crate::app::plots::hardware::command_plot(
            ui,
            row.points,
            settings.tracking_joint,
            cursor,
            row.height,
        ),
        6 => crate::app::plots::hardware::torque_speed_plot(
            ui,
            row.points,
            settings.tracking_joint,
            &context.actuators,
            row.height,
        ),
        4 => estimates_plot(
            ui,
            learning_run(row.points, row.overlay),
            &context.plant_first_moments,
            &context.link_lengths_m,
            cursor,
            row.height,
        ),
        3 => feasibility_plot(ui, row, &context.foot, cursor),
        _ => {
            ui.add(egui::Label::new("Disturbance τ_dist (eq. 50)").truncate());
            let value = |s: &Sample, i: usize| s.disturbance[i];
            row.joints(ui, "disturbance plot", "τ_dist [N·m]", settings, value, out);
        }
    }
}

/// Joint `j`'s q against q_d.
fn tracking_plot(ui: &mut Ui, row: &PlotRow<'_>, j: usize, cursor: Option<f64>) {
    let points = row.points;
    ui.add(egui::Label::new(format!("q{j} ({}) against q_d", JOINT_NAMES[j])).truncate());
    let columns = columns_for(ui);
    let values = points
        .iter()
        .flat_map(|s| [s.q_des[j].to_degrees(), s.q[j].to_degrees()]);
    let h = row.height;
    aligned_y(
        time_plot("tracking plot", "angle [deg]", h),
        values,
        h,
        true,
    )
    .legend(Legend::default())
    .show(ui, |p| {
        cursor_line(p, cursor);
        p.line(
            Line::new("q_d", series(points, columns, |s| s.q_des[j].to_degrees()))
                .color(Color32::from_gray(170))
                .width(2.5),
        );
        p.line(
            Line::new("q", series(points, columns, |s| s.q[j].to_degrees()))
                .color(JOINT_COLORS[j])
                .width(1.5),
        );
    });
}

/// Could a real foot hold it: the centre of pressure against the sole, and the friction
/// the ground must supply against μ.
fn feasibility_plot(
    ui: &mut Ui,
    row: &PlotRow<'_>,
    foot: &crate::sim::FeasibilityParams,
    cursor: Option<f64>,
) {
    let points = row.points;
    ui.add(egui::Label::new("Could a real foot hold it? CoP and |F_x|/F_y").truncate())
        .on_hover_text(controls::FEASIBILITY_HELP);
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
    let columns = columns_for(ui);
    let values = points
        .iter()
        .flat_map(|s| [s.cop_x_m, s.ground_reaction().friction_ratio().min(10.0)])
        .chain([-foot.heel_m, foot.toe_m, foot.friction_coefficient]);
    let h = row.height;
    let plot = time_plot("feasibility plot", "CoP [m], |F_x|/F_y", h);
    aligned_y(plot, values, h, true)
        .legend(Legend::default())
        .show(ui, |p| {
            cursor_line(p, cursor);
            let sole = Color32::from_rgb(150, 150, 160);
            p.line(limit("heel", -foot.heel_m, sole));
            p.line(limit("toe", foot.toe_m, sole));
            p.line(
                Line::new("CoP", series(points, columns, |s| s.cop_x_m))
                    .color(Color32::from_rgb(60, 200, 90))
                    .width(1.5),
            );
            let mu = Color32::from_rgb(230, 160, 40);
            p.line(limit("μ", foot.friction_coefficient, mu));
            p.line(
                Line::new(
                    "|F_x|/F_y",
                    series(points, columns, |s| {
                        s.ground_reaction().friction_ratio().min(10.0)
                    }),
                )
                .color(mu)
                .width(1.5),
            );
        });
}

/// The samples of the first run whose estimates move (an adaptive one): the main run,
/// or a compared one; the main run where none does.
fn learning_run<'a>(
    main: &'a [&'a Sample],
    overlay: &'a [(String, Color32, Vec<&'a Sample>)],
) -> &'a [&'a Sample] {
    let moves = |p: &[&Sample]| p.iter().any(|s| s.estimate != p[0].estimate);
    if moves(main) {
        return main;
    }
    overlay
        .iter()
        .map(|(_, _, p)| p.as_slice())
        .find(|p| moves(p))
        .unwrap_or(main)
}

/// The adaptive law's estimates μ̂ⱼ of the first moments (the constants of G, kg·m),
/// each in its link's colour, with the plant's value dashed in the same colour.
fn estimates_plot(
    ui: &mut Ui,
    points: &[&Sample],
    truth: &[[f64; N]; 2],
    lengths: &[f64; N],
    cursor: Option<f64>,
    height: f32,
) {
    use crate::sim::model::LINK_NAMES;
    ui.add(egui::Label::new("Estimates μ̂ (solid) against the plant's μ (dashed)").truncate());
    let leg = points.last().map_or(0, |s| s.stance_leg.min(1));
    let (t0, t1) = points
        .first()
        .zip(points.last())
        .map_or((0.0, 1.0), |(a, b)| (a.t_s, b.t_s.max(a.t_s + 1e-3)));
    let columns = columns_for(ui);
    let values = points
        .iter()
        .flat_map(|s| crate::sim::regressor::base_parameters(lengths, &s.estimate).first_moment)
        .chain(truth[leg]);
    aligned_y(
        time_plot("estimates plot", "μ [kg·m]", height),
        values,
        height,
        true,
    )
    .legend(Legend::default())
    .show(ui, |p| {
        cursor_line(p, cursor);
        for j in 0..N {
            let name = format!("μ{} {}", j + 1, LINK_NAMES[j]);
            p.line(
                Line::new(
                    name.clone(),
                    series(points, columns, |s| {
                        crate::sim::regressor::base_parameters(lengths, &s.estimate).first_moment[j]
                    }),
                )
                .color(JOINT_COLORS[j])
                .width(1.5),
            );
            p.line(
                Line::new(name, vec![[t0, truth[leg][j]], [t1, truth[leg][j]]])
                    .color(JOINT_COLORS[j])
                    .style(egui_plot::LineStyle::dashed_loose())
                    .width(1.5),
            );
        }
    });
}

/// The plant's first moments μⱼ with leg A and with leg B on the ground (zero where
/// the plant does not build: the panels say why).
fn plant_first_moments(config: &crate::sim::Config) -> [[f64; crate::sim::N]; 2] {
    let lengths = config.model.links().map(|k| k.length_m);
    let mut out = [[0.0; crate::sim::N]; 2];
    for (leg, plant) in [config.plant, config.plant.relabeled()].iter().enumerate() {
        if let Ok(p) = plant.build(&config.model) {
            let p = crate::sim::regressor::physical_parameters(&p);
            out[leg] = crate::sim::regressor::base_parameters(&lengths, &p).first_moment;
        }
    }
    out
}
