//! `gaitlab tune`: a particle swarm searches the given fields' ranges for the lowest
//! weighted sum of summary metrics, on every core, and writes the best configuration
//! as a preset, with the search's convergence (CSV, and a PNG in `gui` builds). The
//! search itself is [`crate::tune`]'s.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::{Context, Result};

use super::{UsageError, batch, load_config};
use crate::export::AtomicFile;
use crate::tune::{self, Bound, Evaluation, Objective, Tuning};

#[derive(clap::Args, Debug)]
pub(crate) struct TuneArgs {
    /// A built-in preset: case1, case2-ctc, case2-smc, case2-smc-sign.
    #[arg(long, conflicts_with = "config")]
    pub preset: Option<String>,
    /// A TOML configuration file (see `gaitlab preset case1`).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// The fields to tune, KEY[,KEY...]: their paths in the preset file, e.g.
    /// controller.k,controller.lambda (an array without [i] sets every joint to one
    /// value; controller.lambda[3] one joint). At most 32.
    #[arg(
        long,
        value_name = "KEY[,KEY...]",
        value_delimiter = ',',
        required = true
    )]
    pub params: Vec<String>,
    /// The range of a tuned field, KEY=LO:HI (LO < HI), repeatable. Without it a
    /// field's range is 0.1x to 10x its base value (a base value of 0 needs --bounds).
    /// A positive range is searched on a log scale.
    #[arg(long, value_name = "KEY=LO:HI", value_parser = Bound::parse)]
    pub bounds: Vec<Bound>,
    /// What to minimise, METRIC=WEIGHT[,METRIC=WEIGHT...] (weights >= 0): the sum of
    /// weight x metric, the metrics those of `sweep` (rms_e0..rms_e4, rms_e,
    /// max_abs_e, rms_tau, chatter, peak_power, energy).
    #[arg(long, value_name = "METRIC=WEIGHT,...", default_value = tune::DEFAULT_OBJECTIVE, value_parser = Objective::parse)]
    pub objective: Objective,
    /// Evaluations (runs), 1 to 100000: a swarm of a tenth of them (4 to 40 particles)
    /// for as many whole generations as fit.
    #[arg(long, default_value_t = tune::DEFAULT_BUDGET, value_parser = tune::parse_budget)]
    pub budget: usize,
    /// The swarm's random seed: the same seed gives the same result, on any number of
    /// threads.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Steps each run walks, 1 to 1000000 (overrides the configuration; the tuned
    /// preset keeps it).
    #[arg(long, value_parser = super::parse_steps)]
    pub steps: Option<usize>,
    /// The tuned preset to write (TOML): `gaitlab run --config` it to reproduce the best.
    #[arg(long, required = true)]
    pub out: Option<PathBuf>,
    /// The convergence CSV (default: beside --out, NAME.convergence.csv).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// The convergence PNG (default in `gui` builds: beside --out,
    /// NAME.convergence.png; a build without `gui` refuses the flag).
    #[arg(long)]
    pub png: Option<PathBuf>,
}

/// What `tune` runs and writes, checked.
pub(crate) struct Plan {
    tuning: Tuning,
    out: PathBuf,
    csv: PathBuf,
    png: Option<PathBuf>,
    source: String,
}

/// `DIR/NAME.toml` → `DIR/NAME.convergence.EXT`.
fn beside(out: &Path, ext: &str) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "tuned".into());
    out.with_file_name(format!("{stem}.convergence.{ext}"))
}

/// Every check of the command, before any work.
pub(crate) fn configure(args: &TuneArgs) -> Result<Plan> {
    batch::check_png(args.png.as_ref())?;
    let out = args
        .out
        .clone()
        .ok_or_else(|| UsageError("--out is required".into()))?;
    let mut config = load_config(args.preset.as_deref(), args.config.as_ref())?;
    if let Some(steps) = args.steps {
        config.simulation.steps = steps;
    }
    config.validated().context("invalid parameters")?;
    let keys: Vec<String> = args.params.iter().map(|k| k.trim().to_string()).collect();
    let tuning = Tuning::new(
        &config,
        &keys,
        &args.bounds,
        args.objective.clone(),
        args.budget,
        args.seed,
    )
    .map_err(|e| UsageError(e.to_string()))?;
    for key in &keys {
        if let Some(why) = crate::config_keys::unused_gain(&config, key) {
            eprintln!("warning: --params: {why}");
        }
    }
    let csv = args.csv.clone().unwrap_or_else(|| beside(&out, "csv"));
    let png = match &args.png {
        Some(p) => Some(p.clone()),
        None if cfg!(feature = "gui") => Some(beside(&out, "png")),
        None => None,
    };
    let outputs = [Some(&out), Some(&csv), png.as_ref()];
    for (i, a) in outputs.iter().enumerate() {
        if a.is_some() && outputs[..i].contains(a) {
            return Err(UsageError(format!(
                "--out, --csv and --png must be different files ({} is given twice)",
                a.map_or(String::new(), |p| p.display().to_string())
            ))
            .into());
        }
    }
    let source = match (&args.preset, &args.config) {
        (Some(name), _) => format!("preset {name}"),
        (None, Some(path)) => format!("config {}", path.display()),
        (None, None) => "preset case1".into(),
    };
    Ok(Plan {
        tuning,
        out,
        csv,
        png,
        source,
    })
}

