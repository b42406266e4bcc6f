//! The one camera of the renderer: which world point is at the centre of the view and
//! how many pixels a metre takes. The window's viewport ([`ViewControl`], steered by
//! the user) and the headless frames ([`Camera::follow`], [`Camera::fit`]) both frame
//! their scenes with it, and the shader gets its centre and scale.
//!
//! World: metres, y up. Pixels: origin top-left, y down (image and egui convention).

use glam::{DAffine2, DVec2};

/// Visible height of the default view, m.
pub const VIEW_HEIGHT_M: f64 = 1.9;
/// World height at the centre of the default view, m.
pub const VIEW_CENTER_Y_M: f64 = 0.78;
/// Extra visible height per metre of lanes below the main biped.
const LANES_HEIGHT_PER_M: f64 = 1.15;
/// Where a short viewport makes the default view smaller, the room it leaves above
/// the view's top, pixels: the torso's round end and the head's disc reach 7 beyond the
/// head.
pub const TOP_ROOM_PX: f64 = 8.0;
/// Smallest and largest zoom of a [`ViewControl`].
const ZOOM_RANGE: (f64, f64) = (0.1, 20.0);

/// Camera: which world point is at the centre of the viewport, and the zoom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// World point at the viewport centre, m.
    pub center_m: DVec2,
    /// Pixels per metre.
    pub scale_px_per_m: f64,
}

impl Camera {
    /// A camera that follows the hip: the hip centred horizontally, the ground near the
    /// bottom, the whole body visible.
    pub fn follow(hip_x_m: f64, size_px: impl Into<DVec2>) -> Self {
        Self::follow_lanes(hip_x_m, size_px, 0.0)
    }

    /// [`Self::follow`], made taller to show lanes down to `lanes_m` below the ground.
    pub fn follow_lanes(x_m: f64, size_px: impl Into<DVec2>, lanes_m: f64) -> Self {
        Self {
            center_m: DVec2::new(x_m, VIEW_CENTER_Y_M - 0.5 * lanes_m + 0.04 * lanes_m),
            scale_px_per_m: size_px.into().y / (VIEW_HEIGHT_M + lanes_m * LANES_HEIGHT_PER_M),
        }
    }

    /// [`Self::follow_lanes`], made smaller where it would leave less than `floor_px`
    /// of the viewport under the ground (a short viewport: the ground's distance labels
    /// need that room): the view's top goes [`TOP_ROOM_PX`] under the viewport's top
    /// and the ground `floor_px` above its bottom, so that the head stays in view (lowering the view
    /// instead cut the head and torso off at UI scale 2.0 on a 1024x640 window, a
    /// viewport 79 points tall). Unchanged where there is room.
    pub fn follow_above(x_m: f64, size_px: impl Into<DVec2>, lanes_m: f64, floor_px: f64) -> Self {
        let size = size_px.into();
        let mut cam = Self::follow_lanes(x_m, size, lanes_m);
        // the ground (world y = 0) lies size.y / 2 − center.y · scale above the bottom
        let room = 0.5 * size.y - cam.center_m.y * cam.scale_px_per_m;
        // the lowest lane's ground gets the same room for its labels (issue 36,
        // usability 3): the view keeps its top and zooms out to leave it, by a quarter
        // at most, in a viewport 240 pixels tall or more (a viewport a few lines tall
        // keeps its zoom, and the lowest lane its labels left out)
        let lowest_room = room - lanes_m * cam.scale_px_per_m;
        if lanes_m > 0.0 && size.y >= 240.0 && room >= floor_px && lowest_room < floor_px {
            let top_m = cam.center_m.y + 0.5 * size.y / cam.scale_px_per_m;
            let scale = (size.y - floor_px) / (top_m + lanes_m);
            if scale.is_finite() && scale >= 0.75 * cam.scale_px_per_m {
                cam.scale_px_per_m = scale;
                cam.center_m.y = top_m - 0.5 * size.y / scale;
            }
            return cam;
        }
        if room < floor_px {
            let top_m = cam.center_m.y + 0.5 * size.y / cam.scale_px_per_m;
            let scale = (size.y - floor_px - TOP_ROOM_PX) / top_m;
            if scale.is_finite() && scale > 0.0 && top_m > 0.0 {
                cam.scale_px_per_m = scale;
                cam.center_m.y = top_m + (TOP_ROOM_PX - 0.5 * size.y) / scale;
            } else {
                cam.center_m.y = (0.5 * size.y - floor_px) / cam.scale_px_per_m;
            }
        }
        cam
    }

