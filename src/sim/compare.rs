//! Several configurations run in lock step (side-by-side comparison): one RK4 step of
//! each in turn, so that at any moment all are at the same simulated time.

use super::config::Config;
use super::error::ParamError;
use super::simulate::{RunOutput, Simulation};

/// Runs every configuration for its `simulation.steps`, in lock step.
pub fn run_in_lock_step(configs: &[Config]) -> Result<Vec<RunOutput>, ParamError> {
    let mut sims = configs
        .iter()
        .map(Simulation::new)
        .collect::<Result<Vec<_>, _>>()?;
    let mut outs: Vec<RunOutput> = sims
        .iter()
        .map(|s| RunOutput {
            samples: vec![s.sample()],
            step_ends: Vec::new(),
            error: None,
            dt_s: s.dt_s(),
        })
        .collect();
    loop {
        let mut active = false;
        for (sim, out) in sims.iter_mut().zip(outs.iter_mut()) {
            if out.error.is_some() || sim.finished() {
                continue;
            }
            active = true;
            match sim.advance() {
                Ok(()) => out.samples.push(sim.sample()),
                Err(e) => out.error = Some(e),
            }
        }
        if !active {
            break;
        }
    }
    for (sim, out) in sims.iter().zip(outs.iter_mut()) {
        out.step_ends = sim.step_ends().to_vec();
    }
    Ok(outs)
}
