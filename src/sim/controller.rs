//! Controllers of Section IV, in relative coordinates, all five joints actuated.
//!
//! Error convention: e = q − q_d (so ė = q̇ − q̇_d). The paper writes its CTC servo
//! law (eq. 32, 37) with E = q_d − q and plus signs; with e = q − q_d the same law reads
//! τ′ = q̈_d − K_d ė − K_p e. The SMC equations (42)-(44) already use e = q − q_d.
//!
//! A controller is one seam: a [`ControllerKind`], its gains in [`ControllerParams`]
//! (with their preset keys in [`ControllerKind::gains`]), and one file under
//! `controller/` whose `command` turns the error into a [`Command`]: `ctc.rs`,
//! `smc.rs` (sign and boundary layer), `adaptive.rs` (Slotine-Li, which also owns its
//! torque and its estimate law). [`ControllerParams::command`] is the one `match`
//! that picks the file.

use serde::{Deserialize, Deserializer, Serialize};

use super::error::{ParamError, Range};
use super::gait::Reference;
use super::model::N;
use super::regressor::NUM_PARAMS;

pub mod adaptive;
mod ctc;
mod smc;

/// Which control law drives the joints.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Computed torque control, eq. (34)-(40).
    #[default]
    Ctc,
    /// Sliding mode control with sign(s), eq. (42)-(45).
    SmcSign,
    /// Sliding mode control with a boundary layer, sat(s/φ), eq. (47)-(48).
    SmcBoundaryLayer,
    /// Adaptive control (Slotine and Li): τ = Y p̂ − K_D s, p̂̇ = −Γ Yᵀ s
    /// ([`adaptive`]), the paper's future work.
    Adaptive,
}

impl ControllerKind {
    /// All kinds, for menus.
    pub const ALL: [ControllerKind; 4] = [
        Self::Ctc,
        Self::SmcSign,
        Self::SmcBoundaryLayer,
        Self::Adaptive,
    ];

    /// Short label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Ctc => "CTC",
            Self::SmcSign => "SMC sign",
            Self::SmcBoundaryLayer => "SMC boundary layer",
            Self::Adaptive => "Adaptive (Slotine-Li)",
        }
    }

    /// The gains of [`ControllerParams`] this law reads, by their names in a preset
    /// file: K_p and K_d for CTC (eq. 34-37); λ and k for SMC with sign() (eq. 44-45);
    /// λ, k and φ with the boundary layer (eq. 48); Λ (`lambda`), K_D (`damping`), Γ
    /// (`adaptation_gain`) and the robust term's k (`robust_k`) and φ for the adaptive
    /// law. The others change nothing of its motion or torques (λ still gives the
    /// sliding surface that a CTC run plots).
    pub fn gains(self) -> &'static [&'static str] {
        match self {
            Self::Ctc => &["kp", "kd"],
            Self::SmcSign => &["lambda", "k"],
            Self::SmcBoundaryLayer => &["lambda", "k", "phi"],
            Self::Adaptive => &["lambda", "damping", "adaptation_gain", "robust_k", "phi"],
        }
    }
}

/// Controller parameters, per joint q0..q4. Defaults: the paper's Case 1 / Case 2.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerParams {
    /// Control law (default `ctc`).
    pub kind: ControllerKind,
    /// CTC proportional gains K_p in 1/s² (default 100, eq. 49; typical 10-1000).
    pub kp: [f64; N],
    /// CTC derivative gains K_d in 1/s (default 20, eq. 49; 2√K_p is critical damping).
    pub kd: [f64; N],
    /// SMC surface slope λ in 1/s (default 10), eq. (42).
    pub lambda: [f64; N],
    /// SMC switching gain k in N·m (default 20), eq. (45), (48).
    pub k: [f64; N],
    /// SMC boundary-layer thickness φ (default 1, units of s: rad/s), eq. (47)-(48).
    pub phi: [f64; N],
    /// Whether the ankle q0 is actuated (default true, as in the paper). When false,
    /// τ_q0 = 0 whatever the law asks for.
    pub ankle_actuated: bool,
    /// Adaptive law: K_D, the damping of s = ė + Λe, N·m·s/rad (default 60).
    pub damping: [f64; N],
    /// Adaptive law: the adaptation gain γ of each of the fifteen parameters
    /// ([`super::regressor`]), relative: Γᵢ = γᵢ p₀ᵢ² with p₀ the controller model's
    /// value, so that γ is the rate of the relative estimate p̂ᵢ/p₀ᵢ per unit of its
    /// torque's work on s (default 2). One number in a preset sets all fifteen.
    #[serde(deserialize_with = "one_or_many")]
    pub adaptation_gain: [f64; NUM_PARAMS],
    /// Adaptive law: the gain k of the optional robust term −k sat(s/φ) (eq. 48's
    /// boundary layer, φ from `phi`), N·m (default 0: off).
    pub robust_k: [f64; N],
    /// Adaptive law: the lower bound of each estimate, as a fraction of the controller
    /// model's value (default 0.2; 0 < ratio ≤ 1). An estimate at a bound is held there.
    pub estimate_min_ratio: f64,
    /// Adaptive law: the upper bound of each estimate, as a multiple of the model's
    /// value (default 5; 1 ≤ ratio ≤ 1000).
    pub estimate_max_ratio: f64,
    /// The controller's sample rate, Hz (default 0: continuous, the paper's
    /// idealization, the law evaluated at every integrator stage). With a rate the law
    /// runs on a clock ([`super::sampled`]): once per period T_s = 1 / rate_hz, a whole
    /// multiple of `simulation.dt_s`, its torque held between instants.
    #[serde(skip_serializing_if = "is_zero")]
    pub rate_hz: f64,
    /// The delay from a control instant to its torque, s (default 0): τ_k acts from
    /// t_k + delay until t_{k+1} + delay. A whole multiple of `simulation.dt_s`, at most
    /// 0.1 s; needs `rate_hz`.
    #[serde(skip_serializing_if = "is_zero")]
    pub delay_s: f64,
    /// Whether the controller's model includes the motors' reflected rotor inertia
    /// N² J_r (`actuators.rotor_inertia_kgm2`; default false: the model is Table II's
    /// alone). The adaptive law's regressor has no rotor term and ignores it.
    #[serde(skip_serializing_if = "is_false")]
    pub knows_rotor: bool,
}