    /// A camera that shows the world box [min, max] with a margin in a viewport.
    pub fn fit(
        min: impl Into<DVec2>,
        max: impl Into<DVec2>,
        size_px: impl Into<DVec2>,
        margin: f64,
    ) -> Self {
        let (min, max) = (min.into(), max.into());
        let extent = (max - min).max(DVec2::splat(1e-3)) * (1.0 + margin);
        let fit = size_px.into() / extent;
        Self {
            center_m: (min + max) / 2.0,
            scale_px_per_m: fit.x.min(fit.y),
        }
    }

    /// The world -> pixel transform for a viewport of `size_px`.
    pub fn world_to_pixels(&self, size_px: impl Into<DVec2>) -> DAffine2 {
        let s = self.scale_px_per_m;
        DAffine2::from_translation(0.5 * size_px.into())
            * DAffine2::from_scale(DVec2::new(s, -s))
            * DAffine2::from_translation(-self.center_m)
    }

    /// The pixel -> world transform for a viewport of `size_px`.
    pub fn pixels_to_world(&self, size_px: impl Into<DVec2>) -> DAffine2 {
        let s = self.scale_px_per_m;
        DAffine2::from_translation(self.center_m)
            * DAffine2::from_scale(DVec2::new(1.0 / s, -1.0 / s))
            * DAffine2::from_translation(-0.5 * size_px.into())
    }

    /// Maps a world point to pixels in a viewport of `size_px`.
    pub fn to_pixels(&self, p: impl Into<DVec2>, size_px: impl Into<DVec2>) -> DVec2 {
        self.world_to_pixels(size_px).transform_point2(p.into())
    }

    /// Maps a pixel back to the world.
    pub fn to_world(&self, px: impl Into<DVec2>, size_px: impl Into<DVec2>) -> DVec2 {
        self.pixels_to_world(size_px).transform_point2(px.into())
    }

    /// The world x range the viewport shows (left, right), m.
    pub fn visible_x_m(&self, size_px: impl Into<DVec2>) -> (f64, f64) {
        let size = size_px.into();
        let to_world = self.pixels_to_world(size);
        (
            to_world.transform_point2(DVec2::ZERO).x,
            to_world.transform_point2(DVec2::new(size.x, 0.0)).x,
        )
    }

    /// The camera zoomed by `factor`, the world point under pixel `px` staying there.
    pub fn zoomed_about(
        &self,
        factor: f64,
        px: impl Into<DVec2>,
        size_px: impl Into<DVec2>,
    ) -> Self {
        let fixed = self.to_world(px, size_px);
        Self {
            center_m: fixed + (self.center_m - fixed) / factor,
            scale_px_per_m: self.scale_px_per_m * factor,
        }
    }
}

/// The window's camera as the user steers it: a zoom and a pan on top of the
/// [`Camera::follow_above`] framing of the world x it looks at (the hip, while it
/// follows).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewControl {
    /// Zoom relative to the default framing.
    pub zoom: f64,
    /// Pan offset from the looked-at point, m.
    pub pan_m: DVec2,
    /// World x the camera looks at (the hip while following).
    pub look_x_m: f64,
    /// The least room the default framing leaves under the ground, pixels (0: the
    /// framing of [`Camera::follow_lanes`]).
    pub floor_px: f64,
}

impl Default for ViewControl {
    fn default() -> Self {
        Self {
            zoom: 1.0,
            pan_m: DVec2::ZERO,
            look_x_m: 0.0,
            floor_px: 0.0,
        }
    }
}

impl ViewControl {
    /// This frame's camera for a viewport of `size_px` showing lanes down to `lanes_m`.
    pub fn camera(&self, size_px: impl Into<DVec2>, lanes_m: f64) -> Camera {
        let base = Camera::follow_above(self.look_x_m, size_px, lanes_m, self.floor_px);
        Camera {
            center_m: base.center_m + self.pan_m,
            scale_px_per_m: base.scale_px_per_m * self.zoom,
        }
    }

    /// Zooms by `factor` (within the zoom range) about pixel `px`: the world point
    /// under it stays there.
    pub fn zoom_about(
        &mut self,
        factor: f64,
        px: impl Into<DVec2>,
        size_px: impl Into<DVec2>,
        lanes_m: f64,
    ) {
        let size = size_px.into();
        let zoom = (self.zoom * factor).clamp(ZOOM_RANGE.0, ZOOM_RANGE.1);
        let zoomed = self
            .camera(size, lanes_m)
            .zoomed_about(zoom / self.zoom, px, size);
        let base = Camera::follow_above(self.look_x_m, size, lanes_m, self.floor_px);
        self.zoom = zoom;
        self.pan_m = zoomed.center_m - base.center_m;
    }

