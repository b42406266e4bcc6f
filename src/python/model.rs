//! `model`: the dynamics matrices at one state, as `gaitlab model` prints them.

use gaitlab_sim::N;
use nalgebra::{Matrix5, Vector5};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::config_error;

/// A 5 × 5 matrix's rows.
fn rows(m: &Matrix5<f64>) -> Vec<Vec<f64>> {
    (0..N)
        .map(|i| (0..N).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A 5-vector's values.
fn vector(v: &Vector5<f64>) -> Vec<f64> {
    v.iter().copied().collect()
}

fn five(name: &str, v: Option<Vec<f64>>) -> PyResult<[f64; N]> {
    match v {
        None => Ok([0.0; N]),
        Some(v) if v.len() == N && v.iter().all(|x| x.is_finite()) => {
            Ok([v[0], v[1], v[2], v[3], v[4]])
        }
        Some(v) => Err(config_error(
            format!("{name}: needs {N} finite numbers, got {}", v.len()),
            None,
            None,
        )),
    }
}

/// The dynamics at `theta` (absolute angles, rad) and `theta_dot` (rad/s; zero when
/// not given) of the configuration's model (Table II by default): a dict of arrays
/// `D`, `C`, `G` (eq. 3, absolute angles), `Dq`, `Cq`, `Gq` (relative joint angles),
/// and `theta_ddot` when `tau_theta` is given; the numbers `gaitlab model` prints.
#[pyfunction]
#[pyo3(signature = (theta, theta_dot=None, *, tau_theta=None, config=None, preset=None))]
pub fn model<'py>(
    py: Python<'py>,
    theta: Vec<f64>,
    theta_dot: Option<Vec<f64>>,
    tau_theta: Option<Vec<f64>>,
    config: Option<&Bound<'py, PyAny>>,
    preset: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let theta = five("theta", Some(theta))?;
    let theta_dot = five("theta_dot", theta_dot)?;
    let tau = tau_theta.map(|t| five("tau_theta", Some(t))).transpose()?;
    let valid = crate::input::build(config, preset, None, None)?;
    let model = valid
        .config()
        .model
        .build()
        .map_err(|e| crate::errors::from_param(&e))?;
    let abs = model.dynamics_theta(&theta, &theta_dot);
    let rel = abs.to_relative();
    let out = PyDict::new(py);
    let matrix =
        |m| PyArray2::from_vec2(py, &rows(m)).map_err(|e| crate::errors::internal(&e.to_string()));
    out.set_item("D", matrix(&abs.mass_matrix)?)?;
    out.set_item("C", matrix(&abs.coriolis_matrix)?)?;
    out.set_item("G", PyArray1::from_vec(py, vector(&abs.gravity)))?;
    out.set_item("Dq", matrix(&rel.mass_matrix)?)?;
    out.set_item("Cq", matrix(&rel.coriolis_matrix)?)?;
    out.set_item("Gq", PyArray1::from_vec(py, vector(&rel.gravity)))?;
    if let Some(tau) = tau {
        let theta_ddot = model
            .forward_dynamics_theta(&theta, &theta_dot, &tau)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        out.set_item("theta_ddot", PyArray1::from_vec(py, theta_ddot.to_vec()))?;
    }
    Ok(out)
}
