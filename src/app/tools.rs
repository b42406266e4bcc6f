//! Tools > Gain map and Tools > Auto-tune: the windows of [`super::gain_map`] and
//! [`super::tune_window`], run on the app's current configuration; what they load
//! goes through [`GaitlabApp::load_config`].

use crate::sim::Config;

use super::GaitlabApp;
use super::gain_map::{GainMapState, MapAction, gain_map_ui};
use super::tune_window::{TuneAction, TuneState, tune_ui};
use super::window::{AppRequest, AppWindow, WindowContext};

impl GaitlabApp {
    pub(super) fn tools_menu(&mut self, ui: &mut egui::Ui) {
        if ui
            .button("Gain map...")
            .on_hover_text("Sweep one or two keys over a grid and see a metric as a heat map")
            .clicked()
        {
            self.windows.gain_map.follow_law(&self.link.config);
            self.windows.gain_map.open = true;
        }
        if ui
            .button("Auto-tune...")
            .on_hover_text("A particle swarm searches gains for the lowest weighted metrics")
            .clicked()
        {
            self.windows.tune.show(&self.link.config);
        }
        ui.separator();
        if ui
            .button("Run history...  (H)")
            .on_hover_text("Every closed run: A/B overlay, parameter diff, metric deltas, restore")
            .clicked()
        {
            self.windows.history.set_open(true);
        }
    }
}

/// Tools > Auto-tune: its state, made on first opening, its ranges from the
/// configuration of that moment.
#[derive(Default)]
pub(super) struct TuneWindow {
    state: Option<TuneState>,
}

impl TuneWindow {
    /// Opens the window, made on `config` if it is the first time.
    pub(super) fn show(&mut self, config: &Config) {
        self.state
            .get_or_insert_with(|| TuneState::new(config))
            .open = true;
    }

    /// The window's state, once made.
    pub(super) fn state_mut(&mut self) -> Option<&mut TuneState> {
        self.state.as_mut()
    }
}

/// A configuration a tool produced, keeping the app's steps (the tools run their
/// own): loaded with a note.
fn load_from_tool(mut config: Config, what: &str, app: &mut WindowContext<'_>) {
    config.simulation.steps = app.config.simulation.steps;
    app.requests
        .push(AppRequest::LoadConfig(Box::new(config), what.to_string()));
}

impl AppWindow for GainMapState {
    fn title(&self) -> &str {
        "Gain map"
    }

    fn is_open(&self) -> bool {
        self.open
    }

    fn set_open(&mut self, open: bool) {
        self.open = open;
    }

    fn ui(&mut self, ctx: &egui::Context, app: &mut WindowContext<'_>) {
        if !self.open {
            return;
        }
        let (open, action) = tool_window(ctx, app.area, "Gain map", [340.0, 30.0], |ui| {
            gain_map_ui(ui, self, app.config)
        });
        self.open = open;
        if let Some(MapAction::Load { config, what }) = action {
            load_from_tool(*config, &what, app);
        }
    }
}

impl AppWindow for TuneWindow {
    fn title(&self) -> &str {
        "Auto-tune"
    }

    fn is_open(&self) -> bool {
        self.state.as_ref().is_some_and(|t| t.open)
    }

    /// Opens or closes it, once made ([`TuneWindow::show`] makes it).
    fn set_open(&mut self, open: bool) {
        if let Some(t) = &mut self.state {
            t.open = open;
        }
    }

    fn ui(&mut self, ctx: &egui::Context, app: &mut WindowContext<'_>) {
        let Some(tune) = self.state.as_mut().filter(|t| t.open) else {
            return;
        };
        let (open, action) = tool_window(ctx, app.area, "Auto-tune", [360.0, 40.0], |ui| {
            tune_ui(ui, tune, app.config)
        });
        tune.open = open;
        if let Some(TuneAction::Apply { config, what }) = action {
            load_from_tool(*config, &what, app);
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
