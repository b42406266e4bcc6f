//! How the app looks and writes: its colours by meaning ([`colors`]), its fonts
//! ([`fonts`]), and how it writes numbers ([`number_text`]) and a run's metrics
//! ([`metric_text`]).

pub(super) mod colors;
pub(super) mod fonts;
pub(super) mod metric_text;
pub(super) mod number_text;

/// The app's theme: egui's dark or light one.
pub(super) fn apply_theme(ctx: &egui::Context, dark: bool) {
    ctx.set_theme(if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    });
}
