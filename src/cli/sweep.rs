//! `gaitlab sweep`: a gain map, one run per cell of a grid of one or two parameters,
//! on every core; and `gaitlab sweep merge`, which joins the parts of a sharded sweep.
//! The grid, the CSV and the shards are [`crate::sweep`]'s.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::{Context, Result};
use rayon::prelude::*;

use super::{UsageError, batch, load_config};
use crate::export::AtomicFile;
use crate::sweep::{self, Axis, METRICS, Shard, Status, Sweep};

#[derive(clap::Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub(crate) struct SweepArgs {
    #[command(subcommand)]
    pub merge: Option<SweepCommand>,
    /// A built-in preset: case1, case2-ctc, case2-smc, case2-smc-sign.
    #[arg(long, conflicts_with = "config")]
    pub preset: Option<String>,
    /// A TOML configuration file (see `gaitlab preset case1`).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// The swept parameter, KEY=FROM:TO:N: N points (1 to 1000) from FROM to TO
    /// inclusive. KEY is the field's path in the preset file: controller.k (every
    /// joint), controller.lambda[3] (one joint), gait.step_length_m,
    /// plant.payload_kg, disturbance.amplitude_nm, ...
    #[arg(long = "x", value_name = "KEY=FROM:TO:N", value_parser = Axis::parse, required = true)]
    pub x: Option<Axis>,
    /// A second parameter, KEY=FROM:TO:N, for a 2-D map (rows of the CSV: y outer,
    /// x inner). At most 1000000 cells in all.
    #[arg(long = "y", value_name = "KEY=FROM:TO:N", value_parser = Axis::parse)]
    pub y: Option<Axis>,
    /// Steps each cell walks, 1 to 1000000 (overrides the configuration).
    #[arg(long, value_parser = super::parse_steps)]
    pub steps: Option<usize>,
    /// The metric that colours the PNG: rms_e0..rms_e4, rms_e, max_abs_e, rms_tau,
    /// chatter, peak_power, energy.
    #[arg(long, default_value = sweep::DEFAULT_METRIC, value_parser = parse_metric)]
    pub metric: String,
    /// The CSV to write: one row per cell (see the user guide, docs/src/headless.md, "Gain maps").
    #[arg(long, required = true)]
    pub csv: Option<PathBuf>,
    /// Also draw the map to this PNG (builds with the `gui` feature); not with --shard
    /// (draw it with `sweep merge`).
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Width of the PNG in pixels, 16 to 8192.
    #[arg(long, default_value_t = 1200, value_parser = parse_pixels)]
    pub width: u32,
    /// Height of the PNG in pixels, 16 to 8192.
    #[arg(long, default_value_t = 900, value_parser = parse_pixels)]
    pub height: u32,
    /// Run only part K of N (K from 1 to N): the cells whose index modulo N is K − 1.
    /// Each part's CSV starts with a comment line naming the part; join the parts
    /// with `gaitlab sweep merge`.
    #[arg(long, value_name = "K/N", value_parser = Shard::parse)]
    pub shard: Option<Shard>,
}

#[derive(clap::Subcommand, Debug)]
pub(crate) enum SweepCommand {
    /// Join the CSVs of `sweep --shard K/N` (every part, once) into exactly the CSV the
    /// unsharded sweep writes.
    Merge(MergeArgs),
}

#[derive(clap::Args, Debug)]
pub(crate) struct MergeArgs {
    /// The parts, in any order.
    #[arg(required = true, value_name = "PART.csv")]
    pub parts: Vec<PathBuf>,
    /// The merged CSV.
    #[arg(long)]
    pub csv: PathBuf,
    /// Also draw the map to this PNG (builds with the `gui` feature).
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// The metric that colours the PNG (as for `sweep`).
    #[arg(long, default_value = sweep::DEFAULT_METRIC, value_parser = parse_metric)]
    pub metric: String,
    /// Width of the PNG in pixels, 16 to 8192.
    #[arg(long, default_value_t = 1200, value_parser = parse_pixels)]
    pub width: u32,
    /// Height of the PNG in pixels, 16 to 8192.
    #[arg(long, default_value_t = 900, value_parser = parse_pixels)]
    pub height: u32,
}

