//! Runs of the adaptive law: V never increases, the pack is learnt, bounds, divergence, the report.

use super::*;

/// V = ½ sᵀ D_q s + ½ p̃ᵀ Γ⁻¹ p̃ of a sample, with D_q the plant's.
fn lyapunov(c: &Config, plant: &BipedModel, truth: &[f64; NUM_PARAMS], s: &Sample) -> f64 {
    let law = EstimateLaw::new(&c.controller, &c.model.build().unwrap());
    let d = plant.dynamics_q(&s.q, &s.q_dot).mass_matrix;
    let sv = Vector5::from(s.sliding_surface);
    let p_err: f64 = (0..NUM_PARAMS)
        .map(|m| (s.estimate[m] - truth[m]).powi(2) / law.gain[m])
        .sum();
    0.5 * sv.dot(&(d * sv)) + 0.5 * p_err
}

/// On the model plus an unknown pack, without disturbance, V never increases within a
/// step (to the integration's error: 1e-9 of V per sample), and falls overall; the
/// law tracks five times better than CTC over the last step and learns the stance
/// leg's first moments μ₁, μ₂ to 5 % (the gait swings them, so gravity excites them).
#[test]
fn lyapunov_function_never_increases_and_the_pack_is_learnt() {
    let steps = 6;
    let c = pack_case(ControllerKind::Adaptive, steps);
    let out = gaitlab_sim::run(&c).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    let plant = c.plant.build(&c.model).unwrap();
    let truth = physical_parameters(&plant);
    let mut rises = 0;
    for w in out.samples.windows(2) {
        if w[0].step != w[1].step {
            continue;
        }
        let (v0, v1) = (
            lyapunov(&c, &plant, &truth, &w[0]),
            lyapunov(&c, &plant, &truth, &w[1]),
        );
        assert!(
            v1 <= v0 + 1e-9 * v0.max(1e-6),
            "V rose {v0} -> {v1} at {}",
            w[1].t_s
        );
        rises += (v1 > v0) as usize;
    }
    assert!(
        rises < out.samples.len() / 100,
        "{rises} rises within rounding"
    );
    let v_start = lyapunov(&c, &plant, &truth, &out.samples[1]);
    let v_end = lyapunov(&c, &plant, &truth, out.samples.last().unwrap());
    assert!(v_end < 0.5 * v_start, "V {v_start} -> {v_end}");

    let ctc = gaitlab_sim::run(&pack_case(ControllerKind::Ctc, steps)).unwrap();
    let (adaptive_rms, ctc_rms) = (
        rms_last_steps(&out.samples, 1),
        rms_last_steps(&ctc.samples, 1),
    );
    assert!(
        adaptive_rms < ctc_rms / 5.0,
        "{adaptive_rms} vs CTC {ctc_rms}"
    );

    let l = c.model.links().map(|k| k.length_m);
    let est = base_parameters(&l, &out.samples.last().unwrap().estimate);
    let tru = base_parameters(&l, &truth);
    let start = base_parameters(&l, &out.samples[0].estimate);
    for j in [0, 1] {
        let rel = (est.first_moment[j] / tru.first_moment[j] - 1.0).abs();
        assert!(
            rel < 0.05,
            "μ{} {} vs {}",
            j + 1,
            est.first_moment[j],
            tru.first_moment[j]
        );
        // and it moved there from Table II's, 25 % or more away
        assert!((start.first_moment[j] / tru.first_moment[j] - 1.0).abs() > 0.2);
    }
}

/// Under the other laws the estimate stays the controller model's, bit for bit.
#[test]
fn other_laws_leave_the_estimate_alone() {
    let c = pack_case(ControllerKind::SmcBoundaryLayer, 2);
    let out = gaitlab_sim::run(&c).unwrap();
    let p0 = physical_parameters(&c.model.build().unwrap());
    assert!(out.samples.iter().all(|s| s.estimate == p0));
}

