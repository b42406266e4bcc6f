//! The menu bar (File, Paper, View, Tools, Help) and the report it can generate on a background
//! thread, with its progress window.

use crate::app::sim_link::messages::{Comparison, OwnGait};
use crate::app::status_message::MessageKind;
use std::path::PathBuf;

use crate::sim::{Config, ControllerKind};

use crate::app::GaitlabApp;
use crate::app::files::save_paths::FileAction;
use crate::app::style::apply_theme;
use crate::app::windows::window::AppWindow;

impl GaitlabApp {
    /// Starts `gaitlab reproduce` into `out` on a background thread.
    pub fn start_report(&mut self, ctx: &egui::Context, out: PathBuf) {
        if let Err(e) = self.windows.report.start(ctx, out) {
            self.say(e.to_string(), MessageKind::Error);
        }
    }

    pub(super) fn menu_bar(&mut self, ui: &mut egui::Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| self.file_menu(ui));
            ui.menu_button("Paper", |ui| self.paper_menu(ui));
            // the View menu stays open on a click inside it: its checkboxes and the UI
            // scale's field (a click to type into it closed the menu) are edited there
            egui::containers::menu::MenuButton::new("View")
                .config(
                    egui::containers::menu::MenuConfig::new()
                        .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside),
                )
                .ui(ui, |ui| self.view_menu(ui));
            ui.menu_button("Tools", |ui| {
                tools_menu(ui, &mut self.windows, &self.link.config)
            });
            ui.menu_button("Help", |ui| help_menu(ui, &mut self.windows));
        });
    }

    fn file_menu(&mut self, ui: &mut egui::Ui) {
        let quick = "Ctrl+S / Ctrl+E save at once, no dialog: beside the last file, numbered on";
        if ui
            .button("Save screenshot…  (Ctrl+S)")
            .on_hover_text(quick)
            .clicked()
        {
            self.menu_file(ui.ctx(), FileAction::WindowPng);
        }
        if ui.button("Save viewport image…").clicked() {
            self.menu_file(ui.ctx(), FileAction::ViewportPng);
        }
        if ui
            .button("Export animation…")
            .on_hover_text("An animated GIF of the walk, with the overlays that are on")
            .clicked()
        {
            self.windows.animation.set_open(true);
        }
        if ui
            .button("Export CSV…  (Ctrl+E)")
            .on_hover_text("In compare mode, one CSV per run (the run's name in the file name)")
            .clicked()
        {
            self.menu_file(ui.ctx(), FileAction::Csv);
        }
        ui.separator();
        if ui.button("Open preset…").clicked() {
            self.menu_open_preset(true);
        }
        if ui.button("Save preset…").clicked() {
            self.menu_file(ui.ctx(), FileAction::SavePreset);
        }
        if ui
            .button("Import gait…")
            .on_hover_text(
                "Walk a person's gait: a CSV of clinical joint angles over one cycle \
                 (cycle_pct, hip_flexion_deg, knee_flexion_deg; see the user guide)",
            )
            .clicked()
        {
            self.menu_file(ui.ctx(), FileAction::ImportGait);
        }
        if ui.button("Paths (no file dialog)…").clicked() {
            self.open_paths_window(FileAction::WindowPng);
        }
    }

    fn paper_menu(&mut self, ui: &mut egui::Ui) {
        for (name, label) in [
            ("case1", "Case 1: CTC, no disturbance"),
            ("case2-ctc", "Case 2: CTC under disturbance"),
            ("case2-smc", "Case 2: SMC, boundary layer"),
            ("case2-smc-sign", "Case 2: SMC, sign()"),
        ] {
            if ui.button(label).clicked() {
                match Config::preset(name) {
                    Ok(c) => self.load_config(c, label),
                    Err(e) => self.say(e.to_string(), MessageKind::Error),
                }
            }
        }
        ui.separator();
        if ui
            .button("Lab: CTC vs SMC with a 20 kg pack")
            .on_hover_text(
                "Case 1's gait, a 20 kg pack the controllers do not know about, CTC beside SMC",
            )
            .clicked()
        {
            let mut c = Config::default();
            c.plant.payload_kg = 20.0;
            c.plant.payload_height_m = 0.5;
            self.load_config(c.clone(), "CTC vs SMC with a 20 kg pack");
            let mut smc = c.controller;
            smc.kind = ControllerKind::SmcBoundaryLayer;
            self.set_comparisons(vec![Comparison::law("SMC boundary layer", smc)]);
        }
        if ui
            .button("Lab: the paper's gait vs a person's")
            .on_hover_text(
                "A person's measured gait (Schwartz et al. 2008, 82 children at their own \
                 speed) on the model, the paper's gait laid over its curves in the Gait panel",
            )
            .clicked()
        {
            self.person_gait_lab();
        }
        if ui
            .button("Lab: a pack the adaptive law learns")
            .on_hover_text(
                "Case 1's gait, a 20 kg pack 0.3 m above the hip that no controller knows \
                 about: CTC, SMC boundary layer and the adaptive law (Slotine-Li) side by \
                 side, 20 steps, the estimates plot shown",
            )
            .clicked()
        {
            let mut c = Config::default();
            c.plant.payload_kg = 20.0;
            c.plant.payload_height_m = 0.3;
            c.simulation.steps = 20;
            self.load_config(c.clone(), "CTC vs SMC vs Adaptive with a 20 kg pack");
            self.set_comparisons(Comparison::laws(crate::app::panels::controls::three_laws(
                &c.controller,
            )));
            self.settings.third_plot = 4;
        }
        if ui
            .button("Generate report…")
            .on_hover_text(
                "Run every case and write the figures, CSVs and report.html into a folder",
            )
            .clicked()
        {
            let picked = rfd::FileDialog::new()
                .set_directory(&self.export_dir)
                .pick_folder();
            let out = picked.unwrap_or_else(|| self.default_path("gaitlab-report"));
            self.start_report(ui.ctx(), out);
        }
    }

    /// The shipped measured gait on Case 2 (SMC), and beside it in a lane the same law
    /// on the paper's gait (issue 36, usability 3: the paper's gait was only a dashed
    /// overlay in the Gait panel), the Gait panel open with the paper's gait overlaid.
    pub(super) fn person_gait_lab(&mut self) {
        let name = crate::sim::measured::GAITS[0].0;
        let built = crate::sim::measured::builtin_gait(name)
            .map(|t| t.map_err(|e| e.to_string()))
            .unwrap_or_else(|| Err(format!("no gait {name}")))
            .and_then(|t| {
                let base = Config::preset("case2-smc").map_err(|e| e.to_string())?;
                let person = base.walking_table(&t).map_err(|e| e.to_string())?;
                Ok((person, OwnGait::of(&base)))
            });
        match built {
            Ok((c, paper)) => {
                let paper = Comparison {
                    label: format!("the paper's gait · {}", c.controller.label()),
                    controller: c.controller,
                    gait: Some(paper),
                };
                self.load_config(
                    c,
                    "a person's gait (Schwartz et al. 2008) beside the paper's",
                );
                self.settings.lanes = true;
                self.set_comparisons(vec![paper]);
                self.gait_panel.view.overlay_paper = true;
                self.gait_panel.open_next_frame = true;
            }
            Err(e) => self.say(e, MessageKind::Error),
        }
    }

    fn view_menu(&mut self, ui: &mut egui::Ui) {
        let ov = &mut self.settings.overlays;
        ui.checkbox(&mut ov.ghost, "Desired pose (ghost)");
        ui.checkbox(&mut ov.swing_paths, "Swing-tip paths");
        ui.checkbox(&mut ov.hip_path, "Hip path");
        ui.checkbox(&mut ov.trail, "Stick-diagram trail");
        ui.checkbox(&mut ov.com, "Centre of mass");
        ui.checkbox(
            &mut ov.ground_reaction,
            "Ground reaction and centre of pressure",
        )
        .on_hover_text(crate::app::plots::controls::FEASIBILITY_HELP);
        ui.checkbox(&mut ov.joint_angles, "Joint angles (arcs with values)")
            .on_hover_text(
                "Each q_i as an arc at its joint, from its reference direction to the link, \
                 with its value in degrees",
            );
        ui.checkbox(&mut ov.joint_torques, "Joint torques (rings)")
            .on_hover_text(
                "Each τ_i as a ring segment around its joint, clockwise from up when positive, \
                 300°·|τ|/(|τ| + 50 N·m); the disturbance of eq. (50) as a magenta ring",
            );
        ui.add(
            egui::Slider::new(&mut self.settings.trail_every_ms, 20.0..=500.0)
                .text("trail every [ms]"),
        );
        ui.separator();
        ui.checkbox(&mut self.settings.follow, "Camera follows the hip");
        if ui.checkbox(&mut self.settings.dark, "Dark theme").changed() {
            apply_theme(ui.ctx(), self.settings.dark);
        }
        // typed or dragged; applied when the edit ends (applied while dragging, the
        // zoom moved the widget under the pointer and the value ran away)
        ui.horizontal(|ui| {
            let r = ui
                .add(
                    egui::DragValue::new(&mut self.settings.ui_scale)
                        .range(crate::app::panels::UI_SCALE_RANGE)
                        .speed(0.005)
                        .fixed_decimals(2),
                )
                .on_hover_text(
                    "Larger for projectors: type a value or drag, applied when you let go",
                );
            ui.label("UI scale");
            if (r.lost_focus() || r.drag_stopped())
                && ui.ctx().zoom_factor() != self.settings.ui_scale
            {
                ui.ctx().set_zoom_factor(self.settings.ui_scale);
            }
        });
        if ui
            .checkbox(&mut self.settings.presenter, "Presenter mode")
            .on_hover_text("For a projector: UI scale 1.4, a high-contrast light theme")
            .changed()
        {
            self.settings.presenter_switched();
            apply_theme(ui.ctx(), self.settings.dark);
            apply_presenter(ui.ctx(), self.settings.presenter);
            ui.ctx().set_zoom_factor(self.settings.ui_scale);
        }
    }
}

