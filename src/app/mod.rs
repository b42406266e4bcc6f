//! The desktop app: a control panel on the left, the GPU stick figure in the middle,
//! live plots below, a status bar. The simulation runs on its own thread
//! ([`sim_thread`]); the UI only reads what it publishes.
//!
//! [`GaitlabApp`] is built here and lays out each frame; its state is grouped by job:
//! `sim_link` (the simulation thread, the configuration, what was sent and read),
//! `recording` (the recent samples, the runs), `layout` (camera, viewport, panels),
//! `automation` (scripted run, frame benchmark, soak) and `windows` (every window,
//! each behind the one trait of `window`, what they ask done by `window_requests`).
//! Its other jobs live in their own modules: `state` (start options, what is
//! remembered), `sync` (to and from the simulation thread), `view_input` (what the
//! viewport is given), `files` (screenshots, CSV, presets; `save_paths` names the
//! files, `paths_window` asks for them without a file dialog), `menu` (menu bar),
//! `report_window` (the report), `controls` (left panel; `panels` draws each
//! section), `status` (status bar), `tools` (the gain map and auto-tune windows, whose
//! run row is `job_controls`), `timeline`, `history` (run history), `lessons`,
//! `animation` (GIF export), `shortcuts` and `script` (scripted run, frame benchmark).

pub mod animation;
mod automation;
mod axis_ticks;
pub mod background_job;
pub mod bench_while;
mod colors;
mod error;
pub use error::{AppError, AppResult};
mod comparison_table;
mod controls;
mod dock;
mod files;
mod fonts;
pub mod gain_map;
mod guide;
mod guide_pages;
mod hardware_plots;
mod help;
pub mod history;
pub mod history_window;
mod job_controls;
pub mod layout;
pub mod lessons;
mod menu;
mod metric_text;
mod number_text;
pub mod panels;
pub mod paths_window;
pub mod plot_buffer;
pub mod plot_controls;
mod plot_series;
pub mod plot_values;
pub mod plots;
mod plots_panel;
mod recording;
mod report_window;
mod run_samples;
pub mod sample_ring;
pub mod save_paths;
mod script;
pub use script::MAX_BENCH_FRAMES;
mod shortcuts;
mod sim_link;
pub mod sim_messages;
pub mod sim_thread;
mod sim_worker;
pub mod soak;
mod state;
mod status;
mod status_message;
mod sync;
pub mod timeline;
mod tools;
pub mod tune_window;
mod view_input;
pub mod viewport;
mod viewport_room;
mod viewport_ruler;
mod viewport_text;
mod window;
mod window_requests;
mod windows;

use crate::app::sim_messages::Comparison;
use std::time::Instant;

use anyhow::{Context, Result};

use crate::render::pipeline::StickRenderer;
use crate::sim::{Config, ControllerKind};

use automation::Automation;
use files::PendingShot;
use layout::Layout;
use lessons::LessonsWindow;
use panels::UiSettings;
use plots::PlotBuffer;
use recording::{Recording, Runs};
use sim_link::SimLink;
use sim_thread::{RunStatus, SimCommand, SimHandle, Speed};
use state::Persisted;
use windows::Windows;

pub use files::{ShotKind, save_color_image};
pub use script::print_frame_stats;
pub use state::{AppOptions, StartView};

/// Lane spacing when the compared bipeds are drawn in lanes, m.
pub const LANE_M: f64 = 2.1;

