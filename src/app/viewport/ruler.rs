//! The ground's distance labels: how far under the ground they go, how far apart,
//! and whether the hint fits under them.

/// Where the distance labels and the hint go, given the `room` in points between the
/// ground line and the viewport's bottom.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RulerLayout {
    /// Whether the labels fit at all (presenter mode at 1024x640 leaves 15 points:
    /// the ticks stay, the numbers go).
    pub labels: bool,
    /// How far under the ground the labels' tops are (16 points where there is room).
    pub label_dy: f32,
    /// Whether the hint fits under the labels.
    pub hint_below: bool,
}

impl RulerLayout {
    /// The labels' font size, in points.
    pub const LABEL_SIZE: f32 = 12.0;
    /// The hint's.
    pub const HINT_SIZE: f32 = 11.0;

    /// Labels 16 points under the ground where they fit, closer (down to 8, clear of
    /// the ticks) on a short viewport, none where even that would be cut; the hint
    /// under them only if it fits too.
    pub fn for_room(room: f32) -> Self {
        let label_dy = (room - Self::LABEL_SIZE - 4.0).clamp(Self::MIN_LABEL_DY, 16.0);
        let labels_end = label_dy + Self::LABEL_SIZE + 2.0;
        Self {
            labels: labels_end <= room,
            label_dy,
            hint_below: room - labels_end >= Self::HINT_SIZE + 6.0,
        }
    }

    /// The closest the labels come to the ground, in points: the ticks reach 7 below.
    pub const MIN_LABEL_DY: f32 = 8.0;

    /// The room under the ground the camera keeps for the labels, points: the labels
    /// at their closest, and 2 to spare.
    pub const ROOM: f32 = Self::MIN_LABEL_DY + Self::LABEL_SIZE + 2.0;

    /// The labels' step, m, at `scale` points per metre, the widest label `label_pt`
    /// wide: every 0.5 m where a metre is over 250 points, else the first of 1, 2 and
    /// 5 m times a power of ten that keeps the labels 8 points apart (at UI scale 2.0
    /// on a 1024x640 window a metre is 38 points, and every other "10.0 m" label was
    /// left out for touching its neighbours).
    pub fn step_m(scale: f64, label_pt: f32) -> f64 {
        if scale > 250.0 {
            return 0.5;
        }
        let room = f64::from(label_pt) + 8.0;
        let mut decade = 1.0;
        while decade < 1e6 {
            for step in [1.0, 2.0, 5.0].map(|k| k * decade) {
                if step * scale >= room {
                    return step;
                }
            }
            decade *= 10.0;
        }
        1e6
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The labels sit 16 points under the ground with room to spare, closer on a short
    /// viewport and never past its bottom where 22 points are left (1024x640), and not
    /// at all where even that would cut them; the hint goes under them only where it
    /// fits.
    #[test]
    fn the_ruler_fits_the_room_under_the_ground() {
        let roomy = RulerLayout::for_room(60.0);
        assert_eq!(
            roomy,
            RulerLayout {
                labels: true,
                label_dy: 16.0,
                hint_below: true
            }
        );
        // the room the camera keeps is enough
        assert!(RulerLayout::for_room(RulerLayout::ROOM).labels);
        for room in [22.0f32, 25.0, 30.0, 37.0, 60.0] {
            let r = RulerLayout::for_room(room);
            assert!(r.labels, "{room}: {r:?}");
            assert!(r.label_dy >= RulerLayout::MIN_LABEL_DY, "{room}: {r:?}");
            assert!(
                r.label_dy + RulerLayout::LABEL_SIZE <= room,
                "{room}: labels cut, {r:?}"
            );
            if r.hint_below {
                let labels_end = r.label_dy + RulerLayout::LABEL_SIZE;
                assert!(
                    room - labels_end >= RulerLayout::HINT_SIZE + 6.0,
                    "{room}: {r:?}"
                );
            }
        }
        let short = RulerLayout::for_room(22.0);
        assert_eq!(short.label_dy, 8.0);
        assert!(!short.hint_below);
        // presenter mode at 1024x640: no room for numbers that would not be cut
        for room in [10.0f32, 15.0, 21.9] {
            let r = RulerLayout::for_room(room);
            assert!(!r.labels && !r.hint_below, "{room}: {r:?}");
        }
        assert!(!RulerLayout::for_room(37.0).hint_below);
        assert!(RulerLayout::for_room(50.0).hint_below);
    }

    /// Every 0.5 m close up, every metre at the default framing, every 2 or 5 m where
    /// a metre is shorter than a label and its gap; never closer than that.
    #[test]
    fn the_labels_keep_apart() {
        assert_eq!(RulerLayout::step_m(300.0, 35.0), 0.5);
        assert_eq!(RulerLayout::step_m(180.0, 35.0), 1.0);
        assert_eq!(RulerLayout::step_m(43.0, 35.0), 1.0);
        assert_eq!(RulerLayout::step_m(38.0, 35.0), 2.0);
        assert_eq!(RulerLayout::step_m(15.0, 35.0), 5.0);
        assert_eq!(RulerLayout::step_m(3.0, 35.0), 20.0);
        for scale in [0.01, 0.7, 5.0, 38.0, 99.0, 250.0] {
            for label in [20.0f32, 35.0, 60.0] {
                let step = RulerLayout::step_m(scale, label);
                assert!(step * scale >= f64::from(label) + 8.0, "{scale} {label}");
                // and no sparser than needed: the 1-2-5 step below would crowd
                // the 1-2-5 step below it (1 and 2 halve, 5 goes to 2)
                let mantissa = step / 10f64.powf(step.log10().floor());
                let below = if (mantissa - 5.0).abs() < 1e-9 {
                    step * 0.4
                } else {
                    step / 2.0
                };
                assert!(
                    step == 1.0 || below * scale < f64::from(label) + 8.0,
                    "{scale} {label}: {step}"
                );
            }
        }
    }
}
