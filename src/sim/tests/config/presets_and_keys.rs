//! The presets, the defaults of missing fields, and the key reference.

use super::*;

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

/// The key reference (`gaitlab preset --keys`) names every key a configuration writes,
/// each once, with a meaning; and no key that is not one.
#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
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
    // and a sampled controller with every key of its sensors and actuators set (a
    // default one is not written, so that files without them stay as they were)
    let mut sampled = Config::default();
    sampled.controller.rate_hz = 1000.0;
    sampled.controller.delay_s = 0.002;
    sampled.controller.knows_rotor = true;
    sampled.sensors.encoder_counts_per_rev = 4096;
    sampled.sensors.noise_deg = 0.01;
    sampled.sensors.seed = 3;
    sampled.sensors.velocity = gaitlab_sim::VelocityEstimate::Difference;
    sampled.sensors.velocity_cutoff_hz = 40.0;
    sampled.actuators.bandwidth_hz = 30.0;
    sampled.actuators.gear_ratio = [100.0; 5];
    sampled.actuators.rotor_inertia_kgm2 = [1e-5; 5];
    sampled.actuators.max_speed_radps = [6.0; 5];
    sampled.actuators.continuous_torque_nm = [80.0; 5];
    sampled.validate().unwrap();
    let default_text = toml::to_string(&Config::default()).unwrap();
    for key in [
        "rate_hz",
        "delay_s",
        "knows_rotor",
        "sensors",
        "bandwidth_hz",
        "gear_ratio",
    ] {
        assert!(
            !default_text.contains(key),
            "a default {key} is not written"
        );
    }
    let round_trip: Config = toml::from_str(&toml::to_string(&sampled).unwrap()).unwrap();
    assert_eq!(round_trip, sampled);
    // the keys a default file leaves out are those unwritten_defaults lists, with the
    // defaults a Config has
    let mut unwritten = Vec::new();
    walk(&Config::unwritten_defaults(), "", &mut unwritten);
    let mut default_written = Vec::new();
    walk(
        &toml::from_str(&default_text).unwrap(),
        "",
        &mut default_written,
    );
    let mut probe = Vec::new();
    walk(
        &toml::from_str(&toml::to_string(&sampled).unwrap()).unwrap(),
        "",
        &mut probe,
    );
    let mut missing: Vec<String> = probe
        .into_iter()
        .filter(|k| !default_written.contains(k))
        .collect();
    missing.sort();
    unwritten.sort();
    assert_eq!(missing, unwritten);
    let mut full: toml::Table = toml::from_str(&default_text).unwrap();
    for (name, table) in Config::unwritten_defaults() {
        let toml::Value::Table(t) = table else {
            unreachable!()
        };
        let slot = full
            .entry(name)
            .or_insert(toml::Value::Table(toml::Table::new()));
        slot.as_table_mut().unwrap().extend(t);
    }
    let back: Config = toml::Value::Table(full).try_into().unwrap();
    assert_eq!(
        back,
        Config::default(),
        "the listed defaults are the defaults"
    );
    let mut written = Vec::new();
    let mut impact = Config::default();
    impact.ground.heel_strike = Some(gaitlab_sim::ground::HeelStrike::Impact);
    impact.ground.contact = gaitlab_sim::ground::Contact::Foot;
    for config in [Config::default(), measured, sampled, impact] {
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
