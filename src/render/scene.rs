//! The abstract scene between the simulation and the pixels: capsules in world metres
//! with widths in pixels, and a camera. The window and the headless PNG export both
//! draw a `Scene` with the same pipeline.

use glam::DVec2;

use super::camera::Camera;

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
    pub fn line(&mut self, a: impl Into<DVec2>, b: impl Into<DVec2>, radius_px: f32, color: Rgba) {
        self.capsules.push(Capsule {
            a_m: a.into().as_vec2().to_array(),
            b_m: b.into().as_vec2().to_array(),
            radius_px,
            color,
        });
    }

    /// Every capsule `factor` times as wide (presenter mode's thicker lines, arcs and
    /// rings on a projector).
    pub fn thicken(&mut self, factor: f32) {
        for c in &mut self.capsules {
            c.radius_px *= factor;
        }
    }

    /// Adds a disc.
    pub fn disc(&mut self, c: impl Into<DVec2>, radius_px: f32, color: Rgba) {
        let c = c.into();
        self.line(c, c, radius_px, color);
    }

    /// Adds a polyline; a non-finite point breaks it into pieces.
    pub fn polyline(&mut self, points: &[[f64; 2]], radius_px: f32, color: Rgba) {
        for (a, b) in segments(points) {
            self.line(a, b, radius_px, color);
        }
    }

    /// Adds a dashed polyline (every other piece of length `dash_m`).
    pub fn dashed(&mut self, points: &[[f64; 2]], dash_m: f64, radius_px: f32, color: Rgba) {
        let mut run = 0.0;
        for (a, b) in segments(points) {
            if ((run / dash_m) as i64) % 2 == 0 {
                self.line(a, b, radius_px, color);
            }
            run += a.distance(b);
        }
    }
}

/// The pieces of a polyline between finite points.
fn segments(points: &[[f64; 2]]) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
    points
        .windows(2)
        .map(|w| (DVec2::from(w[0]), DVec2::from(w[1])))
        .filter(|(a, b)| a.is_finite() && b.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Presenter mode's thicker lines: every capsule wider by the factor, nothing
    /// moved.
    #[test]
    fn thicken_widens_every_capsule_in_place() {
        let mut s = Scene::new([0.0; 4], Camera::follow(0.0, [800.0, 400.0]));
        s.line([0.0, 0.0], [1.0, 0.0], 1.5, [1.0; 4]);
        s.disc([0.5, 0.5], 4.0, [1.0; 4]);
        let before = s.clone();
        s.thicken(1.6);
        for (a, b) in s.capsules.iter().zip(&before.capsules) {
            assert_eq!(a.radius_px, b.radius_px * 1.6);
            assert_eq!((a.a_m, a.b_m, a.color), (b.a_m, b.b_m, b.color));
        }
    }
}
