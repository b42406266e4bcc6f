//! The robustness lab: side-by-side runs, plant mismatch and payload, actuator limits,
//! effort and chattering, energy bookkeeping.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use approx::assert_relative_eq;

use gaitlab::export;
use gaitlab::sim::{self, Config, ControllerKind, N, SimError, Simulation, compare};

fn preset(name: &str) -> Config {
    Config::preset(name).unwrap()
}

fn total_rms(out: &sim::RunOutput) -> f64 {
    let m = sim::Metrics::from_samples(&out.samples);
    m.rms_error_rad.iter().map(|e| e * e).sum::<f64>().sqrt()
}

/// With no mismatch, running side by side gives exactly the single-run results.
#[test]
fn lock_step_comparison_equals_single_runs() {
    let mut configs = vec![
        preset("case2-ctc"),
        preset("case2-smc"),
        preset("case2-smc-sign"),
    ];
    for c in &mut configs {
        c.simulation.steps = 2;
    }
    configs[2].gait.max_clearance_m = 0.07;
    let together = compare::run_in_lock_step(&configs).unwrap();
    assert_eq!(together.len(), configs.len());
    for (c, t) in configs.iter().zip(&together) {
        let alone = sim::run(c).unwrap();
        assert_eq!(
            export::csv_bytes(&alone.samples).unwrap(),
            export::csv_bytes(&t.samples).unwrap()
        );
        assert_eq!(alone.step_ends, t.step_ends);
    }
}

/// Side by side refuses, before running anything, the runs a single recorded run
/// refuses for their length: T_c/dt · steps samples past `MAX_RECORDED_SAMPLES`.
#[test]
fn lock_step_refuses_runs_too_long_to_keep() {
    let mut c = preset("case1");
    c.simulation.dt_s = 0.5; // 2 integrator steps per walking step
    c.simulation.steps = sim::run::MAX_RECORDED_SAMPLES / 2 + 1;
    assert_eq!(sim::run(&c).unwrap_err().field(), "simulation.steps");
    let e = compare::run_in_lock_step(&[preset("case1"), c]).unwrap_err();
    assert_eq!(e.field(), "simulation.steps");
    assert!(e.message().contains("stream"), "{e}");
}

/// A torso payload the controller does not know: CTC's tracking error grows with the
/// payload mass (0, 10, 20, 30 kg), and SMC's grows less.
#[test]
fn payload_hurts_ctc_more_than_smc() {
    let mut previous = -1.0;
    let mut ctc = Vec::new();
    let mut smc = Vec::new();
    for kg in [0.0, 10.0, 20.0, 30.0] {
        for (kind, out) in [
            (ControllerKind::Ctc, &mut ctc),
            (ControllerKind::SmcBoundaryLayer, &mut smc),
        ] {
            let mut c = preset("case1");
            c.controller.kind = kind;
            c.plant.payload_kg = kg;
            c.plant.payload_height_m = 0.5;
            let run = sim::run(&c).unwrap();
            assert!(
                run.error.is_none(),
                "{kind:?} with {kg} kg: {:?}",
                run.error
            );
            out.push(total_rms(&run));
        }
        println!(
            "payload {kg:4} kg: CTC {:.5} rad, SMC {:.5} rad",
            ctc.last().unwrap(),
            smc.last().unwrap()
        );
        assert!(
            *ctc.last().unwrap() > previous,
            "CTC error not monotone in the payload"
        );
        previous = *ctc.last().unwrap();
    }
    assert!(
        smc[3] - smc[0] < ctc[3] - ctc[0],
        "SMC grew {} vs CTC {}",
        smc[3] - smc[0],
        ctc[3] - ctc[0]
    );
    assert!(smc[3] < ctc[3]);
}

