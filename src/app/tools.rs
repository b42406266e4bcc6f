//! Tools > Gain map and Tools > Auto-tune: the windows of [`super::gain_map`] and
//! [`super::tune_window`], run on the app's current configuration; what they load
//! goes through [`GaitlabApp::load_config`].

use crate::sim::Config;

use super::GaitlabApp;
use super::gain_map::{MapAction, gain_map_ui};
use super::tune_window::{TuneAction, tune_ui};

impl GaitlabApp {
    pub(super) fn tools_menu(&mut self, ui: &mut egui::Ui) {
        if ui
            .button("Gain map...")
            .on_hover_text("Sweep one or two keys over a grid and see a metric as a heat map")
            .clicked()
        {
            self.gain_map.follow_law(&self.config);
            self.gain_map.open = true;
        }
        if ui
            .button("Auto-tune...")
            .on_hover_text("A particle swarm searches gains for the lowest weighted metrics")
            .clicked()
        {
            let config = self.config;
            self.tune
                .get_or_insert_with(|| super::tune_window::TuneState::new(&config))
                .open = true;
        }
        ui.separator();
        if ui
            .button("Run history...  (H)")
            .on_hover_text("Every closed run: A/B overlay, parameter diff, metric deltas, restore")
            .clicked()
        {
            self.show_history = true;
        }
    }

    /// Loads a configuration a tool produced, keeping the app's steps (the tools run
    /// their own).
    fn load_from_tool(&mut self, mut config: Config, what: &str) {
        config.simulation.steps = self.config.simulation.steps;
        self.load_config(config, what);
    }

    pub(super) fn gain_map_window(&mut self, ctx: &egui::Context) {
        if !self.gain_map.open {
            return;
        }
        let area = self.windows_area;
        let (open, action) = tool_window(ctx, area, "Gain map", [340.0, 30.0], |ui| {
            gain_map_ui(ui, &mut self.gain_map, &self.config)
        });
        self.gain_map.open = open;
        if let Some(MapAction::Load { config, what }) = action {
            self.load_from_tool(*config, &what);
        }
    }

    pub(super) fn tune_window(&mut self, ctx: &egui::Context) {
        let Some(tune) = self.tune.as_mut().filter(|t| t.open) else {
            return;
        };
        let (config, area) = (&self.config, self.windows_area);
        let (open, action) = tool_window(ctx, area, "Auto-tune", [360.0, 40.0], |ui| {
            tune_ui(ui, tune, config)
        });
        tune.open = open;
        if let Some(TuneAction::Apply { config, what }) = action {
            self.load_from_tool(*config, &what);
        }
    }
}

/// A tool's window at `pos`, within `area`: as tall as its contents up to most of it
/// (they scroll beyond), closed by its ×. Returns whether it is still open and what
/// its contents returned.
fn tool_window<R>(
    ctx: &egui::Context,
    area: egui::Rect,
    title: &str,
    pos: [f32; 2],
    contents: impl FnOnce(&mut egui::Ui) -> Option<R>,
) -> (bool, Option<R>) {
    let mut open = true;
    let mut out = None;
    egui::Window::new(title)
        .open(&mut open)
        .default_pos(pos)
        .resizable(false)
        .constrain_to(area)
        // the default 420 px would cap the scroll area below
        .default_height(area.height() * 0.9)
        .show(ctx, |ui| {
            let tall = area.height() * 0.85;
            egui::ScrollArea::vertical()
                .max_height(tall)
                .show(ui, |ui| out = contents(ui));
        });
    (open, out)
}
