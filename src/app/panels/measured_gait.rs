//! The gait panel's measured-gait part (issue 19): which gait is walked, the table's
//! curves over the cycle (the samples as dots, the instant leg A is at), the paper's
//! gait laid over them in one click, and what the gait asks of the pinned-foot model.

use egui::{Color32, RichText, Ui};
use egui_plot::{Line, LineStyle, PlotPoints, Points, VLine};

use crate::sim::gait::GaitSource;
use crate::sim::gait_check::{GaitCheck, PENETRATION_LIMIT_M, SWITCH_HEIGHT_LIMIT_M};
use crate::sim::measured::GaitTable;
use crate::sim::{Config, FeasibilityParams, GaitParams, ModelParams};

use super::widgets::number_marked;

/// The curves' colours (Okabe-Ito: hip blue, knee vermillion, ankle bluish green,
/// pelvis reddish purple), the same in both themes.
pub const CURVE_COLORS: [(&str, &str, Color32); 4] = [
    (
        "hip_flexion_deg",
        "hip flexion",
        Color32::from_rgb(0, 114, 178),
    ),
    (
        "knee_flexion_deg",
        "knee flexion",
        Color32::from_rgb(213, 94, 0),
    ),
    (
        "ankle_dorsiflexion_deg",
        "ankle dorsiflexion",
        Color32::from_rgb(0, 158, 115),
    ),
    (
        "pelvis_tilt_deg",
        "pelvic tilt",
        Color32::from_rgb(204, 121, 167),
    ),
];

/// The instant's line: grey, visible on both themes.
fn ui_gray() -> Color32 {
    Color32::from_rgb(128, 128, 128)
}

/// Amber: a warning.
const WARNING: Color32 = Color32::from_rgb(230, 159, 0);

/// The panel's state: the overlay switch and what is worked out once per gait.
#[derive(Default)]
pub struct GaitView {
    /// Lay the paper's gait (hip and knee over the cycle) over the measured one.
    pub overlay_paper: bool,
    cache: Option<Worked>,
}

struct Worked {
    key: (GaitParams, ModelParams, FeasibilityParams),
    curves: Vec<(usize, Vec<[f64; 2]>)>,
    check: Option<GaitCheck>,
    paper: Vec<(usize, Vec<[f64; 2]>)>,
}

impl GaitView {
    fn worked(&mut self, config: &Config) -> &Worked {
        let key = (config.gait.clone(), config.model, config.feasibility);
        if self.cache.as_ref().is_none_or(|w| w.key != key) {
            self.cache = Some(work(config, key));
        }
        #[expect(clippy::unwrap_used, reason = "set just above")]
        self.cache.as_ref().unwrap()
    }

    /// The check of the gait shown (for tests).
    pub fn check(&mut self, config: &Config) -> Option<GaitCheck> {
        self.worked(config).check.clone()
    }
}

