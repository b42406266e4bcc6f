//! `gaitlab sweep`, run as a user would: its cells are single runs, its shards merge
//! into the unsharded file byte for byte, bad input is refused, failures are cells.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

mod common;
use common::gaitlab;

use std::path::Path;
use std::process::Output;

use gaitlab::sim::Config;
use serde_json::Value;

fn ok(out: &Output) -> String {
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The CSV as (header, rows of fields).
fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The metric columns as the user guide defines them (docs/src/headless.md), from `run --summary`'s JSON.
fn metrics_of_summary(s: &Value) -> Vec<(String, f64)> {
    let m = &s["metrics"];
    let e = &m["effort"];
    let rms = f64s(&m["rms_error_rad"]);
    let mut out: Vec<(String, f64)> = rms
        .iter()
        .enumerate()
        .map(|(i, &v)| (format!("rms_e{i}"), v))
        .collect();
    out.push(("rms_e".into(), rms.iter().fold(0.0, |a, b| a + b)));
    out.push((
        "max_abs_e".into(),
        f64s(&m["max_abs_error_rad"])
            .into_iter()
            .fold(0.0, f64::max),
    ));
    out.push(("rms_tau".into(), e["rms_torque_total_nm"].as_f64().unwrap()));
    out.push((
        "chatter".into(),
        e["chattering_total_nm_per_s"].as_f64().unwrap(),
    ));
    out.push((
        "peak_power".into(),
        e["peak_power_total_w"].as_f64().unwrap(),
    ));
    let energy = e["energy_per_step_j"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(f64s)
        .fold(0.0, |a, b| a + b);
    out.push(("energy".into(), energy));
    out
}

#[test]
fn every_cell_equals_a_single_run_of_its_configuration() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("map.csv");
    let stdout = ok(&gaitlab(&[
        "sweep",
        "--preset",
        "case2-smc",
        "--steps",
        "1",
        "--x",
        "controller.k=10:30:3",
        "--y",
        "controller.lambda[2]=5:15:2",
        "--csv",
        s(&csv),
    ]));
    let last = stdout.lines().last().unwrap();
    assert!(
        last.contains("6 cells") && last.contains("s wall"),
        "{stdout}"
    );
    let (header, rows) = read_csv(&csv);
    assert_eq!(
        header[..3],
        ["cell", "controller.k", "controller.lambda[2]"]
    );
    assert_eq!(header.last().unwrap(), "status");
    assert_eq!(rows.len(), 6);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len());
        assert_eq!(row[0], i.to_string(), "cells in order");
        // y outer, x inner
        assert_eq!(row[1], ["10", "20", "30"][i % 3]);
        assert_eq!(row[2], ["5", "15"][i / 3]);
        assert_eq!(row.last().unwrap(), "ok");
        // the cell's configuration, made here without the sweep's key machinery
        let mut config = Config::preset("case2-smc").unwrap();
        config.simulation.steps = 1;
        config.controller.k = [row[1].parse().unwrap(); 5];
        config.controller.lambda[2] = row[2].parse().unwrap();
        let toml = dir.path().join(format!("cell{i}.toml"));
        std::fs::write(&toml, config.to_toml_string()).unwrap();
        let summary = dir.path().join(format!("cell{i}.json"));
        ok(&gaitlab(&[
            "run",
            "--config",
            s(&toml),
            "--summary",
            s(&summary),
        ]));
        let json: Value =
            serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
        for (name, value) in metrics_of_summary(&json) {
            let col = header.iter().position(|h| *h == name).unwrap();
            assert_eq!(row[col], value.to_string(), "cell {i}, {name}");
        }
    }
}

fn sweep_args<'a>(csv: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec![
        "sweep",
        "--preset",
        "case2-smc",
        "--x",
        "controller.k=10:30:4",
        "--y",
        "disturbance.amplitude_nm=0:20:2",
        "--csv",
        csv,
    ];
    a.extend_from_slice(extra);
    a
}

