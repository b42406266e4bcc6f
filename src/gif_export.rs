//! Animated GIFs of a walk (`gaitlab render --gif`, File › Export animation): the run
//! streamed into [`gaitlab_render::gif::GifFrames`], which renders and encodes each
//! frame as the run passes its time (memory holds one step's samples and the encoded
//! bytes). The simulation runs here; the renderer only draws what it is given.

use anyhow::Result;

use crate::render::gif::{GifFrames, GifOptions};
use crate::render::headless::Headless;
use crate::sim;

/// An animated GIF of `config`'s walk from `opts.from` to `opts.to` s at `opts.fps`,
/// rendered offscreen frame by frame through the window's pipeline as the run
/// streams: the frame count, the bytes and the adapter. The same input gives the same
/// bytes (the renderer and the quantizer are deterministic on a given adapter).
///
/// `progress(done, total)` is called after each frame; returning false cancels the
/// clip (an error that says so).
pub fn gif_bytes(
    config: &sim::Config,
    opts: &GifOptions,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<(usize, Vec<u8>, String)> {
    let valid = config.validated()?;
    let mut gpu = Headless::new()?;
    let adapter = gpu.adapter_info.clone();
    let mut bytes = Vec::new();
    let frames = {
        let mut clip = GifFrames::new(
            valid.model().clone(),
            opts,
            valid.substeps_per_step(),
            valid.dt_s(),
            progress,
            &mut gpu,
            &mut bytes,
        )?;
        let end = sim::run_streaming(&valid, &mut clip)?;
        clip.finish(end.error)?
    };
    Ok((frames, bytes, adapter))
}
