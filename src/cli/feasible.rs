//! `gaitlab feasible-step`: the longest step whose gait a real foot could hold, under
//! the configuration's controller and foot ([`crate::sim::feasibility`]).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};

use super::load_config;
use crate::feasible_step::{longest_feasible_step, periodic_gait_config, run_feasibility};

#[derive(clap::Args, Debug, Default)]
pub(crate) struct FeasibleStepArgs {
    /// A built-in preset: case1, case2-ctc, case2-smc, case2-smc-sign.
    #[arg(long, conflicts_with = "config")]
    pub preset: Option<String>,
    /// A TOML configuration file (its [feasibility] table sets the foot).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Steps walked for each step length (1 to 20, default 2: the relabeling is
    /// crossed once).
    #[arg(long, default_value_t = 2, value_parser = parse_search_steps)]
    pub steps: usize,
    /// Shortest step length tried, m.
    #[arg(long, default_value_t = 0.02)]
    pub from: f64,
    /// Longest step length tried, m.
    #[arg(long, default_value_t = 1.2)]
    pub to: f64,
    /// Grid spacing of the first pass, m.
    #[arg(long, default_value_t = 0.01)]
    pub grid: f64,
    /// Resolution of the refinement, m.
    #[arg(long, default_value_t = 0.0005)]
    pub resolution: f64,
    /// Write the configuration with the longest feasible gait here (TOML).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

fn parse_search_steps(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(n) if (1..=20).contains(&n) => Ok(n),
        _ => Err("must be a whole number of steps from 1 to 20".into()),
    }
}

/// The configuration the command searches from, its range checked.
pub(crate) fn configure(args: &FeasibleStepArgs) -> Result<crate::sim::Config> {
    let mut config = load_config(args.preset.as_deref(), args.config.as_ref())?;
    config.simulation.steps = args.steps;
    crate::feasible_step::check_search(args.from, args.to, args.grid, args.resolution)
        .context("invalid search (--from, --to, --grid, --resolution)")?;
    config.validated().context("invalid parameters")?;
    Ok(config)
}

/// Runs the command: exit code 1 when no step length on the grid is feasible.
pub(crate) fn feasible_step(args: FeasibleStepArgs) -> Result<ExitCode> {
    let config = configure(&args)?;
    let search = longest_feasible_step(&config, args.from, args.to, args.grid, args.resolution)
        .context("invalid search")?;
    let feasible = search.tried.iter().filter(|t| t.1 == 0.0).count();
    println!(
        "{} step lengths tried from {} to {} m ({} steps each, {}, mu = {}, sole {} m behind to {} m ahead): {} feasible",
        search.tried.len(),
        args.from,
        args.to,
        args.steps,
        config.controller.kind.label(),
        config.feasibility.friction_coefficient,
        config.feasibility.heel_m,
        config.feasibility.toe_m,
        feasible
    );
    let Some(longest) = search.longest_m else {
        println!("no step length in the range needs no glue");
        return Ok(ExitCode::from(1));
    };
    let best = periodic_gait_config(&config, longest)?;
    let f = run_feasibility(&best).context("the longest feasible gait no longer runs")?;
    println!(
        "longest feasible step: L_SL = {longest:.4} m (x_hip = {:.4} m): F_y >= {:.1} N, |F_x|/F_y <= {:.3}, CoP {:.4} to {:.4} m",
        best.gait.hip_half_travel_m,
        f.min_grf_y_n.value,
        f.max_friction_ratio.value,
        f.cop_min_m,
        f.cop_max_m
    );
    if let Some(path) = &args.out {
        crate::export::write_atomically(path, best.to_toml_string().as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}
