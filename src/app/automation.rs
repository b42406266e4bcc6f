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
}
