//! A measured gait (issue 19): the mapping of clinical angles to the model, the
//! spline's continuity across the cycle and the switch, the file's errors, the
//! round trip through the clinical format, the check, and a walk that follows it.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use approx::assert_relative_eq;

use gaitlab_sim::coords;
use gaitlab_sim::gait::{Gait, GaitSource};
use gaitlab_sim::gait_check::GaitCheck;
use gaitlab_sim::measured::segments::{
    LegAngles, clinical_from_q, segments_of, theta_from_segments,
};
use gaitlab_sim::measured::{GaitTable, parse_gait_csv, write_gait_csv};
use gaitlab_sim::model::{BipedModel, N, directions, pose_of_links};
use gaitlab_sim::{Config, ControllerKind, FeasibilityParams, Simulation};

const SCHWARTZ: &str = include_str!("../../../assets/gaits/schwartz2008-free.csv");

fn schwartz() -> GaitTable {
    parse_gait_csv(SCHWARTZ.as_bytes(), None).unwrap()
}

fn schwartz_config() -> Config {
    Config::default().walking_table(&schwartz()).unwrap()
}

fn gait_of(config: &Config) -> Gait {
    config.gait.build(&config.model.build().unwrap()).unwrap()
}

/// A hand-made posture: the knee and the ankle where the geometry puts them, and the
/// knees' q are the knee flexions.
#[test]
fn a_hand_made_posture_puts_the_knees_and_ankles_where_the_geometry_says() {
    let deg = f64::to_radians;
    let stance = LegAngles {
        hip_flexion: deg(20.0),
        knee_flexion: deg(10.0),
        pelvis_tilt: deg(5.0),
    };
    let swing = LegAngles {
        hip_flexion: deg(10.0),
        knee_flexion: deg(40.0),
        pelvis_tilt: deg(5.0),
    };
    let sigma = segments_of(&stance, &swing, deg(8.0));
    // thighs 20 − 5 = 15° and 10 − 5 = 5°, shanks 15 − 10 = 5° and 5 − 40 = −35°
    let expect = [5.0, 15.0, -8.0, 5.0, -35.0].map(deg);
    for j in 0..N {
        assert_relative_eq!(sigma[j], expect[j], epsilon = 1e-15);
    }
    let theta = theta_from_segments(&sigma);
    let l = BipedModel::paper().links.map(|k| k.length_m);
    let pose = pose_of_links(&l, &directions(&theta));
    let (s, c) = (|a: f64| deg(a).sin(), |a: f64| deg(a).cos());
    // a segment whose lower end is forward of its upper end: the upper end is behind
    let knee = [-l[0] * s(5.0), l[0] * c(5.0)];
    let hip = [knee[0] - l[1] * s(15.0), knee[1] + l[1] * c(15.0)];
    let swing_knee = [hip[0] + l[3] * s(5.0), hip[1] - l[3] * c(5.0)];
    let ankle = [
        swing_knee[0] + l[4] * s(-35.0),
        swing_knee[1] - l[4] * c(-35.0),
    ];
    // the torso leans forward: its top is ahead of the hip
    let head = [hip[0] + l[2] * s(8.0), hip[1] + l[2] * c(8.0)];
    for (got, want) in [
        (pose.stance_knee, knee),
        (pose.hip, hip),
        (pose.swing_knee, swing_knee),
        (pose.swing_tip, ankle),
        (pose.head, head),
    ] {
        assert_relative_eq!(got[0], want[0], epsilon = 1e-12);
        assert_relative_eq!(got[1], want[1], epsilon = 1e-12);
    }
    let q = coords::q_from_theta(&theta);
    assert_relative_eq!(q[1], deg(10.0), epsilon = 1e-15);
    assert_relative_eq!(q[4], deg(40.0), epsilon = 1e-15);
    // and back (no pelvis: hip flexion is the thigh's angle)
    let (st, sw, trunk) = clinical_from_q(&q);
    assert_relative_eq!(st.hip_flexion, deg(15.0), epsilon = 1e-12);
    assert_relative_eq!(st.knee_flexion, deg(10.0), epsilon = 1e-12);
    assert_relative_eq!(sw.hip_flexion, deg(5.0), epsilon = 1e-12);
    assert_relative_eq!(sw.knee_flexion, deg(40.0), epsilon = 1e-12);
    assert_relative_eq!(trunk, deg(8.0), epsilon = 1e-12);
}

