//! The control panels: sliders with units and a text field for exact values, and
//! tooltips that quote the paper's symbol and equation.

use egui::{RichText, Ui};

use crate::sim::{Config, ControllerKind, GaitParams, JOINT_NAMES, LinkParams, ModelParams, N};

/// Settings of the UI itself (remembered between runs).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct UiSettings {
    /// Dark theme (true) or light.
    pub dark: bool,
    /// UI scale (zoom factor), for projectors.
    pub ui_scale: f32,
    /// Overlays in the viewport.
    pub overlays: crate::render::Overlays,
    /// Camera follows the hip (true) or stays where it was put.
    pub follow: bool,
    /// Plot window in seconds.
    pub plot_window_s: f64,
    /// Joints shown in the error and torque plots.
    pub joints_shown: [bool; N],
    /// Joint of the q vs q_d plot.
    pub tracking_joint: usize,
    /// Which third plot: 0 q vs q_d, 1 sliding surface, 2 disturbance, 3 feasibility
    /// (centre of pressure and friction ratio against the foot's limits).
    pub third_plot: usize,
    /// Walk without end (true) or `config.simulation.steps` steps.
    pub endless: bool,
    /// One value for all joints in the gains panel.
    pub same_gains: bool,
    /// Speed factor (ignored when `max_speed`).
    pub speed: f64,
    /// As fast as possible.
    pub max_speed: bool,
    /// Trail: a posture every this many ms.
    pub trail_every_ms: f64,
    /// Compared bipeds in lanes (true) or overlaid.
    pub lanes: bool,
    /// The gait panel keeps x_hip = L_SL/4 (a periodic gait).
    pub periodic_gait: bool,
    /// Pause at every step change (for a class: the relabeling, seen).
    pub pause_at_step: bool,
    /// Presenter mode: large, high-contrast light theme.
    pub presenter: bool,
    /// The error, torque, s and disturbance plots as one small plot per joint, each
    /// on its own scale.
    pub per_joint_plots: bool,
    /// The plots' share of the window's height (0.2 to 0.7).
    pub plots_fraction: f32,
    /// The foot the feasibility plot judges against (the running configuration's,
    /// set by the app each frame; not saved).
    #[serde(skip)]
    pub foot: crate::sim::FeasibilityParams,
    /// The timeline's cursor, drawn on every plot while scrubbing (set by the app
    /// each frame; not saved).
    #[serde(skip)]
    pub time_cursor: Option<f64>,
}

impl Default for UiSettings {
    fn default() -> Self {
        Self {
            dark: true,
            ui_scale: 1.0,
            overlays: Default::default(),
            follow: true,
            plot_window_s: 5.0,
            joints_shown: [true; N],
            tracking_joint: 3,
            third_plot: 0,
            endless: true,
            same_gains: true,
            speed: 1.0,
            max_speed: false,
            trail_every_ms: 100.0,
            lanes: false,
            periodic_gait: true,
            per_joint_plots: false,
            plots_fraction: 0.4,
            time_cursor: None,
            pause_at_step: false,
            presenter: false,
            foot: Default::default(),
        }
    }
}

/// Why an edited configuration cannot be applied, per section.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EditCheck {
    /// The model is invalid (Table II values).
    pub model_error: Option<String>,
    /// The gait is invalid for this model (Section III conditions).
    pub gait_error: Option<String>,
    /// Anything else (gains, disturbance, integration).
    pub other_error: Option<String>,
}

impl EditCheck {
    /// Whether the configuration can be sent to the simulation.
    pub fn ok(&self) -> bool {
        self.model_error.is_none() && self.gait_error.is_none() && self.other_error.is_none()
    }
}

/// The symbol a panel shows for a preset key (`gait.max_clearance_m` → `H_F`,
/// `model.shank.mass_kg` → `shank m`), if it shows one.
pub fn panel_symbol(field: &str) -> Option<String> {
    let gait = [
        ("gait.step_length_m", "L_SL"),
        ("gait.step_period_s", "T_c"),
        ("gait.max_clearance_m", "H_F"),
        ("gait.max_clearance_time_s", "T_F"),
        ("gait.max_clearance_x_m", "X_F"),
        ("gait.hip_half_travel_m", "x_hip"),
        ("gait.hip_height_m", "H_hip"),
    ];
    if let Some((_, s)) = gait.iter().find(|(k, _)| *k == field) {
        return Some(s.to_string());
    }
    let mut parts = field.split('.');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some("model"), Some(link @ ("shank" | "thigh" | "torso")), Some(what), None) => {
            let symbol = match what {
                "mass_kg" => "m",
                "length_m" => "L",
                "com_m" => "d",
                "inertia_kgm2" => "I",
                _ => return None,
            };
            Some(format!("{link} {symbol}"))
        }
        _ => None,
    }
}

