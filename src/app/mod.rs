//! The desktop app: a control panel on the left, the GPU stick figure in the middle,
//! live plots below, a status bar. The simulation runs on its own thread
//! ([`sim_thread`]); the UI only reads what it publishes.

pub mod panels;
pub mod plots;
pub mod sim_thread;
pub mod viewport;

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use anyhow::{Context, Result};
use egui::{Color32, Key, KeyboardShortcut, Modifiers, RichText};

use crate::export;
use crate::render::pipeline::StickRenderer;
use crate::render::{FigureInput, WorldPose};
use crate::sim::{Config, JOINT_NAMES, N, coords};

use panels::UiSettings;
use plots::PlotBuffer;
use sim_thread::{RunStatus, SimCommand, SimHandle, Speed};
use viewport::ViewportCamera;

/// Lane spacing when the compared bipeds are drawn in lanes, m.
pub const LANE_M: f64 = 2.1;

/// Steps used when "endless" is on.
const ENDLESS_STEPS: usize = 1_000_000;

/// How the app is started.
#[derive(Clone, Debug, Default)]
pub struct AppOptions {
    /// Preset to start from (default: the last parameters, or Case 1).
    pub preset: Option<String>,
    /// Scripted run for tests: walk this many simulated seconds, then save.
    pub script_seconds: Option<f64>,
    /// Screenshot path for the scripted run.
    pub screenshot: Option<PathBuf>,
    /// Viewport-only screenshot path for the scripted run.
    pub viewport_screenshot: Option<PathBuf>,
    /// CSV path for the scripted run.
    pub csv: Option<PathBuf>,
    /// Render this many frames, print the frame-time median and p95, and exit.
    pub bench_frames: Option<usize>,
    /// Simulation speed for benchmarks: as fast as possible.
    pub max_speed: bool,
    /// Start from this configuration (before `preset`).
    pub config: Option<Config>,
    /// Controllers to run beside the main one from the start.
    pub compare: Vec<crate::sim::ControllerKind>,
    /// Compared bipeds in lanes.
    pub lanes: bool,
}

/// What a screenshot covers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShotKind {
    /// The whole window.
    Window,
    /// The viewport alone.
    Viewport,
}

struct PendingShot {
    kind: ShotKind,
    path: PathBuf,
    image: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    viewport_px: egui::Rect,
}

/// A report being generated on its own thread.
struct ReportJob {
    out: PathBuf,
    progress: Arc<Mutex<(f32, String)>>,
    result: Arc<Mutex<Option<std::result::Result<usize, String>>>>,
}

#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, Default)]
#[serde(default)]
struct Persisted {
    config: Option<Config>,
    ui: UiSettings,
}

/// The gaitlab window.
pub struct GaitlabApp {
    sim: SimHandle,
    config: Config,
    settings: UiSettings,
    last_sent: Config,
    gait_error: Option<String>,
    model_error: Option<String>,
    cursor: u64,
    generation: u64,
    buffer: PlotBuffer,
    latest: Option<sim_thread::Shared>,
    camera: ViewportCamera,
    viewport_rect: egui::Rect,
    message: Option<(String, bool, Instant)>,
    export_dir: String,
    show_paths_window: bool,
    pending_shot: Option<PendingShot>,
    options: AppOptions,
    script_stage: u8,
    frame_times: Vec<f64>,
    last_frame: Option<Instant>,
    playing: bool,
    trail: Vec<WorldPose>,
    trail_last_t: f64,
    persist: bool,
    report_job: Option<ReportJob>,
    /// Controllers running beside the main one.
    comparisons: Vec<(String, crate::sim::ControllerParams)>,
    track_cursors: Vec<u64>,
    track_buffers: Vec<PlotBuffer>,
    swing_path_cache: Option<SwingPathCache>,
}

type SwingPathCache = (
    (crate::sim::GaitParams, crate::sim::ModelParams),
    Vec<[f64; 2]>,
);

/// Colours of the compared runs (main first): torso tint, plot lines, labels.
pub const TRACK_COLORS: [[f32; 4]; 4] = [
    [0.93, 0.93, 0.93, 1.0],
    [0.30, 0.85, 0.40, 1.0],
    [0.95, 0.35, 0.85, 1.0],
    [0.95, 0.85, 0.25, 1.0],
];

