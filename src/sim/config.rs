//! A whole run's configuration as one TOML file, and the built-in presets.
//!
//! Every table and field is optional (missing ones take the paper's defaults);
//! unknown fields, wrong types and bad values are errors that give the line.

use std::sync::{Arc, OnceLock};

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::controller::ControllerParams;
use super::disturbance::DisturbanceParams;
use super::error::ParamError;
use super::feasibility::FeasibilityParams;
use super::gait::Gait;
use super::gait::{GaitParams, GaitSource};
use super::measured::GaitTable;
use super::model::BipedModel;
use super::model::ModelParams;
use super::params::{SimParams, substeps_per_step};
use super::plant::{ActuatorParams, PlantParams};
use super::reference_table::ReferenceTable;
use super::sampled::SampledSpec;
use super::sensors::SensorParams;

/// One parameter struct per concern.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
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
    /// The foot and the ground, for the feasibility checks (they do not change the
    /// motion).
    pub feasibility: FeasibilityParams,
    /// What a sampled controller measures (default: the exact state;
    /// [`super::sensors`]).
    #[serde(skip_serializing_if = "SensorParams::is_exact")]
    pub sensors: SensorParams,
    /// The ground: what heel strike does (default: each gait's own, as before;
    /// [`super::ground`]).
    #[serde(skip_serializing_if = "super::ground::GroundParams::is_default")]
    pub ground: super::ground::GroundParams,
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
    /// A value that parses but cannot be used (with no line when the field is not in
    /// the file: its default does not fit the values that are).
    #[error("{}", invalid_message(*line, error))]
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

/// `line N: field: why`, or `field (not in the file, its default): why`.
fn invalid_message(line: Option<usize>, error: &ParamError) -> String {
    match line {
        Some(l) => format!("line {l}: {error}"),
        None => format!(
            "{} (not in the file, so its default): {}",
            error.field(),
            error.message()
        ),
    }
}

impl Config {
    /// Parses and validates a configuration file's bytes: UTF-8 TOML (an invalid byte
    /// is an error with its line, like any other).
    pub fn from_toml_bytes(bytes: &[u8]) -> Result<Self, ConfigError> {
        ValidConfig::from_toml_bytes(bytes).map(|v| v.config)
    }

    /// Parses and validates a TOML configuration.
    pub fn from_toml_str(src: &str) -> Result<Self, ConfigError> {
        ValidConfig::from_toml_str(src).map(|v| v.config)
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
        self.feasibility.validate()?;
        self.simulation.validate(gait.period())?;
        self.ground
            .validate(&self.feasibility, gait.reference(0.0).swing_tip[1])?;
        let sampled = self.sampled_spec(gait.period())?;
        Ok(ValidConfig {
            sampled,
            config: self.clone(),
            model,
            gait,
            plant,
            reference: OnceLock::new(),
        })
    }

    /// The sampled controller's clock at this configuration's dt (None: continuous),
    /// or the key that does not fit.
    fn sampled_spec(&self, step_period_s: f64) -> Result<Option<SampledSpec>, ParamError> {
        let dt = self.simulation.dt_s;
        let actual = step_period_s / substeps_per_step(step_period_s, dt) as f64;
        SampledSpec::new(&self.controller, &self.sensors, &self.actuators, actual, dt)
    }

    /// This configuration walking the measured gait `table`: `gait.source =
    /// "table"`, the samples in `gait.table` (T_c = half its cycle time), and the walk
    /// starting on its gait ([`Self::start_on_gait`]). The other gait fields are kept
    /// (they are read again when `source` goes back to `"polynomial"`).
    pub fn walking_table(&self, table: &GaitTable) -> Result<Config, ParamError> {
        let mut config = self.clone();
        config.gait.source = GaitSource::Table;
        config.gait.table = Some(table.clone());
        config.start_on_gait()?;
        Ok(config)
    }