/// A refusal as the panel says it: the symbol on the panel first, then the preset
/// key and why (`H_F (gait.max_clearance_m): ...`).
pub fn refusal_text(e: &crate::sim::ParamError) -> String {
    match panel_symbol(&e.field) {
        Some(symbol) => format!("{symbol} ({}): {}", e.field, e.message),
        None => e.to_string(),
    }
}

/// Checks an edited configuration the way the app does before sending it.
pub fn check_edit(config: &Config) -> EditCheck {
    let mut check = EditCheck::default();
    match config.model.build() {
        Err(e) => check.model_error = Some(refusal_text(&e)),
        Ok(m) => {
            if let Err(e) = config.gait.build(&m) {
                check.gait_error = Some(refusal_text(&e));
            } else if let Err(e) = config.validate() {
                check.other_error = Some(e.to_string());
            }
        }
    }
    check
}

/// A slider plus an exact-value field, with a unit and a tooltip.
pub fn number(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    unit: &str,
    tip: &str,
) -> bool {
    number_marked(ui, label, value, range, unit, tip, false)
}

/// [`number`], drawn in red with a red outline when `refused` (the value the panel
/// did not apply).
pub fn number_marked(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    unit: &str,
    tip: &str,
    refused: bool,
) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        if refused {
            let red = egui::Color32::from_rgb(235, 80, 80);
            let v = ui.visuals_mut();
            v.override_text_color = Some(red);
            for w in [
                &mut v.widgets.inactive,
                &mut v.widgets.hovered,
                &mut v.widgets.active,
            ] {
                w.bg_stroke = egui::Stroke::new(1.5, red);
            }
        }
        let r = ui
            .add(
                egui::Slider::new(value, range)
                    .text(format!("{label} [{unit}]"))
                    .clamping(egui::SliderClamping::Never),
            )
            .on_hover_text(tip);
        changed |= r.changed();
    });
    changed
}

/// Degrees on the slider, radians in the value.
pub fn angle_deg(ui: &mut Ui, label: &str, value_deg: &mut f64, tip: &str) -> bool {
    number(ui, label, value_deg, -90.0..=90.0, "deg", tip)
}

fn per_joint(
    ui: &mut Ui,
    name: &str,
    values: &mut [f64; N],
    range: std::ops::RangeInclusive<f64>,
    unit: &str,
    tip: &str,
    same: bool,
) -> bool {
    let mut changed = false;
    if same {
        let mut v = values[0];
        if number(ui, name, &mut v, range, unit, tip) {
            *values = [v; N];
            changed = true;
        }
    } else {
        for (i, v) in values.iter_mut().enumerate() {
            changed |= number(
                ui,
                &format!("{name} {i} ({})", JOINT_NAMES[i]),
                v,
                range.clone(),
                unit,
                tip,
            );
        }
    }
    changed
}

