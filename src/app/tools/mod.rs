//! Tools > Gain map and Tools > Auto-tune: the windows of [`crate::app::tools::gain_map`] and
//! [`crate::app::tools::tune`], run on the app's current configuration; what they load
//! is asked of the app as an `AppRequest`.

pub mod background_job;
pub mod gain_map;
pub(super) mod job_controls;
pub mod tune;

use crate::sim::Config;

use crate::app::tools::gain_map::{GainMapState, MapAction, gain_map_ui};
use crate::app::tools::tune::{TuneAction, TuneState, tune_ui};
use crate::app::windows::window::{AppRequest, AppWindow, WindowContext};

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

    /// Docked: drawn by [`AppWindow::dock_ui`].
    fn ui(&mut self, _ctx: &egui::Context, _app: &mut WindowContext<'_>) {}

    fn docked(&self) -> bool {
        true
    }

    fn dock_width(&self, content_w: f32) -> f32 {
        super::layout::tool_dock_width(content_w)
    }

    fn dock_ui(&mut self, ui: &mut egui::Ui, app: &mut WindowContext<'_>) {
        if let Some(MapAction::Load { config, what }) = gain_map_ui(ui, self, app.config) {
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

    /// Docked: drawn by [`AppWindow::dock_ui`].
    fn ui(&mut self, _ctx: &egui::Context, _app: &mut WindowContext<'_>) {}

    fn docked(&self) -> bool {
        true
    }

    fn dock_width(&self, content_w: f32) -> f32 {
        super::layout::tool_dock_width(content_w)
    }

    fn dock_ui(&mut self, ui: &mut egui::Ui, app: &mut WindowContext<'_>) {
        let Some(tune) = self.state.as_mut() else {
            return;
        };
        if let Some(TuneAction::Apply { config, what }) = tune_ui(ui, tune, app.config) {
            load_from_tool(*config, &what, app);
        }
    }
}
