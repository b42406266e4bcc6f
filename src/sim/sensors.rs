//! What a sampled controller measures (`[sensors]`): joint encoders that quantize
//! each angle, Gaussian measurement noise, and the joint rates either exact or by a
//! backward difference of the measured angles through a first-order filter.
//!
//! None of this is in the paper, whose laws read the exact state (Section IV); it
//! is the "finite time computation of the controller" the paper names as the cause
//! of chattering, made concrete. Sensors need a sampled controller
//! (`controller.rate_hz > 0`, [`super::sampled`]): the difference and the filter are
//! defined on its clock.
//!
//! At control instant k (time t_k = k T_s):
//! - q_m,k = Q(q(t_k) + n_k), the noise n_k ~ N(0, σ²) per joint with σ =
//!   `noise_deg`, and Q the encoder's rounding to the nearest multiple of
//!   Δ = 2π / `encoder_counts_per_rev` (no rounding for 0 counts). The noise is
//!   added before the rounding: the encoder reports a count, whatever disturbs it.
//! - `velocity = "exact"`: the law reads q̇(t_k). `"difference"`: r_k = (q_m,k −
//!   q_m,k−1) / T_s, with r_0 = q̇(0), filtered by y_k = y_{k−1} + α (r_k − y_{k−1}),
//!   α = 1 − exp(−2π f_c T_s), y_0 = r_0 (f_c = `velocity_cutoff_hz`, 0: no filter,
//!   α = 1).
//!
//! The noise is a pure function of (`seed`, k, joint) (a counter-based generator:
//! SplitMix64 of the three, then Box-Muller), so a run is the same for the same seed
//! whatever else is computed, previews of a sample included.

use serde::{Deserialize, Serialize};

use super::error::{ParamError, Range};
use super::model::N;

/// How the law gets the joint rates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum VelocityEstimate {
    /// The true q̇ at the control instant (a tachometer with no error).
    #[default]
    Exact,
    /// The backward difference of the measured angles over one control period,
    /// through the first-order filter of `velocity_cutoff_hz`.
    Difference,
}

/// The joint sensors of a sampled controller. Defaults: exact angles and rates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorParams {
    /// Encoder counts per revolution of each joint (0, the default: exact angles).
    /// The measured angle is rounded to the nearest multiple of 2π / counts.
    pub encoder_counts_per_rev: u32,
    /// Standard deviation of the Gaussian noise on each measured angle, degrees
    /// (default 0).
    pub noise_deg: f64,
    /// Seed of the noise (default 0): the same seed, the same run.
    pub seed: u64,
    /// `exact` (default) or `difference`.
    pub velocity: VelocityEstimate,
    /// Cutoff f_c of the first-order filter on the differenced rates, Hz (default 0:
    /// no filter). At most the Nyquist rate, `controller.rate_hz` / 2.
    pub velocity_cutoff_hz: f64,
}

/// The largest encoder resolution accepted (2³⁰ counts: 6e-9 rad, below any
/// encoder's).
pub const MAX_ENCODER_COUNTS: u32 = 1 << 30;
/// The largest noise accepted, degrees.
pub const MAX_NOISE_DEG: f64 = 10.0;

impl SensorParams {
    /// Whether these are the exact sensors (the default).
    pub fn is_exact(&self) -> bool {
        *self == Self::default()
    }

