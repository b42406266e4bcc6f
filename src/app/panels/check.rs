//! Whether an edited configuration can be applied ([`check_edit`]), and a refusal
//! as the panels say it.

use crate::sim::Config;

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
    match panel_symbol(e.field()) {
        Some(symbol) => format!("{symbol} ({}): {}", e.field(), e.message()),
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
