//! Several configurations run in lock step (side-by-side comparison), kept in memory:
//! for short runs. [`super::run::run_in_lock_step_streaming`] streams long ones.

use super::config::Config;
use super::error::ParamError;
use super::run::{
    Recorder, RunOutput, check_recordable, recorded_samples, run_in_lock_step_streaming,
};

/// Runs every configuration for its `simulation.steps`, in lock step, keeping every
/// sample (at most [`super::run::MAX_RECORDED_SAMPLES`] per run, checked for every run
/// before any runs).
pub fn run_in_lock_step(configs: &[Config]) -> Result<Vec<RunOutput>, ParamError> {
    let valid = configs
        .iter()
        .map(Config::validated)
        .collect::<Result<Vec<_>, _>>()?;
    for v in &valid {
        check_recordable(recorded_samples(v), "stream the comparison instead")?;
    }
    let mut recorders = vec![Recorder::default(); valid.len()];
    #[expect(
        clippy::expect_used,
        reason = "a Recorder's on_sample never returns an error"
    )]
    let ends = run_in_lock_step_streaming(&valid, &mut recorders).expect("recorders never fail");
    Ok(recorders
        .into_iter()
        .zip(ends)
        .map(|(r, e)| RunOutput {
            samples: r.samples,
            step_ends: r.step_ends,
            impacts: r.impacts,
            ground_end: e.ground_end,
            error: e.error,
            dt_s: e.dt_s,
        })
        .collect())
}
