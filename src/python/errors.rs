//! The module's exceptions: `ConfigError(ValueError)`, carrying `.key` and `.line`,
//! and `SimulationError(RuntimeError)` (the Python half attaches the partial run).

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    pygaitlab,
    ConfigError,
    PyValueError,
    "A configuration, key or argument gaitlab refuses; `.key` names the key (or None), \
     `.line` the line of the TOML (or None); the message is the CLI's."
);
pyo3::create_exception!(
    pygaitlab,
    SimulationError,
    PyRuntimeError,
    "A run that stopped early (it diverged); `.run` is the partial Run, up to the stop."
);

/// A `ConfigError` with its message, key and line.
pub fn config_error(message: String, key: Option<String>, line: Option<usize>) -> PyErr {
    Python::attach(|py| {
        let err = ConfigError::new_err(message);
        let value = err.value(py);
        // a fresh exception object takes new attributes
        let set = value
            .setattr("key", key)
            .and_then(|()| value.setattr("line", line));
        match set {
            Ok(()) => err,
            Err(e) => e,
        }
    })
}

/// The `ConfigError` of a configuration the core refuses: the key and line it names.
pub fn from_config(e: &gaitlab_sim::ConfigError) -> PyErr {
    use gaitlab_sim::ConfigError as E;
    let message = e.to_string();
    let (key, line) = match e {
        E::Invalid { line, error } => (Some(error.field().to_string()), *line),
        E::Syntax(text) => syntax_key_line(text),
        E::UnknownPreset(_) => (None, None),
    };
    config_error(message, key, line)
}

/// The `ConfigError` of a parameter the core refuses after the file was read (an
/// override, the steps): `invalid parameters: FIELD: WHY`, as the CLI says it.
pub fn from_param(e: &gaitlab_sim::ParamError) -> PyErr {
    config_error(
        format!("invalid parameters: {e}"),
        Some(e.field().to_string()),
        None,
    )
}

/// `line N: KEY: why` or `line N: why` (the core's syntax message): the key and line.
fn syntax_key_line(text: &str) -> (Option<String>, Option<usize>) {
    let Some(rest) = text.strip_prefix("line ") else {
        return (None, None);
    };
    let mut parts = rest.splitn(3, ": ");
    let line = parts.next().and_then(|n| n.parse().ok());
    let key = match (parts.next(), parts.next()) {
        (Some(k), Some(_)) if !k.contains(' ') => Some(k.to_string()),
        _ => None,
    };
    (key, line)
}

/// A `RuntimeError` for what must not happen (a panic in the computation).
pub fn internal(what: &str) -> PyErr {
    PyRuntimeError::new_err(format!(
        "pygaitlab: internal error ({what}); please report it with the configuration"
    ))
}
