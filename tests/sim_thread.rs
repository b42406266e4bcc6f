//! The simulation thread keeps real time at 1× while other work runs, and stops cleanly.
//! (Its own test binary, so that no other test of this suite competes for the CPU.)
#![cfg(feature = "gui")]

use std::time::{Duration, Instant};

use gaitlab::app::sim_thread::{SimCommand, SimHandle, Speed};
use gaitlab::sim::Config;

fn wait_until(what: &str, timeout: Duration, mut f: impl FnMut() -> bool) {
    let start = Instant::now();
    while !f() {
        assert!(start.elapsed() < timeout, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// At 1× the simulated time tracks the wall clock within 2%, and dropping the handle
/// stops and joins the thread.
#[test]
fn sim_thread_keeps_real_time_and_stops_cleanly() {
    let mut config = Config::default();
    config.simulation.steps = 100;
    let handle = SimHandle::spawn(config, false, || {}).unwrap();
    handle.send(SimCommand::SetSpeed(Speed::Factor(1.0)));
    handle.send(SimCommand::Play(true));
    let t_of = |h: &SimHandle| {
        h.read_since(u64::MAX)
            .0
            .latest
            .map(|s| s.t_s)
            .unwrap_or(0.0)
    };
    wait_until("the first steps", Duration::from_secs(5), || {
        t_of(&handle) > 0.05
    });
    let (sim0, wall0) = (t_of(&handle), Instant::now());
    std::thread::sleep(Duration::from_millis(1500));
    let (sim1, wall1) = (t_of(&handle), Instant::now());
    let factor = (sim1 - sim0) / (wall1 - wall0).as_secs_f64();
    println!("real-time factor at 1x: {factor:.4}");
    assert!((factor - 1.0).abs() < 0.02, "real-time factor {factor}");
    let reported = handle.read_since(u64::MAX).0.real_time_factor;
    assert!((reported - 1.0).abs() < 0.05, "reported factor {reported}");
    let start = Instant::now();
    drop(handle);
    assert!(
        start.elapsed() < Duration::from_secs(1),
        "the thread did not stop promptly"
    );
}

