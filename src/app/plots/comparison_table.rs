//! The live comparison table of the plots panel, and [`TrackView`]: one run as the
//! plots see it.

use egui::{Color32, Ui};

use crate::sim::{MetricsAccumulator, N};

use crate::app::plots::buffer::PlotBuffer;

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

pub(in crate::app) fn color32(c: [f32; 4]) -> Color32 {
    Color32::from_rgb(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
    )
}

/// The table's headers after the joints' errors, and what each measures (its tooltip).
const HEADER_HELP: [(&str, &str); 6] = [
    (
        "max |e| °",
        "The largest tracking error of any joint so far, degrees",
    ),
    (
        "RMS τ N·m",
        "Root mean square of the torque vector |τ| so far",
    ),
    (
        "chatter N·m/s",
        "How much the torques swing: each joint's total variation of τ per second, summed \
         over the joints (SMC with sign() chatters)",
    ),
    (
        "peak P W",
        "The largest mechanical power of the joints at one instant, |Σ τᵢ q̇ᵢ|",
    ),
    ("energy J", "The actuators' energy so far, ∫ Σ |τᵢ q̇ᵢ| dt"),
    ("status", "Walking, finished, or why the run stopped"),
];

/// The live comparison table: max and RMS error per joint and effort so far.
pub fn comparison_table_ui(ui: &mut Ui, tracks: &[&TrackView<'_>]) {
    egui::Grid::new("comparison table")
        .striped(true)
        .spacing([12.0, 2.0])
        .show(ui, |ui| {
            // every header says what it measures (issue 36, usability 5)
            ui.strong("run")
                .on_hover_text("The main run first, then the runs beside it, in their colours");
            for i in 0..N {
                ui.strong(format!("RMS e{i} °")).on_hover_text(format!(
                    "Root mean square of the tracking error of q{i} ({}) so far, degrees",
                    crate::sim::JOINT_NAMES[i]
                ));
            }
            for (header, what) in HEADER_HELP {
                ui.strong(header).on_hover_text(what);
            }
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
