//! The adaptive law through the command line, as a user runs it: a preset file with
//! `kind = "adaptive"` and a pack, its CSV's estimate columns and its summary's
//! `adaptive` section, checked against Table II computed here by hand.
mod common;
use common::gaitlab;

use serde_json::Value;

const PACK: &str =
    "[controller]\nkind = \"adaptive\"\n\n[plant]\npayload_kg = 20.0\npayload_height_m = 0.3\n";

/// Table II: (m, d from the lower end, I about the COM) of shank, thigh, torso.
const SHANK: (f64, f64, f64) = (3.02, 0.19, 0.28);
const THIGH: (f64, f64, f64) = (6.50, 0.26, 1.17);
const TORSO: (f64, f64, f64) = (44.07, 0.38, 16.53);

#[test]
fn an_adaptive_run_writes_its_estimates_and_what_it_learnt() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("pack.toml");
    std::fs::write(&config, PACK).unwrap();
    let (csv, summary) = (dir.path().join("run.csv"), dir.path().join("s.json"));
    let out = gaitlab(&[
        "run",
        "--config",
        config.to_str().unwrap(),
        "--steps",
        "4",
        "--csv",
        csv.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    // fifteen columns after the others, θ order, three per link
    assert_eq!(header.len(), 2 + 7 * 5 + 5 + 15);
    assert_eq!(header[at("stance_x") + 1], "phat_stance_shank_mass");
    assert_eq!(header.last().copied(), Some("phat_swing_shank_inertia"));
    // the initial estimate is Table II: m, m·d, I + m·d² about each link's lower end
    let links = [SHANK, THIGH, TORSO, THIGH, SHANK];
    let names = [
        "stance_shank",
        "stance_thigh",
        "torso",
        "swing_thigh",
        "swing_shank",
    ];
    for (name, (m, d, i)) in names.iter().zip(links) {
        for (q, v) in [
            ("mass", m),
            ("first_moment", m * d),
            ("inertia", i + m * d * d),
        ] {
            let got = first[at(&format!("phat_{name}_{q}"))];
            assert!((got - v).abs() < 1e-12, "{name} {q}: {got} vs {v}");
        }
    }
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    let mu = s["adaptive"]["first_moments"].as_array().unwrap();
    assert_eq!(mu.len(), 5);
    // μ₁ = m₁d₁ + (m₂ + m₃ + m₄ + m₅ + pack) L₁, μ₂ = m₂d₂ + (m₃ + m₄ + m₅ + pack) L₂,
    // μ₃ = m₃d₃ + pack · 0.3
    let carried = THIGH.0 + TORSO.0 + THIGH.0 + SHANK.0;
    let truth = [
        SHANK.0 * SHANK.1 + (carried + 20.0) * 0.37,
        THIGH.0 * THIGH.1 + (carried - THIGH.0 + 20.0) * 0.52,
        TORSO.0 * TORSO.1 + 20.0 * 0.3,
    ];
    let initial = [
        SHANK.0 * SHANK.1 + carried * 0.37,
        THIGH.0 * THIGH.1 + (carried - THIGH.0) * 0.52,
        TORSO.0 * TORSO.1,
    ];
    for j in 0..3 {
        let e = &mu[j];
        assert_eq!(e.as_object().unwrap().len(), 3, "{e}");
        let (i, f, t) = (
            e["initial"].as_f64().unwrap(),
            e["final"].as_f64().unwrap(),
            e["true"].as_f64().unwrap(),
        );
        assert!(
            (t - truth[j]).abs() < 1e-9,
            "μ{} true {t} vs {}",
            j + 1,
            truth[j]
        );
        assert!((i - initial[j]).abs() < 1e-9, "μ{} initial {i}", j + 1);
        assert!(
            (f - t).abs() < 0.2 * (i - t).abs(),
            "μ{}: {i} -> {f}, true {t}",
            j + 1
        );
    }
    assert_eq!(s["adaptive"]["parameters"].as_array().unwrap().len(), 15);
    assert_eq!(s["adaptive"]["parameters"][0]["name"], "stance_shank_mass");
    assert_eq!(s["adaptive"]["parameters"][0]["unit"], "kg");
}

/// The other laws' files stay as they were: no estimate column, no adaptive section.
#[test]
fn other_laws_write_no_estimates() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, summary) = (dir.path().join("run.csv"), dir.path().join("s.json"));
    let out = gaitlab(&[
        "run",
        "--preset",
        "case1",
        "--csv",
        csv.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(!text.lines().next().unwrap().contains("phat_"));
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert!(s.get("adaptive").is_none());
}

/// A bad adaptive gain in a preset file is refused naming its key and its line, exit
/// code 1 (an invalid value in a file, as for every key).
#[test]
fn a_bad_adaptive_gain_is_refused_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    for (line, key) in [
        (
            "damping = [60.0, 60.0, 0.0, 60.0, 60.0]",
            "controller.damping[2]",
        ),
        ("adaptation_gain = -1.0", "controller.adaptation_gain[0]"),
        ("estimate_max_ratio = 0.5", "controller.estimate_max_ratio"),
    ] {
        let config = dir.path().join("bad.toml");
        std::fs::write(
            &config,
            format!("[controller]\nkind = \"adaptive\"\n{line}\n"),
        )
        .unwrap();
        let out = gaitlab(&["run", "--config", config.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(1), "{line}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(key) && err.contains("line 3"), "{line}: {err}");
    }
}
