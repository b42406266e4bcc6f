//! One layout of the viewport's text: the failure message, the HUD, the runs' labels,
//! the legend, the ground's distance labels, the joint angles' values and the hint are
//! gathered first and placed by priority; an item that would leave the viewport or
//! overlap one placed before it is left out, so that no text is drawn over text.

use std::sync::Arc;

use egui::{Color32, Galley, Painter, Pos2, Rect};

use crate::app::viewport::room::Link;

/// What a text is, most important first: the order in which the layout places them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum TextRole {
    /// Why the run failed, on its own backing.
    Failure,
    /// The heads-up display: time, step, errors.
    Hud,
    /// The compared runs' names above their heads.
    RunLabel,
    /// The legend's rows (each with its colour dot).
    Legend,
    /// The ground's distance labels.
    Ruler,
    /// The joint angles' values beside their arcs.
    AngleLabel,
    /// How to zoom and pan.
    Hint,
}

impl TextRole {
    /// Whether a text of this role stays off the figure's links: the corner texts do
    /// (at UI scale 2.0 the HUD lay over the torso), and so do the runs' names and the
    /// joint angles' values, which try places around what they label until one is
    /// clear (issue 36.4: q0's value lay over the shank, q2's on the torso); the
    /// failure message is on its own backing, and the ground's labels sit under the
    /// ground line, which no link crosses.
    pub fn keeps_off_figure(self) -> bool {
        matches!(
            self,
            TextRole::Hud
                | TextRole::Legend
                | TextRole::Hint
                | TextRole::RunLabel
                | TextRole::AngleLabel
        )
    }
}

/// One text to place: its galley at `pos` (top-left) or, where that is not clear, at
/// the first of `alternatives` that is, and what is drawn with it.
struct TextItem {
    role: TextRole,
    pos: Pos2,
    /// Other top-left corners to try, in order, where `pos` is not clear.
    alternatives: Vec<Pos2>,
    galley: Arc<Galley>,
    color: Color32,
    /// A filled circle drawn with it (a legend row's colour): centre, radius, colour.
    dot: Option<(Pos2, f32, Color32)>,
    /// A backing panel drawn under it, and its colour.
    backing: Option<(Rect, Color32)>,
}

impl TextItem {
    /// What it covers with its text's top-left corner at `pos`: the text, its dot and
    /// its backing (which stay where they were given: only a plain text has
    /// alternatives).
    fn rect_at(&self, pos: Pos2) -> Rect {
        let mut r = Rect::from_min_size(pos, self.galley.size());
        if let Some((c, radius, _)) = self.dot {
            r = r.union(Rect::from_center_size(c, egui::Vec2::splat(2.0 * radius)));
        }
        if let Some((b, _)) = self.backing {
            r = r.union(b);
        }
        r
    }
}

/// The viewport's texts, gathered for one layout.
#[derive(Default)]
pub struct TextLayer {
    items: Vec<TextItem>,
    /// What the figure draws that no text may cover (the ground line and its ticks).
    reserved: Vec<Rect>,
    /// The figure's links, which the corner texts may not cover
    /// ([`TextRole::keeps_off_figure`]).
    figure: Vec<Link>,
}

impl TextLayer {
    /// Keeps every text off `rect`: a text that would cover it is left out, as if it
    /// were a text placed first. At UI scale 2.0 on a 1280x800 window the HUD's last
    /// line was drawn across the ground line and its ticks.
    pub fn reserve(&mut self, rect: Rect) {
        self.reserved.push(rect);
    }

    /// Keeps the corner texts (HUD, legend, hint) off `link`, one of the figure's: a
    /// HUD line that would cover it is left out, and every HUD line under it.
    pub fn keep_off_figure(&mut self, link: Link) {
        self.figure.push(link);
    }

    /// Adds `galley`, anchored at `at` by `align`, in `color`.
    pub fn add(
        &mut self,
        role: TextRole,
        at: Pos2,
        align: egui::Align2,
        galley: Arc<Galley>,
        color: Color32,
    ) {
        self.add_first_clear(role, &[at], align, galley, color);
    }

    /// Adds `galley`, anchored by `align` at the first of `anchors` where it is clear
    /// of every text placed before it, of the reserved rects and (for the roles that
    /// keep off it) of the figure; left out where none is. Nothing is added for no
    /// anchor.
    pub fn add_first_clear(
        &mut self,
        role: TextRole,
        anchors: &[Pos2],
        align: egui::Align2,
        galley: Arc<Galley>,
        color: Color32,
    ) {
        let size = galley.size();
        let mut corners = anchors.iter().map(|&a| align.anchor_size(a, size).min);
        let Some(pos) = corners.next() else {
            return;
        };
        self.items.push(TextItem {
            role,
            pos,
            alternatives: corners.collect(),
            galley,
            color,
            dot: None,
            backing: None,
        });
    }

    /// Adds a legend row: its dot and its text.
    pub fn add_with_dot(
        &mut self,
        role: TextRole,
        pos: Pos2,
        galley: Arc<Galley>,
        color: Color32,
        dot: (Pos2, f32, Color32),
    ) {
        self.add(role, pos, egui::Align2::LEFT_TOP, galley, color);
        if let Some(last) = self.items.last_mut() {
            last.dot = Some(dot);
        }
    }

