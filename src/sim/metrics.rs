//! Tracking and effort metrics of a run, per joint q0..q4.

use serde::Serialize;

use super::model::N;
use super::simulate::Sample;

/// Per-joint figures over every recorded sample (one per time step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Metrics {
    /// max |e| in rad.
    pub max_abs_error_rad: [f64; N],
    /// RMS of e in rad.
    pub rms_error_rad: [f64; N],
    /// max |τ| in N·m (controller torque).
    pub max_abs_torque_nm: [f64; N],
    /// e at the last sample, rad.
    pub final_error_rad: [f64; N],
    /// Number of samples the figures cover.
    pub samples: usize,
}

impl Metrics {
    /// Computes the metrics of a run. An empty run gives zeros.
    pub fn from_samples(samples: &[Sample]) -> Self {
        let mut max_e = [0.0f64; N];
        let mut sum_sq = [0.0f64; N];
        let mut max_tau = [0.0f64; N];
        for s in samples {
            for i in 0..N {
                max_e[i] = max_e[i].max(s.error[i].abs());
                sum_sq[i] += s.error[i] * s.error[i];
                max_tau[i] = max_tau[i].max(s.tau[i].abs());
            }
        }
        let n = samples.len().max(1) as f64;
        Self {
            max_abs_error_rad: max_e,
            rms_error_rad: sum_sq.map(|v| (v / n).sqrt()),
            max_abs_torque_nm: max_tau,
            final_error_rad: samples.last().map(|s| s.error).unwrap_or([0.0; N]),
            samples: samples.len(),
        }
    }
}