/// No applied torque exceeds its limit; the CSV says so too.
#[test]
fn torque_limits_are_never_exceeded() {
    let mut c = preset("case1");
    c.actuators.torque_limit_nm = [300.0, 200.0, f64::INFINITY, f64::INFINITY, f64::INFINITY];
    let out = sim::run(&c).unwrap();
    assert_eq!(out.samples.len(), 1001, "{:?}", out.error);
    let mut saturated = 0;
    for s in &out.samples {
        for i in 0..N {
            assert!(
                s.tau[i].abs() <= c.actuators.torque_limit_nm[i],
                "{}: {}",
                i,
                s.tau[i]
            );
            saturated += s.saturated[i] as usize;
        }
    }
    assert!(
        saturated > 10,
        "the limits should bind (case 1 needs ~390 N·m at the ankle)"
    );
    let csv = String::from_utf8(export::csv_bytes(&out.samples).unwrap()).unwrap();
    assert_eq!(csv.lines().count(), 1 + out.samples.len());
    for row in csv.lines().skip(1) {
        let tau0: f64 = row.split(',').nth(2 + 4 * N).unwrap().parse().unwrap();
        assert!(tau0.abs() <= 300.0);
    }
    let m = sim::Metrics::from_samples(&out.samples);
    assert!(m.effort.saturated_fraction[0] > 0.0 && m.effort.saturated_fraction[2] == 0.0);
}

/// A very low limit makes the walker fail, and the failure is blamed on saturation.
#[test]
fn saturation_caused_failure_is_reported_as_such() {
    let mut c = preset("case1");
    c.actuators.torque_limit_nm = [5.0; N];
    c.simulation.steps = 2;
    let out = sim::run(&c).unwrap();
    let err = out.error.expect("5 N·m cannot hold a 65 kg biped");
    assert!(matches!(err, SimError::Saturated { .. }), "{err:?}");
    let msg = err.to_string();
    assert!(
        msg.contains("saturated") && msg.contains("actuators.torque_limit_nm"),
        "{msg}"
    );
}

/// Energy bookkeeping: ∫ τ·q̇ dt = ΔE − ∫ τ_friction·q̇ dt (− ∫ τ_dist·q̇ dt), to
/// integration accuracy, over one step (no relabeling inside).
#[test]
fn actuator_work_balances_energy_and_friction() {
    for (viscous, coulomb, disturbed) in [(0.0, 0.0, false), (3.0, 1.5, false), (3.0, 1.5, true)] {
        let mut c = preset("case1");
        c.plant.viscous_friction_nms = [viscous; N];
        c.plant.coulomb_friction_nm = [coulomb; N];
        c.disturbance.enabled = disturbed;
        let out = sim::run(&c).unwrap();
        let m = sim::Metrics::from_samples(&out.samples);
        let work: f64 = m.effort.net_work_j.iter().sum();
        let de = out.samples.last().unwrap().energy_j - out.samples[0].energy_j;
        let balance = de - m.effort.friction_work_j - m.effort.disturbance_work_j;
        println!(
            "friction ({viscous}, {coulomb}), disturbance {disturbed}: work {work:.6} J, ΔE {de:.6} J, \
             friction {:.6} J, disturbance {:.6} J",
            m.effort.friction_work_j, m.effort.disturbance_work_j
        );
        assert!(
            (work - balance).abs() < 2e-3 * (1.0 + work.abs()),
            "{work} vs {balance}"
        );
        if viscous > 0.0 {
            assert!(m.effort.friction_work_j < -0.1, "friction must dissipate");
        }
    }
}

/// SMC with sign() chatters far more than SMC with the boundary layer.
#[test]
fn sign_chatters_more_than_the_boundary_layer() {
    let sign = sim::Metrics::from_samples(&sim::run(&preset("case2-smc-sign")).unwrap().samples);
    let sat = sim::Metrics::from_samples(&sim::run(&preset("case2-smc")).unwrap().samples);
    println!(
        "chattering: sign {:.0} N·m/s, boundary layer {:.0} N·m/s",
        sign.effort.chattering_total_nm_per_s, sat.effort.chattering_total_nm_per_s
    );
    assert!(sign.effort.chattering_total_nm_per_s > 5.0 * sat.effort.chattering_total_nm_per_s);
    // effort figures are in the summary JSON
    let json = export::Summary::new(
        &preset("case2-smc"),
        &sim::run(&preset("case2-smc")).unwrap(),
    )
    .to_json();
    for key in [
        "rms_torque_nm",
        "peak_power_w",
        "energy_per_step_j",
        "chattering_nm_per_s",
    ] {
        assert!(json.contains(key), "{key} missing from the summary");
    }
}

