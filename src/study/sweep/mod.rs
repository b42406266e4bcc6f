//! Gain maps: one run per cell of a grid of one or two swept parameters, and the CSV
//! that holds the grid's metrics (`gaitlab sweep`).
//!
//! A parameter is named by its path in the preset file (`controller.k`,
//! `controller.lambda[3]`, `gait.step_length_m`): the configuration is serialized to a
//! TOML value, the field at that path is set (every element of an array without an
//! index, one element with `[i]`), and the value is deserialized back, so every
//! numeric field of [`Config`](gaitlab_sim::Config) can be swept without a list of
//! them here.
//!
//! # The CSV
//!
//! One row per cell, in cell order: the cell index `cell` (y outer, x inner:
//! `cell = iy · nx + ix`), the swept values in columns named by their keys, then the
//! metrics of [`METRICS`] and `status`. Numbers are Rust's shortest round-trip form,
//! so the file is a deterministic function of the sweep.
//!
//! # Shards
//!
//! Shard `K/N` (K from 1) holds the cells with `cell % N == K − 1`. Its CSV is the
//! unsharded CSV's header and its own rows, in cell order, below one comment line
//! ([`PartInfo`]) that says which part of which sweep it is; [`merge`] checks the
//! parts agree and cover every cell once, drops the comment lines and interleaves the
//! rows verbatim by cell index, which gives the unsharded file byte for byte (each row
//! is the same function of its cell whichever process ran it).
//!
//! # The modules
//!
//! [`axis`] is one swept parameter (`KEY=FROM:TO:N`); [`cell`] runs one cell; [`columns`] names its metric columns and status; [`grid`] is the
//! grid of configurations (the axes, the keys they set, the CSV rows); [`shard`]
//! splits a sweep into parts and merges their CSVs back.

pub mod axis;
pub mod cell;
pub mod columns;
pub mod grid;
pub mod shard;

pub use crate::config_keys::{close_keys, numeric_keys};
pub use cell::{CellResult, run_cell, run_until_stopped};
pub use columns::{DEFAULT_METRIC, METRICS, Status, cell_metrics, metric_unit, metric_values};
pub use grid::{Axis, MAX_CELLS, MAX_POINTS, Sweep, SweepError, Which};
pub use shard::{INTERRUPTED_PREFIX, Merged, PartInfo, Shard, csv_text, merge};
