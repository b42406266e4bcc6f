//! Laws of the control side of the core (Section IV, eq. 42-50): each test states
//! what the paper's equations or Newton's laws require and checks the code against a
//! value computed independently, never against a recorded output of the code. The tests
//! are in submodules: the sliding-mode laws, the passive ankle, the disturbance, the
//! plant's equations of motion, and the gains and limits.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use gaitlab_sim::closed_loop::{ClosedLoop, control_torque};
use gaitlab_sim::controller::{ControllerKind, ControllerParams, sat, sign, sliding_surface};
use gaitlab_sim::coords;
use gaitlab_sim::params::{MAX_DISTURBANCE, MAX_GAIN};
use gaitlab_sim::{
    ActuatorParams, BipedModel, Config, DisturbanceParams, ModelParams, N, PlantParams, Reference,
};

mod disturbance;
mod gains_and_limits;
mod passive_ankle;
mod plant_motion;
mod sliding_mode;

/// |a − b| ≤ tol (1 + |b|).
fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

fn assert_all_close(what: &str, a: &[f64; N], b: &[f64; N], tol: f64) {
    for i in 0..N {
        assert!(close(a[i], b[i], tol), "{what}[{i}]: {} vs {}", a[i], b[i]);
    }
}

/// A reference that is not the gait's: every component distinct and nonzero.
fn reference() -> Reference {
    Reference {
        q: [0.1, 0.2, -0.3, 0.05, 0.4],
        q_dot: [0.5, -0.2, 0.1, 0.3, -0.4],
        q_ddot: [1.0, -2.0, 0.5, 3.0, -1.5],
        hip: [0.0; 2],
        swing_tip: [0.0; 2],
        knee_flexion: [0.0; 2],
        pose: BipedModel::paper().pose(&[0.0; N]),
    }
}

const LAMBDA: [f64; N] = [10.0, 5.0, 8.0, 3.0, 12.0];
const K: [f64; N] = [20.0, 15.0, 30.0, 5.0, 8.0];

fn smc(kind: ControllerKind, phi: f64) -> ControllerParams {
    ControllerParams {
        kind,
        lambda: LAMBDA,
        k: K,
        phi: [phi; N],
        ..ControllerParams::default()
    }
}

/// sgn of eq. (45), with sgn(0) = 0.
fn sgn(x: f64) -> f64 {
    if x == 0.0 { 0.0 } else { x.signum() }
}

fn model() -> BipedModel {
    ModelParams::default().build().unwrap()
}

fn lp(
    controller: ControllerParams,
    plant: BipedModel,
    disturbance: DisturbanceParams,
    plant_params: PlantParams,
    actuators: ActuatorParams,
) -> ClosedLoop {
    ClosedLoop::new(
        model(),
        plant,
        controller,
        disturbance,
        plant_params,
        actuators,
    )
}

fn nominal(controller: ControllerParams) -> ClosedLoop {
    lp(
        controller,
        model(),
        DisturbanceParams::default(),
        PlantParams::default(),
        ActuatorParams::default(),
    )
}
