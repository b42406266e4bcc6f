//! One layout of the viewport's text: the failure message, the HUD, the runs' labels,
//! the legend, the ground's distance labels, the joint angles' values and the hint are
//! gathered first and placed by priority; an item that would leave the viewport or
//! overlap one placed before it is left out, so that no text is drawn over text.

use std::sync::Arc;

use egui::{Color32, Galley, Painter, Pos2, Rect};

use super::viewport_room::Link;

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
    /// (at UI scale 2.0 the HUD lay over the torso); the failure message is on its own
    /// backing, and the run, angle and ground labels belong beside what they label.
    pub fn keeps_off_figure(self) -> bool {
        matches!(self, TextRole::Hud | TextRole::Legend | TextRole::Hint)
    }
}

/// One text to place: its galley at `pos` (top-left), and what is drawn with it.
struct TextItem {
    role: TextRole,
    pos: Pos2,
    galley: Arc<Galley>,
    color: Color32,
    /// A filled circle drawn with it (a legend row's colour): centre, radius, colour.
    dot: Option<(Pos2, f32, Color32)>,
    /// A backing panel drawn under it, and its colour.
    backing: Option<(Rect, Color32)>,
}

impl TextItem {
    /// What it covers: the text, its dot and its backing.
    fn rect(&self) -> Rect {
        let mut r = Rect::from_min_size(self.pos, self.galley.size());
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
        let pos = align.anchor_size(at, galley.size()).min;
        self.items.push(TextItem {
            role,
            pos,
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

    /// Which items the layout keeps, in the order they were added: by role, then in
    /// the order added, each kept if it lies inside `area` and overlaps no reserved
    /// rect, none kept before it (1 point apart at least) and, for the corner texts,
    /// none of the figure's links. The HUD's lines stop at the first one left out, so
    /// that it never shows a line without those above it.
    fn placed(&self, area: Rect) -> Vec<bool> {
        let mut order: Vec<usize> = (0..self.items.len()).collect();
        order.sort_by_key(|&i| self.items[i].role);
        // reserved rects as they are: the ruler's labels sit just clear of the ticks
        let mut kept: Vec<Rect> = self.reserved.iter().map(|r| r.shrink(0.5)).collect();
        let mut keep = vec![false; self.items.len()];
        let mut hud_cut = false;
        for i in order {
            let item = &self.items[i];
            let r = item.rect();
            let clear_of_figure =
                !item.role.keeps_off_figure() || self.figure.iter().all(|f| !f.covers(r));
            let fits = area.contains_rect(r)
                && clear_of_figure
                && kept.iter().all(|k| !k.expand(0.5).intersects(r));
            if item.role == TextRole::Hud {
                hud_cut |= !fits;
                if hud_cut {
                    continue;
                }
            }
            if fits {
                kept.push(r.expand(0.5));
                keep[i] = true;
            }
        }
        keep
    }

    /// The rects of the items kept in `area`, as they will be drawn.
    #[cfg(test)]
    pub fn kept_rects(&self, area: Rect) -> Vec<(TextRole, Rect)> {
        self.placed(area)
            .iter()
            .zip(&self.items)
            .filter(|(k, _)| **k)
            .map(|(_, item)| (item.role, item.rect()))
            .collect()
    }

    /// Draws what the layout keeps in `area`.
    pub fn paint(self, painter: &Painter, area: Rect) {
        let keep = self.placed(area);
        for (item, kept) in self.items.into_iter().zip(keep) {
            if !kept {
                continue;
            }
            if let Some((panel, color)) = item.backing {
                painter.rect_filled(panel, 4.0, color);
            }
            if let Some((c, radius, color)) = item.dot {
                painter.circle_filled(c, radius, color);
            }
            painter.galley(item.pos, item.galley, item.color);
        }
    }
}

#[cfg(test)]
#[path = "viewport_text_tests.rs"]
mod tests;
