//! Validated configurations: `with_config`, `with_simulation`, equality, the shared table.

use super::*;

/// `ValidConfig::with_config` gives what `validated()` gives, for changes to every
/// concern (and to none), valid and not: the same configuration, model, gait and plant
/// or the same error; a run made from it is the same bit for bit; the reference table
/// is shared exactly where the gait and dt are kept.
#[test]
fn with_config_gives_what_validated_gives_and_shares_only_what_is_kept() {
    use gaitlab_sim::{Recorder, run_streaming};
    use std::sync::Arc;
    for name in ["case1", "case2-smc"] {
        let mut base_config = Config::preset(name).unwrap();
        base_config.simulation.steps = 1;
        let base = base_config.validated().unwrap();
        let table = base.reference_table();
        assert!(Arc::ptr_eq(&table, &base.reference_table()), "built once");
        type Change = fn(&mut Config);
        let changes: [(&str, Change, bool); 14] = [
            ("nothing", |_| {}, true),
            ("a gain", |c| c.controller.k[2] *= 1.5, true),
            (
                "the law",
                |c| c.controller.kind = ControllerKind::SmcSign,
                true,
            ),
            (
                "the disturbance",
                |c| c.disturbance.amplitude_nm = 25.0,
                true,
            ),
            ("the payload", |c| c.plant.payload_kg = 12.0, true),
            ("the steps", |c| c.simulation.steps = 2, true),
            (
                "the initial state",
                |c| c.simulation.initial_q_deg[1] += 1.0,
                true,
            ),
            ("dt", |c| c.simulation.dt_s = 0.002, false),
            ("the step length", |c| c.gait.step_length_m *= 0.9, false),
            ("a link mass", |c| c.model.thigh.mass_kg += 1.0, false),
            ("a bad gain", |c| c.controller.k[0] = -1.0, false),
            ("a bad mass", |c| c.model.shank.mass_kg = 0.0, false),
            ("an unreachable hip", |c| c.gait.hip_height_m = 5.0, false),
            ("a NaN length", |c| c.model.torso.length_m = f64::NAN, false),
        ];
        for (what, change, shares) in changes {
            let mut config = base_config.clone();
            change(&mut config);
            let fresh = config.validated();
            let made = base.with_config(config);
            match (&fresh, &made) {
                (Ok(f), Ok(m)) => {
                    assert_eq!(f, m, "{name}, {what}");
                    assert_eq!(f.model(), m.model());
                    assert_eq!(f.gait(), m.gait());
                    assert_eq!(f.plant(), m.plant());
                    assert_eq!(
                        Arc::ptr_eq(&table, &m.reference_table()),
                        shares,
                        "{name}, {what}"
                    );
                    assert_eq!(*f.reference_table(), *m.reference_table());
                    let (mut a, mut b) = (Recorder::default(), Recorder::default());
                    let ea = run_streaming(f, &mut a).unwrap();
                    let eb = run_streaming(m, &mut b).unwrap();
                    assert_eq!(a.samples, b.samples, "{name}, {what}");
                    assert_eq!(ea.error, eb.error);
                }
                (Err(f), Err(m)) => assert_eq!(f, m, "{name}, {what}"),
                _ => panic!("{name}, {what}: {fresh:?} against {made:?}"),
            }
        }
    }
}

/// `with_simulation` keeps the reference table where dt is kept, and builds another
/// for another dt.
#[test]
fn with_simulation_keeps_the_reference_table_only_for_the_same_dt() {
    use std::sync::Arc;
    let base = Config::preset("case1").unwrap().validated().unwrap();
    let table = base.reference_table();
    let mut sim = base.config().simulation;
    sim.steps = 3;
    assert!(Arc::ptr_eq(
        &table,
        &base.with_simulation(sim).unwrap().reference_table()
    ));
    sim.dt_s = 0.0005;
    let other = base.with_simulation(sim).unwrap();
    assert!(!Arc::ptr_eq(&table, &other.reference_table()));
    assert_eq!(
        *other.reference_table(),
        *Config {
            simulation: sim,
            ..base.config().clone()
        }
        .validated()
        .unwrap()
        .reference_table()
    );
}

/// Two validated configurations are equal when their configurations are, whether
/// their reference tables were built or not, and not when any parameter differs.
#[test]
fn validated_configurations_compare_by_their_parameters_not_their_cache() {
    let c = Config::preset("case2-smc").unwrap();
    let a = c.validated().unwrap();
    let b = c.validated().unwrap();
    a.reference_table();
    assert_eq!(a, b, "one with its table built, one without");
    for change in [
        (|c: &mut Config| c.controller.k[0] += 1.0) as fn(&mut Config),
        |c| c.simulation.steps += 1,
        |c| c.plant.payload_kg = 5.0,
        |c| c.gait.step_length_m *= 0.9,
    ] {
        let mut other = c.clone();
        change(&mut other);
        assert_ne!(a, other.validated().unwrap());
        assert_ne!(a, a.with_config(other).unwrap());
    }
}