/// Per-leg plant errors follow the physical leg across the relabeling.
#[test]
fn asymmetric_plant_swaps_with_the_legs() {
    let mut c = preset("case1");
    c.plant.mass_error_pct = [50.0, 0.0, 0.0, 0.0, 0.0];
    c.plant.viscous_friction_nms = [0.0, 2.0, 0.0, 0.0, 0.0];
    c.simulation.steps = 2;
    let mut sim = Simulation::from_config(&c).unwrap();
    assert_relative_eq!(sim.plant().links[0].mass_kg, 3.02 * 1.5, epsilon = 1e-12);
    assert_relative_eq!(sim.plant().links[4].mass_kg, 3.02, epsilon = 1e-12);
    for _ in 0..1001 {
        sim.advance().unwrap();
    }
    assert_eq!(sim.state().step, 1);
    assert_relative_eq!(sim.plant().links[4].mass_kg, 3.02 * 1.5, epsilon = 1e-12);
    assert_relative_eq!(sim.plant().links[0].mass_kg, 3.02, epsilon = 1e-12);
    assert_eq!(
        sim.plant_params().viscous_friction_nms,
        [0.0, 0.0, 0.0, 0.0, 2.0]
    );
    // and the controller's model stays the nominal one
    assert_relative_eq!(
        sim.controller_model().links[0].mass_kg,
        3.02,
        epsilon = 1e-12
    );
}

/// Bad lab input is refused by name, with the line.
#[test]
fn bad_lab_input_is_refused() {
    for (src, field) in [
        ("[plant]\npayload_kg = -5\n", "plant.payload_kg"),
        (
            "[plant]\npayload_height_m = 2.0\n",
            "plant.payload_height_m",
        ),
        (
            "[plant]\nviscous_friction_nms = [0, 0, -1, 0, 0]\n",
            "plant.viscous_friction_nms[2]",
        ),
        (
            "[plant]\ncoulomb_friction_nm = [0, 0, 0, 0, -0.5]\n",
            "plant.coulomb_friction_nm[4]",
        ),
        (
            "[plant]\nmass_error_pct = [0, -100, 0, 0, 0]\n",
            "plant.mass_error_pct[1]",
        ),
        (
            "[plant]\ninertia_error_pct = [0, 0, 900, 0, 0]\n",
            "plant.inertia_error_pct[2]",
        ),
        (
            "[actuators]\ntorque_limit_nm = [100, -1, 100, 100, 100]\n",
            "actuators.torque_limit_nm[1]",
        ),
    ] {
        let e = Config::from_toml_str(src).unwrap_err().to_string();
        assert!(e.contains(field) && e.contains("line 2"), "{src}: {e}");
    }
    // inf means no limit
    let c = Config::from_toml_str("[actuators]\ntorque_limit_nm = [inf, 300, inf, inf, inf]\n")
        .unwrap();
    assert_eq!(c.actuators.torque_limit_nm[1], 300.0);
}

