//! What a scripted run, a frame benchmark or a soak keeps ([`Automation`]), and whether
//! the app remembers its state.

use std::time::Instant;

use super::soak::Soak;

/// The scripted run's stage, the frame times measured, the soak, and whether the
/// state is remembered (not in a scripted run).
pub(super) struct Automation {
    /// How far the scripted run is.
    pub script_stage: u8,
    /// The times between frames, s.
    pub frame_times: Vec<f64>,
    /// When the last frame began.
    pub last_frame: Option<Instant>,
    /// The soak, when one runs.
    pub soak: Option<Soak>,
    /// Whether the parameters and settings are remembered on exit.
    pub persist: bool,
    /// gaitlab's own work in each frame, s, by part ([`FRAME_PARTS`]), and eframe's
    /// own count of the frame's CPU time (the app's `ui` and egui's tessellation).
    pub frame_parts: Vec<([f64; FRAME_PARTS.len()], Option<f32>)>,
    /// `--bench-while`: where it is.
    pub bench_while: BenchWhile,
}

/// The parts of gaitlab's own work in a frame that `--bench-frames` times: the
/// panels (menu, status bar, controls), the plots, the viewport's scene (its input,
/// HUD and painting), the windows, and the whole `ui` (the rest is egui's and the
/// renderer's: tessellation, rasterization).
pub const FRAME_PARTS: [&str; 5] = ["panels", "plots", "viewport", "windows", "all of ui"];

/// Median and 95th percentile of `values` (not empty).
pub fn median_p95(values: &mut [f64]) -> (f64, f64) {
    values.sort_by(f64::total_cmp);
    let q = |p: f64| values[((values.len() as f64 - 1.0) * p).round() as usize];
    (q(0.5), q(0.95))
}

/// Where a `--bench-while` benchmark ([`super::bench_while`]) is: idle frames counted
/// until `busy_from`, then the tool's runs.
#[derive(Debug, Default)]
pub(super) struct BenchWhile {
    /// The frame (index into the frame times) from which the tool runs.
    pub busy_from: Option<usize>,
    /// Jobs started.
    pub runs: usize,
    /// Why the tool could not start, if it could not.
    pub refused: Option<String>,
}
