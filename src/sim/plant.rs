//! The plant is not the model: what the real biped carries and suffers that the
//! controller's model (Table II) does not know — a torso payload, per-link mass and
//! inertia errors, joint friction — and the actuators' torque limits.

use serde::{Deserialize, Serialize};

use super::controller::sign;
use super::error::{ParamError, Range};
use super::model::{BipedModel, ModelParams, N};

/// Plant mismatch. Defaults: none (the plant is the model).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlantParams {
    /// Payload on the torso (a pack), kg (default 0). A point mass on the torso axis.
    pub payload_kg: f64,
    /// Height of the payload along the torso above the hip, m (default 0.38, the
    /// torso's COM); 0 to the torso length.
    pub payload_height_m: f64,
    /// Mass error of links 1..5 in percent: the plant's mᵢ = model mᵢ (1 + pct/100)
    /// (default 0; −90 to 500).
    pub mass_error_pct: [f64; N],
    /// Inertia error of links 1..5 in percent, like `mass_error_pct`.
    pub inertia_error_pct: [f64; N],
    /// Viscous friction per joint q0..q4, N·m·s/rad (default 0): τ = −b q̇.
    pub viscous_friction_nms: [f64; N],
    /// Coulomb friction per joint q0..q4, N·m (default 0): τ = −c sgn(q̇).
    pub coulomb_friction_nm: [f64; N],
}

impl Default for PlantParams {
    fn default() -> Self {
        Self {
            payload_kg: 0.0,
            payload_height_m: 0.38,
            mass_error_pct: [0.0; N],
            inertia_error_pct: [0.0; N],
            viscous_friction_nms: [0.0; N],
            coulomb_friction_nm: [0.0; N],
        }
    }
}

/// Percent range accepted for mass and inertia errors.
pub const ERROR_PCT_RANGE: (f64, f64) = (-90.0, 500.0);

impl PlantParams {
    /// Whether the plant equals the model.
    pub fn is_nominal(&self) -> bool {
        self.payload_kg == 0.0
            && self.mass_error_pct == [0.0; N]
            && self.inertia_error_pct == [0.0; N]
    }

    /// Checks the values against the model.
    pub fn validate(&self, model: &ModelParams) -> Result<(), ParamError> {
        Range::at_least(0.0)
            .in_unit("kg")
            .check("plant.payload_kg", self.payload_kg, "")?;
        ParamError::at_most(
            "plant.payload_kg",
            self.payload_kg,
            super::params::MAX_MASS_KG,
            "kg",
            "far beyond any pack",
        )?;
        let torso = model.torso.length_m;
        if !self.payload_height_m.is_finite()
            || self.payload_height_m < 0.0
            || self.payload_height_m > torso
        {
            return Err(ParamError::inconsistent(
                "plant.payload_height_m",
                "model.torso.length_m",
                format!(
                    "must lie on the torso, 0 to {torso} m above the hip (got {})",
                    self.payload_height_m
                ),
            ));
        }
        let (lo, hi) = ERROR_PCT_RANGE;
        for (name, v) in [
            ("mass_error_pct", &self.mass_error_pct),
            ("inertia_error_pct", &self.inertia_error_pct),
        ] {
            for (i, &p) in v.iter().enumerate() {
                Range::between(lo, hi)
                    .in_unit("%")
                    .check(&format!("plant.{name}[{i}]"), p, "")?;
            }
        }
        for (name, v) in [
            ("viscous_friction_nms", &self.viscous_friction_nms),
            ("coulomb_friction_nm", &self.coulomb_friction_nm),
        ] {
            for (i, &f) in v.iter().enumerate() {
                Range::at_least(0.0).check(&format!("plant.{name}[{i}]"), f, "")?;
                ParamError::at_most(
                    format!("plant.{name}[{i}]"),
                    f,
                    super::params::MAX_FRICTION,
                    "(N·m·s/rad or N·m)",
                    "far beyond any joint's friction",
                )?;
            }
        }
        Ok(())
    }

    /// The plant: the model's links with the errors applied and the payload lumped
    /// into the torso (combined COM; parallel-axis inertia, the payload a point mass).
    pub fn build(&self, model: &ModelParams) -> Result<BipedModel, ParamError> {
        self.validate(model)?;
        let mut links = model.links();
        for (i, link) in links.iter_mut().enumerate() {
            link.mass_kg *= 1.0 + self.mass_error_pct[i] / 100.0;
            link.inertia_kgm2 *= 1.0 + self.inertia_error_pct[i] / 100.0;
        }
        if self.payload_kg > 0.0 {
            let t = &mut links[2];
            let (m, d, p, h) = (t.mass_kg, t.com_m, self.payload_kg, self.payload_height_m);
            let com = (m * d + p * h) / (m + p);
            t.inertia_kgm2 += m * (d - com).powi(2) + p * (h - com).powi(2);
            t.mass_kg = m + p;
            t.com_m = com;
        }
        Ok(BipedModel::new(links, model.gravity_mps2))
    }

