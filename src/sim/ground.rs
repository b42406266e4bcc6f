//! The ground under the biped (issue 32): what heel strike does to the joint rates.
//! The paper pins the stance foot and lets heel strike pass without an impact
//! (Section III); [`HeelStrike::Impact`] adds the rigid impact of [`super::impact`].

use serde::{Deserialize, Serialize};

/// What heel strike does to the joint rates, before the legs are relabeled (eq. 13).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum HeelStrike {
    /// q̇ = 0 for the next step: the paper's gait, whose rates are zero at both ends
    /// of a step.
    Reset,
    /// q̇ relabeled as q is (eq. 13 on q̇): a measured gait's, whose rates at heel
    /// strike are not zero; no impact.
    Carry,
    /// A rigid, plastic, non-slipping impact of the swing tip (the extended model's
    /// map, [`super::impact::impact_map`]), then eq. (13) on q̇⁺; the run stops where
    /// the old stance foot would not leave the ground.
    Impact,
}

impl HeelStrike {
    /// The name a preset file gives it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Reset => "reset",
            Self::Carry => "carry",
            Self::Impact => "impact",
        }
    }
}

/// What holds the stance foot.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Contact {
    /// Pinned to the ground, whatever it takes: the paper's.
    #[default]
    Pinned,
    /// A sole on the ground (`feasibility.heel_m`, `toe_m`, `friction_coefficient`):
    /// the ankle torque limited to what keeps the centre of pressure under it
    /// ([`super::foot`]); the run ends when the biped falls, the foot lifts or slips.
    Foot,
}

impl Contact {
    /// Whether it is the paper's pinned foot (then a written preset leaves it out).
    pub fn is_pinned(&self) -> bool {
        *self == Self::Pinned
    }

    /// The name a preset file gives it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Pinned => "pinned",
            Self::Foot => "foot",
        }
    }
}

/// What the ground could not give first, in a run with a foot that ended on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FallCause {
    /// The ankle was held at the toe's edge first: the biped tipped forward.
    TipToe,
    /// The ankle was held at the heel's edge first: the biped tipped back.
    TipHeel,
    /// The foot needed more friction than μ.
    Slip,
    /// The ground would have had to pull: the foot lifted.
    Lift,
}

/// How the ground ended a run with a foot (`ground.contact = "foot"`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GroundEnd {
    /// When, s.
    pub t_s: f64,
    /// Whether the hip fell below half the leg's length or the torso past 60° from
    /// upright; false where the foot slipped or lifted before.
    pub fell: bool,
    /// What the ground could not give first (`None`: it gave everything, and the
    /// biped fell all the same).
    pub cause: Option<FallCause>,
}

impl std::fmt::Display for GroundEnd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the biped fell at t = {:.4} s", self.t_s)?;
        match self.cause {
            Some(FallCause::TipToe) => {
                f.write_str(": the sole could not give the ankle torque, at its toe")
            }
            Some(FallCause::TipHeel) => {
                f.write_str(": the sole could not give the ankle torque, at its heel")
            }
            Some(FallCause::Slip) => f.write_str(": the ground could not give the friction"),
            Some(FallCause::Lift) => {
                f.write_str(": the ground would have had to pull (the foot lifted)")
            }
            None => Ok(()),
        }
    }
}

/// The `[ground]` table. Left out of a preset, every run is as before: each gait's own
/// heel strike.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GroundParams {
    /// What heel strike does; `None` (the key left out): the gait's own, `reset` for
    /// the paper's polynomial gait and `carry` for a measured one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub heel_strike: Option<HeelStrike>,
    /// What holds the stance foot: pinned (the paper's, the default) or a foot.
    #[serde(skip_serializing_if = "Contact::is_pinned")]
    pub contact: Contact,
}

/// The shortest sole a foot on the ground takes, m (heel to toe).
pub const MIN_SOLE_M: f64 = 0.01;

/// How far under the ground the swing tip may start, m, with a foot on the ground.
pub const MAX_START_BELOW_M: f64 = 0.001;

