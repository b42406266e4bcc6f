//! The lessons: every shipped lesson parses and sets up a configuration that
//! validates, a bad lesson is refused with a message that says what to change, and
//! what each lesson tells the class to watch and to try is what the simulation does.

use gaitlab::feasible_step as feasibility;
use gaitlab::lessons::{self, Lesson, LessonError};
use gaitlab::sim::feasibility::FeasibilityParams;
use gaitlab::sim::{self, Config, ControllerKind, RunOutput};

fn lesson(n: usize) -> Lesson {
    lessons::builtin().expect("the built-in lessons parse")[n - 1].clone()
}

fn run(config: &Config) -> RunOutput {
    let out = sim::run(config).expect("a valid configuration");
    assert!(out.error.is_none(), "{:?}", out.error);
    out
}

/// Largest |x| over the samples with t in `from..`.
fn max_after(out: &RunOutput, from_s: f64, f: impl Fn(&sim::Sample) -> f64) -> f64 {
    out.samples
        .iter()
        .filter(|s| s.t_s >= from_s)
        .map(|s| f(s).abs())
        .fold(0.0, f64::max)
}

fn rms_total(out: &RunOutput) -> f64 {
    out.metrics().rms_error_rad.iter().sum()
}

#[test]
fn the_built_in_lessons_parse_and_start_from_valid_configurations() {
    let all = lessons::builtin().unwrap();
    assert_eq!(all.len(), lessons::BUILTIN.len());
    assert!(all.len() >= 7);
    for (l, (file, _)) in all.iter().zip(lessons::BUILTIN) {
        assert!(!l.title.is_empty() && !l.text.is_empty(), "{file}");
        assert!(!l.watch.is_empty() && !l.try_next.is_empty(), "{file}");
        l.config().unwrap().validate().unwrap();
    }
    // the folder and the embedded copies are the same lessons
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/lessons");
    assert_eq!(lessons::from_dir(&dir).unwrap(), all);
}

#[test]
fn set_merges_into_the_preset_key_by_key() {
    let l = lesson(5);
    let c = l.config().unwrap();
    let base = Config::preset("case1").unwrap();
    assert_eq!(c.plant.payload_kg, 20.0);
    assert_eq!(c.plant.payload_height_m, 0.5);
    // everything else is the preset's
    let restored = Config {
        plant: base.plant,
        ..c.clone()
    };
    assert_eq!(restored, base);
}

#[test]
fn bad_lessons_are_refused_with_what_to_change() {
    let ok = lessons::BUILTIN[0].1;
    let err = |src: &str| {
        Lesson::from_toml_str("x.toml", src)
            .unwrap_err()
            .to_string()
    };
    // an unknown field, with its line
    let e = err(&format!("{ok}\nwatchh = \"?\"\n"));
    assert!(
        e.starts_with("x.toml: line ") && e.contains("watchh"),
        "{e}"
    );
    // a missing field
    let e = err("title = \"t\"\ntext = \"t\"\npreset = \"case1\"\nwatch = \"w\"\n");
    assert!(e.contains("try"), "{e}");
    // an unknown preset names the presets
    let e = err(&ok.replace("preset = \"case1\"", "preset = \"case9\""));
    assert!(e.contains("case9") && e.contains("case2-smc"), "{e}");
    // a third plot that does not exist lists those that do
    let e = err(&format!("{ok}\nthird_plot = 7\n"));
    assert!(
        e.contains("third_plot = 7") && e.contains("6 torque vs speed"),
        "{e}"
    );
    // a [set] value the configuration refuses: the field and why
    let e = err(&format!("{ok}\n[set]\nmodel.shank.mass_kg = 0.0\n"));
    assert!(e.contains("configuration it sets up"), "{e}");
    let e = err(&format!("{ok}\n[set]\ngait.step_length_m = -1.0\n"));
    assert!(e.contains("step_length_m"), "{e}");
    let e = err(&format!("{ok}\n[set]\ngait.no_such_key = 1.0\n"));
    assert!(e.contains("no_such_key"), "{e}");
    // a folder without lessons
    let dir = tempfile::tempdir().unwrap();
    match lessons::from_dir(dir.path()) {
        Err(LessonError::Io(m)) => assert!(m.contains("no lesson"), "{m}"),
        other => panic!("{other:?}"),
    }
    // an edited copy in a folder is read, in file-name order
    std::fs::write(dir.path().join("b.toml"), ok).unwrap();
    std::fs::write(
        dir.path().join("a.toml"),
        ok.replace("Computed torque control (Case 1)", "First"),
    )
    .unwrap();
    std::fs::write(dir.path().join("notes.txt"), "not a lesson").unwrap();
    let read = lessons::from_dir(dir.path()).unwrap();
    assert_eq!(read.len(), 2);
    assert_eq!(read[0].title, "First");
    assert_eq!(read[1], lesson(1));
}

