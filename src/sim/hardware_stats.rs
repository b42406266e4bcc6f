//! What a sampled run asks of its motors ([`super::sampled`]): per joint the peak and
//! RMS torque the joint gets, the peak speed, the peak power and the positive work per
//! step, and the samples beyond the motor envelope (`actuators.max_speed_radps`,
//! `actuators.continuous_torque_nm`). Accumulated one sample at a time, in constant
//! memory.

use serde::Serialize;

use super::model::N;
use super::plant::ActuatorParams;
use super::state::Sample;

/// The motor figures of a run, accumulated.
#[derive(Clone, Debug, PartialEq)]
pub struct HardwareStats {
    actuators: ActuatorParams,
    count: usize,
    peak_torque: [f64; N],
    sum_sq_torque: [f64; N],
    peak_speed: [f64; N],
    peak_power: [f64; N],
    positive_work: [f64; N],
    steps: usize,
    outside: [usize; N],
    first_outside_s: Option<f64>,
    previous: Option<(f64, usize, [f64; N])>,
}

impl Default for HardwareStats {
    fn default() -> Self {
        Self::new(ActuatorParams::default())
    }
}

/// The figures, per joint q0..q4.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HardwareFigures {
    /// Samples counted.
    pub samples: usize,
    /// Peak |τ| the joint gets, N·m.
    pub peak_torque_nm: [f64; N],
    /// RMS τ, N·m.
    pub rms_torque_nm: [f64; N],
    /// Peak |q̇|, rad/s.
    pub peak_speed_radps: [f64; N],
    /// Peak |τ q̇|, W.
    pub peak_power_w: [f64; N],
    /// Positive work ∫ max(τ q̇, 0) dt per walking step (trapezoidal within each step,
    /// the mean over the steps begun), J.
    pub positive_work_per_step_j: [f64; N],
    /// Samples beyond the motor envelope: |q̇| above `max_speed_radps` or |τ| above
    /// `continuous_torque_nm`.
    pub samples_outside_envelope: [usize; N],
    /// The first time a joint left the envelope, s (None: never).
    pub first_outside_envelope_s: Option<f64>,
}

impl HardwareStats {
    /// Figures judged against these actuators' envelope.
    pub fn new(actuators: ActuatorParams) -> Self {
        Self {
            actuators,
            count: 0,
            peak_torque: [0.0; N],
            sum_sq_torque: [0.0; N],
            peak_speed: [0.0; N],
            peak_power: [0.0; N],
            positive_work: [0.0; N],
            steps: 0,
            outside: [0; N],
            first_outside_s: None,
            previous: None,
        }
    }

    /// Adds one sample.
    pub fn add(&mut self, s: &Sample) {
        self.count += 1;
        let power: [f64; N] = std::array::from_fn(|j| s.tau[j] * s.q_dot[j]);
        let mut out = false;
        for j in 0..N {
            self.peak_torque[j] = self.peak_torque[j].max(s.tau[j].abs());
            self.sum_sq_torque[j] += s.tau[j] * s.tau[j];
            self.peak_speed[j] = self.peak_speed[j].max(s.q_dot[j].abs());
            self.peak_power[j] = self.peak_power[j].max(power[j].abs());
            if self.actuators.outside_envelope(j, s.tau[j], s.q_dot[j]) {
                self.outside[j] += 1;
                out = true;
            }
        }
        if out && self.first_outside_s.is_none() {
            self.first_outside_s = Some(s.t_s);
        }
        match self.previous {
            Some((t0, step, p0)) if step == s.step => {
                let h = s.t_s - t0;
                for j in 0..N {
                    self.positive_work[j] += 0.5 * h * (p0[j].max(0.0) + power[j].max(0.0));
                }
            }
            _ => self.steps += 1,
        }
        self.previous = Some((s.t_s, s.step, power));
    }

    /// The figures so far.
    pub fn figures(&self) -> HardwareFigures {
        let n = self.count.max(1) as f64;
        let steps = self.steps.max(1) as f64;
        HardwareFigures {
            samples: self.count,
            peak_torque_nm: self.peak_torque,
            rms_torque_nm: self.sum_sq_torque.map(|v| (v / n).sqrt()),
            peak_speed_radps: self.peak_speed,
            peak_power_w: self.peak_power,
            positive_work_per_step_j: self.positive_work.map(|w| w / steps),
            samples_outside_envelope: self.outside,
            first_outside_envelope_s: self.first_outside_s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Config;

    fn sample(t_s: f64, step: usize, tau: f64, q_dot: f64) -> Sample {
        let mut config = Config::default();
        config.simulation.steps = 1;
        let mut s = crate::Simulation::new(&config.validated().unwrap()).sample();
        s.t_s = t_s;
        s.step = step;
        s.tau = [tau; N];
        s.q_dot = [q_dot; N];
        s
    }

    #[test]
    fn figures_count_peaks_work_and_the_envelope() {
        let a = ActuatorParams {
            continuous_torque_nm: [10.0; N],
            max_speed_radps: [3.0; N],
            ..ActuatorParams::default()
        };
        let mut h = HardwareStats::new(a);
        h.add(&sample(0.0, 0, 4.0, 1.0));
        h.add(&sample(0.1, 0, -12.0, 2.0)); // outside by torque; P = −24 W
        h.add(&sample(0.2, 0, 5.0, 4.0)); // outside by speed; P = 20 W
        h.add(&sample(0.2, 1, 2.0, 1.0)); // a new step: no work across the switch
        h.add(&sample(0.3, 1, 2.0, 1.0));
        let f = h.figures();
        assert_eq!(f.samples, 5);
        assert_eq!(f.peak_torque_nm[2], 12.0);
        assert_eq!(f.peak_speed_radps[1], 4.0);
        assert_eq!(f.peak_power_w[0], 24.0);
        assert_eq!(f.samples_outside_envelope, [2; N]);
        assert_eq!(f.first_outside_envelope_s, Some(0.1));
        let rms = ((16.0 + 144.0 + 25.0 + 4.0 + 4.0) / 5.0f64).sqrt();
        assert!((f.rms_torque_nm[3] - rms).abs() < 1e-12);
        // step 0: ½·0.1·(4 + 0) + ½·0.1·(0 + 20) = 1.2 J; step 1: 0.1·2 = 0.2 J
        assert!((f.positive_work_per_step_j[4] - (1.2 + 0.2) / 2.0).abs() < 1e-12);
    }
}
