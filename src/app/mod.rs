//! The desktop app: a control panel on the left, the GPU stick figure in the middle,
//! live plots below, a status bar. The simulation runs on its own thread
//! ([`sim_link::thread`]); the UI only reads what it publishes.
//!
//! [`GaitlabApp`] is built here and lays out each frame. The folders are its rooms:
//! `sim_link` (the simulation thread, its worker and messages, the sample ring, and
//! `sync`, what is pulled and pushed each frame), `recording` (the recent samples, the
//! runs, the history), `viewport` (the stick figure, what it is given, its texts),
//! `plots` (the plots panel, its series, controls, ticks and timeline), `panels` (the
//! left panel, one file per section), `windows` (every window behind the one trait of
//! `windows::window`, the dock, what they ask done), `tools` (the gain map and
//! auto-tune on background jobs), `automation` (scripted run, frame benchmark, soak),
//! `files` (screenshots, CSV, presets, where they go) and `style` (colours, fonts,
//! numbers as text). At the top: `state` (start options, what is remembered), `layout`,
//! `menu`, `shortcuts`, `status` and `status_message`, `error`.

pub mod automation;
mod error;
pub mod files;
pub mod layout;
mod menu;
pub mod panels;
pub mod plots;
pub mod recording;
mod shortcuts;
pub mod sim_link;
mod start;
mod state;
mod status;
mod status_message;
mod style;
pub mod tools;
pub mod viewport;
pub mod windows;
pub use automation::script::MAX_BENCH_FRAMES;
pub use error::{AppError, AppResult};

use crate::app::sim_link::messages::{Comparison, SimCommand};
use std::time::Instant;

use status_message::MessageKind;

use anyhow::Result;

use crate::sim::Config;

use automation::Automation;
use files::PendingShot;
use files::save_paths::SaveContext;
use layout::Layout;
use panels::UiSettings;
use plots::PlotBuffer;
use recording::{Recording, Runs};
use sim_link::SimLink;
use sim_link::thread::RunStatus;
use state::Persisted;
use windows::dock::show_dock;
use windows::lessons::LessonsWindow;
use windows::window::{AppRequest, AppWindow, WindowContext};
use windows::{WindowId, Windows};

pub use automation::script::print_frame_stats;
pub use files::{ShotKind, save_color_image};
pub use start::run_app;
pub use state::{AppOptions, StartView};

/// The gaitlab window.
pub struct GaitlabApp {
    /// The simulation thread, the configuration and what was sent of it.
    link: SimLink,
    settings: UiSettings,
    /// The recent samples plotted and drawn.
    recording: Recording,
    /// The closed runs and the one being recorded.
    runs: Runs,
    /// The camera, the viewport and the panels' layout.
    layout: Layout,
    /// What the status bar says.
    message: Option<status_message::StatusMessage>,
    /// The folder default paths are in: the working folder, then the last one written.
    export_dir: std::path::PathBuf,
    pending_shots: Vec<PendingShot>,
    options: AppOptions,
    /// The scripted run, the frame benchmark, the soak.
    automation: Automation,
    playing: bool,
    /// The timeline's cursor.
    timeline: plots::timeline::Timeline,
    /// The windows: lessons, history, tools, export, help, paths, report.
    windows: Windows,
    /// The gait panel's measured-gait view, and whether it opens on the next frame.
    gait_panel: GaitPanel,
    /// What the plots are drawn against this frame.
    plot_context: plots::PlotContext,
}

/// The gait panel as the app keeps it between frames.
struct GaitPanel {
    /// The measured-gait view: its overlay and what it worked out.
    view: panels::GaitView,
    /// Open the panel on the next frame (a measured gait was loaded, or asked for).
    open_next_frame: bool,
}

impl GaitlabApp {
    /// Creates the app (the renderer goes into egui-wgpu's callback resources).
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Result<Self> {
        let scripted = options.script_seconds.is_some()
            || options.bench_frames.is_some()
            || options.soak.is_some();
        let persisted = Persisted::load(cc.storage, scripted);
        // a corrupt remembered state fell back to the defaults: say so in the status bar
        let startup_note = persisted.notes.first().cloned();
        let mut config = match (&options.config, &options.preset) {
            (Some(c), _) => c.clone(),
            (None, Some(name)) => Config::preset(name)?,
            (None, None) => persisted
                .config
                .filter(|c| c.validate().is_ok())
                .unwrap_or_default(),
        };
        let settings = start::start_settings(&options, persisted.ui, scripted);
        if settings.endless {
            config.simulation.steps = sim_link::ENDLESS_STEPS;
        }
        start::install_renderer(cc)?;
        let (sim, comparisons) = start::start_sim(cc, &config, &settings, &options)?;
        cc.egui_ctx.set_fonts(style::fonts::definitions());
        cc.egui_ctx.set_zoom_factor(settings.ui_scale);
        let soak = options.soak.clone().map(automation::soak::Soak::new);
        let lessons = match &options.lessons {
            Some(l) => l.clone(),
            None => crate::lessons::builtin()?,
        };
        let start_lesson = options.lesson;
        let export_dir = std::env::current_dir().unwrap_or_else(|_| ".".into());
        let measured_gait = config.gait.measured_source();
        let mut app = Self {
            link: SimLink::new(sim, config.clone(), comparisons),
            settings,
            recording: Recording::new(),
            runs: Runs {
                history: Default::default(),
                segment: recording::history::Segment::new(config, 0),
            },
            layout: Layout::default(),
            message: startup_note
                .map(|n| status_message::StatusMessage::new(n, status_message::MessageKind::Error)),
            export_dir: export_dir.clone(),
            pending_shots: Vec::new(),
            options,
            automation: Automation {
                script_stage: 0,
                frame_times: Vec::new(),
                frame_parts: Vec::new(),
                bench_while: Default::default(),
                last_frame: None,
                soak,
                persist: !scripted,
            },
            playing: true,
            timeline: plots::timeline::Timeline::new(),
            windows: Windows::new(
                LessonsWindow::new(lessons, start_lesson.is_some()),
                export_dir.join("gaitlab-history").display().to_string(),
            ),
            plot_context: plots::PlotContext::default(),
            gait_panel: GaitPanel {
                view: panels::GaitView::default(),
                open_next_frame: measured_gait,
            },
        };
        if let Some(i) = start_lesson {
            app.start_lesson(&cc.egui_ctx, i);
        }
        Ok(app)
    }

