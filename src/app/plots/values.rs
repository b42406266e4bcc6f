//! What a plot reads out and writes: the 1-2-5 tick steps, the compared runs' line
//! styles, the hover readout of the sample nearest the pointer, and a plot's data as
//! CSV.

use crate::sim::{JOINT_NAMES, Sample};
pub use crate::ticks::{axis_label, nice_step, tick_label};

/// Most columns a plot's line is drawn in ([`decimate`], [`drawn_columns`]).
pub const DRAWN_COLUMNS: usize = 800;

/// Pixels of plot a drawn column spans ([`drawn_columns`]): two columns a pixel. A
/// line's points overlap then as they did at [`DRAWN_COLUMNS`] on the widest plots,
/// so that a feathered 1.5-point line keeps its weight on steep stretches (at one
/// column every 2 or 3 pixels it thinned to a broken hairline there, looked at under
/// Xvfb), and a narrow plot draws fewer. A line's cost under a software rasterizer
/// is its triangles: a dashed or dotted run of a comparison along a zigzag of 1,600
/// points took half of compare mode's frame (issue 23).
pub const COLUMN_PX: f32 = 0.5;

/// The columns a plot `width_pt` points wide draws its lines in: one per
/// [`COLUMN_PX`] pixels, from 25 to [`DRAWN_COLUMNS`].
pub fn drawn_columns(width_pt: f32, pixels_per_point: f32) -> usize {
    let px = width_pt.max(0.0) * pixels_per_point.max(0.1);
    ((px / COLUMN_PX).round() as usize).clamp(25, DRAWN_COLUMNS)
}

/// Min-max decimation, as oscilloscopes draw: the time span cut into `columns` equal
/// columns, and of the points in each only the lowest and the highest kept, in their
/// order (plus the first and last point of all). What is drawn has, in every column,
/// the same lowest and highest value as the data, so no peak is lost, in at most
/// 2 · columns + 2 points: 5 s at 1 ms is 5,000 points a series, 15 series a frame.
/// Points with fewer than that are returned as they are.
pub fn decimate(points: Vec<[f64; 2]>, columns: usize) -> Vec<[f64; 2]> {
    let n = points.len();
    if columns == 0 || n <= 2 * columns + 2 {
        return points;
    }
    let (t0, t1) = (points[0][0], points[n - 1][0]);
    let width = (t1 - t0) / columns as f64;
    if !(width.is_finite() && width > 0.0) {
        return points;
    }
    let column = |t: f64| (((t - t0) / width) as usize).min(columns - 1);
    let mut out = Vec::with_capacity(2 * columns + 2);
    out.push(points[0]);
    let mut i = 1;
    while i < n - 1 {
        let c = column(points[i][0]);
        let (mut lo, mut hi) = (i, i);
        let mut j = i + 1;
        while j < n - 1 && column(points[j][0]) == c {
            if points[j][1] < points[lo][1] {
                lo = j;
            }
            if points[j][1] > points[hi][1] {
                hi = j;
            }
            j += 1;
        }
        out.push(points[lo.min(hi)]);
        if hi != lo {
            out.push(points[lo.max(hi)]);
        }
        i = j;
    }
    out.push(points[n - 1]);
    out
}

/// The line style of the `k`-th run of a comparison (main solid): the joints keep
/// their colours and the runs differ by style.
pub fn run_line_style(k: usize) -> egui_plot::LineStyle {
    match k % 4 {
        0 => egui_plot::LineStyle::Solid,
        1 => egui_plot::LineStyle::Dashed { length: 8.0 },
        2 => egui_plot::LineStyle::Dotted { spacing: 5.0 },
        _ => egui_plot::LineStyle::Dashed { length: 3.0 },
    }
}

/// The sample of `points` (in time order) nearest to `t_s`.
pub fn nearest_sample<'s>(points: &[&'s Sample], t_s: f64) -> Option<&'s Sample> {
    let i = points.partition_point(|s| s.t_s < t_s);
    let after = points.get(i);
    let before = i.checked_sub(1).and_then(|k| points.get(k));
    match (before, after) {
        (Some(b), Some(a)) => Some(if t_s - b.t_s <= a.t_s - t_s { b } else { a }),
        (b, a) => b.or(a).copied(),
    }
}

/// The decimals that give a range `span` wide three significant digits: none for
/// 100 to 999, two for 1 to 9.99, six for 1e-4 (at most 12; four where the range is
/// empty or not a number).
pub fn readout_decimals(span: f64) -> usize {
    if !(span.is_finite() && span > 0.0) {
        return 4;
    }
    (2.0 - span.log10().floor()).clamp(0.0, 12.0) as usize
}

