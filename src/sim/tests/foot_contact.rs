//! A foot on the ground (issue 32.2): the ankle torque limited to the sole, and a run
//! that ends, as a result, when the biped falls.

use gaitlab_sim::foot::SoleContact;
use gaitlab_sim::ground::{Contact, FallCause};
use gaitlab_sim::run::run;
use gaitlab_sim::{Config, Sample};

fn with_foot(mut config: Config) -> Config {
    config.ground.contact = Contact::Foot;
    config
}

/// The centre of pressure of each sample: on the sole, or on the edge the sole gave.
fn assert_on_the_sole(config: &Config, samples: &[Sample]) {
    let sole = config.feasibility;
    for s in samples {
        let x = s.cop_x_m;
        match s.sole {
            SoleContact::Holds => assert!(
                x >= -sole.heel_m - 1e-9 && x <= sole.toe_m + 1e-9,
                "t = {}: {x}",
                s.t_s
            ),
            SoleContact::Heel => assert!((x + sole.heel_m).abs() < 1e-9, "t = {}: {x}", s.t_s),
            SoleContact::Toe => assert!((x - sole.toe_m).abs() < 1e-9, "t = {}: {x}", s.t_s),
            SoleContact::Lifts => {}
        }
    }
}

/// The paper's Case 2 needs the centre of pressure far outside any sole: on a foot
/// it cannot keep its gait, falls, and the run ends there as a result (no error),
/// with what the ground could not give first; every sample's centre of pressure is on
/// the sole.
#[test]
fn the_papers_gait_on_a_foot_falls_and_says_why() {
    let mut config = Config::preset("case2-smc").unwrap();
    config.simulation.steps = 6;
    let pinned = run(&config).unwrap();
    assert!(pinned.error.is_none());
    let foot = with_foot(config.clone());
    let out = run(&foot).unwrap();
    assert!(
        out.error.is_none(),
        "a result, not an error: {:?}",
        out.error
    );
    let end = out.ground_end.expect("the biped falls");
    assert!(end.t_s < 6.0, "before the steps asked: {}", end.t_s);
    assert_eq!(out.samples.last().unwrap().t_s, end.t_s);
    // its gait needs the centre of pressure 0.6 m behind the ankle from the start:
    // the heel's edge is what the ground could not give first
    assert_eq!(out.samples[0].sole, SoleContact::Heel);
    assert_eq!(end.cause, Some(FallCause::TipHeel));
    assert!(out.samples.iter().any(|s| s.sole != SoleContact::Holds));
    assert_on_the_sole(&foot, &out.samples);
    // the pinned run needed more than the sole
    assert!(
        pinned
            .samples
            .iter()
            .any(|s| s.cop_x_m > foot.feasibility.toe_m || s.cop_x_m < -foot.feasibility.heel_m)
    );
}

/// Where the sole never limits the ankle, the foot is the pinned foot: the same walk
/// (to rounding: the foot's evaluation takes the plant's full solve), every step.
#[test]
fn a_foot_that_holds_walks_as_the_pinned_one() {
    let mut config = Config::preset("case1").unwrap();
    config.simulation.steps = 2;
    // a sole long enough for the paper's gait
    config.feasibility.heel_m = 1.0;
    config.feasibility.toe_m = 1.0;
    config.feasibility.friction_coefficient = 10.0;
    let pinned = run(&config).unwrap();
    let foot = run(&with_foot(config.clone())).unwrap();
    assert!(foot.ground_end.is_none(), "{:?}", foot.ground_end);
    assert_eq!(foot.samples.len(), pinned.samples.len());
    assert!(foot.samples.iter().all(|s| s.sole == SoleContact::Holds));
    for (a, b) in foot.samples.iter().zip(&pinned.samples) {
        for j in 0..5 {
            assert!((a.q[j] - b.q[j]).abs() < 1e-9, "t = {}", a.t_s);
        }
    }
}