#[test]
fn three_shards_merge_into_the_unsharded_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole.csv");
    ok(&gaitlab(&sweep_args(s(&whole), &[])));
    let parts: Vec<_> = (1..=3)
        .map(|k| dir.path().join(format!("part-{k}.csv")))
        .collect();
    for (k, p) in parts.iter().enumerate() {
        let shard = format!("{}/3", k + 1);
        ok(&gaitlab(&sweep_args(s(p), &["--shard", &shard])));
        let text = std::fs::read_to_string(p).unwrap();
        assert!(text.starts_with(&format!("# gaitlab sweep part {shard}; cells 8;")));
    }
    let merged = dir.path().join("merged.csv");
    // in any order
    ok(&gaitlab(&[
        "sweep",
        "merge",
        s(&parts[2]),
        s(&parts[0]),
        s(&parts[1]),
        "--csv",
        s(&merged),
    ]));
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&whole).unwrap()
    );

    // a missing part, a part twice, a part of another sweep, a plain CSV: refused
    let refused = |args: &[&str], needle: &str| {
        let out = gaitlab(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    };
    let out = s(&merged);
    let (p1, p2, p3) = (s(&parts[0]), s(&parts[1]), s(&parts[2]));
    refused(
        &["sweep", "merge", p1, p2, "--csv", out],
        "missing part(s): 3/3",
    );
    refused(&["sweep", "merge", p1, p2, p2, p3, "--csv", out], "twice");
    refused(
        &["sweep", "merge", p1, s(&whole), "--csv", out],
        "not a part",
    );
    let other = dir.path().join("other.csv");
    let mut args = sweep_args(s(&other), &["--shard", "3/3"]);
    args[4] = "controller.k=10:31:4";
    ok(&gaitlab(&args));
    refused(
        &["sweep", "merge", p1, p2, s(&other), "--csv", out],
        "another sweep",
    );
    // the refusals left the merged file as it was
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&whole).unwrap()
    );
}

#[test]
fn bad_keys_ranges_and_shards_exit_2_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("map.csv");
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--x", "controller.lamda=1:2:3"],
            &["--x", "controller.lamda", "controller.lambda"],
        ),
        (&["--x", "controller.k[5]=1:2:3"], &["--x", "[4]"]),
        (
            &["--x", "disturbance.enabled=0:1:2"],
            &["--x", "not a numeric"],
        ),
        (&["--x", "controller.kind=0:1:2"], &["--x", "not a numeric"]),
        (&["--x", "controller.k=1:2"], &["--x", "KEY=FROM:TO:N"]),
        (&["--x", "controller.k=1:2:0"], &["--x", "1 to 1000"]),
        (&["--x", "controller.k=1:x:3"], &["--x", "TO"]),
        (&["--x", "controller.k1:2:3"], &["--x", "KEY=FROM:TO:N"]),
        (
            &[
                "--x",
                "controller.k=1:2:3",
                "--y",
                "controller.phi=1:2:1001",
            ],
            &["--y", "1 to 1000"],
        ),
        (
            &["--x", "controller.k=1:2:3", "--y", "controller.k=1:2:3"],
            &["--y", "already"],
        ),
        (
            &["--x", "controller.k=1:2:3", "--y", "gait.nope=1:2:3"],
            &["--y", "gait.nope", "gait."],
        ),
        (&["--x", "simulation.steps=1:2:3"], &["--x", "whole number"]),
        (&["--x", "controller.k=-5:20:3"], &["--x", "controller.k"]),
        (
            &["--x", "controller.k=1:2:3", "--shard", "0/3"],
            &["--shard"],
        ),
        (
            &["--x", "controller.k=1:2:3", "--shard", "4/3"],
            &["--shard"],
        ),
        (&["--x", "controller.k=1:2:3", "--shard", "2"], &["--shard"]),
        (
            &["--x", "controller.k=1:2:3", "--shard", "1/4"],
            &["--shard", "3 cells"],
        ),
        (
            &["--x", "controller.k=1:2:3", "--metric", "speed"],
            &["--metric", "rms_e"],
        ),
        (&["--x", "controller.k=1:2:3", "--steps", "0"], &["--steps"]),
    ];
    for (extra, needles) in cases {
        let mut args = vec!["sweep", "--preset", "case2-smc", "--csv", s(&csv)];
        args.extend_from_slice(extra);
        let out = gaitlab(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        for n in *needles {
            assert!(err.contains(n), "{extra:?}: '{n}' not in: {err}");
        }
        assert!(!csv.exists(), "{extra:?} wrote a CSV");
    }
    // --x and --csv are required
    let out = gaitlab(&["sweep", "--preset", "case2-smc", "--csv", s(&csv)]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--x"));
    let out = gaitlab(&[
        "sweep",
        "--preset",
        "case2-smc",
        "--x",
        "controller.k=1:2:3",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--csv"));
}

#[test]
fn a_failing_cell_is_a_status_and_the_sweep_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("map.csv");
    ok(&gaitlab(&[
        "sweep",
        "--preset",
        "case2-smc",
        "--x",
        "controller.k=20:100000:2",
        "--y",
        "simulation.dt_s=0.001:0.01:2",
        "--csv",
        s(&csv),
    ]));
    let (header, rows) = read_csv(&csv);
    assert_eq!(rows.len(), 4);
    let status: Vec<&str> = rows.iter().map(|r| r.last().unwrap().as_str()).collect();
    assert_eq!(status, ["ok", "diverged", "ok", "diverged"]);
    // the failed cells still have the metrics of the run up to the failure
    let col = header.iter().position(|h| h == "rms_e").unwrap();
    assert!(rows[1][col].parse::<f64>().is_ok());
}

#[cfg(unix)]
#[test]
fn ctrl_c_writes_the_finished_cells_in_order() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("map.csv");
    let out = common::gaitlab_interrupted(
        &[
            "sweep",
            "--preset",
            "case2-smc",
            "--steps",
            "20",
            "--x",
            "controller.k=10:30:1000",
            "--csv",
            s(&csv),
        ],
        dir.path(),
        std::time::Duration::from_millis(1500),
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("# interrupted"));
    assert!(lines.next().unwrap().starts_with("cell,controller.k,"));
    let cells: Vec<usize> = lines
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(cells.len() < 1000, "{} cells", cells.len());
    assert!(cells.windows(2).all(|w| w[0] < w[1]), "in cell order");
}

#[cfg(feature = "gui")]
#[test]
fn the_png_has_the_requested_size_in_2d_and_1d() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("map.csv");
    let png = dir.path().join("map.png");
    ok(&gaitlab(&[
        "sweep",
        "--preset",
        "case2-smc",
        "--x",
        "controller.k=20:100000:3",
        "--y",
        "simulation.dt_s=0.001:0.01:2",
        "--metric",
        "chatter",
        "--csv",
        s(&csv),
        "--png",
        s(&png),
        "--width",
        "640",
        "--height",
        "480",
    ]));
    let img = image::open(&png).unwrap();
    assert_eq!((img.width(), img.height()), (640, 480));
    let line = dir.path().join("line.png");
    ok(&gaitlab(&[
        "sweep",
        "--preset",
        "case2-smc",
        "--x",
        "controller.k=10:30:5",
        "--csv",
        s(&csv),
        "--png",
        s(&line),
        "--width",
        "800",
        "--height",
        "500",
    ]));
    let img = image::open(&line).unwrap();
    assert_eq!((img.width(), img.height()), (800, 500));
}

