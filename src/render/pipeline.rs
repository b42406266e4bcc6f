//! The wgpu pipeline that draws a [`Scene`]: instanced anti-aliased capsules
//! (`shaders/stick.wgsl`). Shared by the window's paint callback and the headless
//! PNG export.

use wgpu::util::DeviceExt;

use super::scene::{Capsule, Scene};

/// The WGSL source of the stick-figure shader.
pub const STICK_SHADER: &str = include_str!("../../shaders/stick.wgsl");

/// Mirrors `struct View` in the shader.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct ViewUniform {
    center_m: [f32; 2],
    scale_px_per_m: f32,
    _pad0: f32,
    viewport_px: [f32; 2],
    _pad1: [f32; 2],
}

const _: () = assert!(std::mem::size_of::<ViewUniform>() == 32);

/// GPU resources for drawing scenes into one target format.
pub struct StickRenderer {
    pipeline: wgpu::RenderPipeline,
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    instances: wgpu::Buffer,
    capacity: usize,
    count: u32,
}

impl StickRenderer {
    /// Builds the pipeline for `format` (the window's or the offscreen texture's).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("stick.wgsl"),
            source: wgpu::ShaderSource::Wgsl(STICK_SHADER.into()),
        });
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("stick view"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("stick layout"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("stick pipeline"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Capsule>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &wgpu::vertex_attr_array![
                        0 => Float32x2, 1 => Float32x2, 2 => Float32, 3 => Float32x4
                    ],
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState {
                count: 1,
                mask: !0,
                alpha_to_coverage_enabled: false,
            },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("stick view uniform"),
            contents: bytemuck::bytes_of(&ViewUniform {
                center_m: [0.0; 2],
                scale_px_per_m: 1.0,
                _pad0: 0.0,
                viewport_px: [1.0; 2],
                _pad1: [0.0; 2],
            }),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("stick view"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            }],
        });
        let capacity = 1024;
        let instances = Self::instance_buffer(device, capacity);
        Self {
            pipeline,
            uniform,
            bind_group,
            instances,
            capacity,
            count: 0,
        }
    }

    fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("stick capsules"),
            size: (capacity * std::mem::size_of::<Capsule>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Uploads a scene for a viewport of `viewport_px` pixels; `pixels_per_point`
    /// scales the capsule widths (1 offscreen, the UI scale in the window).
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        viewport_px: [f32; 2],
        pixels_per_point: f32,
    ) {
        let view = ViewUniform {
            center_m: scene.camera.center_m.as_vec2().to_array(),
            scale_px_per_m: (scene.camera.scale_px_per_m as f32) * pixels_per_point,
            _pad0: 0.0,
            viewport_px,
            _pad1: [0.0; 2],
        };
        queue.write_buffer(&self.uniform, 0, bytemuck::bytes_of(&view));
        if scene.capsules.len() > self.capacity {
            self.capacity = scene.capsules.len().next_power_of_two();
            self.instances = Self::instance_buffer(device, self.capacity);
        }
        let scaled: Vec<Capsule> = scene
            .capsules
            .iter()
            .map(|c| Capsule {
                radius_px: c.radius_px * pixels_per_point,
                ..*c
            })
            .collect();
        if !scaled.is_empty() {
            queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&scaled));
        }
        self.count = scaled.len() as u32;
    }

    /// Draws what [`Self::prepare`] uploaded.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        if self.count == 0 {
            return;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.set_vertex_buffer(0, self.instances.slice(..));
        pass.draw(0..6, 0..self.count);
    }
}
