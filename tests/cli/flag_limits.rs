//! Every flag's limit: a value outside it is refused with the flag and its range (exit 2).

use super::*;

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
fn window_size_is_refused_outside_800x500_to_7680x4320() {
    let range = ["WIDTHxHEIGHT", "800x500 to 7680x4320"];
    for s in [
        "799x600",
        "1280x499",
        "8000x800",
        "1280x5000",
        "1280",
        "axb",
        "1280x800x3",
    ] {
        refused(&["app", "--window-size", s], "--window-size", &range);
    }
    // a tool kept busy needs the frames it is measured over
    refused(&["app", "--bench-while", "gain-map"], "--bench-frames", &[]);
    refused(
        &["app", "--view", "sideways"],
        "--view",
        &["one-plot-per-joint"],
    );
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
