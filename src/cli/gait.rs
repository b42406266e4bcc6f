//! `gaitlab gait`: a measured human gait (clinical joint angles over one cycle)
//! checked against the pinned-foot model, imported into a preset, and any gait of the
//! model exported in the same clinical format ([`crate::sim::measured`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};

use super::UsageError;
use crate::export::write_atomically;
use crate::sim::gait_check::GaitCheck;
use crate::sim::measured::{GaitTable, parse_gait_csv, write_gait_csv};
use crate::sim::{Config, JOINT_NAMES, N};

/// The subcommands.
#[derive(clap::Subcommand, Debug)]
pub(crate) enum GaitCommand {
    /// What a measured gait asks of the model pinned at its stance ankle (no
    /// simulation): the swing ankle's height (penetration, clearance, at the switch),
    /// the step and the hip heights the angles make with the model's links, the torques
    /// and the ground's force with perfect tracking.
    #[command(
        after_help = "Example: gaitlab gait check assets/gaits/schwartz2008-free.csv\n\nExit code 0: no warning; 1: warnings (printed); 2: a file or flag that cannot be used."
    )]
    Check(CheckArgs),
    /// Write a preset that walks a measured gait: the samples in [gait.table], T_c half
    /// the cycle time, the walk starting on the gait.
    #[command(
        after_help = "Example: gaitlab gait import assets/gaits/schwartz2008-free.csv --base case2-smc --out person.toml && gaitlab run --config person.toml"
    )]
    Import(ImportArgs),
    /// Write any gait of the model (the paper's included) as one leg's clinical joint
    /// angles over one cycle, the format `gait import` reads.
    #[command(after_help = "Example: gaitlab gait export --preset case1 --csv paper-gait.csv")]
    Export(ExportArgs),
}

/// A gait file and where its cycle time and model come from.
#[derive(clap::Args, Debug, Default)]
pub(crate) struct GaitFileArgs {
    /// The CSV: a header naming cycle_pct, hip_flexion_deg, knee_flexion_deg (and
    /// optionally ankle_dorsiflexion_deg, pelvis_tilt_deg, trunk_tilt_deg), one row per
    /// sample from heel strike (0 %) to the next (100 %).
    pub file: PathBuf,
    /// The cycle time, s (0 to 10); wins over the file's `# cycle_s = …` line.
    #[arg(long = "cycle-s")]
    pub cycle_s: Option<f64>,
    /// The preset the gait goes into: a built-in's name (case1, case2-ctc, case2-smc,
    /// case2-smc-sign) or a TOML file (default case1): its model, controller, foot.
    #[arg(long)]
    pub base: Option<String>,
}

#[derive(clap::Args, Debug, Default)]
pub(crate) struct CheckArgs {
    #[command(flatten)]
    pub input: GaitFileArgs,
    /// Print the check as JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(clap::Args, Debug, Default)]
pub(crate) struct ImportArgs {
    #[command(flatten)]
    pub input: GaitFileArgs,
    /// The preset to write (TOML).
    #[arg(long)]
    pub out: PathBuf,
}

#[derive(clap::Args, Debug, Default)]
pub(crate) struct ExportArgs {
    /// A built-in preset: case1, case2-ctc, case2-smc, case2-smc-sign.
    #[arg(long, conflicts_with = "config", required_unless_present = "config")]
    pub preset: Option<String>,
    /// A TOML configuration file.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// The CSV to write.
    #[arg(long)]
    pub csv: PathBuf,
    /// Samples over the cycle, 0 % to 100 % (21 to 10,000).
    #[arg(long, default_value_t = 201, value_parser = parse_samples)]
    pub samples: usize,
}

fn parse_samples(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(n) if (21..=10_000).contains(&n) => Ok(n),
        _ => Err("must be a whole number of samples from 21 to 10000".into()),
    }
}

/// The base preset of `--base`: a built-in's name, else a file.
fn base_config(base: Option<&str>) -> Result<Config> {
    match base {
        None => Ok(Config::preset("case1")?),
        Some(name) if crate::sim::config::preset_source(name).is_some() => {
            Ok(Config::preset(name)?)
        }
        Some(path) => {
            let bytes = std::fs::read(path).map_err(|e| {
                UsageError(format!(
                    "--base {path}: neither a preset (case1, case2-ctc, case2-smc, case2-smc-sign) \
                     nor a file that can be read ({e})"
                ))
            })?;
            Config::from_toml_bytes(&bytes)
                .map_err(|e| UsageError(format!("--base {path}: {e}")).into())
        }
    }
}

/// The file read and checked, and the base preset walking it: every error a
/// [`UsageError`] (exit code 2) that names the file, and its line and column.
pub(crate) fn configure(args: &GaitFileArgs) -> Result<(GaitTable, Config)> {
    let path = args.file.display();
    let bytes =
        std::fs::read(&args.file).map_err(|e| UsageError(format!("cannot read {path}: {e}")))?;
    let file =
        parse_gait_csv(&bytes, args.cycle_s).map_err(|e| UsageError(format!("{path}: {e}")))?;
    let base = base_config(args.base.as_deref())?;
    let config = base
        .walking_table(&file)
        .map_err(|e| UsageError(format!("{path}: the model cannot walk it: {e}")))?;
    Ok((file, config))
}

/// Checks of a command's flags alone ([`super::Cli::check`]).
pub(crate) fn check_args(command: &GaitCommand) -> Result<()> {
    match command {
        GaitCommand::Check(a) => configure(&a.input).map(|_| ()),
        GaitCommand::Import(a) => configure(&a.input).map(|_| ()),
        GaitCommand::Export(a) => export_config(a).map(|_| ()),
    }
}