/// Lesson 1: the swing hip's 2.5° starting error decays critically damped, gone
/// within half a second, the other joints untouched; Kp 400, Kd 40 is twice as fast.
#[test]
fn lesson_1_the_swing_hip_error_decays_and_twice_as_fast_with_the_gains_it_suggests() {
    let c = lesson(1).config().unwrap();
    let out = run(&c);
    let e0 = out.samples[0].error[3].abs().to_degrees();
    assert!((e0 - 2.5).abs() < 0.1, "q3 starts {e0}° off");
    let after = max_after(&out, 0.5, |s| s.error[3]).to_degrees();
    assert!(after < 0.05 * e0, "{after}° left after 0.5 s");
    for j in [0, 1, 2, 4] {
        let m = max_after(&out, 0.0, |s| s.error[j]).to_degrees();
        assert!(m < 1e-3, "q{j} moved off by {m}°");
    }
    let fast = Config {
        controller: sim::ControllerParams {
            kp: [400.0; 5],
            kd: [40.0; 5],
            ..c.controller
        },
        ..c.clone()
    };
    let out_fast = run(&fast);
    // e(t) = e0 (1 + ωt) e^(−ωt): the fast run at t is the slow run at 2t
    let at = |o: &RunOutput, t: f64| {
        o.samples
            .iter()
            .find(|s| (s.t_s - t).abs() < 1e-9)
            .unwrap()
            .error[3]
    };
    for t in [0.05, 0.1, 0.2] {
        let ratio = at(&out_fast, t) / at(&out, 2.0 * t);
        assert!((ratio - 1.0).abs() < 0.05, "t = {t}: ratio {ratio}");
    }
}

/// Lesson 2: the disturbance makes the CTC error oscillate at its 3 Hz, and the error
/// scales with the amplitude.
#[test]
fn lesson_2_ctc_error_follows_the_disturbance_and_scales_with_it() {
    let l = lesson(2);
    assert_eq!(l.third_plot, Some(2));
    let c = l.config().unwrap();
    assert!(c.disturbance.enabled);
    let calm = run(&Config {
        disturbance: sim::DisturbanceParams {
            enabled: false,
            ..c.disturbance
        },
        ..c.clone()
    });
    let out = run(&c);
    assert!(rms_total(&out) > 3.0 * rms_total(&calm));
    // at 3 Hz: the error's zero crossings after the start come every 1/6 s or so
    let e: Vec<f64> = out
        .samples
        .iter()
        .filter(|s| s.t_s > 0.5)
        .map(|s| s.error[2])
        .collect();
    let crossings = e.windows(2).filter(|w| w[0] * w[1] < 0.0).count();
    assert!(
        (2..=4).contains(&crossings),
        "{crossings} crossings in 0.5 s"
    );
    let doubled = run(&Config {
        disturbance: sim::DisturbanceParams {
            amplitude_nm: 2.0 * c.disturbance.amplitude_nm,
            ..c.disturbance
        },
        ..c.clone()
    });
    let added = |o: &RunOutput| rms_total(o) - rms_total(&calm);
    let ratio = added(&doubled) / added(&out);
    assert!((ratio - 2.0).abs() < 0.2, "error ratio {ratio}");
}

/// Lesson 3: SMC holds s inside the boundary layer and tracks far better than CTC
/// under the same disturbance; with k below the disturbance s leaves the layer.
#[test]
fn lesson_3_smc_holds_s_in_the_layer_until_k_is_below_the_disturbance() {
    let l = lesson(3);
    assert_eq!(l.third_plot, Some(1));
    let c = l.config().unwrap();
    assert_eq!(c.controller.kind, ControllerKind::SmcBoundaryLayer);
    let out = run(&c);
    let s_max = (0..5)
        .map(|j| max_after(&out, 0.0, |s| s.sliding_surface[j]))
        .fold(0.0, f64::max);
    assert!(s_max < c.controller.phi[0], "max |s| = {s_max}");
    let ctc = run(&lesson(2).config().unwrap());
    assert!(rms_total(&out) < 0.5 * rms_total(&ctc));
    let weak = run(&Config {
        controller: sim::ControllerParams {
            k: [5.0; 5],
            ..c.controller
        },
        ..c.clone()
    });
    let s_weak = (0..5)
        .map(|j| max_after(&weak, 0.1, |s| s.sliding_surface[j]))
        .fold(0.0, f64::max);
    assert!(s_weak > c.controller.phi[0], "max |s| = {s_weak}");
    assert!(rms_total(&weak) > 1.5 * rms_total(&out));
}

