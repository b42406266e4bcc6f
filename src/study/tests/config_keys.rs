//! Fields set by their path: `unused_gain` names exactly the gains a law ignores, and
//! the typed fields agree with the TOML table route for every key.

use gaitlab_sim::{self as sim, Config, ControllerKind};
use gaitlab_study::config_keys::unused_gain;

/// `unused_gain` names exactly the gains a law does not read: [`ControllerKind::gains`],
/// which `gaitlab-sim`'s control-law suite holds against runs (a gain read changes the
/// torques, any other changes nothing bit for bit), for every law, every gain, one
/// joint's or all; and it says nothing of keys that are not a controller's gains.
#[test]
fn unused_gain_names_exactly_the_gains_a_law_ignores() {
    let mut checked = 0;
    for kind in ControllerKind::ALL {
        let mut base = Config::preset("case2-smc").unwrap();
        base.controller.kind = kind;
        for gain in [
            "kp",
            "kd",
            "lambda",
            "k",
            "phi",
            "damping",
            "adaptation_gain",
            "robust_k",
        ] {
            let read = kind.gains().contains(&gain);
            let key = format!("controller.{gain}");
            let said = unused_gain(&base, &key);
            assert_eq!(
                said.is_some(),
                !read,
                "{} and {key}: {said:?}",
                kind.label()
            );
            assert_eq!(unused_gain(&base, &format!("{key}[2]")).is_some(), !read);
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
        for key in [
            "gait.step_length_m",
            "controller.ankle_actuated",
            "model.kp",
        ] {
            assert_eq!(unused_gain(&base, key), None, "{key}");
        }
    }
    assert_eq!(checked, 32);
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
                    let mut typed = base.clone();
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
    let mut c = base.clone();
    assert!(!set_field(&mut c, &steps, -1.0));
    assert_eq!(c, base);
    let e = with_fields(&base, &table, [(&steps, -1.0)]).unwrap_err();
    assert!(e.contains("-1"), "{e}");
}
