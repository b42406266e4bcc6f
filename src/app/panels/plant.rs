//! The plant panel: mismatch with the model, actuator limits.

use egui::{RichText, Ui};

use crate::sim::{Config, JOINT_NAMES, N};

use super::widgets::number;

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
    changed |= torque_limits_ui(ui, &mut config.actuators.torque_limit_nm);
    model_and_plant_table(ui, config);
    changed
}

/// Each joint's torque limit, ticked to clamp; true when one changed.
fn torque_limits_ui(ui: &mut Ui, l: &mut [f64; N]) -> bool {
    let mut changed = false;
    egui::CollapsingHeader::new("Actuator torque limits")
        .id_salt("limits")
        .show(ui, |ui| {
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
    changed
}

/// The model's and the plant's masses and inertias side by side, a difference
/// coloured.
fn model_and_plant_table(ui: &mut Ui, config: &Config) {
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
}
