//! Offscreen rendering of a [`Scene`] to an RGBA image, with no window: the same
//! pipeline as the window, into an `Rgba8Unorm` texture (the window's targets are
//! non-sRGB too, so the pixels match).

use anyhow::{Context, Result, anyhow};

use super::pipeline::StickRenderer;
use super::scene::Scene;

/// A wgpu device for offscreen work.
pub struct Headless {
    device: wgpu::Device,
    queue: wgpu::Queue,
    renderer: StickRenderer,
    /// "Backend: adapter name (type)".
    pub adapter_info: String,
}

const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

impl Headless {
    /// Finds an adapter (Mesa's lavapipe or llvmpipe will do; `WGPU_BACKEND` picks).
    pub fn new() -> Result<Self> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::from_env().unwrap_or_default(),
            compatible_surface: None,
            ..Default::default()
        }))
        .map_err(|e| {
            anyhow!(
                "no GPU adapter for offscreen rendering ({e}); on Debian install \
                 mesa-vulkan-drivers for a software one"
            )
        })?;
        let info = adapter.get_info();
        let adapter_info = format!("{:?}: {} ({:?})", info.backend, info.name, info.device_type);
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("gaitlab headless"),
            required_limits:
                wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .context("requesting a wgpu device")?;
        let renderer = StickRenderer::new(&device, FORMAT);
        Ok(Self {
            device,
            queue,
            renderer,
            adapter_info,
        })
    }

    /// Renders the scene at `width` × `height` pixels.
    pub fn render(&mut self, scene: &Scene, width: u32, height: u32) -> Result<image::RgbaImage> {
        if width == 0 || height == 0 || width > 8192 || height > 8192 {
            return Err(anyhow!(
                "image size {width}x{height} must be within 1..=8192"
            ));
        }
        let texture = self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("offscreen"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let unpadded = width * 4;
        let padded = unpadded.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: (padded * height) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        self.renderer.prepare(
            &self.device,
            &self.queue,
            scene,
            [width as f32, height as f32],
            1.0,
        );
        let mut enc = self.encode(scene, &view);
        copy_to(&mut enc, &texture, &readback, (width, height, padded));
        self.queue.submit([enc.finish()]);
        let (tx, rx) = std::sync::mpsc::channel();
        readback.map_async(wgpu::MapMode::Read, .., move |r| {
            let _ = tx.send(r);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .context("waiting for the GPU")?;
        rx.recv()
            .context("readback channel closed")?
            .context("mapping the readback buffer")?;
        let data = readback
            .get_mapped_range(..)
            .map_err(|e| anyhow!("reading back the image: {e:?}"))?;
        let mut pixels = Vec::with_capacity((unpadded * height) as usize);
        for row in data.chunks_exact(padded as usize) {
            pixels.extend_from_slice(&row[..unpadded as usize]);
        }
        drop(data);
        readback.unmap();
        image::RgbaImage::from_raw(width, height, pixels).context("assembling the image")
    }

    /// The commands that clear `view` to the scene's background and paint the scene.
    fn encode(&self, scene: &Scene, view: &wgpu::TextureView) -> wgpu::CommandEncoder {
        let mut enc = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("offscreen"),
            });
        {
            let bg = scene.background;
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("offscreen"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: bg[0] as f64,
                            g: bg[1] as f64,
                            b: bg[2] as f64,
                            a: bg[3] as f64,
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            self.renderer.paint(&mut pass);
        }
        enc
    }
}

/// Encodes an image as PNG bytes.
pub fn png_bytes(img: &image::RgbaImage) -> Result<Vec<u8>> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .context("encoding PNG")?;
    Ok(out.into_inner())
}

/// Copies `texture` (`size` = width, height and the padded row's bytes) into `readback`.
fn copy_to(
    enc: &mut wgpu::CommandEncoder,
    texture: &wgpu::Texture,
    readback: &wgpu::Buffer,
    (width, height, padded): (u32, u32, u32),
) {
    enc.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
}
