//! The Run history window (Tools › Run history, H): the list of closed runs with A/B
//! picks, Restore and Re-run, the A/B parameter diff, metric deltas and overlay, and
//! Save / Load of a folder ([`crate::app::recording::history`] holds the runs and the files).

use crate::app::status_message::MessageKind;
use crate::sim::N;

use crate::app::recording::history::{Entry, History, METRICS, config_diff, load_dir, save_dir};
use crate::app::windows::window::{AppRequest, AppWindow, WindowContext};

/// What the history window shows: the two entries held against each other, the
/// joint of the overlay, and the folder to save to or load from.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HistoryView {
    /// Entry A.
    pub a: Option<u64>,
    /// Entry B.
    pub b: Option<u64>,
    /// The overlay's joint.
    pub joint: usize,
    /// The folder typed for Save / Load.
    pub folder: String,
}

/// What the history window asks of the app.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HistoryAction {
    /// Put entry `id`'s parameters in the panels (the run goes on with them).
    Restore(u64),
    /// Restore entry `id` and walk it again from the start.
    Rerun(u64),
    /// Save every entry to the folder.
    Save,
    /// Load the folder's entries.
    Load,
    /// Forget every entry.
    Clear,
}

/// The history window's contents: the list (pick A and B, restore, re-run), then for
/// A and B their parameter diff, metric deltas and the overlay of one joint's error.
pub fn history_ui(
    ui: &mut egui::Ui,
    history: &History,
    view: &mut HistoryView,
) -> Option<HistoryAction> {
    use egui::RichText;
    let mut action = folder_row(ui, view);
    if history.is_empty() {
        ui.weak("No closed runs yet: a reset or a parameter change closes the current run into this list (runs under 0.5 s are not kept).");
        return action;
    }
    if let Some(a) = runs_list(ui, history, view) {
        action = Some(a);
    }
    let (Some(a), Some(b)) = (
        view.a.and_then(|id| history.get(id)),
        view.b.and_then(|id| history.get(id)),
    ) else {
        ui.weak("Pick A and B to compare two runs.");
        return action;
    };
    ui.separator();
    ui.label(RichText::new(format!("A #{}  against  B #{}", a.id, b.id)).strong());
    diff_table(ui, a, b);
    ui.add_space(4.0);
    metrics_table(ui, a, b);
    error_overlay(ui, a, b, view);
    action
}

/// The folder row: the folder typed, and Save, Load and Clear.
fn folder_row(ui: &mut egui::Ui, view: &mut HistoryView) -> Option<HistoryAction> {
    let mut action = None;
    ui.horizontal(|ui| {
        let label = ui.label("Folder");
        ui.add(egui::TextEdit::singleline(&mut view.folder).desired_width(260.0))
            .labelled_by(label.id);
        if ui
            .button("Save")
            .on_hover_text("index.csv, and a preset and a trace per run")
            .clicked()
        {
            action = Some(HistoryAction::Save);
        }
        if ui.button("Load").clicked() {
            action = Some(HistoryAction::Load);
        }
        if ui.button("Clear").clicked() {
            action = Some(HistoryAction::Clear);
        }
    });
    action
}

/// The closed runs, newest first: pick A and B, restore, re-run.
fn runs_list(
    ui: &mut egui::Ui,
    history: &History,
    view: &mut HistoryView,
) -> Option<HistoryAction> {
    let mut action = None;
    ui.separator();
    egui::ScrollArea::vertical()
        .id_salt("history list")
        .max_height(180.0)
        .show(ui, |ui| {
            egui::Grid::new("history grid")
                .striped(true)
                .show(ui, |ui| {
                    ui.strong("A");
                    ui.strong("B");
                    ui.strong("#");
                    ui.strong("run");
                    ui.strong("s");
                    ui.strong("Σ RMS e [°]").on_hover_text(
                        "The sum over the joints of each joint's RMS tracking error",
                    );
                    ui.strong("chatter");
                    ui.strong("");
                    ui.end_row();
                    for e in history.entries().rev() {
                        ui.radio_value(&mut view.a, Some(e.id), "")
                            .on_hover_text(format!("hold #{} as A", e.id));
                        ui.radio_value(&mut view.b, Some(e.id), "")
                            .on_hover_text(format!("hold #{} as B", e.id));
                        ui.label(format!("{}", e.id));
                        ui.label(&e.label);
                        ui.monospace(format!("{:.1}", e.duration_s));
                        ui.monospace(format!("{:.3}", e.metrics[N]));
                        ui.monospace(format!("{:.0}", e.metrics[N + 3]));
                        ui.horizontal(|ui| {
                            if ui
                                .small_button(format!("Restore #{}", e.id))
                                .on_hover_text("Its parameters into the panels; the run goes on")
                                .clicked()
                            {
                                action = Some(HistoryAction::Restore(e.id));
                            }
                            if ui
                                .small_button(format!("Re-run #{}", e.id))
                                .on_hover_text("Its parameters, from the start")
                                .clicked()
                            {
                                action = Some(HistoryAction::Rerun(e.id));
                            }
                        });
                        ui.end_row();
                    }
                });
        });
    action
}