/// The shipped data: the reference passes every sample within 0.05° (the heel strike
/// pair through its mean), in q: q₁ is the stance knee over 0-50 %, q₄ the swing knee
/// over 50-100 %, and the thighs are hip flexion less pelvic tilt.
#[test]
fn the_reference_passes_the_samples() {
    let file = schwartz();
    let t = &file;
    assert_eq!(t.len(), 51);
    let config = schwartz_config();
    let gait = gait_of(&config);
    let tc = gait.period();
    assert_relative_eq!(tc, file.cycle_s / 2.0);
    let n = t.len();
    let heel = |c: &Vec<f64>| 0.5 * (c[0] + c[n - 1]);
    for i in 0..n {
        let p = t.cycle_pct[i];
        let (knee, hip, pelvis) = if i == 0 || i == n - 1 {
            (
                heel(&t.knee_flexion_deg),
                heel(&t.hip_flexion_deg),
                heel(&t.pelvis_tilt_deg),
            )
        } else {
            (
                t.knee_flexion_deg[i],
                t.hip_flexion_deg[i],
                t.pelvis_tilt_deg[i],
            )
        };
        let (r, knee_q, thigh_theta, sign) = if p <= 50.0 {
            let r = gait.reference(tc * p / 50.0);
            let theta = coords::theta_from_q(&r.q);
            (r, r.q[1], theta[1], -1.0)
        } else {
            let r = gait.reference(tc * (p - 50.0) / 50.0);
            let theta = coords::theta_from_q(&r.q);
            (r, r.q[4], theta[3], 1.0)
        };
        assert!((knee_q.to_degrees() - knee).abs() < 0.05, "knee at {p} %");
        assert!(
            (sign * thigh_theta.to_degrees() - (hip - pelvis)).abs() < 0.05,
            "thigh at {p} %"
        );
        let knee_flexion = if p <= 50.0 {
            r.knee_flexion[0]
        } else {
            r.knee_flexion[1]
        };
        assert!((knee_flexion.to_degrees() - knee).abs() < 0.05);
    }
    // the torso is upright (no trunk column)
    for i in 0..=100 {
        let theta = coords::theta_from_q(&gait.reference(tc * i as f64 / 100.0).q);
        assert!(theta[2].abs() < 1e-15);
    }
}