impl GaitlabApp {
    /// Creates the app (the renderer goes into egui-wgpu's callback resources).
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Result<Self> {
        let scripted = options.script_seconds.is_some() || options.bench_frames.is_some();
        let persisted: Persisted = if scripted {
            Persisted::default()
        } else {
            cc.storage
                .and_then(|s| eframe::get_value(s, "gaitlab"))
                .unwrap_or_default()
        };
        let mut config = match (&options.config, &options.preset) {
            (Some(c), _) => *c,
            (None, Some(name)) => Config::preset(name)?,
            (None, None) => persisted
                .config
                .filter(|c| c.validate().is_ok())
                .unwrap_or_default(),
        };
        let mut settings = persisted.ui;
        if scripted {
            settings = UiSettings::default();
        }
        if options.max_speed {
            settings.max_speed = true;
        }
        if options.lanes {
            settings.lanes = true;
        }
        if settings.endless {
            config.simulation.steps = ENDLESS_STEPS;
        }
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
        let ctx = cc.egui_ctx.clone();
        let sim = SimHandle::spawn(config, true, move || ctx.request_repaint())?;
        let speed = if settings.max_speed {
            Speed::AsFastAsPossible
        } else {
            Speed::Factor(settings.speed)
        };
        sim.send(SimCommand::SetSpeed(speed));
        let comparisons: Vec<(String, crate::sim::ControllerParams)> = options
            .compare
            .iter()
            .map(|&kind| {
                let mut c = config.controller;
                c.kind = kind;
                (kind.label().to_string(), c)
            })
            .collect();
        if !comparisons.is_empty() {
            sim.send(SimCommand::SetComparisons(comparisons.clone()));
        }
        cc.egui_ctx.set_zoom_factor(settings.ui_scale);
        let export_dir = std::env::current_dir()
            .map(|p| p.display().to_string())
            .unwrap_or_else(|_| ".".into());
        Ok(Self {
            sim,
            last_sent: config,
            config,
            settings,
            gait_error: None,
            model_error: None,
            cursor: 0,
            generation: 0,
            buffer: PlotBuffer::default(),
            latest: None,
            camera: ViewportCamera::default(),
            viewport_rect: egui::Rect::NOTHING,
            message: None,
            export_dir,
            show_paths_window: false,
            pending_shot: None,
            options,
            script_stage: 0,
            frame_times: Vec::new(),
            last_frame: None,
            playing: true,
            trail: Vec::new(),
            trail_last_t: f64::NEG_INFINITY,
            persist: !scripted,
            report_job: None,
            comparisons,
            track_cursors: Vec::new(),
            track_buffers: Vec::new(),
            swing_path_cache: None,
        })
    }

    fn say(&mut self, text: impl Into<String>, error: bool) {
        let text = text.into();
        if error {
            log::error!("{text}");
        } else {
            log::info!("{text}");
        }
        self.message = Some((text, error, Instant::now()));
    }

    /// Pulls what the simulation published since the last frame.
    fn sync_from_sim(&mut self) {
        let (shared, new) = self.sim.read_since(self.cursor);
        if shared.generation != self.generation || self.track_buffers.len() != shared.tracks.len() {
            self.track_cursors = vec![0; shared.tracks.len()];
            self.track_buffers = (0..shared.tracks.len())
                .map(|_| PlotBuffer::default())
                .collect();
        }
        let tracks = self.sim.read_tracks_since(&self.track_cursors);
        for (k, new_t) in tracks.into_iter().enumerate() {
            if let (Some(cursor), Some(buf), Some(t)) = (
                self.track_cursors.get_mut(k),
                self.track_buffers.get_mut(k),
                shared.tracks.get(k),
            ) {
                *cursor = (*cursor).max(t.first_seq) + new_t.len() as u64;
                buf.extend(new_t);
            }
        }
        if shared.generation != self.generation {
            self.generation = shared.generation;
            self.buffer.clear();
            self.trail.clear();
            self.trail_last_t = f64::NEG_INFINITY;
            self.cursor = 0;
            let (shared, new) = self.sim.read_since(0);
            self.cursor = shared.first_seq + new.len() as u64;
            self.absorb(&new);
            self.latest = Some(shared);
            return;
        }
        self.cursor = self.cursor.max(shared.first_seq) + new.len() as u64;
        self.absorb(&new);
        self.latest = Some(shared);
    }

    fn absorb(&mut self, new: &[crate::sim::simulate::Sample]) {
        let model = self.config.model.build().ok();
        for s in new {
            if s.t_s - self.trail_last_t >= self.settings.trail_every_ms / 1000.0 - 1e-9
                && let Some(m) = &model
            {
                self.trail
                    .push(crate::render::stick::world_pose(m, s, false));
                self.trail_last_t = s.t_s;
                if self.trail.len() > 400 {
                    self.trail.remove(0);
                }
            }
        }
        self.buffer.extend(new.iter().copied());
    }

    /// Validates the edited parameters and sends them if they changed and are valid.
    fn send_config_if_valid(&mut self) {
        let mut c = self.config;
        c.simulation.steps = if self.settings.endless {
            ENDLESS_STEPS
        } else {
            self.config.simulation.steps.max(1)
        };
        self.config.simulation.steps = c.simulation.steps;
        let check = panels::check_edit(&c);
        self.model_error = check.model_error.clone();
        self.gait_error = check.gait_error.clone();
        if let Some(e) = &check.other_error {
            self.say(format!("not applied: {e}"), true);
        }
        if !check.ok() {
            return;
        }
        if c != self.last_sent {
            self.sim.send(SimCommand::SetConfig(Box::new(c)));
            self.last_sent = c;
        }
    }

    fn load_config(&mut self, config: Config, what: &str) {
        self.config = config;
        self.send_config_if_valid();
        self.sim.send(SimCommand::Reset);
        self.say(format!("loaded {what}"), false);
    }

    fn set_playing(&mut self, on: bool) {
        self.playing = on;
        self.sim.send(SimCommand::Play(on));
    }

