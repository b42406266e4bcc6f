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

impl GroundParams {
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
