//! How the app is started ([`AppOptions`]) and what it remembers between runs
//! ([`Persisted`], in eframe's storage).

use std::path::PathBuf;

use crate::sim::Config;

use crate::app::panels::UiSettings;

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
    /// Views to open on ([`StartView`]).
    pub views: Vec<StartView>,
    /// The window's inner size at start, points (default 1280 x 800).
    pub window_size: Option<[f32; 2]>,
    /// With `bench_frames`: after as many idle frames, as many again with this tool
    /// kept running ([`crate::app::automation::bench_while`]).
    pub bench_while: Option<crate::app::automation::bench_while::BenchTool>,
    /// Simulation speed for benchmarks: as fast as possible.
    pub max_speed: bool,
    /// Start from this configuration (before `preset`).
    pub config: Option<Config>,
    /// Controllers to run beside the main one from the start.
    pub compare: Vec<crate::sim::ControllerKind>,
    /// Compared bipeds in lanes.
    pub lanes: bool,
    /// A soak: maximum speed, comparisons on, memory, frames and the lock measured.
    pub soak: Option<crate::app::automation::soak::SoakOptions>,
    /// The lessons, when read from a folder (default: the built-in ones).
    pub lessons: Option<Vec<crate::lessons::Lesson>>,
    /// Open on this lesson (0-based) and start it.
    pub lesson: Option<usize>,
}

/// A view the app can open on (`gaitlab app --view`), for the heavier frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartView {
    /// The plots' "one plot per joint".
    OnePlotPerJoint,
    /// Presenter mode.
    Presenter,
}

/// What the app remembers between runs.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, Default)]
#[serde(default)]
pub(super) struct Persisted {
    pub(super) config: Option<Config>,
    pub(super) ui: UiSettings,
    /// What could not be used and fell back to its default (also logged), for the
    /// status line; never saved.
    #[serde(skip)]
    pub(super) notes: Vec<String>,
}

impl Persisted {
    /// The remembered state, or the defaults when there is none (or `scripted`: a
    /// scripted run never reads the user's state). A state that cannot be read
    /// (corrupt, truncated, from another version) falls back to the defaults, and an
    /// unusable part of one (an invalid configuration, a setting out of its range) to
    /// its default, each with a note, logged: never a crash.
    pub(super) fn load(storage: Option<&dyn eframe::Storage>, scripted: bool) -> Self {
        if scripted {
            return Self::default();
        }
        let Some(storage) = storage else {
            return Self::default();
        };
        let mut persisted = match eframe::get_value::<Persisted>(storage, STORAGE_KEY) {
            Some(p) => p,
            None if storage.get_string(STORAGE_KEY).is_some() => Self {
                notes: vec![
                    "the remembered parameters and view settings could not be read \
                     (corrupt or from another version); using the defaults"
                        .into(),
                ],
                ..Self::default()
            },
            None => Self::default(),
        };
        persisted.sanitize();
        for note in &persisted.notes {
            log::warn!("{note}");
        }
        persisted
    }

    /// Drops what a readable state holds that cannot be used, with a note each.
    fn sanitize(&mut self) {
        if let Some(c) = &self.config
            && let Err(e) = c.validate()
        {
            self.notes.push(format!(
                "the remembered parameters are invalid ({e}); using Case 1"
            ));
            self.config = None;
        }
        let defaults = UiSettings::default();
        let ui = &mut self.ui;
        let mut reset = Vec::new();
        let in_range = |v: f64, lo: f64, hi: f64| v.is_finite() && (lo..=hi).contains(&v);
        let scales = crate::app::panels::UI_SCALE_RANGE;
        if !in_range(
            ui.ui_scale as f64,
            *scales.start() as f64,
            *scales.end() as f64,
        ) {
            ui.ui_scale = defaults.ui_scale;
            reset.push("ui_scale");
        }
        if !in_range(ui.plot_window_s, 1.0, crate::app::plots::MAX_WINDOW_S) {
            ui.plot_window_s = defaults.plot_window_s;
            reset.push("plot_window_s");
        }
        if ui.tracking_joint >= crate::sim::N {
            ui.tracking_joint = defaults.tracking_joint;
            reset.push("tracking_joint");
        }
        if ui.third_plot > 6 {
            ui.third_plot = defaults.third_plot;
            reset.push("third_plot");
        }
        if !in_range(ui.speed, 0.05, 10.0) {
            ui.speed = defaults.speed;
            reset.push("speed");
        }
        if !in_range(ui.trail_every_ms, 20.0, 500.0) {
            ui.trail_every_ms = defaults.trail_every_ms;
            reset.push("trail_every_ms");
        }
        if !reset.is_empty() {
            self.notes.push(format!(
                "remembered view settings out of range, reset to their defaults: {}",
                reset.join(", ")
            ));
        }
    }

