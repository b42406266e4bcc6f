//! gaitlab against an independent reference: `tools/reference.py` derives the model
//! symbolically with sympy from eq. (2) and the Lagrangian, solves the IK by Newton
//! iteration and simulates the closed loop with its own RK4. Its output is
//! `src/sim/tests/data/reference.json`; regenerate it with `python3 tools/reference.py`.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use serde_json::Value;

use gaitlab_sim::gait::GaitParams;
use gaitlab_sim::metrics::Metrics;
use gaitlab_sim::{self as sim, BipedModel, Config, ControllerKind, N};

fn reference() -> Value {
    let text = include_str!("data/reference.json");
    serde_json::from_str(text).expect("reference.json parses")
}

fn vec5(v: &Value) -> [f64; N] {
    let a = v.as_array().expect("array");
    assert_eq!(a.len(), N);
    std::array::from_fn(|i| a[i].as_f64().unwrap())
}

fn mat5(v: &Value) -> [[f64; N]; N] {
    let a = v.as_array().expect("rows");
    std::array::from_fn(|i| vec5(&a[i]))
}

fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * (1.0 + want.abs()),
        "{what}: gaitlab {got} vs reference {want}"
    );
}

#[test]
fn model_matrices_match_the_symbolic_reference() {
    let r = reference();
    let model = BipedModel::paper();
    let cases = r["model_cases"].as_array().unwrap();
    assert_eq!(cases.len(), 4);
    for case in cases {
        let name = case["name"].as_str().unwrap();
        let theta = vec5(&case["theta"]);
        let w = vec5(&case["theta_dot"]);
        let tau = vec5(&case["tau_theta"]);
        let abs = model.dynamics_theta(&theta, &w);
        let rel = abs.to_relative();
        for (label, m, want) in [
            ("D", abs.mass_matrix, mat5(&case["D"])),
            ("C", abs.coriolis_matrix, mat5(&case["C"])),
            ("Dq", rel.mass_matrix, mat5(&case["Dq"])),
            ("Cq", rel.coriolis_matrix, mat5(&case["Cq"])),
        ] {
            for i in 0..N {
                for j in 0..N {
                    close(
                        &format!("case {name} {label}[{i}][{j}]"),
                        m[(i, j)],
                        want[i][j],
                        1e-12,
                    );
                }
            }
        }
        let (g, gq) = (vec5(&case["G"]), vec5(&case["Gq"]));
        let acc = model.forward_dynamics_theta(&theta, &w, &tau).unwrap();
        let want_acc = vec5(&case["theta_ddot"]);
        for i in 0..N {
            close(&format!("case {name} G[{i}]"), abs.gravity[i], g[i], 1e-12);
            close(
                &format!("case {name} Gq[{i}]"),
                rel.gravity[i],
                gq[i],
                1e-12,
            );
            close(
                &format!("case {name} theta_ddot[{i}]"),
                acc[i],
                want_acc[i],
                1e-10,
            );
        }
        close(
            &format!("case {name} energy"),
            model.total_energy_theta(&theta, &w),
            case["energy"].as_f64().unwrap(),
            1e-12,
        );
        let tip = model.swing_tip(&theta);
        let want_tip = case["swing_tip"].as_array().unwrap();
        close("swing tip x", tip[0], want_tip[0].as_f64().unwrap(), 1e-13);
        close("swing tip y", tip[1], want_tip[1].as_f64().unwrap(), 1e-13);
    }
}

fn reference_gait_params(r: &Value) -> GaitParams {
    let p = &r["gait"]["params"];
    let f = |k: &str| p[k].as_f64().unwrap();
    GaitParams {
        step_length_m: f("L_SL"),
        step_period_s: f("T_c"),
        max_clearance_m: f("H_F"),
        max_clearance_time_s: f("T_F"),
        max_clearance_x_m: f("X_F"),
        hip_half_travel_m: f("x_hip"),
        hip_height_m: f("H_hip"),
        ..GaitParams::default()
    }
}

