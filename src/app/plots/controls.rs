//! The plots panel's controls: the joints shown, the time window, one plot per joint,
//! the third plot and its joint, laid out in rows that wrap whole widgets so that
//! nothing runs past a narrow panel's edge.

use egui::Ui;

use crate::sim::{JOINT_NAMES, N};

use crate::app::panels::UiSettings;
use crate::app::plots::buffer::MAX_WINDOW_S;
use crate::app::style::colors::JOINT_COLORS;

/// What the ground-reaction overlay shows, in two sentences.
pub const FEASIBILITY_HELP: &str = "The arrow is the force the ground must exert on the stance foot (F = M a_com − M g): \
a real foot can only push, and only within friction (|F_x| ≤ μ F_y), so the arrow turns red when it pulls or leans too far. \
The dot is the centre of pressure the ankle torque needs (x_cop = −τ_ankle / F_y), and the bar is the sole: \
outside it, red, a real foot would tip over its heel or toe (the model's foot is pinned; this says whether it needs to be).";

/// Below this width, in points, the plots panel names the joints by number only.
pub const NARROW_PANEL: f32 = 560.0;

/// In a wrapping row, adds a compound widget (a slider with its value and label, a
/// combo box with its label) so that it moves to the next row as a whole when it would
/// not fit. egui wraps a single widget, but lays a compound one out in what is left of
/// the row and lets it run past the panel's edge (at 1024x640 the plot window's slider
/// was cut, and the row widened what the plots below were sized from). The widget's
/// width is the one it had in the last frame.
fn keep_together<R>(ui: &mut Ui, id: &str, add: impl FnOnce(&mut Ui) -> R) -> R {
    let key = ui.make_persistent_id(("keep together", id));
    let width: Option<f32> = ui.data(|d| d.get_temp(key));
    let at_row_start = ui.cursor().min.x <= ui.max_rect().min.x + 0.5;
    if let Some(w) = width
        && !at_row_start
        && ui.available_size_before_wrap().x < w
    {
        ui.end_row();
    }
    let x0 = ui.cursor().min.x;
    let inner = add(ui);
    let w = ui.cursor().min.x - x0 - ui.spacing().item_spacing.x;
    if w > 0.0 {
        ui.data_mut(|d| d.insert_temp(key, w));
    }
    inner
}

/// The plots' controls: the joints shown, the time window, one plot per joint, the
/// third plot and its joint. On a narrow panel (presenter mode on a projector: 446
/// points at 1024x640) the joints go by number, their names on hover, so that the
/// controls take fewer rows.
pub fn plot_controls(ui: &mut Ui, settings: &mut UiSettings, panel_width: f32) {
    let short_names = panel_width < NARROW_PANEL;
    ui.horizontal_wrapped(|ui| {
        ui.label("Joints:");
        for i in 0..N {
            let name = if short_names {
                format!("q{i}")
            } else {
                format!("q{i} {}", JOINT_NAMES[i])
            };
            ui.checkbox(
                &mut settings.joints_shown[i],
                egui::RichText::new(name).color(JOINT_COLORS[i]),
            )
            .on_hover_text(format!("Show q{i} ({}) in the plots", JOINT_NAMES[i]));
        }
        ui.separator();
        keep_together(ui, "plot window", |ui| {
            ui.add(
                egui::Slider::new(&mut settings.plot_window_s, 1.0..=MAX_WINDOW_S)
                    .text("window [s]")
                    .logarithmic(true),
            )
            .on_hover_text("How many seconds the plots show");
        });
        ui.checkbox(&mut settings.per_joint_plots, "one plot per joint")
            .on_hover_text(
                "Each joint in its own small plot on its own scale: a 10 N·m switching \
                 is as visible as the ankle's 300 N·m",
            );
        ui.separator();
        keep_together(ui, "third plot", |ui| {
            egui::ComboBox::from_label("third plot")
                .selected_text(
                    [
                        "q vs q_d",
                        "sliding surface s",
                        "disturbance τ_dist",
                        "feasibility (CoP, friction)",
                        "estimates (adaptive)",
                        "τ command vs applied",
                        "torque vs speed",
                    ][settings.third_plot.min(6)],
                )
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut settings.third_plot, 0, "q vs q_d");
                    ui.selectable_value(&mut settings.third_plot, 1, "sliding surface s");
                    ui.selectable_value(&mut settings.third_plot, 2, "disturbance τ_dist");
                    ui.selectable_value(&mut settings.third_plot, 3, "feasibility (CoP, friction)")
                        .on_hover_text(FEASIBILITY_HELP);
                    ui.selectable_value(&mut settings.third_plot, 4, "estimates (adaptive)")
                        .on_hover_text(
                            "The adaptive law's estimates of the first moments μ (the \
                             constants of G), each against the plant's value, dashed",
                        );
                    ui.selectable_value(&mut settings.third_plot, 5, "τ command vs applied")
                        .on_hover_text(
                            "A sampled controller's held command against the torque the \
                             joint gets (Hardware panel)",
                        );
                    ui.selectable_value(&mut settings.third_plot, 6, "torque vs speed")
                        .on_hover_text("One joint's τ against q̇, inside its motor envelope");
                });
        });
        if matches!(settings.third_plot, 0 | 5 | 6) {
            keep_together(ui, "tracked joint", |ui| {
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
            });
        }
    });
}
