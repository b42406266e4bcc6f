//! Tracking and effort metrics of a run, per joint q0..q4.

use serde::Serialize;

use super::model::N;
use super::state::Sample;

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
    /// Computes the effort of a run (the [`MetricsAccumulator`] over the samples).
    pub fn from_samples(samples: &[Sample]) -> Self {
        Metrics::from_samples(samples).effort
    }
}

impl Metrics {
    /// Computes the metrics of a run (the [`MetricsAccumulator`] over the samples).
    /// An empty run gives zeros.
    pub fn from_samples(samples: &[Sample]) -> Self {
        let mut acc = MetricsAccumulator::default();
        for s in samples {
            acc.add(s);
        }
        acc.metrics()
    }
}

/// What the accumulator keeps of the previous sample.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Previous {
    t_s: f64,
    step: usize,
    tau: [f64; N],
    power: [f64; N],
    friction_power: f64,
    disturbance_power: f64,
}

/// The metrics of a run, accumulated one sample at a time in constant memory (one
/// record per walking step for the energy per step). The one accumulator behind the
/// CLI's summary, the report's tables and the app's live table, so they cannot
/// disagree. Integrals use the trapezoidal rule within each step: the interval that
/// spans a relabeling is not motion and is skipped; the total variation of the torque
/// (chattering) counts the jump, as the torque really jumps.
///
/// [`MetricsAccumulator::live`] keeps no per-step record, so its size is fixed however
/// long it runs (the app's endless walks); its per-step energy list stays empty.
#[derive(Clone, Debug, PartialEq)]
pub struct MetricsAccumulator {
    count: usize,
    max_abs_error: [f64; N],
    sum_sq_error: [f64; N],
    max_abs_torque: [f64; N],
    final_error: [f64; N],
    sum_sq_torque: [f64; N],
    peak_power: [f64; N],
    peak_power_total: f64,
    saturated: [usize; N],
    net_work: [f64; N],
    energy_per_step: Vec<[f64; N]>,
    variation: [f64; N],
    friction_work: f64,
    disturbance_work: f64,
    energy_total: f64,
    keep_per_step: bool,
    first_t_s: f64,
    previous: Option<Previous>,
}

impl Default for MetricsAccumulator {
    fn default() -> Self {
        Self {
            count: 0,
            max_abs_error: [0.0; N],
            sum_sq_error: [0.0; N],
            max_abs_torque: [0.0; N],
            final_error: [0.0; N],
            sum_sq_torque: [0.0; N],
            peak_power: [0.0; N],
            peak_power_total: 0.0,
            saturated: [0; N],
            net_work: [0.0; N],
            energy_per_step: Vec::new(),
            variation: [0.0; N],
            friction_work: 0.0,
            disturbance_work: 0.0,
            energy_total: 0.0,
            keep_per_step: true,
            first_t_s: 0.0,
            previous: None,
        }
    }
}

impl MetricsAccumulator {
    /// An accumulator of fixed size for live views: everything but the per-step
    /// energy list.
    pub fn live() -> Self {
        Self {
            keep_per_step: false,
            ..Self::default()
        }
    }

    /// Adds the next sample of the run.
    pub fn add(&mut self, s: &Sample) {
        if self.count == 0 {
            self.first_t_s = s.t_s;
        }
        self.count += 1;
        let power: [f64; N] = std::array::from_fn(|i| power(s, i));
        let mut total = 0.0;
        for i in 0..N {
            self.max_abs_error[i] = self.max_abs_error[i].max(s.error[i].abs());
            self.sum_sq_error[i] += s.error[i] * s.error[i];
            self.max_abs_torque[i] = self.max_abs_torque[i].max(s.tau[i].abs());
            self.sum_sq_torque[i] += s.tau[i] * s.tau[i];
            self.peak_power[i] = self.peak_power[i].max(power[i].abs());
            total += power[i];
            self.saturated[i] += s.saturated[i] as usize;
        }
        self.peak_power_total = self.peak_power_total.max(total.abs());
        self.final_error = s.error;
        let friction_power: f64 = (0..N).map(|i| s.friction[i] * s.q_dot[i]).sum();
        let disturbance_power: f64 = (0..N).map(|i| s.disturbance[i] * s.q_dot[i]).sum();
        if let Some(a) = self.previous {
            for i in 0..N {
                self.variation[i] += (s.tau[i] - a.tau[i]).abs();
            }
            if a.step == s.step {
                let h = s.t_s - a.t_s;
                if self.keep_per_step && self.energy_per_step.len() <= s.step {
                    self.energy_per_step.resize(s.step + 1, [0.0; N]);
                }
                for i in 0..N {
                    let (pa, pb) = (a.power[i], power[i]);
                    self.net_work[i] += 0.5 * h * (pa + pb);
                    let energy = 0.5 * h * (pa.abs() + pb.abs());
                    self.energy_total += energy;
                    if self.keep_per_step {
                        self.energy_per_step[s.step][i] += energy;
                    }
                }
                self.friction_work += 0.5 * h * (a.friction_power + friction_power);
                self.disturbance_work += 0.5 * h * (a.disturbance_power + disturbance_power);
            }
        }
        self.previous = Some(Previous {
            t_s: s.t_s,
            step: s.step,
            tau: s.tau,
            power,
            friction_power,
            disturbance_power,
        });
    }

    /// Samples so far.
    pub fn samples(&self) -> usize {
        self.count
    }

    /// Time from the first sample to the last, s: 0 with one sample or none. A run's
    /// clock only goes forward, so it is never negative; the callers take a duration
    /// ≤ 0 (or NaN) as none.
    fn duration_s(&self) -> f64 {
        self.previous.map_or(0.0, |p| p.t_s - self.first_t_s)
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
        let d = self.duration_s();
        if d > 0.0 {
            self.variation.iter().sum::<f64>() / d
        } else {
            0.0
        }
    }

    /// Peak |Σᵢ τᵢ q̇ᵢ| so far, W.
    pub fn peak_power_w(&self) -> f64 {
        self.peak_power_total
    }

    /// Actuator energy Σ over steps and joints of ∫|τᵢ q̇ᵢ| dt so far, J.
    pub fn energy_j(&self) -> f64 {
        self.energy_total
    }

    /// The metrics so far.
    pub fn metrics(&self) -> Metrics {
        let n = self.count.max(1) as f64;
        let duration = match self.duration_s() {
            d if d > 0.0 => d,
            _ => 1.0,
        };
        let chattering = self.variation.map(|v| v / duration);
        Metrics {
            max_abs_error_rad: self.max_abs_error,
            rms_error_rad: self.rms_error_rad(),
            max_abs_torque_nm: self.max_abs_torque,
            final_error_rad: self.final_error,
            samples: self.count,
            effort: Effort {
                rms_torque_nm: self.sum_sq_torque.map(|v| (v / n).sqrt()),
                rms_torque_total_nm: self.rms_torque_total_nm(),
                peak_power_w: self.peak_power,
                peak_power_total_w: self.peak_power_total,
                net_work_j: self.net_work,
                energy_per_step_j: self.energy_per_step.clone(),
                chattering_total_nm_per_s: chattering.iter().sum(),
                chattering_nm_per_s: chattering,
                saturated_fraction: self.saturated.map(|c| c as f64 / n),
                friction_work_j: self.friction_work,
                disturbance_work_j: self.disturbance_work,
            },
        }
    }
}
