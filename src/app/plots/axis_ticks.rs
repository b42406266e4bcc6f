//! Where an axis of the app's plots puts its labelled ticks: the 1-2-5 step that keeps
//! labels apart, and never fewer than three of them on a plot with room for three.
//!
//! egui_plot labels every grid mark whose step lies more than the axis's label
//! spacing apart on screen (and whose text fits that gap); its default spacer offers
//! powers of ten, which leave one tick, or only 0, on a short plot (presenter mode at
//! 1024x640, the small multiples). [`axis_steps`] picks the steps from the visible range
//! and the axis length instead, and [`label_spacing`] is the spacing that
//! labels the labelled step and hides the finer one. The rule itself is
//! [`crate::ticks`]'s, which the report's figures take too.

use crate::ticks::{AxisDirection, AxisRule};
use crate::ticks::{finer, nice_step};

/// egui_plot's base step is this many points of data (`Plot::grid_spacing`'s
/// default lower end, which the app keeps): the data per point is the base step over
/// it.
pub const GRID_SPACING_MIN_PT: f64 = 8.0;

/// The body font's text, in points (egui's 13-point proportional font): a digit's
/// width, at least (digits 7.3, a minus or a point narrower), and a line's height.
const CHAR_PT: f64 = 7.4;
const LINE_PT: f64 = 15.0;
/// Room kept between two labels, points.
const GAP_PT: f64 = 8.0;

/// The time and x axes: labels 64 points apart where three fit.
pub const X_RULE: AxisRule = AxisRule {
    direction: AxisDirection::X,
    comfortable: 64.0,
    char_width: CHAR_PT,
    line_height: LINE_PT,
    gap: GAP_PT,
};

/// The y axes: labels 24 points apart where three fit.
pub const Y_RULE: AxisRule = AxisRule {
    direction: AxisDirection::Y,
    comfortable: 24.0,
    ..X_RULE
};

/// egui_plot draws the labels of a step more than this far apart (and whose text fits
/// the gap) at full strength ([`label_spacing`]); [`axis_steps`] keeps the fine grid
/// closer than this, so that it is not labelled.
const LABEL_SPACING_PT: f32 = 14.0;

/// An axis's label spacing for egui_plot: every step [`axis_steps`] labels is drawn at
/// full strength, the fine grid (closer than 14 points) not at all.
pub fn label_spacing() -> std::ops::RangeInclusive<f32> {
    LABEL_SPACING_PT..=LABEL_SPACING_PT + 0.5
}

