//! Tracking and effort metrics of a run, per joint q0..q4.

use serde::Serialize;

use super::model::N;
use super::simulate::Sample;

/// Per-joint figures over every recorded sample (one per time step).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Metrics {
    /// max |e| in rad.
    pub max_abs_error_rad: [f64; N],
    /// RMS of e in rad.
    pub rms_error_rad: [f64; N],
    /// max |τ| in N·m (applied actuator torque).
    pub max_abs_torque_nm: [f64; N],
    /// e at the last sample, rad.
    pub final_error_rad: [f64; N],
    /// Number of samples the figures cover.
    pub samples: usize,
    /// Effort: RMS torque, power, work, chattering.
    pub effort: Effort,
}

/// Effort of the actuators. Power is P = τ q̇ per joint (τ the applied torque);
/// integrals use the trapezoidal rule over the samples of each step.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Effort {
    /// RMS torque per joint, N·m.
    pub rms_torque_nm: [f64; N],
    /// RMS of the torque vector, √(mean Σᵢ τᵢ²), N·m.
    pub rms_torque_total_nm: f64,
    /// Peak |P| per joint, W.
    pub peak_power_w: [f64; N],
    /// Peak |Σᵢ Pᵢ|, W.
    pub peak_power_total_w: f64,
    /// Net work ∫P dt per joint over the run, J.
    pub net_work_j: [f64; N],
    /// Energy spent ∫|P| dt per joint and per step, J (one row per step).
    pub energy_per_step_j: Vec<[f64; N]>,
    /// Chattering: total variation of the torque per second, Σ|Δτ| / duration, N·m/s.
    pub chattering_nm_per_s: [f64; N],
    /// Σ over joints of the chattering, N·m/s.
    pub chattering_total_nm_per_s: f64,
    /// Fraction of samples at the torque limit, per joint.
    pub saturated_fraction: [f64; N],
    /// Work of the friction torques ∫τ_f q̇ dt (≤ 0: dissipated), J.
    pub friction_work_j: f64,
    /// Work of the disturbance torques ∫τ_dist q̇ dt, J.
    pub disturbance_work_j: f64,
}

fn power(s: &Sample, i: usize) -> f64 {
    s.tau[i] * s.q_dot[i]
}

impl Effort {
    /// Computes the effort of a run.
    pub fn from_samples(samples: &[Sample]) -> Self {
        let n = samples.len().max(1) as f64;
        let mut sq = [0.0f64; N];
        let mut peak = [0.0f64; N];
        let mut peak_total = 0.0f64;
        let mut sat = [0usize; N];
        for s in samples {
            let mut total = 0.0;
            for i in 0..N {
                sq[i] += s.tau[i] * s.tau[i];
                peak[i] = peak[i].max(power(s, i).abs());
                total += power(s, i);
                sat[i] += s.saturated[i] as usize;
            }
            peak_total = peak_total.max(total.abs());
        }
        let mut net = [0.0f64; N];
        let mut per_step: Vec<[f64; N]> = Vec::new();
        let mut tv = [0.0f64; N];
        let (mut friction, mut dist) = (0.0, 0.0);
        for w in samples.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            for i in 0..N {
                tv[i] += (b.tau[i] - a.tau[i]).abs();
            }
            if a.step != b.step {
                continue; // the relabeling jump is not motion
            }
            let h = b.t_s - a.t_s;
            if per_step.len() <= b.step {
                per_step.resize(b.step + 1, [0.0; N]);
            }
            for i in 0..N {
                let (pa, pb) = (power(a, i), power(b, i));
                net[i] += 0.5 * h * (pa + pb);
                per_step[b.step][i] += 0.5 * h * (pa.abs() + pb.abs());
                friction += 0.5 * h * (a.friction[i] * a.q_dot[i] + b.friction[i] * b.q_dot[i]);
                dist += 0.5 * h * (a.disturbance[i] * a.q_dot[i] + b.disturbance[i] * b.q_dot[i]);
            }
        }
        let duration = match (samples.first(), samples.last()) {
            (Some(a), Some(b)) if b.t_s > a.t_s => b.t_s - a.t_s,
            _ => 1.0,
        };
        let chattering = tv.map(|v| v / duration);
        Self {
            rms_torque_nm: sq.map(|v| (v / n).sqrt()),
            rms_torque_total_nm: (sq.iter().sum::<f64>() / n).sqrt(),
            peak_power_w: peak,
            peak_power_total_w: peak_total,
            net_work_j: net,
            energy_per_step_j: per_step,
            chattering_total_nm_per_s: chattering.iter().sum(),
            chattering_nm_per_s: chattering,
            saturated_fraction: sat.map(|c| c as f64 / n),
            friction_work_j: friction,
            disturbance_work_j: dist,
        }
    }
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
            effort: Effort::from_samples(samples),
        }
    }
}