/// The presenter's high-contrast look: black text, stronger strokes (on the light theme).
pub fn apply_presenter(ctx: &egui::Context, on: bool) {
    ctx.style_mut_of(egui::Theme::Light, |style| {
        let v = &mut style.visuals;
        if on {
            v.override_text_color = Some(egui::Color32::BLACK);
            v.widgets.noninteractive.fg_stroke = egui::Stroke::new(1.5, egui::Color32::BLACK);
            v.widgets.inactive.fg_stroke = egui::Stroke::new(1.5, egui::Color32::BLACK);
            v.widgets.inactive.bg_stroke = egui::Stroke::new(1.0, egui::Color32::from_gray(60));
            v.panel_fill = egui::Color32::WHITE;
            v.window_fill = egui::Color32::WHITE;
        } else {
            *v = egui::Visuals::light();
        }
    });
    flat_windows(ctx);
}

/// Windows without a drop shadow, in both themes: a shadow is a second, blended fill
/// of the window's whole area, and under a software rasterizer an open tool window's
/// shadow cost a fifth of the frame (issue 23: a 660 × 600 window took frames from
/// 1.3x to 1.6x the window-less ones). The window's stroke still outlines it.
pub fn flat_windows(ctx: &egui::Context) {
    for theme in [egui::Theme::Dark, egui::Theme::Light] {
        ctx.style_mut_of(theme, |style| {
            style.visuals.window_shadow = egui::Shadow::NONE
        });
    }
}

