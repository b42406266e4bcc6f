//! The tick rule of every plot, the app's and the report's figures': where an axis puts
//! its labelled ticks (the 1-2-5 step that keeps labels apart, three of them wherever
//! three fit) and how a tick's label reads ([`tick_label`]: the decimals its step
//! needs). No GUI type in it: the app's egui_plot axes (`app::axis_ticks`) and the
//! report's plotters axes (`report::axes`) take the same rule with their own fonts.

/// The smallest of 1, 2, 5 × 10ᵏ at least `x` (x > 0).
pub fn nice_step(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|&s| s >= x * (1.0 - 1e-9))
        .unwrap_or(10.0 * p)
}

/// The label of a tick at `value` on a grid of `step` (every plot of the app): as many
/// decimals as the step needs (0.5 → one, 0.25 → two, 2 → none: egui_plot's default
/// rounds −log₁₀ of the step, so a 0.5 step got none and 0.5 read "0" or "1"), in
/// scientific notation where the step is below 1e-3 or the value reaches 1e5
/// (`2.5e-4`), and never "-0". [`axis_label`] is the same rule for one axis's labels
/// together.
pub fn tick_label(value: f64, step: f64) -> String {
    axis_label(value, step, value.abs())
}

/// The label of a tick at `value` on a grid of `step`, on an axis whose largest
/// magnitude is `largest`: [`tick_label`]'s rule with the axis's largest value in place
/// of the tick's own, so that every label of one axis is written alike. Alone, each
/// tick took the decimals its own exponent needed, and one axis read `-5e-4` beside
/// `-1.0e-3` (issue 36.9), or `80000` beside `1e5`; on the axis both read with one
/// decimal (`-5.0e-4`, `-1.0e-3`), and in scientific notation both or neither.
pub fn axis_label(value: f64, step: f64, largest: f64) -> String {
    if !(value.is_finite() && step.is_finite() && step > 0.0) {
        return format!("{value}");
    }
    // a tick at zero computed as −1e-17 is zero
    let value = if value.abs() < step * 1e-6 {
        0.0
    } else {
        value
    };
    if value == 0.0 {
        return "0".into();
    }
    let largest = if largest.is_finite() {
        largest.max(value.abs())
    } else {
        value.abs()
    };
    let step_exp = step.log10();
    if step < 1e-3 || largest >= 1e5 {
        let value_exp = largest.log10().floor();
        let digits = (value_exp - (step_exp - 1e-9).ceil()).max(0.0) as usize;
        let digits = digits.max(((-step_exp + value_exp) - 1e-9).ceil().max(0.0) as usize);
        return format!("{value:.digits$e}");
    }
    let decimals = (-step_exp - 1e-9).ceil().max(0.0) as usize;
    format!("{value:.decimals$}")
}

/// Which way an axis runs: its labels stand side by side (x) or one above the other (y).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisDirection {
    /// Horizontal: labels as wide as their text.
    X,
    /// Vertical: labels one line tall.
    Y,
}

/// How far apart an axis's labels go, in the axis's unit of length (points in the app,
/// pixels in a figure), and how much room one label takes in its font.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisRule {
    /// The direction, which says how much room a label takes.
    pub direction: AxisDirection,
    /// Labels this far apart where three of them fit.
    pub comfortable: f64,
    /// A digit's width in the label font, at least (a minus or a point is narrower).
    pub char_width: f64,
    /// A label line's height.
    pub line_height: f64,
    /// Room kept between two labels.
    pub gap: f64,
}

impl AxisRule {
    /// The room the labels of `step` need between their positions: the widest label's
    /// text (x) or a line (y), and a gap.
    pub fn room(&self, bounds: (f64, f64), step: f64) -> f64 {
        match self.direction {
            AxisDirection::Y => self.line_height + 1.0,
            AxisDirection::X => {
                // the widest label is at an end: it has the largest magnitude (so the
                // most digits before the point, or in its mantissa) or the minus sign
                let (first, last) = tick_range(bounds, step).unwrap_or((0, 0));
                let widest = [first, last]
                    .into_iter()
                    .map(|k| tick_label(k as f64 * step, step).chars().count())
                    .max()
                    .unwrap_or(1);
                widest as f64 * self.char_width + self.gap
            }
        }
    }

