//! The parts of the sampled controller one at a time: what the samples record, the
//! law's own state, the lag, the rotors, the switch, and what is refused.

use gaitlab_sim::closed_loop::ClosedLoop;
use gaitlab_sim::{
    ActuatorParams, Config, ConfigError, ControllerKind, SimError, Simulation, VelocityEstimate,
};

use super::preset;

const N: usize = 5;

fn run_samples(config: &Config) -> Vec<gaitlab_sim::Sample> {
    let mut sim = Simulation::new(&config.validated().unwrap());
    let mut out = vec![sim.sample()];
    while !sim.finished() {
        sim.advance().unwrap();
        out.push(sim.sample());
    }
    out
}

#[test]
fn a_continuous_run_records_no_hardware() {
    let samples = run_samples(&preset("case1", 1));
    assert!(samples.iter().all(|s| s.hardware.is_none()));
    let mut c = preset("case1", 1);
    c.controller.rate_hz = 500.0;
    let samples = run_samples(&c);
    assert!(samples.iter().all(|s| s.hardware.is_some()));
}

/// At 250 Hz (4 integrator steps a period) the command is held for 4 rows, changes
/// only at the instants, and with no lag nor limit is the torque the joints get.
#[test]
fn the_command_is_held_between_instants() {
    let mut c = preset("case2-smc", 1);
    c.controller.rate_hz = 250.0;
    let samples = run_samples(&c);
    for (n, pair) in samples.windows(2).enumerate() {
        let (a, b) = (pair[0].hardware.unwrap(), pair[1].hardware.unwrap());
        assert_eq!(pair[0].tau, a.tau_cmd);
        if (n + 1) % 4 != 0 {
            assert_eq!(a.tau_cmd, b.tau_cmd, "held over row {}", n + 1);
            assert_eq!(a.q_meas, b.q_meas);
        }
    }
    let changes = samples
        .windows(2)
        .filter(|p| p[0].hardware.unwrap().tau_cmd != p[1].hardware.unwrap().tau_cmd)
        .count();
    assert!(
        changes >= 240,
        "a new command at (nearly) every instant: {changes}"
    );
}

/// Encoders round every measured angle to a count; the differenced rates are the
/// first-order filter of (q_m,k − q_m,k−1) / T_s with α = 1 − exp(−2π f_c T_s).
#[test]
fn encoders_and_the_rate_filter_do_what_they_say() {
    let mut c = preset("case2-ctc", 1);
    c.controller.rate_hz = 500.0;
    c.sensors.encoder_counts_per_rev = 2048;
    c.sensors.velocity = VelocityEstimate::Difference;
    c.sensors.velocity_cutoff_hz = 50.0;
    let samples = run_samples(&c);
    let delta = std::f64::consts::TAU / 2048.0;
    let t_s = 0.002;
    let alpha = 1.0 - (-std::f64::consts::TAU * 50.0 * t_s).exp();
    // the instants are every second row (dt = 1 ms)
    let instants: Vec<_> = samples
        .iter()
        .step_by(2)
        .map(|s| s.hardware.unwrap())
        .collect();
    assert_eq!(instants[0].q_dot_est, samples[0].q_dot, "y₀ = r₀ = q̇(0)");
    for w in instants.windows(2) {
        for j in 0..N {
            let counts = w[1].q_meas[j] / delta;
            assert!((counts - counts.round()).abs() < 1e-9, "a whole count");
            let r = (w[1].q_meas[j] - w[0].q_meas[j]) / t_s;
            let y = w[0].q_dot_est[j] + alpha * (r - w[0].q_dot_est[j]);
            assert!((w[1].q_dot_est[j] - y).abs() < 1e-12, "joint {j}");
        }
    }
    for (s, h) in samples.iter().step_by(2).zip(&instants) {
        for j in 0..N {
            assert!((h.q_meas[j] - s.q[j]).abs() <= 0.5 * delta + 1e-12);
        }
    }
}

