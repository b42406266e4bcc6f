//! The simulation core: model, gait, controllers, disturbance, integration, metrics.
//!
//! No GUI or GPU type appears here; the CLI, the tests, the benchmarks and the app all
//! drive this code. Data flow of one RK4 stage:
//! `(t) => q_d, q̇_d, q̈_d` ([`gait`]) → `(q, q̇) => D_q, C_q, G_q` ([`dynamics`]) →
//! `(state, ref) => τ` ([`controller`]) → `(t, q̇) => τ_dist` ([`disturbance`]) →
//! `(τ + τ_dist) => q̈` ([`dynamics`]) inside [`simulate`].

pub mod compare;
pub mod config;
pub mod controller;
pub mod coords;
pub mod departures;
pub mod disturbance;
pub mod dynamics;
pub mod error;
pub mod gait;
pub mod metrics;
pub mod model;
pub mod plant;
pub mod poly;
pub mod simulate;

pub use config::{Config, ConfigError};
pub use controller::{ControllerKind, ControllerParams};
pub use disturbance::DisturbanceParams;
pub use dynamics::Dynamics;
pub use error::{ParamError, SimError};
pub use gait::{Gait, GaitParams, Reference};
pub use metrics::Metrics;
pub use model::{BipedModel, JOINT_NAMES, LinkParams, ModelParams, N};
pub use plant::{ActuatorParams, PlantParams};
pub use simulate::{RunOutput, Sample, SimParams, SimState, Simulation, run};
