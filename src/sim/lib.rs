//! gaitlab-sim, the simulation core: model, gait, controllers, disturbance,
//! integration, metrics.
//!
//! No GUI, GPU or command-line type appears here; the CLI, the studies, the tests, the
//! benchmarks and the app all drive this code. Start at [`Config`] (a preset file,
//! [`Config::preset`]), validate it into a [`ValidConfig`], and walk it with
//! [`Simulation`] step by step or with [`run_streaming`] into a [`SampleSink`]; each
//! [`Sample`] carries the state, the reference, the torques and the poses.
//!
//! Where to start: a [`Config`] (the paper's defaults, a built-in preset or a preset
//! file), [`Config::validated`] into a [`ValidConfig`] (every bad value refused with
//! the key that has it), then a [`Simulation`] stepped by hand or [`run_streaming`]
//! into a [`SampleSink`] ([`RunStats`] for the summary, [`Recorder`] to keep the
//! samples):
//!
//! ```
//! use gaitlab_sim::{Config, ControllerKind, RunStats, Simulation, run_streaming};
//!
//! // the paper's Case 2 with sliding mode control, two steps
//! let mut config = Config::preset("case2-smc")?;
//! config.simulation.steps = 2;
//! let valid = config.validated()?;
//!
//! // step by step: one RK4 step at a time, a sample of the state after each
//! let mut sim = Simulation::new(&valid);
//! while !sim.finished() {
//!     sim.advance()?;
//! }
//! let last = sim.sample();
//! assert_eq!(last.step, 1);
//! assert!(last.error.iter().all(|e| e.abs() < 0.05), "SMC tracks within 3 degrees");
//! assert!(last.hip_world[0] > 0.8, "two steps of 0.57 m from x = −0.28 m");
//!
//! // or streamed into a sink, in constant memory: here the summary's statistics
//! let mut stats = RunStats::default();
//! let end = run_streaming(&valid, &mut stats)?;
//! assert!(end.error.is_none());
//! assert_eq!(end.samples, 2001);
//! let rms = stats.metrics.rms_error_rad();
//! assert!(rms.iter().all(|&e| e < 0.02), "RMS below about one degree");
//!
//! // a bad value is refused with its key
//! config.controller.kind = ControllerKind::Adaptive;
//! config.controller.damping[1] = -1.0;
//! assert!(config.validated().unwrap_err().to_string().contains("controller.damping[1]"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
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
//! - the controllers: [`controller`] (one file per law under `controller/`: CTC, SMC,
//!   the adaptive law), what the adaptive law learnt ([`estimates`]);
//! - the preset keys and what they mean: [`keys`];
//! - the loop: [`closed_loop`], [`integrator`], [`reference_table`], the failures of a
//!   run ([`SimError`]), the state ([`SimState`], [`Sample`]) and the walking
//!   [`Simulation`];
//! - whole runs: [`mod@run`] (streaming), [`compare`] (lock step), [`metrics`];
//! - heel strike with a rigid impact: [`impact`] (the extended model's D_e, the
//!   impact map);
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
pub mod foot;
pub mod gait;
pub mod gait_check;
mod gait_tolerances;
pub mod ground;
pub mod hardware_stats;
pub mod impact;
pub mod integrator;
pub mod keys;
mod leg_ik;
mod limits;
pub mod measured;
pub mod metrics;
pub mod model;
mod param_error;
pub mod params;
pub mod plant;
pub mod poly;
pub mod push;
mod reference;
pub mod reference_table;
pub mod regressor;
pub mod run;
pub mod sampled;
pub mod sensors;
mod state;
mod walking;

pub use config::{Config, ConfigError, ValidConfig};
pub use controller::{ControllerKind, ControllerParams};
pub use disturbance::DisturbanceParams;
pub use dynamics::Dynamics;
pub use error::{Bounds, ParamError, Quantity, Range, SimError};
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
pub use sampled::{HardwareSample, SampledSpec};
pub use sensors::{SensorParams, VelocityEstimate};
pub use state::{Sample, SimState, StepEnd};
pub use walking::{HipPush, MAX_PUSH_NS, Simulation};
