//! `gaitlab render`: draw one frame, or a stick diagram of a whole run, offscreen with
//! the window's wgpu pipeline and write it as a PNG.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};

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

/// Most frames one GIF may hold (two minutes at 25 frames per second).
pub const MAX_GIF_FRAMES: usize = 3000;

fn parse_fps(s: &str) -> Result<u32, String> {
    match s.parse::<u32>() {
        Ok(f) if (1..=50).contains(&f) => Ok(f),
        _ => Err("must be a whole number of frames per second from 1 to 50".into()),
    }
}

/// Frames of a GIF from `from` to `to` at `fps`: t = from + k / fps for k = 0..n.
pub fn gif_frame_count(from: f64, to: f64, fps: u32) -> usize {
    ((to - from) * fps as f64).round().max(1.0) as usize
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
        let frames = gif_frame_count(args.from, args.to, args.fps);
        if frames > MAX_GIF_FRAMES {
            return Err(UsageError(format!(
                "--gif would hold {frames} frames ((--to − --from) × --fps), more than \
                 {MAX_GIF_FRAMES}; shorten the clip or lower --fps"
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
        let needed = ((until / config.gait.step_period_s).floor() as usize).saturating_add(1);
        config.simulation.steps = config.simulation.steps.max(needed);
    }
    let tc = config.gait.step_period_s;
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
        let foot = args.ground.then_some(config.feasibility);
        let (frames, bytes, adapter) = gif_bytes(
            &config,
            args.from,
            args.to,
            args.fps,
            [args.width, args.height],
            &palette,
            foot.as_ref(),
        )?;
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
        let (model, samples, error) = stick_samples(&config, args.every)?;
        if let Some(e) = &error {
            eprintln!("warning: {e}");
        }
        let (scene, poses) =
            stick::stick_diagram_scene(&model, &samples, args.every, size, &palette)?;
        (scene, format!("stick diagram, {poses} poses"))
    } else {
        let (model, samples, index) = frame_samples(&config, args.time)?;
        let foot = args.ground.then_some(config.feasibility);
        (
            stick::frame_scene_with(&model, &samples, index, size, &palette, foot.as_ref())?,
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
/// step's samples (at most about [`FRAME_WINDOW_SAMPLES`]): the model, the samples and
/// the index of the one at `time_s`.
pub fn frame_samples(
    config: &sim::Config,
    time_s: f64,
) -> Result<(sim::BipedModel, Vec<sim::Sample>, usize)> {
    let valid = config.validated()?;
    let substeps = (config.gait.step_period_s / config.simulation.dt_s).ceil() as usize;
    let mut window = FrameWindow {
        time_s,
        half_dt_s: 0.5 * config.gait.step_period_s / substeps.max(1) as f64,
        stride: substeps.div_ceil(FRAME_WINDOW_SAMPLES).max(1),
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

/// Samples kept of the frame's step: a decimated path is enough to draw it.
pub const FRAME_WINDOW_SAMPLES: usize = 4000;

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
) -> Result<(sim::BipedModel, Vec<sim::Sample>, Option<sim::SimError>)> {
    let valid = config.validated()?;
    let substeps = (config.gait.step_period_s / config.simulation.dt_s)
        .ceil()
        .max(1.0);
    let dt = config.gait.step_period_s / substeps;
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
    Ok((valid.model().clone(), keep.samples, end.error))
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

/// An animated GIF of `config`'s walk from `from` to `to` s at `fps`, rendered offscreen
/// frame by frame through the window's pipeline as the run streams (memory holds one
/// step's samples and the encoded bytes): the frame count, the bytes and the adapter.
/// The same input gives the same bytes (the renderer and the quantizer are
/// deterministic on a given adapter).
pub fn gif_bytes(
    config: &sim::Config,
    from: f64,
    to: f64,
    fps: u32,
    size: [u32; 2],
    palette: &crate::render::Palette,
    foot: Option<&sim::FeasibilityParams>,
) -> Result<(usize, Vec<u8>, String)> {
    use crate::render::headless::Headless;
    use image::codecs::gif::{GifEncoder, Repeat};
    let valid = config.validated()?;
    let frames = gif_frame_count(from, to, fps);
    let substeps = (config.gait.step_period_s / config.simulation.dt_s).ceil() as usize;
    let mut gpu = Headless::new()?;
    let adapter = gpu.adapter_info.clone();
    let mut bytes = Vec::new();
    {
        let mut encoder = GifEncoder::new_with_speed(&mut bytes, 10);
        encoder.set_repeat(Repeat::Infinite)?;
        let mut sink = GifFrames {
            model: valid.model().clone(),
            from,
            fps,
            frames,
            next: 0,
            half_dt_s: 0.5 * config.gait.step_period_s / substeps.max(1) as f64,
            stride: substeps.div_ceil(FRAME_WINDOW_SAMPLES).max(1),
            window: Vec::new(),
            seen_in_step: 0,
            size,
            palette: *palette,
            foot: foot.copied(),
            gpu: &mut gpu,
            encoder,
            error: None,
        };
        let end = sim::run_streaming(&valid, &mut sink)?;
        if let Some(e) = sink.error.take() {
            return Err(e);
        }
        if sink.next < frames {
            let last = sink.window.last().map(|s| s.t_s).unwrap_or(0.0);
            match end.error {
                Some(e) => bail!("the run stopped at t = {last:.3} s, before --to {to} s: {e}"),
                None => bail!("--to {to} s is after the run's end ({last:.3} s); raise --steps"),
            }
        }
    }
    Ok((frames, bytes, adapter))
}

/// A sink that renders and encodes a frame each time the run passes the next frame's
/// time, keeping the samples of the current step (decimated) for the swing paths.
struct GifFrames<'a, W: std::io::Write> {
    model: sim::BipedModel,
    from: f64,
    fps: u32,
    frames: usize,
    next: usize,
    half_dt_s: f64,
    stride: usize,
    window: Vec<sim::Sample>,
    seen_in_step: usize,
    size: [u32; 2],
    palette: crate::render::Palette,
    foot: Option<sim::FeasibilityParams>,
    gpu: &'a mut crate::render::headless::Headless,
    encoder: image::codecs::gif::GifEncoder<W>,
    error: Option<anyhow::Error>,
}

impl<W: std::io::Write> GifFrames<'_, W> {
    fn frame(&mut self) -> Result<()> {
        use crate::render::stick;
        let size = [self.size[0] as f64, self.size[1] as f64];
        let index = self.window.len() - 1;
        let scene = stick::frame_scene_with(
            &self.model,
            &self.window,
            index,
            size,
            &self.palette,
            self.foot.as_ref(),
        )?;
        let img = self.gpu.render(&scene, self.size[0], self.size[1])?;
        let delay = image::Delay::from_numer_denom_ms(1000, self.fps);
        self.encoder
            .encode_frame(image::Frame::from_parts(img, 0, 0, delay))
            .context("encoding GIF")?;
        Ok(())
    }
}

impl<W: std::io::Write> sim::SampleSink for GifFrames<'_, W> {
    fn on_sample(&mut self, s: &sim::Sample) -> std::io::Result<()> {
        if self.window.last().is_some_and(|l| l.step != s.step) {
            self.window.clear();
            self.seen_in_step = 0;
        }
        let t_next = self.from + self.next as f64 / self.fps as f64;
        let due = self.next < self.frames && s.t_s + self.half_dt_s >= t_next;
        if due || self.seen_in_step.is_multiple_of(self.stride) {
            self.window.push(*s);
        }
        self.seen_in_step += 1;
        if due {
            if let Err(e) = self.frame() {
                self.error = Some(e);
                self.next = self.frames;
                return Ok(());
            }
            self.next += 1;
        }
        Ok(())
    }
    fn done(&self) -> bool {
        self.next >= self.frames
    }
}