/// Runs a subcommand.
pub(crate) fn gait(command: GaitCommand) -> Result<ExitCode> {
    match command {
        GaitCommand::Check(args) => check(&args),
        GaitCommand::Import(args) => import(&args),
        GaitCommand::Export(args) => export(&args),
    }
}

/// The check of a configuration's gait.
pub(crate) fn check_of(config: &Config) -> Result<GaitCheck> {
    let model = config.model.build()?;
    let gait = config.gait.build(&model)?;
    Ok(GaitCheck::of(&gait, &model, &config.feasibility))
}

fn check(args: &CheckArgs) -> Result<ExitCode> {
    let (file, config) = configure(&args.input)?;
    let report = check_of(&config)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_check(&args.input.file, &file, &report);
    }
    Ok(if report.warnings.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// The check as text: the numbers, then the warnings.
pub(crate) fn print_check(path: &Path, table: &GaitTable, c: &GaitCheck) {
    println!(
        "{}: {} samples, cycle {} s (one model step T_c = {} s)",
        path.display(),
        table.len(),
        table.cycle_s,
        c.step_period_s
    );
    print_check_numbers(c);
}

/// The numbers and warnings of a check (shared with `run`).
pub(crate) fn print_check_numbers(c: &GaitCheck) {
    let cm = |m: f64| 100.0 * m;
    println!(
        "step length {:.3} m (the swing ankle travels {:.3} m); hip height {:.3} to {:.3} m; hip x {:+.3} -> {:+.3} m",
        c.step_length_m,
        c.swing_travel_m,
        c.hip_height_range_m[0],
        c.hip_height_range_m[1],
        c.hip_travel_m[0],
        c.hip_travel_m[1]
    );
    let low = &c.lowest_swing_ankle;
    let high = &c.highest_swing_ankle;
    println!(
        "swing ankle: {:+.1} cm at the start, {:+.1} cm at mid-swing, highest {:+.1} cm at {:.0} % of its cycle, lowest {:+.1} cm at {:.0} % (penetration {:.1} cm), {:+.1} cm at the switch",
        cm(c.start_height_m),
        cm(c.mid_swing_clearance_m),
        cm(high.height_m),
        high.swing_cycle_pct,
        cm(low.height_m),
        low.swing_cycle_pct,
        cm(c.penetration_m),
        cm(c.switch_height_m)
    );
    println!("peak torque with perfect tracking:");
    for j in 0..N {
        println!("  {:<12} {:>9.1} N·m", JOINT_NAMES[j], c.peak_torque_nm[j]);
    }
    let f = &c.feasibility;
    let [lift, slip, tip, any] = f.fractions();
    println!(
        "ground under the desired motion: lifts {:.0} %, slips {:.0} %, tips {:.0} % of the step ({:.0} % infeasible); lowest F_y {:.0} N, highest |F_x|/F_y {:.2}, CoP {:+.3} to {:+.3} m",
        100.0 * lift,
        100.0 * slip,
        100.0 * tip,
        100.0 * any,
        f.min_grf_y_n.value,
        f.max_friction_ratio.value,
        f.cop_min_m,
        f.cop_max_m
    );
    for w in &c.warnings {
        println!("warning: {w}");
    }
}

fn import(args: &ImportArgs) -> Result<ExitCode> {
    let (file, config) = configure(&args.input)?;
    let mut config = config;
    if let Some(table) = config.gait.table.as_mut()
        && table.source.is_empty()
    {
        table.source = args
            .input
            .file
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
    }
    let report = check_of(&config)?;
    let head = format!(
        "# gaitlab: the measured gait of {} ({} samples, cycle {} s), imported by `gaitlab gait import`;\n\
         # [gait] source = \"table\" walks it, \"polynomial\" the paper's Section III gait.\n",
        args.input.file.display(),
        file.len(),
        file.cycle_s
    );
    write_atomically(
        &args.out,
        format!("{head}{}", config.to_toml_string()).as_bytes(),
    )
    .with_context(|| format!("writing {}", args.out.display()))?;
    println!(
        "wrote {} ({} samples, T_c = {} s)",
        args.out.display(),
        file.len(),
        config.gait.period_s()
    );
    for w in &report.warnings {
        println!("warning: {w}");
    }
    Ok(ExitCode::SUCCESS)
}

fn export_config(args: &ExportArgs) -> Result<Config> {
    let config = super::load_config(args.preset.as_deref(), args.config.as_ref())?;
    config.validated().context("invalid parameters")?;
    Ok(config)
}

fn export(args: &ExportArgs) -> Result<ExitCode> {
    let config = export_config(args)?;
    let model = config.model.build()?;
    let gait = config.gait.build(&model)?;
    let table = gait.clinical_table(args.samples);
    let what = match &config.gait.table {
        Some(t) if gait.measured().is_some() && !t.source.is_empty() => {
            format!("the measured gait of {}", t.source)
        }
        _ if gait.measured().is_some() => "a measured gait".to_string(),
        _ => "the paper's Section III gait (eq. 14-29)".to_string(),
    };
    let comments = [
        format!("gaitlab gait export: {what}, one leg's cycle: 0-50 % its stance, 50-100 % its swing"),
        "degrees; hip flexion = the thigh's forward angle from the vertical (no pelvis in the model), knee flexion = the knee's q".to_string(),
    ];
    let text = write_gait_csv(&table, &comments);
    write_atomically(&args.csv, text.as_bytes())
        .with_context(|| format!("writing {}", args.csv.display()))?;
    println!(
        "wrote {} ({} samples, cycle {} s)",
        args.csv.display(),
        table.len(),
        2.0 * gait.period()
    );
    Ok(ExitCode::SUCCESS)
}
