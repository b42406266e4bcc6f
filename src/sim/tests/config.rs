//! Presets and configuration files.

use gaitlab_sim::config::{PRESETS, preset_source};
use gaitlab_sim::{Config, ConfigError, ControllerKind};

#[test]
fn every_preset_loads_and_matches_the_paper_case() {
    let names: Vec<_> = PRESETS.iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["case1", "case2-ctc", "case2-smc", "case2-smc-sign"]);
    let case1 = Config::preset("case1").unwrap();
    assert_eq!(
        case1,
        Config::default(),
        "case1 is the paper's default case"
    );
    let ctc = Config::preset("case2-ctc").unwrap();
    assert_eq!(ctc.controller.kind, ControllerKind::Ctc);
    assert!(ctc.disturbance.enabled);
    let smc = Config::preset("case2-smc").unwrap();
    assert_eq!(smc.controller.kind, ControllerKind::SmcBoundaryLayer);
    assert_eq!(smc.controller.phi, [1.0; 5]);
    let sign = Config::preset("case2-smc-sign").unwrap();
    assert_eq!(sign.controller.kind, ControllerKind::SmcSign);
    for c in [&ctc, &smc, &sign] {
        assert_eq!(c.disturbance.amplitude_nm, 10.0);
        assert_eq!(c.disturbance.frequency_hz, 3.0);
        assert_eq!(
            c.simulation.initial_q_deg,
            [-10.0, 15.0, -25.0, -10.0, 15.0]
        );
    }
    // the files on disk are the ones compiled in
    for (name, src) in PRESETS {
        let path = format!(
            "{}/../../assets/presets/{name}.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        assert_eq!(std::fs::read_to_string(path).unwrap(), src);
    }
}

#[test]
fn missing_fields_take_defaults_and_a_config_round_trips() {
    let c = Config::from_toml_str("[controller]\nkind = \"smc-sign\"\n").unwrap();
    assert_eq!(c.controller.kind, ControllerKind::SmcSign);
    assert_eq!(c.controller.kp, [100.0; 5]);
    assert_eq!(c.gait, Default::default());
    assert_eq!(Config::from_toml_str("").unwrap(), Config::default());
    let text = Config::preset("case2-smc").unwrap().to_toml_string();
    assert_eq!(
        Config::from_toml_str(&text).unwrap(),
        Config::preset("case2-smc").unwrap()
    );
}

fn error_of(src: &str) -> String {
    Config::from_toml_str(src).unwrap_err().to_string()
}

#[test]
fn unknown_fields_and_bad_values_are_errors_with_the_line() {
    let e = error_of("[gait]\nstep_length_m = 1.0\nstep_lenght_m = 2.0\n");
    assert!(e.contains("line 3") && e.contains("step_lenght_m"), "{e}");
    let e = error_of("[gait]\nstep_length_m = \"long\"\n");
    assert!(e.contains("line 2"), "{e}");
    let e = error_of(
        "[model.thigh]\nmass_kg = -6.5\nlength_m = 0.52\ncom_m = 0.26\ninertia_kgm2 = 1.17\n",
    );
    assert!(
        e.contains("line 2") && e.contains("model.thigh.mass_kg"),
        "{e}"
    );
    let e = error_of("# a comment\n\n[gait]\nhip_height_m = 1.2\n");
    assert!(
        e.contains("line 4") && e.contains("gait.hip_height_m") && e.contains("unreachable"),
        "{e}"
    );
    let e = error_of("[controller]\nkind = \"pid\"\n");
    assert!(e.contains("line 2"), "{e}");
    let e = error_of("[controller]\nphi = [1.0, 1.0, 0.0, 1.0, 1.0]\n");
    assert!(
        e.contains("line 2") && e.contains("controller.phi[2]"),
        "{e}"
    );
    let e = error_of("[simulation]\ndt_s = -0.001\n");
    assert!(e.contains("line 2") && e.contains("simulation.dt_s"), "{e}");
    let e = error_of("[disturbance]\namplitude_nm = -3\n");
    assert!(e.contains("disturbance.amplitude_nm"), "{e}");
    assert!(matches!(
        Config::preset("case3"),
        Err(ConfigError::UnknownPreset(_))
    ));
    assert!(preset_source("case3").is_none());
}