#[cfg(not(feature = "gui"))]
#[test]
fn png_is_refused_without_the_gui_feature() {
    let dir = tempfile::tempdir().unwrap();
    let out = gaitlab(&[
        "sweep",
        "--preset",
        "case2-smc",
        "--x",
        "controller.k=10:30:3",
        "--csv",
        s(&dir.path().join("a.csv")),
        "--png",
        s(&dir.path().join("a.png")),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--png"));
}

/// A gain the run's law does not read is swept as asked, with a warning that names
/// the law and the gains it reads, and its map is flat: every cell the same run. A
/// gain the law reads gives no warning.
#[test]
fn a_gain_the_law_ignores_is_warned_of_and_its_map_is_flat() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("flat.csv");
    let sweep = |x: &str| {
        gaitlab(&[
            "sweep",
            "--preset",
            "case1",
            "--steps",
            "1",
            "--x",
            x,
            "--csv",
            s(&csv),
        ])
    };
    let out = sweep("controller.k=10:30:3");
    ok(&out);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(
            "warning: --x: CTC does not read controller.k: every value gives the same motion and torques \
             (it reads controller.kp, controller.kd)"
        ),
        "{stderr}"
    );
    let (header, rows) = read_csv(&csv);
    assert_eq!(rows.len(), 3);
    let col = header.iter().position(|h| h == "rms_tau").unwrap();
    assert!(rows.iter().all(|r| r[col] == rows[0][col]), "{rows:?}");
    let out = sweep("controller.kp=50:200:3");
    ok(&out);
    assert!(!String::from_utf8_lossy(&out.stderr).contains("warning"));
    let (_, rows) = read_csv(&csv);
    assert_ne!(rows[0][col], rows[2][col], "K_p changes CTC's torques");
}
