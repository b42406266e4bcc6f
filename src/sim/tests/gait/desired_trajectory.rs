//! The desired trajectory: rates, relabeling, the edge of reach, a gait that does not repeat.

use super::*;

/// q̇_d and q̈_d are the derivatives of q_d (checked against central differences).
#[test]
fn desired_rates_are_the_derivatives_of_the_desired_angles() {
    let g = paper_gait();
    let h = 1e-5;
    for t in [0.05, 0.2, 0.37, 0.5, 0.81, 0.95] {
        let (a, r, b) = (g.reference(t - h), g.reference(t), g.reference(t + h));
        for i in 0..N {
            let v = (b.q[i] - a.q[i]) / (2.0 * h);
            let acc = (b.q_dot[i] - a.q_dot[i]) / (2.0 * h);
            assert_relative_eq!(r.q_dot[i], v, epsilon = 1e-7, max_relative = 1e-6);
            assert_relative_eq!(r.q_ddot[i], acc, epsilon = 1e-6, max_relative = 1e-6);
        }
    }
}

/// The default gait starts at the paper's stance posture and is periodic under the
/// relabeling: eq. (13) maps q_d(T_c) to q_d(0), and the desired rates vanish at both
/// ends so the velocity reset loses nothing.
#[test]
fn relabeling_maps_the_end_of_a_step_to_its_start() {
    let g = paper_gait();
    let start = g.reference(0.0);
    let end = g.reference(g.period());
    // q0 = −10°, q1 = 15°, q2 = −25° (the stance leg and torso of the paper's posture)
    for (i, deg) in [(0, -10.0), (1, 15.0), (2, -25.0)] {
        assert_relative_eq!(start.q[i].to_degrees(), deg, epsilon = 1e-4);
    }
    // the knee-forward swing leg mirrors the stance triangle: q4 = q1
    assert_relative_eq!(start.q[4], start.q[1], epsilon = 1e-5);
    let mapped = coords::relabel(&end.q);
    for i in 0..N {
        // 1e-5: the defaults are 6-digit roundings, L_SL = 1.136045 vs 4 x_hip = 1.136044
        assert_relative_eq!(mapped[i], start.q[i], epsilon = 1e-5);
        assert!(start.q_dot[i].abs() < 1e-12 && end.q_dot[i].abs() < 1e-12);
    }
    // with L_SL exactly 4 x_hip the map is exact to rounding
    let exact = GaitParams {
        step_length_m: 4.0 * 0.284011,
        ..GaitParams::default()
    }
    .build(&BipedModel::paper())
    .unwrap();
    let mapped = coords::relabel(&exact.reference(1.0).q);
    for i in 0..N {
        assert_relative_eq!(mapped[i], exact.reference(0.0).q[i], epsilon = 1e-13);
    }
}

/// The reference is checked at 2001 instants when the gait is built, but a run asks
/// for it at every half step (40,001 instants at 20,000 steps per step, any instant on
/// the analytic path): at a gait barely within reach, an instant between two checked
/// ones used to panic in the IK. Such instants now take the nearest posture, finite.
#[test]
fn a_gait_at_the_edge_of_reach_gives_a_finite_reference_everywhere() {
    let model = BipedModel::paper();
    // T_F off the grid of checked instants (X_F where the cubic passes then), and the
    // highest clearance the legs accept: the swing tip comes closest to the hip
    // between two checked instants
    let tf = 0.50037;
    let d = GaitParams::default();
    let x_f = GaitParams {
        max_clearance_time_s: tf,
        ..d.clone()
    }
    .build(&model)
    .unwrap()
    .polynomial()
    .unwrap()
    .swing_x
    .eval(tf, 0);
    let at = |clearance: f64| GaitParams {
        max_clearance_time_s: tf,
        max_clearance_x_m: x_f,
        max_clearance_m: clearance,
        ..d.clone()
    };
    let (mut ok, mut bad) = (0.05, 0.85);
    while bad - ok > 1e-12 {
        let mid = 0.5 * (ok + bad);
        if at(mid).build(&model).is_ok() {
            ok = mid;
        } else {
            bad = mid;
        }
    }
    let g = at(ok).build(&model).unwrap();
    for t in times(g.period(), 400_000) {
        let r = g.reference(t);
        for v in r.q.iter().chain(&r.q_dot).chain(&r.q_ddot) {
            assert!(v.is_finite(), "t = {t}: {r:?}");
        }
    }
}

/// A gait that does not repeat (L_SL = 0.8 m with x_hip left at 0.284 m): the jump the
/// reference makes at the step change is what the tracking error does there under
/// CTC, the defect names the joint and the x_hip = L_SL/4 that removes it, and that
/// value does remove it. The default gait has none.
#[test]
fn a_gait_that_does_not_repeat_is_named_with_its_fix() {
    use gaitlab_sim::{self as sim, Config};
    assert!(paper_gait().periodicity_defect().is_none());
    assert!(
        paper_gait()
            .step_change_jump()
            .iter()
            .all(|j| j.abs() < 1e-4)
    );
    let mut config = Config::default();
    config.gait.step_length_m = 0.8;
    config.simulation.steps = 2;
    let model = config.model.build().unwrap();
    let gait = config.gait.build(&model).unwrap();
    let jump = gait.step_change_jump();
    let d = gait
        .periodicity_defect()
        .expect("L_SL = 0.8 m with x_hip = 0.284 m jumps");
    let worst = (0..N)
        .max_by(|&a, &b| jump[a].abs().total_cmp(&jump[b].abs()))
        .unwrap();
    assert_eq!(d.joint, worst);
    assert!((d.jump_deg - jump[worst].to_degrees()).abs() < 1e-12);
    assert!(d.jump_deg.abs() > 20.0, "{d}");
    assert_eq!(d.hip_half_travel_m, 0.2);
    let text = d.to_string();
    assert!(
        text.contains(&format!("q{} (", d.joint)) && text.contains("gait.hip_half_travel_m = 0.2"),
        "{text}"
    );
    // started on its gait, CTC tracks it exactly until the step change, where the error
    // jumps by the reference's jump (the velocity reset adds nothing: q̇_d = 0 there)
    let start = gait.reference(0.0);
    config.simulation.initial_q_deg = start.q.map(f64::to_degrees);
    let out = sim::run(&config).unwrap();
    let last_of_first = out.samples.iter().rfind(|s| s.step == 0).unwrap();
    let first_of_second = out.samples.iter().find(|s| s.step == 1).unwrap();
    assert!(
        last_of_first.error.iter().all(|e| e.abs() < 1e-9),
        "{:?}",
        last_of_first.error
    );
    for i in 0..N {
        assert!(
            (first_of_second.error[i] - jump[i]).abs() < 2e-3,
            "q{i}: error {} after the step change, reference jump {}",
            first_of_second.error[i],
            jump[i]
        );
    }
    // the fix removes it
    config.gait.hip_half_travel_m = d.hip_half_travel_m;
    let fixed = config.gait.build(&model).unwrap();
    assert!(
        fixed.periodicity_defect().is_none(),
        "{:?}",
        fixed.step_change_jump()
    );
}
