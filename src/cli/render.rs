//! `gaitlab render`: draw one frame, or a stick diagram of a whole run, offscreen with
//! the window's wgpu pipeline and write it as a PNG.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};

use super::{MAX_STEPS, UsageError, load_config};
use crate::export;
use crate::render::gif;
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
    /// Output PNG (a frame at --time, or the stick diagram).
    #[arg(long, required_unless_present = "gif", conflicts_with = "gif")]
    png: Option<PathBuf>,
    /// Output animated GIF of the walk from --from to --to s, at --fps frames per second.
    #[arg(long, conflicts_with = "stick_diagram")]
    gif: Option<PathBuf>,
    /// GIF: start time, s (0 to 3600).
    #[arg(long, default_value_t = 0.0, value_parser = super::parse_time)]
    from: f64,
    /// GIF: end time, s (0 to 3600, after --from).
    #[arg(long, default_value_t = 4.0, value_parser = super::parse_time)]
    to: f64,
    /// GIF: frames per second (1 to 50; GIF delays are whole hundredths of a second).
    #[arg(long, default_value_t = 25, value_parser = parse_fps)]
    fps: u32,
    /// Draw the ground's force, the sole and the centre of pressure (the app's View >
    /// Ground reaction overlay), judged against the configuration's [feasibility] foot.
    #[arg(long)]
    ground: bool,
    /// Draw the joint-angle arcs and the joint-torque rings (the app's View > Joint
    /// angles and Joint torques).
    #[arg(long)]
    joints: bool,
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

fn parse_fps(s: &str) -> Result<u32, String> {
    match s.parse::<u32>() {
        Ok(f) if (1..=50).contains(&f) => Ok(f),
        _ => Err("must be a whole number of frames per second from 1 to 50".into()),
    }
}

/// The configuration the command draws, its flags applied and checked.
pub(crate) fn configure(args: &RenderArgs) -> Result<sim::Config> {
    let mut config = load_config(args.preset.as_deref(), args.config.as_ref())?;
    if let Some(steps) = args.steps {
        config.simulation.steps = steps;
    }
    if args.gif.is_some() {
        if args.to <= args.from {
            return Err(UsageError(format!(
                "--to {} must be after --from {}",
                args.to, args.from
            ))
            .into());
        }
        let frames = gif::gif_frame_count(args.from, args.to, args.fps);
        if frames > gif::MAX_GIF_FRAMES {
            return Err(UsageError(format!(
                "--gif would hold {frames} frames ((--to − --from) × --fps), more than \
                 {}; shorten the clip or lower --fps",
                gif::MAX_GIF_FRAMES
            ))
            .into());
        }
    }
    if !args.stick_diagram {
        let until = if args.gif.is_some() {
            args.to
        } else {
            args.time
        };
        // (saturating: a huge ratio is refused below, not wrapped)
        let needed = ((until / config.gait.period_s()).floor() as usize).saturating_add(1);
        config.simulation.steps = config.simulation.steps.max(needed);
    }
    let tc = config.gait.period_s();
    if !args.stick_diagram && config.simulation.steps > MAX_STEPS {
        return Err(UsageError(format!(
            "--time {} s needs {} steps of T_c = {tc} s, more than {MAX_STEPS}; lower --time",
            args.time, config.simulation.steps
        ))
        .into());
    }
    config.validate().context("invalid parameters")?;
    let postures = config.simulation.steps as f64 * tc / args.every;
    if args.stick_diagram && postures > MAX_POSTURES {
        return Err(UsageError(format!(
            "--stick-diagram would draw {postures:.0} postures ({} steps × T_c = {tc} s / \
             --every {} s), more than {MAX_POSTURES}; raise --every or lower --steps",
            config.simulation.steps, args.every
        ))
        .into());
    }
    Ok(config)
}

/// Runs the command.
pub(crate) fn render(args: RenderArgs) -> Result<ExitCode> {
    use crate::render::{Palette, headless::Headless, stick};
    let config = configure(&args)?;
    let palette = if args.light {
        Palette::LIGHT
    } else {
        Palette::DARK
    };
    let size = [args.width as f64, args.height as f64];
    if let Some(gif) = &args.gif {
        let opts = gif::GifOptions {
            from: args.from,
            to: args.to,
            fps: args.fps,
            size: [args.width, args.height],
            palette,
            foot: args.ground.then_some(config.feasibility),
            joints: args.joints,
        };
        let (frames, bytes, adapter) =
            crate::gif_export::gif_bytes(&config, &opts, &mut |_, _| true)?;
        export::write_atomically(gif, &bytes)
            .with_context(|| format!("writing {}", gif.display()))?;
        println!(
            "{}: {frames} frames from t = {} to {} s at {} fps ({}x{}, {} bytes, {adapter})",
            gif.display(),
            args.from,
            args.to,
            args.fps,
            args.width,
            args.height,
            bytes.len()
        );
        return Ok(ExitCode::SUCCESS);
    }
    let png = args.png.clone().expect("clap requires --png without --gif");
    let (scene, note) = if args.stick_diagram {
        let (samples, error) = stick_samples(&config, args.every)?;
        if let Some(e) = &error {
            eprintln!("warning: {e}");
        }
        let (scene, poses) = stick::stick_diagram_scene(&samples, args.every, size, &palette)?;
        (scene, format!("stick diagram, {poses} poses"))
    } else {
        let (model, samples, index) = frame_samples(&config, args.time)?;
        let foot = args.ground.then_some(config.feasibility);
        (
            stick::frame_scene_with(
                &model,
                &samples,
                index,
                size,
                &palette,
                foot.as_ref(),
                args.joints,
            )?,
            format!("frame at t = {} s", args.time),
        )
    };
    let mut gpu = Headless::new()?;
    let img = gpu.render(&scene, args.width, args.height)?;
    let bytes = crate::render::headless::png_bytes(&img)?;
    export::write_atomically(&png, &bytes).with_context(|| format!("writing {}", png.display()))?;
    println!(
        "{}: {} ({}x{}, {})",
        png.display(),
        note,
        args.width,
        args.height,
        gpu.adapter_info
    );
    Ok(ExitCode::SUCCESS)
}

