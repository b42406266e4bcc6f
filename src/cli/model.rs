//! `gaitlab model`: the dynamics matrices at one state (absolute and relative angles)
//! as JSON, and θ̈ when torques are given.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use nalgebra::{Matrix5, Vector5};
use serde::Serialize;

use super::{UsageError, load_config};
use crate::sim::{BipedModel, Config, N};

#[derive(clap::Args, Debug)]
pub(crate) struct ModelArgs {
    /// Absolute angles θ1..θ5 in rad, comma-separated (use --theta=-0.1,... for negatives).
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 1,
        allow_hyphen_values = true,
        required = true
    )]
    theta: Vec<f64>,
    /// Absolute rates θ̇1..θ̇5 in rad/s (default zero).
    #[arg(
        long = "theta-dot",
        value_delimiter = ',',
        num_args = 1,
        allow_hyphen_values = true
    )]
    theta_dot: Option<Vec<f64>>,
    /// Torques τ_θ1..τ_θ5 in N·m; when given, θ̈ is printed too.
    #[arg(
        long = "tau-theta",
        value_delimiter = ',',
        num_args = 1,
        allow_hyphen_values = true
    )]
    tau_theta: Option<Vec<f64>>,
    /// A TOML configuration whose [model] to use (default Table II).
    #[arg(long)]
    config: Option<PathBuf>,
}

/// Five finite numbers (zeros when the flag is absent); anything else is a usage error.
fn five(name: &str, v: Option<&Vec<f64>>) -> Result<[f64; N]> {
    match v {
        None => Ok([0.0; N]),
        Some(v) if v.len() == N && v.iter().all(|x| x.is_finite()) => {
            Ok([v[0], v[1], v[2], v[3], v[4]])
        }
        Some(v) => Err(UsageError(format!(
            "--{name} needs {N} finite comma-separated numbers, got {}",
            v.len()
        ))
        .into()),
    }
}

#[derive(Serialize)]
#[expect(non_snake_case, reason = "the paper's symbols as names")]
struct ModelReport {
    D: Vec<Vec<f64>>,
    C: Vec<Vec<f64>>,
    G: Vec<f64>,
    Dq: Vec<Vec<f64>>,
    Cq: Vec<Vec<f64>>,
    Gq: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    theta_ddot: Option<Vec<f64>>,
}

fn rows(m: &Matrix5<f64>) -> Vec<Vec<f64>> {
    (0..N)
        .map(|i| (0..N).map(|j| m[(i, j)]).collect())
        .collect()
}

fn vec5(v: &Vector5<f64>) -> Vec<f64> {
    v.iter().copied().collect()
}

/// What the command evaluates.
pub(crate) struct ModelInput {
    theta: [f64; N],
    theta_dot: [f64; N],
    tau: Option<[f64; N]>,
    model: BipedModel,
}

/// The state (θ, θ̇, τ_θ if given) and the model the command evaluates, checked.
pub(crate) fn configure(args: &ModelArgs) -> Result<ModelInput> {
    let theta = five("theta", Some(&args.theta))?;
    let theta_dot = five("theta-dot", args.theta_dot.as_ref())?;
    let tau = match &args.tau_theta {
        Some(_) => Some(five("tau-theta", args.tau_theta.as_ref())?),
        None => None,
    };
    let config = match &args.config {
        Some(p) => load_config(None, Some(p))?,
        None => Config::default(),
    };
    let model = config.model.build().context("invalid model")?;
    Ok(ModelInput {
        theta,
        theta_dot,
        tau,
        model,
    })
}

/// Runs the command.
pub(crate) fn model(args: ModelArgs) -> Result<ExitCode> {
    let ModelInput {
        theta,
        theta_dot,
        tau,
        model,
    } = configure(&args)?;
    let abs = model.dynamics_theta(&theta, &theta_dot);
    let rel = abs.to_relative();
    let theta_ddot = match tau {
        Some(tau) => Some(
            model
                .forward_dynamics_theta(&theta, &theta_dot, &tau)?
                .to_vec(),
        ),
        None => None,
    };
    let report = ModelReport {
        D: rows(&abs.mass_matrix),
        C: rows(&abs.coriolis_matrix),
        G: vec5(&abs.gravity),
        Dq: rows(&rel.mass_matrix),
        Cq: rows(&rel.coriolis_matrix),
        Gq: vec5(&rel.gravity),
        theta_ddot,
    };
    println!("{}", serde_json::to_string(&report)?);
    Ok(ExitCode::SUCCESS)
}
