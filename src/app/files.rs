//! Files: screenshots, CSV export, presets, the save-path picker and the "paths"
//! window for machines without a file dialog. Menus, shortcuts and the script all
//! export through these functions.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use anyhow::{Context, Result};

use crate::export;
use crate::sim::Config;

use super::GaitlabApp;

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

    /// Saves the pending screenshot once its pixels have arrived.
    pub(super) fn finish_screenshot(&mut self) -> Option<Result<PathBuf>> {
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

    /// `name` in the export folder.
    pub(super) fn default_path(&self, name: &str) -> PathBuf {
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

    pub(super) fn menu_screenshot(&mut self, ctx: &egui::Context, kind: ShotKind) {
        let name = match kind {
            ShotKind::Window => "gaitlab-window.png",
            ShotKind::Viewport => "gaitlab-viewport.png",
        };
        if let Some(path) = self.pick_save_path("PNG image", "png", name) {
            self.request_screenshot(ctx, kind, path);
        }
    }

    pub(super) fn menu_csv(&mut self) {
        if let Some(path) = self.pick_save_path("CSV", "csv", "gaitlab-run.csv") {
            self.csv_to(&path);
        }
    }

    /// Exports the CSV to `path` and says how it went.
    pub(super) fn csv_to(&mut self, path: &Path) {
        match self.export_csv(path) {
            Ok(n) => self.say(format!("wrote {n} rows to {}", path.display()), false),
            Err(e) => self.say(format!("CSV export failed: {e:#}"), true),
        }
    }

    pub(super) fn menu_save_preset(&mut self) {
        if let Some(path) = self.pick_save_path("gaitlab preset", "toml", "my-preset.toml") {
            match self.save_preset(&path) {
                Ok(()) => self.say(format!("saved preset {}", path.display()), false),
                Err(e) => self.say(format!("{e:#}"), true),
            }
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
            self.show_paths_window = true;
        }
    }

    fn open_preset_file(&mut self, path: &Path) {
        match std::fs::read(path)
            .with_context(|| format!("reading {}", path.display()))
            .and_then(|b| Config::from_toml_bytes(&b).map_err(anyhow::Error::from))
        {
            Ok(c) => self.load_config(c, &path.display().to_string()),
            Err(e) => self.say(format!("cannot load preset: {e:#}"), true),
        }
    }

    /// The "Save and open by path" window.
    pub(super) fn paths_window(&mut self, ctx: &egui::Context) {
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
