//! Presets and configuration files. The tests are in submodules: the presets and the key
//! reference, the errors a bad file gets, and validated configurations.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use gaitlab_sim::config::{PRESETS, preset_source};
use gaitlab_sim::{Config, ConfigError, ControllerKind};

mod error_messages;
mod presets_and_keys;
mod validated_config;
