//! The hardware panel: the controller on a computer (its rate and delay), the sensors
//! it measures through, and the actuators it drives ([`crate::sim::sampled`]). The
//! paper's continuous law is the first choice and the default; every other value
//! restarts the run, since the clock is set when a run starts.

use egui::Ui;

use crate::sim::{Config, N, SensorParams, VelocityEstimate};

use super::widgets::number;

/// The rates offered, Hz: those whose period is a whole number of integrator steps
/// are listed for the run's dt.
pub const RATES_HZ: [f64; 9] = [
    2000.0, 1000.0, 500.0, 250.0, 200.0, 125.0, 100.0, 50.0, 20.0,
];

/// The encoder resolutions offered, counts per revolution (0: exact).
pub const ENCODER_COUNTS: [u32; 5] = [0, 1024, 4096, 16384, 65536];

/// Whether `rate_hz`'s period is a whole number (at least one) of steps `dt_s`.
pub fn fits_dt(rate_hz: f64, dt_s: f64) -> bool {
    let ratio = 1.0 / (rate_hz * dt_s);
    ratio >= 1.0 - 1e-9 && (ratio - ratio.round()).abs() < 1e-6 * ratio.max(1.0)
}

/// The rate's label: "continuous (the paper)" or "250 Hz (4 ms)".
pub fn rate_label(rate_hz: f64) -> String {
    if rate_hz > 0.0 {
        format!("{rate_hz} Hz ({} ms)", 1000.0 / rate_hz)
    } else {
        "continuous (the paper)".to_string()
    }
}

/// The controller's clock, the sensors and the actuators; true on a change. Turning
/// the clock off also turns off what needs it (sensors, the lag, the delay), so that
/// the configuration stays one that runs.
pub fn hardware_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let mut changed = clock_ui(ui, config);
    let sampled = config.controller.is_sampled();
    ui.add_enabled_ui(sampled, |ui| {
        changed |= sensors_ui(ui, config);
        changed |= lag_ui(ui, config);
    });
    if !sampled {
        ui.small("Sensors and the actuator lag act on a sampled controller: choose a rate.");
    }
    changed |= motor_ui(ui, config);
    changed
}

/// The rate and the delay.
fn clock_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let mut changed = false;
    let dt = config.simulation.dt_s;
    let c = &mut config.controller;
    ui.horizontal(|ui| {
        ui.label("controller rate");
        egui::ComboBox::from_id_salt("controller rate")
            .selected_text(rate_label(c.rate_hz))
            .show_ui(ui, |ui| {
                let continuous = ui
                    .selectable_label(c.rate_hz == 0.0, rate_label(0.0))
                    .on_hover_text(
                        "The law at every integrator stage, from the exact state (Section IV)",
                    );
                if continuous.clicked() && c.rate_hz != 0.0 {
                    c.rate_hz = 0.0;
                    changed = true;
                }
                for rate in RATES_HZ.into_iter().filter(|&r| fits_dt(r, dt)) {
                    let r = ui
                        .selectable_label(c.rate_hz == rate, rate_label(rate))
                        .on_hover_text(
                            "The law once a period from the measured joints, its torque held \
                             until the next (a zero-order hold)",
                        );
                    if r.clicked() && c.rate_hz != rate {
                        c.rate_hz = rate;
                        changed = true;
                    }
                }
            })
            .response
            .on_hover_text(
                "controller.rate_hz: the law on a clock (its period a whole number of dt); \
                 restarts the run",
            );
    });
    if c.is_sampled() {
        let mut delay_ms = c.delay_s * 1000.0;
        let step_ms = dt * 1000.0;
        let r = ui
            .add(
                egui::DragValue::new(&mut delay_ms)
                    .range(0.0..=100.0)
                    .speed(step_ms)
                    .suffix(" ms delay"),
            )
            .on_hover_text(
                "controller.delay_s: τ_k acts from t_k + delay (computation and bus time); a \
                 whole number of dt, at most 100 ms",
            );
        if r.changed() {
            c.delay_s = ((delay_ms / step_ms).round() * step_ms / 1000.0).clamp(0.0, 0.1);
            changed = true;
        }
    } else if c.delay_s != 0.0 || !config.sensors.is_exact() || config.actuators.bandwidth_hz != 0.0
    {
        // what needs a clock goes with it
        c.delay_s = 0.0;
        config.sensors = SensorParams::default();
        config.actuators.bandwidth_hz = 0.0;
        changed = true;
    }
    changed
}

