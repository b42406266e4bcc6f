//! The controller on a clock (`controller.rate_hz`, [`gaitlab_sim::sampled`]): the
//! zero-order hold and its delay, the sensors, the actuators' lag, the rotors, the
//! relabeling, and what is refused.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

mod hardware;
mod independent;

use gaitlab_sim::{Config, Simulation};

/// A preset with its steps, validated.
pub fn preset(name: &str, steps: usize) -> Config {
    let mut c = Config::preset(name).unwrap();
    c.simulation.steps = steps;
    c
}

/// Every state q after every integrator step (the initial one first), and the
/// samples' hardware records.
pub fn trajectory(config: &Config) -> Vec<[f64; 5]> {
    let mut sim = Simulation::new(&config.validated().unwrap());
    let mut qs = vec![sim.state().q];
    while !sim.finished() {
        sim.advance().unwrap();
        qs.push(sim.state().q);
    }
    qs
}
