//! `gaitlab run`: simulate one configuration, print the per-joint table, and write the
//! CSV and the JSON summary when asked.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};

use super::load_valid;
use crate::export::{self, Summary};
use crate::sim::{Config, JOINT_NAMES, N, ValidConfig};

#[derive(clap::Args, Debug, Default)]
pub(crate) struct RunArgs {
    /// A built-in preset: case1, case2-ctc, case2-smc, case2-smc-sign.
    #[arg(long, conflicts_with = "config")]
    pub preset: Option<String>,
    /// A TOML configuration file (see `gaitlab preset case1`).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Number of steps to walk, 1 to 1000000 (overrides the configuration).
    #[arg(long, value_parser = super::parse_steps)]
    pub steps: Option<usize>,
    /// RK4 time step in seconds, 1e-6 to 0.1 (overrides the configuration).
    #[arg(long, value_parser = super::parse_dt)]
    pub dt: Option<f64>,
    /// Write one row per time step to this CSV file.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write the metrics and the parameters used to this JSON file.
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// Add effort columns to the CSV: pow0..4 (τ q̇, W), sat0..4 (at the limit), fric0..4.
    #[arg(long)]
    pub effort: bool,
    /// Judge whether a real foot would hold the run: CSV columns grf_x, grf_y
    /// (the ground's force on the stance foot, N), friction_ratio (|F_x|/F_y) and cop_x
    /// (centre of pressure, m ahead of the ankle); the summary's `feasibility` gives how
    /// often the foot would lift, slip or tip, each worst case and its time (the foot
    /// and ground: the preset's [feasibility] table).
    #[arg(long)]
    pub feasibility: bool,
}

/// The configuration the command runs, its flags applied, validated.
pub(crate) fn configure(args: &RunArgs) -> Result<(Config, ValidConfig)> {
    let base = load_valid(args.preset.as_deref(), args.config.as_ref())?;
    let mut config = base.config().clone();
    if let Some(steps) = args.steps {
        config.simulation.steps = steps;
    }
    if let Some(dt) = args.dt {
        config.simulation.dt_s = dt;
    }
    // the model and the gait as the file's checks built them: only run fields changed
    let valid = base
        .with_config(config.clone())
        .context("invalid parameters")?;
    Ok((config, valid))
}

/// Runs the command; exit code 2 when the run stopped early (diverged or fell).
pub(crate) fn run(args: RunArgs) -> Result<ExitCode> {
    let (config, valid) = configure(&args)?;
    super::warn_if_gait_not_periodic(valid.gait(), "run");
    // an output that cannot be written is refused before the run, not after it
    let summary_file = match &args.summary {
        Some(path) => Some(export::AtomicFile::create(path).context("cannot write the summary")?),
        None => None,
    };
    // streamed: the CSV is written as the run goes, the summary accumulates online
    let (stats, end) =
        export::run_to_files_with(&valid, args.csv.as_deref(), args.effort, args.feasibility)?;
    let summary = Summary::of_run(&config, &stats, &end, args.feasibility);
    print_table(&config, &summary);
    if let Some(h) = &summary.hardware {
        print_hardware(h);
    }
    if let Some(f) = &summary.feasibility {
        print_feasibility(f);
    }
    if let Some(g) = &summary.ground {
        match g.fell_at_s {
            Some(_) => println!("foot on the ground: {}", summary.outcome),
            None => println!("foot on the ground: it held every step"),
        }
        println!(
            "  the sole limited the ankle torque in {} of {} samples",
            g.limited_samples, summary.metrics.samples
        );
    }
    if let Some(check) = &summary.gait {
        println!("measured gait, with the stance ankle pinned:");
        super::gait::print_check_numbers(check);
    }
    if let (Some(mut file), Some(path)) = (summary_file, &args.summary) {
        use std::io::Write;
        file.write_all(summary.to_json().as_bytes())
            .map_err(anyhow::Error::from)
            .and_then(|()| file.commit())
            .with_context(|| format!("writing summary {}", path.display()))?;
    }
    if let Some(e) = &end.error {
        eprintln!("error: {e}");
        return Ok(ExitCode::from(2));
    }
    Ok(ExitCode::SUCCESS)
}

fn print_table(config: &Config, s: &Summary) {
    println!(
        "{} | disturbance {} | {} step(s), dt = {} s, {} samples, t = {:.3} s | {}",
        config.controller.label(),
        if config.disturbance.enabled {
            "on"
        } else {
            "off"
        },
        s.steps,
        s.dt_s,
        s.metrics.samples,
        s.duration_s,
        s.outcome
    );
    println!(
        "{:<12} {:>12} {:>12} {:>14} {:>12}",
        "joint", "max|e| deg", "RMS e deg", "max|tau| N·m", "final e deg"
    );
    let m = &s.metrics;
    for i in 0..N {
        println!(
            "{:<12} {:>12.4} {:>12.4} {:>14.2} {:>12.4}",
            JOINT_NAMES[i],
            m.max_abs_error_rad[i].to_degrees(),
            m.rms_error_rad[i].to_degrees(),
            m.max_abs_torque_nm[i],
            m.final_error_rad[i].to_degrees()
        );
    }
    println!(
        "hip x: {:.4} -> {:.4} m (walked {:.4} m)",
        s.hip_x_start_m,
        s.hip_x_end_m,
        s.hip_x_end_m - s.hip_x_start_m
    );
}

/// A sampled run's motors: peak speed and power per joint, and the envelope.
fn print_hardware(h: &export::HardwareReport) {
    let f = &h.figures;
    let peak = |v: &[f64; N]| {
        v.iter()
            .map(|x| format!("{x:.1}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    println!(
        "hardware: {} Hz ({} integrator steps a period), delay {} s; peak |dq/dt| [rad/s] {}; \
         peak |P| [W] {}",
        h.rate_hz,
        h.period_steps,
        h.delay_s,
        peak(&f.peak_speed_radps),
        peak(&f.peak_power_w)
    );
    let outside: usize = f.samples_outside_envelope.iter().sum();
    if outside > 0 {
        println!(
            "  outside the motor envelope: {:?} samples per joint, first at t = {:.3} s",
            f.samples_outside_envelope,
            f.first_outside_envelope_s.unwrap_or(f64::NAN)
        );
    }
}

fn print_feasibility(f: &export::FeasibilityReport) {
    let s = &f.summary;
    let p = &f.params;
    println!(
        "feasibility (mu = {}, sole {} m behind to {} m ahead of the ankle): the foot would lift in {:.1}%, slip in {:.1}%, tip in {:.1}% of the samples ({:.1}% infeasible)",
        p.friction_coefficient,
        p.heel_m,
        p.toe_m,
        f.lift_fraction * 100.0,
        f.slip_fraction * 100.0,
        f.tip_fraction * 100.0,
        f.infeasible_fraction * 100.0
    );
    println!(
        "  lowest F_y {:.1} N at t = {:.3} s; highest |F_x|/F_y {:.3} at t = {:.3} s; CoP {:.3} to {:.3} m, {} {:.3} m at t = {:.3} s",
        s.min_grf_y_n.value,
        s.min_grf_y_n.t_s,
        s.max_friction_ratio.value,
        s.max_friction_ratio.t_s,
        s.cop_min_m,
        s.cop_max_m,
        if s.max_cop_overhang_m.value > 0.0 {
            "farthest outside the sole"
        } else {
            "always on the sole, closest to an edge"
        },
        s.max_cop_overhang_m.value.abs(),
        s.max_cop_overhang_m.t_s
    );
}