/// toml's spans give the line of the offending key also inside inline tables and
/// arrays spread over several lines.
#[test]
fn error_lines_come_from_toml_spans() {
    let src = "# a comment\n[model]\ngravity_mps2 = 9.8\nthigh = { mass_kg = 6.5, length_m = 0.52, com_m = 0.26, inertia_kgm2 = 1.17 }\nshank = { mass_kg = -3.02, length_m = 0.37, com_m = 0.19, inertia_kgm2 = 0.28 }\n";
    let e = error_of(src);
    assert!(e.starts_with("line 5: model.shank.mass_kg"), "{e}");
    let src = "[controller]\nkind = \"smc-boundary-layer\"\nphi = [\n  1.0,\n  1.0,\n  0.0,\n  1.0,\n  1.0,\n]\n";
    let e = error_of(src);
    assert!(e.starts_with("line 6: controller.phi[2]"), "{e}");
    let src = "[simulation]\nsteps = 0\n";
    assert!(error_of(src).starts_with("line 2: simulation.steps"));
}

// ---- found by the fuzzer (tests/fuzz.rs): each was a panic or a NaN in a run ----

fn field_of(src: &str) -> String {
    match Config::from_toml_str(src) {
        Err(ConfigError::Invalid { error, .. }) => error.field,
        other => panic!("{src}: expected an invalid value, got {other:?}"),
    }
}

/// Extreme gait values used to reach `Polynomial::fit(..).expect(..)` (a panic) or
/// were blamed on another field; now each is refused by name, before any fit.
#[test]
fn extreme_gaits_are_refused_by_name_not_by_a_panic() {
    for (src, field) in [
        ("[gait]\nstep_period_s = 1e308\n", "gait.step_period_s"),
        ("[gait]\nstep_period_s = 1e-308\n", "gait.step_period_s"),
        ("[gait]\nstep_period_s = 0.001\n", "gait.step_period_s"),
        ("[gait]\nstep_length_m = 1e308\n", "gait.step_length_m"),
        (
            "[gait]\nhip_half_travel_m = 1e300\n",
            "gait.hip_half_travel_m",
        ),
        ("[gait]\nmax_clearance_m = 1e308\n", "gait.max_clearance_m"),
        ("[gait]\nhip_height_m = 50.0\n", "gait.hip_height_m"),
        (
            "[gait]\nmax_clearance_x_m = -1e308\n",
            "gait.max_clearance_x_m",
        ),
    ] {
        assert_eq!(field_of(src), field, "{src}");
        let e = error_of(src);
        assert!(e.starts_with("line 2: "), "{e}");
    }
    // the whole range of T_c is usable
    for tc in [0.01, 100.0] {
        let src = format!(
            "[gait]\nstep_period_s = {tc:?}\nmax_clearance_time_s = {:?}\n",
            tc / 2.0
        );
        let c = Config::from_toml_str(&src).unwrap();
        assert_eq!(c.gait.step_period_s, tc);
    }
}