    /// The desired swing-tip path of a whole step in the stance frame, rebuilt only
    /// when the gait or the model changes (building a gait checks it along the path).
    fn desired_swing_path_local(&mut self) -> Vec<[f64; 2]> {
        let Some(applied) = self.latest.as_ref().map(|l| l.applied) else {
            return Vec::new();
        };
        let key = (applied.gait, applied.model);
        if let Some((k, path)) = &self.swing_path_cache
            && *k == key
        {
            return path.clone();
        }
        let path: Vec<[f64; 2]> = applied
            .model
            .build()
            .ok()
            .and_then(|m| applied.gait.build(&m).ok())
            .map(|g| {
                let tc = g.period();
                (0..=100)
                    .map(|i| g.cartesian(tc * i as f64 / 100.0).1[0])
                    .collect()
            })
            .unwrap_or_default();
        self.swing_path_cache = Some((key, path.clone()));
        path
    }

    fn figure_input(&mut self) -> FigureInput {
        let local_path = self.desired_swing_path_local();
        let Some(latest) = self.latest.as_ref().and_then(|l| l.latest) else {
            return FigureInput::default();
        };
        let Ok(model) = latest_model(self) else {
            return FigureInput::default();
        };
        let actual = crate::render::stick::world_pose(&model, &latest, false);
        let desired = crate::render::stick::world_pose(&model, &latest, true);
        let com = model.center_of_mass(&coords::theta_from_q(&latest.q));
        let desired_swing_path = local_path
            .iter()
            .map(|p| [p[0] + latest.stance_x_m, p[1]])
            .collect();
        FigureInput {
            actual: Some(actual),
            desired: Some(desired),
            desired_swing_path,
            actual_swing_path: self
                .buffer
                .current_step()
                .map(|s| s.swing_tip_world)
                .collect(),
            hip_path: self.buffer.iter().map(|s| s.hip_world).collect(),
            trail: self.trail.clone(),
            com: Some([com[0] + latest.stance_x_m, com[1]]),
            companions: self.companions(&model),
        }
    }

    fn companions(&self, model: &crate::sim::BipedModel) -> Vec<crate::render::Companion> {
        let Some(l) = &self.latest else {
            return Vec::new();
        };
        l.tracks
            .iter()
            .enumerate()
            .filter_map(|(k, t)| {
                let s = t.latest?;
                Some(crate::render::Companion {
                    pose: crate::render::stick::world_pose(model, &s, false),
                    tint: TRACK_COLORS[(k + 1) % TRACK_COLORS.len()],
                    lane_offset_m: if self.settings.lanes {
                        (k + 1) as f64 * LANE_M
                    } else {
                        0.0
                    },
                    alpha: if self.settings.lanes { 1.0 } else { 0.6 },
                })
            })
            .collect()
    }

    /// Sets the controllers that run beside the main one (resets every run).
    pub fn set_comparisons(&mut self, list: Vec<(String, crate::sim::ControllerParams)>) {
        self.comparisons = list.clone();
        self.sim.send(SimCommand::SetComparisons(list));
    }

    fn compare_ui(&mut self, ui: &mut egui::Ui) {
        use crate::sim::ControllerKind;
        ui.small("Run other controllers beside this one, in lock step, on the same gait, disturbance and plant.");
        ui.horizontal_wrapped(|ui| {
            for kind in ControllerKind::ALL {
                if ui
                    .button(format!("+ {}", kind.label()))
                    .on_hover_text("Add this law (with the gains above) to the comparison")
                    .clicked()
                    && self.comparisons.len() < TRACK_COLORS.len() - 1
                {
                    let mut c = self.config.controller;
                    c.kind = kind;
                    let mut list = self.comparisons.clone();
                    list.push((kind.label().to_string(), c));
                    self.set_comparisons(list);
                }
            }
        });
        ui.horizontal(|ui| {
            if ui
                .button("CTC vs SMC")
                .on_hover_text("Main: CTC; beside it: SMC with boundary layer")
                .clicked()
            {
                self.config.controller.kind = ControllerKind::Ctc;
                self.send_config_if_valid();
                let mut smc = self.config.controller;
                smc.kind = ControllerKind::SmcBoundaryLayer;
                self.set_comparisons(vec![("SMC boundary layer".into(), smc)]);
            }
            if !self.comparisons.is_empty() && ui.button("Clear").clicked() {
                self.set_comparisons(Vec::new());
            }
            ui.checkbox(&mut self.settings.lanes, "lanes")
                .on_hover_text("One lane per biped instead of overlaying them");
        });
    }

    // ----- exports, all through these functions (menus, shortcuts, script) -----