/// Controller choice, ankle actuation and gains. Returns true on a change.
pub fn gains_ui(ui: &mut Ui, config: &mut Config, same: &mut bool) -> bool {
    let c = &mut config.controller;
    let mut changed = false;
    ui.horizontal(|ui| {
        egui::ComboBox::from_label("Controller")
            .selected_text(c.kind.label())
            .show_ui(ui, |ui| {
                for kind in ControllerKind::ALL {
                    changed |= ui
                        .selectable_value(&mut c.kind, kind, kind.label())
                        .changed();
                }
            })
            .response
            .on_hover_text(
                "CTC: computed torque control, eq. (34)-(40). SMC sign: sliding mode, eq. (45). \
                 SMC boundary layer: sat(s/φ), eq. (48).",
            );
    });
    changed |= ui
        .checkbox(&mut c.ankle_actuated, "Ankle actuated (τ_q0)")
        .on_hover_text("The paper actuates all five joints. Off forces τ_q0 = 0: watch it fall.")
        .changed();
    changed |= ui
        .checkbox(same, "Same gains for all joints")
        .on_hover_text("Edit one value for the five joints at once")
        .changed();
    ui.separator();
    match c.kind {
        ControllerKind::Ctc => {
            changed |= per_joint(
                ui,
                "Kp",
                &mut c.kp,
                0.0..=1000.0,
                "1/s²",
                "Proportional gain K_p, eq. (37), (49); paper: 100",
                *same,
            );
            changed |= per_joint(
                ui,
                "Kd",
                &mut c.kd,
                0.0..=200.0,
                "1/s",
                "Derivative gain K_d, eq. (37), (49); paper: 20 (2√K_p: critical damping)",
                *same,
            );
        }
        ControllerKind::SmcSign | ControllerKind::SmcBoundaryLayer => {
            changed |= per_joint(
                ui,
                "λ",
                &mut c.lambda,
                0.0..=50.0,
                "1/s",
                "Sliding surface slope λ, eq. (42); paper: 10",
                *same,
            );
            changed |= per_joint(
                ui,
                "k",
                &mut c.k,
                0.0..=100.0,
                "N·m",
                "Switching gain k, eq. (45), (48); paper: 20",
                *same,
            );
            if c.kind == ControllerKind::SmcBoundaryLayer {
                changed |= per_joint(
                    ui,
                    "φ",
                    &mut c.phi,
                    0.01..=10.0,
                    "rad/s",
                    "Boundary layer thickness φ, eq. (47)-(48); paper: 1",
                    *same,
                );
            }
        }
    }
    changed
}

/// The disturbance of eq. (50). Returns true on a change.
pub fn disturbance_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let d = &mut config.disturbance;
    let mut changed = ui
        .checkbox(&mut d.enabled, "Disturbance on")
        .on_hover_text("τ_dist,i = A sin(ωt) sgn(q̇_i), eq. (50), plant side only")
        .changed();
    changed |= number(
        ui,
        "A",
        &mut d.amplitude_nm,
        0.0..=50.0,
        "N·m",
        "Amplitude A of eq. (50); paper: 10 N·m",
    );
    changed |= number(
        ui,
        "f",
        &mut d.frequency_hz,
        0.0..=10.0,
        "Hz",
        "Frequency f = ω/2π of eq. (50); paper: 3 Hz (ω = 6π rad/s)",
    );
    ui.horizontal_wrapped(|ui| {
        for i in 0..N {
            changed |= ui
                .checkbox(&mut d.joints[i], format!("q{i}"))
                .on_hover_text(format!("Disturb the {} (q{i})", JOINT_NAMES[i]))
                .changed();
        }
    });
    changed
}

