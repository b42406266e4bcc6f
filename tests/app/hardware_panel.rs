//! The hardware panel: a rate turns the sensors and the lag on, the paper's continuous
//! law turns them off again, and what the panel leaves is a configuration that runs.

use super::*;

fn panel(config: Config) -> Harness<'static, Config> {
    Harness::new_ui_state(
        |ui, config: &mut Config| {
            panels::hardware_ui(ui, config);
        },
        config,
    )
}

#[test]
fn a_rate_turns_the_sensors_on_and_continuous_turns_them_off() {
    let mut harness = panel(Config::default());
    harness.run();
    assert!(
        harness
            .query_by_label_contains("Sensors and the actuator lag act on a sampled controller")
            .is_some()
    );
    // the rates offered are those whose period is a whole number of dt = 1 ms
    harness.get_by_value("continuous (the paper)").click();
    harness.run();
    assert!(harness.query_by_label("2000 Hz (0.5 ms)").is_none());
    harness.get_by_label("250 Hz (4 ms)").click();
    harness.run();
    assert_eq!(harness.state().controller.rate_hz, 250.0);
    assert!(
        harness
            .query_by_label_contains("Sensors and the actuator lag act on a sampled controller")
            .is_none()
    );
    // the differenced rates, and a filter the panel offers up to the Nyquist rate
    harness.get_by_label("difference").click();
    harness.run();
    assert_eq!(
        harness.state().sensors.velocity,
        sim::VelocityEstimate::Difference
    );
    let mut c = harness.state().clone();
    c.sensors.velocity_cutoff_hz = 40.0;
    c.actuators.bandwidth_hz = 30.0;
    c.controller.delay_s = 0.004;
    c.validate().unwrap();
    let mut harness = panel(c);
    harness.run();
    assert!(harness.query_by_label_contains("ms delay").is_some());
    // back to the paper: what needs a clock goes with it, and the configuration runs
    harness.get_by_value("250 Hz (4 ms)").click();
    harness.run();
    harness.get_by_label("continuous (the paper)").click();
    harness.run();
    harness.run();
    let back = harness.state();
    assert_eq!(back.controller.rate_hz, 0.0);
    assert_eq!(back.controller.delay_s, 0.0);
    assert!(back.sensors.is_exact());
    assert_eq!(back.actuators.bandwidth_hz, 0.0);
    back.validate().unwrap();
}
