//! `gaitlab preset`: print a built-in preset's TOML, or list the presets.

use std::process::ExitCode;

use anyhow::Result;

use crate::sim;

/// Runs the command.
pub(crate) fn preset(name: Option<String>) -> Result<ExitCode> {
    match name {
        None => {
            for (name, _) in sim::config::PRESETS {
                println!("{name}");
            }
        }
        Some(name) => {
            let src = sim::config::preset_source(&name)
                .ok_or_else(|| sim::ConfigError::UnknownPreset(name.clone()))?;
            print!("{src}");
        }
    }
    Ok(ExitCode::SUCCESS)
}