/// Gait parameters (Section III); shows why an invalid gait is refused. With
/// `periodic` on (the default), x_hip follows L_SL/4, the condition for the relabeled
/// gait to repeat; off, or with a gait that breaks it, a warning gives the jump and a
/// button the fix (`model` builds the gait for that check).
pub fn gait_ui(
    ui: &mut Ui,
    gait: &mut GaitParams,
    model: &crate::sim::ModelParams,
    periodic: &mut bool,
    error: Option<&str>,
    last_valid: Option<&GaitParams>,
) -> bool {
    let mut changed = false;
    // the field a refusal names (by its symbol, the refusal's first word)
    let refused = |symbol: &str| error.is_some_and(|e| e.starts_with(&format!("{symbol} (")));
    let lock_changed = ui
        .checkbox(periodic, "Periodic: x_hip = L_SL/4")
        .on_hover_text(
            "Keeps the hip half-travel at a quarter of the step length, so that the relabeling \
             of eq. (13) maps the end of each step onto the start of the next (no jump in the \
             reference at the step change)",
        )
        .changed();
    let length_changed = number_marked(
        ui,
        "L_SL",
        &mut gait.step_length_m,
        0.05..=1.6,
        "m",
        "Step length L_SL, eq. (15); paper default 1.136045 m = 4 x_hip",
        refused("L_SL"),
    );
    changed |= length_changed;
    // the lock acts on an edit of L_SL or when it is turned on (the paper's defaults
    // are 6-digit roundings of L_SL = 4 x_hip and are left as they are)
    if *periodic && (length_changed || lock_changed) {
        gait.hip_half_travel_m = gait.step_length_m / 4.0;
        changed = true;
    }
    changed |= number_marked(
        ui,
        "T_c",
        &mut gait.step_period_s,
        0.3..=3.0,
        "s",
        "Single-support period T_c, eq. (14)",
        refused("T_c"),
    );
    changed |= number_marked(
        ui,
        "H_F",
        &mut gait.max_clearance_m,
        0.005..=0.3,
        "m",
        "Maximum swing-tip clearance H_F, eq. (18)",
        refused("H_F"),
    );
    changed |= number_marked(
        ui,
        "T_F",
        &mut gait.max_clearance_time_s,
        0.01..=2.9,
        "s",
        "Time of maximum clearance T_F, eq. (18), 0 < T_F < T_c",
        refused("T_F"),
    );
    changed |= number_marked(
        ui,
        "X_F",
        &mut gait.max_clearance_x_m,
        -0.8..=0.8,
        "m",
        "Position of maximum clearance X_F, eq. (18); must equal the cubic X_SL(T_F)",
        refused("X_F"),
    );
    ui.add_enabled_ui(!*periodic, |ui| {
        changed |= number_marked(
            ui,
            "x_hip",
            &mut gait.hip_half_travel_m,
            0.0..=0.6,
            "m",
            "Hip half-travel x_hip, eq. (21); paper default 0.284011 m (L_SL/4 while \
             'Periodic' is on)",
            refused("x_hip"),
        );
    });

    changed |= number_marked(
        ui,
        "H_hip",
        &mut gait.hip_height_m,
        0.3..=0.95,
        "m",
        "Hip height H_hip, eq. (22); paper default 0.835659 m",
        refused("H_hip"),
    );
    if reset_and_error(
        ui,
        "Paper gait",
        "Reset the gait to the defaults of Section III",
        error,
    ) {
        *gait = GaitParams::default();
        changed = true;
    }
    if let (Some(_), Some(valid)) = (error, last_valid)
        && ui
            .button("Restore the last valid gait")
            .on_hover_text("The gait the simulation is walking: the values before the refused edit")
            .clicked()
    {
        *gait = *valid;
        changed = true;
    }
    let defect = model
        .build()
        .and_then(|m| gait.build(&m))
        .ok()
        .and_then(|g| g.periodicity_defect());
    if let Some(d) = defect {
        ui.label(
            RichText::new(format!(
                "The reference jumps {:+.1}° at q{} ({}) at every step change: x_hip ≠ L_SL/4.",
                d.jump_deg, d.joint, JOINT_NAMES[d.joint]
            ))
            .color(egui::Color32::from_rgb(235, 160, 60)),
        );
        if ui
            .button(format!("Set x_hip = {:.6} m", d.hip_half_travel_m))
            .on_hover_text(format!("gait.hip_half_travel_m = {}", d.hip_half_travel_m))
            .clicked()
        {
            gait.hip_half_travel_m = d.hip_half_travel_m;
            changed = true;
        }
    }
    changed
}

/// A reset button, then the reason the section is not applied (in red), if any.
/// Returns whether the button was clicked.
fn reset_and_error(ui: &mut Ui, label: &str, tip: &str, error: Option<&str>) -> bool {
    let clicked = ui.button(label).on_hover_text(tip).clicked();
    if let Some(e) = error {
        ui.label(
            RichText::new(format!("Not applied: {e}")).color(egui::Color32::from_rgb(235, 80, 80)),
        );
    }
    clicked
}

fn link_ui(ui: &mut Ui, name: &str, link: &mut LinkParams) -> bool {
    let mut changed = false;
    ui.label(RichText::new(name).strong());
    changed |= number(
        ui,
        "m",
        &mut link.mass_kg,
        0.1..=100.0,
        "kg",
        "Link mass m_i, Table II",
    );
    changed |= number(
        ui,
        "L",
        &mut link.length_m,
        0.05..=1.5,
        "m",
        "Link length L_i, Table II",
    );
    changed |= number(
        ui,
        "d",
        &mut link.com_m,
        0.0..=1.5,
        "m",
        "COM distance d_i from the lower end, eq. (2)",
    );
    changed |= number(
        ui,
        "I",
        &mut link.inertia_kgm2,
        0.001..=30.0,
        "kg·m²",
        "Moment of inertia about the COM, Table II",
    );
    changed
}

