//! Multi-step walking: the relabeling, the step clock, dt, and what each step and sample records.

use super::*;

/// Four steps walk forward about 2 L_SL in the world frame, without divergence,
/// with the CTC and the disturbed SMC; the stance foot advances L_SL/2 per step.
#[test]
fn four_steps_walk_forward_two_step_lengths() {
    for name in ["case1", "case2-smc"] {
        let mut config = preset(name);
        config.simulation.steps = 4;
        let out = sim::run(&config).unwrap();
        assert!(out.error.is_none(), "{name}: {:?}", out.error);
        assert_eq!(out.samples.len(), 4 * 1000 + 1);
        assert_eq!(out.step_ends.len(), 4);
        let l = config.gait.step_length_m;
        let first = out.samples.first().unwrap();
        let last = out.samples.last().unwrap();
        let walked = last.hip_world[0] - first.hip_world[0];
        println!(
            "{name}: hip walked {walked:.4} m (2 L_SL = {:.4} m)",
            2.0 * l
        );
        assert!(
            (walked - 2.0 * l).abs() < 0.01 * l,
            "{name}: walked {walked}"
        );
        assert!((last.stance_x_m - 1.5 * l).abs() < 0.01 * l);
        // time stamps and step numbers
        for (k, s) in out.samples.iter().enumerate() {
            assert_relative_eq!(s.t_s, k as f64 * 1e-3, epsilon = 1e-12);
            assert_eq!(s.step, (k.saturating_sub(1)) / 1000);
        }
        assert_restarts_at_rest(&config, &out.samples);
    }
}

/// After each relabeling the walker restarts at rest (eq. 13 on q, q̇ reset to zero,
/// ∫e reset), in the posture the previous step ended in: step k's first sample (one
/// integrator step after the reset, at k·T + dt) is the first sample of a fresh run
/// started at rest from R q(T), R the relabeling of eq. (13), to rounding (the two
/// differ only in the global time k·T added to the stage times). Its rates are
/// q̇(dt) = q̈ dt + O(dt²), not the q̇(T) + q̈ dt a run without the reset would have.
fn assert_restarts_at_rest(config: &Config, samples: &[sim::Sample]) {
    let period = config.gait.step_period_s;
    let dt = config.simulation.dt_s;
    let mut restarts = 0;
    for k in 1..samples.len() {
        let (end, first) = (&samples[k - 1], &samples[k]);
        if first.step == end.step {
            continue;
        }
        restarts += 1;
        assert_eq!(first.step, end.step + 1);
        assert_eq!(first.stance_leg, 1 - end.stance_leg);
        assert_relative_eq!(first.t_s, first.step as f64 * period + dt, epsilon = 1e-9);
        // the new stance foot is where the old swing tip was
        assert_relative_eq!(first.stance_x_m, end.swing_tip_world[0], epsilon = 1e-12);
        let mut fresh = config.clone();
        fresh.simulation.initial_q_deg = coords::relabel(&end.q).map(f64::to_degrees);
        fresh.simulation.initial_q_dot_radps = [0.0; N];
        fresh.simulation.steps = 1;
        let mut from_rest = sim::Simulation::from_config(&fresh).unwrap();
        from_rest.advance().unwrap();
        let want = from_rest.sample();
        for i in 0..N {
            assert_relative_eq!(first.q[i], want.q[i], epsilon = 1e-12);
            assert_relative_eq!(first.q_dot[i], want.q_dot[i], epsilon = 1e-10);
            assert_relative_eq!(first.error[i], want.error[i], epsilon = 1e-12);
            assert_relative_eq!(
                first.tau[i],
                want.tau[i],
                epsilon = 1e-7,
                max_relative = 1e-9
            );
        }
    }
    assert_eq!(
        restarts,
        config.simulation.steps - 1,
        "one restart per relabeling"
    );
}

/// A gait whose step period is T_c = 0.8 s (T_F = T_c/2, so X_F = 0 still holds):
/// steps end at k·T_c, each has T_c/dt samples, the desired hip reaches +x_hip at each
/// step's end, and the hip advances 2 x_hip = L_SL/2 per step in the world.
fn walk_with_period(period: f64) -> (Config, sim::RunOutput) {
    let mut config = preset("case1");
    config.gait.step_period_s = period;
    config.gait.max_clearance_time_s = period / 2.0;
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    (config, out)
}

