//! Lessons: a guided sequence a teacher walks a class through, one file per lesson in
//! `assets/lessons/` (shipped in the binary; `--lessons DIR` reads a folder of edited
//! or new ones instead).
//!
//! A lesson file is TOML:
//!
//! ```toml
//! title = "Sliding mode control and its sliding surface"
//! text = "What the class reads."
//! preset = "case2-smc"          # a built-in preset the lesson starts from
//! third_plot = 1                # optional: 0 q vs q_d, 1 s, 2 τ_dist, 3 feasibility, 4 estimates
//! gait = "schwartz2008-free"    # optional: a measured gait of assets/gaits to walk
//! compare = ["smc-boundary-layer"]  # optional: controllers run beside it, table open
//! compare_rates_hz = [1000.0]   # optional, instead: its own law on these clocks beside it
//! watch = "What to look at."
//! try = "What to change next."
//! [set]                         # optional: preset keys changed from the preset
//! plant.payload_kg = 20.0
//! ```
//!
//! The `[set]` table is merged key by key into the preset's TOML (a nested table
//! merges, a value replaces), and the result is parsed and validated like any preset
//! file, so a lesson can only start from a configuration `gaitlab run` accepts.

use std::path::Path;

use serde::Deserialize;
use thiserror::Error;

use crate::sim::Config;
use crate::sim::config::{ConfigError, preset_source};

/// The third plot's choices, as [`Lesson::third_plot`] names them.
pub const THIRD_PLOTS: [&str; 7] = [
    "q vs q_d",
    "sliding surface s",
    "disturbance τ_dist",
    "feasibility (CoP, friction)",
    "estimates (adaptive)",
    "τ command vs applied",
    "torque vs speed",
];

/// The lessons shipped with gaitlab, in order: file name and text.
pub const BUILTIN: [(&str, &str); 13] = [
    ("1-ctc.toml", include_str!("../assets/lessons/1-ctc.toml")),
    (
        "2-disturbance.toml",
        include_str!("../assets/lessons/2-disturbance.toml"),
    ),
    ("3-smc.toml", include_str!("../assets/lessons/3-smc.toml")),
    (
        "4-chattering.toml",
        include_str!("../assets/lessons/4-chattering.toml"),
    ),
    ("5-pack.toml", include_str!("../assets/lessons/5-pack.toml")),
    (
        "6-passive-ankle.toml",
        include_str!("../assets/lessons/6-passive-ankle.toml"),
    ),
    (
        "7-real-foot.toml",
        include_str!("../assets/lessons/7-real-foot.toml"),
    ),
    (
        "8-adaptive-pack.toml",
        include_str!("../assets/lessons/8-adaptive-pack.toml"),
    ),
    (
        "9-person-gait.toml",
        include_str!("../assets/lessons/9-person-gait.toml"),
    ),
    (
        "10-real-controller.toml",
        include_str!("../assets/lessons/10-real-controller.toml"),
    ),
    (
        "11-foot-falls.toml",
        include_str!("../assets/lessons/11-foot-falls.toml"),
    ),
    (
        "12-gait-that-stands.toml",
        include_str!("../assets/lessons/12-gait-that-stands.toml"),
    ),
    (
        "13-heel-strike.toml",
        include_str!("../assets/lessons/13-heel-strike.toml"),
    ),
];

/// Most lessons read from one folder.
pub const MAX_LESSONS: usize = 100;
/// Largest lesson file read, bytes.
pub const MAX_LESSON_BYTES: u64 = 256 * 1024;

/// One lesson, as its file says.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// The heading.
    pub title: String,
    /// What the class reads.
    pub text: String,
    /// The built-in preset the lesson starts from.
    pub preset: String,
    /// What to look at once it runs.
    pub watch: String,
    /// What to change next.
    #[serde(rename = "try")]
    pub try_next: String,
    /// The third plot to show (index into [`THIRD_PLOTS`]); unchanged when absent.
    #[serde(default)]
    pub third_plot: Option<usize>,
    /// A measured gait shipped in `assets/gaits/` to walk instead of the preset's
    /// ([`crate::sim::measured::GAITS`]), started on its gait.
    #[serde(default)]
    pub gait: Option<String>,
    /// Controllers run beside the lesson's (compare mode, the live table open), with
    /// its gains otherwise.
    #[serde(default)]
    pub compare: Vec<crate::sim::ControllerKind>,
    /// Instead of `compare`: the lesson's own law and gains on these controller rates
    /// (Hz, 0: continuous) beside it ([`crate::sim::sampled`]).
    #[serde(default)]
    pub compare_rates_hz: Vec<f64>,
    /// Preset keys changed from the preset.
    #[serde(default)]
    pub set: toml::Table,
}

/// A lesson that cannot be used.
#[derive(Debug, Error)]
pub enum LessonError {
    /// The lesson file itself (TOML syntax, an unknown or missing field).
    #[error("{file}: {message}")]
    File {
        /// The lesson's file name.
        file: String,
        /// toml's message, with the line.
        message: String,
    },
    /// The configuration it sets up does not validate.
    #[error("{file}: the configuration it sets up: {error}")]
    Config {
        /// The lesson's file name.
        file: String,
        /// Why (boxed: a configuration's error is large).
        error: Box<ConfigError>,
    },
    /// Reading a lesson folder.
    #[error("{0}")]
    Io(String),
}

