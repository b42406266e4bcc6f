//! Tools > Gain map: `gaitlab sweep` in the app. One or two configuration keys are
//! swept over a grid on the current configuration, the cells run on a background
//! thread (rayon, every core), and the chosen metric is drawn as a heat map (viridis,
//! a colour bar with the metric and its unit, failed cells grey with a cross).
//! Clicking a cell loads that cell's configuration into the app.
//!
//! The job ([`MapJob`]) and the form ([`MapSpec`]) need no window; [`gain_map_ui`]
//! draws the window's contents from plain state ([`GainMapState`]).

use std::sync::{Arc, Mutex};

use egui::{Color32, FontId, Pos2, Rect, Sense, Stroke, Vec2};
use rayon::prelude::*;

use crate::sim::Config;
use crate::sweep::{self, Axis, CellResult, METRICS, Status, Sweep};

pub use super::background_job::JobState;
use super::background_job::{BackgroundJob, Shared};

/// Most cells of a map in the app (a 100 × 100 grid): a bigger one is not readable
/// on a screen; `gaitlab sweep` runs up to [`sweep::MAX_CELLS`].
pub const MAX_MAP_CELLS: usize = 10_000;
/// Most steps a cell may walk in the app.
pub const MAX_MAP_STEPS: usize = 10_000;

/// One axis of the form: a key and `FROM:TO:N`.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisSpec {
    /// The key, e.g. `controller.k`.
    pub key: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Points.
    pub n: usize,
}

impl AxisSpec {
    /// `key` from a quarter to twice its value on `base` (its first element for an
    /// array; 0 to 1 where the value is 0 or the key unknown), 8 points.
    pub fn around(base: &Config, key: &str) -> Self {
        let table = crate::config_keys::to_table(base);
        let v = crate::config_keys::resolve(&table, base, key)
            .map(|p| p.values(&table))
            .ok()
            .and_then(|v| v.first().copied())
            .unwrap_or(0.0);
        let (from, to) = if v != 0.0 {
            (v / 4.0, v * 2.0)
        } else {
            (0.0, 1.0)
        };
        Self {
            key: key.into(),
            from,
            to,
            n: 8,
        }
    }

    fn axis(&self) -> Axis {
        Axis {
            key: self.key.clone(),
            from: self.from,
            to: self.to,
            n: self.n,
        }
    }
}

/// What the Gain map window asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct MapSpec {
    /// The x axis.
    pub x: AxisSpec,
    /// Whether the y axis is swept (a 2-D map).
    pub use_y: bool,
    /// The y axis.
    pub y: AxisSpec,
    /// Steps each cell walks.
    pub steps: usize,
    /// The metric the map is coloured by (a [`METRICS`] name).
    pub metric: String,
}

impl Default for MapSpec {
    fn default() -> Self {
        Self {
            x: AxisSpec {
                key: "controller.k".into(),
                from: 5.0,
                to: 40.0,
                n: 8,
            },
            use_y: true,
            y: AxisSpec {
                key: "controller.phi".into(),
                from: 0.2,
                to: 3.0,
                n: 8,
            },
            steps: 1,
            metric: sweep::DEFAULT_METRIC.into(),
        }
    }
}

impl MapSpec {
    /// The default form on `base`: two gains its law reads
    /// ([`crate::sim::ControllerKind::gains`]), so that the map is not flat: K_p × K_d
    /// for CTC, k × λ for SMC with sign(), and k × φ with the boundary layer (the
    /// [`Default`] form, the paper's case 2).
    pub fn new(base: &Config) -> Self {
        use crate::sim::ControllerKind;
        let (x, y) = match base.controller.kind {
            ControllerKind::Ctc => ("controller.kp", "controller.kd"),
            ControllerKind::SmcSign => ("controller.k", "controller.lambda"),
            ControllerKind::SmcBoundaryLayer => return Self::default(),
        };
        Self {
            x: AxisSpec::around(base, x),
            y: AxisSpec::around(base, y),
            ..Self::default()
        }
    }