/// The Help menu: the help page, the lessons, the user guide, and the shortcuts listed.
fn help_menu(ui: &mut egui::Ui, windows: &mut crate::app::windows::Windows) {
    if ui.button("What am I looking at?  (F1)").clicked() {
        windows.help.set_open(true);
    }
    if ui.button("Lessons  (L)").clicked() {
        windows.lessons.set_open(true);
    }
    if ui
        .button("User guide")
        .on_hover_text(
            "The whole guide, its pages beside the biped (the book mdbook builds from docs/)",
        )
        .clicked()
    {
        windows.guide.show(None);
    }
    ui.separator();
    ui.label(egui::RichText::new("Shortcuts").strong());
    for (key, what) in crate::app::windows::help::SHORTCUTS {
        ui.label(format!("{key}: {what}"));
    }
}

/// The Tools menu: the gain map and auto-tune (their ranges from `config`, the
/// configuration being edited), and the run history.
fn tools_menu(
    ui: &mut egui::Ui,
    windows: &mut crate::app::windows::Windows,
    config: &crate::sim::Config,
) {
    if ui
        .button("Gain map...")
        .on_hover_text("Sweep one or two keys over a grid and see a metric as a heat map")
        .clicked()
    {
        windows.gain_map.follow_law(config);
        windows.gain_map.open = true;
    }
    if ui
        .button("Auto-tune...")
        .on_hover_text("A particle swarm searches gains for the lowest weighted metrics")
        .clicked()
    {
        windows.tune.show(config);
    }
    ui.separator();
    if ui
        .button("Run history...  (H)")
        .on_hover_text("Every closed run: A/B overlay, parameter diff, metric deltas, restore")
        .clicked()
    {
        windows.history.set_open(true);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Presenter mode on or off, either theme: windows have no shadow (issue 23).
    #[test]
    fn windows_stay_flat_through_presenter_mode() {
        let ctx = egui::Context::default();
        for on in [true, false, true, false] {
            apply_presenter(&ctx, on);
            for theme in [egui::Theme::Dark, egui::Theme::Light] {
                ctx.set_theme(theme);
                assert_eq!(ctx.global_style().visuals.window_shadow, egui::Shadow::NONE);
            }
        }
    }
}