#[test]
fn a_step_period_other_than_one_second_sets_the_step_clock() {
    let period = 0.8;
    let (config, out) = walk_with_period(period);
    let dt = config.simulation.dt_s;
    let per_step = (period / dt).round() as usize;
    assert_eq!(per_step, 800);
    assert_relative_eq!(out.dt_s, period / per_step as f64, epsilon = 1e-15);
    assert_eq!(out.samples.len(), 3 * per_step + 1);
    assert_eq!(out.step_ends.len(), 3);
    let x_hip = config.gait.hip_half_travel_m;
    for (k, end) in out.step_ends.iter().enumerate() {
        assert_eq!(end.step, k);
        assert_relative_eq!(end.t_s, (k + 1) as f64 * period, epsilon = 1e-9);
        // the step's last sample: the hip's cubic (eq. 20) at its end, +x_hip
        let last = &out.samples[(k + 1) * per_step];
        assert_eq!(last.step, k);
        assert_relative_eq!(last.t_s, end.t_s, epsilon = 1e-12);
        assert_relative_eq!(
            last.hip_des_world[0] - last.stance_x_m,
            x_hip,
            epsilon = 1e-9
        );
        // and the swing tip's (eq. 14a) at +L_SL/2, on the ground
        let half = config.gait.step_length_m / 2.0;
        assert_relative_eq!(
            last.swing_tip_des_world[0] - last.stance_x_m,
            half,
            epsilon = 1e-9
        );
        assert!(last.swing_tip_des_world[1].abs() < 1e-9);
        assert_relative_eq!(end.swing_tip[0], half, epsilon = 1e-3);
        let first = &out.samples[k * per_step];
        if k == 0 {
            assert_relative_eq!(
                first.hip_des_world[0] - first.stance_x_m,
                -x_hip,
                epsilon = 1e-9
            );
            assert_relative_eq!(
                first.swing_tip_des_world[0] - first.stance_x_m,
                -half,
                epsilon = 1e-9
            );
        }
    }
    for (k, s) in out.samples.iter().enumerate() {
        assert_relative_eq!(s.t_s, k as f64 * dt, epsilon = 1e-9);
        assert_eq!(s.step, k.saturating_sub(1) / per_step);
    }
    let walked = out.samples.last().unwrap().hip_world[0] - out.samples[0].hip_world[0];
    let l = config.gait.step_length_m;
    assert!(
        (walked - 1.5 * l).abs() < 0.01 * l,
        "3 steps walked {walked} m, not 3 L_SL/2"
    );
    assert_restarts_at_rest(&config, &out.samples);
}

/// A dt that does not divide T_c is rounded down to one that does.
#[test]
fn dt_is_rounded_to_fill_the_step() {
    let mut config = preset("case1");
    config.simulation.dt_s = 0.0007;
    let out = sim::run(&config).unwrap();
    assert_relative_eq!(out.dt_s, 1.0 / 1429.0, epsilon = 1e-15);
    assert_eq!(out.samples.len(), 1430);
    assert_relative_eq!(out.samples.last().unwrap().t_s, 1.0, epsilon = 1e-12);
}

/// Each step's end record holds the state at the step's last instant: its error is
/// that of the step's last sample (t = (k + 1) T_c, before the relabeling), on every
/// step, under a controller that leaves an error (SMC under the disturbance).
#[test]
fn step_ends_hold_the_last_instant_of_each_step() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    assert_eq!(out.step_ends.len(), 3);
    for end in &out.step_ends {
        let last = out.samples.iter().rfind(|s| s.step == end.step).unwrap();
        assert!(
            (last.t_s - (end.step + 1) as f64).abs() < 1e-9,
            "t {}",
            last.t_s
        );
        assert_eq!(end.t_s, last.t_s);
        assert_eq!(end.error, last.error, "step {}", end.step);
        assert_eq!(end.swing_tip[0] + last.stance_x_m, last.swing_tip_world[0]);
        assert!(
            end.error.iter().any(|e| e.abs() > 1e-6),
            "a nonzero error to compare"
        );
    }
}