/// Encoders, noise and the rate estimate.
fn sensors_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let mut changed = false;
    let nyquist = config.controller.rate_hz / 2.0;
    let s = &mut config.sensors;
    ui.horizontal(|ui| {
        ui.label("encoders");
        let label = |n: u32| {
            if n == 0 {
                "exact angles".to_string()
            } else {
                format!("{n} counts/rev")
            }
        };
        egui::ComboBox::from_id_salt("encoder counts")
            .selected_text(label(s.encoder_counts_per_rev))
            .show_ui(ui, |ui| {
                for n in ENCODER_COUNTS {
                    if ui
                        .selectable_label(s.encoder_counts_per_rev == n, label(n))
                        .clicked()
                        && s.encoder_counts_per_rev != n
                    {
                        s.encoder_counts_per_rev = n;
                        changed = true;
                    }
                }
            })
            .response
            .on_hover_text(
                "sensors.encoder_counts_per_rev: each measured angle rounded to 2π/counts",
            );
    });
    changed |= number(
        ui,
        "noise",
        &mut s.noise_deg,
        0.0..=0.5,
        "deg",
        "sensors.noise_deg: Gaussian noise on each measured angle (the seed keeps a run the same)",
    );
    ui.horizontal(|ui| {
        ui.label("rates");
        for (v, label, tip) in [
            (
                VelocityEstimate::Exact,
                "exact",
                "The true dq/dt (a perfect tachometer)",
            ),
            (
                VelocityEstimate::Difference,
                "difference",
                "(q_m,k − q_m,k−1) / T_s through a first-order filter",
            ),
        ] {
            if ui
                .radio(s.velocity == v, label)
                .on_hover_text(tip)
                .clicked()
                && s.velocity != v
            {
                s.velocity = v;
                if v == VelocityEstimate::Exact {
                    s.velocity_cutoff_hz = 0.0;
                }
                changed = true;
            }
        }
    });
    if s.velocity == VelocityEstimate::Difference {
        changed |= number(
            ui,
            "filter",
            &mut s.velocity_cutoff_hz,
            0.0..=nyquist,
            "Hz",
            "sensors.velocity_cutoff_hz: the first-order filter's cutoff on the differenced rates \
             (0: none; at most half the rate)",
        );
    }
    changed
}

/// The actuators' lag.
fn lag_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let max = (1.0 / (std::f64::consts::TAU * config.simulation.dt_s))
        .floor()
        .min(500.0);
    number(
        ui,
        "bandwidth",
        &mut config.actuators.bandwidth_hz,
        0.0..=max,
        "Hz",
        "actuators.bandwidth_hz: a first-order lag of every joint's torque, dτ_a/dt = 2π f_a (τ_in − τ_a) \
         (0: instantaneous)",
    )
}

/// The rotors and the motor envelope (one value for every joint).
fn motor_ui(ui: &mut Ui, config: &mut Config) -> bool {
    let mut changed = false;
    egui::CollapsingHeader::new("Motors: rotor and envelope")
        .id_salt("motors")
        .show(ui, |ui| {
            let a = &mut config.actuators;
            let mut gear = a.gear_ratio[0];
            if number(
                ui,
                "gear ratio",
                &mut gear,
                1.0..=200.0,
                "",
                "actuators.gear_ratio (every joint): the rotor's inertia reflects as N² J_r",
            ) {
                a.gear_ratio = [gear.max(1e-3); N];
                changed = true;
            }
            let mut rotor = a.rotor_inertia_kgm2[0] * 1e6;
            if number(
                ui,
                "rotor inertia",
                &mut rotor,
                0.0..=200.0,
                "g·cm²",
                "actuators.rotor_inertia_kgm2 (every joint; 1 g·cm² = 1e-7 kg·m²): N² J_r adds to \
                 the joint's inertia in the plant",
            ) {
                a.rotor_inertia_kgm2 = [rotor.max(0.0) * 1e-6; N];
                changed = true;
            }
            changed |= ui
                .checkbox(
                    &mut config.controller.knows_rotor,
                    "the controller's model knows the rotors",
                )
                .on_hover_text("controller.knows_rotor: N² J_r in the model CTC and SMC invert")
                .changed();
            changed |= envelope_ui(ui, "max speed", "rad/s", 1.0..=30.0, &mut a.max_speed_radps);
            changed |= envelope_ui(
                ui,
                "continuous torque",
                "N·m",
                10.0..=500.0,
                &mut a.continuous_torque_nm,
            );
        });
    changed
}

/// One envelope value for every joint, off (inf) unless ticked.
fn envelope_ui(
    ui: &mut Ui,
    name: &str,
    unit: &str,
    range: std::ops::RangeInclusive<f64>,
    values: &mut [f64; N],
) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        let mut on = values[0].is_finite();
        if ui
            .checkbox(&mut on, name)
            .on_hover_text("The motor envelope, checked only: the torque-speed plot draws it and the summary counts the samples beyond it")
            .changed()
        {
            *values = [if on { *range.end() / 2.0 } else { f64::INFINITY }; N];
            changed = true;
        }
        if on {
            let mut v = values[0];
            if ui
                .add(egui::Slider::new(&mut v, range).text(unit))
                .changed()
            {
                *values = [v; N];
                changed = true;
            }
        }
    });
    changed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rates_offered_fit_dt() {
        assert!(fits_dt(1000.0, 1e-3));
        assert!(fits_dt(250.0, 1e-3));
        assert!(!fits_dt(2000.0, 1e-3), "a period shorter than dt");
        assert!(fits_dt(2000.0, 5e-4));
        assert!(!fits_dt(125.0, 3e-3));
        for rate in RATES_HZ.into_iter().filter(|&r| fits_dt(r, 1e-3)) {
            let mut c = Config::default();
            c.controller.rate_hz = rate;
            c.validate().unwrap();
        }
        assert_eq!(rate_label(250.0), "250 Hz (4 ms)");
    }
}
