//! A measured gait through the command line, as a user runs it: `gait check` on the
//! shipped data, `gait import` into a preset that `run` walks (its summary's `gait`
//! section), `gait export` of the paper's gait read back by `gait import`, and bad
//! files refused with exit code 2 and nothing written.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]
mod common;
use common::gaitlab;

use std::path::Path;

use serde_json::Value;

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/assets/gaits/schwartz2008-free.csv"
);

fn text(out: &std::process::Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}

#[test]
fn check_reports_the_pinned_foot_models_limits() {
    let out = gaitlab(&["gait", "check", DATA, "--json"]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "warnings exit 1: {}",
        text(&out)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let switch = v["switch_height_m"].as_f64().unwrap();
    let step = v["step_length_m"].as_f64().unwrap();
    assert!(switch.abs() < 0.05 && step > 0.3, "{v}");
    assert!((v["step_period_s"].as_f64().unwrap() - 0.533).abs() < 1e-12);
    assert!(
        v["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().starts_with("penetration"))
    );
    // as text: the numbers and the warnings
    let out = gaitlab(&["gait", "check", DATA, "--cycle-s", "1.2"]);
    let t = text(&out);
    assert!(
        t.contains("cycle 1.2 s (one model step T_c = 0.6 s)"),
        "{t}"
    );
    assert!(
        t.contains("swing ankle:") && t.contains("warning: penetration"),
        "{t}"
    );
}

#[test]
fn an_imported_gait_is_a_preset_that_runs() {
    let dir = tempfile::tempdir().unwrap();
    let preset = dir.path().join("person.toml");
    let out = gaitlab(&[
        "gait",
        "import",
        DATA,
        "--base",
        "case2-smc",
        "--out",
        p(&preset),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    let toml = std::fs::read_to_string(&preset).unwrap();
    assert!(
        toml.contains("source = \"table\"") && toml.contains("[gait.table]"),
        "{toml}"
    );
    assert!(
        toml.contains("kind = \"smc-boundary-layer\""),
        "the base's controller is kept"
    );
    let summary = dir.path().join("s.json");
    let out = gaitlab(&[
        "run",
        "--config",
        p(&preset),
        "--steps",
        "3",
        "--summary",
        p(&summary),
    ]);
    assert!(out.status.success(), "{}", text(&out));
    assert!(text(&out).contains("measured gait, with the stance ankle pinned"));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert!(v["completed"].as_bool().unwrap());
    assert!(v["gait"]["switch_height_m"].is_number(), "{}", v["gait"]);
    let rms: f64 = v["metrics"]["rms_error_rad"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e.as_f64().unwrap())
        .sum();
    assert!(rms.to_degrees() < 5.0, "Σ RMS e {}°", rms.to_degrees());
    // a paper-gait run has no gait section
    let paper = dir.path().join("paper.json");
    let out = gaitlab(&[
        "run",
        "--preset",
        "case1",
        "--steps",
        "1",
        "--summary",
        p(&paper),
    ]);
    assert!(out.status.success());
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&paper).unwrap()).unwrap();
    assert!(v.get("gait").is_none());
}

#[test]
fn the_papers_gait_exported_reads_back() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("paper.csv");
    let out = gaitlab(&["gait", "export", "--preset", "case1", "--csv", p(&csv)]);
    assert!(out.status.success(), "{}", text(&out));
    let body = std::fs::read_to_string(&csv).unwrap();
    assert!(body.starts_with("# cycle_s = 2\n"), "{body}");
    assert!(body.contains("cycle_pct,hip_flexion_deg,knee_flexion_deg\n"));
    // the paper's gait lands on the ground at the switch: no warning but the foot's
    let out = gaitlab(&["gait", "check", p(&csv), "--json"]);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["switch_height_m"].as_f64().unwrap().abs() < 1e-3, "{v}");
    assert!((v["step_length_m"].as_f64().unwrap() - 1.136045 / 2.0).abs() < 1e-3);
}

#[test]
fn bad_files_exit_2_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    let out_path = dir.path().join("never.toml");
    let mut rows = String::from("# cycle_s = 1.1\ncycle_pct,hip_flexion_deg,knee_flexion_deg\n");
    for i in 0..25 {
        rows.push_str(&format!(
            "{},{},{}\n",
            4 * i,
            10,
            if i == 6 { "x".to_string() } else { "20".into() }
        ));
    }
    std::fs::write(&bad, &rows).unwrap();
    for args in [
        vec!["gait", "import", p(&bad), "--out", p(&out_path)],
        vec!["gait", "check", p(&bad)],
    ] {
        let out = gaitlab(&args);
        assert_eq!(out.status.code(), Some(2), "{}", text(&out));
        assert!(
            text(&out).contains("line 9, column knee_flexion_deg: not a number ('x')"),
            "{}",
            text(&out)
        );
    }
    assert!(!out_path.exists());
    let out = gaitlab(&[
        "gait",
        "import",
        DATA,
        "--cycle-s",
        "11",
        "--out",
        p(&out_path),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out).contains("at most 10 s"), "{}", text(&out));
    let out = gaitlab(&["gait", "check", p(&dir.path().join("missing.csv"))]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!out_path.exists());
}
