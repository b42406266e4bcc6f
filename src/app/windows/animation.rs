//! File › Export animation: a GIF of the current configuration's walk from T0 to T1,
//! rendered offscreen on a background thread through the window's pipeline with the
//! overlays that are on (ground reaction, joint arcs and torques), with a progress bar
//! and Cancel. The clip is the same `gaitlab render --gif` writes.

use crate::app::status_message::MessageKind;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use crate::app::error::{AppError, AppResult};
use crate::render::gif::{self, GifOptions};
use crate::sim::Config;

use crate::app::windows::window::{AppWindow, WindowContext};

/// The export window's fields.
#[derive(Clone, Debug, PartialEq)]
pub struct AnimationForm {
    /// Start, s.
    pub from_s: f64,
    /// End, s.
    pub to_s: f64,
    /// Frames per second.
    pub fps: u32,
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// The GIF's path.
    pub path: String,
}

impl Default for AnimationForm {
    fn default() -> Self {
        Self {
            from_s: 0.0,
            to_s: 4.0,
            fps: 25,
            width: 640,
            height: 360,
            path: "gaitlab-walk.gif".into(),
        }
    }
}

impl AnimationForm {
    /// The clip's options and the configuration to run (steps raised to reach T1),
    /// or why not.
    pub fn check(
        &self,
        config: &Config,
        palette: crate::render::Palette,
        overlays: &crate::render::Overlays,
    ) -> AppResult<(GifOptions, Config)> {
        if !(self.from_s.is_finite() && self.to_s.is_finite()) || self.from_s < 0.0 {
            return Err(AppError::field("T0 and T1", "must be times from 0 s"));
        }
        if self.to_s <= self.from_s {
            return Err(AppError::field(
                "T1",
                format!("{} s must be after T0 = {} s", self.to_s, self.from_s),
            ));
        }
        if !(1..=50).contains(&self.fps) {
            return Err(AppError::field("frames per second", "1 to 50"));
        }
        if !(16..=4096).contains(&self.width) || !(16..=4096).contains(&self.height) {
            return Err(AppError::field("width and height", "16 to 4096 px"));
        }
        let frames = gif::gif_frame_count(self.from_s, self.to_s, self.fps);
        if frames > gif::MAX_GIF_FRAMES {
            return Err(AppError::field(
                "clip",
                format!(
                    "{frames} frames, more than {}: shorten the clip or lower the frame rate",
                    gif::MAX_GIF_FRAMES
                ),
            ));
        }
        if self.path.trim().is_empty() {
            return Err(AppError::field("file", "give the GIF a file name"));
        }
        let mut run = config.clone();
        let tc = run.gait.period_s();
        run.simulation.steps = ((self.to_s / tc).floor() as usize).saturating_add(1);
        run.validate()?;
        Ok((
            GifOptions {
                from: self.from_s,
                to: self.to_s,
                fps: self.fps,
                size: [self.width, self.height],
                palette,
                foot: overlays.ground_reaction.then_some(config.feasibility),
                joints: overlays.joint_angles || overlays.joint_torques,
            },
            run,
        ))
    }
}

/// A clip being rendered on its own thread.
pub struct AnimationJob {
    /// Where it goes.
    pub path: PathBuf,
    /// Frames done and in all.
    pub done: Arc<AtomicUsize>,
    /// Frames in all.
    pub total: usize,
    /// Set to stop it.
    pub cancel: Arc<AtomicBool>,
    /// Bytes written, or why not.
    pub result: Arc<Mutex<Option<AppResult<usize>>>>,
}

impl AnimationJob {
    /// Starts rendering `config` with `opts` into `path` (written atomically when
    /// done); `repaint` is called after each frame.
    pub fn start(
        config: Config,
        opts: GifOptions,
        path: PathBuf,
        repaint: impl Fn() + Send + 'static,
    ) -> std::io::Result<Self> {
        let done = Arc::new(AtomicUsize::new(0));
        let cancel = Arc::new(AtomicBool::new(false));
        let result = Arc::new(Mutex::new(None));
        let total = gif::gif_frame_count(opts.from, opts.to, opts.fps);
        let (d, c, r, p) = (done.clone(), cancel.clone(), result.clone(), path.clone());
        std::thread::Builder::new()
            .name("animation".into())
            .spawn(move || {
                let outcome = crate::gif_export::gif_bytes(&config, &opts, &mut |k, _| {
                    d.store(k, Ordering::Relaxed);
                    repaint();
                    !c.load(Ordering::Relaxed)
                })
                .and_then(|(_, bytes, _)| {
                    crate::export::write_atomically(&p, &bytes).map(|_| bytes.len())
                })
                .map_err(|e| AppError::failed(&e));
                if let Ok(mut g) = r.lock() {
                    *g = Some(outcome);
                }
                repaint();
            })?;
        Ok(Self {
            path,
            done,
            total,
            cancel,
            result,
        })
    }

    /// The result, once the thread is done (taken).
    pub fn finished(&self) -> Option<AppResult<usize>> {
        self.result.lock().ok().and_then(|mut g| g.take())
    }
}