/// Tight bounds hold every estimate within them: at most 5 % above the model, the
/// pack's first moments are clamped at the bound, and the run ends normally.
#[test]
fn estimates_at_a_bound_are_clamped() {
    let mut c = pack_case(ControllerKind::Adaptive, 2);
    c.controller.estimate_max_ratio = 1.05;
    c.controller.estimate_min_ratio = 0.95;
    let out = gaitlab_sim::run(&c).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    let law = EstimateLaw::new(&c.controller, &c.model.build().unwrap());
    for s in &out.samples {
        for m in 0..NUM_PARAMS {
            assert!(s.estimate[m] <= law.upper[m] && s.estimate[m] >= law.lower[m]);
        }
    }
    let last = out.samples.last().unwrap();
    let at_bound = (0..NUM_PARAMS)
        .filter(|&m| last.estimate[m] == law.upper[m])
        .count();
    assert!(at_bound >= 1, "the pack pushes some estimate to its bound");
}

/// A run that diverges anyway (an absurd adaptation gain) stops with the failure any
/// law reports, and the adaptive gains to change; no panic. A sweep still classes it.
#[test]
fn a_diverging_adaptive_run_names_the_adaptive_gains() {
    let mut c = pack_case(ControllerKind::Adaptive, 2);
    c.controller.adaptation_gain = [1e7; NUM_PARAMS];
    c.controller.estimate_max_ratio = 1000.0;
    c.controller.estimate_min_ratio = 1e-3;
    let out = gaitlab_sim::run(&c).unwrap();
    let err = out.error.expect("it diverges");
    let msg = err.to_string();
    assert!(
        msg.contains("controller.adaptation_gain") && msg.contains("controller.damping"),
        "{msg}"
    );
    assert!(!matches!(
        err.root(),
        gaitlab_sim::SimError::Adaptive { .. }
    ));
    assert!(msg.starts_with(&err.root().to_string()), "{msg}");
}

/// The summary's report: initial and final estimates are the first and last samples',
/// the truth is the plant's with the legs as they stand at the last sample (a plant
/// whose legs differ, so that the swap shows), and the first moments and inertias are
/// the base parameters of each.
#[test]
fn the_estimate_report_holds_the_runs_start_end_and_truth() {
    use gaitlab_sim::estimates::{EstimateReport, plant_parameters_at};
    let mut c = pack_case(ControllerKind::Adaptive, 2);
    c.plant.mass_error_pct = [10.0, -20.0, 0.0, 30.0, -15.0];
    let out = gaitlab_sim::run(&c).unwrap();
    let (first, last) = (&out.samples[0], out.samples.last().unwrap());
    assert_eq!(last.stance_leg, 1, "two steps: leg B stands at the end");
    let truth_b = physical_parameters(&c.plant.relabeled().build(&c.model).unwrap());
    let truth_a = physical_parameters(&c.plant.build(&c.model).unwrap());
    assert_eq!(plant_parameters_at(&c, last).unwrap(), truth_b);
    assert_eq!(plant_parameters_at(&c, first).unwrap(), truth_a);
    assert_ne!(truth_a, truth_b);
    let r = EstimateReport::new(&c, first, last).unwrap();
    assert_eq!(r.parameters.len(), NUM_PARAMS);
    let l = c.model.links().map(|k| k.length_m);
    let (b0, b1, bt) = (
        base_parameters(&l, &first.estimate),
        base_parameters(&l, &last.estimate),
        base_parameters(&l, &truth_b),
    );
    for (m, p) in r.parameters.iter().enumerate() {
        assert_eq!(p.name, regressor::parameter_name(m));
        assert_eq!(p.unit, ["kg", "kg·m", "kg·m²"][m % 3]);
        assert_eq!(
            (p.estimate.initial, p.estimate.r#final, p.estimate.r#true),
            (first.estimate[m], last.estimate[m], truth_b[m])
        );
    }
    for j in 0..N {
        let mu = r.first_moments[j];
        assert_eq!(
            (mu.initial, mu.r#final, mu.r#true),
            (b0.first_moment[j], b1.first_moment[j], bt.first_moment[j])
        );
        let ji = r.inertias[j];
        assert_eq!(
            (ji.initial, ji.r#final, ji.r#true),
            (b0.inertia[j], b1.inertia[j], bt.inertia[j])
        );
    }
    assert_eq!(regressor::parameter_name(0), "stance_shank_mass");
    assert_eq!(regressor::parameter_name(7), "torso_first_moment");
    assert_eq!(regressor::parameter_name(14), "swing_shank_inertia");
}