/// Lesson 4: sign() chatters far more than the boundary layer; a thicker layer
/// costs tracking.
#[test]
fn lesson_4_sign_chatters_and_a_thick_layer_costs_tracking() {
    // the boundary-layer run it compares with walks beside it (issue 21.7)
    assert_eq!(lesson(4).compare, [ControllerKind::SmcBoundaryLayer]);
    let c = lesson(4).config().unwrap();
    assert_eq!(c.controller.kind, ControllerKind::SmcSign);
    let sign = run(&c);
    let layer_c = Config {
        controller: sim::ControllerParams {
            kind: ControllerKind::SmcBoundaryLayer,
            ..c.controller
        },
        ..c.clone()
    };
    let layer = run(&layer_c);
    let chatter = |o: &RunOutput| o.metrics().effort.chattering_total_nm_per_s;
    assert!(
        chatter(&sign) > 10.0 * chatter(&layer),
        "{} vs {}",
        chatter(&sign),
        chatter(&layer)
    );
    let thick = run(&Config {
        controller: sim::ControllerParams {
            phi: [5.0; 5],
            ..layer_c.controller
        },
        ..layer_c
    });
    assert!(rms_total(&thick) > 1.5 * rms_total(&layer));
    assert!(chatter(&thick) < chatter(&layer));
}

/// Lesson 5: a pack the controller does not know leaves CTC a visible error on the
/// stance joints; SMC keeps it far smaller.
#[test]
fn lesson_5_an_unmodelled_pack_hurts_ctc_and_not_smc() {
    let c = lesson(5).config().unwrap();
    let packed = run(&c);
    let bare = run(&Config::preset("case1").unwrap());
    for j in [0, 1] {
        let late = max_after(&packed, 0.5, |s| s.error[j]).to_degrees();
        let late_bare = max_after(&bare, 0.5, |s| s.error[j]).to_degrees();
        assert!(late > 0.5 && late > 20.0 * late_bare, "q{j}: {late}°");
    }
    let smc = run(&Config {
        controller: sim::ControllerParams {
            kind: ControllerKind::SmcBoundaryLayer,
            ..c.controller
        },
        ..c.clone()
    });
    assert!(rms_total(&smc) < 0.5 * rms_total(&packed));
}

/// Lesson 6: with the ankle unactuated its torque is zero and its error is left to
/// the dynamics, while joints 1-4 still track.
#[test]
fn lesson_6_the_passive_ankle_carries_no_torque_and_drifts() {
    let c = lesson(6).config().unwrap();
    assert!(!c.controller.ankle_actuated);
    let out = run(&c);
    assert!(out.samples.iter().all(|s| s.tau[0] == 0.0));
    // it topples: the ankle ends far off its reference, backwards (the hip behind
    // where it started), while the actuated joints other than the swing hip's
    // starting error stay on theirs
    let last = out.samples.last().unwrap();
    assert!(last.error[0].abs().to_degrees() > 60.0, "{:?}", last.error);
    assert!(last.hip_world[0] < out.samples[0].hip_world[0]);
    for j in [1, 2, 4] {
        assert!(
            max_after(&out, 0.0, |s| s.error[j]).to_degrees() < 0.01,
            "q{j}"
        );
    }
    let actuated = run(&Config::preset("case1").unwrap());
    assert!(max_after(&actuated, 0.0, |s| s.error[0]).to_degrees() < 0.01);
}

/// Lesson 7: the paper's step needs a glued foot (the centre of pressure leaves the
/// sole most of the time); the 0.16 m step it suggests stands.
#[test]
fn lesson_7_the_papers_step_tips_and_the_short_step_stands() {
    let l = lesson(7);
    assert_eq!(l.third_plot, Some(3));
    let c = l.config().unwrap();
    let f = feasibility::run_feasibility(&c).expect("a run");
    let tip = f.tip_samples as f64 / f.samples as f64;
    assert!(tip > 0.5, "tips in {tip} of the samples");
    let short = feasibility::periodic_gait_config(&c, 0.16).unwrap();
    let f = feasibility::run_feasibility(&short).expect("a run");
    assert_eq!(f.infeasible_samples, 0, "{f:?}");
    let p = FeasibilityParams::default();
    assert!(f.cop_min_m > -p.heel_m && f.cop_max_m < p.toe_m);
}