    /// Remembers `config` and `ui`.
    pub(super) fn save(storage: &mut dyn eframe::Storage, config: Config, ui: &UiSettings) {
        eframe::set_value(
            storage,
            STORAGE_KEY,
            &Persisted {
                config: Some(config),
                ui: ui.clone(),
                notes: Vec::new(),
            },
        );
    }
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use super::*;

    /// eframe's storage, in memory.
    #[derive(Default)]
    struct Memory(HashMap<String, String>);

    impl eframe::Storage for Memory {
        fn get_string(&self, key: &str) -> Option<String> {
            self.0.get(key).cloned()
        }
        fn set_string(&mut self, key: &str, value: String) {
            self.0.insert(key.to_string(), value);
        }
        fn remove_string(&mut self, key: &str) {
            self.0.remove(key);
        }
        fn flush(&mut self) {}
    }

    fn with(text: &str) -> Memory {
        let mut m = Memory::default();
        m.0.insert(STORAGE_KEY.into(), text.into());
        m
    }

    fn saved() -> String {
        let mut m = Memory::default();
        let ui = UiSettings {
            dark: false,
            tracking_joint: 1,
            ..UiSettings::default()
        };
        Persisted::save(&mut m, Config::preset("case2-smc").unwrap(), &ui);
        m.0.remove(STORAGE_KEY).unwrap()
    }

    #[test]
    fn a_saved_state_loads_back_without_a_note() {
        let p = Persisted::load(Some(&with(&saved())), false);
        assert_eq!(p.config, Some(Config::preset("case2-smc").unwrap()));
        assert!(!p.ui.dark && p.ui.tracking_joint == 1);
        assert!(p.notes.is_empty(), "{:?}", p.notes);
        let none = Persisted::load(Some(&Memory::default()), false);
        assert!(none.config.is_none() && none.notes.is_empty());
    }

    /// Cut at every character, or with a byte changed, the state still loads: the
    /// defaults with a note, or whatever was readable, never a panic.
    #[test]
    fn a_truncated_or_corrupt_state_falls_back_to_the_defaults_with_a_note() {
        let text = saved();
        for (cut, _) in text.char_indices().skip(1) {
            let p = Persisted::load(Some(&with(&text[..cut])), false);
            assert!(p.config.is_none(), "cut at {cut}");
            assert_eq!(p.ui, UiSettings::default(), "cut at {cut}");
            assert!(p.notes[0].contains("could not be read"), "cut at {cut}");
        }
        for (k, c) in text.char_indices().step_by(7) {
            for by in ["(", ")", "\"", "x", "-", "9e999", ""] {
                let corrupt = format!("{}{by}{}", &text[..k], &text[k + c.len_utf8()..]);
                let p = Persisted::load(Some(&with(&corrupt)), false);
                if p.notes.is_empty() {
                    assert_eq!(p.config.map(|c| c.validate()), Some(Ok(())), "{corrupt}");
                }
            }
        }
        for junk in ["", "\u{0}", "not ron at all", "(config: Some(5))", "[1, 2]"] {
            let p = Persisted::load(Some(&with(junk)), false);
            assert!(p.config.is_none() && p.notes.len() == 1, "{junk}");
        }
    }

    /// A readable state whose values cannot be used: the configuration falls back to
    /// Case 1, each setting out of its range to its default, with notes.
    #[test]
    fn unusable_values_fall_back_to_their_defaults_with_a_note() {
        let text = saved()
            .replace("dt_s:0.001", "dt_s:0.0")
            .replace("tracking_joint:1", "tracking_joint:99")
            .replace("ui_scale:1.0", "ui_scale:1e9")
            .replace("third_plot:0", "third_plot:7");
        assert!(text.contains("dt_s:0.0,"), "{text}");
        let p = Persisted::load(Some(&with(&text)), false);
        assert!(p.config.is_none());
        assert_eq!(p.ui.tracking_joint, UiSettings::default().tracking_joint);
        assert_eq!(p.ui.ui_scale, 1.0);
        assert_eq!(p.ui.third_plot, 0);
        assert!(!p.ui.dark, "the usable settings are kept");
        assert_eq!(p.notes.len(), 2, "{:?}", p.notes);
        assert!(p.notes[0].contains("simulation.dt_s"), "{:?}", p.notes);
        assert!(
            p.notes[1].contains("ui_scale, tracking_joint, third_plot"),
            "{:?}",
            p.notes
        );
        // a scripted run never reads it
        assert!(Persisted::load(Some(&with(&text)), true).notes.is_empty());
    }
}
