//! `pygaitlab._native`: gaitlab's simulation and studies for Python, the native half of
//! the package `pygaitlab` (its Python half, `pygaitlab/__init__.py`, wraps these in
//! `Run` and `Map` and sends a sweep's parts to a Dask cluster).
//!
//! What it computes is the CLI's own code: a run's columns are the values `gaitlab run
//! --csv` writes, a summary is `--summary`'s JSON, a map's CSV is `gaitlab sweep`'s text.
//! Every call that computes releases the GIL ([`interrupt::detached`]) and stops at
//! Ctrl+C with `KeyboardInterrupt`; a panic comes back as a `RuntimeError`, never as an
//! abort.

mod compare;
mod errors;
mod input;
mod interrupt;
mod model;
mod run;
mod sweep;
mod tune;

use pyo3::prelude::*;

/// The names of the built-in presets.
#[pyfunction]
fn presets() -> Vec<&'static str> {
    gaitlab_sim::config::PRESETS
        .iter()
        .map(|(n, _)| *n)
        .collect()
}

/// A built-in preset's TOML, as `gaitlab preset NAME` prints it.
#[pyfunction]
fn preset(name: &str) -> PyResult<&'static str> {
    gaitlab_sim::config::preset_source(name).ok_or_else(|| {
        errors::config_error(
            gaitlab_sim::ConfigError::UnknownPreset(name.into()).to_string(),
            None,
            None,
        )
    })
}

/// Every preset key: `(key, unit, meaning, default)`, as `gaitlab preset --keys`
/// lists them (the default as TOML text, `None` for a key with no default value).
#[pyfunction]
fn keys() -> Vec<(&'static str, &'static str, &'static str, Option<String>)> {
    let table = gaitlab_study::config_keys::to_table(&gaitlab_sim::Config::default());
    let leaves = gaitlab_study::config_keys::leaves(&table);
    gaitlab_sim::keys::KEYS
        .iter()
        .map(|k| {
            let default = leaves
                .iter()
                .find(|(key, _)| key == k.key)
                .map(|(_, v)| v.to_string());
            (k.key, k.unit, k.meaning, default)
        })
        .collect()
}

/// The module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(preset, m)?)?;
    m.add_function(wrap_pyfunction!(keys, m)?)?;
    m.add_function(wrap_pyfunction!(input::resolve_config, m)?)?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_csv, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_cells, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::merge_parts, m)?)?;
    m.add_function(wrap_pyfunction!(model::model, m)?)?;
    m.add_function(wrap_pyfunction!(tune::tune, m)?)?;
    m.add_function(wrap_pyfunction!(compare::compare, m)?)?;
    let py = m.py();
    m.add("ConfigError", py.get_type::<errors::ConfigError>())?;
    m.add("SimulationError", py.get_type::<errors::SimulationError>())?;
    Ok(())
}
