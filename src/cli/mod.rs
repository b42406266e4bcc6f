//! The command line: clap types, dispatch, and what the commands share.
//!
//! Each command lives in its own module with its arguments and one function that does
//! the work: `run`, `model`, `compare`, `sweep`, `tune`, `preset`, and with the `gui` feature
//! `app`, `render`, `reproduce`. Every numeric flag is range-checked here, while
//! parsing, so a bad value is refused before any work with clap's usage error (exit 2).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};

use crate::sim::{self, Config};

#[cfg(feature = "gui")]
mod app;
mod batch;
mod compare;
mod feasible;
mod gait;
mod lessons;
mod model;
mod preset;
#[cfg(feature = "gui")]
pub mod render;
#[cfg(feature = "gui")]
mod reproduce;
mod run;
mod sweep;
mod tune;

/// Most walking steps one command may simulate (`--steps`).
pub const MAX_STEPS: usize = 1_000_000;
/// Most simulated seconds a flag may ask for (`render --time`, `app --script-seconds`).
pub const MAX_SIM_SECONDS: f64 = 3600.0;
/// Most frames `--bench-frames` may render: the app's limit.
#[cfg(feature = "gui")]
pub use crate::app::MAX_BENCH_FRAMES;

/// A lab for the walking of a five-link lower-limb exoskeleton (Kumar & Hote).
#[derive(Parser, Debug)]
#[command(name = "gaitlab", version, about)]
pub struct Cli {
    /// Without a command: open the app (with the `gui` feature) or print Case 1's table.
    #[command(subcommand)]
    command: Option<Command>,
    /// Without a command: render this many frames in the app (1 to 10000), print the
    /// median and 95th-percentile frame times, and exit.
    #[cfg(feature = "gui")]
    #[arg(long, value_parser = parse_bench_frames)]
    bench_frames: Option<usize>,
    /// Without a command: run the app's simulation as fast as possible.
    #[cfg(feature = "gui")]
    #[arg(long)]
    max_speed: bool,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Simulate a configuration and print per-joint metrics.
    #[command(
        after_help = "Example: gaitlab run --preset case2-smc --steps 4 --csv smc.csv --summary smc.json"
    )]
    Run(run::RunArgs),
    /// Print D, C, G (absolute angles) and D_q, C_q, G_q (relative) at one state, as JSON.
    #[command(after_help = "Example: gaitlab model --theta=-0.1,0.2,0.0,-0.3,0.1")]
    Model(model::ModelArgs),
    /// Run several configurations side by side (in lock step) and compare them.
    #[command(
        after_help = "Example: gaitlab compare --preset case2-ctc --preset case2-smc --steps 4"
    )]
    Compare(compare::CompareArgs),
    /// Find the longest step whose gait a real foot could hold (no lift, no slip, the
    /// centre of pressure under the sole on every sample).
    #[command(after_help = "Example: gaitlab feasible-step --preset case1 --out stands.toml")]
    FeasibleStep(feasible::FeasibleStepArgs),
    /// A gain map: run every cell of a grid of one or two parameters (on every core)
    /// and write one CSV row of metrics per cell, and a heat map with --png; `sweep
    /// merge` joins the parts of a sweep sharded with --shard.
    #[command(
        after_help = "Example: gaitlab sweep --preset case2-smc --x controller.k=0:40:32 --y controller.lambda=2:20:32 --csv map.csv --png map.png"
    )]
    Sweep(Box<sweep::SweepArgs>),
    /// Tune gains: a particle swarm searches the ranges of the given fields (on every
    /// core) for the lowest weighted sum of summary metrics, and writes the best as a
    /// preset, with the search's convergence (CSV, PNG).
    #[command(
        after_help = "Example: gaitlab tune --preset case2-smc --steps 1 --params controller.k,controller.lambda --out tuned.toml"
    )]
    Tune(Box<tune::TuneArgs>),
    /// List the lessons of the app's Help > Lessons, or print lesson N (its text, or
    /// with --toml the configuration it starts from).
    #[command(after_help = "Example: gaitlab lessons 8 --toml > lesson8.toml")]
    Lessons(lessons::LessonsArgs),
    /// A measured human gait: check it against the pinned-foot model, import it into a
    /// preset, or export any gait of the model in the same clinical format.
    #[command(subcommand)]
    Gait(gait::GaitCommand),
    /// Print a built-in preset (TOML) to copy and edit; without a name, list them.
    #[command(after_help = "Examples: gaitlab preset case1 > mine.toml; gaitlab preset --keys")]
    Preset {
        /// case1, case2-ctc, case2-smc or case2-smc-sign.
        #[arg(conflicts_with = "keys")]
        name: Option<String>,
        /// Print every key a preset file takes, with its default, unit and meaning.
        #[arg(long)]
        keys: bool,
        /// With --keys: as the Markdown page of the user guide
        /// (docs/src/reference/keys.md is this output).
        #[arg(long, requires = "keys")]
        markdown: bool,
    },
    /// Open the desktop app (the default with no command).
    #[cfg(feature = "gui")]
    #[command(
        after_help = "Example: gaitlab app --preset case2-smc --compare ctc,adaptive --lanes"
    )]
    App(app::AppArgs),
    /// Render a frame, or a stick diagram, offscreen to a PNG (no window).
    #[cfg(feature = "gui")]
    #[command(
        after_help = "Example: gaitlab render --preset case1 --gif walk.gif --from 0 --to 4 --fps 25"
    )]
    Render(render::RenderArgs),
    /// Run the paper's cases and write figures, CSVs and a report (report.md, report.html).
    #[cfg(feature = "gui")]
    #[command(after_help = "Example: gaitlab reproduce --out report/")]
    Reproduce {
        /// Output folder (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
    /// Print a shell completion script for bash, zsh, fish, elvish or powershell.
    #[command(
        after_help = "Example: gaitlab completions bash > ~/.local/share/bash-completion/completions/gaitlab"
    )]
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff), generated from these flags.
    #[command(after_help = "Example: gaitlab man > gaitlab.1 && man ./gaitlab.1")]
    Man,
}

