//! `gaitlab reproduce`: every promised file, tables equal to the summaries, real
//! figures, the paper's claim asserted from the computed numbers, reproducible output.
#![cfg(feature = "gui")]

mod common;

use std::path::Path;

use serde_json::Value;

use gaitlab::report::{self, CASES, CTC_RGB, DESIRED_RGB, JOINT_RGB, SMC_RGB, STEP_COUNTS};
use gaitlab::sim::{JOINT_NAMES, N};

/// Whether a wgpu adapter draws the stick diagrams; if not, says on the terminal that
/// `test` is skipped.
fn gpu_available(test: &str) -> bool {
    match gaitlab::render::headless::Headless::new() {
        Ok(_) => true,
        Err(e) => {
            common::skip(
                &format!("report::{test}"),
                common::Need::Gpu,
                &format!("no wgpu adapter for the stick diagrams ({e:#})"),
                &format!("for Mesa's software GPU: {}", common::DEBIAN_GPU),
            );
            false
        }
    }
}

fn pixels_of(img: &image::RgbaImage, c: [u8; 3], tol: i32) -> usize {
    img.pixels()
        .filter(|p| (0..3).all(|k| (p[k] as i32 - c[k] as i32).abs() <= tol))
        .count()
}

fn png(dir: &Path, name: &str) -> image::RgbaImage {
    image::open(dir.join("figures").join(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .to_rgba8()
}

#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
fn reproduce_writes_a_consistent_reproducible_report() {
    if !gpu_available("reproduce_writes_a_consistent_reproducible_report") {
        return;
    }
    let a = tempfile::tempdir().unwrap();
    let r = report::reproduce(a.path(), &|_, _| {}).unwrap();

    // every promised file exists and is not empty
    let mut expected = vec!["report.md".to_string(), "report.html".to_string()];
    for case in CASES {
        for steps in STEP_COUNTS {
            expected.push(format!("csv/{}-{steps}step.csv", case.id));
            expected.push(format!("csv/{}-{steps}step.summary.json", case.id));
            expected.push(format!("figures/stick-{}-{steps}step.png", case.id));
        }
    }
    for i in 0..N {
        expected.push(format!("figures/fig{:02}-tracking-q{i}-case1.png", 8 + i));
    }
    for f in [
        "fig13-torque-error-case1.png",
        "fig14-disturbance-case2.png",
        "fig16-errors-case2-ctc.png",
        "fig18-errors-case2-smc.png",
        "errors-case2-smc-sign.png",
        "compare-ctc-smc-errors-1step.png",
        "compare-ctc-smc-errors-4step.png",
        "feasibility-cop-against-the-sole.png",
    ] {
        expected.push(format!("figures/{f}"));
    }
    let listed: Vec<String> = r.files.iter().map(|p| p.display().to_string()).collect();
    for f in &expected {
        assert!(listed.contains(f), "{f} not listed");
        let len = std::fs::metadata(a.path().join(f))
            .map(|m| m.len())
            .unwrap_or(0);
        assert!(len > 100, "{f} is missing or empty");
    }
    assert_eq!(listed.len(), expected.len());

    // the report's tables hold the summaries' numbers, formatted from the JSON on disk
    let md = std::fs::read_to_string(a.path().join("report.md")).unwrap();
    for case in CASES {
        for steps in STEP_COUNTS {
            let path = a
                .path()
                .join(format!("csv/{}-{steps}step.summary.json", case.id));
            let s: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
            let m = &s["metrics"];
            for i in 0..N {
                let d = |k: &str| format!("{:.4}", m[k][i].as_f64().unwrap().to_degrees());
                let row = format!(
                    "| q{i} {} | {} | {} | {:.2} | {} |",
                    JOINT_NAMES[i],
                    d("max_abs_error_rad"),
                    d("rms_error_rad"),
                    m["max_abs_torque_nm"][i].as_f64().unwrap(),
                    d("final_error_rad"),
                );
                assert!(
                    md.contains(&row),
                    "{} {steps} step: row {row} missing",
                    case.id
                );
            }
        }
    }

    // the feasibility table holds each case's judgement of its samples
    for case in CASES {
        let config = gaitlab::sim::Config::preset(case.preset).unwrap();
        let out = gaitlab::sim::run(&config).unwrap();
        let mut f = gaitlab::sim::FeasibilitySummary::default();
        for s in &out.samples {
            f.add(&s.ground_reaction(), s.t_s, &config.feasibility);
        }
        let [lift, slip, tip, any] = f.fractions().map(|x| format!("{:.1}", x * 100.0));
        let row = format!(
            "| {} | {:.1} | {:.3} | {:.3} to {:.3} | {lift} | {slip} | {tip} | {any} |",
            case.title, f.min_grf_y_n.value, f.max_friction_ratio.value, f.cop_min_m, f.cop_max_m
        );
        assert!(
            md.contains(&row),
            "{}: feasibility row {row} missing",
            case.id
        );
    }
    assert!(md.contains("**The longest step that stands**") && md.contains("L_SL = 0.1644 m"));

    // the paper's claim, from the computed figures: SMC below CTC on every joint
    let read = |id: &str| -> Value {
        let p = a.path().join(format!("csv/{id}-1step.summary.json"));
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let (ctc, smc) = (read("case2-ctc"), read("case2-smc"));
    for i in 0..N {
        let c = ctc["metrics"]["rms_error_rad"][i].as_f64().unwrap();
        let s = smc["metrics"]["rms_error_rad"][i].as_f64().unwrap();
        assert!(s < c, "joint {i}: SMC {s} vs CTC {c}");
        assert_eq!(r.claim_rms.0[i], c);
        assert_eq!(r.claim_rms.1[i], s);
    }
    assert!(r.claim_holds);
    assert!(md.contains("the claim holds"));

    // real figures: size and the colour of every series
    let cmp = png(a.path(), "compare-ctc-smc-errors-1step.png");
    assert_eq!(cmp.dimensions(), (1400, 5 * 330 + 70));
    assert!(pixels_of(&cmp, CTC_RGB, 10) > 2000 && pixels_of(&cmp, SMC_RGB, 10) > 2000);
    for i in 0..N {
        let f = png(
            a.path(),
            &format!("fig{:02}-tracking-q{i}-case1.png", 8 + i),
        );
        assert_eq!(f.dimensions(), (1400, 590));
        assert!(pixels_of(&f, DESIRED_RGB, 10) > 1000, "q{i} desired curve");
        assert!(pixels_of(&f, JOINT_RGB[i], 10) > 300, "q{i} actual curve");
    }
    let f13 = png(a.path(), "fig13-torque-error-case1.png");
    for (i, c) in JOINT_RGB.iter().enumerate() {
        assert!(pixels_of(&f13, *c, 10) > 300, "Fig. 13: q{i} missing");
    }
    let f14 = png(a.path(), "fig14-disturbance-case2.png");
    for c in JOINT_RGB {
        assert!(pixels_of(&f14, c, 10) > 300);
    }
    // stick diagrams: the requested number of poses (every 0.1 s over one step)
    assert_eq!(r.stick_poses, 11);
    assert!(md.contains("one step, 11 postures"));
    let stick = png(a.path(), "stick-case1-1step.png");
    assert_eq!(stick.dimensions(), (1200, 700));

    // the HTML is self-contained
    let html = std::fs::read_to_string(a.path().join("report.html")).unwrap();
    assert!(!html.contains("src=\"figures/"));
    assert_eq!(
        html.matches("data:image/png;base64,").count(),
        md.matches("](figures/").count()
    );
    assert!(html.contains("Where gaitlab departs from the printed paper"));

    // running twice gives identical CSVs and tables
    let b = tempfile::tempdir().unwrap();
    report::reproduce(b.path(), &|_, _| {}).unwrap();
    for f in expected
        .iter()
        .filter(|f| f.ends_with(".csv") || f.ends_with(".md") || f.ends_with(".json"))
    {
        assert_eq!(
            std::fs::read(a.path().join(f)).unwrap(),
            std::fs::read(b.path().join(f)).unwrap(),
            "{f} differs between runs"
        );
    }
}

/// Every departure listed for the report appears in the guide's section too.
#[test]
fn guide_lists_every_departure() {
    let guide = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/src/how-it-works.md"
    ))
    .unwrap();
    let section = guide
        .split("## Where we depart from the printed paper")
        .nth(1)
        .unwrap();
    for d in gaitlab::sim::departures::DEPARTURES {
        assert!(
            section.contains(&format!("**{}**", d.equation)),
            "guide lacks {}",
            d.equation
        );
    }
}
