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

/// The `[ground]` table. Left out of a preset, every run is as before: each gait's own
/// heel strike.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GroundParams {
    /// What heel strike does; `None` (the key left out): the gait's own, `reset` for
    /// the paper's polynomial gait and `carry` for a measured one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub heel_strike: Option<HeelStrike>,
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
        };
        assert!(!impact.is_default());
        assert_eq!(impact.heel_strike_for(false), HeelStrike::Impact);
        assert_eq!(impact.heel_strike_for(true), HeelStrike::Impact);
        let back: GroundParams = toml::from_str("heel_strike = \"impact\"").unwrap();
        assert_eq!(back, impact);
        assert_eq!(HeelStrike::Carry.label(), "carry");
        assert!(toml::from_str::<GroundParams>("heel_strike = \"bounce\"").is_err());
    }
}