/// C² across the cycle and across relabeling: relabel(q_d, q̇_d, q̈_d at T_c) equals
/// q_d, q̇_d, q̈_d at 0, and inside a step the derivatives are those of q_d (central
/// differences) with no jump at any sample.
#[test]
fn the_reference_is_twice_continuously_differentiable_across_the_switch() {
    let mut file = schwartz();
    // a trunk that leans and is not the same half a cycle later: its mean is
    file.trunk_tilt_deg = file
        .cycle_pct
        .iter()
        .map(|p| 4.0 + 2.0 * (p / 100.0 * std::f64::consts::TAU).sin())
        .collect();
    let config = Config::default().walking_table(&file).unwrap();
    let gait = gait_of(&config);
    let tc = gait.period();
    let (start, end) = (gait.reference(0.0), gait.reference(tc));
    for (a, b, what) in [
        (coords::relabel(&end.q), start.q, "q"),
        (coords::relabel(&end.q_dot), start.q_dot, "q̇"),
        (coords::relabel(&end.q_ddot), start.q_ddot, "q̈"),
    ] {
        for j in 0..N {
            assert!(
                (a[j] - b[j]).abs() < 1e-9 * (1.0 + b[j].abs()),
                "{what}{j}: {} vs {}",
                a[j],
                b[j]
            );
        }
    }
    assert!(gait.periodicity_defect().is_none());
    // the rates are not zero at the switch, so the walk keeps them (eq. 13 on q̇)
    assert!(start.q_dot.iter().any(|v| v.abs() > 0.1));
    assert!(gait.keeps_rates_at_switch());
    let h = 1e-6;
    for i in 1..200 {
        let t = tc * i as f64 / 200.0;
        let (lo, mid, hi) = (
            gait.reference(t - h),
            gait.reference(t),
            gait.reference(t + h),
        );
        for j in 0..N {
            let rate = (hi.q[j] - lo.q[j]) / (2.0 * h);
            let accel = (hi.q_dot[j] - lo.q_dot[j]) / (2.0 * h);
            assert!(
                (rate - mid.q_dot[j]).abs() < 1e-5 * (1.0 + rate.abs()),
                "q̇{j} at {t}"
            );
            assert!(
                (accel - mid.q_ddot[j]).abs() < 1e-3 * (1.0 + accel.abs()),
                "q̈{j} at {t}"
            );
        }
    }
    // no jump in q̈ at the samples (where the cubics meet): the change across an
    // instant shrinks with the interval, as it would not across a jump
    for p in &file.cycle_pct {
        let t = tc * (p % 50.0) / 50.0;
        for j in 0..N {
            let across =
                |h: f64| (gait.reference(t + h).q_ddot[j] - gait.reference(t - h).q_ddot[j]).abs();
            assert!(
                across(1e-7) <= 0.2 * across(1e-6) + 1e-6,
                "q̈{j} jumps at {p} %"
            );
        }
    }
    // the hip and ankle paths' rates are the poses' derivatives
    for i in 1..20 {
        let t = tc * i as f64 / 20.0;
        let (hip, tip) = gait.cartesian(t);
        let (h_lo, t_lo) = gait.cartesian(t - h);
        let (h_hi, t_hi) = gait.cartesian(t + h);
        for k in 0..2 {
            assert_relative_eq!(hip[0][k], gait.reference(t).hip[k], epsilon = 1e-12);
            assert_relative_eq!(tip[0][k], gait.reference(t).swing_tip[k], epsilon = 1e-12);
            assert!(((h_hi[0][k] - h_lo[0][k]) / (2.0 * h) - hip[1][k]).abs() < 1e-6);
            assert!(((t_hi[0][k] - t_lo[0][k]) / (2.0 * h) - tip[1][k]).abs() < 1e-6);
            assert!(((h_hi[1][k] - h_lo[1][k]) / (2.0 * h) - hip[2][k]).abs() < 1e-4);
            assert!(((t_hi[1][k] - t_lo[1][k]) / (2.0 * h) - tip[2][k]).abs() < 1e-4);
        }
    }
}

/// The paper's gait written in the clinical format and read back gives q_d within
/// 0.01° (and so does the measured one).
#[test]
fn export_then_import_gives_the_reference_back() {
    for config in [Config::default(), schwartz_config()] {
        let gait = gait_of(&config);
        let table = gait.clinical_table(201);
        // 0 % to 100 % in even steps of 0.5 %
        assert_eq!(table.cycle_pct.len(), 201);
        assert_eq!((table.cycle_pct[0], table.cycle_pct[200]), (0.0, 100.0));
        assert_eq!(table.cycle_pct[1], 0.5);
        // the ankle column only for the measured gait, which has one
        let ankle = if gait.measured().is_some() { 201 } else { 0 };
        assert_eq!(table.ankle_dorsiflexion_deg.len(), ankle);
        let cycle_s = 2.0 * gait.period();
        let text = write_gait_csv(&table, &["a test".into()]);
        let file = parse_gait_csv(text.as_bytes(), None).unwrap();
        assert_relative_eq!(file.cycle_s, cycle_s);
        let back = gait_of(&config.walking_table(&file).unwrap());
        let tc = gait.period();
        let mut worst = 0.0_f64;
        for i in 0..=1000 {
            let t = tc * i as f64 / 1000.0;
            let (a, b) = (gait.reference(t).q, back.reference(t).q);
            for j in 0..N {
                worst = worst.max((a[j] - b[j]).abs().to_degrees());
            }
        }
        assert!(worst < 0.01, "round trip off by {worst}°");
    }
}

