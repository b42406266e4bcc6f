//! The headless command line, run as a user would.

use std::process::Command;

use serde_json::Value;

fn gaitlab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_gaitlab"))
        .args(args)
        .output()
        .expect("gaitlab runs")
}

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

/// The command fails with clap's usage-error code before doing any work, and stderr
/// names the flag and every part of the accepted range.
fn refused(args: &[&str], flag: &str, range: &[&str]) {
    let out = gaitlab(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(flag), "{args:?} does not name {flag}: {err}");
    for part in range {
        assert!(err.contains(part), "{args:?} does not say {part}: {err}");
    }
    assert!(out.stdout.is_empty(), "{args:?} did work");
}

#[test]
fn steps_is_refused_outside_1_to_a_million() {
    let range = ["1 to 1000000"];
    refused(&["run", "--steps", "0"], "--steps", &range);
    refused(&["run", "--steps", "1000001"], "--steps", &range);
    refused(&["run", "--steps=-3"], "--steps", &range);
    for steps in ["0", "2000000"] {
        refused(
            &[
                "compare",
                "--preset",
                "case1",
                "--preset",
                "case2-ctc",
                "--steps",
                steps,
            ],
            "--steps",
            &range,
        );
    }
}

#[test]
fn dt_is_refused_outside_1e_6_to_0_1() {
    let range = ["1e-6 to 0.1"];
    for dt in ["1e-9", "0.2", "nan", "inf", "-0.001"] {
        refused(&["run", &format!("--dt={dt}")], "--dt", &range);
    }
}

#[cfg(feature = "gui")]
#[test]
fn render_time_is_refused_outside_0_to_an_hour() {
    let png = ["--png", "never-written.png"];
    for t in ["1e9", "nan", "inf", "3600.5"] {
        refused(
            &[&["render", "--time", t], &png[..]].concat(),
            "--time",
            &["0 to 3600"],
        );
    }
    refused(
        &[&["render", "--time=-1"], &png[..]].concat(),
        "--time",
        &["0 to 3600"],
    );
}

#[cfg(feature = "gui")]
#[test]
fn render_every_is_refused_outside_a_millisecond_to_a_minute() {
    for every in ["1e-9", "0", "61", "nan"] {
        refused(
            &[
                "render",
                "--stick-diagram",
                "--every",
                every,
                "--png",
                "x.png",
            ],
            "--every",
            &["0.001 to 60"],
        );
    }
}

#[cfg(feature = "gui")]
#[test]
fn a_stick_diagram_of_more_than_ten_thousand_postures_is_refused() {
    // every flag within its range, the product not: 100000 steps x 1 s / 0.001 s
    refused(
        &[
            "render",
            "--stick-diagram",
            "--steps",
            "100000",
            "--every",
            "0.001",
            "--png",
            "x.png",
        ],
        "--every",
        &["postures", "10000", "--steps"],
    );
}

#[cfg(feature = "gui")]
#[test]
fn render_steps_and_size_are_refused_outside_their_ranges() {
    refused(
        &["render", "--steps", "0", "--png", "x.png"],
        "--steps",
        &["1 to 1000000"],
    );
    for (flag, v) in [
        ("--width", "15"),
        ("--width", "8193"),
        ("--height", "0"),
        ("--height", "100000"),
    ] {
        refused(
            &["render", flag, v, "--png", "x.png"],
            flag,
            &["16 to 8192"],
        );
    }
}

#[cfg(feature = "gui")]
#[test]
fn bench_frames_is_refused_outside_1_to_10000() {
    let range = ["1 to 10000"];
    refused(&["app", "--bench-frames", "0"], "--bench-frames", &range);
    refused(
        &["app", "--bench-frames", "10001"],
        "--bench-frames",
        &range,
    );
    refused(&["--bench-frames", "0"], "--bench-frames", &range);
    refused(&["--bench-frames", "10001"], "--bench-frames", &range);
}

#[cfg(feature = "gui")]
#[test]
fn script_seconds_is_refused_outside_0_to_an_hour() {
    for s in ["0", "-1", "3601", "nan", "inf"] {
        refused(
            &["app", &format!("--script-seconds={s}")],
            "--script-seconds",
            &["> 0", "3600"],
        );
    }
}

#[cfg(feature = "gui")]
#[test]
fn app_compare_takes_controller_names_from_clap() {
    refused(
        &["app", "--compare", "ctc,smc"],
        "--compare",
        &["ctc", "smc-sign", "smc-boundary-layer"],
    );
}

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