/// Skips a default 0 when a configuration is written (so that files and summaries
/// without the sampled controller's keys stay as they were).
pub(crate) fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// Skips a default `false` when a configuration is written.
pub(crate) fn is_false(b: &bool) -> bool {
    !*b
}

/// The longest controller delay accepted, s.
pub const MAX_DELAY_S: f64 = 0.1;
/// The highest controller rate accepted, Hz (a period of 1 µs).
pub const MAX_RATE_HZ: f64 = 1e6;

/// `adaptation_gain = 2.0` or `adaptation_gain = [..15 values..]`.
fn one_or_many<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; NUM_PARAMS], D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum OneOrMany {
        One(f64),
        Many([f64; NUM_PARAMS]),
    }
    Ok(match OneOrMany::deserialize(d)? {
        OneOrMany::One(v) => [v; NUM_PARAMS],
        OneOrMany::Many(a) => a,
    })
}

impl Default for ControllerParams {
    fn default() -> Self {
        Self {
            kind: ControllerKind::Ctc,
            kp: [100.0; N],
            kd: [20.0; N],
            lambda: [10.0; N],
            k: [20.0; N],
            phi: [1.0; N],
            ankle_actuated: true,
            damping: [60.0; N],
            adaptation_gain: [2.0; NUM_PARAMS],
            robust_k: [0.0; N],
            estimate_min_ratio: 0.2,
            estimate_max_ratio: 5.0,
            rate_hz: 0.0,
            delay_s: 0.0,
            knows_rotor: false,
        }
    }
}

impl ControllerParams {
    /// Checks the gains.
    pub fn validate(&self) -> Result<(), ParamError> {
        let adaptive = self.kind == ControllerKind::Adaptive;
        let groups: [(&str, &[f64], bool); 8] = [
            ("kp", &self.kp, false),
            ("kd", &self.kd, false),
            // Λ of s = ė + Λe must be > 0 for the adaptive law (s = 0 must make e decay)
            ("lambda", &self.lambda, adaptive),
            ("k", &self.k, false),
            ("phi", &self.phi, true),
            ("damping", &self.damping, true),
            ("adaptation_gain", &self.adaptation_gain, true),
            ("robust_k", &self.robust_k, false),
        ];
        for (name, values, strictly_positive) in groups {
            for (i, &v) in values.iter().enumerate() {
                let range = if strictly_positive {
                    Range::above(0.0)
                } else {
                    Range::at_least(0.0)
                };
                range.check(&format!("controller.{name}[{i}]"), v, "")?;
                ParamError::at_most(
                    format!("controller.{name}[{i}]"),
                    v,
                    super::params::MAX_GAIN,
                    "",
                    "a larger gain only overflows the torques",
                )?;
            }
        }
        adaptive::validate_bounds(self.estimate_min_ratio, self.estimate_max_ratio)?;
        self.validate_clock()
    }

    /// Checks the rate and the delay on their own (their fit to dt is checked with
    /// the simulation's parameters, [`super::sampled::SampledSpec::new`]).
    fn validate_clock(&self) -> Result<(), ParamError> {
        Range::between(0.0, MAX_RATE_HZ).in_unit("Hz").check(
            "controller.rate_hz",
            self.rate_hz,
            "0 for the continuous controller",
        )?;
        Range::between(0.0, MAX_DELAY_S).in_unit("s").check(
            "controller.delay_s",
            self.delay_s,
            "",
        )?;
        if self.delay_s > 0.0 && self.rate_hz == 0.0 {
            return Err(ParamError::inconsistent(
                "controller.delay_s",
                "controller.rate_hz",
                "a delay needs a sampled controller: set controller.rate_hz (for example \
                 1000), or delay_s = 0",
            ));
        }
        Ok(())
    }