/// The paper's gait keeps its keys: a default preset writes no `source` and no
/// table, and a table preset reads back what it wrote.
#[test]
fn the_paper_gait_is_unchanged_and_a_table_preset_reads_back() {
    let text = Config::default().to_toml_string();
    assert!(
        !text.contains("source") && !text.contains("table"),
        "{text}"
    );
    let config = schwartz_config();
    assert_eq!(config.gait.source, GaitSource::Table);
    assert!(config.gait.measured_source());
    assert!(!Config::default().gait.measured_source());
    let back = Config::from_toml_str(&config.to_toml_string()).unwrap();
    assert_eq!(back, config);
    // the walk starts on the gait
    let gait = gait_of(&config);
    let r = gait.reference(0.0);
    for j in 0..N {
        assert_relative_eq!(
            config.simulation.initial_q_deg[j].to_radians(),
            r.q[j],
            epsilon = 1e-12
        );
        assert_relative_eq!(config.simulation.initial_q_dot_radps[j], r.q_dot[j]);
    }
    // source = "table" with no table, and a table with a bad sample, are refused by key
    let mut no_table = Config::default();
    no_table.gait.source = GaitSource::Table;
    assert_eq!(no_table.validate().unwrap_err().field(), "gait.source");
    let mut bad = config.clone();
    if let Some(t) = bad.gait.table.as_mut() {
        t.knee_flexion_deg[7] = 200.0;
    }
    assert_eq!(
        bad.validate().unwrap_err().field(),
        "gait.table.knee_flexion_deg[7]"
    );
    // the polynomial source keeps the table but walks the paper's gait
    let mut paper = config.clone();
    paper.gait.source = GaitSource::Polynomial;
    assert!(!paper.gait.measured_source(), "a table kept is not walked");
    paper.gait.step_period_s = 1.0;
    assert!(gait_of(&paper).polynomial().is_some());
}

/// The check of the pinned-foot model: the paper's gait lands on the ground at the
/// step it was built for and never enters it; the person's gait, walked with the
/// stance ankle pinned and no heel rise, does not land at ground level, and says so.
#[test]
fn the_check_tells_where_the_pinned_foot_model_breaks() {
    let foot = FeasibilityParams::default();
    let paper = Config::default();
    let check = GaitCheck::of(&gait_of(&paper), &paper.model.build().unwrap(), &foot);
    // the swing tip goes from −L_SL/2 to L_SL/2: the stance foot moves L_SL/2 a step
    assert_relative_eq!(
        check.step_length_m,
        paper.gait.step_length_m / 2.0,
        epsilon = 1e-9
    );
    assert_relative_eq!(
        check.swing_travel_m,
        paper.gait.step_length_m,
        epsilon = 1e-9
    );
    assert!(check.switch_height_m.abs() < 1e-9 && check.penetration_m < 1e-9);
    // on the ground at both ends: the earliest of the two lowest points is reported
    assert_eq!(check.lowest_swing_ankle.t_s, 0.0);
    assert_eq!(check.lowest_swing_ankle.swing_cycle_pct, 50.0);
    assert_relative_eq!(
        check.mid_swing_clearance_m,
        paper.gait.max_clearance_m,
        epsilon = 1e-9
    );
    assert_relative_eq!(
        check.hip_height_range_m[0],
        paper.gait.hip_height_m,
        epsilon = 1e-9
    );
    // (the paper's gait needs a longer sole than the default foot: that is the
    // feasibility chapter's finding, not the gait's)
    assert!(
        check.warnings.iter().all(|w| w.starts_with("tip")),
        "{:?}",
        check.warnings
    );

    let person = schwartz_config();
    let gait = gait_of(&person);
    let check = GaitCheck::of(&gait, &person.model.build().unwrap(), &foot);
    let tc = gait.period();
    // the numbers are the poses'
    assert_relative_eq!(check.switch_height_m, gait.reference(tc).swing_tip[1]);
    assert_relative_eq!(check.step_length_m, gait.reference(tc).swing_tip[0]);
    assert_relative_eq!(
        check.mid_swing_clearance_m,
        gait.reference(tc / 2.0).swing_tip[1]
    );
    let low = check.lowest_swing_ankle;
    assert_relative_eq!(low.height_m, gait.reference(low.t_s).swing_tip[1]);
    assert!(
        check.step_length_m > 0.3 && check.step_length_m < 0.9,
        "{check:?}"
    );
    assert!(check.hip_height_range_m[1] <= 0.89 && check.hip_height_range_m[0] > 0.7);
    // the swing ankle dips about 8 mm into the ground near heel strike: the penetration
    // is that depth
    let lowest = check.lowest_swing_ankle.height_m;
    assert!((-0.02..-0.005).contains(&lowest), "{lowest}");
    assert_eq!(check.penetration_m, -lowest);
    // every warning names its number
    if check.switch_height_m.abs() > 0.02 {
        let w = check
            .warnings
            .iter()
            .find(|w| w.starts_with("switch height"))
            .unwrap();
        assert!(
            w.contains(&format!("{:+.1} cm", 100.0 * check.switch_height_m)),
            "{w}"
        );
    }
    if check.penetration_m > 0.005 {
        let w = check
            .warnings
            .iter()
            .find(|w| w.starts_with("penetration"))
            .unwrap();
        assert!(
            w.contains(&format!("{:.1} cm", 100.0 * check.penetration_m)),
            "{w}"
        );
    }
    assert_eq!(check.feasibility.samples, 1001);
}

