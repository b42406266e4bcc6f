//! `gaitlab compare`: run two or more configurations in lock step on one clock and
//! print one row per run; optionally one JSON summary and a CSV per run.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use serde::Serialize;

use super::load_config;
use crate::export::{self, Summary};
use crate::sim::{self, Config, ValidConfig};

#[derive(clap::Args, Debug)]
pub(crate) struct CompareArgs {
    /// A built-in preset to compare (repeat the flag for more).
    #[arg(long = "preset")]
    presets: Vec<String>,
    /// A TOML configuration to compare (repeat the flag for more).
    #[arg(long = "config")]
    configs: Vec<PathBuf>,
    /// Steps to walk, 1 to 1000000 (overrides every configuration).
    #[arg(long, value_parser = super::parse_steps)]
    steps: Option<usize>,
    /// Write every run's summary into one JSON file.
    #[arg(long)]
    summary: Option<PathBuf>,
    /// Write each run's CSV into this folder (LABEL.csv).
    #[arg(long)]
    csv_dir: Option<PathBuf>,
    /// Add the effort columns to the CSVs (see `run --effort`).
    #[arg(long)]
    effort: bool,
}

#[derive(Serialize)]
struct CompareReport {
    labels: Vec<String>,
    runs: Vec<Summary>,
}

/// Each run's label and configuration.
type Labelled = Vec<(String, Config)>;

/// The labelled configurations the command runs, `--steps` applied, validated.
pub(crate) fn configure(args: &CompareArgs) -> Result<(Labelled, Vec<ValidConfig>)> {
    let mut labelled: Vec<(String, Config)> = Vec::new();
    for p in &args.presets {
        labelled.push((p.clone(), load_config(Some(p), None)?));
    }
    for c in &args.configs {
        let label = c
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| c.display().to_string());
        labelled.push((label, load_config(None, Some(c))?));
    }
    if labelled.len() < 2 {
        bail!("give at least two configurations (--preset NAME or --config FILE, repeated)");
    }
    let mut valid = Vec::new();
    for (_, c) in labelled.iter_mut() {
        if let Some(steps) = args.steps {
            c.simulation.steps = steps;
        }
        valid.push(c.validated().context("invalid parameters")?);
    }
    Ok((labelled, valid))
}

/// Runs the command.
pub(crate) fn compare(args: CompareArgs) -> Result<ExitCode> {
    let (labelled, valid) = configure(&args)?;
    let configs: Vec<Config> = labelled.iter().map(|(_, c)| c.clone()).collect();
    for (label, c) in &labelled {
        super::warn_if_not_periodic(c, label);
    }
    // an output that cannot be written is refused before the runs, not after them
    let summary_file = match &args.summary {
        Some(path) => Some(export::AtomicFile::create(path).context("cannot write the summary")?),
        None => None,
    };
    if let Some(dir) = &args.csv_dir {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    // streamed, in lock step: each run's CSV is written as it goes
    let mut sinks = Vec::new();
    for (label, config) in &labelled {
        let csv = match &args.csv_dir {
            Some(dir) => {
                let file = export::AtomicFile::create(&dir.join(format!("{label}.csv")))?;
                let columns = export::Columns {
                    effort: args.effort,
                    feasibility: false,
                    estimates: config.controller.kind == sim::ControllerKind::Adaptive,
                    hardware: config.controller.is_sampled(),
                    foot: false,
                };
                Some(export::CsvSink::with(file, columns)?)
            }
            None => None,
        };
        sinks.push(CompareSink {
            csv,
            stats: sim::RunStats::for_config(config),
        });
    }
    let ends = sim::run_in_lock_step_streaming(&valid, &mut sinks).context("writing the CSVs")?;
    let mut summaries: Vec<Summary> = Vec::new();
    for ((c, sink), end) in configs.iter().zip(sinks).zip(&ends) {
        summaries.push(Summary::from_stats(
            c,
            &sink.stats,
            end.error.as_ref(),
            end.dt_s,
        ));
        if let Some(csv) = sink.csv {
            csv.finish().context("writing a CSV")?.commit()?;
        }
    }
    println!(
        "{:<20} {:<20} {:>9} {:>9} {:>9} {:>9} {:>9} {:>11} {:>11}  outcome",
        "run",
        "controller",
        "RMS e0°",
        "RMS e1°",
        "RMS e2°",
        "RMS e3°",
        "RMS e4°",
        "RMS τ N·m",
        "chatter N·m/s"
    );
    for ((label, c), s) in labelled.iter().zip(&summaries) {
        let m = &s.metrics;
        println!(
            "{:<20} {:<20} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>11.2} {:>11.0}  {}",
            label,
            c.controller.kind.label(),
            m.rms_error_rad[0].to_degrees(),
            m.rms_error_rad[1].to_degrees(),
            m.rms_error_rad[2].to_degrees(),
            m.rms_error_rad[3].to_degrees(),
            m.rms_error_rad[4].to_degrees(),
            m.effort.rms_torque_total_nm,
            m.effort.chattering_total_nm_per_s,
            s.outcome
        );
    }
    if let (Some(mut file), Some(path)) = (summary_file, &args.summary) {
        use std::io::Write;
        let report = CompareReport {
            labels: labelled.iter().map(|(l, _)| l.clone()).collect(),
            runs: summaries,
        };
        file.write_all(serde_json::to_string_pretty(&report)?.as_bytes())
            .map_err(anyhow::Error::from)
            .and_then(|()| file.commit())
            .with_context(|| format!("writing summary {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// One compared run's sink: its CSV (if asked for) and its summary's statistics.
struct CompareSink {
    csv: Option<export::CsvSink<export::AtomicFile>>,
    stats: sim::RunStats,
}

impl sim::SampleSink for CompareSink {
    fn on_sample(&mut self, s: &sim::Sample) -> std::io::Result<()> {
        if let Some(csv) = &mut self.csv {
            csv.on_sample(s)?;
        }
        self.stats.on_sample(s)
    }
    fn on_step_end(&mut self, end: &sim::StepEnd) -> std::io::Result<()> {
        self.stats.on_step_end(end)
    }
}