/// The noise is the same for the same seed and another for another seed.
#[test]
fn noise_is_reproducible_by_its_seed() {
    let mut c = preset("case1", 1);
    c.controller.rate_hz = 1000.0;
    c.sensors.noise_deg = 0.05;
    c.sensors.seed = 4;
    let a = run_samples(&c);
    let b = run_samples(&c);
    assert_eq!(a.last().unwrap().q, b.last().unwrap().q);
    c.sensors.seed = 5;
    let other = run_samples(&c);
    assert_ne!(a.last().unwrap().q, other.last().unwrap().q);
    let spread: f64 = a
        .iter()
        .map(|s| (s.hardware.unwrap().q_meas[2] - s.q[2]).powi(2))
        .sum::<f64>()
        / a.len() as f64;
    let sd_deg = spread.sqrt().to_degrees();
    assert!(
        (sd_deg - 0.05).abs() < 0.01,
        "measured − true has σ {sd_deg}°"
    );
}

/// SMC's ∫e advances once a period by forward Euler: ∫e_{k+1} = ∫e_k + T_s e_k with
/// the measured error.
#[test]
fn the_error_integral_advances_once_a_period() {
    let mut c = preset("case2-smc", 1);
    c.controller.rate_hz = 200.0;
    let valid = c.validated().unwrap();
    let mut sim = Simulation::new(&valid);
    let gait = valid.gait().clone();
    let mut before = sim.state().error_integral;
    for n in 0..40usize {
        let meas = sim.sample().hardware.unwrap().q_meas;
        let r = gait.reference(n as f64 * 1e-3);
        sim.advance().unwrap();
        let after = sim.state().error_integral;
        if n % 5 == 0 {
            for j in 0..N {
                let want = before[j] + 0.005 * (meas[j] - r.q[j]);
                assert!((after[j] - want).abs() < 1e-12, "n={n} joint {j}");
            }
        } else {
            assert_eq!(after, before, "no change between instants (n={n})");
        }
        before = after;
    }
}

/// The lag is first order: over one integrator step with the input held, τ_a moves
/// by (1 − e^{−2π f_a dt}) of its gap to τ_in (RK4 to its order), and starts at τ_in(0).
#[test]
fn the_actuator_lag_is_first_order() {
    let mut c = preset("case2-ctc", 1);
    c.controller.rate_hz = 100.0;
    c.actuators.bandwidth_hz = 30.0;
    let samples = run_samples(&c);
    let h0 = samples[0].hardware.unwrap();
    assert_eq!(samples[0].tau, h0.tau_cmd, "τ_a(0) = τ_in(0)");
    let decay = (-std::f64::consts::TAU * 30.0 * 1e-3f64).exp();
    let mut lagging = 0;
    for w in samples.windows(2) {
        let tau_in = w[0].hardware.unwrap().tau_cmd;
        for j in 0..N {
            let want = tau_in[j] + (w[0].tau[j] - tau_in[j]) * decay;
            let scale = 1.0 + (w[0].tau[j] - tau_in[j]).abs();
            assert!((w[1].tau[j] - want).abs() < 1e-5 * scale);
            if (w[0].tau[j] - tau_in[j]).abs() > 1.0 {
                lagging += 1;
            }
        }
    }
    assert!(
        lagging > 100,
        "the applied torque lags its command ({lagging} rows)"
    );
}

/// At the switch the commands in flight, the actuators' torques, the previous
/// measurement and the filter stay on their joints (eq. 13); the ankle's command is 0.
#[test]
fn the_switch_relabels_what_the_computer_holds() {
    let mut c = preset("case2-ctc", 2);
    // a 3 ms period: the switch at t = 1 s falls between two instants, so the first
    // step after it commits nothing new; a 9 ms delay keeps three commands in flight
    c.controller.rate_hz = 1.0 / 0.003;
    c.controller.delay_s = 0.009;
    c.sensors.velocity = VelocityEstimate::Difference;
    c.actuators.bandwidth_hz = 40.0;
    let valid = c.validated().unwrap();
    let mut sim = Simulation::new(&valid);
    let substeps = valid.substeps_per_step();
    for _ in 0..substeps {
        sim.advance().unwrap();
    }
    let hw = sim.sampled().unwrap();
    let (first, flying) = hw.in_flight();
    let (meas, filter) = hw.sensor_memory();
    let tau_a = hw.actuator_torque();
    assert!(flying.len() >= 2, "commands in flight at the switch");
    sim.advance().unwrap();
    let hw = sim.sampled().unwrap();
    let (first_after, flying_after) = hw.in_flight();
    let swap = |t: &[f64; N]| [0.0, t[4], -t[3], -t[2], t[1]];
    // the commands computed before the switch and still in flight after it, by index
    let mut kept = 0;
    for (i, b) in flying_after.iter().enumerate() {
        let k = first_after + i as u64;
        if let Some(a) = k.checked_sub(first).and_then(|i| flying.get(i as usize)) {
            assert_eq!(swap(a), *b, "command {k}");
            kept += 1;
        }
    }
    assert!(kept >= 1, "a command crossed the switch");
    let (meas_after, filter_after) = hw.sensor_memory();
    assert_eq!(meas_after, gaitlab_sim::coords::relabel(&meas));
    assert_eq!(filter_after, gaitlab_sim::coords::relabel(&filter));
    // and what a sample shows of the latest instant is relabeled too
    let shown = sim.sample().hardware.unwrap();
    assert_eq!(shown.q_meas, meas_after);
    assert_eq!(shown.q_dot_est, filter_after);
    // τ_a moved one step from its relabeled value towards the held command
    let relabeled = swap(&tau_a);
    let after = hw.actuator_torque();
    for j in 1..N {
        assert!(
            (after[j] - relabeled[j]).abs() < 0.3 * (1.0 + relabeled[j].abs()),
            "joint {j}"
        );
    }
    assert!(
        after[0].abs() < 0.3 * (1.0 + tau_a[0].abs()),
        "the ankle starts from 0"
    );
}