fn parse_metric(s: &str) -> Result<String, String> {
    if sweep::metric_unit(s).is_some() {
        Ok(s.to_string())
    } else {
        Err(format!(
            "must be one of {}",
            METRICS.map(|m| m.0).join(", ")
        ))
    }
}

fn parse_pixels(s: &str) -> Result<u32, String> {
    super::whole(s, 16, 8192, " (pixels)").map(|v| v as u32)
}

/// What `sweep` runs, checked: the grid and the part of it.
pub(crate) struct Plan {
    sweep: Sweep,
    shard: Option<Shard>,
}

/// Every check of the command, before any work.
pub(crate) fn configure(args: &SweepArgs) -> Result<Option<Plan>> {
    if let Some(SweepCommand::Merge(m)) = &args.merge {
        batch::check_png(m.png.as_ref())?;
        return Ok(None);
    }
    batch::check_png(args.png.as_ref())?;
    let usage = |m: String| anyhow::Error::from(UsageError(m));
    let x = args
        .x
        .clone()
        .ok_or_else(|| usage("--x is required".into()))?;
    if args.csv.is_none() {
        return Err(usage("--csv is required".into()));
    }
    let mut config = load_config(args.preset.as_deref(), args.config.as_ref())?;
    if let Some(steps) = args.steps {
        config.simulation.steps = steps;
    }
    config.validated().context("invalid parameters")?;
    // a gain the law ignores gives a flat map: said, not refused (it may be the point)
    let keys = [
        ("--x", Some(&x.key)),
        ("--y", args.y.as_ref().map(|y| &y.key)),
    ];
    for (flag, key) in keys {
        if let Some(why) = key.and_then(|k| crate::config_keys::unused_gain(&config, k)) {
            eprintln!("warning: {flag}: {why}");
        }
    }
    let sweep = Sweep::new(&config, x, args.y.clone()).map_err(|e| usage(e.to_string()))?;
    if let Some(shard) = args.shard {
        if shard.n > sweep.cells() {
            return Err(usage(format!(
                "--shard: {} parts of {} cells would leave some parts empty; use at most {} parts",
                shard.n,
                sweep.cells(),
                sweep.cells()
            )));
        }
        if args.png.is_some() {
            return Err(usage(
                "--png: a part has only some cells; draw the map with `gaitlab sweep merge ... --png`"
                    .into(),
            ));
        }
    }
    Ok(Some(Plan {
        sweep,
        shard: args.shard,
    }))
}

/// Runs one cell: its row and whether it was ok; None when stopped before it ended.
fn run_cell(sweep: &Sweep, cell: usize, stop: &AtomicBool) -> Option<(String, Status)> {
    let r = sweep::run_cell(sweep, cell, stop)?;
    Some((sweep.row(cell, r.metrics.as_ref(), r.status), r.status))
}

