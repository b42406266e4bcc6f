//! The panels' shared widgets: a number with its unit, an angle, a value per joint,
//! a reset button with the reason a section is not applied.

use egui::{RichText, Ui};

use crate::sim::{JOINT_NAMES, N};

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
                    .text(if unit.is_empty() {
                        label.to_string()
                    } else {
                        format!("{label} [{unit}]")
                    })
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

pub(super) fn per_joint(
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
/// A reset button, then the reason the section is not applied (in red), if any.
/// Returns whether the button was clicked.
pub(super) fn reset_and_error(ui: &mut Ui, label: &str, tip: &str, error: Option<&str>) -> bool {
    let clicked = ui.button(label).on_hover_text(tip).clicked();
    if let Some(e) = error {
        ui.label(
            RichText::new(format!("Not applied: {e}")).color(egui::Color32::from_rgb(235, 80, 80)),
        );
    }
    clicked
}
