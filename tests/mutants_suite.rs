//! The core's suites gathered into one test binary for `cargo mutants`
//! (`.cargo/mutants.toml`): a mutant then rebuilds and links one test crate instead of
//! thirteen, which halves its build. `cargo test` runs each file as its own binary and
//! skips this one (`test = false` in Cargo.toml); `cargo test --test mutants_suite`
//! runs it.

#[path = "cli.rs"]
mod cli;
#[path = "config.rs"]
mod config;
#[path = "control_laws.rs"]
mod control_laws;
#[path = "core.rs"]
mod core;
#[path = "dynamics.rs"]
mod dynamics;
#[path = "faults.rs"]
mod faults;
#[path = "feasibility.rs"]
mod feasibility;
#[path = "gait.rs"]
mod gait;
#[path = "lab.rs"]
mod lab;
#[path = "lessons.rs"]
mod lessons;
#[path = "model_laws.rs"]
mod model_laws;
#[path = "reference.rs"]
mod reference;
#[path = "walking.rs"]
mod walking;