    /// Sets the initial state to the start of the gait:
    /// `simulation.initial_q_deg` = q_d(0), `initial_q_dot_radps` = q̇_d(0).
    pub fn start_on_gait(&mut self) -> Result<(), ParamError> {
        let model = self.model.build()?;
        let gait = self.gait.build(&model)?;
        let start = gait.reference(0.0);
        self.simulation.initial_q_deg = start.q.map(f64::to_degrees);
        self.simulation.initial_q_dot_radps = start.q_dot;
        self.validate()
    }

    /// The keys a configuration leaves out of its file while they hold their
    /// defaults (the sampled controller's, its sensors' and its actuators': so that a
    /// file or summary without them stays as it was), with those defaults, as the
    /// tables they belong to. A tool that sets keys by path (sweep, tune, the key
    /// reference) merges them into [`Config`]'s own table.
    #[expect(
        clippy::expect_used,
        reason = "numbers, booleans and a table of them always serialize to TOML"
    )]
    pub fn unwritten_defaults() -> toml::Table {
        let c = ControllerParams::default();
        let a = ActuatorParams::default();
        let joints = |v: [f64; super::model::N]| {
            toml::Value::Array(v.iter().map(|&x| toml::Value::Float(x)).collect())
        };
        let mut controller = toml::Table::new();
        controller.insert("rate_hz".into(), toml::Value::Float(c.rate_hz));
        controller.insert("delay_s".into(), toml::Value::Float(c.delay_s));
        controller.insert("knows_rotor".into(), toml::Value::Boolean(c.knows_rotor));
        let mut actuators = toml::Table::new();
        actuators.insert("bandwidth_hz".into(), toml::Value::Float(a.bandwidth_hz));
        actuators.insert("gear_ratio".into(), joints(a.gear_ratio));
        actuators.insert("rotor_inertia_kgm2".into(), joints(a.rotor_inertia_kgm2));
        actuators.insert("max_speed_radps".into(), joints(a.max_speed_radps));
        actuators.insert(
            "continuous_torque_nm".into(),
            joints(a.continuous_torque_nm),
        );
        let sensors =
            toml::Value::try_from(SensorParams::default()).expect("the sensors serialize");
        let mut out = toml::Table::new();
        out.insert("controller".into(), toml::Value::Table(controller));
        out.insert("actuators".into(), toml::Value::Table(actuators));
        out.insert("sensors".into(), sensors);
        out
    }

    /// The configuration as TOML.
    #[expect(
        clippy::expect_used,
        reason = "every field of a Config is a number, a bool, a string, an enum, an array or a table of them: TOML holds them all"
    )]
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a Config always serializes")
    }
}

/// The TOML text of a built-in preset.
pub fn preset_source(name: &str) -> Option<&'static str> {
    PRESETS.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
}

/// toml's message, with "line N" made explicit and, where the error is in a value
/// (a wrong type, an unknown or missing field), the dotted key it belongs to.
fn syntax_message(src: &str, e: &toml::de::Error) -> String {
    let msg = e.message().trim().to_string();
    match e.span() {
        Some(span) => {
            let start = span.start.min(src.len());
            let line = src[..start].matches('\n').count() + 1;
            match key_at(src, start) {
                Some(key) if !msg.contains(&format!("`{key}`")) => {
                    format!("line {line}: {key}: {msg}")
                }
                _ => format!("line {line}: {msg}"),
            }
        }
        None => msg,
    }
}

