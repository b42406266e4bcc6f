//! The app's pieces without a window: the panels (egui_kittest), the edit checks, the
//! plot buffer, and the background simulation thread. The tests are in submodules: the
//! parameter panels, the gait panel, the plots panel, the simulation thread, the
//! timeline and run history, the paths window and its CSV export, and the lesson window.
#![cfg(feature = "gui")]

#[path = "../common/mod.rs"]
mod common;
use common::wait_until;

use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

use gaitlab::app::panels::{self, check_edit};
use gaitlab::app::plots::PlotBuffer;
use gaitlab::app::sim_link::thread::{Comparison, RunStatus, SimCommand, SimHandle, Speed};
use gaitlab::sim::{self, Config, ControllerKind};

mod gait_panel;
mod hardware_panel;
mod heel_strike_panel;
mod lesson_window;
mod parameter_panels;
mod paths_window;
mod plots_panel;
mod sim_thread;
mod timeline_and_history;