/// Running metrics, updated one sample at a time (for live tables).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Running {
    count: usize,
    max_abs_error: [f64; N],
    sum_sq_error: [f64; N],
    sum_sq_torque: [f64; N],
    variation: [f64; N],
    last_tau: Option<[f64; N]>,
    last_power: Option<f64>,
    peak_power: f64,
    energy: f64,
    first_t: f64,
    last_t: f64,
    prev_t_s: f64,
}

impl Running {
    /// Adds a sample.
    pub fn add(&mut self, s: &Sample) {
        if self.count == 0 {
            self.first_t = s.t_s;
        }
        self.count += 1;
        self.last_t = s.t_s;
        for i in 0..N {
            self.max_abs_error[i] = self.max_abs_error[i].max(s.error[i].abs());
            self.sum_sq_error[i] += s.error[i] * s.error[i];
            self.sum_sq_torque[i] += s.tau[i] * s.tau[i];
            if let Some(last) = self.last_tau {
                self.variation[i] += (s.tau[i] - last[i]).abs();
            }
        }
        self.last_tau = Some(s.tau);
        // total |power| Σ|τᵢ q̇ᵢ|, integrated by the trapezoidal rule
        let p: f64 = (0..N).map(|i| (s.tau[i] * s.q_dot[i]).abs()).sum();
        self.peak_power = self.peak_power.max(p);
        if let Some(lp) = self.last_power {
            self.energy += 0.5 * (lp + p) * (s.t_s - self.prev_t());
        }
        self.last_power = Some(p);
        self.prev_t_s = s.t_s;
    }

    fn prev_t(&self) -> f64 {
        self.prev_t_s
    }

    /// Peak of Σᵢ|τᵢ q̇ᵢ| so far, W.
    pub fn peak_power_w(&self) -> f64 {
        self.peak_power
    }

    /// Actuator energy ∫Σᵢ|τᵢ q̇ᵢ| dt so far, J.
    pub fn energy_j(&self) -> f64 {
        self.energy
    }

    /// max |e| per joint so far, rad.
    pub fn max_abs_error_rad(&self) -> [f64; N] {
        self.max_abs_error
    }

    /// RMS e per joint so far, rad.
    pub fn rms_error_rad(&self) -> [f64; N] {
        let n = self.count.max(1) as f64;
        self.sum_sq_error.map(|v| (v / n).sqrt())
    }

    /// RMS of the torque vector so far, N·m.
    pub fn rms_torque_total_nm(&self) -> f64 {
        (self.sum_sq_torque.iter().sum::<f64>() / self.count.max(1) as f64).sqrt()
    }

    /// Chattering so far: Σⱼ total variation of τⱼ per second, N·m/s.
    pub fn chattering_total_nm_per_s(&self) -> f64 {
        let d = self.last_t - self.first_t;
        if d > 0.0 {
            self.variation.iter().sum::<f64>() / d
        } else {
            0.0
        }
    }
}