    /// The law's label with its clock: "SMC sign", or "SMC sign @ 250 Hz" on a
    /// clock (and "+ 4 ms" with a delay).
    pub fn label(&self) -> String {
        let law = self.kind.label();
        if !self.is_sampled() {
            return law.to_string();
        }
        if self.delay_s > 0.0 {
            format!("{law} @ {} Hz + {} ms", self.rate_hz, self.delay_s * 1000.0)
        } else {
            format!("{law} @ {} Hz", self.rate_hz)
        }
    }

    /// Whether the law runs on a clock (`rate_hz > 0`).
    pub fn is_sampled(&self) -> bool {
        self.rate_hz > 0.0
    }
}

/// sgn(x) of eq. (45) with sgn(0) = 0.
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// sat(x) of eq. (48): x for |x| ≤ 1, sgn(x) otherwise. The paper prints the
/// condition as |x| ≤ 0, a typo: with it sat would equal sgn everywhere.
pub fn sat(x: f64) -> f64 {
    x.clamp(-1.0, 1.0)
}

/// Tracking error e = q − q_d and its rate.
pub fn tracking_error(q: &[f64; N], q_dot: &[f64; N], r: &Reference) -> ([f64; N], [f64; N]) {
    (
        std::array::from_fn(|i| q[i] - r.q[i]),
        std::array::from_fn(|i| q_dot[i] - r.q_dot[i]),
    )
}

/// Sliding surface of eq. (42): s = ė + 2λe + λ²∫₀ᵗ e.
pub fn sliding_surface(
    lambda: &[f64; N],
    e: &[f64; N],
    e_dot: &[f64; N],
    e_int: &[f64; N],
) -> [f64; N] {
    std::array::from_fn(|i| e_dot[i] + 2.0 * lambda[i] * e[i] + lambda[i] * lambda[i] * e_int[i])
}

/// What a control law asks for before the model turns it into torques:
/// τ = D_q(q) · accel + C_q q̇ + G_q − switching.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Command {
    /// Commanded joint acceleration, rad/s².
    pub accel: [f64; N],
    /// Switching term k sgn(s) or k sat(s/φ), N·m (zero for CTC).
    pub switching: [f64; N],
    /// Sliding surface s (eq. 42).
    pub sliding_surface: [f64; N],
}

impl ControllerParams {
    /// The law's commanded acceleration and switching term.
    // (state, ref) => q̈_cmd, switching, s
    #[inline]
    pub fn command(
        &self,
        q: &[f64; N],
        q_dot: &[f64; N],
        e_int: &[f64; N],
        r: &Reference,
    ) -> Command {
        let (e, e_dot) = tracking_error(q, q_dot, r);
        match self.kind {
            ControllerKind::Ctc => ctc::command(self, &e, &e_dot, e_int, r),
            ControllerKind::SmcSign | ControllerKind::SmcBoundaryLayer => {
                smc::command(self, &e, &e_dot, e_int, r)
            }
            ControllerKind::Adaptive => adaptive::command(self, &e, &e_dot, r),
        }
    }

    /// With an unactuated ankle (τ_q0 = 0) the law cannot impose q̈₀: collocated
    /// partial feedback linearization keeps the commanded accelerations of the four
    /// actuated joints and replaces q̈₀ by what the passive ankle will do,
    /// q̈₀ = −(Σⱼ₌₁..₄ D_q,0j aⱼ + h₀) / D_q,00 with h = C_q q̇ + G_q (row 0 of eq. 7
    /// with τ₀ = 0). The inverse dynamics of the result then has τ₀ = 0 and the other
    /// joints track as designed, so the biped topples about its foot under gravity
    /// instead of being thrown by torques computed for an ankle it does not have.
    pub fn passive_ankle_accel(
        d_q: &nalgebra::Matrix5<f64>,
        h_q: &[f64; N],
        accel: &[f64; N],
    ) -> [f64; N] {
        let mut a = *accel;
        let coupled: f64 = (1..N).map(|j| d_q[(0, j)] * accel[j]).sum();
        a[0] = -(coupled + h_q[0]) / d_q[(0, 0)];
        a
    }

    /// τ = inverse dynamics of the command − switching, with τ_q0 = 0 for an
    /// unactuated ankle.
    #[inline]
    pub fn finish(&self, inverse_dynamics: &[f64; N], cmd: &Command) -> [f64; N] {
        let mut tau: [f64; N] = std::array::from_fn(|i| inverse_dynamics[i] - cmd.switching[i]);
        if !self.ankle_actuated {
            tau[0] = 0.0;
        }
        tau
    }
}
