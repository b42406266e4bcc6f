//! Laws of the model side of the core: the biped's mass distribution and energy from
//! its geometry (eq. 2, 55-57, Table II), the LDLᵀ solve (D x = b), the lumping of a
//! payload (parallel-axis theorem) and the documented parameter bounds. Every expected
//! value is computed here from first principles, not recorded from the code. The tests
//! are in submodules: mass and energy, the LDLᵀ solve, the plant's parameters, and the
//! parameters' bounds.

use gaitlab_sim::dynamics::solve_spd;
use gaitlab_sim::params::{
    MAX_GRAVITY_MPS2, MAX_INERTIA_KGM2, MAX_INITIAL_ANGLE_DEG, MAX_JOINT_SPEED_RADPS, MAX_LENGTH_M,
    MAX_MASS_KG, MAX_STEPS, substeps_per_step,
};
use gaitlab_sim::plant::ERROR_PCT_RANGE;
use gaitlab_sim::{
    ActuatorParams, BipedModel, LinkParams, ModelParams, N, PlantParams, SimError, SimParams,
};
use nalgebra::{Matrix5, Vector5};

mod ldlt_solve;
mod mass_and_energy;
mod parameter_bounds;
mod plant_parameters;

/// Table II: (m, L, d, I) of shank, thigh, torso.
const SHANK: (f64, f64, f64, f64) = (3.02, 0.37, 0.19, 0.28);
const THIGH: (f64, f64, f64, f64) = (6.50, 0.52, 0.26, 1.17);
const TORSO: (f64, f64, f64, f64) = (44.07, 0.75, 0.38, 16.53);
const G: f64 = 9.8;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}
