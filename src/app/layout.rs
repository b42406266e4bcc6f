//! Where things are on the screen ([`Layout`]): the camera, the viewport, the area
//! windows may use, and the sizes the side and bottom panels were laid out for; and
//! the sizes those panels open at ([`controls_width`], [`plots_height`]).

use crate::render::ViewControl;

/// Lane spacing when the compared bipeds are drawn in lanes, m.
pub const LANE_M: f64 = 2.1;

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

/// The controls panel's width when it opens in a window `content_w` points wide: 30 %
/// of it, 220 to 330 points (a projector at 1024x640 with presenter mode's 1.4 scale is
/// 731 points wide).
pub fn controls_width(content_w: f32) -> f32 {
    (0.3 * content_w).clamp(220.0, 330.0)
}

/// The plots panel's height when it opens in a window `content_h` points tall, at
/// `fraction` of it (0.2 to 0.7; 0.4 at first): at least 300 points where that is under
/// 45 % of the window, at most 60 % of it, and never under 160 points.
pub fn plots_height(content_h: f32, fraction: f32) -> f32 {
    let opened = (fraction.clamp(0.2, 0.7) * content_h)
        .max(300.0f32.min(0.45 * content_h))
        .min(0.6 * content_h);
    opened.clamp(PLOTS_MIN_PT, plots_max(content_h))
}

/// The plots panel's least height, points.
pub const PLOTS_MIN_PT: f32 = 160.0;

/// The tallest the plots panel is dragged to: 75 % of the window.
pub fn plots_max(content_h: f32) -> f32 {
    (0.75 * content_h).max(PLOTS_MIN_PT)
}

/// The side dock's width when it opens in a window `content_w` points wide: 28 % of it,
/// 260 to 440 points (beside the controls' 30 %, the viewport keeps at least 40 %).
pub fn dock_width(content_w: f32) -> f32 {
    (0.28 * content_w).clamp(DOCK_MIN_PT, 440.0)
}

/// The side dock's width for a tool (the gain map, auto-tune): 40 % of the window,
/// 260 to 560 points.
pub fn tool_dock_width(content_w: f32) -> f32 {
    (0.4 * content_w).clamp(DOCK_MIN_PT, 560.0)
}

/// The side dock's least width, points.
pub const DOCK_MIN_PT: f32 = 260.0;

/// The widest the side dock is dragged to: 45 % of the window.
pub fn dock_max(content_w: f32) -> f32 {
    (0.45 * content_w).max(DOCK_MIN_PT)
}
