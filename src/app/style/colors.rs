//! The app's colours by meaning: the plots' (each joint, the timeline's cursor, the
//! second run of a comparison); the viewport's are the renderer's
//! [`crate::render::figure::Palette`]. Any two that can be on a plot together are at
//! least `MIN_ROLE_DISTANCE` (ΔE 25) apart in CIELAB, and each at least
//! `MIN_BACKGROUND_DISTANCE` (40) from the plot's background, in both themes (tested).

use egui::Color32;

#[cfg(test)]
use crate::render::figure::{MIN_BACKGROUND_DISTANCE, MIN_ROLE_DISTANCE};
use crate::sim::N;

/// Joint colours in the plots (both themes).
pub const JOINT_COLORS: [Color32; N] = [
    Color32::from_rgb(230, 85, 70),
    Color32::from_rgb(90, 180, 90),
    Color32::from_rgb(80, 150, 240),
    Color32::from_rgb(240, 180, 40),
    Color32::from_rgb(190, 100, 220),
];

/// The timeline's cursor: a neutral line no joint has.
pub fn cursor_color(dark: bool) -> Color32 {
    if dark {
        Color32::from_rgb(235, 235, 235)
    } else {
        Color32::from_rgb(40, 41, 51)
    }
}

/// Run B of the history's A/B overlay (run A takes the joint's colour).
pub fn run_b_color(dark: bool) -> Color32 {
    if dark {
        Color32::from_rgb(0, 210, 210)
    } else {
        Color32::from_rgb(0, 150, 150)
    }
}

/// The colours of a comparison's runs, main first, in the dark theme: its torso tint,
/// its name over the viewport, its row of the live table.
const RUN_COLORS_DARK: [[f32; 4]; 4] = [
    [0.93, 0.93, 0.93, 1.0],
    [0.30, 0.85, 0.40, 1.0],
    [0.95, 0.35, 0.85, 1.0],
    [0.95, 0.85, 0.25, 1.0],
];

/// The same hues, darker, on the light theme's near-white: the dark theme's near-white
/// main run and yellow third run were unreadable there (presenter mode named its
/// main run in white on white).
const RUN_COLORS_LIGHT: [[f32; 4]; 4] = [
    [0.16, 0.16, 0.20, 1.0],
    [0.00, 0.52, 0.25, 1.0],
    [0.72, 0.15, 0.60, 1.0],
    [0.62, 0.45, 0.00, 1.0],
];

/// How many runs a comparison tells apart by colour (main included).
pub const RUN_COLOR_COUNT: usize = RUN_COLORS_DARK.len();

/// The colour of the `k`-th run of a comparison (0: the main run), in a theme.
pub fn run_color(k: usize, dark: bool) -> [f32; 4] {
    let colors = if dark {
        RUN_COLORS_DARK
    } else {
        RUN_COLORS_LIGHT
    };
    colors[k % colors.len()]
}

/// The plots' background in a theme (egui's extreme background).
#[cfg(test)]
pub fn plot_background(dark: bool) -> Color32 {
    if dark {
        egui::Visuals::dark().extreme_bg_color
    } else {
        egui::Visuals::light().extreme_bg_color
    }
}

/// The colours that can be on one plot together, by name.
#[cfg(test)]
pub fn plot_roles(dark: bool) -> Vec<(String, Color32)> {
    let mut roles: Vec<(String, Color32)> = JOINT_COLORS
        .iter()
        .enumerate()
        .map(|(i, c)| (format!("q{i}"), *c))
        .collect();
    roles.push(("timeline cursor".into(), cursor_color(dark)));
    roles.push(("run B".into(), run_b_color(dark)));
    roles
}

/// A colour as the renderer's RGBA.
#[cfg(test)]
pub fn rgba(c: Color32) -> [f32; 4] {
    let [r, g, b, a] = c.to_srgba_unmultiplied();
    [r, g, b, a].map(|v| f32::from(v) / 255.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::figure::{Palette, delta_e};

    fn assert_apart(what: &str, roles: &[(String, [f32; 4])], background: [f32; 4]) {
        for (i, (a, ca)) in roles.iter().enumerate() {
            let bg = delta_e(*ca, background);
            assert!(
                bg >= MIN_BACKGROUND_DISTANCE,
                "{what}: {a} is {bg:.1} from the background"
            );
            for (b, cb) in &roles[i + 1..] {
                let d = delta_e(*ca, *cb);
                assert!(
                    d >= MIN_ROLE_DISTANCE,
                    "{what}: {a} and {b} are only {d:.1} apart"
                );
            }
        }
    }

    /// One colour per meaning: the clashes (the cursor and q3, the torque
    /// rings and leg A, the ground force and the desired path, history A and B) are
    /// gone, and so is any other pair closer than ΔE 25, in both themes.
    #[test]
    fn colours_on_screen_together_are_told_apart() {
        for dark in [true, false] {
            let plots: Vec<(String, [f32; 4])> = plot_roles(dark)
                .into_iter()
                .map(|(n, c)| (n, rgba(c)))
                .collect();
            assert_apart("plots", &plots, rgba(plot_background(dark)));
            let palette = if dark { Palette::DARK } else { Palette::LIGHT };
            let view: Vec<(String, [f32; 4])> = palette
                .roles()
                .iter()
                .map(|(n, c)| (n.to_string(), *c))
                .collect();
            assert_apart("viewport", &view, palette.background);
        }
        // a comparison's runs, named over the viewport in their colours
        for dark in [true, false] {
            let palette = if dark { Palette::DARK } else { Palette::LIGHT };
            let runs: Vec<(String, [f32; 4])> = (0..RUN_COLOR_COUNT)
                .map(|k| (format!("run {k}"), run_color(k, dark)))
                .collect();
            assert_apart("runs", &runs, palette.background);
        }
        // the pairs the issue named, by name
        let p = Palette::DARK;
        assert!(delta_e(p.torque, p.legs[0]) >= MIN_ROLE_DISTANCE);
        assert!(delta_e(p.force_ok, p.desired_path) >= MIN_ROLE_DISTANCE);
        // the ground force and the disturbance ring, both violet at ΔE 43, read alike
        // on a projector (issue 36, usability 4): the ring is magenta, twice as far
        for p in [Palette::DARK, Palette::LIGHT] {
            let d = delta_e(p.force_ok, p.disturbance);
            assert!(
                d >= 2.0 * MIN_ROLE_DISTANCE,
                "ground force and disturbance {d:.1}"
            );
        }
        assert!(delta_e(rgba(cursor_color(true)), rgba(JOINT_COLORS[3])) >= MIN_ROLE_DISTANCE);
        assert!(delta_e(rgba(run_b_color(true)), rgba(JOINT_COLORS[0])) >= MIN_ROLE_DISTANCE);
    }

    /// ΔE of the CIELAB conversion against known values: white is L* 100, black 0,
    /// and sRGB red is (53.24, 80.09, 67.20).
    #[test]
    fn cielab_matches_the_reference_values() {
        let lab = crate::render::figure::cielab([1.0, 0.0, 0.0, 1.0]);
        assert!(
            (lab[0] - 53.24).abs() < 0.05
                && (lab[1] - 80.09).abs() < 0.1
                && (lab[2] - 67.20).abs() < 0.1,
            "{lab:?}"
        );
        assert!((crate::render::figure::cielab([1.0; 4])[0] - 100.0).abs() < 0.01);
        assert!(delta_e([0.0, 0.0, 0.0, 1.0], [1.0; 4]) > 99.9);
    }
}