/// Streams `config`'s run to `time_s` and to the end of that step, keeping only that
/// step's samples (at most about [`gif::FRAME_WINDOW_SAMPLES`]): the model, the samples and
/// the index of the one at `time_s`.
pub fn frame_samples(
    config: &sim::Config,
    time_s: f64,
) -> Result<(sim::BipedModel, Vec<sim::Sample>, usize)> {
    let valid = config.validated()?;
    let substeps = valid.substeps_per_step();
    let mut window = FrameWindow {
        time_s,
        half_dt_s: 0.5 * valid.dt_s(),
        stride: substeps.div_ceil(gif::FRAME_WINDOW_SAMPLES).max(1),
        samples: Vec::new(),
        index: None,
        seen_in_step: 0,
        complete: false,
    };
    let end = sim::run_streaming(&valid, &mut window)?;
    let last_t = window.samples.last().map(|s| s.t_s).unwrap_or(0.0);
    let Some(index) = window.index else {
        match end.error {
            Some(e) => bail!("the run stopped at t = {last_t:.3} s, before t = {time_s} s: {e}"),
            None => bail!(
                "--time {time_s} is outside the run (0 to {last_t:.3} s); raise --steps or lower --time"
            ),
        }
    };
    Ok((valid.model().clone(), window.samples, index))
}

/// A sink that keeps the samples of the step containing `time_s` (decimated), and
/// stops the run at the end of that step.
struct FrameWindow {
    time_s: f64,
    half_dt_s: f64,
    stride: usize,
    samples: Vec<sim::Sample>,
    index: Option<usize>,
    seen_in_step: usize,
    complete: bool,
}

impl sim::SampleSink for FrameWindow {
    fn on_sample(&mut self, s: &sim::Sample) -> std::io::Result<()> {
        let same_step = self.samples.last().is_some_and(|l| l.step == s.step);
        if !same_step {
            if self.index.is_some() {
                self.complete = true;
                return Ok(());
            }
            self.samples.clear();
            self.seen_in_step = 0;
        }
        let at_time = self.index.is_none() && s.t_s + self.half_dt_s >= self.time_s;
        if at_time || self.seen_in_step.is_multiple_of(self.stride) {
            self.samples.push(*s);
        }
        if at_time {
            self.index = Some(self.samples.len() - 1);
        }
        self.seen_in_step += 1;
        Ok(())
    }
    fn done(&self) -> bool {
        self.complete
    }
}

/// Samples kept for a stick diagram: about this many at most, whatever the run's length.
pub const STICK_SAMPLES: usize = 50_000;

/// Streams `config`'s run keeping every k-th sample, k a divisor of the posture stride
/// (`every_s` / dt) chosen so that at most about [`STICK_SAMPLES`] are kept: every
/// posture of the diagram is kept exactly, the swing paths are decimated.
pub fn stick_samples(
    config: &sim::Config,
    every_s: f64,
) -> Result<(Vec<sim::Sample>, Option<sim::SimError>)> {
    let valid = config.validated()?;
    let substeps = valid.substeps_per_step() as f64;
    let dt = valid.dt_s();
    let total = substeps * config.simulation.steps as f64;
    let stride = ((every_s / dt).round() as usize).max(1);
    let k = (1..=stride)
        .find(|k| stride.is_multiple_of(*k) && total / *k as f64 <= STICK_SAMPLES as f64)
        .unwrap_or(stride);
    let mut keep = Decimate {
        k,
        seen: 0,
        samples: Vec::new(),
    };
    let end = sim::run_streaming(&valid, &mut keep)?;
    Ok((keep.samples, end.error))
}

/// Keeps every k-th sample.
struct Decimate {
    k: usize,
    seen: usize,
    samples: Vec<sim::Sample>,
}

impl sim::SampleSink for Decimate {
    fn on_sample(&mut self, s: &sim::Sample) -> std::io::Result<()> {
        if self.seen.is_multiple_of(self.k) {
            self.samples.push(*s);
        }
        self.seen += 1;
        Ok(())
    }
}
