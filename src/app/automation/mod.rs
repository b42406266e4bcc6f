//! What a scripted run, a frame benchmark or a soak keeps ([`Automation`]), and whether
//! the app remembers its state.

pub mod bench_while;
pub(super) mod script;
pub mod soak;

use std::time::Instant;

use crate::app::automation::soak::Soak;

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

/// Where a `--bench-while` benchmark ([`crate::app::automation::bench_while`]) is.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub(super) enum BenchPhase {
    /// Counting N frames with the tool's window closed.
    #[default]
    Closed,
    /// The window open, its job started once: waiting for it to end.
    Settling,
    /// Counting N frames with the window open on the finished job, nothing running.
    Open,
    /// Counting N frames with the job kept running.
    Busy,
}

/// A `--bench-while` benchmark's state: its phase, the frames of the phases done
/// (seconds) and the jobs started.
#[derive(Debug, Default)]
pub(super) struct BenchWhile {
    pub phase: BenchPhase,
    /// The frames with the window closed.
    pub closed: Vec<f64>,
    /// The frames with the window open on a finished job.
    pub open: Vec<f64>,
    /// Jobs started while busy.
    pub runs: usize,
}
