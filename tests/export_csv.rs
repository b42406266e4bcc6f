//! The run's CSV (`gaitlab run --csv`, File › Export CSV): deterministic, and clean of
//! NaN when a run diverges.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use gaitlab::export;
use gaitlab::sim::{self, Config, ControllerKind, N};

fn preset(name: &str) -> Config {
    Config::preset(name).unwrap()
}

/// Same inputs give a bit-identical CSV; a different controller gives another one.
#[test]
fn same_inputs_give_a_bit_identical_csv() {
    let mut config = preset("case2-smc-sign");
    config.simulation.steps = 2;
    let a = export::csv_bytes(&sim::run(&config).unwrap().samples).unwrap();
    let b = export::csv_bytes(&sim::run(&config).unwrap().samples).unwrap();
    assert_eq!(a, b);
    config.controller.kind = ControllerKind::SmcBoundaryLayer;
    let c = export::csv_bytes(&sim::run(&config).unwrap().samples).unwrap();
    assert_ne!(a, c);
    let text = String::from_utf8(a).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("t,step,q0,q1,q2,q3,q4,qdes0"));
    assert!(header.ends_with("s4,hip_x,hip_y,swing_x,swing_y,stance_x"));
    assert_eq!(header.split(',').count(), 2 + 7 * N + 5);
    assert_eq!(text.lines().count(), 1 + 2001);
}

/// Kp = 1e9 with dt = 0.01 diverges: the run stops with a message, never a panic,
/// and no NaN reaches the CSV.
#[test]
fn huge_gains_stop_cleanly_without_nan_in_the_csv() {
    let mut config = preset("case1");
    config.controller.kp = [1e9; N];
    config.simulation.dt_s = 0.01;
    let out = sim::run(&config).unwrap();
    let err = out.error.expect("Kp = 1e9 at dt = 0.01 must diverge");
    assert!(err.to_string().contains("diverged"), "{err}");
    let csv = String::from_utf8(export::csv_bytes(&out.samples).unwrap()).unwrap();
    assert!(!csv.to_lowercase().contains("nan") && !csv.contains("inf"));
}
