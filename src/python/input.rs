//! What a call runs: a configuration from a preset, TOML text or a dict of tables,
//! then the overrides (dotted keys, as `sweep` takes them) and the steps, validated.

use gaitlab_sim::{Config, ValidConfig};
use gaitlab_study::config_keys;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::errors::{config_error, from_config, from_param};

/// Most steps one call may walk (the CLI's `--steps` limit).
const MAX_STEPS: usize = 1_000_000;

/// The configuration a call names, in the order the CLI applies them: `config` (TOML
/// text or a dict of tables; neither: the preset, or Case 1), then each override, then
/// `steps`; validated.
pub fn build(
    config: Option<&Bound<'_, PyAny>>,
    preset: Option<&str>,
    overrides: Option<&Bound<'_, PyDict>>,
    steps: Option<usize>,
) -> PyResult<ValidConfig> {
    let base = match (config, preset) {
        (Some(_), Some(_)) => {
            return Err(config_error(
                "give a config or a preset, not both".into(),
                None,
                None,
            ));
        }
        (Some(c), None) => from_python(c)?,
        (None, Some(name)) => preset_valid(name)?,
        (None, None) => preset_valid("case1")?,
    };
    let mut c = base.config().clone();
    if let Some(o) = overrides {
        for (key, value) in o.iter() {
            let key: String = key.extract().map_err(|_| {
                config_error("overrides: every key must be a string".into(), None, None)
            })?;
            let value: f64 = value.extract().map_err(|_| {
                config_error(
                    format!("overrides: {key}: must be a number"),
                    Some(key.clone()),
                    None,
                )
            })?;
            c = set(&c, &key, value)?;
        }
    }
    if let Some(steps) = steps {
        if !(1..=MAX_STEPS).contains(&steps) {
            return Err(config_error(
                format!("steps: must be a whole number from 1 to {MAX_STEPS} (got {steps})"),
                Some("simulation.steps".into()),
                None,
            ));
        }
        c.simulation.steps = steps;
    }
    // what the changed fields leave alone (the model, the gait) is not built again
    base.with_config(c).map_err(|e| from_param(&e))
}

/// A built-in preset, validated.
fn preset_valid(name: &str) -> PyResult<ValidConfig> {
    let source = gaitlab_sim::config::preset_source(name)
        .ok_or_else(|| from_config(&gaitlab_sim::ConfigError::UnknownPreset(name.into())))?;
    ValidConfig::from_toml_str(source).map_err(|e| from_config(&e))
}

/// `config` with the numeric field `key` (`controller.kp`, `controller.lambda[3]`) set.
fn set(config: &Config, key: &str, value: f64) -> PyResult<Config> {
    let table = config_keys::to_table(config);
    let path = config_keys::resolve(&table, config, key)
        .map_err(|e| config_error(e.to_string(), Some(key.to_string()), None))?;
    config_keys::with_fields(config, &table, [(&path, value)])
        .map_err(|e| config_error(format!("{key}: {e}"), Some(key.to_string()), None))
}

/// A configuration from TOML text or a dict of tables, validated.
fn from_python(config: &Bound<'_, PyAny>) -> PyResult<ValidConfig> {
    let text = if let Ok(s) = config.cast::<PyString>() {
        s.extract::<String>()?
    } else if let Ok(d) = config.cast::<PyDict>() {
        let table = table_of(d, "")?;
        toml::to_string(&table).map_err(|e| config_error(format!("config: {e}"), None, None))?
    } else {
        return Err(config_error(
            "config: give TOML text, a path or a dict of tables".into(),
            None,
            None,
        ));
    };
    ValidConfig::from_toml_str(&text).map_err(|e| from_config(&e))
}

fn table_of(d: &Bound<'_, PyDict>, path: &str) -> PyResult<toml::Table> {
    let mut t = toml::Table::new();
    for (k, v) in d.iter() {
        let k: String = k.extract().map_err(|_| {
            config_error(
                format!("config: a key of {path:?} is not a string"),
                None,
                None,
            )
        })?;
        let here = if path.is_empty() {
            k.clone()
        } else {
            format!("{path}.{k}")
        };
        t.insert(k, value_of(&v, &here)?);
    }
    Ok(t)
}

fn value_of(v: &Bound<'_, PyAny>, path: &str) -> PyResult<toml::Value> {
    use toml::Value;
    // bool before int: Python's True is an int
    if let Ok(b) = v.cast::<PyBool>() {
        return Ok(Value::Boolean(b.is_true()));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(Value::Integer(v.extract()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(Value::Float(v.extract()?));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(Value::String(s.extract::<String>()?));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        return Ok(Value::Table(table_of(d, path)?));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, item) in v.try_iter()?.enumerate() {
            items.push(value_of(&item?, &format!("{path}[{i}]"))?);
        }
        return Ok(Value::Array(items));
    }
    // a numpy scalar and other numbers
    if let Ok(x) = v.extract::<f64>() {
        return Ok(Value::Float(x));
    }
    Err(config_error(
        format!("config: {path}: not a TOML value (a number, bool, string, list or dict)"),
        Some(path.to_string()),
        None,
    ))
}

/// The TOML of the configuration a call would run (`config`, `preset`, `overrides`,
/// `steps` as `run` takes them), validated.
#[pyfunction]
#[pyo3(signature = (config=None, *, preset=None, overrides=None, steps=None))]
pub fn resolve_config(
    config: Option<&Bound<'_, PyAny>>,
    preset: Option<&str>,
    overrides: Option<&Bound<'_, PyDict>>,
    steps: Option<usize>,
) -> PyResult<String> {
    let valid = build(config, preset, overrides, steps)?;
    toml::to_string(valid.config()).map_err(|e| crate::errors::internal(&e.to_string()))
}