/// The rotors conserve energy: a torque-free plant with reflected inertia keeps
/// K + P (its K with ½ q̇ᵀ diag(N² J_r) q̇) to RK4's accuracy, and the rotor's kinetic
/// energy is the reflected inertia's.
#[test]
fn rotors_add_inertia_that_conserves_energy() {
    let mut c = Config::default();
    c.actuators.gear_ratio = [100.0, 80.0, 80.0, 80.0, 80.0];
    c.actuators.rotor_inertia_kgm2 = [3e-5, 5e-5, 5e-5, 5e-5, 5e-5];
    c.controller.rate_hz = 1000.0;
    let valid = c.validated().unwrap();
    let lp = ClosedLoop::new(
        valid.model().clone(),
        valid.plant().clone(),
        c.controller,
        gaitlab_sim::DisturbanceParams::default(),
        c.plant,
        c.actuators,
    );
    assert!(
        !lp.plant_is_model(),
        "the rotors make the plant another biped"
    );
    // and taking them off (or putting them on) live says so too
    let mut live = lp.clone();
    live.set_actuators(ActuatorParams::default());
    assert!(live.plant_is_model());
    live.set_actuators(c.actuators);
    assert!(!live.plant_is_model());
    let command = lp
        .evaluate(
            0.0,
            &valid.gait().reference(0.0),
            &[0.0; N],
            &[0.0; N],
            &[0.0; N],
        )
        .command;
    let mut q = [0.05, 0.1, -0.2, -0.1, 0.2];
    let mut qd = [0.5, -1.0, 0.8, 1.5, -2.0];
    let energy = |q: &[f64; N], qd: &[f64; N]| {
        let ev = lp.evaluate_applied(0.0, q, qd, [0.0; N], [false; N], command);
        lp.energy(&ev)
    };
    // the rotors' share of K at the start: ½ Σ N² J_r q̇²
    let no_rotor = {
        let plain = ClosedLoop::new(
            valid.model().clone(),
            valid.plant().clone(),
            c.controller,
            gaitlab_sim::DisturbanceParams::default(),
            c.plant,
            ActuatorParams::default(),
        );
        let ev = plain.evaluate_applied(0.0, &q, &qd, [0.0; N], [false; N], command);
        plain.energy(&ev)
    };
    let reflected = c.actuators.reflected_inertia_kgm2();
    let rotor_k: f64 = (0..N).map(|j| 0.5 * reflected[j] * qd[j] * qd[j]).sum();
    let e0 = energy(&q, &qd);
    assert!((e0 - no_rotor - rotor_k).abs() < 1e-10 * e0.abs().max(1.0));
    let h = 1e-4;
    let f = |q: &[f64; N], qd: &[f64; N]| {
        let ev = lp.evaluate_applied(0.0, q, qd, [0.0; N], [false; N], command);
        lp.accelerations_general(&ev).unwrap()
    };
    for _ in 0..3000 {
        let add = |x: &[f64; N], k: &[f64; N], s: f64| -> [f64; N] {
            std::array::from_fn(|j| x[j] + s * k[j])
        };
        let a1 = f(&q, &qd);
        let (q2, v2) = (add(&q, &qd, h / 2.0), add(&qd, &a1, h / 2.0));
        let a2 = f(&q2, &v2);
        let (q3, v3) = (add(&q, &v2, h / 2.0), add(&qd, &a2, h / 2.0));
        let a3 = f(&q3, &v3);
        let (q4, v4) = (add(&q, &v3, h), add(&qd, &a3, h));
        let a4 = f(&q4, &v4);
        q = std::array::from_fn(|j| q[j] + h / 6.0 * (qd[j] + 2.0 * v2[j] + 2.0 * v3[j] + v4[j]));
        qd = std::array::from_fn(|j| qd[j] + h / 6.0 * (a1[j] + 2.0 * a2[j] + 2.0 * a3[j] + a4[j]));
    }
    let e1 = energy(&q, &qd);
    assert!((e1 - e0).abs() < 1e-7 * e0.abs().max(1.0), "{e0} -> {e1}");
}