/// CTC walks the person's gait: the state starts on it, the rates carry across the
/// switch, and the error stays small over four steps.
#[test]
fn ctc_walks_a_measured_gait_across_the_switch() {
    let mut config = schwartz_config();
    config.controller.kind = ControllerKind::Ctc;
    config.disturbance.enabled = false;
    config.simulation.steps = 4;
    let mut sim = Simulation::from_config(&config).unwrap();
    let mut worst = 0.0_f64;
    let mut steps_seen = 0;
    while !sim.finished() {
        let before = sim.state().step;
        sim.advance().unwrap();
        let s = sim.sample();
        if s.step != before {
            steps_seen += 1;
            // just after the switch the state is where the reference starts
            let r = sim.gait().reference(sim.local_time());
            for j in 0..N {
                assert!(
                    (s.q_dot[j] - r.q_dot[j]).abs() < 0.05,
                    "q̇{j} after the switch"
                );
            }
        }
        worst = s.error.iter().fold(worst, |w, e| w.max(e.abs()));
    }
    assert_eq!(steps_seen, 3);
    assert!(
        worst.to_degrees() < 0.05,
        "worst error {}°",
        worst.to_degrees()
    );
}

/// The shipped gaits by name, and the check of a configuration that walks one (none
/// for the paper's gait).
#[test]
fn the_shipped_gait_is_found_by_name_and_checked_in_a_configuration() {
    use gaitlab_sim::measured::{GAITS, builtin_gait};
    assert_eq!(GAITS.len(), 1);
    let table = builtin_gait("schwartz2008-free").unwrap().unwrap();
    assert_eq!(table.source, "schwartz2008-free (assets/gaits)");
    assert_eq!(table.len(), 51);
    assert_relative_eq!(table.cycle_s, 1.066);
    assert!(builtin_gait("nobody").is_none());
    let config = Config::default().walking_table(&table).unwrap();
    let model = config.model.build().unwrap();
    let direct = GaitCheck::of(&gait_of(&config), &model, &config.feasibility);
    assert_eq!(GaitCheck::of_measured(&config), Some(direct));
    assert_eq!(GaitCheck::of_measured(&Config::default()), None);
}