/// Steps used when "endless" is on.
const ENDLESS_STEPS: usize = 1_000_000;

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
    timeline: timeline::Timeline,
    /// The windows: lessons, history, tools, export, help, paths, report.
    windows: Windows,
    /// The gait panel's measured-gait view (its overlay and what it worked out), and
    /// whether to open the panel on the next frame.
    gait_view: (panels::GaitView, bool),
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
        let settings = start_settings(&options, persisted.ui, scripted);
        if settings.endless {
            config.simulation.steps = ENDLESS_STEPS;
        }
        install_renderer(cc)?;
        let (sim, comparisons) = start_sim(cc, &config, &settings, &options)?;
        cc.egui_ctx.set_fonts(fonts::definitions());
        cc.egui_ctx.set_zoom_factor(settings.ui_scale);
        let soak = options.soak.clone().map(soak::Soak::new);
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
                segment: history::Segment::new(config, 0),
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
            timeline: timeline::Timeline::new(),
            windows: Windows::new(
                LessonsWindow::new(lessons, start_lesson.is_some()),
                export_dir.join("gaitlab-history").display().to_string(),
            ),
            gait_view: (panels::GaitView::default(), measured_gait),
        };
        if let Some(i) = start_lesson {
            app.start_lesson(&cc.egui_ctx, i);
        }
        Ok(app)
    }

    /// Logs `text` and shows it in the status bar for a while.
    pub(super) fn say(&mut self, text: impl Into<String>, error: bool) {
        let text = text.into();
        if error {
            log::error!("{text}");
        } else {
            log::info!("{text}");
        }
        let kind = if error {
            status_message::MessageKind::Error
        } else {
            status_message::MessageKind::Information
        };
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
                Ok(p) => self.say(format!("saved {}", p.display()), false),
                Err(e) => self.say(format!("screenshot failed: {e:#}"), true),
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
        egui::CentralPanel::default().frame(central).show(ui, |ui| {
            self.layout.viewport_rect = viewport::viewport_ui(
                ui,
                &input,
                &self.settings,
                &mut self.layout.camera,
                &hud,
                warning.as_deref(),
                &labels,
            )
            .rect;
        });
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

/// The UI settings a start uses: the remembered ones (the defaults for a scripted run),
/// with what the command line asks.
fn start_settings(options: &AppOptions, remembered: UiSettings, scripted: bool) -> UiSettings {
    let mut settings = if scripted {
        UiSettings::default()
    } else {
        remembered
    };
    if options.max_speed || options.soak.is_some() {
        settings.max_speed = true;
    }
    if options.soak.is_some() {
        settings.endless = true;
    }
    if options.lanes {
        settings.lanes = true;
    }
    for view in &options.views {
        match view {
            StartView::OnePlotPerJoint => settings.per_joint_plots = true,
            StartView::Presenter if !settings.presenter => {
                settings.presenter = true;
                settings.presenter_switched();
            }
            StartView::Presenter => {}
        }
    }
    settings
}

/// The stick figure's renderer, in egui-wgpu's callback resources.
fn install_renderer(cc: &eframe::CreationContext<'_>) -> Result<()> {
    let render_state = cc
        .wgpu_render_state
        .as_ref()
        .context("gaitlab needs the wgpu renderer")?;
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(StickRenderer::new(
            &render_state.device,
            render_state.target_format,
        ));
    let info = render_state.adapter.get_info();
    log::info!(
        "wgpu adapter: {:?} {} ({:?})",
        info.backend,
        info.name,
        info.device_type
    );
    Ok(())
}

/// The simulation thread on `config`, at the settings' speed, with the comparisons the
/// command line asks (a soak compares both SMC laws unless told otherwise).
fn start_sim(
    cc: &eframe::CreationContext<'_>,
    config: &Config,
    settings: &UiSettings,
    options: &AppOptions,
) -> Result<(SimHandle, Vec<Comparison>)> {
    let ctx = cc.egui_ctx.clone();
    let sim = SimHandle::spawn(config.clone(), true, move || ctx.request_repaint())?;
    let speed = if settings.max_speed {
        Speed::AsFastAsPossible
    } else {
        Speed::Factor(settings.speed)
    };
    sim.send(SimCommand::SetSpeed(speed));
    // a soak walks without stopping whatever the saved settings say
    if settings.pause_at_step && options.soak.is_none() {
        sim.send(SimCommand::PauseAtStepChange(true));
    }
    let mut compare = options.compare.clone();
    if options.soak.is_some() && compare.is_empty() {
        compare = vec![ControllerKind::SmcSign, ControllerKind::SmcBoundaryLayer];
    }
    let comparisons: Vec<Comparison> = compare
        .iter()
        .map(|&kind| {
            let mut c = config.controller;
            c.kind = kind;
            Comparison::law(kind.label(), c)
        })
        .collect();
    if !comparisons.is_empty() {
        sim.send(SimCommand::SetComparisons(comparisons.clone()));
    }
    Ok((sim, comparisons))
}

fn apply_theme(ctx: &egui::Context, dark: bool) {
    ctx.set_theme(if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    });
}

/// Opens the window and runs until it closes.
pub fn run_app(options: AppOptions) -> Result<()> {
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size(options.window_size.unwrap_or([1280.0, 800.0]))
            .with_min_inner_size([800.0, 500.0])
            .with_title("gaitlab: five-link exoskeleton walking lab"),
        renderer: eframe::Renderer::Wgpu,
        // dithering costs a software rasterizer about 6% of a frame and buys nothing
        // on flat UI colours
        dithering: false,
        ..Default::default()
    };
    let result = eframe::run_native(
        "gaitlab",
        native,
        Box::new(move |cc| {
            apply_theme(&cc.egui_ctx, true);
            let app = GaitlabApp::new(cc, options)
                .map_err(|e| -> Box<dyn std::error::Error + Send + Sync> { e.into() })?;
            apply_theme(&cc.egui_ctx, app.settings.dark);
            menu::apply_presenter(&cc.egui_ctx, app.settings.presenter);
            Ok(Box::new(app))
        }),
    );
    result.map_err(|e| anyhow::anyhow!("the window could not run: {e}"))?;
    if let Some(why) = soak::SOAK_FAILURE.get() {
        anyhow::bail!("the soak failed: {why}");
    }
    Ok(())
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

/// The plant's first moments μⱼ with leg A and with leg B on the ground (zero where
/// the plant does not build: the panels say why).
fn plant_first_moments(config: &crate::sim::Config) -> [[f64; crate::sim::N]; 2] {
    let lengths = config.model.links().map(|k| k.length_m);
    let mut out = [[0.0; crate::sim::N]; 2];
    for (leg, plant) in [config.plant, config.plant.relabeled()].iter().enumerate() {
        if let Ok(p) = plant.build(&config.model) {
            let p = crate::sim::regressor::physical_parameters(&p);
            out[leg] = crate::sim::regressor::base_parameters(&lengths, &p).first_moment;
        }
    }
    out
}
