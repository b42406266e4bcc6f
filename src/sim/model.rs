//! The five-link biped: parameters (Table II) and kinematics (eq. 2-4).
//!
//! Links, in the paper's numbering (1-based in the paper, 0-based in arrays here):
//! 1 stance shank, 2 stance thigh, 3 torso, 4 swing thigh, 5 swing shank.
//! θᵢ is the absolute angle of link i from the vertical. For the stance links and the
//! torso (1, 2, 3) the link points *up* along (sin θ, cos θ); for the swing links (4, 5)
//! it points *down* along (sin θ, −cos θ). Positive θ always moves the distal joint
//! forward (+x). The origin is the stance foot, y points up.
//!
//! COM distances dᵢ are measured as in eq. (2): from the lower end of each leg link
//! (the foot end of the stance shank, the knee end of each thigh, the tip end of the
//! swing shank) and from the hip for the torso.

use serde::{Deserialize, Serialize};

use super::error::{ParamError, Range};
use super::limits::{MAX_GRAVITY_MPS2, MAX_INERTIA_KGM2, MAX_LENGTH_M, MAX_MASS_KG};

/// Number of links and of generalized coordinates.
pub const N: usize = 5;

/// Joint names for the relative angles q0..q4 (index 0 = ankle).
pub const JOINT_NAMES: [&str; N] = [
    "ankle",
    "stance knee",
    "stance hip",
    "swing hip",
    "swing knee",
];

/// Link names for the absolute angles θ1..θ5 (index 0 = θ1).
pub const LINK_NAMES: [&str; N] = [
    "stance shank",
    "stance thigh",
    "torso",
    "swing thigh",
    "swing shank",
];

/// Physical parameters of one rigid link (Table II).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkParams {
    /// Mass mᵢ in kg.
    pub mass_kg: f64,
    /// Length Lᵢ in m.
    pub length_m: f64,
    /// Distance dᵢ of the centre of mass from the link's lower end (eq. 2), in m.
    pub com_m: f64,
    /// Moment of inertia Iᵢ about the centre of mass, in kg·m².
    pub inertia_kgm2: f64,
}

/// Model parameters, Table II by default. The legs are symmetric: link 1 = link 5
/// (shank), link 2 = link 4 (thigh), which is what lets the relabeling of eq. (13)
/// reuse the same equations of motion for every step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelParams {
    /// Shank, links 1 and 5 (default m = 3.02 kg, L = 0.37 m, d = 0.19 m, I = 0.28 kg·m²).
    pub shank: LinkParams,
    /// Thigh, links 2 and 4 (default m = 6.50 kg, L = 0.52 m, d = 0.26 m, I = 1.17 kg·m²).
    pub thigh: LinkParams,
    /// Torso, link 3 (default m = 44.07 kg, L = 0.75 m, d = 0.38 m, I = 16.53 kg·m²).
    pub torso: LinkParams,
    /// Gravitational acceleration g in m/s² (default 9.8).
    pub gravity_mps2: f64,
}

impl Default for ModelParams {
    fn default() -> Self {
        Self::paper_table2()
    }
}

impl ModelParams {
    /// Table II of the paper (a 65 kg person).
    pub fn paper_table2() -> Self {
        Self {
            shank: LinkParams {
                mass_kg: 3.02,
                length_m: 0.37,
                com_m: 0.19,
                inertia_kgm2: 0.28,
            },
            thigh: LinkParams {
                mass_kg: 6.50,
                length_m: 0.52,
                com_m: 0.26,
                inertia_kgm2: 1.17,
            },
            torso: LinkParams {
                mass_kg: 44.07,
                length_m: 0.75,
                com_m: 0.38,
                inertia_kgm2: 16.53,
            },
            gravity_mps2: 9.8,
        }
    }

    /// The five links in the paper's order 1..5.
    pub fn links(&self) -> [LinkParams; N] {
        [self.shank, self.thigh, self.torso, self.thigh, self.shank]
    }

