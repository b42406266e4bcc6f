//! The GPU stick-figure renderer: an abstract [`scene::Scene`] built from simulation
//! data ([`figure`]), framed by one [`camera::Camera`], drawn by one wgpu pipeline
//! ([`pipeline`]) in the window's paint callback and offscreen ([`headless`]).
//!
//! Render-side geometry is `glam` (`DVec2`, `DAffine2`); the simulation's `[f64; 2]`
//! points convert where they come in.
#![warn(missing_docs)]

pub mod camera;
pub mod figure;
pub mod gif;
pub mod headless;
pub mod joints;
pub mod pipeline;
pub mod pose;
pub mod scene;
pub mod stick;

pub use camera::{Camera, ViewControl};
pub use figure::{
    Companion, FigureInput, GroundOverlay, Overlays, Palette, WorldPose, build_scene,
};
pub use scene::{Capsule, Scene};