impl Lesson {
    /// Parses a lesson and checks it: the preset exists, the third plot is one of
    /// [`THIRD_PLOTS`], and the configuration it sets up validates.
    pub fn from_toml_str(file: &str, src: &str) -> Result<Self, LessonError> {
        let lesson: Lesson = toml::from_str(src).map_err(|e| LessonError::File {
            file: file.into(),
            message: match e.span() {
                Some(span) => format!(
                    "line {}: {}",
                    src[..span.start.min(src.len())].matches('\n').count() + 1,
                    e.message().trim()
                ),
                None => e.message().trim().to_string(),
            },
        })?;
        if let Some(k) = lesson.third_plot
            && k >= THIRD_PLOTS.len()
        {
            return Err(LessonError::File {
                file: file.into(),
                message: format!(
                    "third_plot = {k}: there are {} ({})",
                    THIRD_PLOTS.len(),
                    THIRD_PLOTS
                        .iter()
                        .enumerate()
                        .map(|(i, name)| format!("{i} {name}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            });
        }
        let config = lesson.config().map_err(|error| LessonError::Config {
            file: file.into(),
            error: Box::new(error),
        })?;
        if !lesson.compare.is_empty() && !lesson.compare_rates_hz.is_empty() {
            return Err(LessonError::File {
                file: file.into(),
                message: "compare and compare_rates_hz: give one of them".into(),
            });
        }
        for &rate_hz in &lesson.compare_rates_hz {
            let mut c = config.clone();
            c.controller.rate_hz = rate_hz;
            if rate_hz == 0.0 {
                c.controller.delay_s = 0.0;
            }
            c.validate().map_err(|e| LessonError::File {
                file: file.into(),
                message: format!("compare_rates_hz = {rate_hz}: {e}"),
            })?;
        }
        Ok(lesson)
    }

    /// The configuration the lesson starts from: its preset with `[set]` merged in.
    pub fn config(&self) -> Result<Config, ConfigError> {
        let src = preset_source(&self.preset)
            .ok_or_else(|| ConfigError::UnknownPreset(self.preset.clone()))?;
        let mut table: toml::Table = toml::from_str(src).expect("a built-in preset parses");
        merge(&mut table, &self.set);
        let merged = toml::to_string(&table).expect("a TOML table serializes");
        let config = Config::from_toml_str(&merged)?;
        let Some(name) = &self.gait else {
            return Ok(config);
        };
        let names = || crate::sim::measured::GAITS.map(|(n, _)| n).join(", ");
        let gait = crate::sim::measured::builtin_gait(name)
            .ok_or_else(|| {
                ConfigError::Syntax(format!(
                    "gait = \"{name}\": no such gait; the gaits are {}",
                    names()
                ))
            })?
            .map_err(|e| ConfigError::Syntax(format!("gait = \"{name}\": {e}")))?;
        config
            .walking_table(&gait)
            .map_err(|error| ConfigError::Invalid { line: None, error })
    }
}

/// A file name's sort key: its leading number (none sorts last), then the name.
fn natural_key(path: &Path) -> (u64, String) {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let digits: String = name.chars().take_while(char::is_ascii_digit).collect();
    (digits.parse().unwrap_or(u64::MAX), name)
}

/// Merges `over` into `base`: a table merges key by key, anything else replaces.
fn merge(base: &mut toml::Table, over: &toml::Table) {
    for (key, value) in over {
        match (base.get_mut(key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(o)) => merge(b, o),
            _ => {
                base.insert(key.clone(), value.clone());
            }
        }
    }
}

/// The lessons shipped with gaitlab, checked.
pub fn builtin() -> Result<Vec<Lesson>, LessonError> {
    BUILTIN
        .iter()
        .map(|(file, src)| Lesson::from_toml_str(file, src))
        .collect()
}

/// The `*.toml` lessons of a folder, in file-name order with numbers compared as
/// numbers (`2-…` before `10-…`), each checked.
pub fn from_dir(dir: &Path) -> Result<Vec<Lesson>, LessonError> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        LessonError::Io(format!("reading the lesson folder {}: {e}", dir.display()))
    })?;
    let mut files = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| LessonError::Io(format!("{}: {e}", dir.display())))?;
        let path = entry.path();
        if path.extension().is_some_and(|x| x == "toml") && path.is_file() {
            files.push(path);
        }
    }
    files.sort_by_key(|p| natural_key(p));
    if files.is_empty() {
        return Err(LessonError::Io(format!(
            "{} holds no lesson (*.toml file)",
            dir.display()
        )));
    }
    if files.len() > MAX_LESSONS {
        return Err(LessonError::Io(format!(
            "{} holds {} lessons; at most {MAX_LESSONS} are read",
            dir.display(),
            files.len()
        )));
    }
    files
        .iter()
        .map(|path| {
            let name = path.file_name().unwrap_or_default().to_string_lossy();
            let len = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
            if len > MAX_LESSON_BYTES {
                return Err(LessonError::Io(format!(
                    "{}: {len} bytes; a lesson file is at most {MAX_LESSON_BYTES}",
                    path.display()
                )));
            }
            let src = std::fs::read_to_string(path)
                .map_err(|e| LessonError::Io(format!("reading {}: {e}", path.display())))?;
            Lesson::from_toml_str(&name, &src)
        })
        .collect()
}