    /// Checks every value and builds the read-only model.
    pub fn build(&self) -> Result<BipedModel, ParamError> {
        let g = self.gravity_mps2;
        Range::at_least(0.0).in_unit("m/s²").check(
            "model.gravity_mps2",
            g,
            "the paper uses 9.8",
        )?;
        ParamError::at_most(
            "model.gravity_mps2",
            g,
            MAX_GRAVITY_MPS2,
            "m/s²",
            "about 100 g; the paper uses 9.8",
        )?;
        for (name, link) in [
            ("shank", &self.shank),
            ("thigh", &self.thigh),
            ("torso", &self.torso),
        ] {
            let positive = [
                ("mass_kg", link.mass_kg, MAX_MASS_KG, "kg"),
                ("length_m", link.length_m, MAX_LENGTH_M, "m"),
                ("inertia_kgm2", link.inertia_kgm2, MAX_INERTIA_KGM2, "kg·m²"),
            ];
            for (field, value, max, unit) in positive {
                Range::above(0.0).in_unit(unit).check(
                    &format!("model.{name}.{field}"),
                    value,
                    "",
                )?;
                ParamError::at_most(
                    format!("model.{name}.{field}"),
                    value,
                    max,
                    unit,
                    "far beyond any person or exoskeleton",
                )?;
            }
            if !link.com_m.is_finite() || link.com_m < 0.0 || link.com_m > link.length_m {
                return Err(ParamError::inconsistent(
                    format!("model.{name}.com_m"),
                    format!("model.{name}.length_m"),
                    format!(
                        "the centre of mass must lie on the link: 0 <= com_m <= length_m = {} (got {})",
                        link.length_m, link.com_m
                    ),
                ));
            }
        }
        Ok(BipedModel::new(self.links(), g))
    }
}

/// Sign of the vertical component of link j's direction: +1 for links pointing up
/// (1, 2, 3), −1 for the swing links pointing down (4, 5).
pub const UP: [f64; N] = [1.0, 1.0, 1.0, -1.0, -1.0];

/// The validated, read-only model with the constants the dynamics need.
///
/// Every COM is a linear combination of the link direction vectors
/// eⱼ(θⱼ) = (sin θⱼ, sⱼ cos θⱼ) with sⱼ = [`UP`]ⱼ:  p_COMᵢ = Σⱼ cᵢⱼ eⱼ(θⱼ)  (eq. 2),
/// which is all the structure the dynamics use. Its fields are read anywhere but set
/// only here (`non_exhaustive`): a model is made by a validating build.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct BipedModel {
    /// The links 1..5 (paper order).
    pub links: [LinkParams; N],
    /// g in m/s².
    pub gravity_mps2: f64,
    /// cᵢⱼ of eq. (2): p_COMᵢ = Σⱼ cᵢⱼ eⱼ(θⱼ).
    pub com_coeff: [[f64; N]; N],
    /// Mⱼₖ = Σᵢ mᵢ cᵢⱼ cᵢₖ: the constant factor of Dⱼₖ (and Cⱼₖ).
    pub coupling: [[f64; N]; N],
    /// μⱼ = Σᵢ mᵢ cᵢⱼ: the constant factor of Gⱼ.
    pub gravity_moment: [f64; N],
}

impl BipedModel {
    /// Builds the constants from five links, once they are checked: a model is made
    /// only by [`ModelParams::build`] (and the plant's `PlantParams::build`), which
    /// validate what they are given.
    pub(crate) fn new(links: [LinkParams; N], gravity_mps2: f64) -> Self {
        let l = links.map(|k| k.length_m);
        let d = links.map(|k| k.com_m);
        let m = links.map(|k| k.mass_kg);
        // Rows: COM of link i; columns: direction of link j (eq. 2).
        let com_coeff = [
            [d[0], 0.0, 0.0, 0.0, 0.0],
            [l[0], d[1], 0.0, 0.0, 0.0],
            [l[0], l[1], d[2], 0.0, 0.0],
            [l[0], l[1], 0.0, l[3] - d[3], 0.0],
            [l[0], l[1], 0.0, l[3], l[4] - d[4]],
        ];
        let mut coupling = [[0.0; N]; N];
        let mut gravity_moment = [0.0; N];
        for j in 0..N {
            for i in 0..N {
                gravity_moment[j] += m[i] * com_coeff[i][j];
            }
            for k in 0..N {
                for i in 0..N {
                    coupling[j][k] += m[i] * com_coeff[i][j] * com_coeff[i][k];
                }
            }
        }
        Self {
            links,
            gravity_mps2,
            com_coeff,
            coupling,
            gravity_moment,
        }
    }

