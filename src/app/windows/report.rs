//! The report (Paper > Generate report) being generated on a background thread, and
//! its progress window ([`ReportWindow`]).

use crate::app::status_message::MessageKind;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use crate::app::windows::window::{AppWindow, WindowContext};

/// A report being generated on its own thread.
struct ReportJob {
    out: PathBuf,
    progress: Arc<Mutex<(f32, String)>>,
    result: Arc<Mutex<Option<crate::app::error::AppResult<usize>>>>,
}

/// The report's progress window: open while a report is being generated.
#[derive(Default)]
pub(in crate::app) struct ReportWindow {
    job: Option<ReportJob>,
}

impl ReportWindow {
    /// Starts `gaitlab reproduce` into `out` on a background thread; the error says
    /// why not (one is already running, or the thread could not start).
    pub(in crate::app) fn start(
        &mut self,
        ctx: &egui::Context,
        out: PathBuf,
    ) -> crate::app::error::AppResult<()> {
        if self.job.is_some() {
            return Err(crate::app::error::AppError::Busy { what: "a report" });
        }
        let progress = Arc::new(Mutex::new((0.0, "starting".to_string())));
        let result = Arc::new(Mutex::new(None));
        let (p, r, dir, repaint) = (progress.clone(), result.clone(), out.clone(), ctx.clone());
        let spawned = std::thread::Builder::new()
            .name("report".into())
            .spawn(move || {
                let outcome = crate::report::reproduce(&dir, &|f, what| {
                    if let Ok(mut g) = p.lock() {
                        *g = (f, what.to_string());
                    }
                    repaint.request_repaint();
                });
                if let Ok(mut g) = r.lock() {
                    *g = Some(
                        outcome
                            .map(|rep| rep.files.len())
                            .map_err(|e| crate::app::error::AppError::failed(&e)),
                    );
                }
                repaint.request_repaint();
            });
        match spawned {
            Ok(_) => {
                self.job = Some(ReportJob {
                    out,
                    progress,
                    result,
                });
                Ok(())
            }
            Err(source) => Err(crate::app::error::AppError::Thread {
                what: "report".into(),
                source,
            }),
        }
    }
}

impl AppWindow for ReportWindow {
    fn title(&self) -> &str {
        "Generating the report"
    }

    fn is_open(&self) -> bool {
        self.job.is_some()
    }

    /// Nothing: the window shows while a report is being generated, and has no ×.
    fn set_open(&mut self, _open: bool) {}

    /// The report's progress window; says how it went when it is done.
    fn ui(&mut self, ctx: &egui::Context, app: &mut WindowContext<'_>) {
        let Some(job) = &self.job else { return };
        let done = job.result.lock().ok().and_then(|mut g| g.take());
        if let Some(done) = done {
            let out = job.out.clone();
            self.job = None;
            match done {
                Ok(n) => app.say(
                    format!("report: {n} files in {} (open report.html)", out.display()),
                    MessageKind::Information,
                ),
                Err(e) => app.say(format!("report failed: {e}"), MessageKind::Error),
            }
            return;
        }
        let (fraction, what) = job
            .progress
            .lock()
            .map(|g| g.clone())
            .unwrap_or((0.0, String::new()));
        egui::Window::new(self.title())
            .constrain_to(app.area)
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.label(format!("into {}", job.out.display()));
                ui.add(
                    egui::ProgressBar::new(fraction)
                        .show_percentage()
                        .desired_width(360.0),
                );
                ui.label(what);
            });
    }
}
