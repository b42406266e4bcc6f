//! `gaitlab tune`, run as a user would: it beats the paper's gains on its objective,
//! its preset reproduces the printed best exactly through `gaitlab run --config`, the
//! same seed gives the same bytes on one thread or two, infeasible runs are never the
//! best, bad input exits 2, and Ctrl+C writes the best so far.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

mod common;
use common::{gaitlab, gaitlab_env};

use std::path::Path;
use std::process::Output;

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

/// The number after `label` on the line that starts with it.
fn printed(stdout: &str, label: &str) -> String {
    let line = stdout
        .lines()
        .find(|l| l.starts_with(label))
        .unwrap_or_else(|| panic!("no '{label}' in:\n{stdout}"));
    line[label.len()..]
        .split_whitespace()
        .next()
        .unwrap()
        .to_string()
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// `run --summary`'s JSON of a configuration (a preset or a file), `--steps 1`.
fn summary(dir: &Path, source: &[&str], name: &str) -> Value {
    let path = dir.join(name);
    let mut args = vec!["run"];
    args.extend_from_slice(source);
    args.extend_from_slice(&["--summary", s(&path)]);
    ok(&gaitlab(&args));
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

/// rms_e · 1 + chatter · 1e-5, from the summary as the user guide defines the metrics,
/// summed in the objective's order from 0.
fn objective(summary: &Value) -> f64 {
    let m = &summary["metrics"];
    let rms_e = f64s(&m["rms_error_rad"]).iter().fold(0.0, |a, b| a + b);
    let chatter = m["effort"]["chattering_total_nm_per_s"].as_f64().unwrap();
    0.0 + 1.0 * rms_e + 1e-5 * chatter
}

const OBJECTIVE: &str = "rms_e=1,chatter=0.00001";

fn tune_args<'a>(out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec![
        "tune",
        "--preset",
        "case2-smc",
        "--steps",
        "1",
        "--params",
        "controller.k,controller.lambda",
        "--objective",
        OBJECTIVE,
        "--out",
        out,
    ];
    a.extend_from_slice(extra);
    a
}

/// The convergence CSV's rows as fields, below its header.
fn csv_rows(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn tuned_gains_beat_the_papers_and_the_preset_reproduces_the_best_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tuned.toml");
    let stdout = ok(&gaitlab(&tune_args(s(&out), &["--budget", "40"])));
    let best = printed(&stdout, "best objective: ");
    // the preset, through the code path of `gaitlab run --config`
    let tuned = summary(dir.path(), &["--config", s(&out)], "tuned.json");
    assert_eq!(tuned["completed"], Value::Bool(true));
    assert!(
        f64s(&tuned["metrics"]["effort"]["saturated_fraction"])
            .iter()
            .all(|&f| f == 0.0)
    );
    assert_eq!(objective(&tuned).to_string(), best, "{stdout}");
    let paper = summary(
        dir.path(),
        &["--preset", "case2-smc", "--steps", "1"],
        "paper.json",
    );
    let (tuned, paper) = (objective(&tuned), objective(&paper));
    assert!(tuned < paper, "tuned {tuned} vs the paper's {paper}");
    assert_eq!(
        printed(
            &stdout,
            &format!("base objective ({OBJECTIVE}, preset case2-smc): ")
        ),
        paper.to_string()
    );
    // the CSV beside --out: its last `best` is the printed best, and it never rises
    let (header, rows) = csv_rows(&dir.path().join("tuned.convergence.csv"));
    assert_eq!(
        header[..5],
        [
            "evaluation",
            "objective",
            "best",
            "controller.k",
            "controller.lambda"
        ]
    );
    assert_eq!(rows.len(), 40);
    assert_eq!(rows.last().unwrap()[2], best);
    let bests: Vec<f64> = rows.iter().map(|r| r[2].parse().unwrap()).collect();
    assert!(bests.windows(2).all(|w| w[1] <= w[0]));
    // evaluation 0 is the paper's gains
    assert_eq!(rows[0][3..5], ["20", "10"]);
    #[cfg(feature = "gui")]
    {
        let img = image::open(dir.path().join("tuned.convergence.png")).unwrap();
        assert_eq!((img.width(), img.height()), (1200, 900));
    }
}