#[test]
fn gait_matches_the_newton_ik_reference() {
    let r = reference();
    let gait = reference_gait_params(&r)
        .build(&BipedModel::paper())
        .unwrap();
    let samples = r["gait"]["samples"].as_array().unwrap();
    assert!(samples.len() >= 5);
    for s in samples {
        let t = s["t"].as_f64().unwrap();
        let got = gait.reference(t);
        let (hip, tip) = gait.cartesian(t);
        close(
            &format!("X_SL({t})"),
            tip[0][0],
            s["X_SL"].as_f64().unwrap(),
            1e-13,
        );
        close(
            &format!("Y_SL({t})"),
            tip[0][1],
            s["Y_SL"].as_f64().unwrap(),
            1e-13,
        );
        close(
            &format!("Yddot_SL({t})"),
            tip[2][1],
            s["Yddot_SL"].as_f64().unwrap(),
            1e-12,
        );
        close(
            &format!("X_hip({t})"),
            hip[0][0],
            s["X_hip"].as_f64().unwrap(),
            1e-13,
        );
        close(
            &format!("Xddot_hip({t})"),
            hip[2][0],
            s["Xddot_hip"].as_f64().unwrap(),
            1e-12,
        );
        for (label, mine, want) in [
            ("q_d", got.q, vec5(&s["q_d"])),
            ("qdot_d", got.q_dot, vec5(&s["qdot_d"])),
            ("qddot_d", got.q_ddot, vec5(&s["qddot_d"])),
        ] {
            for i in 0..N {
                close(&format!("{label}[{i}]({t})"), mine[i], want[i], 1e-10);
            }
        }
    }
}

fn run_like_reference(r: &Value, kind: ControllerKind, disturbed: bool) -> sim::RunOutput {
    let mut config = Config {
        gait: reference_gait_params(r),
        ..Default::default()
    };
    config.controller.kind = kind;
    config.disturbance.enabled = disturbed;
    sim::run(&config).unwrap()
}

fn compare_run(label: &str, out: &sim::RunOutput, want: &Value) {
    let m = Metrics::from_samples(&out.samples);
    let (rms, max_e, max_tau) = (
        vec5(&want["rms_e"]),
        vec5(&want["max_abs_e"]),
        vec5(&want["max_abs_tau"]),
    );
    for i in 0..N {
        close(
            &format!("{label} rms_e[{i}]"),
            m.rms_error_rad[i],
            rms[i],
            1e-8,
        );
        close(
            &format!("{label} max_abs_e[{i}]"),
            m.max_abs_error_rad[i],
            max_e[i],
            1e-8,
        );
        close(
            &format!("{label} max_abs_tau[{i}]"),
            m.max_abs_torque_nm[i],
            max_tau[i],
            1e-8,
        );
    }
    let samples = want["samples"].as_array().unwrap();
    assert!(
        samples.len() >= 4,
        "{label}: {} reference samples",
        samples.len()
    );
    for s in samples {
        let t = s["t"].as_f64().unwrap();
        let k = (t / out.dt_s).round() as usize;
        let mine = &out.samples[k];
        assert!((mine.t_s - t).abs() < 1e-12);
        for (name, got, exp) in [
            ("q", mine.q, vec5(&s["q"])),
            ("q_dot", mine.q_dot, vec5(&s["q_dot"])),
            ("e", mine.error, vec5(&s["e"])),
            ("tau", mine.tau, vec5(&s["tau_q"])),
        ] {
            for i in 0..N {
                close(&format!("{label} {name}[{i}]({t})"), got[i], exp[i], 1e-7);
            }
        }
    }
}

#[test]
fn ctc_case1_matches_the_reference_simulation() {
    let r = reference();
    let out = run_like_reference(&r, ControllerKind::Ctc, false);
    compare_run("ctc case 1", &out, &r["ctc_case1"]);
}

#[test]
fn disturbed_runs_match_the_reference_simulation() {
    let r = reference();
    let d = &r["smc_vs_ctc_disturbed"];
    compare_run(
        "ctc",
        &run_like_reference(&r, ControllerKind::Ctc, true),
        &d["ctc"],
    );
    compare_run(
        "smc sat",
        &run_like_reference(&r, ControllerKind::SmcBoundaryLayer, true),
        &d["smc_sat"],
    );
    compare_run(
        "smc sign",
        &run_like_reference(&r, ControllerKind::SmcSign, true),
        &d["smc_sign"],
    );
}
