//! The dock beside the viewport: with each docked window open, at the three window
//! sizes, the biped stays whole in the viewport and nothing the dock draws reaches
//! into it.

use egui::Rect;

use super::*;
use crate::app::files::save_paths::SaveContext;
use crate::app::viewport::room::Link;
use crate::app::windows::Windows;
use crate::app::windows::window::{AppWindow, WindowContext};

/// Which docked window a frame opens.
#[derive(Clone, Copy, Debug)]
enum Open {
    /// Lesson 9, the page that hid the biped.
    Lessons,
    Help,
    /// The user guide, on its longest page.
    Guide,
    GainMap,
    Tune,
}

/// The app's frame in a window of `window` points: the menu and status bars, the
/// controls at the left, the dock, the plots under the viewport and the viewport with
/// the paper's biped. The viewport's rect, the biped's links, the dock's rect and every
/// painted shape's visible rect.
fn frame(window: [f32; 2], open: Open) -> (Rect, Vec<Link>, Option<Rect>, Vec<Rect>) {
    use crate::render::ViewControl;
    use crate::sim::model::BipedModel;
    let config = crate::sim::Config::default();
    let lessons = crate::lessons::builtin().expect("the built-in lessons");
    let mut windows = Windows::new(
        crate::app::windows::lessons::LessonsWindow::new(lessons, false),
        String::new(),
    );
    match open {
        Open::Lessons => {
            windows.lessons.start(8, true, &mut Vec::new());
            windows.lessons.set_open(true);
        }
        Open::Help => windows.help.set_open(true),
        Open::Guide => windows.guide.show(Some("headless.md")),
        Open::GainMap => {
            // a map run and shown: its heat map as wide as the dock leaves it
            let map = &mut windows.gain_map;
            map.open = true;
            map.follow_law(&config);
            map.spec.use_y = true;
            (map.spec.x.n, map.spec.y.n) = (3, 3);
            let sweep = map.spec.sweep(&config).expect("a 3 x 3 map");
            let job = crate::app::tools::gain_map::MapJob::start(sweep, || {}).expect("started");
            job.wait();
            map.job = Some(job);
        }
        Open::Tune => windows.tune.show(&config),
    }
    let settings = crate::app::panels::UiSettings::default();
    let sample = crate::app::test_sample(2.0);
    let input = crate::render::stick::figure_of(&BipedModel::paper(), &sample);
    let mut view = ViewControl {
        look_x_m: sample.hip_world[0],
        ..Default::default()
    };
    let mut history = Default::default();
    let save = SaveContext::default();
    let rects = std::cell::Cell::new((Rect::NOTHING, None));
    let links = std::cell::RefCell::new(Vec::new());
    let fonts = std::cell::Cell::new(false);
    let mut harness = egui_kittest::Harness::builder()
        .with_size(egui::vec2(window[0], window[1]))
        .build_ui(|ui| {
            // the app's fonts (the help has Yᵀ), from the second frame on
            if !fonts.replace(true) {
                ui.ctx().set_fonts(crate::app::style::fonts::definitions());
                return;
            }
            let (w, h) = (window[0], window[1]);
            egui::Panel::top("menu").show(ui, |ui| ui.label("File"));
            egui::Panel::bottom("status").show(ui, |ui| ui.label("t = 0"));
            egui::Panel::left("controls")
                .exact_size(crate::app::layout::controls_width(w))
                .show(ui, |ui| ui.label("Run"));
            let mut app = WindowContext {
                area: ui.ctx().content_rect(),
                config: &config,
                settings: &settings,
                export_dir: std::path::Path::new("."),
                save: &save,
                history: &mut history,
                requests: Vec::new(),
            };
            let dock = show_dock(ui, &mut windows, &mut app);
            egui::Panel::bottom("plots")
                .exact_size(crate::app::layout::plots_height(h, 0.4))
                .show(ui, |ui| ui.label("Tracking error"));
            egui::CentralPanel::default().show(ui, |ui| {
                let drawn = crate::app::viewport::viewport_ui(
                    ui,
                    &input,
                    &settings,
                    &mut view,
                    &[],
                    None,
                    &[],
                );
                rects.set((drawn.rect, dock));
                *links.borrow_mut() = drawn.links;
            });
        });
    harness.run();
    let shapes = harness
        .output()
        .shapes
        .iter()
        .map(|c| c.clip_rect.intersect(c.shape.visual_bounding_rect()))
        .filter(|r| r.is_positive())
        .collect();
    drop(harness);
    let (viewport, dock) = rects.get();
    (viewport, links.into_inner(), dock, shapes)
}

/// With the lessons (on lesson 9), the help, the user guide, the gain map (a map shown)
/// or auto-tune open, at
/// 1024x640, 1280x800 and 1600x1000: the window is docked beside the viewport, the
/// viewport keeps at least a quarter of the window's width, the biped's bounding box
/// lies inside the viewport, and no shape but a background crosses the viewport's edge
/// (the heat map, 660 points wide in a narrower dock, was drawn over the biped).
#[test]
fn the_docked_windows_leave_the_biped_in_view() {
    for window in [[1024.0, 640.0], [1280.0, 800.0], [1600.0, 1000.0]] {
        for open in [
            Open::Lessons,
            Open::Help,
            Open::Guide,
            Open::GainMap,
            Open::Tune,
        ] {
            let what = format!("{window:?} with {open:?}");
            let (viewport, links, dock, shapes) = frame(window, open);
            let dock = dock.unwrap_or_else(|| panic!("{what}: no dock"));
            assert!(
                !dock.shrink(1.0).intersects(viewport.shrink(1.0)),
                "{what}: the dock {dock:?} over the viewport {viewport:?}"
            );
            assert!(dock.left() >= viewport.right() - 1.0, "{what}: {dock:?}");
            assert!(
                viewport.width() >= 0.25 * window[0],
                "{what}: the viewport {viewport:?}"
            );
            assert!(links.len() >= 5, "{what}: {} links", links.len());
            let biped = links[..5]
                .iter()
                .fold(Rect::NOTHING, |r, l| r.union(Rect::from_two_pos(l.a, l.b)));
            assert!(
                viewport.contains_rect(biped),
                "{what}: the biped {biped:?} beyond {viewport:?}"
            );
            let inner = viewport.shrink(3.0);
            let outer = viewport.expand(3.0);
            // the harness's and the panels' backgrounds take in the whole viewport
            for s in shapes.iter().filter(|s| !s.contains_rect(viewport)) {
                assert!(
                    !s.intersects(inner) || outer.contains_rect(*s),
                    "{what}: a shape at {s:?} crosses the viewport {viewport:?}"
                );
            }
        }
    }
}
