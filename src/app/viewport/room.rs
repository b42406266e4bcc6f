//! Room for the biped between the viewport's corner texts. The HUD stands at the top
//! right and the legend at the top left; in a short viewport (UI scale 2.0 on a
//! 1024x640 window leaves about 256 x 79 points) the HUD reaches the middle, where the
//! followed hip used to be centred, and its lines lay over the torso. So the camera
//! that follows the hip puts it where the figure clears both texts ([`hip_x`]), and
//! the links' rects ([`link_rects`]) are kept free of those texts by the text layout.

use egui::{Pos2, Rect};

use crate::app::panels::UiSettings;
use crate::render::figure::JOINT_RADIUS_PX;
use crate::render::{FigureInput, Palette};
use crate::sim::model::Pose;

/// Half the width, m, that the figure takes beside its hip above the hip: the erect
/// torso and the head's disc (the gait keeps the torso upright, θ₃ = 0), with a
/// margin for a torso that leans under a disturbance.
pub const TORSO_HALF_WIDTH_M: f64 = 0.08;

/// Half the width, m, that the figure takes beside its hip below it: the feet of the
/// paper's gait reach about L_SL / 2 = 0.57 m from the hip at the switch.
pub const LEGS_HALF_WIDTH_M: f64 = 0.6;

/// The most lines the HUD shows: time, phase, relabeling and five errors.
pub const HUD_MAX_LINES: usize = 8;

/// The HUD's line height and its top margin, points (as the viewport draws it).
pub const HUD_LINE_PT: f32 = 17.0;
/// The HUD's and the legend's top margin, points.
pub const CORNER_TOP_PT: f32 = 8.0;

/// A corner text's room: its inner edge's x (the left edge of the HUD, the right edge
/// of the legend) and its bottom's y, in the viewport's points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corner {
    /// The edge nearer the middle, points.
    pub inner_x: f32,
    /// The bottom, points.
    pub bottom_y: f32,
}

/// Where the followed hip stands, in points from the viewport's left edge, in a
/// viewport `width` wide: the middle, moved as little as clears the figure of `hud`
/// (at its right) and `legend` (at its left). `hip_y` is the hip's height on the
/// screen and `scale` the camera's points per metre; `line` is how far the figure's
/// lines and discs reach beyond the links, points. Where both cannot be cleared the
/// HUD is (it ranks above the legend), and the figure stays in the viewport.
pub fn hip_x(
    width: f32,
    hip_y: f32,
    scale: f32,
    line: f32,
    hud: Option<Corner>,
    legend: Option<Corner>,
) -> f32 {
    let half = |c: &Corner| {
        let m = if c.bottom_y < hip_y - line {
            TORSO_HALF_WIDTH_M
        } else {
            LEGS_HALF_WIDTH_M
        };
        m as f32 * scale + line
    };
    let edge = LEGS_HALF_WIDTH_M as f32 * scale + line;
    if 2.0 * edge > width {
        return 0.5 * width;
    }
    let mut x = 0.5 * width;
    if let Some(l) = &legend {
        x = x.max(l.inner_x + half(l)).min(width - edge);
    }
    if let Some(h) = &hud {
        x = x.min(h.inner_x - half(h));
    }
    x.max(edge)
}

/// How far the figure's lines and discs reach beyond its links' centre lines, points,
/// with lines `thickness` times the default (presenter mode), and 2 points of margin.
pub fn line_reach(thickness: f32) -> f32 {
    JOINT_RADIUS_PX * thickness + 2.0
}

/// One link as drawn on the screen: the segment from `a` to `b`, points, and how far
/// its line and discs reach beyond it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// One end, points.
    pub a: Pos2,
    /// The other end, points.
    pub b: Pos2,
    /// How far the drawing reaches beyond the segment, points.
    pub reach: f32,
}

impl Link {
    /// Whether the link, as drawn, may cover `rect`: the segment meets `rect` grown by
    /// the reach (square at the corners, where the drawing is round: a little
    /// cautious there). A link's bounding box would not do: zoomed in on the biped,
    /// the thigh's box took in the HUD across the viewport, and its lines went.
    pub fn covers(&self, rect: Rect) -> bool {
        segment_meets_rect(self.a, self.b, rect.expand(self.reach))
    }
}