    /// Joint friction torques at rates `q_dot`: −b q̇ − c sgn(q̇).
    // (q̇) => τ_friction
    pub fn friction(&self, q_dot: &[f64; N]) -> [f64; N] {
        std::array::from_fn(|i| {
            -self.viscous_friction_nms[i] * q_dot[i] - self.coulomb_friction_nm[i] * sign(q_dot[i])
        })
    }

    /// The per-joint parameters after the legs swap roles (eq. 13): the stance knee
    /// and hip become the swing ones and back; the ankle stays the stance ankle.
    pub fn relabeled(&self) -> Self {
        let swap = |a: [f64; N]| [a[0], a[4], a[3], a[2], a[1]];
        let swap_links = |a: [f64; N]| [a[4], a[3], a[2], a[1], a[0]];
        Self {
            mass_error_pct: swap_links(self.mass_error_pct),
            inertia_error_pct: swap_links(self.inertia_error_pct),
            viscous_friction_nms: swap(self.viscous_friction_nms),
            coulomb_friction_nm: swap(self.coulomb_friction_nm),
            ..*self
        }
    }
}

/// The actuators: their torque limits, and for a sampled controller
/// ([`super::sampled`]) their bandwidth, and a motor envelope for sizing. Defaults:
/// no limit, instantaneous, no rotor, no envelope.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActuatorParams {
    /// Torque limit per joint q0..q4, N·m (default `inf`: none). The applied torque is
    /// clamped to ±limit; the CSV records the applied torque.
    pub torque_limit_nm: [f64; N],
    /// Torque bandwidth f_a of every joint's actuator, Hz (default 0: instantaneous).
    /// A first-order lag τ̇_a = 2π f_a (τ_in − τ_a), τ_a(0) = τ_in(0), τ_in the held
    /// command after the torque limit, integrated with the state by the same RK4 step.
    /// Needs a sampled controller (`controller.rate_hz`).
    #[serde(skip_serializing_if = "super::controller::is_zero")]
    pub bandwidth_hz: f64,
    /// Gear ratio N per joint (default 1): the rotor's inertia is reflected as N² J_r.
    #[serde(skip_serializing_if = "all_one")]
    pub gear_ratio: [f64; N],
    /// Rotor inertia J_r of each joint's motor, kg·m² (default 0). The reflected
    /// N² J_r adds to the joint's diagonal of D_q in the plant (the controller's model
    /// knows it only with `controller.knows_rotor`).
    #[serde(skip_serializing_if = "all_zero")]
    pub rotor_inertia_kgm2: [f64; N],
    /// The motor envelope: the highest joint speed of each joint's drive, rad/s at
    /// the joint (default inf). Checks only: the summary counts the samples beyond it.
    #[serde(skip_serializing_if = "all_infinite")]
    pub max_speed_radps: [f64; N],
    /// The motor envelope: the continuous (thermal) torque of each joint's drive, N·m
    /// at the joint (default inf). Checks only, like `max_speed_radps`.
    #[serde(skip_serializing_if = "all_infinite")]
    pub continuous_torque_nm: [f64; N],
}

fn all_one(a: &[f64; N]) -> bool {
    a.iter().all(|&v| v == 1.0)
}

fn all_zero(a: &[f64; N]) -> bool {
    a.iter().all(|&v| v == 0.0)
}

fn all_infinite(a: &[f64; N]) -> bool {
    a.iter().all(|&v| v == f64::INFINITY)
}

/// The highest actuator bandwidth accepted, Hz.
pub const MAX_BANDWIDTH_HZ: f64 = 1e5;
/// The highest gear ratio accepted.
pub const MAX_GEAR_RATIO: f64 = 1e4;

impl Default for ActuatorParams {
    fn default() -> Self {
        Self {
            torque_limit_nm: [f64::INFINITY; N],
            bandwidth_hz: 0.0,
            gear_ratio: [1.0; N],
            rotor_inertia_kgm2: [0.0; N],
            max_speed_radps: [f64::INFINITY; N],
            continuous_torque_nm: [f64::INFINITY; N],
        }
    }
}

