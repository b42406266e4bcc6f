//! gaitlab-sim, the simulation core: model, gait, controllers, disturbance,
//! integration, metrics.
//!
//! No GUI, GPU or command-line type appears here; the CLI, the studies, the tests, the
//! benchmarks and the app all drive this code. Start at [`Config`] (a preset file,
//! [`Config::preset`]), validate it into a [`ValidConfig`], and walk it with
//! [`Simulation`] step by step or with [`run_streaming`] into a [`SampleSink`]; each
//! [`Sample`] carries the state, the reference, the torques and the poses.
//!
//! Data flow of one integrator stage:
//! `(t) => q_d, q̇_d, q̈_d` ([`gait`], [`reference_table`]) → `(q, q̇) => D, C θ̇ + G`
//! ([`dynamics`]) → `(state, ref) => τ` ([`controller`], [`closed_loop`]) →
//! `(t, q̇) => τ_dist` ([`DisturbanceParams`]) → `(τ + τ_dist) => q̈` ([`closed_loop`]) →
//! `x(t + h)` ([`integrator`]), stepped and relabeled by [`Simulation`], streamed to a
//! sink by [`run_streaming`] and summarised online in [`metrics`].
//!
//! Layout, from the physics up:
//! - parameters: [`model`] (Table II), [`gait`] (Section III), [`controller`]
//!   (Section IV), [`DisturbanceParams`] (eq. 50), [`plant`] (mismatch, friction,
//!   limits), [`params`] (integration and run, and their limits), [`config`] (all of
//!   them as one preset file, validated once into a [`ValidConfig`]);
//! - equations: [`coords`] (θ ↔ q, eq. 6-13), [`dynamics`] (D, C, G), [`regressor`]
//!   (D a + C v + G = Y p, for the adaptive law), [`poly`];
//! - the loop: [`closed_loop`], [`integrator`], [`reference_table`], the failures of a
//!   run ([`SimError`]), the state ([`SimState`], [`Sample`]) and the walking
//!   [`Simulation`];
//! - whole runs: [`mod@run`] (streaming), [`compare`] (lock step), [`metrics`];
//! - could a real foot hold it: [`feasibility`] (ground reaction, friction, centre of
//!   pressure).
#![warn(missing_docs)]
// A library a run depends on must not panic on what it is given: unwrap and expect are
// refused outside tests; an invariant says why where it allows one.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod closed_loop;
pub mod compare;
pub mod config;
pub mod controller;
pub mod coords;
pub mod departures;
mod disturbance;
pub mod dynamics;
mod error;
pub mod estimates;
mod failure;
pub mod feasibility;
pub mod gait;
mod gait_tolerances;
pub mod integrator;
pub mod keys;
mod leg_ik;
mod limits;
pub mod metrics;
pub mod model;
pub mod params;
pub mod plant;
pub mod poly;
pub mod reference_table;
pub mod regressor;
pub mod run;
mod state;
mod walking;

pub use config::{Config, ConfigError, ValidConfig};
pub use controller::{ControllerKind, ControllerParams};
pub use disturbance::DisturbanceParams;
pub use dynamics::Dynamics;
pub use error::{ParamError, Quantity, SimError};
pub use feasibility::{FeasibilityParams, FeasibilitySummary, GroundReaction};
pub use gait::{Gait, GaitParams, Reference};
pub use integrator::Integrator;
pub use metrics::{Metrics, MetricsAccumulator};
pub use model::{BipedModel, JOINT_NAMES, LinkParams, ModelParams, N};
pub use params::SimParams;
pub use plant::{ActuatorParams, PlantParams};
pub use run::{
    Recorder, RunEnd, RunOutput, RunStats, SampleSink, run, run_in_lock_step_streaming,
    run_streaming,
};
pub use state::{Sample, SimState, StepEnd};
pub use walking::Simulation;
