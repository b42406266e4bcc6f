//! gaitlab: a lab for the walking of a five-link lower-limb exoskeleton.
//!
//! The model, gait and controllers come from Kumar & Hote, "Modeling, Simulation and
//! Control of Lower Limb Exoskeleton for Walking on a Flat Surface" (the paper).
//!
//! - [`sim`] is the simulation core: no GUI or GPU types, driven by the CLI, the tests,
//!   the benchmarks and (later) the desktop app alike.
//! - [`cli`] is the command line (`gaitlab run`, `model`, `compare`, ...), one module
//!   per command; the binary's `main` only calls [`cli::main`].
//! - [`export`] writes what a run produced (CSV, JSON summary) atomically.
//! - [`render`] (feature `gui`) draws the stick figure with wgpu, in the window and
//!   offscreen; [`app`] (feature `gui`) is the desktop app; [`report`] (feature `gui`)
//!   reproduces the paper's figures and writes a lab handout.
//! - [`sweep`] runs gain maps (`gaitlab sweep`), [`tune`] tunes gains with a particle
//!   swarm (`gaitlab tune`), both setting fields by path with [`config_keys`]; [`lessons`] holds the guided lessons
//!   of teaching mode (`assets/lessons/`).
#[cfg(feature = "gui")]
pub mod app;
pub mod cli;
pub mod config_keys;
pub mod export;
pub mod flag_error;
pub mod lessons;
#[cfg(feature = "gui")]
pub mod render;
#[cfg(feature = "gui")]
pub mod report;
pub mod sim;
pub mod sweep;
pub mod tune;
