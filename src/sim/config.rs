//! A whole run's configuration as one TOML file, and the built-in presets.
//!
//! Every table and field is optional (missing ones take the paper's defaults);
//! unknown fields, wrong types and bad values are errors that give the line.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::controller::ControllerParams;
use super::disturbance::DisturbanceParams;
use super::error::ParamError;
use super::gait::Gait;
use super::gait::GaitParams;
use super::model::BipedModel;
use super::model::ModelParams;
use super::params::SimParams;
use super::plant::{ActuatorParams, PlantParams};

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

    /// Checks every parameter: each parameter struct validates itself, the gait
    /// against the model, the run parameters against the step period.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validated().map(|_| ())
    }

    /// Checks every parameter and keeps what the checks built (the model, the gait,
    /// the plant), ready for [`super::Simulation::new`].
    pub fn validated(&self) -> Result<ValidConfig, ParamError> {
        let model = self.model.build()?;
        let gait = self.gait.build(&model)?;
        let plant = self.plant.build(&self.model)?;
        self.actuators.validate()?;
        self.controller.validate()?;
        self.disturbance.validate()?;
        self.simulation.validate(gait.period())?;
        Ok(ValidConfig {
            config: *self,
            model,
            gait,
            plant,
        })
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

/// Finds the line of a dotted field like `gait.hip_height_m`, `controller.kp[2]` or
/// `model.shank.mass_kg` (also inside an inline table) from toml's spans.
fn locate_field(src: &str, field: &str) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    let root = DeTable::parse(src).ok()?;
    let mut table = root.get_ref();
    let mut best: Option<usize> = None;
    let parts: Vec<&str> = field.split('.').collect();
    for (k, part) in parts.iter().enumerate() {
        let (key, index) = match part.split_once('[') {
            Some((key, rest)) => (key, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (*part, None),
        };
        let Some((name, value)) = table.get_key_value(key) else {
            break;
        };
        best = Some(name.span().start);
        match value.get_ref() {
            DeValue::Table(t) if k + 1 < parts.len() => table = t,
            DeValue::Array(a) => {
                if let Some(item) = index.and_then(|i| a.get(i)) {
                    best = Some(item.span().start);
                }
                break;
            }
            _ => break,
        }
    }
    best.map(|offset| src[..offset.min(src.len())].matches('\n').count() + 1)
}

/// A configuration whose every parameter was checked, with the model, gait and plant
/// the checks built. Only [`Config::validated`] makes one.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidConfig {
    config: Config,
    model: BipedModel,
    gait: Gait,
    plant: BipedModel,
}

impl ValidConfig {
    /// The parameters.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The controller's model (Table II unless edited).
    pub fn model(&self) -> &BipedModel {
        &self.model
    }

    /// The gait.
    pub fn gait(&self) -> &Gait {
        &self.gait
    }

    /// The plant, for step 0.
    pub fn plant(&self) -> &BipedModel {
        &self.plant
    }
}
