//! Animated GIFs of a walk (`gaitlab render --gif`, File › Export animation): frames
//! rendered offscreen through the window's pipeline as the run streams (memory holds
//! one step's samples and the encoded bytes), encoded with image's GIF encoder and its
//! NeuQuant quantizer. The same input gives the same bytes on a given adapter.

use anyhow::{Context, Result, bail};

use gaitlab_sim as sim;

/// What a clip shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GifOptions {
    /// Start time, s.
    pub from: f64,
    /// End time, s (after `from`).
    pub to: f64,
    /// Frames per second (1 to 50).
    pub fps: u32,
    /// Width and height in pixels.
    pub size: [u32; 2],
    /// Colours.
    pub palette: crate::Palette,
    /// The ground reaction overlay, judged against this foot.
    pub foot: Option<sim::FeasibilityParams>,
    /// The joint-angle arcs and torque rings.
    pub joints: bool,
}

/// Most frames one GIF may hold (two minutes at 25 frames per second).
pub const MAX_GIF_FRAMES: usize = 3000;

/// Frames of a GIF from `from` to `to` at `fps`: t = from + k / fps for k = 0..n.
pub fn gif_frame_count(from: f64, to: f64, fps: u32) -> usize {
    ((to - from) * fps as f64).round().max(1.0) as usize
}

/// Samples kept of the frame's step: a decimated path is enough to draw it.
pub const FRAME_WINDOW_SAMPLES: usize = 4000;

/// A sink that renders and encodes a frame each time the run passes the next frame's
/// time, keeping the samples of the current step (decimated) for the swing paths. The
/// caller runs the simulation into it ([`gaitlab_sim::run_streaming`]) and then
/// [`GifFrames::finish`]es the clip: this crate draws the samples it is given and runs
/// nothing.
pub struct GifFrames<'a, W: std::io::Write> {
    model: sim::BipedModel,
    from: f64,
    to: f64,
    fps: u32,
    frames: usize,
    next: usize,
    half_dt_s: f64,
    stride: usize,
    window: Vec<sim::Sample>,
    seen_in_step: usize,
    size: [u32; 2],
    palette: crate::Palette,
    foot: Option<sim::FeasibilityParams>,
    joints: bool,
    progress: &'a mut dyn FnMut(usize, usize) -> bool,
    cancelled: bool,
    gpu: &'a mut crate::headless::Headless,
    encoder: image::codecs::gif::GifEncoder<W>,
    error: Option<anyhow::Error>,
}

impl<'a, W: std::io::Write> GifFrames<'a, W> {
    /// A clip of `opts` for a run whose steps take `substeps` integrator steps of
    /// `dt_s` ([`gaitlab_sim::ValidConfig::substeps_per_step`] and `dt_s`), drawn
    /// with `model` (the controller's, for the centre of mass) on `gpu` and encoded
    /// into `writer`. `progress(done, total)` is called after each frame; returning
    /// false cancels the clip.
    pub fn new(
        model: sim::BipedModel,
        opts: &GifOptions,
        substeps: usize,
        dt_s: f64,
        progress: &'a mut dyn FnMut(usize, usize) -> bool,
        gpu: &'a mut crate::headless::Headless,
        writer: W,
    ) -> Result<Self> {
        use image::codecs::gif::{GifEncoder, Repeat};
        let mut encoder = GifEncoder::new_with_speed(writer, 10);
        encoder.set_repeat(Repeat::Infinite)?;
        Ok(Self {
            model,
            from: opts.from,
            to: opts.to,
            fps: opts.fps,
            frames: gif_frame_count(opts.from, opts.to, opts.fps),
            next: 0,
            half_dt_s: 0.5 * dt_s,
            stride: substeps.div_ceil(FRAME_WINDOW_SAMPLES).max(1),
            window: Vec::new(),
            seen_in_step: 0,
            size: opts.size,
            palette: opts.palette,
            foot: opts.foot,
            joints: opts.joints,
            progress,
            cancelled: false,
            gpu,
            encoder,
            error: None,
        })
    }

    /// Ends the clip once the run has ended (`run_error`: why it stopped early, if it
    /// did): the number of frames, or why the clip is short (a frame that failed, a
    /// cancel, a run that stopped or ended before `to`). The encoder writes the GIF's
    /// trailer as it is dropped here.
    pub fn finish(mut self, run_error: Option<sim::SimError>) -> Result<usize> {
        let (frames, to) = (self.frames, self.to);
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        if self.cancelled {
            bail!("cancelled after {} of {frames} frames", self.next);
        }
        if self.next < frames {
            let last = self.window.last().map(|s| s.t_s).unwrap_or(0.0);
            match run_error {
                Some(e) => bail!("the run stopped at t = {last:.3} s, before --to {to} s: {e}"),
                None => bail!("--to {to} s is after the run's end ({last:.3} s); raise --steps"),
            }
        }
        Ok(frames)
    }

    fn frame(&mut self) -> Result<()> {
        use crate::stick;
        let size = [self.size[0] as f64, self.size[1] as f64];
        let index = self.window.len() - 1;
        let scene = stick::frame_scene_with(
            &self.model,
            &self.window,
            index,
            size,
            &self.palette,
            self.foot.as_ref(),
            self.joints,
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
            if !(self.progress)(self.next, self.frames) {
                self.cancelled = true;
            }
        }
        Ok(())
    }
    fn done(&self) -> bool {
        self.next >= self.frames || self.cancelled
    }
}