    /// Logs `text` and shows it in the status bar for a while.
    /// Pushes the main run's hip (the viewport's Ctrl+drag) and says so.
    fn push_hip(&mut self, impulse: [f64; 2]) {
        self.link.sim.send(SimCommand::PushHip(impulse));
        let [x, y] = impulse;
        let way = match (x.abs() >= y.abs(), x >= 0.0, y >= 0.0) {
            (true, true, _) => "forward",
            (true, false, _) => "backward",
            (false, _, true) => "up",
            (false, _, false) => "down",
        };
        let size = x.hypot(y);
        let clamped = if size >= crate::sim::MAX_PUSH_NS * (1.0 - 1e-12) {
            " (the most the lab gives: a longer drag is clamped to it)"
        } else {
            ""
        };
        self.say(
            format!(
                "pushed the hip: {size:.1} N·s {way} ({x:+.1}, {y:+.1} N·s){clamped}; Ctrl+drag from the hip pushes"
            ),
            MessageKind::Information,
        );
    }

    pub(super) fn say(&mut self, text: impl Into<String>, kind: MessageKind) {
        let text = text.into();
        if matches!(kind, MessageKind::Information) {
            log::info!("{text}");
        } else {
            log::error!("{text}");
        }
        self.message = Some(status_message::StatusMessage::new(text, kind));
    }

    /// Shows an edit's refusal; it goes to the log only once it has stood
    /// ([`status_message::REFUSAL_LOG_AFTER`]).
    pub(super) fn refuse(&mut self, text: String) {
        self.message = Some(status_message::refusal(self.message.take(), text));
    }

    /// Logs a refusal that has stood long enough (once).
    fn log_standing_refusal(&mut self) {
        if let Some(text) = self
            .message
            .as_mut()
            .and_then(|m| m.take_log(Instant::now()))
        {
            log::error!("{text}");
        }
    }
}

