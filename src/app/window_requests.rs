//! The windows drawn each frame ([`GaitlabApp::draw_windows`]) and what they ask of
//! the app done at once, in order ([`GaitlabApp::apply_requests`]).

use super::GaitlabApp;
use super::save_paths::SaveContext;
use super::window::{AppRequest, AppWindow, WindowContext};
use super::windows::WindowId;
use crate::app::sim_messages::Comparison;

impl GaitlabApp {
    /// Draws every window, in order; what one asks is done before the next is drawn.
    pub(super) fn draw_windows(&mut self, ctx: &egui::Context) {
        for id in WindowId::ALL {
            // only the paths window names files: the labels are read while it is open
            let save = if id == WindowId::Paths && self.windows.paths.is_open() {
                self.save_context()
            } else {
                SaveContext::default()
            };
            let mut app = WindowContext {
                area: self.layout.windows_area,
                config: &self.link.config,
                settings: &self.settings,
                export_dir: &self.export_dir,
                save: &save,
                history: &mut self.runs.history,
                requests: Vec::new(),
            };
            self.windows.get_mut(id).ui(ctx, &mut app);
            let requests = app.requests;
            self.apply_requests(ctx, requests);
        }
    }

    /// Does what the windows asked, in order.
    pub(super) fn apply_requests(&mut self, ctx: &egui::Context, requests: Vec<AppRequest>) {
        for r in requests {
            match r {
                AppRequest::Say(text, error) => self.say(text, error),
                AppRequest::LoadConfig(config, what) => self.load_config(*config, &what),
                AppRequest::SetConfig(config) => {
                    self.link.config = *config;
                    self.send_config_if_valid();
                }
                AppRequest::Play => self.set_playing(true),
                AppRequest::ThirdPlot(k) => self.settings.third_plot = k,
                AppRequest::Endless(on) => self.settings.endless = on,
                AppRequest::Compare(kinds) => {
                    let list = kinds
                        .iter()
                        .map(|&kind| {
                            let mut c = self.link.config.controller;
                            c.kind = kind;
                            (kind.label().to_string(), c)
                        })
                        .collect();
                    self.settings.open_live_table = !kinds.is_empty();
                    self.set_comparisons(Comparison::laws(list));
                }
                AppRequest::CompareClocks(rates) => {
                    let list =
                        super::controls::clock_comparisons(&self.link.config.controller, &rates);
                    self.settings.open_live_table = !rates.is_empty();
                    self.set_comparisons(Comparison::laws(list));
                }
                AppRequest::Perform(request) => self.perform(ctx, &request),
            }
        }
    }

    /// Loads lesson `i` (0-based): its configuration, its third plot, and walks.
    pub(super) fn start_lesson(&mut self, ctx: &egui::Context, i: usize) {
        let mut requests = Vec::new();
        self.windows
            .lessons
            .start(i, self.settings.endless, &mut requests);
        self.apply_requests(ctx, requests);
    }
}