/// Values that validated but overflowed the torques of the very first sample to
/// inf or NaN (the CSV held NaN): now each has a bound, refused by name with its line.
#[test]
fn values_that_overflowed_the_torques_are_refused_by_name() {
    for (src, field) in [
        (
            "[controller]\nlambda = [1e301, 10.0, 10.0, 10.0, 10.0]\n",
            "controller.lambda[0]",
        ),
        (
            "[controller]\nkp = [100.0, 1e200, 100.0, 100.0, 100.0]\n",
            "controller.kp[1]",
        ),
        (
            "[controller]\nphi = [1.0, 1.0, 1e300, 1.0, 1.0]\n",
            "controller.phi[2]",
        ),
        ("[model]\ngravity_mps2 = 1e308\n", "model.gravity_mps2"),
        (
            "[model.torso]\nmass_kg = 1e300\nlength_m = 0.75\ncom_m = 0.38\ninertia_kgm2 = 16.53\n",
            "model.torso.mass_kg",
        ),
        (
            "[model.thigh]\nmass_kg = 6.5\nlength_m = 1e200\ncom_m = 0.26\ninertia_kgm2 = 1.17\n",
            "model.thigh.length_m",
        ),
        ("[plant]\npayload_kg = 1e300\n", "plant.payload_kg"),
        (
            "[plant]\nviscous_friction_nms = [0.0, 1e300, 0.0, 0.0, 0.0]\n",
            "plant.viscous_friction_nms[1]",
        ),
        (
            "[disturbance]\nenabled = true\namplitude_nm = 1e308\n",
            "disturbance.amplitude_nm",
        ),
        (
            "[simulation]\ninitial_q_deg = [1e300, 15.0, -25.0, -10.0, 15.0]\n",
            "simulation.initial_q_deg[0]",
        ),
        (
            "[simulation]\ninitial_q_dot_radps = [0.0, 0.0, 0.0, 1e200, 0.0]\n",
            "simulation.initial_q_dot_radps[3]",
        ),
        (
            "[simulation]\ninitial_q_dot_radps = [0.0, 0.0, 0.0, 101.0, 0.0]\n",
            "simulation.initial_q_dot_radps[3]",
        ),
        (
            "[simulation]\nmax_joint_speed_radps = inf\n",
            "simulation.max_joint_speed_radps",
        ),
    ] {
        assert_eq!(field_of(src), field, "{src}");
        let e = error_of(src);
        assert!(e.starts_with("line "), "{e}");
    }
    // the bounds themselves are accepted
    let ok = "[controller]\nkp = [1e12, 1e12, 1e12, 1e12, 1e12]\n[model]\ngravity_mps2 = 1000.0\n\
              [simulation]\ninitial_q_deg = [360.0, -360.0, 0.0, 0.0, 0.0]\n";
    Config::from_toml_str(ok).unwrap();
}

/// A file that is not UTF-8 is an error with its line and column, not a crash nor a
/// bare "stream did not contain valid UTF-8".
#[test]
fn a_file_that_is_not_utf8_is_refused_with_its_line() {
    let bytes = b"# r\xc3\xa9glages\n[gait]\nhip_height_m = 0.8 # r\xe9glage\n";
    let e = Config::from_toml_bytes(bytes).unwrap_err().to_string();
    assert!(e.starts_with("line 3: not UTF-8"), "{e}");
    assert!(e.contains("0xe9") && e.contains("column 23"), "{e}");
    let ok = Config::from_toml_bytes("# réglages\n[gait]\nhip_height_m = 0.8\n".as_bytes());
    assert_eq!(ok.unwrap().gait.hip_height_m, 0.8);
}

/// A wrong type, a missing field or an unknown one names the dotted key, not only
/// the line.
#[test]
fn type_errors_name_the_key() {
    let e = error_of("[gait]\nstep_length_m = \"long\"\n");
    assert!(
        e.starts_with("line 2: gait.step_length_m: invalid type"),
        "{e}"
    );
    let e = error_of("[controller]\nkp = [1.0, 2.0, \"x\", 4.0, 5.0]\n");
    assert!(
        e.starts_with("line 2: controller.kp[2]: invalid type"),
        "{e}"
    );
    let e = error_of("[model]\nshank = { mass_kg = 3.02, com_m = 0.19, inertia_kgm2 = 0.28 }\n");
    assert!(
        e.starts_with("line 2: model.shank: missing field `length_m`"),
        "{e}"
    );
    let e = error_of("[simulation]\nsteps = -1\n");
    assert!(
        e.starts_with("line 2: simulation.steps: invalid value"),
        "{e}"
    );
    let e = error_of("gait = 3\n");
    assert!(e.starts_with("line 1: gait: invalid type"), "{e}");
}

