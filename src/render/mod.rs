//! The GPU stick-figure renderer: an abstract [`scene::Scene`] built from simulation
//! data ([`figure`]), drawn by one wgpu pipeline ([`pipeline`]) in the window's paint
//! callback and offscreen ([`headless`]).

pub mod figure;
pub mod headless;
pub mod pipeline;
pub mod scene;
pub mod stick;

pub use figure::{Companion, FigureInput, Overlays, Palette, WorldPose, build_scene};
pub use scene::{Camera, Capsule, Scene};