    /// Why a swept key changes nothing on `base` (a gain its law does not read), one
    /// line per such key.
    pub fn unused_keys(&self, base: &Config) -> Vec<String> {
        let y = self.use_y.then_some(&self.y.key);
        [Some(&self.x.key), y]
            .into_iter()
            .flatten()
            .filter_map(|k| crate::config_keys::unused_gain(base, k))
            .collect()
    }

    /// The grid on `base` (its steps replaced by [`MapSpec::steps`]), checked by
    /// [`Sweep::new`] (keys, whole-number fields, corner cells valid, at most
    /// [`sweep::MAX_POINTS`] points an axis) and refused above [`MAX_MAP_CELLS`].
    pub fn sweep(&self, base: &Config) -> Result<Sweep, String> {
        if !(1..=MAX_MAP_STEPS).contains(&self.steps) {
            return Err(format!("steps per cell must be from 1 to {MAX_MAP_STEPS}"));
        }
        for (name, a) in [("x", &self.x), ("y", &self.y)] {
            if name == "y" && !self.use_y {
                continue;
            }
            if !(1..=sweep::MAX_POINTS).contains(&a.n) {
                return Err(format!(
                    "{name} axis: N must be from 1 to {}",
                    sweep::MAX_POINTS
                ));
            }
            if !a.from.is_finite() || !a.to.is_finite() {
                return Err(format!("{name} axis: FROM and TO must be finite numbers"));
            }
        }
        let cells = self.x.n * if self.use_y { self.y.n } else { 1 };
        if cells > MAX_MAP_CELLS {
            return Err(format!(
                "{cells} cells are too many for the app (at most {MAX_MAP_CELLS}); run bigger maps with gaitlab sweep"
            ));
        }
        if sweep::metric_unit(&self.metric).is_none() {
            return Err(format!("unknown metric '{}'", self.metric));
        }
        let mut base = *base;
        base.simulation.steps = self.steps;
        Sweep::new(&base, self.x.axis(), self.use_y.then(|| self.y.axis())).map_err(|e| {
            let axis = match e.flag {
                "--x" => "x axis",
                "--y" => "y axis",
                _ => "x and y axes",
            };
            format!("{axis}: {}", e.message)
        })
    }
}

/// A cell as the map draws it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CellView {
    /// Not run (yet, or the map was cancelled).
    Pending,
    /// The run failed (or its metric is not finite).
    Failed(Status),
    /// The metric.
    Value(f64),
}

/// One slot per cell, filled as the cells finish (at most [`MAX_MAP_CELLS`]).
type Cells = Mutex<Vec<Option<CellResult>>>;

/// A gain map running (or run) on a background thread. Dropping it cancels it.
pub struct MapJob {
    sweep: Arc<Sweep>,
    job: BackgroundJob<Cells>,
}

impl MapJob {
    /// Starts every cell of `sweep` on a background thread (the cells in parallel on
    /// rayon's pool); `notify` is called after each cell and at the end (from that
    /// thread), e.g. to repaint.
    pub fn start(sweep: Sweep, notify: impl Fn() + Send + Sync + 'static) -> Result<Self, String> {
        let cells = sweep.cells();
        let sweep = Arc::new(sweep);
        let notify = Arc::new(notify);
        let (s, n) = (sweep.clone(), notify.clone());
        let job = BackgroundJob::start(
            "gain-map",
            Mutex::new(vec![None; cells]),
            move |sh: &Shared<Cells>| {
                (0..cells).into_par_iter().for_each(|cell| {
                    if let Some(r) = sweep::run_cell(&s, cell, sh.stop()) {
                        if let Ok(mut c) = sh.results.lock() {
                            c[cell] = Some(r);
                        }
                        sh.count_one();
                        n();
                    }
                })
            },
            move || notify(),
        )?;
        Ok(Self { sweep, job })
    }

    /// The grid.
    pub fn sweep(&self) -> &Sweep {
        &self.sweep
    }

    /// Asks the cells to stop: the running ones are abandoned, the others not started.
    pub fn cancel(&self) {
        self.job.cancel();
    }