/// Lesson 9: the person's gait needs far more ankle torque than the paper's under the
/// same controller, its swing ankle dips below the ground at the switch, the centre of
/// pressure leaves the sole, and CTC tracks it as well without the disturbance but
/// worse with it (what the lesson says to watch and try).
#[test]
fn lesson_9_a_persons_gait_needs_more_ankle_torque_and_breaks_the_pinned_foot() {
    let l = lesson(9);
    let mut c = l.config().unwrap();
    assert!(
        c.gait.measured_source(),
        "the lesson walks the measured gait"
    );
    c.simulation.steps = 4;
    let person = run(&c);
    let mut paper_config = Config::preset(&l.preset).unwrap();
    paper_config.simulation.steps = 4;
    let paper = run(&paper_config);
    let peak_ankle = |o: &RunOutput| o.metrics().max_abs_torque_nm[0];
    assert!(
        peak_ankle(&person) > 2.0 * peak_ankle(&paper),
        "{} vs {} N·m",
        peak_ankle(&person),
        peak_ankle(&paper)
    );
    let check = sim::gait_check::GaitCheck::of_measured(&c).unwrap();
    assert!(
        check.switch_height_m < 0.0 && check.penetration_m > 0.005,
        "{check:?}"
    );
    assert!(check.warnings.iter().any(|w| w.starts_with("penetration")));
    assert!(check.feasibility.tip_samples > 0);
    // CTC: as good with no disturbance, worse with it
    let mut ctc = c.clone();
    ctc.controller.kind = ControllerKind::Ctc;
    let with = rms_total(&run(&ctc));
    ctc.disturbance.enabled = false;
    let without = rms_total(&run(&ctc));
    assert!(
        without < 0.1 * rms_total(&person),
        "{without} vs SMC {}",
        rms_total(&person)
    );
    assert!(
        with > rms_total(&person),
        "{with} vs SMC {}",
        rms_total(&person)
    );
}

/// Lesson 10: sign() on a clock. Its error grows as the rate falls (continuous, 1 kHz,
/// 250 Hz), its torque's total variation counts the switches (more at 1 kHz than at
/// 250 Hz, both far more than the continuous law's), a delay and then an actuator lag
/// each at least double the error, and the boundary layer at 250 Hz cuts the variation
/// tenfold while its error barely moves with the rate (the figures its text quotes,
/// over its 4 steps).
#[test]
fn lesson_10_sign_on_a_clock_chatters_and_the_layer_fixes_it() {
    let l = lesson(10);
    assert_eq!(l.compare_rates_hz, [1000.0, 0.0]);
    assert_eq!(l.third_plot, Some(5));
    let mut c = l.config().unwrap();
    c.simulation.steps = 4;
    assert_eq!(c.controller.rate_hz, 250.0);
    let at = |rate_hz: f64, delay_s: f64, bandwidth_hz: f64, kind: ControllerKind| {
        let mut x = c.clone();
        x.controller.rate_hz = rate_hz;
        x.controller.delay_s = delay_s;
        x.controller.kind = kind;
        x.actuators.bandwidth_hz = bandwidth_hz;
        run(&x)
    };
    let sign = ControllerKind::SmcSign;
    let layer = ControllerKind::SmcBoundaryLayer;
    let variation = |o: &RunOutput| {
        let m = o.metrics();
        m.effort.chattering_total_nm_per_s * o.samples.last().unwrap().t_s
    };
    let continuous = at(0.0, 0.0, 0.0, sign);
    let fast = at(1000.0, 0.0, 0.0, sign);
    let slow = at(250.0, 0.0, 0.0, sign);
    let (e0, e1, e2) = (
        rms_total(&continuous).to_degrees(),
        rms_total(&fast).to_degrees(),
        rms_total(&slow).to_degrees(),
    );
    assert!(e0 < e1 && e1 < e2, "Σ RMS e {e0} {e1} {e2}");
    assert!(
        (e2 - 0.95).abs() < 0.05 && (e1 - 0.54).abs() < 0.05,
        "{e1} {e2}"
    );
    let (v0, v1, v2) = (variation(&continuous), variation(&fast), variation(&slow));
    assert!(v1 > 3.0 * v2 && v2 > v0, "TV {v0} {v1} {v2}");
    let delayed = rms_total(&at(250.0, 0.004, 0.0, sign)).to_degrees();
    let lagged = rms_total(&at(250.0, 0.004, 30.0, sign)).to_degrees();
    assert!(
        delayed > 2.0 * e2 && lagged > 2.0 * delayed,
        "{e2} {delayed} {lagged}"
    );
    let smooth = at(250.0, 0.0, 0.0, layer);
    assert!(variation(&slow) > 10.0 * variation(&smooth));
    let smooth_continuous = rms_total(&at(0.0, 0.0, 0.0, layer));
    assert!((rms_total(&smooth) / smooth_continuous - 1.0).abs() < 0.03);
}