/// The live table's accumulator, the streamed summary and the recorded run agree,
/// over several steps (across the relabel jumps), and with independent sums: the
/// integrals by the trapezoidal rule over the samples of each step (the rule
/// `Effort` documents; the interval across a relabeling is skipped), the total
/// variation over all samples, the RMS and peaks over all samples.
#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
fn running_metrics_agree_with_the_summary() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 3;
    // friction, so that its work is not zero; a limit on the ankle, so that it binds
    config.plant.viscous_friction_nms = [1.5; N];
    config.plant.coulomb_friction_nm = [0.5; N];
    config.actuators.torque_limit_nm[0] = 300.0;
    let out = sim::run(&config).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    let m = sim::Metrics::from_samples(&out.samples);
    // the CLI's streamed path
    let mut stats = sim::RunStats::default();
    sim::run_streaming(&config.validated().unwrap(), &mut stats).unwrap();
    assert_eq!(stats.metrics.metrics(), m);
    assert_eq!(stats.step_ends, out.step_ends);
    assert_eq!(stats.step_ends.len(), 3);
    let r = &stats.metrics;
    // independent sums over the samples
    let s = &out.samples;
    assert_eq!(m.samples, s.len());
    assert_eq!(r.samples(), s.len());
    let n = s.len() as f64;
    let duration = s.last().unwrap().t_s - s[0].t_s;
    let power = |x: &sim::Sample, i: usize| x.tau[i] * x.q_dot[i];
    let dot = |a: &[f64; N], b: &[f64; N]| (0..N).map(|i| a[i] * b[i]).sum::<f64>();
    let mut energy = 0.0;
    let mut per_step = [[0.0; N]; 3];
    let mut net = [0.0; N];
    let mut variation = [0.0; N];
    let (mut friction, mut disturbance) = (0.0, 0.0);
    let (mut jumps, mut intervals) = (0, 0);
    for w in s.windows(2) {
        for i in 0..N {
            variation[i] += (w[1].tau[i] - w[0].tau[i]).abs();
        }
        if w[0].step != w[1].step {
            jumps += 1;
            continue;
        }
        intervals += 1;
        let h = w[1].t_s - w[0].t_s;
        for i in 0..N {
            let (a, b) = (power(&w[0], i), power(&w[1], i));
            energy += 0.5 * h * (a.abs() + b.abs());
            per_step[w[1].step][i] += 0.5 * h * (a.abs() + b.abs());
            net[i] += 0.5 * h * (a + b);
        }
        friction += 0.5 * h * (dot(&w[0].friction, &w[0].q_dot) + dot(&w[1].friction, &w[1].q_dot));
        disturbance +=
            0.5 * h * (dot(&w[0].disturbance, &w[0].q_dot) + dot(&w[1].disturbance, &w[1].q_dot));
    }
    assert_eq!(jumps, 2, "two relabelings crossed");
    assert_eq!(intervals, s.len() - 1 - 2);
    let e = &m.effort;
    assert_eq!(e.energy_per_step_j.len(), 3);
    for i in 0..N {
        let rms = (s.iter().map(|x| x.error[i].powi(2)).sum::<f64>() / n).sqrt();
        assert_relative_eq!(r.rms_error_rad()[i], rms, max_relative = 1e-12);
        assert_relative_eq!(m.rms_error_rad[i], rms, max_relative = 1e-12);
        let max = s.iter().map(|x| x.error[i].abs()).fold(0.0, f64::max);
        assert_eq!(r.max_abs_error_rad()[i], max);
        assert_eq!(m.max_abs_error_rad[i], max);
        assert_eq!(m.final_error_rad[i], s.last().unwrap().error[i]);
        let max_tau = s.iter().map(|x| x.tau[i].abs()).fold(0.0, f64::max);
        assert_eq!(m.max_abs_torque_nm[i], max_tau);
        let rms_tau = (s.iter().map(|x| x.tau[i].powi(2)).sum::<f64>() / n).sqrt();
        assert_relative_eq!(e.rms_torque_nm[i], rms_tau, max_relative = 1e-12);
        let peak = s.iter().map(|x| power(x, i).abs()).fold(0.0, f64::max);
        assert_eq!(e.peak_power_w[i], peak);
        assert_relative_eq!(
            e.net_work_j[i],
            net[i],
            max_relative = 1e-12,
            epsilon = 1e-12
        );
        for k in 0..3 {
            assert_relative_eq!(
                e.energy_per_step_j[k][i],
                per_step[k][i],
                max_relative = 1e-12
            );
        }
        assert_relative_eq!(
            e.chattering_nm_per_s[i],
            variation[i] / duration,
            max_relative = 1e-12
        );
        let at_limit = s.iter().filter(|x| x.saturated[i]).count();
        assert_eq!(e.saturated_fraction[i], at_limit as f64 / n);
    }
    assert!(e.saturated_fraction[0] > 0.0, "the ankle limit binds");
    assert!(
        e.energy_per_step_j
            .iter()
            .all(|row| row.iter().sum::<f64>() > 1.0)
    );
    assert_relative_eq!(e.friction_work_j, friction, max_relative = 1e-12);
    assert!(friction < -0.1, "friction dissipates: {friction}");
    assert_relative_eq!(e.disturbance_work_j, disturbance, max_relative = 1e-12);
    assert!(
        disturbance.abs() > 0.1,
        "the disturbance works: {disturbance}"
    );
    let rms_tau = (s
        .iter()
        .map(|x| x.tau.iter().map(|t| t * t).sum::<f64>())
        .sum::<f64>()
        / n)
        .sqrt();
    assert_relative_eq!(r.rms_torque_total_nm(), rms_tau, max_relative = 1e-12);
    assert_relative_eq!(e.rms_torque_total_nm, rms_tau, max_relative = 1e-12);
    let total_variation: f64 = variation.iter().sum();
    assert_relative_eq!(
        r.chattering_total_nm_per_s(),
        total_variation / duration,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        e.chattering_total_nm_per_s,
        total_variation / duration,
        max_relative = 1e-12
    );
    assert_relative_eq!(r.energy_j(), energy, max_relative = 1e-12);
    let energy_steps: f64 = e.energy_per_step_j.iter().flatten().sum();
    assert_relative_eq!(r.energy_j(), energy_steps, max_relative = 1e-12);
    let peak = s
        .iter()
        .map(|x| (0..N).map(|i| power(x, i)).sum::<f64>().abs())
        .fold(0.0, f64::max);
    assert_eq!(r.peak_power_w(), peak);
    assert_eq!(e.peak_power_total_w, peak);
    // Effort::from_samples is the same accumulator
    assert_eq!(sim::metrics::Effort::from_samples(s), m.effort);
    // one step alone: no jump, so its energy is the first row
    let step0: Vec<_> = s.iter().filter(|x| x.step == 0).copied().collect();
    assert_eq!(step0.len(), 1001);
    let alone = sim::metrics::Effort::from_samples(&step0);
    assert_eq!(alone.energy_per_step_j.len(), 1);
    assert_relative_eq!(
        alone.energy_per_step_j[0][0],
        per_step[0][0],
        max_relative = 1e-12
    );
}

