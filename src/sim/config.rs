//! A whole run's configuration as one TOML file, and the built-in presets.
//!
//! Every table and field is optional (missing ones take the paper's defaults);
//! unknown fields, wrong types and bad values are errors that give the line.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::controller::ControllerParams;
use super::disturbance::DisturbanceParams;
use super::error::ParamError;
use super::gait::GaitParams;
use super::model::ModelParams;
use super::plant::{ActuatorParams, PlantParams};
use super::simulate::SimParams;

/// One parameter struct per concern.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// Table II.
    pub model: ModelParams,
    /// Section III.
    pub gait: GaitParams,
    /// Section IV.
    pub controller: ControllerParams,
    /// Eq. (50).
    pub disturbance: DisturbanceParams,
    /// Integration and run.
    pub simulation: SimParams,
    /// What the real biped has that the model does not (default: nothing).
    pub plant: PlantParams,
    /// Actuator limits (default: none).
    pub actuators: ActuatorParams,
}

/// The presets shipped in `assets/presets/`, by name.
pub const PRESETS: [(&str, &str); 4] = [
    ("case1", include_str!("../../assets/presets/case1.toml")),
    (
        "case2-ctc",
        include_str!("../../assets/presets/case2-ctc.toml"),
    ),
    (
        "case2-smc",
        include_str!("../../assets/presets/case2-smc.toml"),
    ),
    (
        "case2-smc-sign",
        include_str!("../../assets/presets/case2-smc-sign.toml"),
    ),
];

/// A configuration file that cannot be used.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ConfigError {
    /// TOML syntax, an unknown field or a wrong type (the message has the line).
    #[error("{0}")]
    Syntax(String),
    /// A value that parses but cannot be used.
    #[error("{}{error}", line.map(|l| format!("line {l}: ")).unwrap_or_default())]
    Invalid {
        /// 1-based line of the offending key, when it is in the file.
        line: Option<usize>,
        /// The field and why.
        error: ParamError,
    },
    /// No preset of that name.
    #[error("no preset named '{0}'; the presets are: case1, case2-ctc, case2-smc, case2-smc-sign")]
    UnknownPreset(String),
}

impl Config {
    /// Parses and validates a TOML configuration.
    pub fn from_toml_str(src: &str) -> Result<Self, ConfigError> {
        let config: Config =
            toml::from_str(src).map_err(|e| ConfigError::Syntax(syntax_message(src, &e)))?;
        config.validate().map_err(|error| ConfigError::Invalid {
            line: locate_field(src, &error.field),
            error,
        })?;
        Ok(config)
    }

    /// A built-in preset by name.
    pub fn preset(name: &str) -> Result<Self, ConfigError> {
        let src = preset_source(name).ok_or_else(|| ConfigError::UnknownPreset(name.into()))?;
        Self::from_toml_str(src)
    }

    /// Checks every parameter (the same checks as [`super::Simulation::new`]).
    pub fn validate(&self) -> Result<(), ParamError> {
        super::simulate::Simulation::new(self).map(|_| ())
    }

    /// The configuration as TOML.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a Config always serializes")
    }
}

/// The TOML text of a built-in preset.
pub fn preset_source(name: &str) -> Option<&'static str> {
    PRESETS.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
}

/// toml's message, with "line N" made explicit.
fn syntax_message(src: &str, e: &toml::de::Error) -> String {
    let msg = e.message().trim().to_string();
    match e.span() {
        Some(span) => {
            let line = src[..span.start.min(src.len())].matches('\n').count() + 1;
            format!("line {line}: {msg}")
        }
        None => msg,
    }
}

/// Finds the line of a dotted field like `gait.hip_height_m` or `controller.kp[2]`.
fn locate_field(src: &str, field: &str) -> Option<usize> {
    let field = field.split('[').next().unwrap_or(field);
    let (table, key) = field.rsplit_once('.')?;
    let mut current = String::new();
    for (i, raw) in src.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if let Some(header) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            current = header.trim().to_string();
            continue;
        }
        let Some((k, _)) = line.split_once('=') else {
            continue;
        };
        let k = k.trim();
        let full = if current.is_empty() {
            k.to_string()
        } else {
            format!("{current}.{k}")
        };
        if full == field || (current == table && k == key) {
            return Some(i + 1);
        }
    }
    None
}