fn work(config: &Config, key: (GaitParams, ModelParams, FeasibilityParams)) -> Worked {
    let model = config.model.build().ok();
    let gait = model.as_ref().and_then(|m| config.gait.build(m).ok());
    let measured = gait.as_ref().and_then(|g| g.measured());
    let curves = CURVE_COLORS
        .iter()
        .enumerate()
        .filter_map(|(k, (column, _, _))| {
            let m = measured?;
            m.column_at(column, 0.0)?;
            let points = (0..=400)
                .map(|i| {
                    let p = i as f64 / 4.0;
                    [p, m.column_at(column, p).map_or(0.0, |v| v[0])]
                })
                .collect();
            Some((k, points))
        })
        .collect();
    let check = match (&gait, &model) {
        (Some(g), Some(m)) => Some(GaitCheck::of(g, m, &config.feasibility)),
        _ => None,
    };
    // the paper's gait on the same links, in the same clinical format
    let paper = model
        .as_ref()
        .and_then(|m| GaitParams::default().build(m).ok())
        .map(|g| {
            let t = g.clinical_table(201);
            [(0, &t.hip_flexion_deg), (1, &t.knee_flexion_deg)]
                .into_iter()
                .map(|(k, c)| {
                    (
                        k,
                        t.cycle_pct.iter().zip(c).map(|(p, v)| [*p, *v]).collect(),
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    Worked {
        key,
        curves,
        check,
        paper,
    }
}

/// Which gait is walked: the paper's or the measured table (offered once a table is
/// loaded: File › Import gait…, a preset or a lesson). True when it changed.
pub fn gait_source_ui(ui: &mut Ui, gait: &mut GaitParams) -> bool {
    let before = gait.source;
    ui.horizontal(|ui| {
        ui.radio_value(&mut gait.source, GaitSource::Polynomial, "Section III")
            .on_hover_text(
                "The paper's synthesized gait: cubic and quintic paths, inverse kinematics",
            );
        let label = match &gait.table {
            Some(t) if !t.source.is_empty() => format!("Measured: {}", t.source),
            _ => "Measured".to_string(),
        };
        ui.add_enabled_ui(gait.table.is_some(), |ui| {
            ui.radio_value(&mut gait.source, GaitSource::Table, label)
                .on_hover_text("A person's joint angles over the gait cycle (File › Import gait…)")
                .on_disabled_hover_text(
                    "Load one first: File › Import gait… (a CSV of clinical joint angles)",
                );
        });
    });
    gait.source != before
}

/// The measured gait: its cycle time, its curves and what it asks of the model.
/// `leg_a_pct` is where leg A is in its cycle now. True when the table changed.
pub fn measured_gait_ui(
    ui: &mut Ui,
    config: &mut Config,
    view: &mut GaitView,
    leg_a_pct: Option<f64>,
) -> bool {
    let mut changed = false;
    let Some(table) = config.gait.table.as_mut() else {
        return false;
    };
    changed |= number_marked(
        ui,
        "cycle",
        &mut table.cycle_s,
        0.3..=3.0,
        "s",
        "The gait cycle's time (two model steps: T_c = cycle / 2); applied on reset",
        false,
    );
    samples_line(ui, table);
    ui.checkbox(&mut view.overlay_paper, "Overlay the paper's gait")
        .on_hover_text("The paper's Section III gait in the same clinical angles, dashed");
    let overlay = view.overlay_paper;
    let worked = view.worked(config);
    curves_plot(ui, worked, overlay, leg_a_pct);
    if let Some(c) = &worked.check {
        check_ui(ui, c);
    }
    changed
}

fn samples_line(ui: &mut Ui, table: &GaitTable) {
    let columns: Vec<&str> = CURVE_COLORS
        .iter()
        .filter(|(c, _, _)| table.column(c).is_some_and(|v| !v.is_empty()))
        .map(|(_, name, _)| *name)
        .collect();
    // body size, not egui's 9-point small text (unreadable on a projector: issue 36,
    // usability 4)
    ui.label(format!(
        "{} samples of {}; T_c = {:.3} s",
        table.len(),
        columns.join(", "),
        table.cycle_s / 2.0
    ));
}

fn curves_plot(ui: &mut Ui, w: &Worked, overlay: bool, leg_a_pct: Option<f64>) {
    // the key above the plot (a legend inside it would cover the curves)
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 10.0;
        for (k, _) in &w.curves {
            let (_, name, color) = CURVE_COLORS[*k];
            ui.label(RichText::new(name).color(color).small());
        }
        if overlay {
            ui.label(RichText::new("dashed: the paper's").small());
        }
        if leg_a_pct.is_some() {
            ui.label(RichText::new("grey line: leg A now").small());
        }
    });
    let table = w.key.0.table.as_ref();
    crate::app::plots::series::labelled_plot(
        "measured gait curves",
        "cycle of leg A [%]",
        "angle [°]",
        170.0,
    )
    .include_x(0.0)
    .include_x(100.0)
    .show(ui, |plot| {
        for (k, points) in &w.curves {
            let (column, name, color) = CURVE_COLORS[*k];
            plot.line(
                Line::new(name, PlotPoints::new(points.clone()))
                    .color(color)
                    .width(2.0),
            );
            if let Some(t) = table
                && let Some(values) = t.column(column)
            {
                let dots: Vec<[f64; 2]> = t
                    .cycle_pct
                    .iter()
                    .zip(values)
                    .map(|(p, v)| [*p, *v])
                    .collect();
                plot.points(Points::new(name, dots).color(color).radius(2.5));
            }
        }
        if overlay {
            for (k, points) in &w.paper {
                let (_, name, color) = CURVE_COLORS[*k];
                plot.line(
                    Line::new(format!("paper's {name}"), PlotPoints::new(points.clone()))
                        .color(color.gamma_multiply(0.8))
                        .style(LineStyle::dashed_loose())
                        .width(1.5),
                );
            }
        }
        if let Some(p) = leg_a_pct {
            plot.vline(VLine::new("leg A now", p).color(ui_gray()).width(1.5));
        }
    });
}

fn check_ui(ui: &mut Ui, c: &GaitCheck) {
    let cm = |m: f64| 100.0 * m;
    // the check line at body size (it was egui's 9-point small text)
    ui.label(format!(
        "step {:.3} m · hip {:.3}-{:.3} m · swing ankle {:+.1} cm at mid-swing, {:+.1} cm at the switch, lowest {:+.1} cm",
        c.step_length_m,
        c.hip_height_range_m[0],
        c.hip_height_range_m[1],
        cm(c.mid_swing_clearance_m),
        cm(c.switch_height_m),
        cm(c.lowest_swing_ankle.height_m),
    ));
    let limits = [
        (
            "switch height",
            c.switch_height_m.abs() > SWITCH_HEIGHT_LIMIT_M,
        ),
        ("penetration", c.penetration_m > PENETRATION_LIMIT_M),
    ];
    for w in &c.warnings {
        if limits
            .iter()
            .any(|(name, over)| *over && w.starts_with(name))
        {
            ui.label(RichText::new(format!("Warning: {w}")).color(WARNING));
        }
    }
}
