//! Where things are on the screen ([`Layout`]): the camera, the viewport, the area
//! windows may use, and the sizes the side and bottom panels were laid out for.

use crate::render::ViewControl;

/// The window's layout from one frame to the next.
pub(super) struct Layout {
    /// The viewport's camera.
    pub camera: ViewControl,
    /// Where the viewport is.
    pub viewport_rect: egui::Rect,
    /// Where windows may go: the window below the menu bar, which they must not hide.
    pub windows_area: egui::Rect,
    /// The window height the plots panel was laid out for, and that layout's number.
    pub plots_layout: (f32, u64),
    /// The same for the controls panel and the window's width.
    pub controls_layout: (f32, u64),
}

impl Default for Layout {
    fn default() -> Self {
        Self {
            camera: ViewControl::default(),
            viewport_rect: egui::Rect::NOTHING,
            windows_area: egui::Rect::EVERYTHING,
            plots_layout: (0.0, 0),
            controls_layout: (0.0, 0),
        }
    }
}