    /// The labelled step of an axis showing `bounds` at `value_per_unit` (data per unit
    /// of screen length): the smallest 1-2-5 step [`Self::comfortable`] apart; where
    /// that leaves fewer than three ticks in view, finer steps, as long as their labels
    /// have room ([`Self::room`]).
    ///
    /// With 1-2-5 steps (at most 2.5 from one to the next) three labels fit wherever
    /// the axis is 7.5 rooms long; shorter axes get them where the range allows. For a
    /// range or scale that is not a positive number, 1.
    pub fn labelled_step(&self, bounds: (f64, f64), value_per_unit: f64) -> f64 {
        let span = (bounds.1 - bounds.0).abs();
        if !(span.is_finite() && span > 0.0 && value_per_unit.is_finite() && value_per_unit > 0.0) {
            return 1.0;
        }
        let mut labelled = nice_step(self.comfortable * value_per_unit);
        while tick_count(bounds, labelled) < 3 {
            let f = finer(labelled);
            if f / value_per_unit < self.room(bounds, f) {
                break;
            }
            labelled = f;
        }
        labelled
    }
}

/// The largest of 1, 2, 5 × 10ᵏ below `step` (a 1-2-5 step itself): 0.5 below 1, 1
/// below 2, 2 below 5.
pub fn finer(step: f64) -> f64 {
    nice_step(step * 0.39)
}

/// The first and last multiple of `step` within `bounds`, as multiples (none for a step
/// that is not a positive number, more than 10,000 ticks, or none in view).
fn tick_range(bounds: (f64, f64), step: f64) -> Option<(i64, i64)> {
    let (lo, hi) = (bounds.0.min(bounds.1), bounds.0.max(bounds.1));
    if !(step.is_finite() && step > 0.0 && (hi - lo) / step <= 1e4) {
        return None;
    }
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first <= last).then_some((first, last))
}

/// How many multiples of `step` lie within `bounds` ([`ticks_in`]'s length, without
/// building them).
pub fn tick_count(bounds: (f64, f64), step: f64) -> usize {
    tick_range(bounds, step).map_or(0, |(first, last)| (last - first + 1) as usize)
}

/// The multiples of `step` within `bounds`: the ticks of that step in view (none for a
/// step that is not a positive number, or more than 10,000 of them).
pub fn ticks_in(bounds: (f64, f64), step: f64) -> Vec<f64> {
    tick_range(bounds, step)
        .map(|(first, last)| (first..=last).map(|k| k as f64 * step).collect())
        .unwrap_or_default()
}

