//! How the app is started ([`AppOptions`]) and what it remembers between runs
//! ([`Persisted`], in eframe's storage).

use std::path::PathBuf;

use crate::sim::Config;

use super::panels::UiSettings;

/// The storage key of the remembered state.
const STORAGE_KEY: &str = "gaitlab";

/// How the app is started.
#[derive(Clone, Debug, Default)]
pub struct AppOptions {
    /// Preset to start from (default: the last parameters, or Case 1).
    pub preset: Option<String>,
    /// Scripted run for tests: walk this many simulated seconds, then save.
    pub script_seconds: Option<f64>,
    /// Screenshot path for the scripted run.
    pub screenshot: Option<PathBuf>,
    /// Viewport-only screenshot path for the scripted run.
    pub viewport_screenshot: Option<PathBuf>,
    /// CSV path for the scripted run.
    pub csv: Option<PathBuf>,
    /// Render this many frames, print the frame-time median and p95, and exit.
    pub bench_frames: Option<usize>,
    /// Simulation speed for benchmarks: as fast as possible.
    pub max_speed: bool,
    /// Start from this configuration (before `preset`).
    pub config: Option<Config>,
    /// Controllers to run beside the main one from the start.
    pub compare: Vec<crate::sim::ControllerKind>,
    /// Compared bipeds in lanes.
    pub lanes: bool,
    /// A soak: maximum speed, comparisons on, memory, frames and the lock measured.
    pub soak: Option<super::soak::SoakOptions>,
}

/// What the app remembers between runs.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, Default)]
#[serde(default)]
pub(super) struct Persisted {
    pub(super) config: Option<Config>,
    pub(super) ui: UiSettings,
}

impl Persisted {
    /// The remembered state, or the defaults when there is none (or `scripted`: a
    /// scripted run never reads the user's state).
    pub(super) fn load(storage: Option<&dyn eframe::Storage>, scripted: bool) -> Self {
        if scripted {
            return Self::default();
        }
        storage
            .and_then(|s| eframe::get_value(s, STORAGE_KEY))
            .unwrap_or_default()
    }

    /// Remembers `config` and `ui`.
    pub(super) fn save(storage: &mut dyn eframe::Storage, config: Config, ui: &UiSettings) {
        eframe::set_value(
            storage,
            STORAGE_KEY,
            &Persisted {
                config: Some(config),
                ui: ui.clone(),
            },
        );
    }
}
