//! The columns of a sweep's CSV that a cell fills: its metrics (name, unit, meaning),
//! its status, and the metric read back from a CSV row.

use crate::csv_record;
use gaitlab_sim::metrics::Metrics;
use gaitlab_sim::{N, SimError};

/// The metric columns: name, unit, meaning. Each is computed from the run's
/// [`Metrics`] (the numbers of `gaitlab run --summary`) by [`cell_metrics`].
pub const METRICS: [(&str, &str, &str); 11] = [
    ("rms_e0", "rad", "RMS tracking error of q0"),
    ("rms_e1", "rad", "RMS tracking error of q1"),
    ("rms_e2", "rad", "RMS tracking error of q2"),
    ("rms_e3", "rad", "RMS tracking error of q3"),
    ("rms_e4", "rad", "RMS tracking error of q4"),
    (
        "rms_e",
        "rad",
        "sum over the joints of the RMS tracking error",
    ),
    (
        "max_abs_e",
        "rad",
        "largest |e| over the joints and the run",
    ),
    (
        "rms_tau",
        "N·m",
        "RMS of the torque vector, sqrt(mean of the sum over joints of tau^2)",
    ),
    (
        "chatter",
        "N·m/s",
        "sum over the joints of the torque's total variation per second",
    ),
    ("peak_power", "W", "peak |sum over the joints of tau q'|"),
    (
        "energy",
        "J",
        "actuator energy: sum over steps and joints of the integral of |tau q'|",
    ),
];

/// The metric a map is coloured by when none is asked for.
pub const DEFAULT_METRIC: &str = "rms_e";

/// The unit of a metric column, if it is one.
pub fn metric_unit(name: &str) -> Option<&'static str> {
    METRICS.iter().find(|m| m.0 == name).map(|m| m.1)
}

/// The metric columns' values of a run, in [`METRICS`] order. The sums run in joint
/// order (for `energy`: step by step, joints within a step), from 0.
pub fn cell_metrics(m: &Metrics) -> [f64; METRICS.len()] {
    let mut v = [0.0; METRICS.len()];
    v[..N].copy_from_slice(&m.rms_error_rad);
    v[N] = m.rms_error_rad.iter().fold(0.0, |a, b| a + b);
    v[N + 1] = m.max_abs_error_rad.iter().fold(0.0, |a: f64, &b| a.max(b));
    v[N + 2] = m.effort.rms_torque_total_nm;
    v[N + 3] = m.effort.chattering_total_nm_per_s;
    v[N + 4] = m.effort.peak_power_total_w;
    v[N + 5] = m
        .effort
        .energy_per_step_j
        .iter()
        .flatten()
        .fold(0.0, |a, b| a + b);
    v
}

/// How a cell's run ended: the `status` column.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Every step walked.
    Ok,
    /// A state became NaN/inf or a joint too fast ([`SimError::Diverged`]).
    Diverged,
    /// The hip went below the ground ([`SimError::Fell`]).
    Fell,
    /// The inertia matrix lost positive definiteness ([`SimError::SingularInertia`]).
    SingularInertia,
    /// A failure right after a torque hit its limit ([`SimError::Saturated`]).
    Saturated,
    /// Heel strike with an impact that the old stance foot cannot leave
    /// ([`SimError::DoubleSupport`]).
    DoubleSupport,
    /// The cell's configuration does not validate (its metrics are empty).
    Invalid,
}

impl Status {
    /// The word in the CSV.
    pub fn label(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::Diverged => "diverged",
            Self::Fell => "fell",
            Self::SingularInertia => "singular-inertia",
            Self::Saturated => "saturated",
            Self::DoubleSupport => "double-support",
            Self::Invalid => "invalid",
        }
    }

    /// The status of a run that ended with `error`.
    pub fn of(error: Option<&SimError>) -> Self {
        match error.map(SimError::root) {
            None => Self::Ok,
            Some(SimError::Diverged { .. }) => Self::Diverged,
            Some(SimError::Fell { .. }) => Self::Fell,
            Some(SimError::SingularInertia { .. }) => Self::SingularInertia,
            Some(SimError::Saturated { .. }) => Self::Saturated,
            Some(SimError::DoubleSupport { .. }) => Self::DoubleSupport,
            Some(SimError::Adaptive { .. } | SimError::Sampled { .. }) => {
                unreachable!("root() unwraps the advice")
            }
        }
    }
}

/// The values a map draws: per cell, the metric where the status is `ok` and the
/// value finite, else None (drawn as failed).
pub fn metric_values(
    header: &str,
    rows: &[String],
    metric: &str,
) -> Result<Vec<Option<f64>>, String> {
    let columns = csv_record::fields(header)?;
    let col = columns
        .iter()
        .position(|c| c == metric)
        .ok_or_else(|| format!("no column '{metric}'"))?;
    let status = columns.len() - 1;
    rows.iter()
        .map(|r| {
            let f = csv_record::fields(r)?;
            Ok((f.get(status).map(String::as_str) == Some("ok"))
                .then(|| f.get(col).and_then(|v| v.parse::<f64>().ok()))
                .flatten()
                .filter(|v| v.is_finite()))
        })
        .collect()
}
