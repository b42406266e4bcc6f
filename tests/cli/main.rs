//! The headless command line, run as a user would. The tests are in submodules: the
//! commands' outputs, the flags' limits, the ground reaction and feasible steps, and the
//! help, manual, completions and guide generated from the code.
#[path = "../common/mod.rs"]
mod common;
use common::gaitlab;

use serde_json::Value;

mod commands;
mod feasibility;
mod flag_limits;
mod help_and_docs;
