//! Closed-loop walking: the controllers' laws, the disturbance, multi-step walking. The
//! tests are in submodules: tracking, steps and their records, changes during a run,
//! and the fast closed loop against the textbook one.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use approx::assert_relative_eq;

use gaitlab_sim::{self as sim, Config, N, SimError, coords};

mod changes_during_a_run;
mod fast_path;
mod steps;
mod tracking;

fn preset(name: &str) -> Config {
    Config::preset(name).unwrap()
}
