//! The errors a bad configuration file gets: its line, the key named, no panic.

use super::*;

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

// ---- found by the fuzzer (tests/fuzz): each was a panic or a NaN in a run ----

fn field_of(src: &str) -> String {
    match Config::from_toml_str(src) {
        Err(ConfigError::Invalid { error, .. }) => error.field().to_string(),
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
