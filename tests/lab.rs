//! The robustness lab: side-by-side runs, plant mismatch and payload, actuator limits,
//! effort and chattering, energy bookkeeping.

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
    for (c, t) in configs.iter().zip(&together) {
        let alone = sim::run(c).unwrap();
        assert_eq!(
            export::csv_bytes(&alone.samples).unwrap(),
            export::csv_bytes(&t.samples).unwrap()
        );
        assert_eq!(alone.step_ends, t.step_ends);
    }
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
/// over several steps (across the relabel jumps), and with independent sums.
#[test]
fn running_metrics_agree_with_the_summary() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 3;
    let out = sim::run(&config).unwrap();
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
    let n = s.len() as f64;
    let duration = s.last().unwrap().t_s - s[0].t_s;
    let (mut energy, mut variation, mut jumps) = (0.0, 0.0, 0);
    for w in s.windows(2) {
        for i in 0..N {
            variation += (w[1].tau[i] - w[0].tau[i]).abs();
        }
        if w[0].step != w[1].step {
            jumps += 1;
            continue;
        }
        let h = w[1].t_s - w[0].t_s;
        for i in 0..N {
            let p = |x: &sim::Sample| (x.tau[i] * x.q_dot[i]).abs();
            energy += 0.5 * h * (p(&w[0]) + p(&w[1]));
        }
    }
    assert_eq!(jumps, 2);
    for i in 0..N {
        let rms = (s.iter().map(|x| x.error[i].powi(2)).sum::<f64>() / n).sqrt();
        assert_relative_eq!(r.rms_error_rad()[i], rms, max_relative = 1e-12);
        let max = s.iter().map(|x| x.error[i].abs()).fold(0.0, f64::max);
        assert_eq!(r.max_abs_error_rad()[i], max);
    }
    let rms_tau = (s
        .iter()
        .map(|x| x.tau.iter().map(|t| t * t).sum::<f64>())
        .sum::<f64>()
        / n)
        .sqrt();
    assert_relative_eq!(r.rms_torque_total_nm(), rms_tau, max_relative = 1e-12);
    assert_relative_eq!(
        r.chattering_total_nm_per_s(),
        variation / duration,
        max_relative = 1e-12
    );
    assert_relative_eq!(r.energy_j(), energy, max_relative = 1e-12);
    let energy_steps: f64 = m.effort.energy_per_step_j.iter().flatten().sum();
    assert_relative_eq!(r.energy_j(), energy_steps, max_relative = 1e-12);
    let peak = s
        .iter()
        .map(|x| (0..N).map(|i| x.tau[i] * x.q_dot[i]).sum::<f64>().abs())
        .fold(0.0, f64::max);
    assert_eq!(r.peak_power_w(), peak);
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