    /// (cells done, cells in all).
    pub fn progress(&self) -> (usize, usize) {
        (self.job.done(), self.sweep.cells())
    }

    /// Running, done or cancelled.
    pub fn state(&self) -> JobState {
        self.job.state(|| self.job.done() == self.sweep.cells())
    }

    /// Blocks until the thread has ended (for tests and scripts).
    pub fn wait(&self) {
        self.job.wait();
    }

    /// Each cell's result so far, in cell order (None: not run).
    pub fn results(&self) -> Vec<Option<CellResult>> {
        self.job
            .results()
            .lock()
            .map(|c| c.clone())
            .unwrap_or_default()
    }

    /// Each cell as the map draws it for `metric`.
    pub fn views(&self, metric: &str) -> Vec<CellView> {
        let col = METRICS.iter().position(|m| m.0 == metric);
        let Ok(cells) = self.job.results().lock() else {
            return Vec::new();
        };
        cells
            .iter()
            .map(|c| match c {
                None => CellView::Pending,
                Some(r) if r.status != Status::Ok => CellView::Failed(r.status),
                Some(r) => match (r.metrics, col) {
                    (Some(m), Some(i)) if m[i].is_finite() => CellView::Value(m[i]),
                    _ => CellView::Failed(r.status),
                },
            })
            .collect()
    }
}

/// What the window asks the app to do.
#[derive(Clone, Debug, PartialEq)]
pub enum MapAction {
    /// Load this configuration (a cell's), with a note for the status bar.
    Load {
        /// The cell's configuration (its steps those of the map).
        config: Box<Config>,
        /// What was loaded, for the status bar.
        what: String,
    },
}

/// The Gain map window's state.
#[derive(Default)]
pub struct GainMapState {
    /// The window is open.
    pub open: bool,
    /// The form.
    pub spec: MapSpec,
    /// The map running or shown.
    pub job: Option<MapJob>,
    /// Why the last Run was refused.
    pub error: Option<String>,
    /// The cell loaded last (outlined).
    pub selected: Option<usize>,
}

impl GainMapState {
    /// An untouched form (the default of some law, nothing run) follows the law of
    /// `base`: opened on a CTC run it sweeps K_p × K_d, on an SMC run k and λ or φ.
    pub fn follow_law(&mut self, base: &Config) {
        let untouched = self.job.is_none()
            && crate::sim::ControllerKind::ALL.iter().any(|&kind| {
                let mut c = *base;
                c.controller.kind = kind;
                self.spec == MapSpec::new(&c)
            });
        if untouched {
            self.spec = MapSpec::new(base);
        }
    }
}

/// 3 significant digits, without an exponent for ordinary magnitudes.
pub fn short(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.2e}")
    } else {
        let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.decimals$}")
    }
}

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
            .selected_text(state.spec.metric.as_str())
            .show_ui(ui, |ui| {
                for (name, unit, what) in METRICS {
                    ui.selectable_value(&mut state.spec.metric, name.to_string(), name)
                        .on_hover_text(format!("{what} [{unit}]"));
                }
            });
    });
    ui.horizontal(|ui| {
        let run = ui
            .add_enabled(!running, egui::Button::new("Run"))
            .on_hover_text("Runs every cell on the current configuration, on every core");
        if run.clicked() {
            state.error = None;
            state.selected = None;
            match state.spec.sweep(base) {
                Ok(s) => {
                    let ctx = ui.ctx().clone();
                    match MapJob::start(s, move || ctx.request_repaint()) {
                        Ok(job) => state.job = Some(job),
                        Err(e) => state.error = Some(e),
                    }
                }
                Err(e) => state.error = Some(e),
            }
        }
        if ui
            .add_enabled(running, egui::Button::new("Cancel"))
            .clicked()
            && let Some(j) = &state.job
        {
            j.cancel();
        }
    });
    if let Some(e) = &state.error {
        ui.colored_label(Color32::from_rgb(235, 80, 80), format!("Not run: {e}"));
    }
    let job = state.job.as_ref()?;
    let (done, total) = job.progress();
    let note = match job.state() {
        JobState::Running => format!("{done} / {total} cells"),
        JobState::Done => format!("{done} / {total} cells, done"),
        JobState::Cancelled => format!("cancelled: {done} of {total} cells ran"),
    };
    ui.add(
        egui::ProgressBar::new(done as f32 / total.max(1) as f32)
            .text(note)
            .desired_width(ui.available_width().min(480.0)),
    );
    let metric = state.spec.metric.clone();
    let views = job.views(&metric);
    let (ok, failed) = views.iter().fold((0, 0), |(o, f), v| match v {
        CellView::Value(_) => (o + 1, f),
        CellView::Failed(_) => (o, f + 1),
        CellView::Pending => (o, f),
    });
    ui.label(format!("{ok} ok, {failed} failed (grey with a cross)"));
    let (clicked, hovered) = heat_map(ui, job.sweep(), &views, &metric, state.selected);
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

