//! The app's colours by meaning.

use egui::Color32;

use crate::sim::N;

/// Joint colours in the plots.
pub const JOINT_COLORS: [Color32; N] = [
    Color32::from_rgb(230, 85, 70),
    Color32::from_rgb(90, 180, 90),
    Color32::from_rgb(80, 150, 240),
    Color32::from_rgb(240, 180, 40),
    Color32::from_rgb(190, 100, 220),
];