impl ActuatorParams {
    /// Checks the limits.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (i, &l) in self.torque_limit_nm.iter().enumerate() {
            // inf is no limit
            if l != f64::INFINITY {
                Range::at_least(0.0).in_unit("N·m").check(
                    &format!("actuators.torque_limit_nm[{i}]"),
                    l,
                    "or inf for no limit",
                )?;
            }
        }
        Range::between(0.0, MAX_BANDWIDTH_HZ).in_unit("Hz").check(
            "actuators.bandwidth_hz",
            self.bandwidth_hz,
            "0 for an instantaneous actuator",
        )?;
        for i in 0..N {
            Range::new(super::error::Bounds::AboveAtMost(0.0, MAX_GEAR_RATIO)).check(
                &format!("actuators.gear_ratio[{i}]"),
                self.gear_ratio[i],
                "",
            )?;
            Range::between(0.0, super::params::MAX_INERTIA_KGM2)
                .in_unit("kg·m²")
                .check(
                    &format!("actuators.rotor_inertia_kgm2[{i}]"),
                    self.rotor_inertia_kgm2[i],
                    "",
                )?;
            for (name, v, unit) in [
                ("max_speed_radps", self.max_speed_radps[i], "rad/s"),
                ("continuous_torque_nm", self.continuous_torque_nm[i], "N·m"),
            ] {
                if v != f64::INFINITY {
                    Range::above(0.0).in_unit(unit).check(
                        &format!("actuators.{name}[{i}]"),
                        v,
                        "or inf for no envelope",
                    )?;
                }
            }
        }
        Ok(())
    }

    /// The reflected rotor inertia N² J_r of each joint, kg·m².
    pub fn reflected_inertia_kgm2(&self) -> [f64; N] {
        std::array::from_fn(|i| self.gear_ratio[i].powi(2) * self.rotor_inertia_kgm2[i])
    }

    /// The rotors' inertia in absolute coordinates: ½ q̇ᵀ J q̇ with J = diag(N² J_r)
    /// and q̇ = T_qθ θ̇ (eq. 8) is ½ θ̇ᵀ (T_qθᵀ J T_qθ) θ̇, a constant matrix added to
    /// D(θ) (so the rotors add nothing to C or G). None without a rotor.
    pub fn rotor_mass_matrix(&self) -> Option<nalgebra::Matrix5<f64>> {
        let j = self.reflected_inertia_kgm2();
        if j.iter().all(|&v| v == 0.0) {
            return None;
        }
        let t = super::coords::t_q_theta();
        let diag = nalgebra::Matrix5::from_diagonal(&nalgebra::Vector5::from(j));
        Some(t.transpose() * diag * t)
    }

    /// Whether a joint's sample is beyond the motor envelope: |q̇| above its speed or
    /// |τ| above its continuous torque.
    pub fn outside_envelope(&self, joint: usize, tau_nm: f64, q_dot_radps: f64) -> bool {
        tau_nm.abs() > self.continuous_torque_nm[joint]
            || q_dot_radps.abs() > self.max_speed_radps[joint]
    }

    /// Clamps commanded torques; returns which joints saturated.
    #[inline]
    pub fn apply(&self, tau: &mut [f64; N]) -> [bool; N] {
        std::array::from_fn(|i| {
            let l = self.torque_limit_nm[i];
            if tau[i] > l {
                tau[i] = l;
                true
            } else if tau[i] < -l {
                tau[i] = -l;
                true
            } else {
                false
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rotors' matrix in θ is diag(N² J_r) in q: T_θqᵀ M T_θq = J.
    #[test]
    fn the_rotor_matrix_is_the_reflected_inertia_on_the_joint_diagonal() {
        let a = ActuatorParams {
            gear_ratio: [100.0, 80.0, 50.0, 50.0, 80.0],
            rotor_inertia_kgm2: [1e-5, 2e-5, 3e-5, 4e-5, 5e-5],
            ..ActuatorParams::default()
        };
        let m = a.rotor_mass_matrix().unwrap();
        let ti = super::super::coords::t_theta_q();
        let jq = ti.transpose() * m * ti;
        let want = a.reflected_inertia_kgm2();
        for r in 0..N {
            for c in 0..N {
                let w = if r == c { want[r] } else { 0.0 };
                assert!((jq[(r, c)] - w).abs() < 1e-15, "({r},{c}) {}", jq[(r, c)]);
            }
        }
        assert!((want[0] - 0.1).abs() < 1e-15);
        assert!(ActuatorParams::default().rotor_mass_matrix().is_none());
    }

    #[test]
    fn bad_actuators_are_refused_by_key() {
        let key = |a: ActuatorParams| a.validate().unwrap_err().field().to_string();
        let d = ActuatorParams::default();
        assert!(d.validate().is_ok());
        let mut a = d;
        a.bandwidth_hz = -1.0;
        assert_eq!(key(a), "actuators.bandwidth_hz");
        a.bandwidth_hz = f64::INFINITY;
        assert_eq!(key(a), "actuators.bandwidth_hz");
        let mut a = d;
        a.gear_ratio[2] = 0.0;
        assert_eq!(key(a), "actuators.gear_ratio[2]");
        let mut a = d;
        a.rotor_inertia_kgm2[4] = f64::NAN;
        assert_eq!(key(a), "actuators.rotor_inertia_kgm2[4]");
        let mut a = d;
        a.max_speed_radps[1] = 0.0;
        assert_eq!(key(a), "actuators.max_speed_radps[1]");
        let mut a = d;
        a.continuous_torque_nm[3] = -5.0;
        assert_eq!(key(a), "actuators.continuous_torque_nm[3]");
        assert!(!d.outside_envelope(0, 1e9, 1e9), "no envelope by default");
        let mut a = d;
        a.max_speed_radps = [2.0; N];
        a.continuous_torque_nm = [50.0; N];
        assert!(!a.outside_envelope(1, 49.0, -1.9));
        assert!(a.outside_envelope(1, -51.0, 0.0));
        assert!(a.outside_envelope(1, 0.0, 2.1));
    }
}
