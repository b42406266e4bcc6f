//! Presets and configuration files.

use gaitlab::sim::config::{PRESETS, preset_source};
use gaitlab::sim::{Config, ConfigError, ControllerKind};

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
        let path = format!("{}/assets/presets/{name}.toml", env!("CARGO_MANIFEST_DIR"));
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