    /// The key of the first field that is not its default (what a sampled controller
    /// is needed for), if any.
    pub fn first_set_key(&self) -> Option<&'static str> {
        let d = Self::default();
        if self.encoder_counts_per_rev != d.encoder_counts_per_rev {
            Some("sensors.encoder_counts_per_rev")
        } else if self.noise_deg != d.noise_deg {
            Some("sensors.noise_deg")
        } else if self.velocity != d.velocity {
            Some("sensors.velocity")
        } else if self.velocity_cutoff_hz != d.velocity_cutoff_hz {
            Some("sensors.velocity_cutoff_hz")
        } else if self.seed != d.seed {
            Some("sensors.seed")
        } else {
            None
        }
    }

    /// Checks the values on their own and against the controller's rate (0: not
    /// sampled).
    pub fn validate(&self, rate_hz: f64) -> Result<(), ParamError> {
        if self.encoder_counts_per_rev > MAX_ENCODER_COUNTS {
            return Err(ParamError::OutOfRange {
                field: "sensors.encoder_counts_per_rev".into(),
                value: self.encoder_counts_per_rev as f64,
                range: Range::between(0.0, MAX_ENCODER_COUNTS as f64),
                note: "0 for exact angles",
            });
        }
        Range::between(0.0, MAX_NOISE_DEG).in_unit("deg").check(
            "sensors.noise_deg",
            self.noise_deg,
            "",
        )?;
        Range::at_least(0.0).in_unit("Hz").check(
            "sensors.velocity_cutoff_hz",
            self.velocity_cutoff_hz,
            "0 for no filter",
        )?;
        if let Some(key) = self.first_set_key()
            && rate_hz <= 0.0
        {
            return Err(ParamError::inconsistent(
                key,
                "controller.rate_hz",
                "sensors need a sampled controller: set controller.rate_hz (for example \
                 1000), or leave the [sensors] table out for the exact state",
            ));
        }
        if self.velocity_cutoff_hz > 0.0 && self.velocity != VelocityEstimate::Difference {
            return Err(ParamError::inconsistent(
                "sensors.velocity_cutoff_hz",
                "sensors.velocity",
                "the filter is on the differenced rates: set sensors.velocity = \
                 \"difference\", or velocity_cutoff_hz = 0",
            ));
        }
        if self.velocity_cutoff_hz > rate_hz / 2.0 {
            return Err(ParamError::inconsistent(
                "sensors.velocity_cutoff_hz",
                "controller.rate_hz",
                format!(
                    "must be at most the Nyquist rate, controller.rate_hz / 2 = {} Hz (got {} Hz)",
                    rate_hz / 2.0,
                    self.velocity_cutoff_hz
                ),
            ));
        }
        Ok(())
    }

    /// The encoder's resolution Δ = 2π / counts, rad (0: exact).
    pub fn resolution_rad(&self) -> f64 {
        if self.encoder_counts_per_rev == 0 {
            0.0
        } else {
            std::f64::consts::TAU / self.encoder_counts_per_rev as f64
        }
    }

    /// The measured angles at control instant `k`: noise, then the encoder's rounding.
    pub fn measure(&self, q: &[f64; N], k: u64) -> [f64; N] {
        let delta = self.resolution_rad();
        let sigma = self.noise_deg.to_radians();
        // σ = 0 adds exactly 0: no branch for the noiseless case
        std::array::from_fn(|j| quantize(q[j] + sigma * standard_normal(self.seed, k, j), delta))
    }

    /// The filter's α = 1 − exp(−2π f_c T_s) (1: no filter).
    pub fn filter_alpha(&self, period_s: f64) -> f64 {
        if self.velocity_cutoff_hz > 0.0 {
            1.0 - (-std::f64::consts::TAU * self.velocity_cutoff_hz * period_s).exp()
        } else {
            1.0
        }
    }
}

/// `x` rounded to the nearest multiple of `delta` (x itself for delta = 0).
pub fn quantize(x: f64, delta: f64) -> f64 {
    if delta > 0.0 {
        (x / delta).round() * delta
    } else {
        x
    }
}

/// SplitMix64's finalizer: a well-mixed 64-bit value of `x`.
fn mix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

/// A uniform value in (0, 1] from (`seed`, `k`, `stream`).
fn uniform(seed: u64, k: u64, stream: u64) -> f64 {
    let bits = mix(mix(mix(seed) ^ k) ^ stream) >> 11;
    (bits as f64 + 1.0) / (1u64 << 53) as f64
}

