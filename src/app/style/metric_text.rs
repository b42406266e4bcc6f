//! How the app names and shows a run's metrics. The study's files (sweep and tune
//! CSVs, `--summary`) keep the metric names and radians; the app shows every angle in
//! degrees, and the summed error as "Σ RMS e" (it is the sum over the joints of each
//! joint's RMS error, so it can exceed the largest error, `max |e|`).

use crate::sweep::METRICS;

/// A metric as the app shows it: its label, its unit, and the factor from the
/// study's unit (radians become degrees).
#[derive(Clone, Debug, PartialEq)]
pub struct Shown {
    /// The label ("Σ RMS e", "RMS e2", "max |e|", "RMS τ", "peak power", or the
    /// metric's own name).
    pub label: String,
    /// The unit shown ("°" for the angles).
    pub unit: &'static str,
    /// The study's value times this is the value shown.
    pub scale: f64,
}

/// How the metric `name` is shown (a name that is not a metric shows as it is).
pub fn metric_shown(name: &str) -> Shown {
    let unit = METRICS.iter().find(|m| m.0 == name).map_or("", |m| m.1);
    let label = match name {
        "rms_e" => "Σ RMS e".to_string(),
        "max_abs_e" => "max |e|".to_string(),
        "rms_tau" => "RMS τ".to_string(),
        "peak_power" => "peak power".to_string(),
        n if n.starts_with("rms_e") => format!("RMS e{}", &n["rms_e".len()..]),
        n => n.to_string(),
    };
    if unit == "rad" {
        Shown {
            label,
            unit: "°",
            scale: 180.0 / std::f64::consts::PI,
        }
    } else {
        Shown {
            label,
            unit,
            scale: 1.0,
        }
    }
}

/// `label [unit]`: a header or a colour bar's title.
pub fn metric_header(name: &str) -> String {
    let s = metric_shown(name);
    if s.unit.is_empty() {
        s.label
    } else {
        format!("{} [{}]", s.label, s.unit)
    }
}

/// `label = value unit`, the value converted, in `digits` significant digits.
pub fn metric_value(name: &str, value: f64, digits: usize) -> String {
    let s = metric_shown(name);
    format!(
        "{} = {} {}",
        s.label,
        significant(value * s.scale, digits),
        s.unit
    )
    .trim_end()
    .to_string()
}

/// `v` in `digits` significant digits: the one rule of the app's numbers.
pub use crate::app::style::number_text::significant;

/// The objective of weights over [`METRICS`] as shown: its value in 4 significant
/// digits and, when every metric weighted has the same unit, that unit (radians shown
/// in degrees); a mix of units is a weighted sum with none.
pub fn objective_text(weights: &[f64], objective: f64) -> String {
    let units: Vec<Shown> = METRICS
        .iter()
        .zip(weights)
        .filter(|(_, w)| **w > 0.0)
        .map(|(m, _)| metric_shown(m.0))
        .collect();
    match units.first() {
        Some(first) if units.iter().all(|u| u.unit == first.unit) => {
            format!("{} {}", significant(objective * first.scale, 4), first.unit)
                .trim_end()
                .to_string()
        }
        _ => format!(
            "{} (a weighted sum of mixed units)",
            significant(objective, 4)
        ),
    }
}

/// The objective of weights over [`METRICS`] in words: `1 × Σ RMS e + 0.5 × energy`
/// (the app's names, not the spec's `rms_e=1,energy=0.5`); "nothing" for no weight.
pub fn objective_words(weights: &[f64]) -> String {
    let terms: Vec<String> = METRICS
        .iter()
        .zip(weights)
        .filter(|(_, w)| **w > 0.0)
        .map(|(m, w)| format!("{w} × {}", metric_shown(m.0).label))
        .collect();
    if terms.is_empty() {
        "nothing".into()
    } else {
        terms.join(" + ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_objective_reads_in_the_apps_names() {
        let mut w = [0.0; METRICS.len()];
        assert_eq!(objective_words(&w), "nothing");
        let i = METRICS.iter().position(|m| m.0 == "rms_e").unwrap();
        let j = METRICS.iter().position(|m| m.0 == "energy").unwrap();
        (w[i], w[j]) = (1.0, 0.5);
        assert_eq!(objective_words(&w), "1 × Σ RMS e + 0.5 × energy");
    }

    #[test]
    fn angles_show_in_degrees_and_the_sum_says_it_is_one() {
        assert_eq!(metric_header("rms_e"), "Σ RMS e [°]");
        assert_eq!(metric_header("rms_e3"), "RMS e3 [°]");
        assert_eq!(metric_header("max_abs_e"), "max |e| [°]");
        assert_eq!(metric_header("rms_tau"), "RMS τ [N·m]");
        assert_eq!(metric_header("peak_power"), "peak power [W]");
        assert_eq!(metric_value("rms_e", 0.01, 3), "Σ RMS e = 0.573 °");
        assert_eq!(metric_value("energy", 12.345, 3), "energy = 12.3 J");
    }

    #[test]
    fn significant_digits_are_kept() {
        assert_eq!(significant(0.03606636152230959, 4), "0.03607");
        assert_eq!(significant(123.456, 4), "123.5");
        assert_eq!(significant(-2.0, 3), "-2.00");
        assert_eq!(significant(1.5e-5, 3), "1.50e-5");
        assert_eq!(significant(0.0, 4), "0");
    }

    #[test]
    fn the_objective_has_the_unit_of_its_metrics() {
        let mut w = [0.0; METRICS.len()];
        let i = METRICS.iter().position(|m| m.0 == "rms_e").unwrap();
        w[i] = 1.0;
        // 0.03606636 rad = 2.066 °
        assert_eq!(objective_text(&w, 0.03606636152230959), "2.066 °");
        let j = METRICS.iter().position(|m| m.0 == "energy").unwrap();
        w[j] = 0.5;
        assert_eq!(
            objective_text(&w, 0.03606636152230959),
            "0.03607 (a weighted sum of mixed units)"
        );
    }
}