/// Whether the segment from `a` to `b` meets `rect`, edges included (Liang-Barsky
/// clipping of the segment to the rect).
pub fn segment_meets_rect(a: Pos2, b: Pos2, rect: Rect) -> bool {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for (p, q) in [
        (-d.x, a.x - rect.min.x),
        (d.x, rect.max.x - a.x),
        (-d.y, a.y - rect.min.y),
        (d.y, rect.max.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// The five links of `pose` on the screen, `screen` mapping world metres to the
/// viewport's points, each drawn `reach` points beyond its segment.
pub fn links(pose: &Pose, screen: impl Fn([f64; 2]) -> Pos2, reach: f32) -> [Link; 5] {
    let q = pose;
    [
        (q.stance_foot, q.stance_knee),
        (q.stance_knee, q.hip),
        (q.hip, q.head),
        (q.hip, q.swing_knee),
        (q.swing_knee, q.swing_tip),
    ]
    .map(|(a, b)| Link {
        a: screen(a),
        b: screen(b),
        reach,
    })
}

/// The HUD's right margin, points.
pub const HUD_RIGHT_PT: f32 = 10.0;
/// Where the legend's texts start (right of their dots), points.
pub const LEGEND_TEXT_PT: f32 = 26.0;
/// The legend's row height, points.
pub const LEGEND_ROW_PT: f32 = 18.0;

/// The legend's rows for the overlays shown, each with its colour; none in a viewport
/// narrower than 560 points, which keeps the HUD (F1 explains the colours).
pub fn legend_rows(
    settings: &UiSettings,
    input: &FigureInput,
    palette: &Palette,
    width: f32,
) -> Vec<(&'static str, [f32; 4])> {
    if width < 560.0 {
        return Vec::new();
    }
    let mut legend = vec![
        ("leg A", palette.legs[0]),
        ("leg B", palette.legs[1]),
        ("desired swing path (dashed)", palette.desired_path),
        ("actual swing path", palette.actual_path),
    ];
    if settings.overlays.ground_reaction && input.ground.is_some() {
        legend.push(("ground force, CoP on the sole", palette.force_ok));
        legend.push(("red: a real foot would slip or tip", palette.infeasible));
    }
    if settings.overlays.joint_angles {
        legend.push(("joint angle q (arc)", palette.angle));
    }
    if settings.overlays.joint_torques {
        legend.push(("joint torque τ (ring)", palette.torque));
        legend.push(("disturbance τ_dist (thin ring)", palette.disturbance));
    }
    legend
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCALE: f32 = 50.0;
    const LINE: f32 = 8.5;

    /// Wide enough: the hip stays in the middle.
    #[test]
    fn a_wide_viewport_keeps_the_hip_in_the_middle() {
        let hud = Corner {
            inner_x: 600.0,
            bottom_y: 144.0,
        };
        let legend = Corner {
            inner_x: 220.0,
            bottom_y: 170.0,
        };
        let x = hip_x(900.0, 180.0, 180.0, LINE, Some(hud), Some(legend));
        assert_eq!(x, 450.0);
        assert_eq!(hip_x(900.0, 180.0, 180.0, LINE, None, None), 450.0);
    }

    /// A viewport as short as UI scale 2.0 leaves on 1024x640, 290 points wide, the HUD from x = 108 down past
    /// the hip. The hip goes left of the HUD by the legs' half width, and the legs
    /// still fit in the viewport.
    #[test]
    fn a_short_viewport_moves_the_hip_left_of_the_hud() {
        let hud = Corner {
            inner_x: 108.0,
            bottom_y: 144.0,
        };
        let x = hip_x(290.0, 40.0, SCALE, LINE, Some(hud), None);
        let legs = LEGS_HALF_WIDTH_M as f32 * SCALE + LINE;
        assert_eq!(x, 108.0 - legs);
        assert!(x - legs >= 0.0 && x < 145.0, "{x}");
        // a HUD that ends above the hip only needs the torso cleared
        let high = Corner {
            inner_x: 108.0,
            bottom_y: 30.0,
        };
        let torso = TORSO_HALF_WIDTH_M as f32 * SCALE + LINE;
        assert_eq!(
            hip_x(290.0, 40.0, SCALE, LINE, Some(high), None),
            108.0 - torso
        );
    }

    /// The legend pushes the hip right; where the HUD and the legend leave less room
    /// than the figure needs, the HUD is cleared; and the figure never leaves the
    /// viewport's left edge.
    #[test]
    fn the_hud_ranks_above_the_legend_and_the_edge_above_both() {
        let legend = Corner {
            inner_x: 240.0,
            bottom_y: 170.0,
        };
        let legs = LEGS_HALF_WIDTH_M as f32 * SCALE + LINE;
        assert_eq!(
            hip_x(400.0, 100.0, SCALE, LINE, None, Some(legend)),
            240.0 + legs
        );
        let hud = Corner {
            inner_x: 260.0,
            bottom_y: 144.0,
        };
        assert_eq!(
            hip_x(400.0, 100.0, SCALE, LINE, Some(hud), Some(legend)),
            260.0 - legs
        );
        let wide_hud = Corner {
            inner_x: 10.0,
            bottom_y: 144.0,
        };
        assert_eq!(hip_x(400.0, 100.0, SCALE, LINE, Some(wide_hud), None), legs);
        // a legend that would push the legs past the right edge stops there
        let wide_legend = Corner {
            inner_x: 390.0,
            bottom_y: 170.0,
        };
        assert_eq!(
            hip_x(400.0, 100.0, SCALE, LINE, None, Some(wide_legend)),
            400.0 - legs
        );
        // a viewport narrower than the legs: the middle
        assert_eq!(hip_x(40.0, 100.0, SCALE, LINE, Some(wide_hud), None), 20.0);
    }

    /// Each link runs between its joints on the screen and covers what its drawing
    /// reaches; a text in the empty corner of a diagonal link's bounding box is clear
    /// of it.
    #[test]
    fn the_links_cover_their_segments_and_reach_only() {
        let pose = Pose {
            stance_foot: [0.0, 0.0],
            stance_knee: [0.1, 0.45],
            hip: [0.2, 0.9],
            head: [0.2, 1.6],
            swing_knee: [0.4, 0.5],
            swing_tip: [0.5, 0.05],
        };
        let screen = |p: [f64; 2]| Pos2::new(100.0 * p[0] as f32, 200.0 - 100.0 * p[1] as f32);
        let links = links(&pose, screen, 5.0);
        let ends = [
            (pose.stance_foot, pose.stance_knee),
            (pose.stance_knee, pose.hip),
            (pose.hip, pose.head),
            (pose.hip, pose.swing_knee),
            (pose.swing_knee, pose.swing_tip),
        ];
        let dot = |p: Pos2| Rect::from_center_size(p, egui::Vec2::splat(1.0));
        for (l, (a, b)) in links.iter().zip(ends) {
            assert_eq!((l.a, l.b, l.reach), (screen(a), screen(b), 5.0));
            // its ends and middle, and 4.9 points beside its middle
            let mid = l.a + 0.5 * (l.b - l.a);
            let normal = (l.b - l.a).normalized().rot90();
            for p in [l.a, l.b, mid, mid + 4.9 * normal, mid - 4.9 * normal] {
                assert!(
                    l.covers(Rect::from_center_size(p, egui::Vec2::ZERO)),
                    "{p:?}"
                );
            }
            // 8 points beside its middle, clear: a dot 1 point wide grown by the reach
            // is a square 5.5 points each side, whose corner reaches 7.8 points
            assert!(!l.covers(dot(mid + 8.0 * normal)), "{l:?}");
            assert!(!l.covers(dot(mid - 8.0 * normal)), "{l:?}");
        }
        // the torso: the line from (20, 110) to (20, 40), 5 points each side
        assert!(links[2].covers(dot(Pos2::new(25.0, 40.0))));
        assert!(!links[2].covers(dot(Pos2::new(26.0, 75.0))));
        assert!(!links[2].covers(dot(Pos2::new(20.0, 31.0))));
        // the swing thigh from (20, 110) to (40, 150): its box's far corner is clear
        assert!(!links[3].covers(dot(Pos2::new(38.0, 113.0))));
        assert!(Rect::from_two_pos(links[3].a, links[3].b).contains(Pos2::new(38.0, 113.0)));
        // a segment through a rect with neither end in it, and one beside it
        let r = Rect::from_min_max(Pos2::new(10.0, 10.0), Pos2::new(20.0, 20.0));
        assert!(segment_meets_rect(
            Pos2::new(0.0, 15.0),
            Pos2::new(30.0, 15.0),
            r
        ));
        assert!(!segment_meets_rect(
            Pos2::new(0.0, 25.0),
            Pos2::new(30.0, 25.0),
            r
        ));
        assert!(!segment_meets_rect(
            Pos2::new(0.0, 0.0),
            Pos2::new(8.0, 30.0),
            r
        ));
        assert!(segment_meets_rect(
            Pos2::new(15.0, 15.0),
            Pos2::new(15.0, 15.0),
            r
        ));
        assert_eq!(line_reach(1.0), JOINT_RADIUS_PX + 2.0);
        assert_eq!(line_reach(1.6), JOINT_RADIUS_PX * 1.6 + 2.0);
    }
}
