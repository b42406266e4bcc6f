//! `config_keys::unused_gain` names exactly the gains a law does not read, checked
//! against runs: a gain read changes the torques, any other changes nothing bit for bit.

use gaitlab_sim::{self as sim, Config, ControllerKind};
use gaitlab_study::config_keys::unused_gain;

/// Each law reads the gains it names and no other: on case 2 (the disturbance of
/// eq. 50 keeps the errors away from 0), scaling a gain it reads changes the torques
/// of one step, and scaling any other leaves every torque and angle bit for bit as it
/// was. `config_keys::unused_gain` says so for exactly the others.
#[test]
fn each_law_reads_its_own_gains_and_no_other() {
    let all = ["kp", "kd", "lambda", "k", "phi"];
    let mut checked = 0;
    for kind in ControllerKind::ALL {
        let mut base = Config::preset("case2-smc").unwrap();
        base.controller.kind = kind;
        base.simulation.steps = 1;
        let reference = sim::run(&base).unwrap().samples;
        for gain in all {
            let mut c = base;
            let g = &mut c.controller;
            let field = match gain {
                "kp" => &mut g.kp,
                "kd" => &mut g.kd,
                "lambda" => &mut g.lambda,
                "k" => &mut g.k,
                _ => &mut g.phi,
            };
            field.iter_mut().for_each(|v| *v *= 1.5);
            let run = sim::run(&c).unwrap().samples;
            assert_eq!(run.len(), reference.len());
            let same = run
                .iter()
                .zip(&reference)
                .all(|(a, b)| a.tau == b.tau && a.q == b.q);
            let read = kind.gains().contains(&gain);
            assert_eq!(same, !read, "{} and {gain}", kind.label());
            let key = format!("controller.{gain}");
            let said = unused_gain(&c, &key);
            assert_eq!(
                said.is_some(),
                !read,
                "{} and {key}: {said:?}",
                kind.label()
            );
            assert_eq!(unused_gain(&c, &format!("{key}[2]")).is_some(), !read);
            if let Some(m) = said {
                assert!(
                    m.starts_with(&format!("{} does not read {key}:", kind.label())),
                    "{m}"
                );
                for g in kind.gains() {
                    assert!(m.contains(&format!("controller.{g}")), "{m}");
                }
            }
            checked += 1;
        }
        // not a gain, or not the controller's: nothing to say
        for key in [
            "gait.step_length_m",
            "controller.ankle_actuated",
            "model.kp",
        ] {
            assert_eq!(unused_gain(&base, key), None, "{key}");
        }
    }
    assert_eq!(checked, 15);
}

/// Every numeric key of every preset is a typed field, and setting it there gives the
/// configuration that the table route gives (set in the TOML table, read back), for
/// every element of an array and for all of them, valid values or not.
#[test]
fn typed_fields_cover_every_key_and_agree_with_the_table() {
    use gaitlab_study::config_keys::{
        from_table, numeric_keys, resolve, set, set_field, to_table, with_fields,
    };
    for (name, _) in sim::config::PRESETS {
        let base = Config::preset(name).unwrap();
        let table = to_table(&base);
        let keys = numeric_keys(&base);
        assert!(keys.len() >= 41, "{name}: {} keys", keys.len());
        for key in keys {
            let whole = resolve(&table, &base, &key).unwrap();
            let n = whole.values(&table).len();
            let mut paths = vec![(key.clone(), whole.clone())];
            if n > 1 {
                for i in 0..n {
                    let k = format!("{key}[{i}]");
                    paths.push((k.clone(), resolve(&table, &base, &k).unwrap()));
                }
            }
            let values: &[f64] = if whole.is_integer() {
                &[0.0, 3.0, 17.0]
            } else {
                &[0.37, -2.5, 1e3]
            };
            for (k, path) in &paths {
                for &v in values {
                    let mut typed = base;
                    assert!(set_field(&mut typed, path, v), "{name}: {k} is not typed");
                    let mut t = table.clone();
                    set(&mut t, path, v);
                    let by_table = from_table(t).unwrap();
                    assert_eq!(typed, by_table, "{name}: {k} = {v}");
                    assert_eq!(with_fields(&base, &table, [(path, v)]).unwrap(), by_table);
                }
            }
        }
    }
    // a count the table refuses goes by the table, and its message
    let base = Config::preset("case1").unwrap();
    let table = to_table(&base);
    let steps = resolve(&table, &base, "simulation.steps").unwrap();
    let mut c = base;
    assert!(!set_field(&mut c, &steps, -1.0));
    assert_eq!(c, base);
    let e = with_fields(&base, &table, [(&steps, -1.0)]).unwrap_err();
    assert!(e.contains("-1"), "{e}");
}