#[test]
fn the_same_seed_gives_the_same_bytes_on_one_thread_or_two() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, threads: &str, seed: &str| {
        let out = dir.path().join(format!("{name}.toml"));
        let csv = dir.path().join(format!("{name}.csv"));
        ok(&gaitlab_env(
            &tune_args(
                s(&out),
                &["--seed", seed, "--budget", "16", "--csv", s(&csv)],
            ),
            &[("RAYON_NUM_THREADS", threads)],
        ));
        (std::fs::read(&out).unwrap(), std::fs::read(&csv).unwrap())
    };
    let one = run("one", "1", "7");
    let two = run("two", "2", "7");
    assert!(one == two, "one thread and two differ");
    let other = run("other", "2", "8");
    assert_ne!(one.1, other.1, "another seed searched the same points");
}

#[test]
fn infeasible_runs_are_never_the_best() {
    let dir = tempfile::tempdir().unwrap();
    // a torque limit on the ankle just above the paper's peak, and a k range that
    // reaches far past it; dt up to 0.01 s diverges at high k
    let config = dir.path().join("limited.toml");
    let mut text = String::from_utf8(gaitlab(&["preset", "case2-smc"]).stdout).unwrap();
    text.push_str("\n[actuators]\ntorque_limit_nm = [420.0, inf, inf, inf, inf]\n");
    std::fs::write(&config, text).unwrap();
    let out = dir.path().join("tuned.toml");
    let csv = dir.path().join("c.csv");
    let stdout = ok(&gaitlab(&[
        "tune",
        "--config",
        s(&config),
        "--steps",
        "1",
        "--params",
        "controller.k,simulation.dt_s",
        "--bounds",
        "controller.k=1:100000",
        "--bounds",
        "simulation.dt_s=0.001:0.01",
        "--budget",
        "40",
        "--out",
        s(&out),
        "--csv",
        s(&csv),
    ]));
    let (header, rows) = csv_rows(&csv);
    let status = header.iter().position(|h| h == "status").unwrap();
    let count = |w: &str| rows.iter().filter(|r| r[status] == w).count();
    assert!(count("ok") > 0, "{stdout}");
    assert!(
        count("torque-limit") + count("diverged") + count("saturated") > 0,
        "no infeasible run: {:?}",
        rows.iter().map(|r| &r[status]).collect::<Vec<_>>()
    );
    // infeasible rows have no objective; the best is the lowest ok one
    let best = printed(&stdout, "best objective: ");
    let mut lowest = f64::INFINITY;
    for r in &rows {
        if r[status] == "ok" {
            lowest = lowest.min(r[1].parse().unwrap());
        } else {
            assert_eq!(r[1], "", "{r:?}");
        }
    }
    assert_eq!(lowest.to_string(), best);
    let tuned = summary(dir.path(), &["--config", s(&out)], "t.json");
    assert_eq!(tuned["completed"], Value::Bool(true));
    assert!(
        f64s(&tuned["metrics"]["effort"]["saturated_fraction"])
            .iter()
            .all(|&f| f == 0.0)
    );
    let rms_e = f64s(&tuned["metrics"]["rms_error_rad"])
        .iter()
        .fold(0.0, |a, b| a + b);
    assert_eq!((0.0 + 1.0 * rms_e).to_string(), best);

    // nothing feasible at all: exit 2, the CSV written, no preset
    let none = dir.path().join("none.toml");
    let out = gaitlab(&[
        "tune",
        "--config",
        s(&config),
        "--steps",
        "1",
        "--params",
        "controller.k",
        "--bounds",
        "controller.k=50000:100000",
        "--budget",
        "4",
        "--out",
        s(&none),
        "--csv",
        s(&csv),
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("feasible"), "{err}");
    assert!(!none.exists());
}

#[test]
fn bad_input_exits_2_with_a_message_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t.toml");
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--params", "controller.lamda"],
            &["--params", "controller.lamda", "controller.lambda"],
        ),
        (&["--params", "controller.k[5]"], &["--params", "[4]"]),
        (
            &["--params", "controller.kind"],
            &["--params", "not a numeric"],
        ),
        (
            &["--params", "simulation.steps"],
            &["--params", "whole numbers"],
        ),
        (&["--params", "controller.k,controller.k"], &["twice"]),
        (
            &["--params", "controller.k", "--bounds", "controller.k=5:5"],
            &["--bounds", "below HI"],
        ),
        (
            &["--params", "controller.k", "--bounds", "controller.k=9:2"],
            &["--bounds", "below HI"],
        ),
        (
            &["--params", "controller.k", "--bounds", "controller.k=1"],
            &["--bounds", "KEY=LO:HI"],
        ),
        (
            &["--params", "controller.k", "--bounds", "controller.phi=1:2"],
            &["--bounds", "controller.phi", "not one of --params"],
        ),
        (
            &["--params", "controller.k", "--bounds", "controller.k=-5:20"],
            &["--bounds", "controller.k = -5", "not a valid configuration"],
        ),
        (
            &["--params", "plant.payload_kg"],
            &["--bounds", "base value is 0"],
        ),
        (
            &["--params", "controller.k", "--objective", "speed=1"],
            &["--objective", "unknown metric 'speed'", "rms_e"],
        ),
        (
            &["--params", "controller.k", "--objective", "rms_e=-1"],
            &["--objective", ">= 0"],
        ),
        (
            &["--params", "controller.k", "--objective", "rms_e=0"],
            &["--objective", "above 0"],
        ),
        (
            &["--params", "controller.k", "--budget", "0"],
            &["--budget", "1 to 100000"],
        ),
        (
            &["--params", "controller.k", "--budget", "100001"],
            &["--budget", "1 to 100000"],
        ),
        (&["--params", "controller.k", "--steps", "0"], &["--steps"]),
        (
            &["--params", "controller.k", "--csv", s(&out)],
            &["different files"],
        ),
    ];
    for (extra, needles) in cases {
        let mut args = vec!["tune", "--preset", "case2-smc", "--out", s(&out)];
        args.extend_from_slice(extra);
        let o = gaitlab(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        for n in *needles {
            assert!(err.contains(n), "{extra:?}: '{n}' not in: {err}");
        }
        assert!(!out.exists(), "{extra:?} wrote a preset");
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            0,
            "{extra:?}"
        );
    }
    // --params and --out are required
    let o = gaitlab(&["tune", "--preset", "case2-smc", "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--params"));
    let o = gaitlab(&["tune", "--preset", "case2-smc", "--params", "controller.k"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--out"));
}

#[cfg(unix)]
#[test]
fn ctrl_c_writes_the_best_so_far() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tuned.toml");
    let csv = dir.path().join("c.csv");
    let o = common::gaitlab_interrupted(
        &[
            "tune",
            "--preset",
            "case2-smc",
            "--steps",
            "5",
            "--params",
            "controller.k",
            "--budget",
            "4000",
            "--out",
            s(&out),
            "--csv",
            s(&csv),
        ],
        dir.path(),
        std::time::Duration::from_millis(2500),
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{err}");
    let stdout = String::from_utf8_lossy(&o.stdout);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("# interrupted"), "{text}");
    let (_, rows) = csv_rows(&csv);
    assert!(!rows.is_empty() && rows.len() < 4000, "{} rows", rows.len());
    // the preset holds the best of what finished
    let best = printed(&stdout, "best objective: ");
    let lowest = rows
        .iter()
        .filter(|r| r.last().unwrap() == "ok")
        .map(|r| r[1].parse::<f64>().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(lowest.to_string(), best);
    let tuned = summary(dir.path(), &["--config", s(&out)], "t.json");
    let rms_e = f64s(&tuned["metrics"]["rms_error_rad"])
        .iter()
        .fold(0.0, |a, b| a + b);
    assert_eq!((0.0 + 1.0 * rms_e).to_string(), best);
}

/// Tuning a gain the run's law does not read is warned of, naming the flag and the
/// gains the law reads.
#[test]
fn tuning_a_gain_the_law_ignores_is_warned_of() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t.toml");
    let run = gaitlab(&[
        "tune",
        "--preset",
        "case1",
        "--steps",
        "1",
        "--params",
        "controller.kp,controller.phi",
        "--budget",
        "4",
        "--out",
        s(&out),
    ]);
    ok(&run);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains("warning: --params: CTC does not read controller.phi:"),
        "{stderr}"
    );
    assert!(!stderr.contains("controller.kp:"), "K_p is read: {stderr}");
}
