//! The plot buffer and the plots panel: compared runs, its width, its folded controls.

use super::*;

#[test]
fn the_plots_receive_data_and_stay_bounded() {
    let mut config = Config::preset("case2-smc").unwrap();
    config.simulation.steps = 70;
    let out = sim::run(&config).unwrap();
    let mut buffer = PlotBuffer::default();
    buffer.extend(out.samples.iter().copied());
    // bounded to 60 s of samples
    assert!(buffer.len() <= 60_001 + 1, "{}", buffer.len());
    let window = buffer.window(5.0);
    assert!(!window.is_empty() && window.len() <= 1200);
    assert!(window.last().unwrap().t_s - window[0].t_s > 4.9);
    assert!(buffer.current_step().all(|s| s.step == 69));
    // and the plot panel draws them
    let mut harness = Harness::new_ui_state(
        move |ui, settings: &mut panels::UiSettings| {
            gaitlab::app::plots::plots_ui(ui, &buffer, None, &[], settings, &Default::default());
        },
        panels::UiSettings::default(),
    );
    harness.set_size(egui::vec2(1200.0, 320.0));
    harness.run();
    assert!(harness.query_by_label_contains("Tracking error").is_some());
}

/// Compared runs in the plots: one row names each run's line style (the joints keep
/// their colours), and "one plot per joint" draws them as small multiples; every
/// glyph of the panel is in the app's fonts.
#[test]
fn compared_runs_are_told_apart_by_line_style_and_per_joint_plots_draw() {
    use gaitlab::app::plots::TrackView;
    use gaitlab::sim::MetricsAccumulator;
    let config = Config::preset("case2-smc").unwrap();
    let out = sim::run(&config).unwrap();
    let mut a = PlotBuffer::default();
    a.extend(out.samples.iter().copied());
    let ctc = sim::run(&Config::preset("case2-ctc").unwrap()).unwrap();
    let mut b = PlotBuffer::default();
    b.extend(ctc.samples.iter().copied());
    let mut harness = Harness::new_ui_state(
        move |ui, settings: &mut panels::UiSettings| {
            let view = |label: &str, buffer| TrackView {
                label: label.into(),
                buffer,
                running: MetricsAccumulator::default(),
                failed: None,
                color: [0.93, 0.93, 0.93, 1.0],
            };
            let main = view("SMC boundary layer", &a);
            let others = [view("CTC", &b)];
            gaitlab::app::plots::plots_ui(
                ui,
                &a,
                Some(&main),
                &others,
                settings,
                &Default::default(),
            );
        },
        panels::UiSettings::default(),
    );
    harness.set_size(egui::vec2(1200.0, 420.0));
    harness.run();
    assert!(harness.query_by_label("——— SMC boundary layer").is_some());
    assert!(harness.query_by_label("– – – CTC").is_some());
    harness.get_by_label("one plot per joint").click();
    harness.run();
    assert!(harness.state().per_joint_plots);
    harness.run();
}

/// At the widths the plots panel has in a 1024x640 window (678 points), a 1280x800
/// one (934) and a 1024x640 one in presenter mode (446), nothing of its controls lies
/// past its right edge: the rows wrap whole widgets (a slider with its value and
/// label, a combo box with its label), and on the narrow panel the joints go by
/// number. The plots that fit (three, or two at 446) share the width; the others lie
/// wholly past the edge, in the row that scrolls, none cut. Before, at 1024x640, the
/// plot window's slider ran past the edge and the third plot was cut.
#[test]
fn the_plots_panel_fits_its_width() {
    use egui_kittest::kittest::NodeT;
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    for (width, plots_in_view) in [(678.0f32, 3), (934.0, 3), (446.0, 2)] {
        let mut buffer = PlotBuffer::default();
        buffer.extend(out.samples.iter().copied());
        let mut harness = Harness::new_ui_state(
            move |ui, (settings, right): &mut (panels::UiSettings, f32)| {
                *right = ui.max_rect().right();
                gaitlab::app::plots::plots_ui(
                    ui,
                    &buffer,
                    None,
                    &[],
                    settings,
                    &Default::default(),
                );
            },
            (panels::UiSettings::default(), 0.0),
        );
        harness.set_size(egui::vec2(width + 16.0, 315.0));
        // a compound widget learns its width in the first frame
        harness.run_steps(3);
        let right = harness.state().1;
        assert!((right - width).abs() < 20.0, "the panel's edge at {right}");
        let short = width < gaitlab::app::plots::NARROW_PANEL;
        assert_eq!(harness.query_by_label("q1 stance knee").is_none(), short);
        assert_eq!(harness.query_by_label("q1").is_some(), short);
        let plots_top = harness.get_by_label_contains("Tracking error").rect().top();
        let (mut controls, mut in_view, mut past) = (0, 0, 0);
        for node in harness.root().children_recursive() {
            let ak = node.accesskit_node();
            let Some(b) = ak.bounding_box() else {
                continue;
            };
            let what = format!("{:?} {:?} ends at {}", ak.role(), ak.label(), b.x1);
            if (b.y1 as f32) <= plots_top {
                controls += 1;
                assert!(
                    b.x1 as f32 <= right + 0.5,
                    "at {width} points, {what} past {right}"
                );
            } else if b.y1 - b.y0 > 100.0 {
                // a plot's frame
                if b.x1 as f32 <= right + 0.5 {
                    in_view += 1;
                } else {
                    // its y axis, 48 points left of its frame, too
                    assert!(
                        b.x0 as f32 - 48.0 >= right,
                        "at {width} points, a plot is cut: {what}"
                    );
                    past += 1;
                }
            }
        }
        assert!(controls > 8, "{controls} controls");
        assert_eq!(
            (in_view, past),
            (plots_in_view, 3 - plots_in_view),
            "at {width}"
        );
    }
}