/// The app's live accumulator has a fixed size whatever the run's length, and gives the
/// same live figures as the full one.
#[test]
fn the_live_accumulator_does_not_grow() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
    let mut full = sim::MetricsAccumulator::default();
    let mut live = sim::MetricsAccumulator::live();
    for s in &out.samples {
        full.add(s);
        live.add(s);
    }
    assert_eq!(live.samples(), 3001);
    assert_eq!(full.metrics().effort.energy_per_step_j.len(), 3);
    assert!(live.metrics().effort.energy_per_step_j.is_empty());
    assert_eq!(live.energy_j(), full.energy_j());
    assert_eq!(live.rms_error_rad(), full.rms_error_rad());
    assert_eq!(
        live.chattering_total_nm_per_s(),
        full.chattering_total_nm_per_s()
    );
    assert_eq!(live.peak_power_w(), full.peak_power_w());
}

/// Chattering is the torques' total variation over the time the samples span, from
/// the first sample to the last: Σⱼ Σₖ |τⱼ(tₖ₊₁) − τⱼ(tₖ)| / (t_last − t_first), also
/// for samples that start mid-run; one sample or none spans no time and chatters 0.
#[test]
fn chattering_is_variation_over_the_time_spanned() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 1;
    let out = sim::run(&config).unwrap();
    let window = &out.samples[400..=900];
    let (t0, t1) = (window[0].t_s, window[window.len() - 1].t_s);
    assert!(t0 > 0.3 && t1 - t0 > 0.45, "{t0} {t1}");
    let mut acc = sim::MetricsAccumulator::default();
    let mut variation = [0.0; N];
    for (k, s) in window.iter().enumerate() {
        acc.add(s);
        if k > 0 {
            for j in 0..N {
                variation[j] += (s.tau[j] - window[k - 1].tau[j]).abs();
            }
        }
    }
    assert!(variation.iter().all(|&v| v > 0.0), "{variation:?}");
    let per_joint = acc.metrics().effort.chattering_nm_per_s;
    for j in 0..N {
        assert_relative_eq!(per_joint[j], variation[j] / (t1 - t0), max_relative = 1e-12);
    }
    let total = variation.iter().sum::<f64>() / (t1 - t0);
    assert_relative_eq!(acc.chattering_total_nm_per_s(), total, max_relative = 1e-12);
    assert_relative_eq!(
        acc.metrics().effort.chattering_total_nm_per_s,
        total,
        max_relative = 1e-12
    );

    let empty = sim::MetricsAccumulator::default();
    let mut one = sim::MetricsAccumulator::default();
    one.add(&window[0]);
    for (what, acc) in [("no sample", empty), ("one sample", one)] {
        let m = acc.metrics();
        assert_eq!(acc.chattering_total_nm_per_s(), 0.0, "{what}");
        assert_eq!(m.effort.chattering_nm_per_s, [0.0; N], "{what}");
        assert_eq!(m.effort.chattering_total_nm_per_s, 0.0, "{what}");
    }
}
