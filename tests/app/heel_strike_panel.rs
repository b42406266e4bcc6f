//! The Gait section's heel strike choice: it names each gait's own, sets
//! `ground.heel_strike`, and a run of what it leaves hits the ground as chosen.

use super::*;
use gaitlab::sim::ground::HeelStrike;

fn panel(config: Config) -> Harness<'static, Config> {
    Harness::new_ui_state(
        |ui, config: &mut Config| {
            let keeps = config.gait.measured_source();
            panels::ground_ui(ui, config, keeps);
        },
        config,
    )
}

#[test]
fn the_heel_strike_choice_sets_the_ground_and_the_run_follows_it() {
    let mut harness = panel(Config::default());
    harness.run();
    // the paper's gait: its own is the reset
    harness.get_by_value("the gait's own (reset)").click();
    harness.run();
    harness.get_by_label("impact: a rigid foot lands").click();
    harness.run();
    assert_eq!(harness.state().ground.heel_strike, Some(HeelStrike::Impact));
    // the paper's gait comes to rest at heel strike: under Case 2's disturbance a
    // double-support impact stops it
    let mut config = Config::preset("case2-ctc").unwrap();
    config.ground = harness.state().ground;
    config.simulation.steps = 2;
    let out = sim::run::run(&config).unwrap();
    assert!(
        matches!(out.error, Some(sim::SimError::DoubleSupport { .. })),
        "{:?}",
        out.error
    );
    // back to the gait's own: the key is left out again
    harness.get_by_value("impact: a rigid foot lands").click();
    harness.run();
    harness.get_by_label("the gait's own (reset)").click();
    harness.run();
    assert_eq!(harness.state().ground.heel_strike, None);
    assert_eq!(harness.state(), &Config::default());
    // a foot on the ground: Case 2 cannot keep its gait on it, and the run says so
    harness.get_by_value("pinned (the paper's)").click();
    harness.run();
    harness.get_by_label("a foot on the ground").click();
    harness.run();
    assert_eq!(harness.state().ground.contact, sim::ground::Contact::Foot);
    let mut config = Config::preset("case2-smc").unwrap();
    config.ground = harness.state().ground;
    config.simulation.steps = 2;
    let out = sim::run::run(&config).unwrap();
    let end = out.ground_end.expect("it falls");
    assert!(
        end.to_string().starts_with("the biped fell at t = "),
        "{end}"
    );
}