    /// Pans so the world follows a drag of `delta_px` (pixels, y down) at `scale_px_per_m`.
    pub fn drag(&mut self, delta_px: DVec2, scale_px_per_m: f64) {
        self.pan_m -= DVec2::new(delta_px.x, -delta_px.y) / scale_px_per_m;
    }

    /// Back to the default zoom and no pan, still looking at the same x.
    pub fn reset(&mut self) {
        *self = Self {
            look_x_m: self.look_x_m,
            floor_px: self.floor_px,
            ..Default::default()
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIZE: DVec2 = DVec2::new(800.0, 600.0);

    fn near(a: DVec2, b: DVec2, tol: f64) -> bool {
        (a - b).abs().max_element() <= tol
    }

    #[test]
    fn world_to_pixels_and_back() {
        let cam = Camera {
            center_m: DVec2::new(3.2, 0.7),
            scale_px_per_m: 310.0,
        };
        // the centre is at the middle of the viewport; y grows downwards in pixels
        assert!(near(cam.to_pixels([3.2, 0.7], SIZE), SIZE / 2.0, 1e-9));
        let up = cam.to_pixels([3.2, 0.8], SIZE);
        assert!(near(up, DVec2::new(400.0, 300.0 - 31.0), 1e-9), "{up}");
        for p in [[0.0, 0.0], [3.9, -0.2], [-12.5, 4.0], [1e3, 1.0]] {
            let back = cam.to_world(cam.to_pixels(p, SIZE), SIZE);
            assert!(near(back, DVec2::from(p), 1e-9), "{p:?} -> {back}");
        }
        for px in [[0.0, 0.0], [800.0, 600.0], [123.4, 567.8]] {
            let back = cam.to_pixels(cam.to_world(px, SIZE), SIZE);
            assert!(near(back, DVec2::from(px), 1e-9), "{px:?} -> {back}");
        }
        let (left, right) = cam.visible_x_m(SIZE);
        assert!((left - (3.2 - 400.0 / 310.0)).abs() < 1e-12);
        assert!((right - (3.2 + 400.0 / 310.0)).abs() < 1e-12);
    }

    #[test]
    fn follow_centres_the_hip_and_shows_the_body() {
        for hip_x in [0.0, 1.37, 250.0] {
            let cam = Camera::follow(hip_x, SIZE);
            let hip = cam.to_pixels([hip_x, 0.8], SIZE);
            assert!((hip.x - SIZE.x / 2.0).abs() < 1e-9, "hip at {hip}");
            // the ground and the head (1.6 m) are inside the view
            let ground = cam.to_pixels([hip_x, 0.0], SIZE);
            let head = cam.to_pixels([hip_x, 1.6], SIZE);
            assert!(
                ground.y < SIZE.y && ground.y > 0.8 * SIZE.y,
                "ground {ground}"
            );
            assert!(head.y > 0.0, "head {head}");
            assert_eq!(cam.scale_px_per_m, SIZE.y / VIEW_HEIGHT_M);
        }
        // the window's camera, following with no zoom or pan, is the same camera
        let view = ViewControl {
            look_x_m: 1.37,
            ..Default::default()
        };
        assert_eq!(view.camera(SIZE, 0.0), Camera::follow(1.37, SIZE));
        // a pan moves the hip off centre by as many pixels as it was dragged
        let mut panned = view;
        let cam = panned.camera(SIZE, 0.0);
        panned.drag(DVec2::new(-40.0, 10.0), cam.scale_px_per_m);
        let hip = panned.camera(SIZE, 0.0).to_pixels([1.37, 0.8], SIZE);
        let before = cam.to_pixels([1.37, 0.8], SIZE);
        assert!(near(hip - before, DVec2::new(-40.0, 10.0), 1e-9), "{hip}");
        panned.reset();
        assert_eq!(panned, view);
    }

    #[test]
    fn a_short_viewport_keeps_room_under_the_ground() {
        // 190 points tall: the default framing leaves 17 under the ground
        let short = DVec2::new(600.0, 190.0);
        let plain = Camera::follow(0.0, short);
        let room = |cam: Camera| short.y - cam.to_pixels([0.0, 0.0], short).y;
        assert!((room(plain) - 17.0).abs() < 0.01, "{}", room(plain));
        let lowered = Camera::follow_above(0.0, short, 0.0, 24.0);
        assert!((room(lowered) - 24.0).abs() < 1e-9, "{}", room(lowered));
        // smaller, its top where the default framing's is: the head in view
        let top_m = VIEW_CENTER_Y_M + 0.5 * VIEW_HEIGHT_M;
        assert!(lowered.scale_px_per_m < plain.scale_px_per_m);
        let top = lowered.to_pixels([0.0, top_m], short).y;
        assert!((top - TOP_ROOM_PX).abs() < 1e-9, "{top}");
        assert!(lowered.to_pixels([0.0, 1.6], short).y > 10.0);
        // 79 points tall (UI scale 2.0 on 1024x640), 22 under the ground: the whole
        // body, head to ground, in the 57 points above the labels' room
        let tiny = DVec2::new(256.0, 79.0);
        let cam = Camera::follow_above(0.0, tiny, 0.0, 22.0);
        assert!((tiny.y - cam.to_pixels([0.0, 0.0], tiny).y - 22.0).abs() < 1e-9);
        let head = cam.to_pixels([0.0, 1.6], tiny).y;
        assert!(head > 8.0 && head < 16.0, "{head}");
        assert!((cam.scale_px_per_m - (57.0 - TOP_ROOM_PX) / top_m).abs() < 1e-9);
        // a viewport no taller than the room: the old lowering, nothing undefined
        let flat = Camera::follow_above(0.0, DVec2::new(270.0, 20.0), 0.0, 22.0);
        assert!(flat.scale_px_per_m > 0.0 && flat.center_m.y.is_finite());
        // where there is room, the same framing
        assert_eq!(
            Camera::follow_above(0.0, SIZE, 0.0, 24.0),
            Camera::follow(0.0, SIZE)
        );
        // the window's camera with a floor, and its reset keeps the floor
        let mut view = ViewControl {
            floor_px: 24.0,
            ..Default::default()
        };
        assert_eq!(view.camera(short, 0.0), lowered);
        view.zoom = 2.0;
        view.reset();
        assert_eq!(view.floor_px, 24.0);
    }

    #[test]
    fn zoom_about_a_point_keeps_it_fixed() {
        let cam = Camera::follow(2.0, SIZE);
        let px = DVec2::new(610.0, 120.0);
        let world = cam.to_world(px, SIZE);
        for factor in [0.5, 1.1, 3.0] {
            let z = cam.zoomed_about(factor, px, SIZE);
            assert!((z.scale_px_per_m - cam.scale_px_per_m * factor).abs() < 1e-9);
            assert!(near(z.to_pixels(world, SIZE), px, 1e-9));
        }
        // the window's zoom too, with lanes, clamped to its range
        let mut view = ViewControl {
            look_x_m: 2.0,
            pan_m: DVec2::new(0.3, -0.1),
            zoom: 1.5,
            floor_px: 40.0,
        };
        let world = view.camera(SIZE, 4.2).to_world(px, SIZE);
        view.zoom_about(1.25, px, SIZE, 4.2);
        assert!((view.zoom - 1.875).abs() < 1e-12);
        assert!(near(
            view.camera(SIZE, 4.2).to_pixels(world, SIZE),
            px,
            1e-9
        ));
        view.zoom_about(100.0, px, SIZE, 4.2);
        assert_eq!(view.zoom, ZOOM_RANGE.1);
        assert!(near(
            view.camera(SIZE, 4.2).to_pixels(world, SIZE),
            px,
            1e-9
        ));
        // about the centre: the centre stays
        let mut view = ViewControl::default();
        view.zoom_about(2.0, SIZE / 2.0, SIZE, 0.0);
        assert!(near(view.pan_m, DVec2::ZERO, 1e-12));
    }

    #[test]
    fn fit_shows_the_whole_box() {
        let (min, max) = ([-0.4, -0.05], [2.6, 1.7]);
        let cam = Camera::fit(min, max, SIZE, 0.12);
        for corner in [min, max, [min[0], max[1]], [max[0], min[1]]] {
            let p = cam.to_pixels(corner, SIZE);
            assert!(
                p.cmpge(DVec2::ZERO).all() && p.cmple(SIZE).all(),
                "{corner:?} at {p}"
            );
        }
        assert!(near(cam.center_m, DVec2::new(1.1, 0.825), 1e-12));
    }
}