    /// Asks egui for a screenshot; it is saved when the pixels arrive.
    pub fn request_screenshot(&mut self, ctx: &egui::Context, kind: ShotKind, path: PathBuf) {
        let slot = Arc::new(Mutex::new(None));
        let sink = slot.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |img| {
            if let Ok(mut s) = sink.lock() {
                *s = Some(img);
            }
            repaint.request_repaint();
        });
        let ppp = ctx.pixels_per_point();
        let r = self.viewport_rect;
        self.pending_shot = Some(PendingShot {
            kind,
            path,
            image: slot,
            viewport_px: egui::Rect::from_min_max(
                (r.min.to_vec2() * ppp).to_pos2(),
                (r.max.to_vec2() * ppp).to_pos2(),
            ),
        });
    }

    fn finish_screenshot(&mut self) -> Option<Result<PathBuf>> {
        let shot = self.pending_shot.as_ref()?;
        let image = shot.image.lock().ok()?.take()?;
        let shot = self.pending_shot.take()?;
        Some(save_color_image(&image, shot.kind, shot.viewport_px, &shot.path).map(|_| shot.path))
    }

    /// Writes the recorded run as CSV (same columns as `gaitlab run --csv`).
    pub fn export_csv(&mut self, path: &Path) -> Result<usize> {
        let samples = self.sim.recorded();
        export::write_csv(path, &samples)?;
        Ok(samples.len())
    }

    /// Writes the current parameters as a preset file.
    pub fn save_preset(&mut self, path: &Path) -> Result<()> {
        let mut c = self.config;
        if self.settings.endless {
            c.simulation.steps = 1;
        }
        export::write_atomically(path, c.to_toml_string().as_bytes())
            .with_context(|| format!("saving preset {}", path.display()))
    }

    fn default_path(&self, name: &str) -> PathBuf {
        Path::new(&self.export_dir).join(name)
    }

    fn pick_save_path(&mut self, filter: &str, ext: &str, name: &str) -> Option<PathBuf> {
        let picked = rfd::FileDialog::new()
            .add_filter(filter, &[ext])
            .set_directory(&self.export_dir)
            .set_file_name(name)
            .save_file();
        if picked.is_none() {
            // no portal, or cancelled: offer the path field
            self.show_paths_window = true;
        }
        picked
    }

    fn menu_screenshot(&mut self, ctx: &egui::Context, kind: ShotKind) {
        let name = match kind {
            ShotKind::Window => "gaitlab-window.png",
            ShotKind::Viewport => "gaitlab-viewport.png",
        };
        if let Some(path) = self.pick_save_path("PNG image", "png", name) {
            self.request_screenshot(ctx, kind, path);
        }
    }

    fn menu_csv(&mut self) {
        if let Some(path) = self.pick_save_path("CSV", "csv", "gaitlab-run.csv") {
            self.csv_to(&path);
        }
    }

    fn csv_to(&mut self, path: &Path) {
        match self.export_csv(path) {
            Ok(n) => self.say(format!("wrote {n} rows to {}", path.display()), false),
            Err(e) => self.say(format!("CSV export failed: {e:#}"), true),
        }
    }

    fn menu_save_preset(&mut self) {
        if let Some(path) = self.pick_save_path("gaitlab preset", "toml", "my-preset.toml") {
            match self.save_preset(&path) {
                Ok(()) => self.say(format!("saved preset {}", path.display()), false),
                Err(e) => self.say(format!("{e:#}"), true),
            }
        }
    }

    fn open_preset_file(&mut self, path: &Path) {
        match std::fs::read_to_string(path)
            .with_context(|| format!("reading {}", path.display()))
            .and_then(|s| Config::from_toml_str(&s).map_err(anyhow::Error::from))
        {
            Ok(c) => self.load_config(c, &path.display().to_string()),
            Err(e) => self.say(format!("cannot load preset: {e:#}"), true),
        }
    }

    /// Starts `gaitlab reproduce` into `out` on a background thread.
    pub fn start_report(&mut self, ctx: &egui::Context, out: PathBuf) {
        if self.report_job.is_some() {
            self.say("a report is already being generated", true);
            return;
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
                            .map_err(|e| format!("{e:#}")),
                    );
                }
                repaint.request_repaint();
            });
        match spawned {
            Ok(_) => {
                self.report_job = Some(ReportJob {
                    out,
                    progress,
                    result,
                })
            }
            Err(e) => self.say(format!("cannot start the report: {e}"), true),
        }
    }

    fn report_window(&mut self, ctx: &egui::Context) {
        let Some(job) = &self.report_job else { return };
        let done = job.result.lock().ok().and_then(|mut g| g.take());
        if let Some(done) = done {
            let out = job.out.clone();
            self.report_job = None;
            match done {
                Ok(n) => self.say(
                    format!("report: {n} files in {} (open report.html)", out.display()),
                    false,
                ),
                Err(e) => self.say(format!("report failed: {e}"), true),
            }
            return;
        }
        let (fraction, what) = job
            .progress
            .lock()
            .map(|g| g.clone())
            .unwrap_or((0.0, String::new()));
        egui::Window::new("Generating the report")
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

    // ----- UI pieces -----

    fn menu_bar(&mut self, ui: &mut egui::Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Save screenshot…  (Ctrl+S)").clicked() {
                    self.menu_screenshot(ui.ctx(), ShotKind::Window);
                }
                if ui.button("Save viewport image…").clicked() {
                    self.menu_screenshot(ui.ctx(), ShotKind::Viewport);
                }
                if ui.button("Export CSV…  (Ctrl+E)").clicked() {
                    self.menu_csv();
                }
                ui.separator();
                if ui.button("Open preset…").clicked() {
                    if let Some(p) = rfd::FileDialog::new()
                        .add_filter("gaitlab preset", &["toml"])
                        .set_directory(&self.export_dir)
                        .pick_file()
                    {
                        self.open_preset_file(&p);
                    } else {
                        self.show_paths_window = true;
                    }
                }
                if ui.button("Save preset…").clicked() {
                    self.menu_save_preset();
                }
                if ui.button("Paths (no file dialog)…").clicked() {
                    self.show_paths_window = true;
                }
            });
            ui.menu_button("Paper", |ui| {
                for (name, label) in [
                    ("case1", "Case 1: CTC, no disturbance"),
                    ("case2-ctc", "Case 2: CTC under disturbance"),
                    ("case2-smc", "Case 2: SMC, boundary layer"),
                    ("case2-smc-sign", "Case 2: SMC, sign()"),
                ] {
                    if ui.button(label).clicked() {
                        match Config::preset(name) {
                            Ok(c) => self.load_config(c, label),
                            Err(e) => self.say(e.to_string(), true),
                        }
                    }
                }
                ui.separator();
                if ui
                    .button("Lab: CTC vs SMC with a 20 kg pack")
                    .on_hover_text("Case 1's gait, a 20 kg pack the controllers do not know about, CTC beside SMC")
                    .clicked()
                {
                    let mut c = Config::default();
                    c.plant.payload_kg = 20.0;
                    c.plant.payload_height_m = 0.5;
                    self.load_config(c, "CTC vs SMC with a 20 kg pack");
                    let mut smc = c.controller;
                    smc.kind = crate::sim::ControllerKind::SmcBoundaryLayer;
                    self.set_comparisons(vec![("SMC boundary layer".into(), smc)]);
                }
                if ui
                    .button("Generate report…")
                    .on_hover_text(
                        "Run every case and write the figures, CSVs and report.html into a folder",
                    )
                    .clicked()
                {
                    let picked = rfd::FileDialog::new()
                        .set_directory(&self.export_dir)
                        .pick_folder();
                    let out = picked.unwrap_or_else(|| self.default_path("gaitlab-report"));
                    self.start_report(ui.ctx(), out);
                }
            });
            ui.menu_button("View", |ui| {
                let ov = &mut self.settings.overlays;
                ui.checkbox(&mut ov.ghost, "Desired pose (ghost)");
                ui.checkbox(&mut ov.swing_paths, "Swing-tip paths");
                ui.checkbox(&mut ov.hip_path, "Hip path");
                ui.checkbox(&mut ov.trail, "Stick-diagram trail");
                ui.checkbox(&mut ov.com, "Centre of mass");
                ui.add(
                    egui::Slider::new(&mut self.settings.trail_every_ms, 20.0..=500.0)
                        .text("trail every [ms]"),
                );
                ui.separator();
                ui.checkbox(&mut self.settings.follow, "Camera follows the hip");
                if ui.checkbox(&mut self.settings.dark, "Dark theme").changed() {
                    apply_theme(ui.ctx(), self.settings.dark);
                }
                if ui
                    .add(
                        egui::Slider::new(&mut self.settings.ui_scale, 0.75..=2.5).text("UI scale"),
                    )
                    .on_hover_text("Larger for projectors")
                    .changed()
                {
                    ui.ctx().set_zoom_factor(self.settings.ui_scale);
                }
            });
        });
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        let mut changed = false;
        egui::CollapsingHeader::new(RichText::new("Run").strong())
            .default_open(true)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    let label = if self.playing { "Pause" } else { "Play" };
                    if ui.button(label).on_hover_text("Space").clicked() {
                        self.set_playing(!self.playing);
                    }
                    if ui
                        .button("Step")
                        .on_hover_text("One RK4 step (Right arrow)")
                        .clicked()
                    {
                        self.playing = false;
                        self.sim.send(SimCommand::Step);
                    }
                    if ui
                        .button("Reset")
                        .on_hover_text("Back to the initial state (R)")
                        .clicked()
                    {
                        self.sim.send(SimCommand::Reset);
                    }
                });
                ui.horizontal(|ui| {
                    let mut speed_changed = ui
                        .add_enabled(
                            !self.settings.max_speed,
                            egui::Slider::new(&mut self.settings.speed, 0.05..=10.0)
                                .logarithmic(true)
                                .text("speed ×"),
                        )
                        .on_hover_text("Simulated time per wall time: 0.05× slow motion to 10×")
                        .changed();
                    speed_changed |= ui
                        .checkbox(&mut self.settings.max_speed, "max")
                        .on_hover_text("As fast as possible")
                        .changed();
                    if speed_changed {
                        self.sim
                            .send(SimCommand::SetSpeed(if self.settings.max_speed {
                                Speed::AsFastAsPossible
                            } else {
                                Speed::Factor(self.settings.speed)
                            }));
                    }
                });
                ui.horizontal(|ui| {
                    changed |= ui.checkbox(&mut self.settings.endless, "Endless").changed();
                    if !self.settings.endless {
                        let mut steps = self.config.simulation.steps.min(10_000) as u32;
                        if ui
                            .add(
                                egui::DragValue::new(&mut steps)
                                    .range(1..=10_000)
                                    .suffix(" steps"),
                            )
                            .on_hover_text("Steps to walk")
                            .changed()
                        {
                            self.config.simulation.steps = steps as usize;
                            changed = true;
                        }
                    }
                });
                let mut dt_ms = self.config.simulation.dt_s * 1000.0;
                if panels::number(
                    ui,
                    "dt",
                    &mut dt_ms,
                    0.1..=10.0,
                    "ms",
                    "RK4 time step; applies on reset (default 1 ms)",
                ) {
                    self.config.simulation.dt_s = dt_ms / 1000.0;
                    changed = true;
                }
            });
        egui::CollapsingHeader::new(RichText::new("Controller and gains").strong())
            .default_open(true)
            .show(ui, |ui| {
                changed |= panels::gains_ui(ui, &mut self.config, &mut self.settings.same_gains);
                ui.small("Gains, controller and disturbance apply at once.");
            });
        egui::CollapsingHeader::new(RichText::new("Compare").strong())
            .default_open(false)
            .show(ui, |ui| self.compare_ui(ui));
        egui::CollapsingHeader::new(RichText::new("Disturbance (eq. 50)").strong())
            .default_open(true)
            .show(ui, |ui| {
                changed |= panels::disturbance_ui(ui, &mut self.config);
            });
        egui::CollapsingHeader::new(RichText::new("Plant and actuators").strong())
            .default_open(false)
            .show(ui, |ui| {
                ui.small("What the real biped has that the controller's model does not. Plant: from the next step; limits: at once.");
                changed |= panels::plant_ui(ui, &mut self.config);
            });
        egui::CollapsingHeader::new(RichText::new("Gait (Section III)").strong())
            .default_open(false)
            .show(ui, |ui| {
                ui.small("Applies from the next step.");
                changed |= panels::gait_ui(ui, &mut self.config.gait, self.gait_error.as_deref());
            });
        egui::CollapsingHeader::new(RichText::new("Model (Table II)").strong())
            .default_open(false)
            .show(ui, |ui| {
                ui.small("Applies from the next step.");
                changed |=
                    panels::model_ui(ui, &mut self.config.model, self.model_error.as_deref());
            });
        egui::CollapsingHeader::new(RichText::new("Presets").strong())
            .default_open(true)
            .show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    for (name, _) in crate::sim::config::PRESETS {
                        if ui
                            .button(name)
                            .on_hover_text("Load this preset and reset")
                            .clicked()
                        {
                            match Config::preset(name) {
                                Ok(c) => self.load_config(c, name),
                                Err(e) => self.say(e.to_string(), true),
                            }
                        }
                    }
                });
                ui.horizontal(|ui| {
                    if ui.button("Open…").clicked() {
                        if let Some(p) = rfd::FileDialog::new()
                            .add_filter("gaitlab preset", &["toml"])
                            .pick_file()
                        {
                            self.open_preset_file(&p);
                        } else {
                            self.show_paths_window = true;
                        }
                    }
                    if ui.button("Save…").clicked() {
                        self.menu_save_preset();
                    }
                });
            });
        if changed {
            self.send_config_if_valid();
        }
    }

    fn paths_window(&mut self, ctx: &egui::Context) {
        let mut open = self.show_paths_window;
        let mut action: Option<u8> = None;
        egui::Window::new("Save and open by path")
            .open(&mut open)
            .resizable(true)
            .show(ctx, |ui| {
                ui.label("When no file dialog can open, type a folder here.");
                ui.horizontal(|ui| {
                    ui.label("Folder");
                    ui.text_edit_singleline(&mut self.export_dir);
                });
                ui.horizontal(|ui| {
                    if ui.button("Save window PNG").clicked() {
                        action = Some(0);
                    }
                    if ui.button("Save viewport PNG").clicked() {
                        action = Some(1);
                    }
                    if ui.button("Export CSV").clicked() {
                        action = Some(2);
                    }
                    if ui.button("Save preset").clicked() {
                        action = Some(3);
                    }
                    if ui.button("Open my-preset.toml").clicked() {
                        action = Some(4);
                    }
                });
            });
        self.show_paths_window = open;
        match action {
            Some(0) => self.request_screenshot(
                ctx,
                ShotKind::Window,
                self.default_path("gaitlab-window.png"),
            ),
            Some(1) => self.request_screenshot(
                ctx,
                ShotKind::Viewport,
                self.default_path("gaitlab-viewport.png"),
            ),
            Some(2) => {
                let p = self.default_path("gaitlab-run.csv");
                self.csv_to(&p);
            }
            Some(3) => {
                let p = self.default_path("my-preset.toml");
                match self.save_preset(&p) {
                    Ok(()) => self.say(format!("saved preset {}", p.display()), false),
                    Err(e) => self.say(format!("{e:#}"), true),
                }
            }
            Some(4) => {
                let p = self.default_path("my-preset.toml");
                self.open_preset_file(&p);
            }
            _ => {}
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        let save = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
        let csv = KeyboardShortcut::new(Modifiers::COMMAND, Key::E);
        if ctx.input_mut(|i| i.consume_shortcut(&save)) {
            self.menu_screenshot(ctx, ShotKind::Window);
        }
        if ctx.input_mut(|i| i.consume_shortcut(&csv)) {
            self.menu_csv();
        }
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let (space, right, r) = ctx.input(|i| {
            (
                i.key_pressed(Key::Space),
                i.key_pressed(Key::ArrowRight),
                i.key_pressed(Key::R) && i.modifiers.is_none(),
            )
        });
        if space {
            self.set_playing(!self.playing);
        }
        if right {
            self.playing = false;
            self.sim.send(SimCommand::Step);
        }
        if r {
            self.sim.send(SimCommand::Reset);
        }
    }

    fn status_bar(&mut self, ui: &mut egui::Ui, fps: f64) {
        ui.horizontal(|ui| {
            if let Some(l) = &self.latest {
                let s = l.latest;
                let status = match &l.status {
                    RunStatus::Playing => "playing".to_string(),
                    RunStatus::Paused => "paused".to_string(),
                    RunStatus::Finished => "finished".to_string(),
                    RunStatus::Failed(_) => "stopped".to_string(),
                };
                ui.monospace(format!(
                    "t = {:8.3} s   step {:>3}   {:<8}   real-time ×{:6.2}   {:5.1} fps   dt {} ms   {}",
                    s.map(|s| s.t_s).unwrap_or(0.0),
                    s.map(|s| s.step + 1).unwrap_or(1),
                    status,
                    l.real_time_factor,
                    fps,
                    l.dt_s * 1000.0,
                    l.applied.controller.kind.label(),
                ));
                if let Some(note) = &l.pending_note {
                    ui.label(RichText::new(note).color(Color32::from_rgb(230, 180, 60)));
                }
            }
            if let Some((text, error, at)) = &self.message
                && at.elapsed().as_secs() < 12
            {
                let color = if *error {
                    Color32::from_rgb(235, 80, 80)
                } else {
                    Color32::from_rgb(120, 200, 120)
                };
                ui.label(RichText::new(text).color(color));
            }
        });
    }

    fn run_script(&mut self, ctx: &egui::Context) {
        let Some(target) = self.options.script_seconds else {
            return;
        };
        let t = self
            .latest
            .as_ref()
            .and_then(|l| l.latest)
            .map(|s| s.t_s)
            .unwrap_or(0.0);
        let failed = self
            .latest
            .as_ref()
            .is_some_and(|l| matches!(l.status, RunStatus::Failed(_) | RunStatus::Finished));
        match self.script_stage {
            0 if t + 1e-9 >= target || failed => {
                self.set_playing(false);
                self.script_stage = 1;
            }
            1 => {
                // one more frame so the paused state is on screen
                if let Some(path) = self.options.screenshot.clone() {
                    self.request_screenshot(ctx, ShotKind::Window, path);
                }
                self.script_stage = 1;
                if self.options.viewport_screenshot.is_some() {
                    self.script_stage = 4; // the viewport shot comes next
                }
                if let Some(path) = self.options.csv.clone() {
                    self.csv_to(&path);
                }
                if self.script_stage == 1 {
                    self.script_stage = 2;
                }
            }
            4 if self.pending_shot.is_none() => {
                if let Some(path) = self.options.viewport_screenshot.clone() {
                    self.request_screenshot(ctx, ShotKind::Viewport, path);
                }
                self.script_stage = 2;
            }
            2 if self.pending_shot.is_none() => {
                self.script_stage = 3;
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            _ => {}
        }
        ctx.request_repaint();
    }
}

fn latest_model(app: &GaitlabApp) -> Result<crate::sim::BipedModel> {
    let model = app
        .latest
        .as_ref()
        .map(|l| l.applied.model)
        .unwrap_or(app.config.model);
    Ok(model.build()?)
}

fn apply_theme(ctx: &egui::Context, dark: bool) {
    ctx.set_theme(if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    });
}

