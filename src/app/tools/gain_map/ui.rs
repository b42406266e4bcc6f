//! The Gain map window's contents ([`gain_map_ui`]): the form, the run row, the map
//! and the hovered cell.

use egui::Color32;

use crate::app::tools::background_job::JobState;
use crate::app::tools::job_controls::job_controls;
use crate::sim::Config;
use crate::sweep::{self, METRICS, Sweep};

use super::heat_map::heat_map;
use super::job::{CellView, MapJob};
use super::spec::{AxisSpec, MAX_MAP_STEPS, MapSpec};
use super::state::{GainMapState, MapAction};

fn axis_form(ui: &mut egui::Ui, name: &str, axis: &mut AxisSpec, keys: &[String], base: &Config) {
    ui.horizontal(|ui| {
        let before = axis.key.clone();
        egui::ComboBox::from_label(format!("{name} key"))
            .selected_text(axis.key.as_str())
            .height(320.0)
            .show_ui(ui, |ui| {
                for k in keys {
                    ui.selectable_value(&mut axis.key, k.clone(), k);
                }
            });
        if axis.key != before {
            // a new key starts from a range around its current value
            let around = AxisSpec::around(base, &axis.key);
            (axis.from, axis.to) = (around.from, around.to);
        }
    });
    ui.horizontal(|ui| {
        ui.add(
            egui::DragValue::new(&mut axis.from)
                .prefix(format!("{name} FROM "))
                .speed(0.05),
        );
        ui.add(
            egui::DragValue::new(&mut axis.to)
                .prefix(format!("{name} TO "))
                .speed(0.05),
        );
        ui.add(
            egui::DragValue::new(&mut axis.n)
                .prefix(format!("{name} N "))
                .range(1..=sweep::MAX_POINTS),
        );
    });
}

/// The window's contents: the form, Run / Cancel, the progress, the map. Returns what
/// a click on a cell asks for.
pub fn gain_map_ui(
    ui: &mut egui::Ui,
    state: &mut GainMapState,
    base: &Config,
) -> Option<MapAction> {
    let keys = crate::config_keys::numeric_keys(base);
    let running = state
        .job
        .as_ref()
        .is_some_and(|j| j.state() == JobState::Running);
    ui.add_enabled_ui(!running, |ui| {
        axis_form(ui, "x", &mut state.spec.x, &keys, base);
        ui.checkbox(&mut state.spec.use_y, "Second key (2-D map)");
        if state.spec.use_y {
            axis_form(ui, "y", &mut state.spec.y, &keys, base);
        }
        ui.horizontal(|ui| {
            ui.add(
                egui::DragValue::new(&mut state.spec.steps)
                    .prefix("steps per cell ")
                    .range(1..=MAX_MAP_STEPS),
            );
        });
    });
    let unused = state.spec.unused_keys(base);
    if !unused.is_empty() {
        for why in &unused {
            ui.colored_label(Color32::from_rgb(230, 160, 40), why);
        }
        let (x, y) = {
            let s = MapSpec::new(base);
            (s.x.key, s.y.key)
        };
        if ui
            .add_enabled(!running, egui::Button::new(format!("Sweep {x} × {y}")))
            .on_hover_text("Two gains the current controller reads, around their values")
            .clicked()
        {
            let keep = (state.spec.steps, state.spec.metric.clone());
            state.spec = MapSpec::new(base);
            (state.spec.steps, state.spec.metric) = keep;
        }
    }
    ui.horizontal(|ui| {
        egui::ComboBox::from_label("metric")
            .selected_text(crate::app::style::metric_text::metric_header(
                &state.spec.metric,
            ))
            .show_ui(ui, |ui| {
                for (name, _, what) in METRICS {
                    let shown = crate::app::style::metric_text::metric_header(name);
                    ui.selectable_value(&mut state.spec.metric, name.to_string(), shown)
                        .on_hover_text(format!("{what} (column {name} of the CSV)"));
                }
            });
    });
    let (spec, selected) = (&state.spec, &mut state.selected);
    job_controls(
        ui,
        &mut state.job,
        &mut state.error,
        running,
        "Runs every cell on the current configuration, on every core",
        |ctx| {
            *selected = None;
            let s = spec.sweep(base)?;
            let ctx = ctx.clone();
            MapJob::start(s, move || ctx.request_repaint())
        },
        |_, _| {},
    );
    let job = state.job.as_ref()?;
    let metric = state.spec.metric.clone();
    let views = job.views(&metric);
    let (ok, failed) = views.iter().fold((0, 0), |(o, f), v| match v {
        CellView::Value(_) => (o + 1, f),
        CellView::Failed(_) => (o, f + 1),
        CellView::Pending => (o, f),
    });
    ui.label(format!("{ok} ok, {failed} failed (grey with a cross)"));
    let (clicked, hovered) = heat_map(
        ui,
        &mut state.cells,
        job.sweep(),
        &views,
        &metric,
        state.selected,
    );
    match hovered {
        Some(cell) => ui.label(describe_cell(job.sweep(), &views, cell, &metric)),
        None => ui.label("Hover a cell to read it; click it to load its configuration."),
    };
    let cell = clicked?;
    let config = job.sweep().config(cell).ok()?;
    state.selected = Some(cell);
    Some(MapAction::Load {
        config: Box::new(config),
        what: format!(
            "the gain map's cell {}",
            describe_cell(job.sweep(), &views, cell, &metric)
        ),
    })
}

/// `controller.k = 20, controller.phi = 1: Σ RMS e = 0.705 °`: the keys' values in 4
/// significant digits, enough to tell neighbouring cells of a 100-point axis apart
/// (the full `f64` of [`Sweep::describe`] read `109.67741935483872`).
pub(super) fn describe_cell(s: &Sweep, views: &[CellView], cell: usize, metric: &str) -> String {
    let what = match views.get(cell) {
        Some(CellView::Value(v)) => crate::app::style::metric_text::metric_value(metric, *v, 3),
        Some(CellView::Failed(st)) => format!("failed ({})", st.label()),
        _ => "not run".into(),
    };
    let value = |v: f64| crate::app::style::number_text::compact(v, 4);
    let (x, y) = s.values(cell);
    let mut keys = format!("{} = {}", s.x().key, value(x));
    if let (Some(axis), Some(y)) = (s.y(), y) {
        keys += &format!(", {} = {}", axis.key, value(y));
    }
    format!("{keys}: {what}")
}
