//! `run --feasibility` (the ground reaction) and `feasible-step`.

use super::*;

/// `run --feasibility`: the CSV's four columns equal the samples' ground reaction, and
/// the summary's fractions are those the columns give against the preset's foot.
#[test]
fn run_feasibility_adds_the_ground_reaction_and_judges_it() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("long-sole.toml");
    let base = gaitlab::sim::config::preset_source("case1").unwrap();
    std::fs::write(
        &config,
        format!("{base}\n[feasibility]\nfriction_coefficient = 0.5\nheel_m = 0.2\ntoe_m = 0.3\n"),
    )
    .unwrap();
    let (csv, summary) = (dir.path().join("f.csv"), dir.path().join("f.json"));
    let out = gaitlab(&[
        "run",
        "--config",
        config.to_str().unwrap(),
        "--feasibility",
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
    assert!(stdout.contains("feasibility (mu = 0.5"), "{stdout}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header[header.len() - 4..],
        ["grf_x", "grf_y", "friction_ratio", "cop_x"]
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 1001);
    let n = header.len();
    let (mut lift, mut slip, mut tip) = (0, 0, 0);
    for r in &rows {
        let (fx, fy, ratio, cop) = (r[n - 4], r[n - 3], r[n - 2], r[n - 1]);
        assert!(fy > 0.0 && (ratio - fx.abs() / fy).abs() < 1e-12, "{r:?}");
        lift += usize::from(fy <= 0.0);
        slip += usize::from(fy > 0.0 && fx.abs() > 0.5 * fy);
        tip += usize::from(fy > 0.0 && !(-0.2..=0.3).contains(&cop));
    }
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    let f = &s["feasibility"];
    assert_eq!(f["samples"], 1001);
    assert_eq!(f["lift_samples"], lift);
    assert_eq!(f["slip_samples"], slip);
    assert_eq!(f["tip_samples"], tip);
    assert!(
        tip > 0 && tip < 1001,
        "the paper's gait tips part of the time: {tip}"
    );
    assert_eq!(f["tip_fraction"].as_f64().unwrap(), tip as f64 / 1001.0);
    assert_eq!(f["params"]["toe_m"], 0.3);
    // without the flag: neither the columns nor the section
    let plain = dir.path().join("p.json");
    let out = gaitlab(&[
        "run",
        "--preset",
        "case1",
        "--summary",
        plain.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&plain).unwrap()).unwrap();
    assert!(s.get("feasibility").is_none());
}

/// `feasible-step` finds a step, writes its configuration, and `run --feasibility` on
/// that file finds no sample that needs glue; a range with none exits 1.
#[test]
fn feasible_step_writes_a_gait_that_stands() {
    let dir = tempfile::tempdir().unwrap();
    let out_toml = dir.path().join("stands.toml");
    let out = gaitlab(&[
        "feasible-step",
        "--preset",
        "case1",
        "--from",
        "0.1",
        "--to",
        "0.3",
        "--grid",
        "0.05",
        "--resolution",
        "0.005",
        "--out",
        out_toml.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout} {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("longest feasible step: L_SL = 0.1"),
        "{stdout}"
    );
    let summary = dir.path().join("s.json");
    let out = gaitlab(&[
        "run",
        "--config",
        out_toml.to_str().unwrap(),
        "--feasibility",
        "--summary",
        summary.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert_eq!(s["feasibility"]["infeasible_samples"], 0);
    assert_eq!(s["feasibility"]["samples"], 2001);
    let out = gaitlab(&[
        "feasible-step",
        "--preset",
        "case1",
        "--from",
        "0.5",
        "--to",
        "0.6",
        "--grid",
        "0.05",
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let out = gaitlab(&["feasible-step", "--preset", "case1", "--steps", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--steps"));
}