/// The dotted key (`model.shank.mass_kg`, `controller.kp[2]`) whose key or value is
/// the innermost one around byte `offset`, when the document parses.
fn key_at(src: &str, offset: usize) -> Option<String> {
    use toml::Spanned;
    use toml::de::{DeTable, DeValue};
    // a key or a value spans at least one byte (toml has no empty key or value)
    fn within<T>(s: &Spanned<T>, offset: usize) -> Option<usize> {
        let r = s.span();
        (r.start <= offset && offset < r.end).then(|| r.len())
    }
    fn walk_value(
        v: &Spanned<DeValue>,
        path: &str,
        offset: usize,
        best: &mut Option<(usize, String)>,
    ) {
        match v.get_ref() {
            DeValue::Table(t) => walk_table(t, path, offset, best),
            DeValue::Array(a) => {
                for (i, item) in a.iter().enumerate() {
                    let item_path = format!("{path}[{i}]");
                    if let Some(len) = within(item, offset)
                        && best.as_ref().is_none_or(|(l, _)| len <= *l)
                    {
                        *best = Some((len, item_path.clone()));
                    }
                    walk_value(item, &item_path, offset, best);
                }
            }
            _ => {}
        }
    }
    fn walk_table(t: &DeTable, prefix: &str, offset: usize, best: &mut Option<(usize, String)>) {
        for (k, v) in t.iter() {
            let path = if prefix.is_empty() {
                key_segment(k.get_ref())
            } else {
                format!("{prefix}.{}", key_segment(k.get_ref()))
            };
            for len in [within(k, offset), within(v, offset)].into_iter().flatten() {
                if best.as_ref().is_none_or(|(l, _)| len <= *l) {
                    *best = Some((len, path.clone()));
                }
            }
            walk_value(v, &path, offset, best);
        }
    }
    let root = DeTable::parse(src).ok()?;
    let mut best = None;
    walk_table(root.get_ref(), "", offset, &mut best);
    best.map(|(_, path)| path)
}

/// A key as a preset file writes it: bare where TOML allows (A-Z, a-z, 0-9, `_`,
/// `-`), quoted otherwise, so that a key `"kp "` is not named as `kp `.
fn key_segment(k: &str) -> String {
    if !k.is_empty()
        && k.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
    {
        k.to_string()
    } else {
        format!("{k:?}")
    }
}

