//! Controllers of Section IV, in relative coordinates, all five joints actuated.
//!
//! Error convention: e = q − q_d (so ė = q̇ − q̇_d). The paper writes its CTC servo
//! law (eq. 32, 37) with E = q_d − q and plus signs; with e = q − q_d the same law reads
//! τ′ = q̈_d − K_d ė − K_p e. The SMC equations (42)-(44) already use e = q − q_d.

use serde::{Deserialize, Serialize};

use super::error::ParamError;
use super::gait::Reference;
use super::model::N;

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
}

impl ControllerKind {
    /// All kinds, for menus.
    pub const ALL: [ControllerKind; 3] = [Self::Ctc, Self::SmcSign, Self::SmcBoundaryLayer];

    /// Short label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Ctc => "CTC",
            Self::SmcSign => "SMC sign",
            Self::SmcBoundaryLayer => "SMC boundary layer",
        }
    }

    /// The gains of [`ControllerParams`] this law reads, by their names in a preset
    /// file: K_p and K_d for CTC (eq. 34-37); λ and k for SMC with sign() (eq. 44-45);
    /// λ, k and φ with the boundary layer (eq. 48). The others change nothing of its
    /// motion or torques (λ still gives the sliding surface that a CTC run plots).
    pub fn gains(self) -> &'static [&'static str] {
        match self {
            Self::Ctc => &["kp", "kd"],
            Self::SmcSign => &["lambda", "k"],
            Self::SmcBoundaryLayer => &["lambda", "k", "phi"],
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
        }
    }
}

impl ControllerParams {
    /// Checks the gains.
    pub fn validate(&self) -> Result<(), ParamError> {
        let groups: [(&str, &[f64; N], bool); 5] = [
            ("kp", &self.kp, false),
            ("kd", &self.kd, false),
            ("lambda", &self.lambda, false),
            ("k", &self.k, false),
            ("phi", &self.phi, true),
        ];
        for (name, values, strictly_positive) in groups {
            for (i, &v) in values.iter().enumerate() {
                let ok = v.is_finite() && if strictly_positive { v > 0.0 } else { v >= 0.0 };
                if !ok {
                    let bound = if strictly_positive { "> 0" } else { ">= 0" };
                    return Err(ParamError::new(
                        format!("controller.{name}[{i}]"),
                        format!("must be a finite number {bound} (got {v})"),
                    ));
                }
                ParamError::at_most(
                    format!("controller.{name}[{i}]"),
                    v,
                    super::params::MAX_GAIN,
                    "(in its units)",
                    "a larger gain only overflows the torques",
                )?;
            }
        }
        Ok(())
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
        let s = sliding_surface(&self.lambda, &e, &e_dot, e_int);
        match self.kind {
            // eq. (34)-(37): τ = D_q (q̈_d − K_d ė − K_p e) + C_q q̇ + G_q
            ControllerKind::Ctc => Command {
                accel: std::array::from_fn(|i| {
                    r.q_ddot[i] - self.kd[i] * e_dot[i] - self.kp[i] * e[i]
                }),
                switching: [0.0; N],
                sliding_surface: s,
            },
            // eq. (44)-(45): τ = D_q (q̈_d − 2λė − λ²e) + C_q q̇ + G_q − k sgn(s)
            // eq. (48):      τ = D_q (q̈_d − 2λė − λ²e) + C_q q̇ + G_q − k sat(s/φ)
            ControllerKind::SmcSign | ControllerKind::SmcBoundaryLayer => Command {
                accel: std::array::from_fn(|i| {
                    let l = self.lambda[i];
                    r.q_ddot[i] - 2.0 * l * e_dot[i] - l * l * e[i]
                }),
                switching: std::array::from_fn(|i| {
                    let u = if self.kind == ControllerKind::SmcSign {
                        sign(s[i])
                    } else {
                        sat(s[i] / self.phi[i])
                    };
                    self.k[i] * u
                }),
                sliding_surface: s,
            },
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
