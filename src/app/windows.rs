//! The app's windows together ([`Windows`]), drawn in a fixed order.

use super::animation::AnimationWindow;
use super::gain_map::GainMapState;
use super::guide::GuideWindow;
use super::help::HelpWindow;
use super::history_window::HistoryWindow;
use super::lessons::LessonsWindow;
use super::paths_window::PathsWindow;
use super::report_window::ReportWindow;
use super::tools::TuneWindow;
use super::window::AppWindow;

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

impl Windows {
    /// How many windows there are.
    pub const COUNT: usize = 9;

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

    /// Window `k` in the order they are drawn (the later ones on top).
    pub(super) fn get_mut(&mut self, k: usize) -> &mut dyn AppWindow {
        match k {
            0 => &mut self.paths,
            1 => &mut self.help,
            2 => &mut self.lessons,
            3 => &mut self.guide,
            4 => &mut self.history,
            5 => &mut self.animation,
            6 => &mut self.report,
            7 => &mut self.gain_map,
            _ => &mut self.tune,
        }
    }
}
