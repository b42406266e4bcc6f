//! The app's windows together ([`Windows`]), drawn in a fixed order.

pub mod animation;
pub(super) mod dock;
pub(super) mod guide;
pub(super) mod guide_pages;
pub(super) mod help;
pub mod history;
pub mod lessons;
pub mod paths;
pub(super) mod report;
pub(super) mod window;

use crate::app::tools::TuneWindow;
use crate::app::tools::gain_map::GainMapState;
use crate::app::windows::animation::AnimationWindow;
use crate::app::windows::guide::GuideWindow;
use crate::app::windows::help::HelpWindow;
use crate::app::windows::history::HistoryWindow;
use crate::app::windows::lessons::LessonsWindow;
use crate::app::windows::paths::PathsWindow;
use crate::app::windows::report::ReportWindow;
use crate::app::windows::window::AppWindow;

/// Every window of the app, each with its own state.
pub(super) struct Windows {
    /// File > Paths: save and open by path, and the paths last written.
    pub paths: PathsWindow,
    /// Help > What am I looking at (F1).
    pub help: HelpWindow,
    /// Help > Lessons (L).
    pub lessons: LessonsWindow,
    /// Help > User guide.
    pub guide: GuideWindow,
    /// Tools > Run history (H).
    pub history: HistoryWindow,
    /// File > Export animation, and the clip being rendered.
    pub animation: AnimationWindow,
    /// Paper > Generate report's progress.
    pub report: ReportWindow,
    /// Tools > Gain map.
    pub gain_map: GainMapState,
    /// Tools > Auto-tune.
    pub tune: TuneWindow,
}

/// Which window, in the order they are drawn (the later ones on top).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum WindowId {
    /// File > Paths.
    Paths,
    /// Help > What am I looking at.
    Help,
    /// Help > Lessons.
    Lessons,
    /// Help > User guide.
    Guide,
    /// Tools > Run history.
    History,
    /// File > Export animation.
    Animation,
    /// Paper > Generate report.
    Report,
    /// Tools > Gain map.
    GainMap,
    /// Tools > Auto-tune.
    Tune,
}

impl WindowId {
    /// Every window, in the order they are drawn.
    pub const ALL: [WindowId; 9] = [
        WindowId::Paths,
        WindowId::Help,
        WindowId::Lessons,
        WindowId::Guide,
        WindowId::History,
        WindowId::Animation,
        WindowId::Report,
        WindowId::GainMap,
        WindowId::Tune,
    ];
}

impl Windows {
    /// The windows: `lessons`, the history saved to and
    /// loaded from `history_folder`, the others closed.
    pub(super) fn new(lessons: LessonsWindow, history_folder: String) -> Self {
        Self {
            paths: PathsWindow::default(),
            help: HelpWindow::default(),
            lessons,
            guide: GuideWindow::default(),
            history: HistoryWindow::new(history_folder),
            animation: AnimationWindow::default(),
            report: ReportWindow::default(),
            gain_map: GainMapState::default(),
            tune: TuneWindow::default(),
        }
    }

    /// Window `id`.
    pub(super) fn get_mut(&mut self, id: WindowId) -> &mut dyn AppWindow {
        match id {
            WindowId::Paths => &mut self.paths,
            WindowId::Help => &mut self.help,
            WindowId::Lessons => &mut self.lessons,
            WindowId::Guide => &mut self.guide,
            WindowId::History => &mut self.history,
            WindowId::Animation => &mut self.animation,
            WindowId::Report => &mut self.report,
            WindowId::GainMap => &mut self.gain_map,
            WindowId::Tune => &mut self.tune,
        }
    }
}