/// Crops (for the viewport) and writes a screenshot PNG atomically.
pub fn save_color_image(
    image: &egui::ColorImage,
    kind: ShotKind,
    viewport_px: egui::Rect,
    path: &Path,
) -> Result<()> {
    let [w, h] = image.size;
    let full = image::RgbaImage::from_raw(w as u32, h as u32, image.as_raw().to_vec())
        .context("screenshot has the wrong size")?;
    let out = match kind {
        ShotKind::Window => full,
        ShotKind::Viewport => {
            let x = viewport_px.min.x.max(0.0) as u32;
            let y = viewport_px.min.y.max(0.0) as u32;
            let cw = (viewport_px.width() as u32).min(w as u32 - x.min(w as u32));
            let ch = (viewport_px.height() as u32).min(h as u32 - y.min(h as u32));
            image::imageops::crop_imm(&full, x, y, cw.max(1), ch.max(1)).to_image()
        }
    };
    let bytes = crate::render::headless::png_bytes(&out)?;
    export::write_atomically(path, &bytes)
}

impl eframe::App for GaitlabApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let now = Instant::now();
        if let Some(last) = self.last_frame {
            self.frame_times
                .push(now.duration_since(last).as_secs_f64());
            if self.frame_times.len() > 10_000 {
                self.frame_times.drain(..5000);
            }
        }
        self.last_frame = Some(now);
        self.sync_from_sim();
        if let Some(status) = self.latest.as_ref().map(|l| l.status.clone()) {
            self.playing = matches!(status, RunStatus::Playing);
        }
        self.shortcuts(&ctx);
        if let Some(result) = self.finish_screenshot() {
            match result {
                Ok(p) => self.say(format!("saved {}", p.display()), false),
                Err(e) => self.say(format!("screenshot failed: {e:#}"), true),
            }
        }
        let recent: Vec<f64> = self.frame_times.iter().rev().take(30).copied().collect();
        let fps = if recent.is_empty() {
            0.0
        } else {
            recent.len() as f64 / recent.iter().sum::<f64>()
        };
        egui::Panel::top("menu").show(ui, |ui| self.menu_bar(ui));
        egui::Panel::bottom("status").show(ui, |ui| self.status_bar(ui, fps));
        egui::Panel::left("controls")
            .default_size(330.0)
            .resizable(true)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui));
            });
        egui::Panel::bottom("plots")
            .default_size(300.0)
            .min_size(220.0)
            .resizable(true)
            .show(ui, |ui| {
                let mut others: Vec<plots::TrackView<'_>> = Vec::new();
                if let Some(l) = &self.latest {
                    for (k, (t, b)) in l.tracks.iter().zip(&self.track_buffers).enumerate() {
                        others.push(plots::TrackView {
                            label: t.label.clone(),
                            buffer: b,
                            running: t.running,
                            failed: t.failed.clone(),
                            color: TRACK_COLORS[(k + 1) % TRACK_COLORS.len()],
                        });
                    }
                }
                let main = self.latest.as_ref().map(|l| plots::TrackView {
                    label: l.applied.controller.kind.label().to_string(),
                    buffer: &self.buffer,
                    running: l.running,
                    failed: match &l.status {
                        RunStatus::Failed(m) => Some(m.clone()),
                        _ => None,
                    },
                    color: TRACK_COLORS[0],
                });
                plots::plots_ui(ui, &self.buffer, main.as_ref(), &others, &mut self.settings)
            });
        let input = self.figure_input();
        let (hud, warning) = match &self.latest {
            Some(l) => {
                let s = l.latest;
                let mut hud = vec![format!(
                    "t {:.3} s  step {}",
                    s.map(|s| s.t_s).unwrap_or(0.0),
                    s.map(|s| s.step + 1).unwrap_or(1)
                )];
                if let Some(s) = s {
                    for i in 0..N {
                        hud.push(format!(
                            "e{i} {:+7.3}°  {}",
                            s.error[i].to_degrees(),
                            JOINT_NAMES[i]
                        ));
                    }
                }
                let warning = match &l.status {
                    RunStatus::Failed(m) => Some(m.clone()),
                    _ => None,
                };
                (hud, warning)
            }
            None => (Vec::new(), None),
        };
        let labels: Vec<(String, [f32; 4])> = self
            .latest
            .as_ref()
            .map(|l| {
                let mut v = Vec::new();
                if !l.tracks.is_empty() {
                    v.push((
                        l.applied.controller.kind.label().to_string(),
                        TRACK_COLORS[0],
                    ));
                    for (k, t) in l.tracks.iter().enumerate() {
                        v.push((t.label.clone(), TRACK_COLORS[(k + 1) % TRACK_COLORS.len()]));
                    }
                }
                v
            })
            .unwrap_or_default();
        egui::CentralPanel::default().show(ui, |ui| {
            self.viewport_rect = viewport::viewport_ui(
                ui,
                &input,
                &self.settings,
                &mut self.camera,
                &hud,
                warning.as_deref(),
                &labels,
            );
        });
        self.paths_window(&ctx);
        self.report_window(&ctx);
        self.run_script(&ctx);
        if let Some(n) = self.options.bench_frames {
            if self.frame_times.len() >= n && self.script_stage < 3 {
                self.script_stage = 3;
                print_frame_stats(&self.frame_times[self.frame_times.len() - n..]);
                if let Some(l) = &self.latest {
                    println!(
                        "simulation: real-time factor {:.1} (t = {:.2} s simulated)",
                        l.real_time_factor,
                        l.latest.map(|s| s.t_s).unwrap_or(0.0)
                    );
                }
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            ctx.request_repaint();
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if self.persist {
            eframe::set_value(
                storage,
                "gaitlab",
                &Persisted {
                    config: Some(self.config),
                    ui: self.settings.clone(),
                },
            );
        }
    }
}

/// Prints median and 95th-percentile frame times.
pub fn print_frame_stats(times: &[f64]) {
    let mut v: Vec<f64> = times.iter().map(|t| t * 1000.0).collect();
    v.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| v[((v.len() as f64 - 1.0) * p).round() as usize];
    println!(
        "frames: {}  median {:.2} ms  p95 {:.2} ms  (min {:.2}, max {:.2})",
        v.len(),
        q(0.5),
        q(0.95),
        v[0],
        v[v.len() - 1]
    );
}

/// Opens the window and runs until it closes.
pub fn run_app(options: AppOptions) -> Result<()> {
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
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
            Ok(Box::new(app))
        }),
    );
    result.map_err(|e| anyhow::anyhow!("the window could not run: {e}"))
}