/// The innermost key around the error is named, however deep the inline tables nest
/// (the smallest span wins over the tables that hold it), and a key that toml's
/// message already names is not named twice.
#[test]
fn the_innermost_key_is_named_once() {
    let e = error_of(
        "model = { shank = { mass_kg = \"x\", length_m = 0.37, com_m = 0.19, inertia_kgm2 = 0.28 } }\n",
    );
    assert!(
        e.starts_with("line 1: model.shank.mass_kg: invalid type"),
        "{e}"
    );
    let e = error_of("controller = { kp = [1.0, 2.0, 3.0, [4.0], 5.0] }\n");
    assert!(
        e.starts_with("line 1: controller.kp[3]: invalid type"),
        "{e}"
    );
    let e = error_of("[gait]\nstep_length_m = 1.0\n[model.thigh]\nmass_kg = \"6.5\"\n");
    assert!(
        e.starts_with("line 4: model.thigh.mass_kg: invalid type"),
        "{e}"
    );
    // toml already says `gaits`: the key is not put in front again
    let e = error_of("gaits = 3\n");
    assert!(e.starts_with("line 1: unknown field `gaits`"), "{e}");
}

/// A field that is not in the file but whose default no longer fits says so.
#[test]
fn a_default_that_does_not_fit_is_named_as_not_in_the_file() {
    // a shorter torso, and the payload's default height (0.38 m) is above it
    let src =
        "[model.torso]\nmass_kg = 44.07\nlength_m = 0.3\ncom_m = 0.15\ninertia_kgm2 = 16.53\n";
    let e = error_of(src);
    assert!(
        e.starts_with(
            "plant.payload_height_m (not in the file, so its default): must lie on the torso"
        ),
        "{e}"
    );
}

/// An error in a value names its key as the file writes it: bare where TOML allows
/// (letters, digits, `_`, `-`), quoted otherwise. The fuzz test found a value under
/// `[controller.kind]` with the key `"kp "`, named `controller.kind.kp ` before.
#[test]
fn a_quoted_key_is_named_quoted() {
    let msg = |src: &str| match Config::from_toml_str(src) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("{src} was accepted"),
    };
    for (key, named) in [
        ("\"kp \"", "\"kp \""),
        ("\"\"", "\"\""),
        ("\"a.b\"", "\"a.b\""),
        ("\"é\"", "\"é\""),
        ("a-b_1", "a-b_1"),
        ("Zz9", "Zz9"),
    ] {
        let m = msg(&format!("[controller.kind]\n{key} = 1.0\n"));
        assert!(
            m.contains(&format!("line 2: controller.kind.{named}: ")),
            "{key}: {m}"
        );
    }
}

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

/// The key reference (`gaitlab preset --keys`) names every key a configuration writes,
/// each once, with a meaning; and no key that is not one.
#[test]
fn the_key_reference_lists_every_key_once() {
    fn walk(t: &toml::Table, prefix: &str, out: &mut Vec<String>) {
        for (k, v) in t {
            let path = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                toml::Value::Table(t) => walk(t, &path, out),
                _ => out.push(path),
            }
        }
    }
    // the defaults, and a measured gait with every optional column
    let mut measured = Config::default();
    measured.gait.source = gaitlab_sim::gait::GaitSource::Table;
    let column = vec![1.0; 3];
    measured.gait.table = Some(gaitlab_sim::measured::GaitTable {
        source: "a file".into(),
        cycle_s: 1.0,
        cycle_pct: column.clone(),
        hip_flexion_deg: column.clone(),
        knee_flexion_deg: column.clone(),
        ankle_dorsiflexion_deg: column.clone(),
        pelvis_tilt_deg: column.clone(),
        trunk_tilt_deg: column,
    });
    let mut written = Vec::new();
    for config in [Config::default(), measured] {
        let table: toml::Table = toml::from_str(&toml::to_string(&config).unwrap()).unwrap();
        walk(&table, "", &mut written);
    }
    written.sort();
    written.dedup();
    let mut documented: Vec<String> = gaitlab_sim::keys::KEYS
        .iter()
        .map(|k| k.key.to_string())
        .collect();
    documented.sort();
    written.sort();
    assert_eq!(documented, written);
    assert!(
        gaitlab_sim::keys::KEYS
            .iter()
            .all(|k| !k.meaning.is_empty())
    );
    assert_eq!(
        gaitlab_sim::keys::key_doc("controller.damping").map(|k| k.unit),
        Some("N·m·s/rad")
    );
    assert!(gaitlab_sim::keys::key_doc("controller.dampng").is_none());
}