impl Cli {
    /// Everything the command checks before it does any work (its flags, the
    /// configuration it would run, a preset's name), without doing the work: nothing
    /// is simulated, drawn or written. For tests and fuzzing; the command itself runs
    /// the same checks first.
    pub fn check(&self) -> Result<()> {
        match &self.command {
            Some(Command::Run(args)) => run::configure(args).map(|_| ()),
            Some(Command::Model(args)) => model::configure(args).map(|_| ()),
            Some(Command::Compare(args)) => compare::configure(args).map(|_| ()),
            Some(Command::FeasibleStep(args)) => feasible::configure(args).map(|_| ()),
            Some(Command::Sweep(args)) => sweep::configure(args).map(|_| ()),
            Some(Command::Tune(args)) => tune::configure(args).map(|_| ()),
            Some(Command::Lessons(args)) => lessons::configure(args).map(|_| ()),
            Some(Command::Gait(command)) => gait::check_args(command),
            Some(Command::Preset {
                name: Some(name), ..
            }) => sim::config::preset_source(name)
                .map(|_| ())
                .ok_or_else(|| sim::ConfigError::UnknownPreset(name.clone()).into()),
            Some(Command::Preset { name: None, .. }) => Ok(()),
            #[cfg(feature = "gui")]
            Some(Command::App(args)) => app::configure(args).map(|_| ()),
            #[cfg(feature = "gui")]
            Some(Command::Render(args)) => render::configure(args).map(|_| ()),
            #[cfg(feature = "gui")]
            Some(Command::Reproduce { .. }) => Ok(()),
            Some(Command::Completions { .. } | Command::Man) | None => Ok(()),
        }
    }
}