/// Lesson 11: the paper's gait on a real foot stops at once, at the heel's edge, with
/// the ankle torque the heel gives against what the pinned foot gave; a 1.4 m sole
/// holds it.
#[test]
fn lesson_11_the_papers_gait_tips_at_the_heel_at_once_and_a_long_sole_holds_it() {
    let l = lesson(11);
    let mut c = l.config().unwrap();
    c.simulation.steps = 4;
    assert_eq!(c.ground.contact, sim::ground::Contact::Foot);
    let out = sim::run(&c).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    let end = out.ground_end.expect("it falls");
    assert!((end.t_s - 0.019).abs() < 0.002, "{}", end.t_s);
    assert_eq!(end.cause, Some(sim::ground::FallCause::TipHeel));
    assert!(end.to_string().contains("at its heel"));
    let mut pinned = c.clone();
    pinned.ground.contact = sim::ground::Contact::Pinned;
    let pinned = run(&pinned);
    let (asked, given) = (pinned.samples[0].tau[0], out.samples[0].tau[0]);
    assert!(
        (asked - 390.0).abs() < 10.0 && (given - 90.0).abs() < 10.0,
        "{asked} {given}"
    );
    let mut long = c.clone();
    long.feasibility.heel_m = 0.7;
    long.feasibility.toe_m = 0.7;
    let out = sim::run(&long).unwrap();
    assert!(out.ground_end.is_none(), "{:?}", out.ground_end);
}

/// Lesson 12: the feasible step walks on the foot, never limited; a 0.3 m step falls
/// at the toe within half a second.
#[test]
fn lesson_12_the_feasible_step_stands_and_a_longer_one_falls_at_the_toe() {
    let l = lesson(12);
    let mut c = l.config().unwrap();
    c.simulation.steps = 10;
    let out = run(&c);
    assert!(out.ground_end.is_none(), "{:?}", out.ground_end);
    assert!(
        out.samples
            .iter()
            .all(|s| s.sole == sim::foot::SoleContact::Holds)
    );
    c.gait.step_length_m = 0.3;
    c.gait.hip_half_travel_m = 0.075;
    let out = sim::run(&c).unwrap();
    let end = out.ground_end.expect("it falls");
    assert!(end.t_s < 0.5, "{}", end.t_s);
    assert_eq!(end.cause, Some(sim::ground::FallCause::TipToe));
}

/// Lesson 13: a person's gait with a rigid heel strike loses about 18 of its 40 J of
/// kinetic energy at each one, under an impulse of about 43 N·s up and 15 N·s back;
/// the paper's gait, at rest at heel strike, stops at a double-support impact under
/// CTC, and loses a few mJ under the boundary layer.
#[test]
fn lesson_13_each_heel_strike_takes_about_18_joules() {
    let l = lesson(13);
    let mut c = l.config().unwrap();
    c.simulation.steps = 4;
    let out = run(&c);
    assert_eq!(out.impacts.len(), 3);
    for i in &out.impacts {
        assert!((i.kinetic_energy_before_j - 40.0).abs() < 2.0, "{i:?}");
        assert!((i.kinetic_energy_lost_j - 18.0).abs() < 1.0, "{i:?}");
        assert!((i.impulse_ns[1] - 43.0).abs() < 2.5 && (i.impulse_ns[0] + 15.0).abs() < 1.5);
    }
    let mut paper = Config::preset("case2-ctc").unwrap();
    paper.ground = c.ground;
    paper.simulation.steps = 2;
    let out = sim::run(&paper).unwrap();
    assert!(matches!(
        out.error,
        Some(sim::SimError::DoubleSupport { .. })
    ));
    let mut layer = Config::preset("case2-smc").unwrap();
    layer.ground = c.ground;
    layer.simulation.steps = 4;
    let out = run(&layer);
    assert_eq!(out.impacts.len(), 3);
    assert!(
        out.impacts
            .iter()
            .all(|i| i.kinetic_energy_lost_j > 0.0 && i.kinetic_energy_lost_j < 0.01)
    );
}
