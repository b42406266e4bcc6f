//! gaitlab-study: many runs over one configuration, on the simulation of
//! [`gaitlab_sim`].
//!
//! - [`sweep`] runs gain maps (`gaitlab sweep`, Tools › Gain map), split into shards
//!   and merged back byte for byte;
//! - [`tune`] tunes gains with a particle swarm (`gaitlab tune`, Tools › Auto-tune);
//! - [`feasible_step`] searches the longest step a real foot can hold
//!   (`gaitlab feasible`);
//! - [`config_keys`] sets a configuration's fields by their path in the preset file, as
//!   the sweep and the tuner do; [`flag_error`] is the error they give, naming the flag
//!   to blame; [`csv_record`] writes and reads their CSV records; [`error`] is what a
//!   study refuses, by kind ([`error::StudyError`]).
#![warn(missing_docs)]
// A library a run depends on must not panic on what it is given: unwrap and expect are
// refused outside tests; an invariant says why where it allows one.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod config_keys;
pub mod csv_record;
pub mod error;
pub mod feasible_step;
pub mod flag_error;
pub mod sweep;
pub mod tune;