/// Parses the command line and runs the command; the binary's `main`.
pub fn main() -> ExitCode {
    ignore_file_size_signal();
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Run(args)) => run::run(args),
        Some(Command::Model(args)) => model::model(args),
        Some(Command::Preset {
            name,
            keys,
            markdown,
        }) => {
            if keys {
                preset::keys(markdown)
            } else {
                preset::preset(name)
            }
        }
        Some(Command::Compare(args)) => compare::compare(args),
        Some(Command::FeasibleStep(args)) => feasible::feasible_step(args),
        Some(Command::Sweep(args)) => sweep::sweep(*args),
        Some(Command::Tune(args)) => tune::tune(*args),
        Some(Command::Lessons(args)) => lessons::lessons(args),
        Some(Command::Gait(command)) => gait::gait(command),
        #[cfg(feature = "gui")]
        Some(Command::App(args)) => app::app(args),
        #[cfg(feature = "gui")]
        Some(Command::Render(args)) => render::render(args),
        #[cfg(feature = "gui")]
        Some(Command::Reproduce { out }) => reproduce::reproduce(&out),
        Some(Command::Completions { shell }) => {
            use clap::CommandFactory;
            clap_complete::generate(
                shell,
                &mut Cli::command(),
                "gaitlab",
                &mut std::io::stdout(),
            );
            Ok(ExitCode::SUCCESS)
        }
        Some(Command::Man) => {
            use clap::CommandFactory;
            clap_mangen::Man::new(Cli::command())
                .render(&mut std::io::stdout())
                .context("writing the manual page")
                .map(|_| ExitCode::SUCCESS)
        }
        #[cfg(feature = "gui")]
        None => app::app(app::AppArgs {
            bench_frames: cli.bench_frames,
            max_speed: cli.max_speed,
            ..app::AppArgs::default()
        }),
        #[cfg(not(feature = "gui"))]
        None => run::run(run::RunArgs {
            preset: Some("case1".into()),
            ..run::RunArgs::default()
        }),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            if e.is::<UsageError>() {
                ExitCode::from(2)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}

/// Under a file-size limit (`ulimit -f`) a write past it raises SIGXFSZ, which kills
/// the process mid-write; ignored, the write fails with EFBIG instead and is reported
/// like a full disk: a message naming the file, the old file intact, no partial file.
fn ignore_file_size_signal() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to SIG_IGN, before any thread starts.
    unsafe {
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}

/// A flag value refused after parsing (it needed the configuration to judge); exits 2
/// like clap's own usage errors.
#[derive(Debug)]
pub(crate) struct UsageError(pub String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}

/// A preset by name, else a TOML file, else Case 1.
pub(crate) fn load_config(preset: Option<&str>, path: Option<&PathBuf>) -> Result<Config> {
    load_valid(preset, path).map(|v| v.config().clone())
}

/// [`load_config`], keeping what its checks built (the model, the gait), so that a
/// command that changes only run fields builds them once ([`sim::ValidConfig::with_config`]).
pub(crate) fn load_valid(preset: Option<&str>, path: Option<&PathBuf>) -> Result<sim::ValidConfig> {
    let preset_source = |name: &str| {
        sim::config::preset_source(name).ok_or_else(|| sim::ConfigError::UnknownPreset(name.into()))
    };
    match (preset, path) {
        (Some(name), _) => Ok(sim::ValidConfig::from_toml_str(preset_source(name)?)?),
        (None, Some(path)) => {
            let bytes =
                std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
            sim::ValidConfig::from_toml_bytes(&bytes)
                .with_context(|| format!("in {}", path.display()))
        }
        (None, None) => Ok(sim::ValidConfig::from_toml_str(preset_source("case1")?)?),
    }
}

/// Says on stderr when the configuration's gait does not repeat from step to step
/// (the reference would jump at every step change), with the key and value that fix it.
pub(crate) fn warn_if_not_periodic(config: &Config, what: &str) {
    let gait = config.model.build().and_then(|m| config.gait.build(&m));
    if let Ok(gait) = gait {
        warn_if_gait_not_periodic(&gait, what);
    }
}

/// [`warn_if_not_periodic`] of a gait already built.
pub(crate) fn warn_if_gait_not_periodic(gait: &sim::Gait, what: &str) {
    if let Some(d) = gait.periodicity_defect() {
        eprintln!("warning: {what}: {d}");
    }
}

