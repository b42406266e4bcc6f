//! Writing what a run produced: CSV rows, a JSON summary, atomically.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use serde::Serialize;

use crate::sim::Config;
use crate::sim::metrics::Metrics;
use crate::sim::model::N;
use crate::sim::simulate::{RunOutput, Sample, StepEnd};

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename,
/// so a failed write never leaves a half-written file or clobbers the old one.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .with_context(|| format!("{} is not a file path", path.display()))?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| -> Result<()> {
        let mut f = std::fs::File::create(&tmp)
            .with_context(|| format!("cannot create {}", tmp.display()))?;
        f.write_all(bytes)
            .with_context(|| format!("cannot write {}", tmp.display()))?;
        f.sync_all().ok();
        std::fs::rename(&tmp, path)
            .with_context(|| format!("cannot move {} to {}", tmp.display(), path.display()))
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// The CSV header: `t, step, q0..q4, qdes0..qdes4, qdot0..qdot4, e0..e4, tau0..tau4,
/// dist0..dist4, s0..s4, hip_x, hip_y, swing_x, swing_y, stance_x`.
pub fn csv_header() -> Vec<String> {
    let mut h = vec!["t".to_string(), "step".to_string()];
    for prefix in ["q", "qdes", "qdot", "e", "tau", "dist", "s"] {
        h.extend((0..N).map(|i| format!("{prefix}{i}")));
    }
    h.extend(
        ["hip_x", "hip_y", "swing_x", "swing_y", "stance_x"]
            .iter()
            .map(|s| s.to_string()),
    );
    h
}

/// One CSV row of a sample, full double precision (shortest round-trip form).
pub fn csv_row(s: &Sample) -> Vec<String> {
    let mut r = vec![s.t_s.to_string(), s.step.to_string()];
    for v in [
        &s.q,
        &s.q_des,
        &s.q_dot,
        &s.error,
        &s.tau,
        &s.disturbance,
        &s.sliding_surface,
    ] {
        r.extend(v.iter().map(|x| x.to_string()));
    }
    for x in [
        s.hip_world[0],
        s.hip_world[1],
        s.swing_tip_world[0],
        s.swing_tip_world[1],
        s.stance_x_m,
    ] {
        r.push(x.to_string());
    }
    r
}

/// The whole CSV as bytes.
pub fn csv_bytes(samples: &[Sample]) -> Result<Vec<u8>> {
    csv_bytes_with(samples, false)
}

/// Extra columns of `--effort`: power τᵢ q̇ᵢ (W), saturation flags (0/1), friction (N·m).
pub fn effort_header() -> Vec<String> {
    let mut h = Vec::new();
    for prefix in ["pow", "sat", "fric"] {
        h.extend((0..N).map(|i| format!("{prefix}{i}")));
    }
    h
}

/// The CSV as bytes; with `effort`, the [`effort_header`] columns follow `stance_x`.
pub fn csv_bytes_with(samples: &[Sample], effort: bool) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = csv_header();
    if effort {
        header.extend(effort_header());
    }
    w.write_record(header)?;
    for s in samples {
        let mut row = csv_row(s);
        if effort {
            row.extend((0..N).map(|i| (s.tau[i] * s.q_dot[i]).to_string()));
            row.extend((0..N).map(|i| (s.saturated[i] as u8).to_string()));
            row.extend((0..N).map(|i| s.friction[i].to_string()));
        }
        w.write_record(row)?;
    }
    w.into_inner().context("flushing the CSV")
}

/// Writes the CSV of a run to `path`, atomically.
pub fn write_csv(path: &Path, samples: &[Sample]) -> Result<()> {
    write_csv_with(path, samples, false)
}

/// Writes the CSV, with the effort columns when `effort`.
pub fn write_csv_with(path: &Path, samples: &[Sample], effort: bool) -> Result<()> {
    write_atomically(path, &csv_bytes_with(samples, effort)?)
        .with_context(|| format!("writing CSV {}", path.display()))
}

/// The JSON summary of a run.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// "completed", or the reason the run stopped.
    pub outcome: String,
    /// True when every requested step was walked.
    pub completed: bool,
    /// RK4 step used, s.
    pub dt_s: f64,
    /// Steps requested.
    pub steps: usize,
    /// Simulated time covered, s.
    pub duration_s: f64,
    /// Per-joint metrics (tracking and effort) over every sample.
    pub metrics: Metrics,
    /// The state at the end of each completed step.
    pub step_ends: Vec<StepEnd>,
    /// Total mechanical energy at the first and last samples, J.
    pub energy_start_j: f64,
    /// See `energy_start_j`.
    pub energy_end_j: f64,
    /// World x of the hip at the first and last samples, m.
    pub hip_x_start_m: f64,
    /// See `hip_x_start_m`.
    pub hip_x_end_m: f64,
    /// Joint order of every per-joint array.
    pub joints: [&'static str; N],
    /// The parameters used.
    pub config: Config,
}

impl Summary {
    /// Builds the summary of a run.
    pub fn new(config: &Config, out: &RunOutput) -> Self {
        let first = out.samples.first();
        let last = out.samples.last();
        Self {
            outcome: out
                .error
                .as_ref()
                .map(|e| e.to_string())
                .unwrap_or_else(|| "completed".into()),
            completed: out.error.is_none(),
            dt_s: out.dt_s,
            steps: config.simulation.steps,
            duration_s: last.map(|s| s.t_s).unwrap_or(0.0),
            metrics: Metrics::from_samples(&out.samples),
            step_ends: out.step_ends.clone(),
            energy_start_j: first.map(|s| s.energy_j).unwrap_or(f64::NAN),
            energy_end_j: last.map(|s| s.energy_j).unwrap_or(f64::NAN),
            hip_x_start_m: first.map(|s| s.hip_world[0]).unwrap_or(f64::NAN),
            hip_x_end_m: last.map(|s| s.hip_world[0]).unwrap_or(f64::NAN),
            joints: crate::sim::JOINT_NAMES,
            config: *config,
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serializes")
    }
}