impl GroundParams {
    /// With a foot (`contact = "foot"`): refuses a sole shorter than [`MIN_SOLE_M`]
    /// (`feasibility.heel_m` + `toe_m`), and a gait whose swing tip starts
    /// (`swing_tip_start_m`, its height at t = 0) more than [`MAX_START_BELOW_M`] under
    /// the ground. The pinned foot takes anything.
    pub fn validate(
        &self,
        sole: &super::feasibility::FeasibilityParams,
        swing_tip_start_m: f64,
    ) -> Result<(), super::error::ParamError> {
        use super::error::ParamError;
        if self.contact != Contact::Foot {
            return Ok(());
        }
        let length = sole.heel_m + sole.toe_m;
        if length.is_nan() || length < MIN_SOLE_M {
            return Err(ParamError::inconsistent(
                "feasibility.toe_m",
                "ground.contact",
                format!(
                    "a foot on the ground needs a sole of at least {} cm, heel to toe (heel_m + toe_m = {length} m); \
                     lengthen it or set ground.contact = \"pinned\"",
                    MIN_SOLE_M * 100.0
                ),
            ));
        }
        if swing_tip_start_m.is_nan() || swing_tip_start_m < -MAX_START_BELOW_M {
            return Err(ParamError::inconsistent(
                "gait",
                "ground.contact",
                format!(
                    "with a foot on the ground the gait's swing foot must start on or above it, but it starts \
                     {:.1} mm under it; lift the gait's swing path or set ground.contact = \"pinned\"",
                    -swing_tip_start_m * 1000.0
                ),
            ));
        }
        Ok(())
    }

    /// Whether it is the default (the key left out): then a written preset leaves the
    /// table out.
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }

    /// The heel strike of a gait that carries its rates across the switch or not.
    pub fn heel_strike_for(&self, gait_keeps_rates: bool) -> HeelStrike {
        self.heel_strike.unwrap_or(if gait_keeps_rates {
            HeelStrike::Carry
        } else {
            HeelStrike::Reset
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_foot_refuses_a_short_sole_and_a_gait_that_starts_underground() {
        use crate::feasibility::FeasibilityParams;
        let pinned = GroundParams::default();
        let short = FeasibilityParams {
            heel_m: 0.002,
            toe_m: 0.005,
            ..FeasibilityParams::default()
        };
        assert!(
            pinned.validate(&short, -0.5).is_ok(),
            "the pinned foot takes anything"
        );
        let foot = GroundParams {
            contact: Contact::Foot,
            ..GroundParams::default()
        };
        let e = foot.validate(&short, 0.0).unwrap_err().to_string();
        assert!(e.contains("feasibility.toe_m") && e.contains("1 cm"), "{e}");
        let sole = FeasibilityParams::default();
        assert!(foot.validate(&sole, 0.0).is_ok());
        assert!(foot.validate(&sole, -0.000_9).is_ok());
        let e = foot.validate(&sole, -0.002).unwrap_err().to_string();
        assert!(e.contains("2.0 mm under"), "{e}");
        assert!(foot.validate(&sole, f64::NAN).is_err());
        let edge = FeasibilityParams {
            heel_m: 0.004,
            toe_m: 0.006,
            ..FeasibilityParams::default()
        };
        assert!(foot.validate(&edge, 0.0).is_ok(), "1 cm is enough");
    }

    #[test]
    fn each_gait_keeps_its_own_heel_strike_unless_told() {
        let g = GroundParams::default();
        assert!(g.is_default());
        assert_eq!(g.heel_strike_for(false), HeelStrike::Reset);
        assert_eq!(g.heel_strike_for(true), HeelStrike::Carry);
        let impact = GroundParams {
            heel_strike: Some(HeelStrike::Impact),
            ..GroundParams::default()
        };
        assert!(!impact.is_default());
        assert_eq!(impact.heel_strike_for(false), HeelStrike::Impact);
        assert_eq!(impact.heel_strike_for(true), HeelStrike::Impact);
        let back: GroundParams = toml::from_str("heel_strike = \"impact\"").unwrap();
        assert_eq!(back, impact);
        assert_eq!(HeelStrike::Carry.label(), "carry");
        assert!(toml::from_str::<GroundParams>("heel_strike = \"bounce\"").is_err());
        let foot: GroundParams = toml::from_str("contact = \"foot\"").unwrap();
        assert_eq!(foot.contact, Contact::Foot);
        assert!(!foot.is_default());
        assert!(Contact::Pinned.is_pinned() && !Contact::Foot.is_pinned());
        assert_eq!(Contact::Foot.label(), "foot");
        let end = GroundEnd {
            t_s: 0.25,
            fell: false,
            cause: Some(FallCause::Slip),
        };
        assert_eq!(
            end.to_string(),
            "the biped fell at t = 0.2500 s: the ground could not give the friction"
        );
        assert_eq!(toml::to_string(&foot).unwrap().trim(), "contact = \"foot\"");
    }
}
