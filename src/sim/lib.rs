//! The simulation core: model, gait, controllers, disturbance, integration, metrics.
//!
//! No GUI or GPU type appears here; the CLI, the tests, the benchmarks and the app all
//! drive this code. Data flow of one integrator stage:
//! `(t) => q_d, q̇_d, q̈_d` ([`gait`], [`reference_table`]) → `(q, q̇) => D, C θ̇ + G`
//! ([`dynamics`]) → `(state, ref) => τ` ([`controller`], [`closed_loop`]) →
//! `(t, q̇) => τ_dist` ([`disturbance`]) → `(τ + τ_dist) => q̈` ([`closed_loop`]) →
//! `x(t + h)` ([`integrator`]), stepped and relabeled in [`walking`], streamed to a
//! sink in [`run`] and summarised online in [`metrics`].
//!
//! Layout, from the physics up:
//! - parameters: [`model`] (Table II), [`gait`] (Section III), [`controller`]
//!   (Section IV), [`disturbance`] (eq. 50), [`plant`] (mismatch, friction, limits),
//!   [`params`] (integration and run, and their limits), [`config`] (all of them as one
//!   preset file, validated once into a [`ValidConfig`]);
//! - equations: [`coords`] (θ ↔ q, eq. 6-13), [`dynamics`] (D, C, G), [`poly`];
//! - the loop: [`closed_loop`], [`integrator`], [`reference_table`], [`failure`],
//!   [`state`], [`walking`];
//! - whole runs: [`run`] (streaming), [`compare`] (lock step), [`metrics`];
//! - could a real foot hold it: [`feasibility`] (ground reaction, friction, centre of
//!   pressure).

pub mod closed_loop;
pub mod compare;
pub mod config;
pub mod controller;
pub mod coords;
pub mod departures;
pub mod disturbance;
pub mod dynamics;
pub mod error;
pub mod failure;
pub mod feasibility;
pub mod gait;
pub mod integrator;
pub mod limits;
pub mod metrics;
pub mod model;
pub mod params;
pub mod plant;
pub mod poly;
pub mod reference_table;
pub mod run;
pub mod state;
pub mod walking;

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