    /// Adds a text on a backing panel `margin` wider on each side.
    pub fn add_backed(
        &mut self,
        role: TextRole,
        pos: Pos2,
        galley: Arc<Galley>,
        color: Color32,
        backing: Color32,
        margin: f32,
    ) {
        let panel = Rect::from_min_size(pos, galley.size()).expand(margin);
        self.add(role, pos, egui::Align2::LEFT_TOP, galley, color);
        if let Some(last) = self.items.last_mut() {
            last.backing = Some((panel, backing));
        }
    }

    /// Where the layout places each item, in the order they were added (`None`: left
    /// out): by role, then in the order added, each at the first of its places that
    /// lies inside `area` and overlaps no reserved rect, none kept before it (1 point
    /// apart at least) and, for the roles that keep off it, none of the figure's
    /// links. The HUD's lines stop at the first one left out, so that it never shows
    /// a line without those above it.
    fn placed(&self, area: Rect) -> Vec<Option<Pos2>> {
        let mut order: Vec<usize> = (0..self.items.len()).collect();
        order.sort_by_key(|&i| self.items[i].role);
        // reserved rects as they are: the ruler's labels sit just clear of the ticks
        let mut kept: Vec<Rect> = self.reserved.iter().map(|r| r.shrink(0.5)).collect();
        let mut keep = vec![None; self.items.len()];
        let mut hud_cut = false;
        for i in order {
            let item = &self.items[i];
            let fits = |r: Rect| {
                let clear_of_figure =
                    !item.role.keeps_off_figure() || self.figure.iter().all(|f| !f.covers(r));
                area.contains_rect(r)
                    && clear_of_figure
                    && kept.iter().all(|k| !k.expand(0.5).intersects(r))
            };
            let place = std::iter::once(item.pos)
                .chain(item.alternatives.iter().copied())
                .find(|&p| fits(item.rect_at(p)));
            if item.role == TextRole::Hud {
                hud_cut |= place.is_none();
                if hud_cut {
                    continue;
                }
            }
            if let Some(p) = place {
                kept.push(item.rect_at(p).expand(0.5));
                keep[i] = Some(p);
            }
        }
        keep
    }

    /// Which items the layout keeps in `area`, in the order they were added.
    #[cfg(test)]
    pub fn kept(&self, area: Rect) -> Vec<bool> {
        self.placed(area).iter().map(Option::is_some).collect()
    }

    /// The rects of the items kept in `area`, as they will be drawn.
    #[cfg(test)]
    pub fn kept_rects(&self, area: Rect) -> Vec<(TextRole, Rect)> {
        self.placed(area)
            .iter()
            .zip(&self.items)
            .filter_map(|(p, item)| p.map(|p| (item.role, item.rect_at(p))))
            .collect()
    }

    /// Draws what the layout keeps in `area`.
    pub fn paint(self, painter: &Painter, area: Rect) {
        let keep = self.placed(area);
        for (item, place) in self.items.into_iter().zip(keep) {
            let Some(pos) = place else {
                continue;
            };
            if let Some((panel, color)) = item.backing {
                painter.rect_filled(panel, 4.0, color);
            }
            if let Some((c, radius, color)) = item.dot {
                painter.circle_filled(c, radius, color);
            }
            painter.galley(pos, item.galley, item.color);
        }
    }
}

/// The centres a run's name of `size` may take near its biped's `head`, the `k`-th
/// run's, best first. Overlaid bipeds nearly share a head: the names stack down left of
/// it, a line apart, the `k`-th on row `k` first, then the rows below and above, then
/// the same rows right of it; in lanes each name is above its own head first, then
/// higher, then beside it. Where the bipeds separate, a name that its row would put on
/// another's name or link takes the next clear place (issue 36.3: the third run's
/// name was left out once the bipeds drifted apart).
pub fn run_label_centers(head: Pos2, size: egui::Vec2, k: usize, overlaid: bool) -> Vec<Pos2> {
    let row = size.y + 2.0;
    let rows: Vec<f32> = if overlaid {
        let k = k as f32;
        (0..6)
            .map(|d| k + d as f32)
            .chain((1..4).map(|d| k - d as f32))
            .collect()
    } else {
        vec![0.0, 1.0, -1.0, 2.0]
    };
    let mut centers = Vec::new();
    if !overlaid {
        let above = head.y - 14.0 - size.y / 2.0;
        centers.extend((0..3).map(|d| Pos2::new(head.x, above - row * d as f32)));
    }
    // beside the head, then farther out, past the other bipeds' heads
    for gap in [16.0, 56.0, 96.0] {
        let left = head.x - gap - size.x / 2.0;
        let right = head.x + gap + size.x / 2.0;
        for x in [left, right] {
            centers.extend(rows.iter().map(|r| Pos2::new(x, head.y + row * r)));
        }
    }
    centers
}

/// The places a joint angle's value may take around its joint, best first: pixels
/// beyond the arc's radius and the direction (radians from up, clockwise) of the
/// value's centre. First on the arc's bisector `mid_rad` just outside it, then turned
/// by 20° steps either way, then a step farther out; the layout takes the first that
/// is clear of the links and of the other values.
pub fn angle_label_places(mid_rad: f64) -> Vec<(f32, f64)> {
    let step = 20f64.to_radians();
    let mut places = Vec::new();
    for beyond_px in [16.0, 30.0, 46.0, 64.0] {
        places.push((beyond_px, mid_rad));
        for k in 1..9 {
            let turn = step * f64::from(k);
            places.push((beyond_px, mid_rad + turn));
            places.push((beyond_px, mid_rad - turn));
        }
        places.push((beyond_px, mid_rad + std::f64::consts::PI));
    }
    places
}

#[cfg(test)]
#[path = "text_tests.rs"]
mod tests;