/// The desired posture drawn beside the walker is the posture of q_d at the current
/// time: the same angles as the sample's q_des, and its hip and swing tip are the
/// gait's Cartesian paths (the IK round trip), at every substep checked.
#[test]
fn the_desired_pose_is_the_posture_of_q_d_now() {
    let mut config = preset("case1");
    config.simulation.steps = 2;
    let model = config.model.build().unwrap();
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    let mut checked = 0;
    let mut k = 0;
    while !sim.finished() {
        if k % 37 == 0 || sim.state().substep <= 1 {
            let s = sim.sample();
            let pose = sim.desired_pose();
            assert_eq!(
                pose,
                model.pose(&coords::theta_from_q(&s.q_des)),
                "t = {}",
                s.t_s
            );
            for c in 0..2 {
                let hip = s.hip_des_world[c] - if c == 0 { s.stance_x_m } else { 0.0 };
                let tip = s.swing_tip_des_world[c] - if c == 0 { s.stance_x_m } else { 0.0 };
                assert!((pose.hip[c] - hip).abs() < 1e-9, "t = {}", s.t_s);
                assert!((pose.swing_tip[c] - tip).abs() < 1e-9, "t = {}", s.t_s);
            }
            checked += 1;
        }
        sim.advance().unwrap();
        k += 1;
    }
    // every 37th of the 2000 steps (55), and the first substeps of the two steps
    // (k = 1 and 1001; k = 0 is a 37th)
    assert_eq!(checked, 57);
}

/// A step records every joint that is at its torque limit during the step, at the
/// step's start time: a step that starts at the limit (the sample before it) has
/// that joint's last saturation at the sample's time, also where the torque leaves
/// the limit within the step.
#[test]
fn a_step_that_starts_at_a_limit_records_its_time() {
    let mut config = preset("case1");
    config.actuators.torque_limit_nm = [300.0, 200.0, f64::INFINITY, f64::INFINITY, f64::INFINITY];
    let mut sim = sim::Simulation::from_config(&config).unwrap();
    let (mut checked, mut leaves) = (0, 0);
    while !sim.finished() {
        let before = sim.sample();
        sim.advance().unwrap();
        let after = sim.sample();
        for i in 0..N {
            if before.saturated[i] {
                let last = sim.state().last_saturation_s[i];
                assert!(
                    (last - before.t_s).abs() < 1e-12,
                    "joint {i} at t = {}: {last}",
                    before.t_s
                );
                checked += 1;
                leaves += !after.saturated[i] as usize;
            }
        }
    }
    assert!(
        checked > 10 && leaves > 0,
        "{checked} steps at a limit, {leaves} leaving it"
    );
}

/// The postures a sample carries are forward kinematics (eq. 2) of its q and q_d, on
/// the links' lengths (which a payload or a mass error leaves alone), in the stance
/// frame; the hip and swing tip recorded in the world are theirs, moved to the foot.
#[test]
fn a_samples_postures_are_the_kinematics_of_q_and_q_des() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 2;
    config.plant.payload_kg = 15.0;
    config.plant.mass_error_pct = [10.0, -5.0, 20.0, 0.0, 5.0];
    let model = config.model.build().unwrap();
    let out = sim::run(&config).unwrap();
    for s in out.samples.iter().step_by(97) {
        assert_eq!(
            s.pose,
            model.pose(&coords::theta_from_q(&s.q)),
            "t = {}",
            s.t_s
        );
        assert_eq!(s.pose_des, model.pose(&coords::theta_from_q(&s.q_des)));
        assert_eq!(s.pose.stance_foot, [0.0, 0.0]);
        assert_eq!(s.hip_world, [s.stance_x_m + s.pose.hip[0], s.pose.hip[1]]);
        assert_eq!(
            s.swing_tip_world,
            [s.stance_x_m + s.pose.swing_tip[0], s.pose.swing_tip[1]]
        );
    }
}
