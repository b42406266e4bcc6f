//! The simulation thread keeps real time at 1× while other work runs, and stops cleanly.
//! (Its own test binary, so that no other test of this suite competes for the CPU.)
#![cfg(feature = "gui")]

mod common;
use common::wait_until;

use std::time::{Duration, Instant};

use gaitlab::app::sim_link::thread::{SimCommand, SimHandle, Speed};
use gaitlab::sim::Config;

/// At 1× the simulated time tracks the wall clock, and dropping the handle stops and
/// joins the thread.
///
/// The tolerance: the simulated time read at each end of the window lags the thread's
/// target by one loop iteration (a 1 ms wait and the steps it then takes) plus any
/// time the operating system keeps the thread waiting. Five runs on this shared 2-core
/// machine during two parallel builds gave factors from 0.9998 to 1.0013 over a 3 s
/// window; 3% is 20× that, and still far below what a broken clock does (a factor
/// applied twice, a lost re-sync, a budget that stalls the loop).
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
    // meanwhile the UI works: egui frames of the plot panel fed from the thread
    let shared = std::sync::Arc::new(std::sync::Mutex::new(
        gaitlab::app::plots::PlotBuffer::default(),
    ));
    let buffer = shared.clone();
    let mut harness = egui_kittest::Harness::new_ui_state(
        move |ui, settings: &mut gaitlab::app::panels::UiSettings| {
            let b = buffer.lock().unwrap();
            gaitlab::app::plots::plots_ui(ui, &b, None, &[], settings, &Default::default());
        },
        gaitlab::app::panels::UiSettings::default(),
    );
    harness.set_size(egui::vec2(1200.0, 320.0));
    let (sim0, wall0) = (t_of(&handle), Instant::now());
    let mut cursor = 0;
    let mut frames = 0;
    while wall0.elapsed() < Duration::from_millis(3000) {
        let (info, new) = handle.read_since(cursor);
        cursor = info.first_seq.max(cursor) + new.len() as u64;
        shared.lock().unwrap().extend(new);
        harness.step();
        frames += 1;
        std::thread::sleep(Duration::from_millis(10));
    }
    let (sim1, wall1) = (t_of(&handle), Instant::now());
    assert!(frames > 20, "only {frames} UI frames");
    assert!(!shared.lock().unwrap().is_empty());
    let factor = (sim1 - sim0) / (wall1 - wall0).as_secs_f64();
    println!("real-time factor at 1x: {factor:.4}");
    assert!((factor - 1.0).abs() < 0.03, "real-time factor {factor}");
    let reported = handle.read_since(u64::MAX).0.real_time_factor;
    assert!((reported - 1.0).abs() < 0.05, "reported factor {reported}");
    let start = Instant::now();
    drop(handle);
    assert!(
        start.elapsed() < Duration::from_secs(1),
        "the thread did not stop promptly"
    );
}