/// Runs the command: exit 0, or 130 when Ctrl+C stopped it (the CSV then holds the
/// finished cells, in cell order, below a first line `# interrupted: ...`).
pub(crate) fn sweep(args: SweepArgs) -> Result<ExitCode> {
    if let Some(SweepCommand::Merge(m)) = args.merge {
        return merge(m);
    }
    let plan = configure(&args)?.expect("not merge");
    let csv_path = args.csv.as_ref().expect("checked");
    // outputs that cannot be written are refused before the work
    let csv_file = AtomicFile::create(csv_path).context("cannot write the CSV")?;
    let png_file = match &args.png {
        Some(p) => Some(AtomicFile::create(p).context("cannot write the PNG")?),
        None => None,
    };
    let stop = batch::stop_on_ctrl_c("sweep");
    let sweep = &plan.sweep;
    let shard = plan.shard.unwrap_or(Shard::ALL);
    let cells: Vec<usize> = shard.cells(sweep.cells()).collect();
    let bar = batch::progress_bar(cells.len(), "cells");
    let start = Instant::now();
    let results: Vec<Option<(String, Status)>> = cells
        .par_iter()
        .map(|&cell| {
            let r = run_cell(sweep, cell, &stop);
            if r.is_some() {
                bar.inc(1);
            }
            r
        })
        .collect();
    let wall = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let done = results.iter().flatten().count();
    let ok = results
        .iter()
        .flatten()
        .filter(|(_, s)| *s == Status::Ok)
        .count();
    let interrupted = (done < cells.len()).then(|| {
        format!(
            "stopped by Ctrl+C; {done} of the {} cells of this run are below, in cell order, the others are missing",
            cells.len()
        )
    });
    let rows: Vec<String> = results.into_iter().flatten().map(|(r, _)| r).collect();
    let part = plan.shard.map(|s| sweep.part_info(s));
    let text = sweep::csv_text(
        &sweep.header(),
        &rows,
        part.as_ref(),
        interrupted.as_deref(),
    );
    batch::write_file(csv_file, csv_path, text.as_bytes())?;
    if let (Some(file), Some(path)) = (png_file, &args.png) {
        if interrupted.is_some() {
            eprintln!("the PNG is not drawn: the sweep was interrupted");
        } else {
            let png = draw(
                &sweep.header(),
                &rows,
                sweep.x(),
                sweep.y(),
                &args.metric,
                (args.width, args.height),
            )?;
            batch::write_file(file, path, &png)?;
        }
    }
    let shard_note = plan
        .shard
        .map(|s| format!(" (part {}/{} of {})", s.k, s.n, sweep.cells()))
        .unwrap_or_default();
    if let Some(why) = &interrupted {
        eprintln!("interrupted: {why}");
    }
    println!(
        "sweep: {done} cells{shard_note}, {ok} ok, {} failed, in {wall:.3} s wall on {} threads -> {}",
        done - ok,
        rayon::current_num_threads(),
        csv_path.display()
    );
    Ok(if interrupted.is_some() {
        ExitCode::from(batch::INTERRUPTED)
    } else {
        ExitCode::SUCCESS
    })
}

fn merge(args: MergeArgs) -> Result<ExitCode> {
    batch::check_png(args.png.as_ref())?;
    let csv_file = AtomicFile::create(&args.csv).context("cannot write the CSV")?;
    let png_file = match &args.png {
        Some(p) => Some(AtomicFile::create(p).context("cannot write the PNG")?),
        None => None,
    };
    let mut parts = Vec::with_capacity(args.parts.len());
    for p in &args.parts {
        let text =
            std::fs::read_to_string(p).with_context(|| format!("cannot read {}", p.display()))?;
        parts.push((p.display().to_string(), text));
    }
    let merged = sweep::merge(&parts).map_err(|e| UsageError(format!("sweep merge: {e}")))?;
    batch::write_file(csv_file, &args.csv, merged.csv().as_bytes())?;
    if let (Some(file), Some(path)) = (png_file, &args.png) {
        let png = draw(
            &merged.header,
            &merged.rows,
            &merged.x,
            merged.y.as_ref(),
            &args.metric,
            (args.width, args.height),
        )?;
        batch::write_file(file, path, &png)?;
    }
    println!(
        "merged {} parts, {} cells -> {}",
        parts.len(),
        merged.rows.len(),
        args.csv.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// The map's PNG bytes.
#[cfg(feature = "gui")]
fn draw(
    header: &str,
    rows: &[String],
    x: &Axis,
    y: Option<&Axis>,
    metric: &str,
    size: (u32, u32),
) -> Result<Vec<u8>> {
    let values = sweep::metric_values(header, rows, metric).map_err(anyhow::Error::msg)?;
    crate::report::sweep_map::draw(&crate::report::sweep_map::Map {
        x,
        y,
        metric,
        unit: sweep::metric_unit(metric).unwrap_or(""),
        values: &values,
        size,
    })
}

#[cfg(not(feature = "gui"))]
fn draw(
    _: &str,
    _: &[String],
    _: &Axis,
    _: Option<&Axis>,
    _: &str,
    _: (u32, u32),
) -> Result<Vec<u8>> {
    Err(UsageError("--png: this build cannot draw".into()).into())
}
