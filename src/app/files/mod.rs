//! Files: screenshots, CSV export, presets, the save-path picker and the "paths"
//! window for machines without a file dialog. Menus, shortcuts and the script all
//! export through these functions.

pub mod save_paths;

use crate::app::status_message::MessageKind;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use anyhow::{Context, Result};

use crate::export;
use crate::sim::Config;

use super::GaitlabApp;
use crate::app::windows::paths::{PathRequest, PathsForm};
use save_paths::{FileAction, SaveContext};

/// What a screenshot covers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShotKind {
    /// The whole window.
    Window,
    /// The viewport alone.
    Viewport,
}

/// A screenshot egui was asked for, saved when its pixels arrive.
pub(super) struct PendingShot {
    kind: ShotKind,
    path: PathBuf,
    image: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    viewport_px: egui::Rect,
}

impl GaitlabApp {
    /// Asks egui for a screenshot; it is saved when the pixels arrive (several may be
    /// on their way).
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
        let r = self.layout.viewport_rect;
        self.pending_shots.push(PendingShot {
            kind,
            path,
            image: slot,
            viewport_px: egui::Rect::from_min_max(
                (r.min.to_vec2() * ppp).to_pos2(),
                (r.max.to_vec2() * ppp).to_pos2(),
            ),
        });
    }

    /// A plot's right-click menu: the plot as a PNG (a screenshot cropped to it) or its
    /// data as CSV, in the export folder as `gaitlab-<plot>.png` / `.csv`, numbered on
    /// rather than overwriting.
    pub(super) fn save_plot(
        &mut self,
        ctx: &egui::Context,
        request: crate::app::plots::PlotFileRequest,
    ) {
        use crate::app::plots::PlotFileRequest;
        let name = |stem: &str, ext: &str| {
            save_paths::next_free_path(&self.export_dir.join(format!("gaitlab-{stem}.{ext}")))
        };
        match request {
            PlotFileRequest::Png { rect, stem } => {
                let path = name(&stem, "png");
                self.request_screenshot(ctx, ShotKind::Viewport, path);
                // crop to the plot, not the viewport
                let ppp = ctx.pixels_per_point();
                if let Some(shot) = self.pending_shots.last_mut() {
                    shot.viewport_px = egui::Rect::from_min_max(
                        (rect.min.to_vec2() * ppp).to_pos2(),
                        (rect.max.to_vec2() * ppp).to_pos2(),
                    );
                }
            }
            PlotFileRequest::Csv { stem, text } => {
                let path = name(&stem, "csv");
                match export::write_atomically(&path, text.as_bytes()) {
                    Ok(()) => self.say(
                        format!("saved the plot's data to {}", path.display()),
                        MessageKind::Information,
                    ),
                    Err(e) => self.say(
                        format!("cannot save the plot's data: {e:#}"),
                        MessageKind::Error,
                    ),
                }
            }
        }
    }

    /// Saves the pending screenshots whose pixels have arrived.
    pub(super) fn finish_screenshots(&mut self) -> Vec<Result<PathBuf>> {
        let mut done = Vec::new();
        self.pending_shots.retain(|shot| {
            let Some(image) = shot.image.lock().ok().and_then(|mut s| s.take()) else {
                return true;
            };
            done.push(
                save_color_image(&image, shot.kind, shot.viewport_px, &shot.path)
                    .map(|_| shot.path.clone()),
            );
            false
        });
        done
    }

    /// Writes the recorded run as CSV (same columns as `gaitlab run --csv`).
    pub fn export_csv(&mut self, path: &Path) -> Result<usize> {
        let samples = self.link.sim.recorded();
        let adaptive = self.link.config.controller.kind == crate::sim::ControllerKind::Adaptive;
        export::write_run_csv(path, &samples, adaptive)?;
        Ok(samples.len())
    }

    /// Writes the current parameters as a preset file.
    pub fn save_preset(&mut self, path: &Path) -> Result<()> {
        let mut c = self.link.config.clone();
        if self.settings.endless {
            c.simulation.steps = 1;
        }
        export::write_atomically(path, c.to_toml_string().as_bytes())
            .with_context(|| format!("saving preset {}", path.display()))
    }

    /// `name` in the export folder.
    pub(super) fn default_path(&self, name: &str) -> PathBuf {
        self.export_dir.join(name)
    }

    /// The labels the default names and the compare export use: the main run's
    /// controller and the runs beside it.
    pub(super) fn save_context(&self) -> SaveContext {
        match &self.link.latest {
            Some(l) => SaveContext {
                main_label: self.main_run_label(&l.applied),
                compared_labels: l.tracks.iter().map(|t| t.label.clone()).collect(),
            },
            None => SaveContext {
                main_label: self.main_run_label(&self.link.config),
                compared_labels: self
                    .link
                    .comparisons
                    .iter()
                    .map(|c| c.label.clone())
                    .collect(),
            },
        }
    }

    /// The paths of the screenshots not saved yet.
    fn busy_paths(&self) -> Vec<PathBuf> {
        self.pending_shots.iter().map(|s| s.path.clone()).collect()
    }

    /// Opens the paths window on `action`, its free default path filled in.
    pub(super) fn open_paths_window(&mut self, action: FileAction) {
        let form = PathsForm::new(action, &self.export_dir, &self.save_context());
        self.windows.paths.form = Some(form);
    }

    /// A File menu action: the native dialog (which asks before replacing the file
    /// picked); without one, or cancelled, the paths window on that action.
    pub(super) fn menu_file(&mut self, ctx: &egui::Context, action: FileAction) {
        let Some(path) = self.pick_path(action) else {
            self.open_paths_window(action);
            return;
        };
        // the dialog asked about the file picked, not about the runs' files beside it
        let existing: Vec<PathBuf> = self
            .save_context()
            .existing_targets(action, &path)
            .into_iter()
            .filter(|p| *p != path)
            .collect();
        if existing.is_empty() {
            self.perform(ctx, &PathRequest { action, path });
        } else {
            self.windows.paths.form = Some(PathsForm::confirming(action, path, existing));
        }
    }

    /// The native dialog for `action`, in the export folder with the free default name.
    fn pick_path(&self, action: FileAction) -> Option<PathBuf> {
        let ctx = self.save_context();
        let (filter, ext) = match action {
            FileAction::WindowPng | FileAction::ViewportPng => ("PNG image", "png"),
            FileAction::Csv => ("CSV", "csv"),
            FileAction::SavePreset | FileAction::OpenPreset => ("gaitlab preset", "toml"),
            FileAction::ImportGait => ("gait: clinical joint angles (CSV)", "csv"),
        };
        let dialog = rfd::FileDialog::new()
            .add_filter(filter, &[ext])
            .set_directory(&self.export_dir);
        if !action.writes() {
            return dialog.pick_file();
        }
        let free = ctx.next_free(action, &self.default_path(&ctx.default_name(action)), &[]);
        let name = free.file_name().unwrap_or_default().to_string_lossy();
        dialog.set_file_name(name).save_file()
    }

    /// Ctrl+S, Ctrl+E: saves at once, no dialog, to the name last chosen for `action`
    /// (else its default name in the export folder), numbered on past every file
    /// already there, and says which file in the status bar.
    pub(super) fn quick_save(&mut self, ctx: &egui::Context, action: FileAction) {
        let save = self.save_context();
        let base = self
            .windows
            .paths
            .last_paths
            .get(&action)
            .cloned()
            .unwrap_or_else(|| self.default_path(&save.default_name(action)));
        let path = save.next_free(action, &base, &self.busy_paths());
        self.perform(ctx, &PathRequest { action, path });
    }

    /// Does what was asked at the path accepted; a written path becomes the action's
    /// last one and its folder the export folder.
    pub(super) fn perform(&mut self, ctx: &egui::Context, request: &PathRequest) {
        let path = request.path.clone();
        match request.action {
            FileAction::WindowPng => self.request_screenshot(ctx, ShotKind::Window, path.clone()),
            FileAction::ViewportPng => {
                self.request_screenshot(ctx, ShotKind::Viewport, path.clone())
            }
            FileAction::Csv => match self.export_csvs(&path) {
                Ok(written) => self.say(save_paths::csv_note(&written), MessageKind::Information),
                Err(e) => self.say(format!("CSV export failed: {e:#}"), MessageKind::Error),
            },
            FileAction::SavePreset => match self.save_preset(&path) {
                Ok(()) => self.say(
                    format!("saved preset {}", path.display()),
                    MessageKind::Information,
                ),
                Err(e) => self.say(format!("{e:#}"), MessageKind::Error),
            },
            FileAction::OpenPreset => {
                self.open_preset_file(&path);
                return;
            }
            FileAction::ImportGait => {
                self.import_gait_file(&path);
                return;
            }
        }
        self.remember(request.action, path);
    }

    /// Remembers where `action` wrote: its folder becomes the export folder, and a
    /// name of the user's own is kept for Ctrl+S / Ctrl+E (a default one is not: the
    /// next default follows the controller and compare mode).
    fn remember(&mut self, action: FileAction, path: PathBuf) {
        if let Some(folder) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            self.export_dir = folder.to_path_buf();
        }
        let default_name = self.save_context().default_name(action);
        if save_paths::is_numbered_default(&path, &default_name) {
            self.windows.paths.last_paths.remove(&action);
        } else {
            self.windows.paths.last_paths.insert(action, path);
        }
    }

    /// Writes every run as CSV: the main run at `path`, or in compare mode one file
    /// per run ([`save_paths::run_csv_paths`]).
    pub fn export_csvs(&mut self, path: &Path) -> Result<Vec<(PathBuf, usize)>> {
        let save = self.save_context();
        let mut runs = vec![self.link.sim.recorded()];
        if save.comparing() {
            let n = save.compared_labels.len();
            runs.extend(self.link.sim.read_tracks_since(&vec![0; n]));
        }
        let mut paths = save.targets(FileAction::Csv, path);
        // (a comparison changing between the two reads: the runs both know)
        let n = paths.len().min(runs.len());
        paths.truncate(n);
        runs.truncate(n);
        save_paths::write_run_csvs(&paths, &runs)
    }

    /// Exports the main run's CSV to `path` (the scripted run's `--export-csv`) and
    /// says how it went.
    pub(super) fn csv_to(&mut self, path: &Path) {
        match self.export_csv(path) {
            Ok(n) => self.say(
                format!("wrote {n} rows to {}", path.display()),
                MessageKind::Information,
            ),
            Err(e) => self.say(format!("CSV export failed: {e:#}"), MessageKind::Error),
        }
    }

    /// Asks for a preset file (starting in the export folder with `in_export_dir`) and
    /// loads it; without a file dialog, opens the paths window.
    pub(super) fn menu_open_preset(&mut self, in_export_dir: bool) {
        let mut dialog = rfd::FileDialog::new().add_filter("gaitlab preset", &["toml"]);
        if in_export_dir {
            dialog = dialog.set_directory(&self.export_dir);
        }
        if let Some(p) = dialog.pick_file() {
            self.open_preset_file(&p);
        } else {
            self.open_paths_window(FileAction::OpenPreset);
        }
    }

    /// Walks the measured gait of a CSV file on the current model and controller (a
    /// file with no cycle time takes [`DEFAULT_CYCLE_S`], and says so).
    pub(super) fn import_gait_file(&mut self, path: &Path) {
        use crate::sim::measured::parse_gait_csv;
        let bytes = match std::fs::read(path) {
            Ok(b) => b,
            Err(e) => {
                return self.say(
                    format!("cannot read {}: {e}", path.display()),
                    MessageKind::Error,
                );
            }
        };
        let (table, note) = match parse_gait_csv(&bytes, None) {
            Err(e) if e.message.starts_with("no cycle time") => (
                parse_gait_csv(&bytes, Some(DEFAULT_CYCLE_S)),
                format!(
                    " (no cycle time in the file: {DEFAULT_CYCLE_S} s taken, see the Gait panel)"
                ),
            ),
            other => (other, String::new()),
        };
        let mut table = match table {
            Ok(t) => t,
            Err(e) => {
                return self.say(
                    format!("cannot import {}: {e}", path.display()),
                    MessageKind::Error,
                );
            }
        };
        if table.source.is_empty() {
            table.source = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
        }
        match self.link.config.walking_table(&table) {
            Ok(c) => {
                self.load_config(c, &format!("the gait of {}{note}", path.display()));
                self.gait_panel.open_next_frame = true;
            }
            Err(e) => self.say(
                format!("cannot walk {}: {e}", path.display()),
                MessageKind::Error,
            ),
        }
    }

    fn open_preset_file(&mut self, path: &Path) {
        match std::fs::read(path)
            .with_context(|| format!("reading {}", path.display()))
            .and_then(|b| Config::from_toml_bytes(&b).map_err(anyhow::Error::from))
        {
            Ok(c) => self.load_config(c, &path.display().to_string()),
            Err(e) => self.say(format!("cannot load preset: {e:#}"), MessageKind::Error),
        }
    }
}

/// The cycle time taken for a gait file that gives none, s (an adult's, walking at
/// a self-selected speed).
pub const DEFAULT_CYCLE_S: f64 = 1.1;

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