impl eframe::App for GaitlabApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let started = Instant::now();
        let mut parts = [0.0; automation::FRAME_PARTS.len()];
        let timed = |t: Instant| t.elapsed().as_secs_f64();
        self.record_frame_time();
        self.log_standing_refusal();
        self.sync_from_sim();
        if let Some(status) = self.link.latest.as_ref().map(|l| l.status.clone()) {
            self.playing = matches!(status, RunStatus::Playing);
        }
        self.shortcuts(&ctx);
        // scrubbing is for a paused run; replay moves the cursor with the frames
        if self.playing {
            self.timeline.to_end();
        }
        let now_s = ctx.input(|i| i.time);
        self.timeline
            .advance_replay(now_s, self.recording.main.timeline().range());
        if self.timeline.replay {
            ctx.request_repaint();
        }
        for result in self.finish_screenshots() {
            match result {
                Ok(p) => self.say(format!("saved {}", p.display()), MessageKind::Information),
                Err(e) => self.say(format!("screenshot failed: {e:#}"), MessageKind::Error),
            }
        }
        let fps = self.fps();
        let t = Instant::now();
        let menu = egui::Panel::top("menu").show(ui, |ui| self.menu_bar(ui));
        self.layout.windows_area = ctx.content_rect().with_min_y(menu.response.rect.bottom());
        egui::Panel::bottom("status").show(ui, |ui| self.status_bar(ui, fps));
        self.controls_panel(ui);
        // the lessons, the help and the tools beside the viewport, never over it
        self.dock(ui);
        parts[0] = timed(t);
        let t = Instant::now();
        // the plots take a fraction of the window (0.4 at first; dragging the split
        // changes it) and keep it when the window is resized: a resize opens the panel
        // afresh at the remembered fraction
        let content_h = ctx.content_rect().height();
        if (content_h - self.layout.plots_layout.0).abs() > 0.5 {
            self.layout.plots_layout = (content_h, self.layout.plots_layout.1.wrapping_add(1));
        }
        let plots = egui::Panel::bottom(("plots", self.layout.plots_layout.1))
            .default_size(layout::plots_height(
                content_h,
                self.settings.plots_fraction,
            ))
            .size_range(layout::PLOTS_MIN_PT..=layout::plots_max(content_h))
            .resizable(true)
            .show(ui, |ui| self.plots_panel(ui));
        if let Some(request) = plots.inner {
            self.save_plot(&ctx, request);
        }
        if content_h > 0.0 {
            self.settings.plots_fraction =
                (plots.response.rect.height() / content_h).clamp(0.2, 0.7);
        }
        parts[1] = timed(t);
        let t = Instant::now();
        let input = self.figure_input();
        let (hud, warning) = self.hud();
        let labels = self.run_labels();
        // no fill: the viewport's background is the frame's clear colour (clear_color)
        let central =
            egui::Frame::central_panel(&ctx.global_style()).fill(egui::Color32::TRANSPARENT);
        let mut push = None;
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            let drawn = viewport::viewport_ui(
                ui,
                &input,
                &self.settings,
                &mut self.layout.camera,
                &hud,
                warning.as_deref(),
                &labels,
            );
            self.layout.viewport_rect = drawn.rect;
            push = drawn.push;
        });
        if let Some(impulse) = push {
            self.push_hip(impulse);
        }
        parts[2] = timed(t);
        let t = Instant::now();
        self.draw_windows(&ctx);
        parts[3] = timed(t);
        self.run_script(&ctx);
        self.run_bench(&ctx);
        self.run_soak(&ctx);
        parts[4] = timed(started);
        if self.options.bench_frames.is_some() {
            self.automation
                .frame_parts
                .push((parts, frame.info().cpu_usage));
        }
    }

    /// The viewport's background: the central panel is not filled, so the frame's
    /// clear is the only fill under the stick figure ([`viewport::background`]).
    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        viewport::background(self.settings.dark).to_normalized_gamma_f32()
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if self.automation.persist {
            Persisted::save(storage, self.link.config.clone(), &self.settings);
        }
    }
}

impl GaitlabApp {
    /// The controls at the left: at most 30% of a narrow window, laid out afresh when
    /// the window changes size, like the plots.
    fn controls_panel(&mut self, ui: &mut egui::Ui) {
        let content = ui.ctx().content_rect();
        if (content.width() - self.layout.controls_layout.0).abs() > 0.5 {
            self.layout.controls_layout = (
                content.width(),
                self.layout.controls_layout.1.wrapping_add(1),
            );
        }
        egui::Panel::left(("controls", self.layout.controls_layout.1))
            .default_size(layout::controls_width(content.width()))
            .resizable(true)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    self.controls(ui);
                    // the last widget (a fix button under a refusal) clear of the edge
                    ui.add_space(2.0 * ui.spacing().interact_size.y);
                });
            });
    }
}

/// The initial sample of the paper's default case, at time `t_s`: what the app's unit
/// tests build their samples from.
#[cfg(test)]
pub(crate) fn test_sample(t_s: f64) -> crate::sim::Sample {
    let mut s = crate::sim::Simulation::from_config(&crate::sim::Config::default())
        .expect("the default case builds")
        .sample();
    s.t_s = t_s;
    s
}

impl GaitlabApp {
    /// The dock, when a docked window is open; what its windows ask is done after.
    /// Drawn before the plots and the viewport, it spans the window's height at the
    /// right and the viewport keeps the rest.
    pub(in crate::app) fn dock(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        let save = SaveContext::default();
        let mut app = WindowContext {
            area: self.layout.windows_area,
            config: &self.link.config,
            settings: &self.settings,
            export_dir: &self.export_dir,
            save: &save,
            history: &mut self.runs.history,
            requests: Vec::new(),
        };
        show_dock(ui, &mut self.windows, &mut app);
        let requests = app.requests;
        self.apply_requests(&ctx, requests);
    }
}

impl GaitlabApp {
    /// Draws every window, in order; what one asks is done before the next is drawn.
    pub(in crate::app) fn draw_windows(&mut self, ctx: &egui::Context) {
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
    pub(in crate::app) fn apply_requests(
        &mut self,
        ctx: &egui::Context,
        requests: Vec<AppRequest>,
    ) {
        for r in requests {
            match r {
                AppRequest::Say { text, kind } => self.say(text, kind),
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
                    let list = crate::app::panels::controls::clock_comparisons(
                        &self.link.config.controller,
                        &rates,
                    );
                    self.settings.open_live_table = !rates.is_empty();
                    self.set_comparisons(Comparison::laws(list));
                }
                AppRequest::Perform(request) => self.perform(ctx, &request),
            }
        }
    }

    /// Loads lesson `i` (0-based): its configuration, its third plot, and walks.
    pub(in crate::app) fn start_lesson(&mut self, ctx: &egui::Context, i: usize) {
        let mut requests = Vec::new();
        self.windows
            .lessons
            .start(i, self.settings.endless, &mut requests);
        self.apply_requests(ctx, requests);
    }
}