/// The fine, labelled and strong grid steps of an axis showing `bounds` at
/// `value_per_pt` (the data per point of screen):
/// - labelled: [`AxisRule::labelled_step`], the smallest 1-2-5 step `comfortable`
///   apart, or finer ones where that leaves fewer than three ticks and theirs fit;
/// - fine: the largest 1-2-5 step below it that lies closer than the label spacing,
///   so that it is drawn as lines and never labelled;
/// - strong: about four labelled steps.
pub fn axis_steps(bounds: (f64, f64), value_per_pt: f64, rule: AxisRule) -> [f64; 3] {
    let span = (bounds.1 - bounds.0).abs();
    if !(span.is_finite() && span > 0.0 && value_per_pt.is_finite() && value_per_pt > 0.0) {
        return [1.0, 1.0, 1.0];
    }
    let labelled = rule.labelled_step(bounds, value_per_pt);
    let mut fine = finer(labelled);
    while fine / value_per_pt > f64::from(LABEL_SPACING_PT) {
        fine = finer(fine);
    }
    [fine, labelled, nice_step(labelled * 4.0)]
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::ticks::{tick_label, ticks_in};

    /// What egui_plot labels with these steps: the marks of the finest step more than
    /// the label spacing apart (coarser steps' marks are among them).
    fn labelled(bounds: (f64, f64), per_pt: f64, rule: AxisRule) -> (f64, Vec<f64>) {
        let steps = axis_steps(bounds, per_pt, rule);
        let shown = f64::from(*label_spacing().start());
        let step = steps
            .into_iter()
            .filter(|s| s / per_pt > shown)
            .fold(f64::INFINITY, f64::min);
        (step, ticks_in(bounds, step))
    }

    #[test]
    fn short_plots_get_three_labels() {
        // a 75-point frame showing ±450 N·m: 200 N·m apart (16.7 points), not 500
        let (step, ticks) = labelled((-450.0, 450.0), 900.0 / 75.0, Y_RULE);
        assert_eq!(step, 200.0);
        assert_eq!(ticks, vec![-400.0, -200.0, 0.0, 200.0, 400.0]);
        // 5 s of time on a 122-point frame (one plot per joint): 1 s apart, not 2 s
        let (step, ticks) = labelled((10.3, 15.3), 5.0 / 122.0, X_RULE);
        assert_eq!(step, 1.0);
        assert_eq!(ticks, vec![11.0, 12.0, 13.0, 14.0, 15.0]);
        // a tall plot keeps its comfortable spacing
        let (step, _) = labelled((-1.0, 1.0), 2.0 / 400.0, Y_RULE);
        assert_eq!(step, 0.2);
        // where even the finest fitting labels are too few, no cramming
        let (step, ticks) = labelled((-450.0, 450.0), 900.0 / 40.0, Y_RULE);
        assert_eq!((step, ticks), (500.0, vec![0.0]));
    }

    #[test]
    fn the_fine_grid_is_closer_than_the_label_spacing() {
        let per_pt = 5.0 / 600.0;
        let [fine, labelled, strong] = axis_steps((0.0, 5.0), per_pt, X_RULE);
        assert_eq!([fine, labelled, strong], [0.1, 1.0, 5.0]);
        assert!(fine / per_pt <= f64::from(LABEL_SPACING_PT));
        // the fine grid skips a step that would be labelled (5 is 15 points apart)
        let [fine, labelled, _] = axis_steps((0.0, 100.0), 100.0 / 300.0, Y_RULE);
        assert_eq!((fine, labelled), (2.0, 10.0));
        assert_eq!(ticks_in((0.05, 0.95), 0.25), vec![0.25, 0.5, 0.75]);
        assert_eq!(ticks_in((0.0, 1.0), 0.0), Vec::<f64>::new());
        assert_eq!(axis_steps((1.0, 1.0), 0.1, X_RULE), [1.0; 3]);
        assert_eq!(X_RULE.room((0.0, 10.0), 5.0), 2.0 * CHAR_PT + GAP_PT);
        assert_eq!(
            [finer(1.0), finer(2.0), finer(5.0), finer(0.02)],
            [0.5, 1.0, 2.0, 0.01]
        );
    }

    proptest! {
        /// Any range from 1e-9 to 1e6 wide, anywhere, on an axis 50 to 2,000 points
        /// long: the labels have room, no two read alike, and there are three of them
        /// wherever a finer 1-2-5 step would not fit, which is always so on an axis 7.5
        /// rooms long.
        #[test]
        fn labels_fit_read_apart_and_are_three_where_they_can_be(
            width_exp in -9.0f64..6.0,
            centre in -1e3f64..1e3,
            length_pt in 50.0f64..2000.0,
            y_axis in any::<bool>(),
        ) {
            let rule = if y_axis { Y_RULE } else { X_RULE };
            let width = 10f64.powf(width_exp);
            let bounds = (centre * width - width / 2.0, centre * width + width / 2.0);
            let per_pt = width / length_pt;
            let (step, ticks) = labelled(bounds, per_pt, rule);
            let gap = step / per_pt;
            prop_assert!(
                gap >= rule.room(bounds, step).min(rule.comfortable),
                "{step} is {gap} points apart"
            );
            if ticks.len() < 3 {
                let f = finer(step);
                prop_assert!(f / per_pt < rule.room(bounds, f), "{bounds:?}: {ticks:?}");
                prop_assert!(length_pt < 7.5 * rule.room(bounds, f), "{length_pt}");
            }
            let texts: Vec<String> = ticks.iter().map(|&v| tick_label(v, step)).collect();
            for pair in texts.windows(2) {
                prop_assert_ne!(&pair[0], &pair[1], "{:?}", texts);
            }
        }
    }
}