/// Table II parameters. Returns true on a change.
pub fn model_ui(ui: &mut Ui, model: &mut ModelParams, error: Option<&str>) -> bool {
    let mut changed = false;
    changed |= link_ui(ui, "Shank (links 1, 5)", &mut model.shank);
    changed |= link_ui(ui, "Thigh (links 2, 4)", &mut model.thigh);
    changed |= link_ui(ui, "Torso (link 3)", &mut model.torso);
    changed |= number(
        ui,
        "g",
        &mut model.gravity_mps2,
        0.0..=20.0,
        "m/s²",
        "Gravity, Table II: 9.8",
    );
    if reset_and_error(ui, "Reset to paper values", "Table II", error) {
        *model = ModelParams::default();
        changed = true;
    }
    changed
}

/// The plant's mismatch with the model and the actuator limits; shows both parameter
/// sets and their difference. Returns true on a change.
pub fn plant_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let mut changed = false;
    let p = &mut config.plant;
    changed |= number(
        ui,
        "payload",
        &mut p.payload_kg,
        0.0..=60.0,
        "kg",
        "A pack on the torso the controller does not know about (a point mass)",
    );
    let torso = config.model.torso.length_m;
    changed |= number(
        ui,
        "pack height",
        &mut p.payload_height_m,
        0.0..=torso,
        "m",
        "Height of the payload above the hip, along the torso",
    );
    egui::CollapsingHeader::new("Mass and inertia errors per link [%]")
        .id_salt("mass errors")
        .show(ui, |ui| {
            for i in 0..N {
                changed |= number(
                    ui,
                    &format!("m{} error", i + 1),
                    &mut p.mass_error_pct[i],
                    -50.0..=100.0,
                    "%",
                    "Plant mass = model mass × (1 + error/100)",
                );
                changed |= number(
                    ui,
                    &format!("I{} error", i + 1),
                    &mut p.inertia_error_pct[i],
                    -50.0..=100.0,
                    "%",
                    "Plant inertia = model inertia × (1 + error/100)",
                );
            }
        });
    egui::CollapsingHeader::new("Joint friction")
        .id_salt("friction")
        .show(ui, |ui| {
            for i in 0..N {
                changed |= number(
                    ui,
                    &format!("b{i} viscous"),
                    &mut p.viscous_friction_nms[i],
                    0.0..=20.0,
                    "N·m·s/rad",
                    "Unmodelled viscous friction: τ = −b q̇",
                );
                changed |= number(
                    ui,
                    &format!("c{i} Coulomb"),
                    &mut p.coulomb_friction_nm[i],
                    0.0..=20.0,
                    "N·m",
                    "Unmodelled Coulomb friction: τ = −c sgn(q̇)",
                );
            }
        });
    egui::CollapsingHeader::new("Actuator torque limits")
        .id_salt("limits")
        .show(ui, |ui| {
            let l = &mut config.actuators.torque_limit_nm;
            for i in 0..N {
                ui.horizontal(|ui| {
                    let mut limited = l[i].is_finite();
                    if ui
                        .checkbox(&mut limited, format!("limit q{i}"))
                        .on_hover_text(format!("Clamp the {} torque to ±limit", JOINT_NAMES[i]))
                        .changed()
                    {
                        l[i] = if limited { 300.0 } else { f64::INFINITY };
                        changed = true;
                    }
                    if limited {
                        changed |= ui
                            .add(egui::Slider::new(&mut l[i], 0.0..=600.0).text("N·m"))
                            .changed();
                    }
                });
            }
        });
    // both parameter sets and the difference
    if let (Ok(model), Ok(plant)) = (config.model.build(), config.plant.build(&config.model)) {
        egui::Grid::new("model vs plant")
            .striped(true)
            .show(ui, |ui| {
                ui.strong("link");
                ui.strong("m model");
                ui.strong("m plant");
                ui.strong("I model");
                ui.strong("I plant");
                ui.end_row();
                for i in 0..N {
                    let (a, b) = (model.links[i], plant.links[i]);
                    let diff = (a.mass_kg - b.mass_kg).abs() > 1e-12
                        || (a.inertia_kgm2 - b.inertia_kgm2).abs() > 1e-12;
                    let color = if diff {
                        egui::Color32::from_rgb(240, 180, 60)
                    } else {
                        ui.visuals().text_color()
                    };
                    ui.label(crate::sim::model::LINK_NAMES[i]);
                    ui.label(format!("{:.2}", a.mass_kg));
                    ui.label(RichText::new(format!("{:.2}", b.mass_kg)).color(color));
                    ui.label(format!("{:.2}", a.inertia_kgm2));
                    ui.label(RichText::new(format!("{:.2}", b.inertia_kgm2)).color(color));
                    ui.end_row();
                }
            });
    }
    changed
}