/// Finds the line of a dotted field like `gait.hip_height_m`, `controller.kp[2]` or
/// `model.shank.mass_kg` (also inside an inline table) from toml's spans.
fn locate_field(src: &str, field: &str) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    let root = DeTable::parse(src).ok()?;
    let mut table = root.get_ref();
    let mut best: Option<usize> = None;
    for part in field.split('.') {
        let (key, index) = match part.split_once('[') {
            Some((key, rest)) => (key, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (part, None),
        };
        let Some((name, value)) = table.get_key_value(key) else {
            break;
        };
        best = Some(name.span().start);
        match value.get_ref() {
            // a table at the last part ends the loop as well: the field is the table
            DeValue::Table(t) => table = t,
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
/// the checks built. Only [`Config::validated`] and [`ValidConfig::with_config`] make
/// one.
#[derive(Clone, Debug)]
pub struct ValidConfig {
    config: Config,
    /// The sampled controller's clock (None: continuous).
    sampled: Option<SampledSpec>,
    model: BipedModel,
    gait: Gait,
    plant: BipedModel,
    /// Step 0's reference at the integrator's stage times, built on first use and
    /// shared with the configurations made from this one that keep its gait and dt.
    reference: OnceLock<Arc<ReferenceTable>>,
}

/// Equal when the configurations are (what they built follows from them; the
/// reference, built or not, is a cache).
impl PartialEq for ValidConfig {
    fn eq(&self, other: &Self) -> bool {
        self.config == other.config
            && self.model == other.model
            && self.gait == other.gait
            && self.plant == other.plant
    }
}

impl ValidConfig {
    /// [`Config::from_toml_bytes`], keeping what the checks built.
    pub fn from_toml_bytes(bytes: &[u8]) -> Result<Self, ConfigError> {
        let src = std::str::from_utf8(bytes).map_err(|e| {
            let good = &bytes[..e.valid_up_to()];
            let line = good.iter().filter(|&&b| b == b'\n').count() + 1;
            let column = good.len() - good.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1) + 1;
            ConfigError::Syntax(format!(
                "line {line}: not UTF-8 text (byte 0x{:02x} at column {column}); save the file as UTF-8",
                bytes[e.valid_up_to()]
            ))
        })?;
        Self::from_toml_str(src)
    }

    /// [`Config::from_toml_str`], keeping what the checks built.
    pub fn from_toml_str(src: &str) -> Result<Self, ConfigError> {
        let config: Config =
            toml::from_str(src).map_err(|e| ConfigError::Syntax(syntax_message(src, &e)))?;
        config.validated().map_err(|error| ConfigError::Invalid {
            line: locate_field(src, error.field()),
            error,
        })
    }

    /// The parameters.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The sampled controller's clock, sensors and lag (None: the continuous law).
    pub fn sampled(&self) -> Option<&SampledSpec> {
        self.sampled.as_ref()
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

    /// Integrator steps per walking step: dt rounded down so that a whole number of
    /// them fills T_c ([`substeps_per_step`]), as the simulation steps.
    pub fn substeps_per_step(&self) -> usize {
        substeps_per_step(self.gait.period(), self.config.simulation.dt_s)
    }

    /// The integrator's step, s: T_c over [`Self::substeps_per_step`] (at most the
    /// configuration's dt).
    pub fn dt_s(&self) -> f64 {
        self.gait.period() / self.substeps_per_step() as f64
    }

    /// Step 0's gait at the stage times of the integrator at dt ([`ReferenceTable`]),
    /// built on the first call and shared after it.
    pub fn reference_table(&self) -> Arc<ReferenceTable> {
        Arc::clone(self.reference.get_or_init(|| {
            Arc::new(ReferenceTable::new(
                self.gait.clone(),
                self.substeps_per_step(),
            ))
        }))
    }

    /// `config.validated()`, reusing what this configuration built where `config`
    /// keeps the parameters it was built from: the model where the model parameters
    /// are the same, the gait where the gait's are too, the plant where the model's
    /// and the plant's are, and the reference table where the gait and dt are (once
    /// built here). The checks run in [`Config::validated`]'s order, so the result,
    /// error included, is the one `config.validated()` gives; what is reused was built
    /// from equal parameters by the same code. A gain map's cells are made this way
    /// (a cell that changes gains alone rebuilds nothing).
    pub fn with_config(&self, config: Config) -> Result<Self, ParamError> {
        let same_model = config.model == self.config.model;
        let same_gait = same_model && config.gait == self.config.gait;
        let model = if same_model {
            self.model.clone()
        } else {
            config.model.build()?
        };
        let gait = if same_gait {
            self.gait.clone()
        } else {
            config.gait.build(&model)?
        };
        let plant = if same_model && config.plant == self.config.plant {
            self.plant.clone()
        } else {
            config.plant.build(&config.model)?
        };
        config.actuators.validate()?;
        config.controller.validate()?;
        config.disturbance.validate()?;
        config.feasibility.validate()?;
        config.simulation.validate(gait.period())?;
        let sampled = config.sampled_spec(gait.period())?;
        let reference = OnceLock::new();
        if same_gait
            && config.simulation.dt_s == self.config.simulation.dt_s
            && let Some(table) = self.reference.get()
        {
            let _ = reference.set(Arc::clone(table));
        }
        Ok(ValidConfig {
            sampled,
            config,
            model,
            gait,
            plant,
            reference,
        })
    }

    /// The same configuration with other integration and run parameters (dt, steps,
    /// initial state), checked against the gait; the model, gait and plant are kept.
    pub fn with_simulation(&self, simulation: SimParams) -> Result<Self, ParamError> {
        simulation.validate(self.gait.period())?;
        let mut valid = self.clone();
        let mut config = self.config.clone();
        config.simulation = simulation;
        valid.sampled = config.sampled_spec(self.gait.period())?;
        if simulation.dt_s != self.config.simulation.dt_s {
            // another dt has other stage times
            valid.reference = OnceLock::new();
        }
        valid.config.simulation = simulation;
        Ok(valid)
    }
}
