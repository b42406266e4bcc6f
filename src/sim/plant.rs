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

/// Actuator limits. Defaults: none.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActuatorParams {
    /// Torque limit per joint q0..q4, N·m (default `inf`: none). The applied torque is
    /// clamped to ±limit; the CSV records the applied torque.
    pub torque_limit_nm: [f64; N],
}

impl Default for ActuatorParams {
    fn default() -> Self {
        Self {
            torque_limit_nm: [f64::INFINITY; N],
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
        Ok(())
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