/// On a short plots panel (presenter mode at 1024x640) the plots' controls start
/// folded under "Plot options", so that the plots keep their height; unfolded, they
/// are all there. A panel of ordinary height shows them without a header.
#[test]
fn a_short_plots_panel_folds_its_controls() {
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 2;
    let out = sim::run(&config).unwrap();
    for (height, short) in [(200.0f32, true), (320.0, false)] {
        let mut buffer = PlotBuffer::default();
        buffer.extend(out.samples.iter().copied());
        let mut harness = Harness::new_ui_state(
            move |ui, settings: &mut panels::UiSettings| {
                gaitlab::app::plots::plots_ui(
                    ui,
                    &buffer,
                    None,
                    &[],
                    settings,
                    &Default::default(),
                );
            },
            panels::UiSettings::default(),
        );
        harness.set_size(egui::vec2(700.0, height + 16.0));
        harness.run();
        assert_eq!(harness.query_by_label("Plot options").is_some(), short);
        assert_eq!(
            harness.query_by_label("one plot per joint").is_none(),
            short
        );
        let plot_top = harness.get_by_label_contains("Tracking error").rect().top();
        if short {
            assert!(plot_top < 60.0, "the plots start high: {plot_top}");
            harness.get_by_label("Plot options").click();
            harness.run();
            harness.get_by_label("one plot per joint").click();
            harness.run();
            assert!(harness.state().per_joint_plots);
        }
    }
}

/// A tick label's value, if the text is one (`-0.5`, `2.5e-4`).
fn tick_value(text: &str) -> Option<f64> {
    text.parse::<f64>().ok()
}

/// A plot's frame and its painted tick labels: x (none where its time axis is not in
/// view), y (none where the plot is not wholly in view).
type PlotTicks = (egui::Rect, Option<Vec<String>>, Option<Vec<String>>);