/// With `knows_rotor` the controller's model carries the rotors, so CTC tracks as on
/// the rotor-free biped; without, it tracks worse.
#[test]
fn a_controller_that_knows_the_rotors_tracks_better() {
    let mut c = preset("case1", 1);
    c.actuators.gear_ratio = [120.0; N];
    c.actuators.rotor_inertia_kgm2 = [1e-4; N];
    let worst = |c: &Config| {
        run_samples(c)
            .iter()
            .flat_map(|s| s.error)
            .map(f64::abs)
            .fold(0.0, f64::max)
    };
    let unaware = worst(&c);
    c.controller.knows_rotor = true;
    let aware = worst(&c);
    let plain = worst(&preset("case1", 1));
    assert!(aware < 1e-3 + plain, "aware {aware} vs rotor-free {plain}");
    assert!(unaware > 2.0 * aware, "unaware {unaware} vs aware {aware}");
}

#[test]
fn bad_clocks_and_sensors_are_refused_with_key_and_line() {
    let base = "[controller]\nkind = \"ctc\"\n";
    for (text, key, line) in [
        ("rate_hz = 300.0\n", "controller.rate_hz", 3),
        ("rate_hz = -5.0\n", "controller.rate_hz", 3),
        ("rate_hz = nan\n", "controller.rate_hz", 3),
        (
            "rate_hz = 1000.0\ndelay_s = 0.0005\n",
            "controller.delay_s",
            4,
        ),
        ("rate_hz = 1000.0\ndelay_s = 0.2\n", "controller.delay_s", 4),
        ("delay_s = 0.002\n", "controller.delay_s", 3),
        (
            "[sensors]\nencoder_counts_per_rev = 4096\n",
            "sensors.encoder_counts_per_rev",
            4,
        ),
        (
            "rate_hz = 100.0\n[sensors]\nvelocity = \"difference\"\nvelocity_cutoff_hz = 80.0\n",
            "sensors.velocity_cutoff_hz",
            6,
        ),
        (
            "[actuators]\nbandwidth_hz = 30.0\n",
            "actuators.bandwidth_hz",
            4,
        ),
        (
            "[actuators]\nrotor_inertia_kgm2 = [1e-5, 1e-5, -1.0, 1e-5, 1e-5]\n",
            "actuators.rotor_inertia_kgm2[2]",
            4,
        ),
    ] {
        let src = format!("{base}{text}");
        match Config::from_toml_str(&src) {
            Err(ConfigError::Invalid { line: l, error }) => {
                assert_eq!(error.field(), key, "{src}");
                assert_eq!(l, Some(line), "{src}: {error}");
            }
            other => panic!("{src}: {other:?}"),
        }
    }
    let e = Config::from_toml_str("[controller]\nrate_hz = 300.0\n").unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("simulation.dt_s") && msg.contains("whole multiple"),
        "{msg}"
    );
    // it offers the rates on either side: 1/(3 ms) and 1/(4 ms)
    assert!(
        msg.contains("rate_hz = 333.3") && msg.contains("or 250"),
        "{msg}"
    );
    let e = Config::from_toml_str(
        "[controller]\nrate_hz = 1000.0\n[actuators]\nbandwidth_hz = 400.0\n",
    )
    .unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("at most 159 Hz") && msg.contains("2.513"),
        "{msg}"
    );
}