    /// Table II, validated.
    #[expect(
        clippy::expect_used,
        reason = "Table II's values are constants that validate (tested)"
    )]
    pub fn paper() -> Self {
        ModelParams::default()
            .build()
            .expect("Table II is a valid model")
    }

    /// Whether two models have the same links and gravity (everything else derives
    /// from them); cheaper than `==`.
    #[inline]
    pub fn same_as(&self, other: &BipedModel) -> bool {
        self.gravity_mps2 == other.gravity_mps2 && self.links == other.links
    }

    /// Total mass in kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.links.iter().map(|k| k.mass_kg).sum()
    }

    /// Centres of mass of the five links in the stance frame, eq. (2).
    // (θ) => p_COM1..5
    pub fn com_positions(&self, theta: &[f64; N]) -> [[f64; 2]; N] {
        let e = directions(theta);
        let mut p = [[0.0; 2]; N];
        for (i, pi) in p.iter_mut().enumerate() {
            for (j, ej) in e.iter().enumerate() {
                pi[0] += self.com_coeff[i][j] * ej[0];
                pi[1] += self.com_coeff[i][j] * ej[1];
            }
        }
        p
    }

    /// Joint positions in the stance frame (origin at the stance foot).
    // (θ) => stance knee, hip, head, swing knee, swing tip
    pub fn pose(&self, theta: &[f64; N]) -> Pose {
        self.pose_from_directions(&directions(theta))
    }

    /// [`Self::pose`] from sin θ and cos θ already computed.
    pub fn pose_from_trig(&self, sin: &[f64; N], cos: &[f64; N]) -> Pose {
        self.pose_from_directions(&std::array::from_fn(|j| [sin[j], UP[j] * cos[j]]))
    }

    fn pose_from_directions(&self, e: &[[f64; 2]; N]) -> Pose {
        pose_of_links(&self.links.map(|k| k.length_m), e)
    }

    /// Swing-leg tip, eq. (4).
    pub fn swing_tip(&self, theta: &[f64; N]) -> [f64; 2] {
        self.pose(theta).swing_tip
    }

    /// Whole-body centre of mass in the stance frame.
    pub fn center_of_mass(&self, theta: &[f64; N]) -> [f64; 2] {
        let p = self.com_positions(theta);
        let mut c = [0.0; 2];
        for (pi, link) in p.iter().zip(&self.links) {
            c[0] += link.mass_kg * pi[0];
            c[1] += link.mass_kg * pi[1];
        }
        let m = self.total_mass_kg();
        [c[0] / m, c[1] / m]
    }
}

/// The joint positions of links of lengths `l` (L₁..L₅) pointing along the unit
/// directions `e` (`[sin θⱼ, ±cos θⱼ]`, [`directions`]), from the stance foot at the
/// origin: eq. (2)'s chain of links, ends instead of centres of mass.
pub fn pose_of_links(l: &[f64; N], e: &[[f64; 2]; N]) -> Pose {
    let add = |a: [f64; 2], j: usize| [a[0] + l[j] * e[j][0], a[1] + l[j] * e[j][1]];
    let stance_knee = add([0.0, 0.0], 0);
    let hip = add(stance_knee, 1);
    let head = add(hip, 2);
    let swing_knee = add(hip, 3);
    let swing_tip = add(swing_knee, 4);
    Pose {
        stance_foot: [0.0, 0.0],
        stance_knee,
        hip,
        head,
        swing_knee,
        swing_tip,
    }
}

/// Joint positions of one posture, in metres in the stance frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Pose {
    /// Stance foot, the origin.
    pub stance_foot: [f64; 2],
    /// Stance knee.
    pub stance_knee: [f64; 2],
    /// Hip (both thighs and the torso meet here).
    pub hip: [f64; 2],
    /// Top of the torso.
    pub head: [f64; 2],
    /// Swing knee.
    pub swing_knee: [f64; 2],
    /// Swing-leg tip, eq. (4).
    pub swing_tip: [f64; 2],
}

/// Link directions eⱼ(θⱼ) = (sin θⱼ, sⱼ cos θⱼ).
pub fn directions(theta: &[f64; N]) -> [[f64; 2]; N] {
    std::array::from_fn(|j| [theta[j].sin(), UP[j] * theta[j].cos()])
}
