//! The side dock at the right ([`show_dock`]): the windows that are read beside the
//! biped (the lessons, the help, the gain map and auto-tune) as one resizable panel,
//! so that they take room from the viewport instead of covering it (issue 36,
//! usability 1: as floating windows they covered the figure, and hid it in lesson 9).

use crate::app::windows::window::WindowContext;
use crate::app::windows::{WindowId, Windows};

/// The dock of the open docked windows of `windows`, each under its title and a close
/// button, in the windows' order, in one scroll area, at the widest width they open at
/// (a new set of windows opens it afresh); nothing where none is open. Returns the
/// dock's rect.
pub(in crate::app) fn show_dock(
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
        .fold(crate::app::layout::DOCK_MIN_PT, f32::max)
        .min(crate::app::layout::dock_max(width));
    let set = open.iter().fold(0u32, |m, &id| m | 1 << id as u32);
    let panel = egui::Panel::right(("dock", set))
        .resizable(true)
        .default_size(default)
        .size_range(crate::app::layout::DOCK_MIN_PT..=crate::app::layout::dock_max(width))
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