/// `render --gif` refuses a clip that ends before it starts, too many frames, and a
/// bad frame rate, naming the flag (exit 2), before any work.
#[cfg(feature = "gui")]
#[test]
fn render_gif_refuses_bad_clips() {
    for (args, flag) in [
        (&["--from", "2", "--to", "1"][..], "--to"),
        (&["--from", "0", "--to", "3000", "--fps", "25"][..], "--gif"),
        (&["--fps", "0"][..], "--fps"),
        (&["--fps", "51"][..], "--fps"),
    ] {
        let mut all = vec!["render", "--preset", "case1", "--gif", "/tmp/never.gif"];
        all.extend_from_slice(args);
        let out = gaitlab(&all);
        assert_eq!(
            out.status.code(),
            Some(2),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(flag),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let out = gaitlab(&[
        "render",
        "--preset",
        "case1",
        "--gif",
        "/tmp/x.gif",
        "--png",
        "/tmp/x.png",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

/// The user guide's key reference is what `gaitlab preset --keys --markdown` prints
/// (regenerate it with that command when a key changes), and the plain list names
/// every key with its default.
#[test]
fn the_guides_key_reference_is_generated_from_the_code() {
    let out = gaitlab(&["preset", "--keys", "--markdown"]);
    assert!(out.status.success());
    let page = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/src/reference/keys.md"
    ))
    .unwrap();
    assert!(
        String::from_utf8_lossy(&out.stdout) == page,
        "docs/src/reference/keys.md is stale: gaitlab preset --keys --markdown > docs/src/reference/keys.md"
    );
    let plain = gaitlab(&["preset", "--keys"]);
    let text = String::from_utf8_lossy(&plain.stdout);
    assert!(
        text.contains("controller.kp = 100 (each of 5) [1/s²]"),
        "{text}"
    );
    assert!(
        text.contains("controller.adaptation_gain = 2 (each of 15)"),
        "{text}"
    );
    assert!(text.contains("gait.step_period_s = 1 [s]"), "{text}");
    // a name and --keys together are refused
    assert_eq!(
        gaitlab(&["preset", "case1", "--keys"]).status.code(),
        Some(2)
    );
}

/// Without a display the app says so in its own words, names the way out and the
/// commands that need no window, and exits 1, before any window is tried; with the
/// bare command (the app is the default) too.
#[cfg(feature = "gui")]
#[test]
fn the_app_without_a_display_says_what_to_do() {
    for args in [&["app"][..], &[][..], &["app", "--preset", "case2-smc"][..]] {
        let out = Command::new(env!("CARGO_BIN_EXE_gaitlab"))
            .args(args)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .env_remove("WAYLAND_SOCKET")
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("no display was found")
                && err.contains("xvfb-run")
                && err.contains("gaitlab run"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("WAYLAND_SOCKET nor"), "winit's words: {err}");
    }
}

/// The shell completions and the manual page are generated from the flags: every
/// command is in them.
#[test]
fn completions_and_the_manual_page_name_every_command() {
    let bash = gaitlab(&["completions", "bash"]);
    assert!(bash.status.success());
    let bash = String::from_utf8_lossy(&bash.stdout);
    assert!(bash.contains("_gaitlab()"), "{bash}");
    for command in [
        "run",
        "compare",
        "sweep",
        "tune",
        "preset",
        "lessons",
        "completions",
    ] {
        assert!(bash.contains(command), "bash completion lacks {command}");
    }
    let fish = gaitlab(&["completions", "fish"]);
    assert!(String::from_utf8_lossy(&fish.stdout).contains("complete -c gaitlab"));
    assert_eq!(gaitlab(&["completions", "tcsh"]).status.code(), Some(2));
    let man = gaitlab(&["man"]);
    assert!(man.status.success());
    let man = String::from_utf8_lossy(&man.stdout);
    assert!(
        man.starts_with(".ie") || man.contains(".TH gaitlab"),
        "{}",
        &man[..200.min(man.len())]
    );
    for command in ["run", "sweep", "tune", "feasible\\-step"] {
        assert!(man.contains(command), "the manual lacks {command}");
    }
}

/// Every command's --help says what it is for and gives an example.
#[test]
fn every_commands_help_has_an_example() {
    let mut commands = vec![
        "run",
        "model",
        "compare",
        "feasible-step",
        "sweep",
        "tune",
        "lessons",
        "preset",
        "completions",
        "man",
    ];
    if cfg!(feature = "gui") {
        commands.extend(["app", "render", "reproduce"]);
    }
    for c in commands {
        let out = gaitlab(&[c, "--help"]);
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{c}");
        assert!(
            text.contains("Example"),
            "{c} --help has no example:\n{text}"
        );
        assert!(
            text.contains(&format!("gaitlab {c}")),
            "{c}'s example does not run it"
        );
    }
}