/// The export form: T0, T1, frame rate, size and path, and what the clip will hold.
/// Returns true when Export is clicked.
pub fn animation_form_ui(ui: &mut egui::Ui, form: &mut AnimationForm) -> bool {
    egui::Grid::new("animation form").show(ui, |ui| {
        ui.label("from T0 [s]");
        ui.add(
            egui::DragValue::new(&mut form.from_s)
                .range(0.0..=3600.0)
                .speed(0.1),
        );
        ui.end_row();
        ui.label("to T1 [s]");
        ui.add(
            egui::DragValue::new(&mut form.to_s)
                .range(0.0..=3600.0)
                .speed(0.1),
        );
        ui.end_row();
        ui.label("frames per second");
        ui.add(egui::DragValue::new(&mut form.fps).range(1..=50));
        ui.end_row();
        ui.label("width [px]");
        ui.add(egui::DragValue::new(&mut form.width).range(16..=4096));
        ui.end_row();
        ui.label("height [px]");
        ui.add(egui::DragValue::new(&mut form.height).range(16..=4096));
        ui.end_row();
    });
    ui.horizontal(|ui| {
        let label = ui.label("file");
        ui.add(egui::TextEdit::singleline(&mut form.path).desired_width(320.0))
            .labelled_by(label.id);
    });
    let frames = gif::gif_frame_count(form.from_s, form.to_s.max(form.from_s), form.fps);
    ui.small(format!(
        "{frames} frames; the overlays that are on in View are drawn; the run starts from \
         the current parameters at t = 0"
    ));
    ui.button("Export").clicked()
}

/// File > Export animation: the form, whether it is open, the clip being rendered,
/// and the file it asks about replacing.
#[derive(Default)]
pub(in crate::app) struct AnimationWindow {
    form: AnimationForm,
    open: bool,
    job: Option<AnimationJob>,
    replace: Option<PathBuf>,
}

/// What Export does with the file at `path`: start, or first ask whether to replace
/// it (it exists and the user has not said yes to this very path), as the PNG and
/// CSV exports do.
pub(in crate::app) fn ask_before_writing(
    path: &std::path::Path,
    exists: bool,
    agreed: Option<&std::path::Path>,
) -> bool {
    exists && agreed != Some(path)
}

impl AppWindow for AnimationWindow {
    fn title(&self) -> &str {
        "Export animation"
    }

    fn is_open(&self) -> bool {
        self.open
    }

    fn set_open(&mut self, open: bool) {
        self.open = open;
    }

    /// The Export animation window (File menu) and the running job's progress.
    fn ui(&mut self, ctx: &egui::Context, app: &mut WindowContext<'_>) {
        if let Some(job) = &self.job {
            if let Some(outcome) = job.finished() {
                let path = job.path.clone();
                self.job = None;
                match outcome {
                    Ok(bytes) => app.say(
                        format!("animation: {} ({} kB)", path.display(), bytes / 1024),
                        MessageKind::Information,
                    ),
                    Err(e) => app.say(format!("animation not written: {e}"), MessageKind::Error),
                }
            } else {
                let done = job.done.load(Ordering::Relaxed);
                let total = job.total.max(1);
                let mut cancel = false;
                egui::Window::new("Exporting the animation")
                    .constrain_to(app.area)
                    .collapsible(false)
                    .resizable(false)
                    .show(ctx, |ui| {
                        ui.label(format!("into {}", job.path.display()));
                        ui.add(
                            egui::ProgressBar::new(done as f32 / total as f32)
                                .text(format!("frame {done} of {total}"))
                                .desired_width(360.0),
                        );
                        cancel = ui.button("Cancel").clicked();
                    });
                if cancel {
                    job.cancel.store(true, Ordering::Relaxed);
                }
                return;
            }
        }
        if !self.open {
            return;
        }
        let mut open = true;
        let mut export = false;
        let mut path = PathBuf::from(self.form.path.trim());
        if path.is_relative() {
            path = PathBuf::from(app.export_dir).join(path);
        }
        let asking = self.replace.clone().filter(|p| *p == path);
        egui::Window::new(self.title())
            .constrain_to(app.area)
            .open(&mut open)
            .resizable(false)
            .show(ctx, |ui| {
                export = animation_form_ui(ui, &mut self.form);
                if let Some(p) = &asking {
                    ui.colored_label(
                        egui::Color32::from_rgb(230, 159, 0),
                        format!("{} exists.", p.display()),
                    );
                    ui.horizontal(|ui| {
                        if ui.button("Replace it").clicked() {
                            export = true;
                        }
                        if ui.button("Keep it").clicked() {
                            self.replace = None;
                        }
                    });
                }
            });
        self.open = open;
        if !export {
            return;
        }
        if ask_before_writing(&path, path.exists(), asking.as_deref()) {
            self.replace = Some(path);
            return;
        }
        self.replace = None;
        let palette = if app.settings.dark {
            crate::render::Palette::DARK
        } else {
            crate::render::Palette::LIGHT
        };
        let checked = self.form.check(app.config, palette, &app.settings.overlays);
        match checked {
            Err(e) => app.say(
                format!("cannot export the animation: {e}"),
                MessageKind::Error,
            ),
            Ok((opts, run)) => {
                let repaint = ctx.clone();
                match AnimationJob::start(run, opts, path, move || repaint.request_repaint()) {
                    Ok(job) => {
                        self.job = Some(job);
                        self.open = false;
                    }
                    Err(e) => app.say(format!("cannot start the export: {e}"), MessageKind::Error),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Like PNG and CSV, the GIF asks before it replaces a file, once per path: a yes
    /// to one path is not a yes to another (issue 21.7).
    #[test]
    fn the_gif_asks_before_replacing_a_file() {
        let (a, b) = (
            std::path::Path::new("/x/walk.gif"),
            std::path::Path::new("/x/other.gif"),
        );
        assert!(
            !ask_before_writing(a, false, None),
            "a new file is written at once"
        );
        assert!(
            ask_before_writing(a, true, None),
            "an existing one is asked about"
        );
        assert!(
            !ask_before_writing(a, true, Some(a)),
            "then replaced when agreed"
        );
        assert!(
            ask_before_writing(b, true, Some(a)),
            "a yes to another path is not one"
        );
    }
}
