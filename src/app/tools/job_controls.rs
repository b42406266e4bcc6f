//! The run / cancel / progress row that Tools > Gain map and Tools > Auto-tune share
//! ([`job_controls`]), for any job that says where it is ([`ToolJob`]).

use egui::Color32;

use crate::app::tools::background_job::JobState;

/// A tool's background job as its window's run / cancel / progress row sees it.
pub trait ToolJob {
    /// Running, done or cancelled.
    fn state(&self) -> JobState;
    /// (pieces done, pieces in all).
    fn progress(&self) -> (usize, usize);
    /// Asks the job to stop.
    fn cancel(&self);
    /// The progress bar's text for a job in `state` with `done` of `total` pieces.
    fn note(state: JobState, done: usize, total: usize) -> String;
}

/// The row of a tool's window: Run (its tooltip `run_hover`; it clears `error` and
/// starts a job with `start`, or keeps why it could not), Cancel (while `running`),
/// then `extra`'s buttons; below, why the last Run was refused and the job's
/// progress bar.
pub fn job_controls<J: ToolJob>(
    ui: &mut egui::Ui,
    job: &mut Option<J>,
    error: &mut Option<crate::app::error::AppError>,
    running: bool,
    run_hover: &str,
    start: impl FnOnce(&egui::Context) -> crate::app::error::AppResult<J>,
    extra: impl FnOnce(&mut egui::Ui, Option<&J>),
) {
    ui.horizontal(|ui| {
        if ui
            .add_enabled(!running, egui::Button::new("Run"))
            .on_hover_text(run_hover)
            .clicked()
        {
            *error = None;
            match start(ui.ctx()) {
                Ok(j) => *job = Some(j),
                Err(e) => *error = Some(e),
            }
        }
        if ui
            .add_enabled(running, egui::Button::new("Cancel"))
            .clicked()
            && let Some(j) = job.as_ref()
        {
            j.cancel();
        }
        extra(ui, job.as_ref());
    });
    if let Some(e) = error {
        ui.colored_label(Color32::from_rgb(235, 80, 80), format!("Not run: {e}"));
    }
    if let Some(j) = job.as_ref() {
        let (done, total) = j.progress();
        ui.add(
            egui::ProgressBar::new(done as f32 / total.max(1) as f32)
                .text(J::note(j.state(), done, total))
                .desired_width(ui.available_width().min(480.0)),
        );
    }
}