/// The labelled ticks of each plot, as painted: for each plot frame (the plots'
/// accesskit nodes below the first plot's title, 20 points tall or more) wholly within
/// `right` and `bottom` (the others lie past the edges, in the row that scrolls, and
/// are painted as they are scrolled to), the numbers left of it (y; none for one
/// partly below `bottom`) and, for a plot with its time axis in view (`t [s]` under
/// it), under it (x; none otherwise).
fn painted_ticks(
    harness: &Harness<'_, panels::UiSettings>,
    ppp: f32,
    right: f32,
    bottom: f32,
) -> Vec<PlotTicks> {
    use egui_kittest::kittest::NodeT;
    let texts: Vec<(String, egui::Rect)> = harness
        .output()
        .shapes
        .iter()
        .filter_map(|s| match &s.shape {
            egui::epaint::Shape::Text(t) => {
                Some((t.galley.text().to_string(), t.visual_bounding_rect()))
            }
            _ => None,
        })
        .filter(|(_, r)| r.is_positive())
        .collect();
    // the rectangles painted, each with what of it can be seen (its clip)
    let rects: Vec<(egui::Rect, egui::Rect)> = harness
        .output()
        .shapes
        .iter()
        .filter_map(|s| match &s.shape {
            egui::epaint::Shape::Rect(r) => Some((r.rect, s.clip_rect)),
            _ => None,
        })
        .collect();
    let plots_top = texts
        .iter()
        .find(|(t, _)| t.starts_with("Tracking error"))
        // scrolled down past it, every plot frame lies below
        .map_or(f32::NEG_INFINITY, |(_, r)| r.bottom());
    let mut plots = Vec::new();
    for node in harness.root().children_recursive() {
        let ak = node.accesskit_node();
        let (Some(b), egui::accesskit::Role::Unknown) = (ak.bounding_box(), ak.role()) else {
            continue;
        };
        let frame = egui::Rect::from_min_max(
            egui::pos2(b.x0 as f32 / ppp, b.y0 as f32 / ppp),
            egui::pos2(b.x1 as f32 / ppp, b.y1 as f32 / ppp),
        );
        if frame.top() < plots_top - 1.0
            || frame.height() < 20.0
            || frame.width() < 100.0
            || frame.right() > right + 0.5
        {
            continue;
        }
        // in view: its background painted whole within what the plots row shows
        let in_view = frame.bottom() <= bottom + 1.0
            && rects.iter().any(|(r, clip)| {
                (r.min - frame.min).length() < 2.0
                    && (r.max - frame.max).length() < 2.0
                    && clip.expand(1.0).contains_rect(frame)
            });
        if !in_view {
            // past the row's edge, scrolled to: found, not read
            plots.push((frame, None, None));
            continue;
        }
        let below = |r: &egui::Rect| {
            r.center().x >= frame.left() - 1.0
                && r.center().x <= frame.right() + 1.0
                && r.top() >= frame.bottom() - 1.0
                && r.top() <= frame.bottom() + 40.0
        };
        let timed = texts.iter().any(|(t, r)| t == "t [s]" && below(r));
        let x = timed.then(|| {
            texts
                .iter()
                .filter(|(t, r)| {
                    tick_value(t).is_some() && below(r) && r.top() <= frame.bottom() + 20.0
                })
                .map(|(t, _)| t.clone())
                .collect()
        });
        let y: Vec<String> = texts
            .iter()
            .filter(|(t, r)| {
                tick_value(t).is_some()
                    && r.center().y >= frame.top() - 1.0
                    && r.center().y <= frame.bottom() + 1.0
                    && r.right() <= frame.left() + 1.0
                    && r.right() >= frame.left() - 50.0
            })
            .map(|(t, _)| t.clone())
            .collect();
        plots.push((frame, x, Some(y)));
    }
    plots
}

/// Scrolls the panel down (accesskit's scroll-down, 100 pixels) where a plot's frame
/// passes `bottom`; returns whether there was one. (Scroll-into-view would not do: the
/// plots row, a horizontal scroll area, takes the vertical target too, and egui drops
/// it there.)
fn scroll_to_a_plot_below(
    harness: &Harness<'_, panels::UiSettings>,
    ppp: f32,
    bottom: f32,
) -> bool {
    use egui_kittest::kittest::NodeT;
    for node in harness.root().children_recursive() {
        let ak = node.accesskit_node();
        let (Some(b), egui::accesskit::Role::Unknown) = (ak.bounding_box(), ak.role()) else {
            continue;
        };
        let (top, bottom_pt) = (b.y0 as f32 / ppp, b.y1 as f32 / ppp);
        if bottom_pt - top >= 20.0
            && (b.x1 - b.x0) as f32 / ppp >= 100.0
            && bottom_pt > bottom + 1.0
        {
            node.scroll_down();
            return true;
        }
    }
    false
}

/// An axis's labels read as a rule would have them: three or more, none two alike, all
/// with the same decimals (scientific ones aside). Returns what is wrong.
fn axis_fault(labels: &[String]) -> Option<String> {
    let mut distinct = labels.to_vec();
    distinct.sort();
    distinct.dedup();
    if distinct.len() != labels.len() {
        return Some(format!("labels alike: {labels:?}"));
    }
    if labels.len() < 3 {
        return Some(format!("{} labels: {labels:?}", labels.len()));
    }
    let decimals = |t: &String| t.split_once('.').map_or(0, |(_, d)| d.len());
    let plain: Vec<&String> = labels
        .iter()
        .filter(|t| !t.contains('e') && *t != "0")
        .collect();
    if plain.windows(2).any(|w| decimals(w[0]) != decimals(w[1])) {
        return Some(format!("decimals differ: {labels:?}"));
    }
    None
}

/// The UI scales (1.4 is presenter mode's), one plot per joint or three, and the
/// compared runs beside the main one.
fn cases() -> impl Iterator<Item = (f32, bool, usize)> {
    [1.0f32, 1.4, 2.0].into_iter().flat_map(|scale| {
        [false, true]
            .into_iter()
            .flat_map(move |per_joint| [0usize, 2].map(|compared| (scale, per_joint, compared)))
    })
}

