//! What the adaptive law learnt in a run: each estimate at the start and the end,
//! beside the plant's true value (the simulator knows the plant), for the fifteen
//! link parameters and for the first moments μⱼ, the constants of G.

use serde::Serialize;

use super::config::Config;
use super::error::ParamError;
use super::model::N;
use super::regressor::{self, NUM_PARAMS, base_parameters, physical_parameters};
use super::state::Sample;

/// One quantity: its estimate at the first and the last sample, and its true value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Estimate {
    /// The estimate at t = 0 (the controller model's value).
    pub initial: f64,
    /// The estimate at the last sample.
    pub r#final: f64,
    /// The plant's value.
    pub r#true: f64,
}

/// One of the fifteen link parameters, named as its CSV column (`phat_NAME`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParameterEstimate {
    /// `stance_shank_mass`, … ([`regressor::parameter_name`]).
    pub name: String,
    /// kg, kg·m or kg·m².
    pub unit: &'static str,
    /// Its estimate and true value.
    #[serde(flatten)]
    pub estimate: Estimate,
}

/// The adaptive section of a run's summary. Per-leg quantities name the legs' roles
/// at the last sample (at the first, for `initial`): the estimates swap with the legs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EstimateReport {
    /// The fifteen parameters (mass, first moment about the lower end, inertia about
    /// the lower end, of each link in θ order).
    pub parameters: Vec<ParameterEstimate>,
    /// μⱼ in kg·m, θ order (stance shank, stance thigh, torso, swing thigh, swing
    /// shank): the constants of G, which the pack changes.
    pub first_moments: [Estimate; N],
    /// Jⱼ* = Dⱼⱼ in kg·m², θ order.
    pub inertias: [Estimate; N],
}

/// The plant's parameters with the legs as they are in `sample` (leg A or B on the
/// ground: the per-leg errors follow the physical legs).
pub fn plant_parameters_at(
    config: &Config,
    sample: &Sample,
) -> Result<[f64; NUM_PARAMS], ParamError> {
    let plant = if sample.stance_leg == 1 {
        config.plant.relabeled()
    } else {
        config.plant
    };
    Ok(physical_parameters(&plant.build(&config.model)?))
}

impl EstimateReport {
    /// The report of a run of `config` from its first and last samples.
    pub fn new(config: &Config, first: &Sample, last: &Sample) -> Result<Self, ParamError> {
        let truth = plant_parameters_at(config, last)?;
        let lengths = config.model.links().map(|k| k.length_m);
        let parameters = (0..NUM_PARAMS)
            .map(|m| ParameterEstimate {
                name: regressor::parameter_name(m),
                unit: regressor::parameter_unit(m),
                estimate: Estimate {
                    initial: first.estimate[m],
                    r#final: last.estimate[m],
                    r#true: truth[m],
                },
            })
            .collect();
        let (b0, b1, bt) = (
            base_parameters(&lengths, &first.estimate),
            base_parameters(&lengths, &last.estimate),
            base_parameters(&lengths, &truth),
        );
        Ok(Self {
            parameters,
            first_moments: std::array::from_fn(|j| Estimate {
                initial: b0.first_moment[j],
                r#final: b1.first_moment[j],
                r#true: bt.first_moment[j],
            }),
            inertias: std::array::from_fn(|j| Estimate {
                initial: b0.inertia[j],
                r#final: b1.inertia[j],
                r#true: bt.inertia[j],
            }),
        })
    }
}
