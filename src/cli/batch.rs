//! What the batch commands (`sweep`, `tune`) share: Ctrl+C that stops them cleanly, a
//! progress bar on a terminal, the refusal of `--png` in a build that cannot draw, and
//! the atomic write of an output.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::{Context, Result};

use super::UsageError;
use crate::export::AtomicFile;

/// Exit code of a command stopped by Ctrl+C (128 + SIGINT, as shells report it).
pub(crate) const INTERRUPTED: u8 = 130;

/// A flag that Ctrl+C sets (instead of killing the process); `what` names the command
/// in the warning printed when the handler cannot be set.
pub(crate) fn stop_on_ctrl_c(what: &str) -> Arc<AtomicBool> {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    if let Err(e) = ctrlc::set_handler(move || flag.store(true, Ordering::Relaxed)) {
        eprintln!("warning: Ctrl+C will not stop the {what} cleanly: {e}");
    }
    stop
}

/// A progress bar on stderr when it is a terminal (else hidden): `unit` counts the
/// items, e.g. "cells".
pub(crate) fn progress_bar(len: usize, unit: &str) -> indicatif::ProgressBar {
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(&format!(
        "{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {unit}, {{per_sec}}, {{eta}} left"
    )) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// `--png` in a build that cannot draw.
pub(crate) fn check_png(png: Option<&PathBuf>) -> Result<()> {
    if png.is_some() && !cfg!(feature = "gui") {
        return Err(UsageError(
            "--png: this build cannot draw (it was built without the `gui` feature); \
             write the CSV alone, or use a default build"
                .into(),
        )
        .into());
    }
    Ok(())
}

/// Writes `bytes` to the atomic file and renames it over `path`.
pub(crate) fn write_file(mut file: AtomicFile, path: &Path, bytes: &[u8]) -> Result<()> {
    file.write_all(bytes)
        .map_err(anyhow::Error::from)
        .and_then(|()| file.commit())
        .with_context(|| format!("writing {}", path.display()))
}
