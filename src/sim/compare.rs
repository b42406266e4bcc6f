//! Several configurations run in lock step (side-by-side comparison), kept in memory:
//! for short runs. [`super::run::run_in_lock_step_streaming`] streams long ones.

use super::config::Config;
use super::error::ParamError;
use super::run::{MAX_RECORDED_SAMPLES, Recorder, RunOutput, run_in_lock_step_streaming};

/// Runs every configuration for its `simulation.steps`, in lock step, keeping every
/// sample (at most [`MAX_RECORDED_SAMPLES`] per run).
pub fn run_in_lock_step(configs: &[Config]) -> Result<Vec<RunOutput>, ParamError> {
    let valid = configs
        .iter()
        .map(Config::validated)
        .collect::<Result<Vec<_>, _>>()?;
    for v in &valid {
        let c = v.config();
        let n = (c.gait.step_period_s / c.simulation.dt_s).ceil() * c.simulation.steps as f64;
        if n > MAX_RECORDED_SAMPLES as f64 {
            return Err(ParamError::new(
                "simulation.steps",
                format!(
                    "about {n:.0} samples per run are too many to keep in memory (at most \
                     {MAX_RECORDED_SAMPLES}); stream the comparison instead"
                ),
            ));
        }
    }
    let mut recorders = vec![Recorder::default(); valid.len()];
    let ends = run_in_lock_step_streaming(&valid, &mut recorders).expect("recorders never fail");
    Ok(recorders
        .into_iter()
        .zip(ends)
        .map(|(r, e)| RunOutput {
            samples: r.samples,
            step_ends: r.step_ends,
            error: e.error,
            dt_s: e.dt_s,
        })
        .collect())
}