/// The switch-height warning both ways: a knee straighter around heel strike leaves
/// the swing ankle above the ground at the switch, one bent 10° more below it;
/// each warning says which and names its number. The highest point is the maximum of
/// the swing ankle's height over the step.
#[test]
fn the_switch_height_warns_above_and_below_the_ground() {
    let bumped = |amplitude: f64| {
        let mut t = schwartz();
        for (k, p) in t.knee_flexion_deg.iter_mut().zip(&t.cycle_pct) {
            let d = p.min(100.0 - p);
            *k += amplitude * (-(d / 6.0).powi(2)).exp();
        }
        Config::default().walking_table(&t).unwrap()
    };
    let foot = FeasibilityParams::default();
    // (straighter at heel strike, the shank tilted forward less: the ankle rises)
    for (amplitude, word) in [(-20.0, "above"), (10.0, "below")] {
        let config = bumped(amplitude);
        let gait = gait_of(&config);
        let check = GaitCheck::of(&gait, &config.model.build().unwrap(), &foot);
        let h = check.switch_height_m;
        assert!(h.abs() > 0.02, "{amplitude}: {h}");
        assert_eq!(h > 0.0, word == "above", "{amplitude}: {h}");
        let w = check
            .warnings
            .iter()
            .find(|w| w.starts_with("switch height"))
            .unwrap_or_else(|| panic!("{:?}", check.warnings));
        assert!(w.contains(&format!("{:+.1} cm", 100.0 * h)), "{w}");
        assert!(w.contains(&format!("cm {word} the ground")), "{w}");
        // the highest point is the maximum over the step
        let tc = gait.period();
        let top = (0..=1000)
            .map(|i| gait.reference(tc * i as f64 / 1000.0).swing_tip[1])
            .fold(f64::NEG_INFINITY, f64::max);
        assert_relative_eq!(check.highest_swing_ankle.height_m, top);
    }
    let paper = Config::default();
    let check = GaitCheck::of(&gait_of(&paper), &paper.model.build().unwrap(), &foot);
    assert_relative_eq!(check.highest_swing_ankle.height_m, 0.05, epsilon = 1e-9);
    assert_relative_eq!(check.highest_swing_ankle.t_s, 0.5, epsilon = 1e-9);
}

/// Each of a measured gait's columns passes through the table's samples.
#[test]
fn every_column_passes_through_its_samples() {
    let config = schwartz_config();
    let table = config.gait.table.clone().unwrap();
    let gait = gait_of(&config);
    let measured = gait.measured().unwrap();
    let columns: [(&str, &Vec<f64>); 4] = [
        ("hip_flexion_deg", &table.hip_flexion_deg),
        ("knee_flexion_deg", &table.knee_flexion_deg),
        ("ankle_dorsiflexion_deg", &table.ankle_dorsiflexion_deg),
        ("pelvis_tilt_deg", &table.pelvis_tilt_deg),
    ];
    for (name, values) in columns {
        assert!(!values.is_empty(), "{name}");
        // an inner sample (0 % and 100 % meet at their mean)
        let k = values.len() / 3;
        let at = measured.column_at(name, table.cycle_pct[k]).unwrap();
        assert!(
            (at[0] - values[k]).abs() < 1e-9,
            "{name}: {at:?} against {}",
            values[k]
        );
    }
    assert_eq!(measured.column_at("no_such_column", 10.0), None);
}

/// The cycle's percent at local step time t: the stance leg at 50 t / T_c (0 at heel
/// strike, 50 at the switch), the swing leg half a cycle ahead of it.
#[test]
fn the_stance_and_the_swing_leg_are_half_a_cycle_apart() {
    let gait = gait_of(&schwartz_config());
    let m = gait.measured().unwrap();
    let tc = m.period();
    assert_eq!(m.cycle_pct_at(0.0), (0.0, 50.0));
    let (stance, swing) = m.cycle_pct_at(0.5 * tc);
    assert_relative_eq!(stance, 25.0, max_relative = 1e-15);
    assert_relative_eq!(swing, 75.0, max_relative = 1e-15);
    let (stance, swing) = m.cycle_pct_at(tc);
    assert_relative_eq!(stance, 50.0, max_relative = 1e-15);
    assert_relative_eq!(swing, 100.0, max_relative = 1e-15);
}