/// `controller.k = 20, controller.phi = 1: rms_e = 0.0123 rad`.
fn describe_cell(s: &Sweep, views: &[CellView], cell: usize, metric: &str) -> String {
    let unit = sweep::metric_unit(metric).unwrap_or("");
    let what = match views.get(cell) {
        Some(CellView::Value(v)) => format!("{metric} = {} {unit}", short(*v)),
        Some(CellView::Failed(st)) => format!("failed ({})", st.label()),
        _ => "not run".into(),
    };
    format!("{}: {what}", s.describe(cell))
}

fn viridis(t: f64) -> Color32 {
    let c = colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0));
    Color32::from_rgb(c.r, c.g, c.b)
}

const FAILED: Color32 = Color32::from_rgb(175, 175, 175);
const CROSS: Color32 = Color32::from_rgb(90, 90, 90);

/// Draws the map; returns the clicked cell and the hovered one.
fn heat_map(
    ui: &mut egui::Ui,
    s: &Sweep,
    views: &[CellView],
    metric: &str,
    selected: Option<usize>,
) -> (Option<usize>, Option<usize>) {
    let (nx, ny) = s.shape();
    // a fixed size: the window follows its contents
    let width = 660.0;
    let height = if ny > 1 { 380.0 } else { 170.0 };
    let (rect, response) = ui.allocate_exact_size(Vec2::new(width, height), Sense::click());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, "Gain map"));
    let painter = ui.painter_at(rect);
    let text = ui.visuals().text_color();
    let font = FontId::proportional(13.0);
    let plot = Rect::from_min_max(
        Pos2::new(rect.left() + 64.0, rect.top() + 22.0),
        Pos2::new(rect.right() - 110.0, rect.bottom() - 44.0),
    );
    let (cw, ch) = (plot.width() / nx as f32, plot.height() / ny as f32);
    let cell_rect = |cell: usize| {
        let (ix, iy) = (cell % nx, cell / nx);
        Rect::from_min_size(
            Pos2::new(
                plot.left() + ix as f32 * cw,
                plot.bottom() - (iy + 1) as f32 * ch,
            ),
            Vec2::new(cw, ch),
        )
    };
    let (lo, hi) = crate::report::sweep_map::span(views.iter().filter_map(|v| match v {
        CellView::Value(v) => Some(*v),
        _ => None,
    }));
    let font_small = FontId::proportional(12.0);
    let show_numbers = cw >= 44.0 && ch >= 16.0;
    for (cell, v) in views.iter().enumerate() {
        let r = cell_rect(cell).shrink(0.5);
        match v {
            CellView::Pending => {
                painter.rect_stroke(
                    r,
                    0.0,
                    Stroke::new(1.0, Color32::from_gray(110)),
                    egui::StrokeKind::Inside,
                );
            }
            CellView::Failed(_) => {
                painter.rect_filled(r, 0.0, FAILED);
                let m = r.shrink(r.width().min(r.height()) * 0.25);
                let st = Stroke::new(1.5, CROSS);
                painter.line_segment([m.left_top(), m.right_bottom()], st);
                painter.line_segment([m.right_top(), m.left_bottom()], st);
            }
            CellView::Value(v) => {
                let t = (v - lo) / (hi - lo);
                let fill = viridis(t);
                painter.rect_filled(r, 0.0, fill);
                if show_numbers {
                    let ink = if t > 0.6 {
                        Color32::BLACK
                    } else {
                        Color32::WHITE
                    };
                    painter.text(
                        r.center(),
                        egui::Align2::CENTER_CENTER,
                        short(*v),
                        font_small.clone(),
                        ink,
                    );
                }
            }
        }
    }
    if let Some(c) = selected.filter(|&c| c < views.len()) {
        painter.rect_stroke(
            cell_rect(c),
            0.0,
            Stroke::new(2.5, Color32::from_rgb(255, 80, 60)),
            egui::StrokeKind::Inside,
        );
    }
    // tick labels: every k-th point, so that they do not overlap
    let every = |cell_px: f32, label_px: f32| ((label_px / cell_px).ceil() as usize).max(1);
    let x = s.x();
    let kx = every(cw, 52.0);
    for ix in (0..nx).step_by(kx) {
        let cx = plot.left() + (ix as f32 + 0.5) * cw;
        painter.text(
            Pos2::new(cx, plot.bottom() + 4.0),
            egui::Align2::CENTER_TOP,
            short(x.value(ix)),
            font.clone(),
            text,
        );
    }
    painter.text(
        Pos2::new(plot.center().x, rect.bottom() - 4.0),
        egui::Align2::CENTER_BOTTOM,
        &x.key,
        font.clone(),
        text,
    );
    if let Some(y) = s.y() {
        let ky = every(ch, 18.0);
        for iy in (0..ny).step_by(ky) {
            let cy = plot.bottom() - (iy as f32 + 0.5) * ch;
            painter.text(
                Pos2::new(plot.left() - 6.0, cy),
                egui::Align2::RIGHT_CENTER,
                short(y.value(iy)),
                font.clone(),
                text,
            );
        }
        painter.text(
            Pos2::new(plot.left(), rect.top() + 2.0),
            egui::Align2::LEFT_TOP,
            format!("{} (up)", y.key),
            font.clone(),
            text,
        );
    }
    // the colour bar
    let unit = sweep::metric_unit(metric).unwrap_or("");
    let bar = Rect::from_min_max(
        Pos2::new(plot.right() + 18.0, plot.top()),
        Pos2::new(plot.right() + 34.0, plot.bottom()),
    );
    let n = 48;
    for i in 0..n {
        let t0 = i as f32 / n as f32;
        let t1 = (i + 1) as f32 / n as f32;
        painter.rect_filled(
            Rect::from_min_max(
                Pos2::new(bar.left(), bar.bottom() - t1 * bar.height()),
                Pos2::new(bar.right(), bar.bottom() - t0 * bar.height() + 0.5),
            ),
            0.0,
            viridis(((t0 + t1) / 2.0) as f64),
        );
    }
    for (t, v) in [(0.0, lo), (0.5, (lo + hi) / 2.0), (1.0, hi)] {
        painter.text(
            Pos2::new(bar.right() + 4.0, bar.bottom() - t * bar.height()),
            egui::Align2::LEFT_CENTER,
            short(v),
            font.clone(),
            text,
        );
    }
    painter.text(
        Pos2::new(bar.center().x, rect.top() + 2.0),
        egui::Align2::CENTER_TOP,
        format!("{metric} [{unit}]"),
        font,
        text,
    );
    let at = |p: Pos2| {
        plot.contains(p).then(|| {
            let ix = (((p.x - plot.left()) / cw) as usize).min(nx - 1);
            let iy = (((plot.bottom() - p.y) / ch) as usize).min(ny - 1);
            iy * nx + ix
        })
    };
    let hovered = response.hover_pos().and_then(at);
    let clicked = if response.clicked() {
        response.interact_pointer_pos().and_then(at)
    } else {
        None
    };
    (clicked, hovered)
}