/// A whole number within `lo..=hi`; `what` ends the message.
fn whole(s: &str, lo: usize, hi: usize, what: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(format!("must be a whole number from {lo} to {hi}{what}")),
    }
}

/// A finite number of seconds within `lo..=hi` (`lo` excluded when `open`).
fn seconds(s: &str, lo: f64, open: bool, hi: f64, range: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && (v > lo || (!open && v == lo)) && v <= hi => Ok(v),
        _ => Err(format!("must be a finite number of seconds {range}")),
    }
}

/// `--steps` (run, compare, render): 1 to [`MAX_STEPS`].
pub(crate) fn parse_steps(s: &str) -> Result<usize, String> {
    whole(s, 1, MAX_STEPS, " (it sets simulation.steps)")
}

/// `run --dt`: 1e-6 to 0.1 s (the configuration's own check still applies after).
pub(crate) fn parse_dt(s: &str) -> Result<f64, String> {
    seconds(
        s,
        1e-6,
        false,
        0.1,
        "from 1e-6 to 0.1 (it sets simulation.dt_s)",
    )
}

/// `--bench-frames`: 1 to [`MAX_BENCH_FRAMES`].
#[cfg(feature = "gui")]
pub(crate) fn parse_bench_frames(s: &str) -> Result<usize, String> {
    whole(s, 1, MAX_BENCH_FRAMES, "")
}

/// `app --window-size`: `WIDTHxHEIGHT` in points, 800x500 (the window's least) to
/// 7680x4320.
#[cfg(feature = "gui")]
pub(crate) fn parse_window_size(s: &str) -> Result<[f32; 2], String> {
    let refuse = || format!("must be WIDTHxHEIGHT, from 800x500 to 7680x4320 (got {s})");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(refuse)?;
    match (w.trim().parse::<u32>(), h.trim().parse::<u32>()) {
        (Ok(w), Ok(h)) if (800..=7680).contains(&w) && (500..=4320).contains(&h) => {
            Ok([w as f32, h as f32])
        }
        _ => Err(refuse()),
    }
}

/// `app --script-seconds`: > 0 and at most [`MAX_SIM_SECONDS`].
#[cfg(feature = "gui")]
pub(crate) fn parse_script_seconds(s: &str) -> Result<f64, String> {
    seconds(s, 0.0, true, MAX_SIM_SECONDS, "> 0 and at most 3600")
}

/// `render --time`: 0 to [`MAX_SIM_SECONDS`].
#[cfg(feature = "gui")]
pub(crate) fn parse_time(s: &str) -> Result<f64, String> {
    seconds(s, 0.0, false, MAX_SIM_SECONDS, "from 0 to 3600")
}

/// `render --every`: 0.001 to 60 s.
#[cfg(feature = "gui")]
pub(crate) fn parse_every(s: &str) -> Result<f64, String> {
    seconds(s, 0.001, false, 60.0, "from 0.001 to 60")
}

/// `render --width`, `--height`: 16 to 8192 pixels.
#[cfg(feature = "gui")]
pub(crate) fn parse_pixels(s: &str) -> Result<u32, String> {
    whole(s, 16, 8192, " (pixels)").map(|v| v as u32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_clap_definition_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }

    #[test]
    fn ranges_include_their_ends_and_refuse_the_rest() {
        assert_eq!(parse_steps("1"), Ok(1));
        assert_eq!(parse_steps("1000000"), Ok(MAX_STEPS));
        for bad in ["0", "1000001", "-1", "1.5", "x"] {
            assert!(parse_steps(bad).unwrap_err().contains("1 to 1000000"));
        }
        assert_eq!(parse_dt("1e-6"), Ok(1e-6));
        assert_eq!(parse_dt("0.1"), Ok(0.1));
        for bad in ["0", "9e-7", "0.11", "nan", "inf"] {
            assert!(parse_dt(bad).is_err(), "{bad}");
        }
    }
}