/// The preset keys in which A and B differ, with both values.
fn diff_table(ui: &mut egui::Ui, a: &Entry, b: &Entry) {
    let diff = config_diff(&a.config, &b.config);
    if diff.is_empty() {
        ui.label("Same parameters.");
    } else {
        egui::Grid::new("history diff")
            .striped(true)
            .show(ui, |ui| {
                ui.strong("parameter");
                ui.strong("A");
                ui.strong("B");
                ui.end_row();
                for (k, va, vb) in &diff {
                    ui.monospace(k);
                    ui.monospace(va);
                    ui.monospace(vb);
                    ui.end_row();
                }
            });
    }
}

/// Every metric of A and B, B − A and the change in % ([`compared_metric`]).
fn metrics_table(ui: &mut egui::Ui, a: &Entry, b: &Entry) {
    egui::Grid::new("history metrics")
        .striped(true)
        .show(ui, |ui| {
            ui.strong("metric");
            ui.strong("A");
            ui.strong("B");
            ui.strong("B − A");
            ui.strong("%");
            ui.end_row();
            for i in 0..METRICS.len() {
                let (label, x, y) = compared_metric(a, b, i);
                ui.label(label);
                ui.monospace(format!("{x:.4}"));
                ui.monospace(format!("{y:.4}"));
                ui.monospace(crate::app::style::number_text::signed(y - x, 4));
                ui.monospace(if x != 0.0 {
                    format!("{:+.1}", 100.0 * (y - x) / x.abs())
                } else {
                    "-".into()
                });
                ui.end_row();
            }
        });
}

/// One joint's error, A solid in the joint's colour, B dashed in its own.
fn error_overlay(ui: &mut egui::Ui, a: &Entry, b: &Entry, view: &mut HistoryView) {
    ui.horizontal(|ui| {
        ui.label("Overlay: error of");
        egui::ComboBox::from_label("joint")
            .selected_text(format!(
                "q{} {}",
                view.joint,
                crate::sim::JOINT_NAMES[view.joint.min(N - 1)]
            ))
            .show_ui(ui, |ui| {
                for i in 0..N {
                    ui.selectable_value(
                        &mut view.joint,
                        i,
                        format!("q{i} {}", crate::sim::JOINT_NAMES[i]),
                    );
                }
            });
    });
    let j = view.joint.min(N - 1);
    // A in the joint's colour, B in its own (and dashed)
    let dark = ui.visuals().dark_mode;
    let colors = [
        crate::app::style::colors::JOINT_COLORS[j],
        crate::app::style::colors::run_b_color(dark),
    ];
    let line = |e: &Entry, k: usize| {
        egui_plot::Line::new(
            format!("{} #{}", ["A", "B"][k], e.id),
            egui_plot::PlotPoints::new(
                e.trace
                    .iter()
                    .map(|p| [p.t_s, p.error[j].to_degrees()])
                    .collect(),
            ),
        )
        .color(colors[k])
        .style(crate::app::plots::run_line_style(k))
        .width(1.5)
    };
    let y_label = format!("e{j} [deg]");
    crate::app::plots::series::labelled_plot(
        "history overlay",
        "t since the run's start [s]",
        &y_label,
        180.0,
    )
    .legend(egui_plot::Legend::default())
    .show(ui, |p| {
        p.line(line(a, 0));
        p.line(line(b, 1));
    });
}

/// Tools > Run history (H): what it shows and whether it is open.
pub(in crate::app) struct HistoryWindow {
    open: bool,
    view: HistoryView,
}

impl HistoryWindow {
    /// A closed window whose Save / Load folder is `folder`.
    pub(in crate::app) fn new(folder: String) -> Self {
        Self {
            open: false,
            view: HistoryView {
                folder,
                ..Default::default()
            },
        }
    }
}

impl AppWindow for HistoryWindow {
    fn title(&self) -> &str {
        "Run history"
    }

    fn is_open(&self) -> bool {
        self.open
    }

    fn set_open(&mut self, open: bool) {
        self.open = open;
    }

