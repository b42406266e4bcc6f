//! What `run`, `model`, `preset` and `compare` write and print, and what they refuse.

use super::*;

#[test]
fn run_writes_csv_and_summary_and_prints_a_table() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("run.csv");
    let summary = dir.path().join("summary.json");
    let out = gaitlab(&[
        "run",
        "--preset",
        "case2-smc",
        "--steps",
        "2",
        "--csv",
        csv.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout} {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("SMC boundary layer") && stdout.contains("swing knee"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 1 + 2001);
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert_eq!(s["completed"], true);
    assert_eq!(s["steps"], 2);
    assert_eq!(s["config"]["controller"]["kind"], "smc-boundary-layer");
    let rms = s["metrics"]["rms_error_rad"].as_array().unwrap();
    assert_eq!(rms.len(), 5);
    assert!(rms.iter().all(|v| v.as_f64().unwrap() > 0.0));
    // no temporary files left behind
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

#[test]
fn run_refuses_bad_input_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    std::fs::write(&path, "[gait]\nhip_height_m = 0.95\n").unwrap();
    let out = gaitlab(&["run", "--config", path.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("line 2") && err.contains("hip_height_m"),
        "{err}"
    );
    let out = gaitlab(&["run", "--dt", "0"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("simulation.dt_s"));
    let out = gaitlab(&["run", "--preset", "nope"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("case2-smc-sign"));
}

#[test]
fn model_prints_full_precision_json_with_negative_angles() {
    let out = gaitlab(&[
        "model",
        "--theta=-0.1,0.2,0.05,-0.3,0.4",
        "--theta-dot=0.5,-1,0.2,1.5,-2",
        "--tau-theta=1,2,3,4,5",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["D", "C", "Dq", "Cq"] {
        let m = v[key].as_array().unwrap();
        assert_eq!(m.len(), 5);
        assert!(m.iter().all(|r| r.as_array().unwrap().len() == 5));
    }
    assert_eq!(v["G"].as_array().unwrap().len(), 5);
    assert_eq!(v["theta_ddot"].as_array().unwrap().len(), 5);
    // D11 = I1 + L1²(m2+m3+m4+m5) + d1² m1, exactly as f64 arithmetic gives it
    let d11 = 0.28 + 0.37f64 * 0.37 * (6.5 + 44.07 + 6.5 + 3.02) + 0.19 * 0.19 * 3.02;
    assert!((v["D"][0][0].as_f64().unwrap() - d11).abs() < 1e-13);
    // the space-separated form works too, and theta_ddot is left out without torque
    let out = gaitlab(&["model", "--theta", "-0.1,0.2,0.05,-0.3,0.4"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v.get("theta_ddot").is_none());
    let out = gaitlab(&["model", "--theta=1,2,3"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("5 finite"));
}

#[test]
fn preset_prints_an_editable_file() {
    let out = gaitlab(&["preset", "case2-smc-sign"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("kind = \"smc-sign\""));
    assert!(gaitlab::sim::Config::from_toml_str(&text).is_ok());
    let out = gaitlab(&["preset"]);
    assert_eq!(String::from_utf8(out.stdout).unwrap().lines().count(), 4);
}

#[test]
fn compare_runs_side_by_side_and_matches_single_runs() {
    let dir = tempfile::tempdir().unwrap();
    let pack = dir.path().join("pack.toml");
    std::fs::write(
        &pack,
        "[plant]\npayload_kg = 20.0\npayload_height_m = 0.5\n",
    )
    .unwrap();
    let summary = dir.path().join("cmp.json");
    let csvs = dir.path().join("csv");
    let out = gaitlab(&[
        "compare",
        "--preset",
        "case2-ctc",
        "--preset",
        "case2-smc",
        "--config",
        pack.to_str().unwrap(),
        "--steps",
        "2",
        "--summary",
        summary.to_str().unwrap(),
        "--csv-dir",
        csvs.to_str().unwrap(),
        "--effort",
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("case2-ctc") && stdout.contains("pack"),
        "{stdout}"
    );
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert_eq!(v["labels"].as_array().unwrap().len(), 3);
    assert!(
        v["runs"][2]["config"]["plant"]["payload_kg"]
            .as_f64()
            .unwrap()
            == 20.0
    );
    assert!(
        v["runs"][0]["metrics"]["effort"]["chattering_total_nm_per_s"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    // the compared CSV equals the single run's, plus the effort columns
    let single = dir.path().join("single.csv");
    let out = gaitlab(&[
        "run",
        "--preset",
        "case2-smc",
        "--steps",
        "2",
        "--csv",
        single.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let single = std::fs::read_to_string(&single).unwrap();
    let compared = std::fs::read_to_string(csvs.join("case2-smc.csv")).unwrap();
    for (a, b) in single.lines().zip(compared.lines()) {
        assert!(b.starts_with(a), "compare row differs:\n{a}\n{b}");
        assert_eq!(b.split(',').count(), a.split(',').count() + 15);
    }
    assert_eq!(single.lines().count(), compared.lines().count());
    // fewer than two configurations is refused
    let out = gaitlab(&["compare", "--preset", "case1"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("at least two"));
}

/// A preset whose gait does not repeat runs, with a warning on stderr that names the
/// jump, the joint and the key and value that remove it; the built-in presets warn not.
#[test]
fn a_gait_that_does_not_repeat_is_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("long.toml");
    std::fs::write(&path, "[gait]\nstep_length_m = 0.8\n").unwrap();
    let out = gaitlab(&["run", "--config", path.to_str().unwrap()]);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning: run: the gait does not repeat")
            && err.contains("q0 (ankle) jumps by +24.2")
            && err.contains("set gait.hip_half_travel_m = 0.2"),
        "{err}"
    );
    for preset in ["case1", "case2-smc"] {
        let out = gaitlab(&["run", "--preset", preset]);
        assert!(
            out.status.success() && out.stderr.is_empty(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let out = gaitlab(&[
        "compare",
        "--preset",
        "case1",
        "--config",
        path.to_str().unwrap(),
    ]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("does not repeat"));
}
