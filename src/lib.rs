//! gaitlab: a lab for the walking of a five-link lower-limb exoskeleton.
//!
//! The model, gait and controllers come from Kumar & Hote, "Modeling, Simulation and
//! Control of Lower Limb Exoskeleton for Walking on a Flat Surface" (the paper).
//!
//! The layers are crates of one workspace, each in its folder under `src/`:
//! - [`sim`] (`gaitlab-sim`, `src/sim`) is the simulation core: no GUI, GPU or command
//!   line in it, driven by the CLI, the tests, the benchmarks and the app alike;
//! - [`sweep`], [`tune`], [`feasible_step`], [`config_keys`] and [`flag_error`]
//!   (`gaitlab-study`, `src/study`) are the studies of many runs: gain maps, the
//!   auto-tuner, the longest feasible step, and fields set by their path;
//! - [`render`] (`gaitlab-render`, `src/render`, feature `gui`) draws the stick figure
//!   with wgpu, in the window and offscreen, and encodes GIFs.
//!
//! This crate, `gaitlab`, is the top floor:
//! - [`cli`] is the command line (`gaitlab run`, `model`, `compare`, ...), one module
//!   per command; the binary's `main` only calls [`cli::main`];
//! - [`export`] writes what a run produced (CSV, JSON summary) atomically;
//!   [`gif_export`] (feature `gui`) streams a run into an animated GIF;
//! - [`app`] (feature `gui`) is the desktop app; [`report`] (feature `gui`) reproduces
//!   the paper's figures and writes a lab handout; [`lessons`] holds the guided lessons
//!   of teaching mode (`assets/lessons/`); [`ticks`] is the tick rule of every plot,
//!   the app's and the figures'.
#[cfg(feature = "gui")]
pub mod app;
pub mod cli;
pub mod export;
#[cfg(feature = "gui")]
pub mod gif_export;
pub mod lessons;
#[cfg(feature = "gui")]
pub mod report;
#[cfg(test)]
mod test_random;
pub mod ticks;

#[cfg(feature = "gui")]
pub use gaitlab_render as render;
pub use gaitlab_sim as sim;
pub use gaitlab_study::{config_keys, feasible_step, flag_error, sweep, tune};