/// The range a plot's axis `length` long (points) shows data from `lo` to `hi` on, so
/// that three or more of its labelled ticks ([`AxisRule::labelled_step`]) are in view
/// however short the axis: the data's ends widened to multiples of a 1-2-5 step, two
/// steps apart at least, that step the finest whose ticks lie
/// [`AxisRule::comfortable`] apart once `margin` (a fraction of the range, egui_plot's
/// auto-bounds margin) is added beyond each end. Flat data get a range around their
/// value (±10 %, or ±1 around zero).
///
/// Auto-scaled to the data alone, a 40-point plot of a 10 N·m switching showed one
/// tick (`0`) and no amplitude (issue 21.1). None where the data are not finite or the
/// axis is shorter than two comfortable spacings and the margins.
pub fn aligned_range(
    lo: f64,
    hi: f64,
    length: f64,
    rule: &AxisRule,
    margin: f64,
) -> Option<(f64, f64)> {
    if !(lo.is_finite() && hi.is_finite() && length.is_finite() && margin >= 0.0) {
        return None;
    }
    let (mut lo, mut hi) = (lo.min(hi), lo.max(hi));
    let mid = 0.5 * (lo + hi);
    if hi - lo <= mid.abs() * 1e-9 {
        let half = if mid == 0.0 { 1.0 } else { 0.1 * mid.abs() };
        (lo, hi) = (mid - half, mid + half);
    }
    let usable = length / (1.0 + 2.0 * margin);
    if usable < 2.0 * rule.comfortable {
        return None;
    }
    let mut step = nice_step((hi - lo) / 20.0);
    for _ in 0..64 {
        let mut first = (lo / step + 1e-9).floor();
        let mut last = (hi / step - 1e-9).ceil();
        if last - first < 2.0 {
            // a second step on the side where the data come nearer the end
            if lo - first * step < last * step - hi {
                first -= 1.0;
            } else {
                last += 1.0;
            }
        }
        if usable / (last - first) >= rule.comfortable {
            return Some((first * step, last * step));
        }
        step = nice_step(step * 1.5);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Any data from 1e-9 to 1e6 wide on an axis 56 to 400 points long, with egui_plot's
    /// 5 % margin: the range holds the data, ends on ticks, and the step the axis then
    /// labels puts three or more labels in view.
    #[test]
    fn aligned_ranges_hold_the_data_and_three_labels() {
        let rule = AxisRule {
            direction: AxisDirection::Y,
            comfortable: 24.0,
            char_width: 7.4,
            line_height: 15.0,
            gap: 8.0,
        };
        let mut uniform = crate::test_random::uniform(0x9e37_79b9_7f4a_7c15);
        for _ in 0..20_000 {
            let span = 10f64.powf(-9.0 + 15.0 * uniform());
            let lo = (uniform() - 0.5) * 6.0 * span;
            let hi = lo + span * uniform();
            let length = 56.0 + 344.0 * uniform();
            let margin = 0.05;
            let (a, b) = aligned_range(lo, hi, length, &rule, margin).unwrap();
            assert!(a <= lo && b >= hi, "{lo}..{hi} in {a}..{b}");
            let shown = (a - margin * (b - a), b + margin * (b - a));
            let per_pt = (shown.1 - shown.0) / length;
            let step = rule.labelled_step(shown, per_pt);
            assert!(
                tick_count(shown, step) >= 3,
                "{lo}..{hi} on {length}: {a}..{b}, step {step}"
            );
            // and not the data squeezed into a corner: it spans a sixth at least
            assert!(
                (hi - lo).max(1e-300) >= (b - a) / 6.0 || hi - lo < 1e-9 * span.max(lo.abs()),
                "{lo}..{hi} in {a}..{b}"
            );
        }
        // too short for three labels, or not numbers
        assert_eq!(aligned_range(0.0, 1.0, 50.0, &rule, 0.05), None);
        assert_eq!(aligned_range(f64::NAN, 1.0, 200.0, &rule, 0.05), None);
        // flat data get a range around them
        assert_eq!(
            aligned_range(0.0, 0.0, 100.0, &rule, 0.05),
            Some((-1.0, 1.0))
        );
    }

    /// Steps follow 1-2-5.
    #[test]
    fn steps_are_nice() {
        assert_eq!(nice_step(0.13), 0.2);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(5.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(nice_step(1e-4), 1e-4);
        assert_eq!(nice_step(-1.0), 1.0);
    }

    /// Tick labels by rule, over random ranges from 1e-9 to 1e6 on the 1-2-5 grid:
    /// consecutive ticks never read the same, none reads "-0", each reads back within a
    /// hundredth of its step, and a label stays short (at most 10 characters).
    #[test]
    fn tick_labels_tell_every_tick_apart() {
        let mut uniform = crate::test_random::uniform(0x2545_f491_4f6c_dd1d);
        for _ in 0..20_000 {
            let span = 10f64.powf(-9.0 + 15.0 * uniform());
            let centre = (uniform() - 0.5) * 4.0 * span * 10f64.powf(3.0 * uniform());
            let step = nice_step(span / (2.0 + 8.0 * uniform()));
            let first = ((centre - span / 2.0) / step).floor() as i64;
            let labels: Vec<(f64, String)> = (first..first + 12)
                .map(|k| (k as f64 * step, tick_label(k as f64 * step, step)))
                .collect();
            for w in labels.windows(2) {
                assert_ne!(
                    w[0].1, w[1].1,
                    "step {step}: {} and {} read alike",
                    w[0].0, w[1].0
                );
            }
            for (v, l) in &labels {
                assert_ne!(l, "-0", "{v}");
                let back: f64 = l.parse().unwrap();
                assert!((back - v).abs() <= step * 0.01, "{v} on {step} reads {l}");
                assert!(l.len() <= 10, "{v} on {step} reads {l}");
            }
        }
        // the ones the issue saw, and the notation's switch points
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(-0.5, 0.5), "-0.5");
        assert_eq!(tick_label(1.0, 0.5), "1.0");
        assert_eq!(tick_label(-1e-17, 0.5), "0");
        assert_eq!(tick_label(0.25, 0.05), "0.25");
        assert_eq!(tick_label(400.0, 200.0), "400");
        assert_eq!(tick_label(0.0004, 0.0002), "4e-4");
        assert_eq!(tick_label(0.0015, 0.0005), "1.5e-3");
        assert_eq!(tick_label(0.001, 0.001), "0.001");
        assert_eq!(tick_label(200_000.0, 100_000.0), "2e5");
    }

    /// One axis's labels written alike (issue 36.9: `-5e-4` beside `-1.0e-3`): over
    /// random axes, all in scientific notation or none, each with the same decimals,
    /// every tick told apart and read back within 1 % of its step.
    #[test]
    fn one_axis_writes_its_labels_alike() {
        assert_eq!(axis_label(-5e-4, 5e-4, 1.2e-3), "-5.0e-4");
        assert_eq!(axis_label(-1e-3, 5e-4, 1.2e-3), "-1.0e-3");
        assert_eq!(axis_label(80_000.0, 20_000.0, 110_000.0), "8.0e4");
        assert_eq!(axis_label(100_000.0, 20_000.0, 110_000.0), "1.0e5");
        assert_eq!(axis_label(0.0, 5e-4, 1.2e-3), "0");
        assert_eq!(axis_label(0.5, 0.5, 3.0), tick_label(0.5, 0.5));
        let decimals = |l: &str| {
            let mantissa = l.split('e').next().unwrap_or(l);
            mantissa.split('.').nth(1).map_or(0, str::len)
        };
        let mut uniform = crate::test_random::uniform(0x9e37_79b9_7f4a_7c15);
        for _ in 0..20_000 {
            let span = 10f64.powf(-9.0 + 15.0 * uniform());
            let centre = (uniform() - 0.5) * 4.0 * span * 10f64.powf(3.0 * uniform());
            let step = nice_step(span / (2.0 + 8.0 * uniform()));
            let (lo, hi) = (centre - span / 2.0, centre + span / 2.0);
            let largest = lo.abs().max(hi.abs());
            let labels: Vec<(f64, String)> = ticks_in((lo, hi), step)
                .into_iter()
                .map(|v| (v, axis_label(v, step, largest)))
                .filter(|(_, l)| l != "0")
                .collect();
            let what = format!("step {step} on {lo}..{hi}: {labels:?}");
            let scientific = labels.iter().filter(|(_, l)| l.contains('e')).count();
            assert!(scientific == 0 || scientific == labels.len(), "{what}");
            if let Some((_, first)) = labels.first() {
                let d = decimals(first);
                assert!(labels.iter().all(|(_, l)| decimals(l) == d), "{what}");
            }
            for w in labels.windows(2) {
                assert_ne!(w[0].1, w[1].1, "{what}");
            }
            for (v, l) in &labels {
                let back: f64 = l.parse().unwrap();
                assert!((back - v).abs() <= step * 0.01, "{v} reads {l}: {what}");
            }
        }
    }

    #[test]
    fn ticks_are_counted_without_building_them() {
        assert_eq!(ticks_in((0.05, 0.95), 0.25), vec![0.25, 0.5, 0.75]);
        assert_eq!(tick_count((0.05, 0.95), 0.25), 3);
        assert_eq!(tick_count((0.95, 0.05), 0.25), 3);
        assert_eq!(ticks_in((0.0, 1.0), 0.0), Vec::<f64>::new());
        assert_eq!(tick_count((0.0, 1.0), f64::NAN), 0);
        assert_eq!(tick_count((0.1, 0.2), 1.0), 0);
        assert_eq!(tick_count((-1.0, 1.0), 1.0), 3);
        assert_eq!(tick_count((0.0, 1e5), 1.0), 0, "more than 10,000");
        let x = AxisRule {
            direction: AxisDirection::X,
            comfortable: 64.0,
            char_width: 7.0,
            line_height: 15.0,
            gap: 8.0,
        };
        // the widest label, "-400", is at an end
        assert_eq!(x.room((-450.0, 250.0), 200.0), 4.0 * 7.0 + 8.0);
        assert_eq!(x.room((-50.0, 450.0), 200.0), 3.0 * 7.0 + 8.0);
        let y = AxisRule {
            direction: AxisDirection::Y,
            ..x
        };
        assert_eq!(y.room((-450.0, 250.0), 200.0), 16.0);
        assert_eq!(x.labelled_step((0.0, 0.0), 1.0), 1.0);
        assert_eq!(x.labelled_step((0.0, 10.0), 0.0), 1.0);
        // 10 units on 640: 64 apart is 1
        assert_eq!(x.labelled_step((0.0, 10.0), 10.0 / 640.0), 1.0);
        // 10 units on 100: 64 apart would be 10, one tick; 5 leaves 0 5 10, 50 apart
        assert_eq!(x.labelled_step((0.0, 10.0), 10.0 / 100.0), 5.0);
    }
}