/// A run that diverges from sampling says so, and names the rate and the delay as
/// what to change.
#[test]
fn a_divergence_from_sampling_names_the_clock() {
    let mut c = preset("case2-smc-sign", 2);
    c.controller.rate_hz = 20.0;
    c.controller.delay_s = 0.05;
    let mut sim = Simulation::new(&c.validated().unwrap());
    let failure = loop {
        match sim.advance() {
            Ok(_) if sim.finished() => panic!("20 Hz with a 50 ms delay walked on"),
            Ok(_) => {}
            Err(e) => break e,
        }
    };
    assert!(matches!(failure, SimError::Sampled { .. }), "{failure:?}");
    let msg = failure.to_string();
    assert!(
        msg.contains("controller.rate_hz") && msg.contains("controller.delay_s"),
        "{msg}"
    );
    assert!(msg.contains("20 Hz"), "{msg}");
    assert!(!matches!(failure.root(), SimError::Sampled { .. }));
}

/// The adaptive law on a clock: its estimate moves only at the instants.
#[test]
fn the_adaptive_estimate_moves_once_a_period() {
    let mut c = preset("case2-smc", 1);
    c.controller.kind = ControllerKind::Adaptive;
    c.controller.rate_hz = 250.0;
    let mut sim = Simulation::new(&c.validated().unwrap());
    let mut moves = 0;
    for n in 0..200 {
        let before = sim.state().estimate;
        sim.advance().unwrap();
        let after = sim.state().estimate;
        if n % 4 != 0 {
            assert_eq!(before, after, "n={n}");
        } else if before != after {
            moves += 1;
        }
    }
    assert!(moves > 40, "the estimate learns at the instants ({moves})");
}

/// The clock is set when a run starts: a live change of rate or delay is refused by
/// its key, a gain change is not.
#[test]
fn a_running_clock_keeps_its_rate() {
    let mut c = preset("case1", 1);
    c.controller.rate_hz = 500.0;
    let mut sim = Simulation::new(&c.validated().unwrap());
    let mut faster = c.controller;
    faster.rate_hz = 1000.0;
    assert_eq!(
        sim.set_controller(faster).unwrap_err().field(),
        "controller.rate_hz"
    );
    let mut later = c.controller;
    later.delay_s = 0.002;
    assert_eq!(
        sim.set_controller(later).unwrap_err().field(),
        "controller.delay_s"
    );
    let mut stiffer = c.controller;
    stiffer.kp = [150.0; N];
    sim.set_controller(stiffer).unwrap();
    // a lag switched on live starts at the held command, and a new bandwidth keeps
    // the actuators' torque where it is
    for _ in 0..7 {
        sim.advance().unwrap();
    }
    let before = sim.sample();
    let mut lag = c.actuators;
    lag.bandwidth_hz = 50.0;
    sim.set_actuators(lag).unwrap();
    let held = sim.sample().hardware.unwrap().tau_cmd;
    assert_eq!(sim.sample().tau, held, "τ_a starts at τ_in");
    assert_eq!(
        before.tau, held,
        "no lag before: the joints got the command"
    );
    sim.advance().unwrap();
    let tau_a = sim.sampled().unwrap().actuator_torque();
    lag.bandwidth_hz = 80.0;
    sim.set_actuators(lag).unwrap();
    assert_eq!(sim.sampled().unwrap().actuator_torque(), tau_a);
    assert_eq!(
        sim.sampled().unwrap().lag_rate(),
        std::f64::consts::TAU * 80.0
    );
    // a new step period cannot be scheduled on a running clock; the same one can
    let valid = c.validated().unwrap();
    let longer = {
        let mut g = c.gait.clone();
        g.step_period_s = 1.2;
        g.max_clearance_time_s = 0.6;
        g.build(valid.model()).unwrap()
    };
    let e = sim
        .schedule_next_step(c.model, c.plant, longer)
        .unwrap_err();
    assert_eq!(e.field(), "gait.step_period_s");
    sim.schedule_next_step(c.model, c.plant, valid.gait().clone())
        .unwrap();
    let mut c0 = preset("case1", 1);
    c0.controller.rate_hz = 0.0;
    let mut continuous = Simulation::new(&c0.validated().unwrap());
    assert_eq!(
        continuous.set_actuators(lag).unwrap_err().field(),
        "actuators.bandwidth_hz"
    );
}

