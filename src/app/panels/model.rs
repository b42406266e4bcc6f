//! The model panel (Table II).

use egui::{RichText, Ui};

use crate::sim::{LinkParams, ModelParams};

use super::widgets::{number, reset_and_error};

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
