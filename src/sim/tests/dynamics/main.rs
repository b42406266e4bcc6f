//! The equations of motion against the laws they must obey. The tests are in submodules:
//! the equations of motion (Lagrangian, Christoffel symbols, Appendix B), the kinematics
//! and coordinate maps, energy and integration, and the LDLᵀ solve.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use approx::assert_relative_eq;
use nalgebra::{Matrix5, Vector5};
use proptest::prelude::*;

use gaitlab_sim::coords::{self, t_q_theta, t_theta_q};
use gaitlab_sim::{BipedModel, Integrator, N};

mod energy_and_integration;
mod equations_of_motion;
mod kinematics;
mod ldlt_solve;

/// Eq. (2) transcribed literally, independent of the model's coefficient table.
fn com_eq2(m: &BipedModel, t: &[f64; N]) -> [[f64; 2]; N] {
    let l = m.links.map(|k| k.length_m);
    let d = m.links.map(|k| k.com_m);
    let (s, c) = (t.map(f64::sin), t.map(f64::cos));
    [
        [d[0] * s[0], d[0] * c[0]],
        [l[0] * s[0] + d[1] * s[1], l[0] * c[0] + d[1] * c[1]],
        [
            l[0] * s[0] + l[1] * s[1] + d[2] * s[2],
            l[0] * c[0] + l[1] * c[1] + d[2] * c[2],
        ],
        [
            l[0] * s[0] + l[1] * s[1] + (l[3] - d[3]) * s[3],
            l[0] * c[0] + l[1] * c[1] - (l[3] - d[3]) * c[3],
        ],
        [
            l[0] * s[0] + l[1] * s[1] + l[3] * s[3] + (l[4] - d[4]) * s[4],
            l[0] * c[0] + l[1] * c[1] - l[3] * c[3] - (l[4] - d[4]) * c[4],
        ],
    ]
}

fn angles() -> impl Strategy<Value = [f64; N]> {
    prop::array::uniform5(-3.0f64..3.0)
}
