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
            gaitlab::app::plots::plots_ui(ui, &buffer, None, &[], settings);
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
            gaitlab::app::plots::plots_ui(ui, &a, Some(&main), &others, settings);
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
                gaitlab::app::plots::plots_ui(ui, &buffer, None, &[], settings);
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
                gaitlab::app::plots::plots_ui(ui, &buffer, None, &[], settings);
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
