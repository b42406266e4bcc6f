//! `gaitlab render`: draw one frame, or a stick diagram of a whole run, offscreen with
//! the window's wgpu pipeline and write it as a PNG.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};

use super::{MAX_STEPS, UsageError, load_config};
use crate::export;
use crate::sim;

/// Most postures one stick diagram may draw (steps · T_c / `--every`).
pub const MAX_POSTURES: f64 = 10_000.0;

#[derive(clap::Args, Debug)]
pub(crate) struct RenderArgs {
    /// A built-in preset.
    #[arg(long, conflicts_with = "config")]
    preset: Option<String>,
    /// A TOML configuration file.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Time of the frame, s (0 to 3600).
    #[arg(long, default_value_t = 0.5, value_parser = super::parse_time)]
    time: f64,
    /// Draw a stick diagram of the whole run instead of one frame.
    #[arg(long)]
    stick_diagram: bool,
    /// Stick diagram: a posture every this many seconds (0.001 to 60).
    #[arg(long, default_value_t = 0.1, value_parser = super::parse_every)]
    every: f64,
    /// Steps to simulate, 1 to 1000000 (default: the configuration's).
    #[arg(long, value_parser = super::parse_steps)]
    steps: Option<usize>,
    /// Output PNG.
    #[arg(long)]
    png: PathBuf,
    /// Width in pixels (16 to 8192).
    #[arg(long, default_value_t = 1280, value_parser = super::parse_pixels)]
    width: u32,
    /// Height in pixels (16 to 8192).
    #[arg(long, default_value_t = 720, value_parser = super::parse_pixels)]
    height: u32,
    /// Light theme.
    #[arg(long)]
    light: bool,
}

/// Runs the command.
pub(crate) fn render(args: RenderArgs) -> Result<ExitCode> {
    use crate::render::{Palette, headless::Headless, stick};
    let mut config = load_config(args.preset.as_deref(), args.config.as_ref())?;
    if let Some(steps) = args.steps {
        config.simulation.steps = steps;
    }
    if !args.stick_diagram {
        let needed = (args.time / config.gait.step_period_s).floor() as usize + 1;
        config.simulation.steps = config.simulation.steps.max(needed);
    }
    config.validate().context("invalid parameters")?;
    let tc = config.gait.step_period_s;
    if !args.stick_diagram && config.simulation.steps > MAX_STEPS {
        return Err(UsageError(format!(
            "--time {} s needs {} steps of T_c = {tc} s, more than {MAX_STEPS}; lower --time",
            args.time, config.simulation.steps
        ))
        .into());
    }
    let postures = config.simulation.steps as f64 * tc / args.every;
    if args.stick_diagram && postures > MAX_POSTURES {
        return Err(UsageError(format!(
            "--stick-diagram would draw {postures:.0} postures ({} steps × T_c = {tc} s / \
             --every {} s), more than {MAX_POSTURES}; raise --every or lower --steps",
            config.simulation.steps, args.every
        ))
        .into());
    }
    let palette = if args.light {
        Palette::LIGHT
    } else {
        Palette::DARK
    };
    let size = [args.width as f64, args.height as f64];
    let (scene, note) = if args.stick_diagram {
        let model = config.model.build()?;
        let out = sim::run(&config)?;
        if let Some(e) = &out.error {
            eprintln!("warning: {e}");
        }
        let (scene, poses) =
            stick::stick_diagram_scene(&model, &out.samples, args.every, size, &palette)?;
        (scene, format!("stick diagram, {poses} poses"))
    } else {
        (
            stick::frame_at_time(&config, args.time, size, &palette)?,
            format!("frame at t = {} s", args.time),
        )
    };
    let mut gpu = Headless::new()?;
    let img = gpu.render(&scene, args.width, args.height)?;
    let bytes = crate::render::headless::png_bytes(&img)?;
    export::write_atomically(&args.png, &bytes)
        .with_context(|| format!("writing {}", args.png.display()))?;
    println!(
        "{}: {} ({}x{}, {})",
        args.png.display(),
        note,
        args.width,
        args.height,
        gpu.adapter_info
    );
    Ok(ExitCode::SUCCESS)
}