/// The hover readout: the time of the sample nearest the pointer and the value of
/// each shown series at it, e.g. `t = 1.234 s` then `q0 ankle  +0.123 deg` per line,
/// with three significant digits of the range the shown series span in `points`
/// ([`readout_decimals`]): an error of 1e-4° reads `+0.000100`, a torque of 412 N·m
/// `+412`.
pub fn readout(
    points: &[&Sample],
    t_s: f64,
    rows: &[usize],
    value: &dyn Fn(&Sample, usize) -> f64,
    unit: &str,
) -> Option<String> {
    let s = nearest_sample(points, t_s)?;
    let (lo, hi) = points
        .iter()
        .flat_map(|p| rows.iter().map(move |&i| value(p, i)))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    let decimals = readout_decimals(hi - lo);
    let mut text = format!("t = {:.3} s", s.t_s);
    for &i in rows {
        text.push_str(&format!(
            "\nq{i} {:<12} {} {unit}",
            JOINT_NAMES[i],
            crate::app::style::number_text::signed(value(s, i), decimals)
        ));
    }
    Some(text)
}

/// The data a plot shows: `t_s` then one column per series (`q0_ankle_N·m` ...), one
/// row per point, numbers in shortest round-trip form, written by the `csv` crate.
pub fn plot_csv(
    points: &[&Sample],
    rows: &[usize],
    value: &dyn Fn(&Sample, usize) -> f64,
    unit: &str,
) -> String {
    let unit = unit.replace(' ', "");
    let mut header = vec!["t_s".to_string()];
    header.extend(
        rows.iter()
            .map(|&i| format!("q{i}_{}_{unit}", JOINT_NAMES[i].replace(' ', "_"))),
    );
    let mut out = csv::Writer::from_writer(Vec::new());
    // writing into memory cannot fail
    let _ = out.write_record(&header);
    for s in points {
        let record = std::iter::once(s.t_s)
            .chain(rows.iter().map(|&i| value(s, i)))
            .map(|v| v.to_string());
        let _ = out.write_record(record);
    }
    String::from_utf8(out.into_inner().unwrap_or_default()).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hover readout names the sample nearest the pointer (ties to the earlier
    /// one, past the ends the end samples) and the value of every shown series there.
    #[test]
    fn the_readout_gives_the_nearest_samples_values() {
        let base = crate::app::test_sample(0.0);
        let samples: Vec<Sample> = (0..5)
            .map(|i| {
                let mut s = base;
                s.t_s = 1.0 + 0.01 * i as f64;
                s.tau = [i as f64, -2.0 * i as f64, 0.5, 0.0, 1e-3 * i as f64];
                s
            })
            .collect();
        let refs: Vec<&Sample> = samples.iter().collect();
        let near = |t: f64| nearest_sample(&refs, t).map(|s| s.t_s);
        assert_eq!(near(1.012), Some(1.01));
        assert_eq!(near(1.016), Some(1.02));
        assert_eq!(near(1.015), Some(1.01), "a tie goes to the earlier sample");
        assert_eq!(near(-5.0), Some(1.0));
        assert_eq!(near(9.0), Some(1.04));
        assert_eq!(nearest_sample(&[], 1.0).map(|s| s.t_s), None);
        // the shown series span -8 to 0.004 N·m: two decimals, and a value they
        // would write as 0.00 in the HUD's two significant digits (issue 36.9)
        let text = readout(&refs, 1.031, &[1, 4], &|s, i| s.tau[i], "N·m").unwrap();
        assert_eq!(
            text,
            "t = 1.030 s\nq1 stance knee  -6.00 N·m\nq4 swing knee   +3.0e-3 N·m"
        );
        // the swing knee alone spans 0.004: five decimals
        let text = readout(&refs, 1.031, &[4], &|s, i| s.tau[i], "N·m").unwrap();
        assert_eq!(text, "t = 1.030 s\nq4 swing knee   +0.00300 N·m");
        assert_eq!(readout_decimals(900.0), 0);
        assert_eq!(readout_decimals(100.0), 0);
        assert_eq!(readout_decimals(99.9), 1);
        assert_eq!(readout_decimals(2.0), 2);
        assert_eq!(readout_decimals(0.00017), 6);
        assert_eq!(readout_decimals(1e-30), 12);
        assert_eq!(readout_decimals(0.0), 4);
        assert_eq!(readout_decimals(f64::NAN), 4);
    }

    /// A plot's CSV: a header naming each series with its unit, one row per point,
    /// numbers that read back to the same values.
    #[test]
    fn a_plots_csv_holds_what_it_shows() {
        let base = crate::app::test_sample(0.0);
        let samples: Vec<Sample> = (0..3)
            .map(|i| {
                let mut s = base;
                s.t_s = 0.1 * i as f64;
                s.tau = [1.0 / 3.0 * i as f64, -2.5, 0.0, 0.0, 7.0];
                s
            })
            .collect();
        let refs: Vec<&Sample> = samples.iter().collect();
        let text = plot_csv(&refs, &[0, 4], &|s, i| s.tau[i], "N·m");
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "t_s,q0_ankle_N·m,q4_swing_knee_N·m");
        assert_eq!(lines.len(), 4);
        let last: Vec<f64> = lines[3].split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(last, vec![0.2, 2.0 / 3.0, 7.0]);
    }

    /// Compared runs keep the joints' colours and differ by line style: four runs, four
    /// styles.
    #[test]
    fn compared_runs_have_distinct_line_styles() {
        let styles: Vec<_> = (0..4).map(run_line_style).collect();
        for a in 0..4 {
            for b in a + 1..4 {
                assert_ne!(styles[a], styles[b]);
            }
        }
        assert_eq!(styles[0], egui_plot::LineStyle::Solid);
    }

    /// Decimation keeps, in every column, the lowest and the highest value of the
    /// data (so the drawn envelope contains every sample), draws a subsequence of the
    /// data in time order, with the first and last points, in at most 2 · columns + 2
    /// points; short data is drawn whole.
    #[test]
    fn decimation_keeps_every_columns_envelope() {
        let mut uniform = crate::test_random::uniform(0x9e37_79b9_7f4a_7c15);
        for case in 0..200 {
            let n = 500 + (uniform() * 9000.0) as usize;
            let columns = 20 + (uniform() * 400.0) as usize;
            let t0 = uniform() * 100.0;
            // a smooth wave, spikes and noise: the peaks a plot must not lose
            let points: Vec<[f64; 2]> = (0..n)
                .map(|k| {
                    let t = t0 + k as f64 * 0.001;
                    let spike = if uniform() < 0.002 {
                        50.0 * (uniform() - 0.5)
                    } else {
                        0.0
                    };
                    [t, (t * 7.0).sin() + spike + 0.1 * uniform()]
                })
                .collect();
            let drawn = decimate(points.clone(), columns);
            if n <= 2 * columns + 2 {
                assert_eq!(drawn, points);
                continue;
            }
            assert!(
                drawn.len() <= 2 * columns + 2,
                "case {case}: {}",
                drawn.len()
            );
            assert_eq!(
                (drawn[0], drawn[drawn.len() - 1]),
                (points[0], points[n - 1])
            );
            // a subsequence, in order
            let mut k = 0;
            for d in &drawn {
                while points[k] != *d {
                    k += 1;
                }
            }
            let (a, b) = (points[0][0], points[n - 1][0]);
            let col = |t: f64| (((t - a) / ((b - a) / columns as f64)) as usize).min(columns - 1);
            let mut lo = vec![f64::INFINITY; columns];
            let mut hi = vec![f64::NEG_INFINITY; columns];
            for d in &drawn {
                lo[col(d[0])] = lo[col(d[0])].min(d[1]);
                hi[col(d[0])] = hi[col(d[0])].max(d[1]);
            }
            for p in &points {
                let c = col(p[0]);
                assert!(
                    lo[c] <= p[1] && p[1] <= hi[c],
                    "case {case}: {p:?} outside column {c}"
                );
            }
        }
        // at most the drawn columns: a 5 s window at 1 ms becomes 1,602 points
        let five_s: Vec<[f64; 2]> = (0..5001)
            .map(|k| [k as f64 * 0.001, (k as f64).sin()])
            .collect();
        assert!(decimate(five_s, DRAWN_COLUMNS).len() <= 2 * DRAWN_COLUMNS + 2);
        // a plot's columns follow its pixels: 240 points at 1x is 480 columns, 300 at
        // 1.4x the most; a sliver still draws 25
        assert_eq!(drawn_columns(240.0, 1.0), 480);
        assert_eq!(drawn_columns(300.0, 1.4), DRAWN_COLUMNS);
        assert_eq!(drawn_columns(10.0, 1.0), 25);
        assert_eq!(drawn_columns(5.0, 1.0), 25);
        // a comparison's dashed and dotted runs take a sixth
        use crate::app::plots::series::run_columns;
        assert_eq!(
            [run_columns(480, 0), run_columns(480, 1), run_columns(60, 2)],
            [480, 80, 25]
        );
        assert_eq!(drawn_columns(-5.0, 1.0), 25);
    }
}