fn describe(tuning: &Tuning, e: &Evaluation) -> String {
    tuning
        .params()
        .iter()
        .zip(&e.values)
        .map(|(p, v)| format!("{} = {v}", p.key))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Runs the command: exit 0; 130 when Ctrl+C stopped it (the best so far is written,
/// the CSV begins `# interrupted: ...`); 2 when no evaluation was feasible.
pub(crate) fn tune(args: TuneArgs) -> Result<ExitCode> {
    let plan = configure(&args)?;
    let tuning = &plan.tuning;
    // outputs that cannot be written are refused before the work
    let out_file = AtomicFile::create(&plan.out).context("cannot write the tuned preset")?;
    let csv_file = AtomicFile::create(&plan.csv).context("cannot write the convergence CSV")?;
    let png_file = match &plan.png {
        Some(p) => Some(AtomicFile::create(p).context("cannot write the convergence PNG")?),
        None => None,
    };
    let stop = batch::stop_on_ctrl_c("tuning");
    let budget = tuning.budget();
    let bar = batch::progress_bar(budget.evaluations(), "evaluations");
    let start = Instant::now();
    let outcome = tuning.run(&stop, &|_| bar.inc(1));
    let wall = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    batch::write_file(csv_file, &plan.csv, tuning.csv(&outcome).as_bytes())?;
    let feasible = outcome.evaluations.iter().filter(|e| e.feasible()).count();
    println!(
        "tune: {} evaluations ({} particles x {} generations), {feasible} feasible, in {wall:.3} s wall on {} threads -> {}",
        outcome.evaluations.len(),
        budget.particles,
        budget.generations,
        rayon::current_num_threads(),
        plan.csv.display()
    );
    let base = match outcome.evaluations.first() {
        Some(e) if tuning.base_values().as_ref() == Some(&e.values) => Some(e.clone()),
        _ => tuning.evaluate_base(&AtomicBool::new(false)),
    };
    if let Some(b) = &base {
        let value = if b.feasible() {
            b.objective.to_string()
        } else {
            format!("infeasible ({})", b.verdict.label())
        };
        println!(
            "base objective ({}, {}): {value}",
            tuning.objective().spec(),
            plan.source
        );
    }
    let Some(best) = outcome.best() else {
        if outcome.interrupted {
            eprintln!("interrupted: no feasible evaluation yet; no preset written");
            return Ok(ExitCode::from(batch::INTERRUPTED));
        }
        return Err(UsageError(format!(
            "none of the {} evaluations was feasible (each failed or reached a torque limit: see the status column of {}); narrow --bounds toward gains that walk, or raise actuators.torque_limit_nm",
            outcome.evaluations.len(),
            plan.csv.display()
        ))
        .into());
    };
    let preset = tuning
        .preset_text(best, &plan.source)
        .map_err(anyhow::Error::msg)?;
    batch::write_file(out_file, &plan.out, preset.as_bytes())?;
    println!(
        "best objective: {} at evaluation {}: {} -> {}",
        best.objective,
        best.index,
        describe(tuning, best),
        plan.out.display()
    );
    if outcome.interrupted {
        eprintln!(
            "interrupted: stopped by Ctrl+C after {} evaluations; the best so far is written (no PNG)",
            outcome.evaluations.len()
        );
        return Ok(ExitCode::from(batch::INTERRUPTED));
    }
    if let (Some(file), Some(path)) = (png_file, &plan.png) {
        let png = draw(tuning, &outcome)?;
        batch::write_file(file, path, &png)?;
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(feature = "gui")]
fn draw(tuning: &Tuning, outcome: &tune::Outcome) -> Result<Vec<u8>> {
    crate::report::convergence::draw(tuning, outcome, (1200, 900))
}

#[cfg(not(feature = "gui"))]
fn draw(_: &Tuning, _: &tune::Outcome) -> Result<Vec<u8>> {
    Err(UsageError("--png: this build cannot draw".into()).into())
}
