//! The app's windows behind one trait ([`AppWindow`]): each owns its state and draws
//! itself from what the app lends it for the frame ([`WindowContext`]); what it asks
//! of the app ([`AppRequest`]) the app does right after, in order.

use crate::app::status_message::MessageKind;
use std::path::Path;

use crate::sim::Config;

use crate::app::files::save_paths::{PathRequest, SaveContext};
use crate::app::panels::UiSettings;
use crate::app::recording::history::History;

/// One of the app's windows (lessons, history, a tool's, ...): it owns its state and
/// draws itself.
pub(in crate::app) trait AppWindow {
    /// The window's title.
    fn title(&self) -> &str;
    /// Whether it is shown.
    fn is_open(&self) -> bool;
    /// Shows or hides it.
    fn set_open(&mut self, open: bool);
    /// Draws it (called every frame, open or not: a window may also watch its job or
    /// its shortcut), asking the app for what it cannot do itself through `app`. A
    /// docked window draws nothing here.
    fn ui(&mut self, ctx: &egui::Context, app: &mut WindowContext<'_>);
    /// Whether it is drawn in the side dock, beside the viewport and never over it
    /// (issue 36, usability 1: the lessons, the help and the tools' windows floated over
    /// the biped, and hid it in lesson 9), rather than floating.
    fn docked(&self) -> bool {
        false
    }
    /// The dock's width it opens at in a window `content_w` points wide (a tool's map
    /// or form wants more than a page of text).
    fn dock_width(&self, content_w: f32) -> f32 {
        crate::app::layout::dock_width(content_w)
    }
    /// Draws its contents in the dock, under its title and close button (called when it
    /// is open and [`AppWindow::docked`]).
    fn dock_ui(&mut self, _ui: &mut egui::Ui, _app: &mut WindowContext<'_>) {}
}

/// What a window is lent of the app for a frame, and what it asks of it.
pub(in crate::app) struct WindowContext<'a> {
    /// Where windows may go: below the menu bar.
    pub area: egui::Rect,
    /// The configuration being edited.
    pub config: &'a Config,
    /// The UI's settings.
    pub settings: &'a UiSettings,
    /// The folder default paths are in.
    pub export_dir: &'a Path,
    /// The labels that name the files (the paths window's).
    pub save: &'a SaveContext,
    /// The closed runs.
    pub history: &'a mut History,
    /// What the window asks the app to do, in order.
    pub requests: Vec<AppRequest>,
}

impl WindowContext<'_> {
    /// Asks the app to show `text` in the status bar, as `kind` says.
    pub fn say(&mut self, text: impl Into<String>, kind: MessageKind) {
        self.requests.push(AppRequest::Say {
            text: text.into(),
            kind,
        });
    }
}

/// What a window asks the app to do.
#[derive(Clone, Debug, PartialEq)]
pub(in crate::app) enum AppRequest {
    /// Show this in the status bar.
    Say {
        /// What to say.
        text: String,
        /// Whether it is information or an error.
        kind: MessageKind,
    },
    /// Load this configuration and reset, with a note for the status bar.
    LoadConfig(Box<Config>, String),
    /// Edit the configuration to this one (applied as an edit, no reset).
    SetConfig(Box<Config>),
    /// Walk.
    Play,
    /// Show this third plot.
    ThirdPlot(usize),
    /// Tick or untick Endless (a lesson that sets its steps unticks it).
    Endless(bool),
    /// Run these controllers beside the main one (compare mode), the live table open.
    Compare(Vec<crate::sim::ControllerKind>),
    /// Run the main law and gains on these controller rates beside it (Hz, 0:
    /// continuous), the live table open.
    CompareClocks(Vec<f64>),
    /// Do what the paths window accepted.
    Perform(PathRequest),
}