/// The adaptive estimate's step is forward Euler over T_s of the law's rate at the
/// measured state: p̂_{k+1} = clamp(p̂_k + T_s p̂̇_k).
#[test]
fn the_adaptive_estimate_steps_by_forward_euler() {
    let mut c = preset("case2-smc", 1);
    c.controller.kind = ControllerKind::Adaptive;
    c.controller.rate_hz = 250.0;
    let valid = c.validated().unwrap();
    let lp = ClosedLoop::new(
        valid.model().clone(),
        valid.plant().clone(),
        c.controller,
        c.disturbance,
        c.plant,
        c.actuators,
    );
    let law = gaitlab_sim::controller::adaptive::EstimateLaw::new(&c.controller, valid.model());
    let mut sim = Simulation::new(&valid);
    for n in 0..40usize {
        let hw = sim.sample().hardware.unwrap();
        let before = sim.state().estimate;
        let e_int = sim.state().error_integral;
        sim.advance().unwrap();
        if n % 4 == 0 {
            let r = valid.gait().reference(n as f64 * 1e-3);
            let (_, _, rate) = lp.control_at(&r, &hw.q_meas, &hw.q_dot_est, &e_int, &before);
            let stepped: [f64; 15] = std::array::from_fn(|i| before[i] + 0.004 * rate[i]);
            let want = law.clamp(&stepped);
            for i in 0..15 {
                let tol = 1e-9 * want[i].abs().max(1e-6);
                assert!(
                    (sim.state().estimate[i] - want[i]).abs() <= tol,
                    "n={n} p{i}"
                );
            }
        }
    }
}

/// A sampled run's statistics count its motors: every sample, and those outside a
/// tight envelope; a continuous run's count none.
#[test]
fn run_statistics_count_the_motors() {
    let mut c = preset("case2-smc", 1);
    c.controller.rate_hz = 500.0;
    c.actuators.max_speed_radps = [1.0; N];
    c.actuators.continuous_torque_nm = [200.0; N];
    let valid = c.validated().unwrap();
    let mut stats = gaitlab_sim::RunStats::for_config(&c);
    gaitlab_sim::run_streaming(&valid, &mut stats).unwrap();
    let f = stats.hardware.figures();
    assert_eq!(f.samples, 1001);
    assert!(f.samples_outside_envelope[0] > 0, "the ankle's 400 N·m");
    assert!(f.samples_outside_envelope[1] > 0, "the stance knee's speed");
    assert!(f.first_outside_envelope_s.is_some());
    assert_eq!(stats.feasibility_params, c.feasibility);
    let mut continuous = c.clone();
    continuous.controller.rate_hz = 0.0;
    let mut stats = gaitlab_sim::RunStats::for_config(&continuous);
    gaitlab_sim::run_streaming(&continuous.validated().unwrap(), &mut stats).unwrap();
    assert_eq!(stats.hardware.figures().samples, 0);
}

/// A run is named by its clock.
#[test]
fn a_law_is_named_with_its_clock() {
    let mut c = gaitlab_sim::ControllerParams::default();
    assert_eq!(c.label(), "CTC");
    c.kind = ControllerKind::SmcSign;
    c.rate_hz = 250.0;
    assert_eq!(c.label(), "SMC sign @ 250 Hz");
    c.delay_s = 0.004;
    assert_eq!(c.label(), "SMC sign @ 250 Hz + 4 ms");
}

/// Another dt gives the clock other steps per period, or refuses it.
#[test]
fn another_dt_recounts_the_clock() {
    let mut c = preset("case1", 1);
    c.controller.rate_hz = 250.0;
    let valid = c.validated().unwrap();
    assert_eq!(valid.sampled().unwrap().period_steps, 4);
    let mut finer = c.simulation;
    finer.dt_s = 5e-4;
    let v2 = valid.with_simulation(finer).unwrap();
    assert_eq!(v2.sampled().unwrap().period_steps, 8);
    let mut odd = c.simulation;
    odd.dt_s = 3e-3;
    // 1 s / 3 ms is not whole: dt is rounded down to 1/334 s, and 4 ms is no multiple
    assert_eq!(
        valid.with_simulation(odd).unwrap_err().field(),
        "controller.rate_hz"
    );
    let mut other = c.clone();
    other.controller.rate_hz = 500.0;
    let v3 = valid.with_config(other).unwrap();
    assert_eq!(v3.sampled().unwrap().period_steps, 2);
}
