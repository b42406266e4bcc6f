//! Changes during a run: a new gait, a scheduled gait, a new controller, disturbance or limit.

use super::*;

/// `set_gait` swaps the reference at once: the next sample's q_d is the new gait's
/// at the current local time, and the integration follows it. A gait with another
/// step period is refused by name and changes nothing.
#[test]
fn a_new_gait_takes_effect_at_once_and_a_new_period_is_refused() {
    let config = preset("case1");
    let model = sim::BipedModel::paper();
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    let old = sim.gait().clone();
    for _ in 0..300 {
        sim.advance().unwrap();
    }
    let higher = sim::GaitParams {
        max_clearance_m: 0.08,
        ..config.gait.clone()
    }
    .build(&model)
    .unwrap();
    let t = sim.local_time();
    assert!((higher.reference(t).q[4] - old.reference(t).q[4]).abs() > 1e-3);
    let other_period = sim::GaitParams {
        step_period_s: 0.8,
        max_clearance_time_s: 0.4,
        ..config.gait
    }
    .build(&model)
    .unwrap();
    let e = sim.set_gait(other_period).unwrap_err();
    assert_eq!(e.field(), "gait.step_period_s");
    assert_eq!(sim.gait(), &old);
    assert_eq!(sim.sample().q_des, old.reference(t).q);
    sim.set_gait(higher.clone()).unwrap();
    assert_eq!(sim.gait(), &higher);
    // the closed loop is re-evaluated with the new reference (not left stale)
    let mut fresh = sim.clone();
    fresh.set_controller(*sim.controller()).unwrap();
    assert_eq!(fresh.sample(), sim.sample());
    assert!(!sim.has_pending_change());
    for _ in 0..3 {
        let t = sim.local_time();
        let s = sim.sample();
        let want = higher.reference(t).q;
        for i in 0..N {
            assert_relative_eq!(s.q_des[i], want[i], epsilon = 1e-12);
            assert_relative_eq!(s.error[i], s.q[i] - want[i], epsilon = 1e-12);
        }
        sim.advance().unwrap();
    }
}

/// A gait scheduled for the next step (with a new step period) takes over at the
/// relabeling: the current step keeps its 1 s, the following ones last 0.8 s, with dt
/// refitted to fill them. A model that does not build is refused by name and nothing
/// is scheduled.
#[test]
fn a_scheduled_gait_with_a_new_period_starts_at_the_next_step() {
    let mut config = preset("case1");
    config.simulation.steps = 3;
    config.simulation.dt_s = 0.0007; // rounded down to fill the step: 1 s / 1429
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    assert_eq!(sim.substeps_per_step(), 1429);
    for _ in 0..300 {
        sim.advance().unwrap();
    }
    let model = sim::BipedModel::paper();
    let gait = sim::GaitParams {
        step_period_s: 0.8,
        max_clearance_time_s: 0.4,
        ..config.gait
    }
    .build(&model)
    .unwrap();
    let mut bad = config.model;
    bad.thigh.mass_kg = 0.0;
    let e = sim
        .schedule_next_step(bad, config.plant, gait.clone())
        .unwrap_err();
    assert_eq!(e.field(), "model.thigh.mass_kg");
    assert!(!sim.has_pending_change());
    sim.schedule_next_step(config.model, config.plant, gait.clone())
        .unwrap();
    assert!(sim.has_pending_change());
    assert_eq!(sim.gait().period(), 1.0);
    let mut ends = Vec::new();
    while !sim.finished() {
        if let Some(end) = sim.advance().unwrap() {
            ends.push(end.t_s);
        }
        if sim.state().step > 0 {
            assert!(!sim.has_pending_change());
            assert_eq!(sim.gait(), &gait);
        }
    }
    assert_eq!(ends.len(), 3);
    for (got, want) in ends.iter().zip([1.0, 1.8, 2.6]) {
        assert_relative_eq!(*got, want, epsilon = 1e-9);
    }
    assert_eq!(sim.substeps_per_step(), 1143);
    assert_relative_eq!(sim.dt_s(), 0.8 / 1143.0, epsilon = 1e-15);
}

/// A new controller, disturbance or actuator limit takes effect at once: the sample
/// right after the change is the one of a run configured with it from the start (at
/// t = 0 the state is the same); an invalid one is refused and changes nothing.
#[test]
fn run_time_changes_take_effect_at_once() {
    let base = preset("case2-ctc");
    let mut other = preset("case2-smc");
    other.disturbance.amplitude_nm = 4.0;
    other.actuators.torque_limit_nm = [300.0, 250.0, 200.0, 150.0, 100.0];
    let mut sim = sim::Simulation::from_config(&base).unwrap();
    let want = sim::Simulation::from_config(&other).unwrap().sample();
    assert_ne!(sim.sample().tau, want.tau);
    let mut bad = other.controller;
    bad.kp[0] = -1.0;
    assert!(sim.set_controller(bad).is_err());
    assert_eq!(sim.controller(), &base.controller);
    sim.set_controller(other.controller).unwrap();
    sim.set_disturbance(other.disturbance).unwrap();
    sim.set_actuators(other.actuators).unwrap();
    assert_eq!(sim.controller(), &other.controller);
    assert_eq!(sim.disturbance(), &other.disturbance);
    assert_eq!(sim.actuators(), &other.actuators);
    assert_eq!(sim.sample(), want);
}
