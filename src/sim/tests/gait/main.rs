//! The reference gait of Section III against its own constraints. The tests are in
//! submodules: the polynomials, the inverse kinematics, the desired trajectory, the
//! parameters' bounds, and the gaits refused with the parameter to change.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use approx::assert_relative_eq;

use gaitlab_sim::coords;
use gaitlab_sim::gait::{Gait, GaitParams, leg_ik};
use gaitlab_sim::model::{BipedModel, ModelParams, N};
use gaitlab_sim::poly::{Condition, Polynomial};

mod desired_trajectory;
mod inverse_kinematics;
mod parameter_bounds;
mod polynomials;
mod refused_gaits;

fn paper_gait() -> Gait {
    GaitParams::default().build(&BipedModel::paper()).unwrap()
}

fn times(tc: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| tc * i as f64 / n as f64)
}
