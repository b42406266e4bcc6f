//! The side dock at the right ([`show_dock`]): the windows that are read beside the
//! biped (the lessons, the help, the gain map and auto-tune) as one resizable panel,
//! so that they take room from the viewport instead of covering it (issue 36,
//! usability 1: as floating windows they covered the figure, and hid it in lesson 9).

use super::GaitlabApp;
use super::save_paths::SaveContext;
use super::window::WindowContext;
use super::windows::{WindowId, Windows};

impl GaitlabApp {
    /// The dock, when a docked window is open; what its windows ask is done after.
    /// Drawn before the plots and the viewport, it spans the window's height at the
    /// right and the viewport keeps the rest.
    pub(super) fn dock(&mut self, ui: &mut egui::Ui) {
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

/// The dock of the open docked windows of `windows`, each under its title and a close
/// button, in the windows' order, in one scroll area, at the widest width they open at
/// (a new set of windows opens it afresh); nothing where none is open. Returns the
/// dock's rect.
pub(super) fn show_dock(
    ui: &mut egui::Ui,
    windows: &mut Windows,
    app: &mut WindowContext<'_>,
) -> Option<egui::Rect> {
    let open: Vec<WindowId> = WindowId::ALL
        .into_iter()
        .filter(|&id| {
            let w = windows.get_mut(id);
            w.docked() && w.is_open()
        })
        .collect();
    if open.is_empty() {
        return None;
    }
    let width = ui.ctx().content_rect().width();
    let default = open
        .iter()
        .map(|&k| windows.get_mut(k).dock_width(width))
        .fold(super::layout::DOCK_MIN_PT, f32::max)
        .min(super::layout::dock_max(width));
    let set = open.iter().fold(0u32, |m, &id| m | 1 << id as u32);
    let panel = egui::Panel::right(("dock", set))
        .resizable(true)
        .default_size(default)
        .size_range(super::layout::DOCK_MIN_PT..=super::layout::dock_max(width))
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                for (n, &k) in open.iter().enumerate() {
                    if n > 0 {
                        ui.separator();
                    }
                    let window = windows.get_mut(k);
                    if dock_title(ui, window.title()) {
                        window.dock_ui(ui, app);
                    } else {
                        window.set_open(false);
                    }
                }
                // the last widget clear of the edge
                ui.add_space(ui.spacing().interact_size.y);
            });
        });
    Some(panel.response.rect)
}

/// A docked window's title row, with its close button at the right; false when the
/// button was clicked.
fn dock_title(ui: &mut egui::Ui, title: &str) -> bool {
    let mut keep = true;
    ui.horizontal(|ui| {
        ui.label(egui::RichText::new(title).heading());
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            if ui
                .button("×")
                .on_hover_text(format!("Close {title}"))
                .clicked()
            {
                keep = false;
            }
        });
    });
    keep
}

#[cfg(test)]
#[path = "dock_tests.rs"]
mod tests;