/// Issue 21.1: every plot of the panel shows three or more labelled ticks on each
/// axis, none two alike and all with the axis's decimals (`1.0, 1.5, 2.0`, not
/// `1.0, 1.5, 2`), at every window size from 1024x640 to 1600x1000 and every UI scale
/// from 1.0 to 2.0 (1.4 is presenter mode's), three plots or one per joint, alone or
/// with two compared runs. The panel is laid out at the size the app opens it at
/// ([`gaitlab::app::layout`]), with the timeline above it, and the ticks are read
/// from what is painted: the plots in view, then each plot below the panel's edge,
/// scrolled into view. Before, the small multiples and the plots beside a
/// comparison's table read one or two labels (`0`, `0 2`).
///
/// The harness scrolls its panel as the app's does
/// ([`gaitlab::app::plots::panel_scroll`]): at UI scale 2.0, a 1280x800 window with
/// compared runs leaves the plots less room than one plot with three labels, and
/// they are read scrolled into it. At UI scale 2.0 a 1024x640 window is 512x320
/// points and its plots panel 276 points wide: the timeline's hint widened the panel's
/// contents past its edge, and every plot with them, until the row wrapped.
#[test]
fn every_plot_reads_three_ticks_at_every_size_and_scale() {
    use gaitlab::app::layout::{controls_width, plots_height};
    use gaitlab::app::plots::timeline::{Timeline, timeline_ui};
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    let mut faults = Vec::new();
    let (mut checked, mut timed, mut scrolled) = (0, 0, 0);
    for (w, h) in [(1024.0f32, 640.0f32), (1280.0, 800.0), (1600.0, 1000.0)] {
        for (scale, per_joint, compared) in cases() {
            {
                let content = egui::vec2(w / scale, h / scale);
                // the plots panel spans what the controls leave, less its margins
                let width = content.x - controls_width(content.x) - 16.0;
                let height = plots_height(content.y, 0.4) - 4.0;
                let mut buffer = PlotBuffer::default();
                buffer.extend(out.samples.iter().copied());
                let settings = panels::UiSettings {
                    per_joint_plots: per_joint,
                    ..Default::default()
                };
                let mut harness = Harness::builder()
                    .with_size(egui::vec2(width, height))
                    .with_pixels_per_point(scale)
                    .build_ui_state(
                        move |ui, settings: &mut panels::UiSettings| {
                            gaitlab::app::plots::panel_scroll(ui, |ui| {
                                let mut timeline = Timeline::default();
                                timeline_ui(ui, &mut timeline, Some((0.0, 2.6)), true);
                                let view = |label: String| gaitlab::app::plots::TrackView {
                                    label,
                                    buffer: &buffer,
                                    running: Default::default(),
                                    failed: None,
                                    color: [0.9, 0.5, 0.2, 1.0],
                                };
                                let main = view("CTC".into());
                                let others: Vec<_> =
                                    (0..compared).map(|k| view(format!("run {k}"))).collect();
                                let main = (compared > 0).then_some(&main);
                                gaitlab::app::plots::plots_ui(
                                    ui,
                                    &buffer,
                                    main,
                                    &others,
                                    settings,
                                    &Default::default(),
                                );
                            });
                        },
                        settings,
                    );
                harness.run_steps(3);
                let case = format!(
                    "{w}x{h} at {scale}, {}, {compared} compared",
                    if per_joint {
                        "one plot per joint"
                    } else {
                        "three plots"
                    }
                );
                let mut plots = painted_ticks(&harness, scale, width + 8.0, height);
                let checked_before = checked;
                // then each plot below the panel's edge, scrolled to as a user would
                for round in 0..=20 {
                    for (frame, x, y) in &plots {
                        checked += usize::from(y.is_some());
                        timed += usize::from(x.is_some());
                        let axes = x.iter().map(|x| ("x", x)).chain(y.iter().map(|y| ("y", y)));
                        for (axis, labels) in axes {
                            if let Some(f) = axis_fault(labels) {
                                faults.push(format!(
                                    "{case}, scrolled {round} times, plot at {:?} ({:.0} tall), {axis}: {f}",
                                    frame.min,
                                    frame.height()
                                ));
                            }
                        }
                    }
                    if !scroll_to_a_plot_below(&harness, scale, height) {
                        break;
                    }
                    harness.run_steps(3);
                    plots = painted_ticks(&harness, scale, width + 8.0, height);
                    scrolled += 1;
                }
                if checked == checked_before {
                    faults.push(format!("{case}: no plot read, in view or scrolled to"));
                }
            }
        }
    }
    assert!(
        faults.is_empty(),
        "{checked} plots; {} faults:\n{}",
        faults.len(),
        faults.join("\n")
    );
    assert!(
        checked >= 150 && timed >= 40 && scrolled >= 20,
        "{checked} plots checked, {timed} time axes, {scrolled} scrolls"
    );
}