    /// The Run history window, when open (H toggles it).
    fn ui(&mut self, ctx: &egui::Context, app: &mut WindowContext<'_>) {
        let mut open = self.open;
        let mut action = None;
        egui::Window::new(self.title())
            .constrain_to(app.area)
            .open(&mut open)
            .default_width(640.0)
            .default_height(ctx.content_rect().height() * 0.7)
            .max_height(ctx.content_rect().height() * 0.85)
            .show(ctx, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    action = history_ui(ui, app.history, &mut self.view);
                });
            });
        self.open = open;
        match action {
            Some(HistoryAction::Restore(id)) | Some(HistoryAction::Rerun(id)) => {
                let Some(e) = app.history.get(id) else {
                    return;
                };
                let mut config = e.config.clone();
                if app.settings.endless {
                    config.simulation.steps = crate::app::sim_link::ENDLESS_STEPS;
                }
                if action == Some(HistoryAction::Rerun(id)) {
                    app.requests.push(AppRequest::LoadConfig(
                        Box::new(config),
                        format!("run #{id} from the history"),
                    ));
                    app.requests.push(AppRequest::Play);
                } else {
                    app.requests.push(AppRequest::SetConfig(Box::new(config)));
                    app.say(
                        format!("restored the parameters of run #{id}"),
                        MessageKind::Information,
                    );
                }
            }
            Some(HistoryAction::Save) => {
                let dir = std::path::PathBuf::from(self.view.folder.trim());
                match save_dir(&dir, app.history.entries()) {
                    Ok(n) => app.say(
                        format!("saved {n} runs to {}", dir.display()),
                        MessageKind::Information,
                    ),
                    Err(e) => app.say(
                        format!("cannot save the history: {e:#}"),
                        MessageKind::Error,
                    ),
                }
            }
            Some(HistoryAction::Load) => {
                let dir = std::path::PathBuf::from(self.view.folder.trim());
                match load_dir(&dir) {
                    Ok(entries) => {
                        let n = entries.len();
                        for e in entries {
                            let id = app.history.next_id();
                            app.history.push(Entry { id, ..e });
                        }
                        app.say(
                            format!("loaded {n} runs from {}", dir.display()),
                            MessageKind::Information,
                        );
                    }
                    Err(e) => app.say(
                        format!("cannot load the history: {e:#}"),
                        MessageKind::Error,
                    ),
                }
            }
            Some(HistoryAction::Clear) => {
                app.history.clear();
                self.view.a = None;
                self.view.b = None;
            }
            None => {}
        }
    }
}

/// Row `i` of the A/B table: its label as the app names the metric ("Σ RMS e [°]", not
/// `rms_e`), and A's and B's values. The energy is compared per step (its total over
/// the steps each run walked, T_c apart): a 27.5 s run against a 6.2 s one read
/// "−76.9 %" of totals (issue 36, usability 2).
pub fn compared_metric(a: &Entry, b: &Entry, i: usize) -> (String, f64, f64) {
    let (name, unit) = METRICS[i];
    if name == "energy" {
        let per_step = |e: &Entry| {
            let steps = e.duration_s / e.config.gait.period_s();
            if steps > 0.0 {
                e.metrics[i] / steps
            } else {
                f64::NAN
            }
        };
        return (
            format!("energy per step [{unit}]"),
            per_step(a),
            per_step(b),
        );
    }
    let label = crate::app::style::metric_text::metric_shown(name).label;
    let unit = if unit == "deg" { "°" } else { unit };
    (format!("{label} [{unit}]"), a.metrics[i], b.metrics[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(duration_s: f64, energy_j: f64) -> Entry {
        let mut metrics = [0.0; METRICS.len()];
        metrics[N] = 0.25;
        metrics[METRICS.len() - 1] = energy_j;
        Entry {
            id: 1,
            label: String::new(),
            config: crate::sim::Config::default(),
            duration_s,
            metrics,
            trace: Vec::new(),
        }
    }

    /// The A/B table names the sum as the app does and compares the energy per step:
    /// 27.5 s at 500 J against 6.2 s at 115.6 J (T_c = 1 s) is 18.2 J against
    /// 18.6 J a step (+2.5 %), not −76.9 %.
    #[test]
    fn runs_of_different_lengths_compare_their_energy_per_step() {
        let (a, b) = (entry(27.5, 500.0), entry(6.2, 115.6));
        assert_eq!(a.config.gait.period_s(), 1.0);
        let labels: Vec<String> = (0..METRICS.len())
            .map(|i| compared_metric(&a, &b, i).0)
            .collect();
        assert_eq!(labels[N], "Σ RMS e [°]");
        assert_eq!(labels[0], "RMS e0 [°]");
        assert!(labels.iter().all(|l| !l.contains("rms_e")), "{labels:?}");
        let (label, x, y) = compared_metric(&a, &b, METRICS.len() - 1);
        assert_eq!(label, "energy per step [J]");
        assert!((x - 500.0 / 27.5).abs() < 1e-12, "{x}");
        assert!((y - 115.6 / 6.2).abs() < 1e-12, "{y}");
        assert!(
            compared_metric(&entry(0.0, 1.0), &b, METRICS.len() - 1)
                .1
                .is_nan()
        );
    }
}
