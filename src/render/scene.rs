//! The abstract scene between the simulation and the pixels: capsules in world metres
//! with widths in pixels, and a camera. The window and the headless PNG export both
//! draw a `Scene` with the same pipeline.

/// RGBA colour, components 0..1 (sRGB-encoded, as egui's framebuffer).
pub type Rgba = [f32; 4];

/// One anti-aliased capsule: the segment a-b (a = b for a disc), `radius_px` wide.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Capsule {
    /// Start, world metres.
    pub a_m: [f32; 2],
    /// End, world metres.
    pub b_m: [f32; 2],
    /// Half width in pixels.
    pub radius_px: f32,
    /// Colour (straight alpha).
    pub color: Rgba,
}

const _: () = assert!(std::mem::size_of::<Capsule>() == 36);

/// Camera: which world point is at the centre of the viewport, and the zoom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// World point at the viewport centre, m.
    pub center_m: [f64; 2],
    /// Pixels per metre.
    pub scale_px_per_m: f64,
}

impl Camera {
    /// Maps a world point to pixels in a viewport of `size_px`, origin top-left, y down
    /// (image and egui convention).
    pub fn to_pixels(&self, p: [f64; 2], size_px: [f64; 2]) -> [f64; 2] {
        [
            (p[0] - self.center_m[0]) * self.scale_px_per_m + 0.5 * size_px[0],
            0.5 * size_px[1] - (p[1] - self.center_m[1]) * self.scale_px_per_m,
        ]
    }

    /// Maps a pixel (origin top-left, y down) back to the world.
    pub fn to_world(&self, px: [f64; 2], size_px: [f64; 2]) -> [f64; 2] {
        [
            (px[0] - 0.5 * size_px[0]) / self.scale_px_per_m + self.center_m[0],
            (0.5 * size_px[1] - px[1]) / self.scale_px_per_m + self.center_m[1],
        ]
    }

    /// A camera that shows the world box [min, max] with a margin in a viewport.
    pub fn fit(min: [f64; 2], max: [f64; 2], size_px: [f64; 2], margin: f64) -> Self {
        let w = (max[0] - min[0]).max(1e-3) * (1.0 + margin);
        let h = (max[1] - min[1]).max(1e-3) * (1.0 + margin);
        Self {
            center_m: [(min[0] + max[0]) / 2.0, (min[1] + max[1]) / 2.0],
            scale_px_per_m: (size_px[0] / w).min(size_px[1] / h),
        }
    }
}

/// Everything one frame of the viewport shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Background colour.
    pub background: Rgba,
    /// Capsules, drawn in order (later on top).
    pub capsules: Vec<Capsule>,
    /// The camera.
    pub camera: Camera,
}

impl Scene {
    /// An empty scene.
    pub fn new(background: Rgba, camera: Camera) -> Self {
        Self {
            background,
            capsules: Vec::new(),
            camera,
        }
    }

    /// Adds a segment.
    pub fn line(&mut self, a: [f64; 2], b: [f64; 2], radius_px: f32, color: Rgba) {
        self.capsules.push(Capsule {
            a_m: [a[0] as f32, a[1] as f32],
            b_m: [b[0] as f32, b[1] as f32],
            radius_px,
            color,
        });
    }

    /// Adds a disc.
    pub fn disc(&mut self, c: [f64; 2], radius_px: f32, color: Rgba) {
        self.line(c, c, radius_px, color);
    }

    /// Adds a polyline; a non-finite point breaks it into pieces.
    pub fn polyline(&mut self, points: &[[f64; 2]], radius_px: f32, color: Rgba) {
        for w in points.windows(2) {
            if finite(w[0]) && finite(w[1]) {
                self.line(w[0], w[1], radius_px, color);
            }
        }
    }

    /// Adds a dashed polyline (every other piece of length `dash_m`).
    pub fn dashed(&mut self, points: &[[f64; 2]], dash_m: f64, radius_px: f32, color: Rgba) {
        let mut run = 0.0;
        for w in points.windows(2) {
            if !(finite(w[0]) && finite(w[1])) {
                continue;
            }
            let len = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            if ((run / dash_m) as i64) % 2 == 0 {
                self.line(w[0], w[1], radius_px, color);
            }
            run += len;
        }
    }
}

fn finite(p: [f64; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}