/// A standard normal value for (`seed`, instant `k`, joint `j`), by Box-Muller.
pub fn standard_normal(seed: u64, k: u64, j: usize) -> f64 {
    let u1 = uniform(seed, k, 2 * j as u64);
    let u2 = uniform(seed, k, 2 * j as u64 + 1);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// standard_normal(7, 5, 1) and (0, 0, 0), as the generator gives them (1.5746 and
    /// 0.7966).
    const GOLDEN_7_5_1: u64 = 0x3ff9_316d_f618_941f;
    const GOLDEN_0_0_0: u64 = 0x3fe9_7e19_fa1b_2bb7;

    #[test]
    fn quantize_rounds_to_the_nearest_count() {
        let delta = std::f64::consts::TAU / 4096.0;
        assert_eq!(quantize(0.4 * delta, delta), 0.0);
        assert_eq!(quantize(0.6 * delta, delta), delta);
        assert_eq!(quantize(-1.6 * delta, delta), -2.0 * delta);
        assert_eq!(quantize(0.123, 0.0), 0.123);
        // the error is at most half a count
        for i in 0..1000 {
            let x = -1.0 + i as f64 * 0.002_003;
            assert!((quantize(x, delta) - x).abs() <= 0.5 * delta + 1e-15);
        }
    }

    /// The noise has mean 0 and standard deviation 1, is the same for the same
    /// (seed, k, joint) and differs between joints, instants and seeds.
    #[test]
    fn the_noise_is_standard_normal_and_reproducible() {
        let n = 20_000u64;
        let (mut sum, mut sum_sq) = (0.0, 0.0);
        for k in 0..n {
            let z = standard_normal(7, k, 2);
            sum += z;
            sum_sq += z * z;
        }
        let mean = sum / n as f64;
        let sd = (sum_sq / n as f64 - mean * mean).sqrt();
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((sd - 1.0).abs() < 0.03, "sd {sd}");
        assert_eq!(standard_normal(7, 5, 1), standard_normal(7, 5, 1));
        assert_ne!(standard_normal(7, 5, 1), standard_normal(7, 5, 2));
        assert_ne!(standard_normal(7, 5, 1), standard_normal(7, 6, 1));
        assert_ne!(standard_normal(7, 5, 1), standard_normal(8, 5, 1));
        // the stream itself is fixed: a seed's run is the same from one version to the
        // next (SplitMix64 and Box-Muller as written; these values are theirs)
        assert_eq!(standard_normal(7, 5, 1).to_bits(), GOLDEN_7_5_1);
        assert_eq!(standard_normal(0, 0, 0).to_bits(), GOLDEN_0_0_0);
    }

    #[test]
    fn every_sensor_key_alone_needs_a_rate() {
        let d = SensorParams::default();
        let cases = [
            (
                SensorParams {
                    encoder_counts_per_rev: 10,
                    ..d
                },
                "sensors.encoder_counts_per_rev",
            ),
            (
                SensorParams {
                    noise_deg: 0.1,
                    ..d
                },
                "sensors.noise_deg",
            ),
            (
                SensorParams {
                    velocity: VelocityEstimate::Difference,
                    ..d
                },
                "sensors.velocity",
            ),
            (SensorParams { seed: 9, ..d }, "sensors.seed"),
        ];
        for (s, key) in cases {
            assert_eq!(s.first_set_key(), Some(key));
            let e = s.validate(0.0).unwrap_err();
            assert_eq!(
                (e.field(), e.other_field()),
                (key, Some("controller.rate_hz"))
            );
            assert!(s.validate(100.0).is_ok(), "{key}");
        }
        assert_eq!(d.first_set_key(), None);
        // the largest encoder is accepted, one count more is not
        let top = SensorParams {
            encoder_counts_per_rev: MAX_ENCODER_COUNTS,
            ..d
        };
        assert!(top.validate(100.0).is_ok());
        let over = SensorParams {
            encoder_counts_per_rev: MAX_ENCODER_COUNTS + 1,
            ..d
        };
        assert!(over.validate(100.0).is_err());
    }

    #[test]
    fn measure_adds_noise_then_rounds() {
        let exact = SensorParams::default();
        let q = [0.1, -0.2, 0.3, -0.4, 0.5];
        assert_eq!(exact.measure(&q, 3), q);
        let encoder = SensorParams {
            encoder_counts_per_rev: 1000,
            ..exact
        };
        let delta = encoder.resolution_rad();
        let m = encoder.measure(&q, 3);
        for j in 0..N {
            assert!((m[j] / delta - (m[j] / delta).round()).abs() < 1e-9);
            assert!((m[j] - q[j]).abs() <= 0.5 * delta + 1e-15);
        }
        let noisy = SensorParams {
            noise_deg: 1.0,
            seed: 11,
            ..encoder
        };
        let m = noisy.measure(&q, 3);
        for j in 0..N {
            let want = quantize(q[j] + 1f64.to_radians() * standard_normal(11, 3, j), delta);
            assert_eq!(m[j], want);
        }
    }

    #[test]
    fn filter_alpha_is_one_minus_the_decay_of_a_period() {
        let s = SensorParams {
            velocity: VelocityEstimate::Difference,
            velocity_cutoff_hz: 40.0,
            ..SensorParams::default()
        };
        let a = s.filter_alpha(0.004);
        assert!((a - (1.0 - (-2.0 * std::f64::consts::PI * 40.0 * 0.004f64).exp())).abs() < 1e-15);
        assert_eq!(SensorParams::default().filter_alpha(0.004), 1.0);
    }

    #[test]
    fn bad_sensors_are_refused_by_key() {
        let key = |s: SensorParams, rate: f64| s.validate(rate).unwrap_err().field().to_string();
        let d = SensorParams::default();
        assert!(d.validate(0.0).is_ok());
        let enc = SensorParams {
            encoder_counts_per_rev: 4096,
            ..d
        };
        assert_eq!(key(enc, 0.0), "sensors.encoder_counts_per_rev");
        assert!(enc.validate(1000.0).is_ok());
        let noise = SensorParams {
            noise_deg: f64::NAN,
            ..d
        };
        assert_eq!(key(noise, 1000.0), "sensors.noise_deg");
        let noise = SensorParams {
            noise_deg: -0.1,
            ..d
        };
        assert_eq!(key(noise, 1000.0), "sensors.noise_deg");
        let cutoff = SensorParams {
            velocity: VelocityEstimate::Difference,
            velocity_cutoff_hz: 600.0,
            ..d
        };
        let e = cutoff.validate(1000.0).unwrap_err();
        assert_eq!(e.field(), "sensors.velocity_cutoff_hz");
        assert_eq!(e.other_field(), Some("controller.rate_hz"));
        assert!(e.to_string().contains("Nyquist"), "{e}");
        assert!(
            SensorParams {
                velocity_cutoff_hz: 500.0,
                ..cutoff
            }
            .validate(1000.0)
            .is_ok()
        );
        let exact_filtered = SensorParams {
            velocity_cutoff_hz: 40.0,
            ..d
        };
        assert_eq!(
            exact_filtered
                .validate(1000.0)
                .unwrap_err()
                .other_field()
                .map(str::to_string),
            Some("sensors.velocity".to_string())
        );
        let counts = SensorParams {
            encoder_counts_per_rev: u32::MAX,
            ..d
        };
        assert_eq!(key(counts, 1000.0), "sensors.encoder_counts_per_rev");
    }
}
