//! The core's run API: streaming equals recording, limits are errors, scheduled
//! changes follow the physical legs, the closed loop converges at the integrator's
//! order, and the cached evaluation behind each sample is never stale.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use std::io;

use gaitlab_sim as sim;
use gaitlab_sim::{
    self, Config, Integrator, N, Quantity, Recorder, Sample, SampleSink, SimError, Simulation,
    StepEnd, run_in_lock_step_streaming, run_streaming,
};

fn preset(name: &str) -> Config {
    Config::preset(name).unwrap()
}

#[test]
fn a_streamed_run_is_the_recorded_run() {
    let mut config = preset("case2-smc");
    config.simulation.steps = 2;
    let out = sim::run(&config).unwrap();
    let mut rec = Recorder::default();
    let end = run_streaming(&config.validated().unwrap(), &mut rec).unwrap();
    assert_eq!(end.samples, 2001);
    assert_eq!(rec.samples, out.samples);
    assert_eq!(rec.step_ends, out.step_ends);
    assert_eq!(end.error, None);
    // a step end comes after the step's last sample, before relabeling
    assert_eq!(rec.step_ends[0].t_s, rec.samples[1000].t_s);
    assert_eq!(rec.samples[1000].step, 0);
    assert_eq!(rec.samples[1001].step, 1);
}

/// A dt that would need more than 1e7 integrator steps per walking step is refused by
/// name before anything is allocated; a small dt that is allowed runs without a table.
#[test]
fn dt_limits_are_errors_and_small_dt_needs_no_table() {
    let mut config = preset("case1");
    config.simulation.dt_s = 1e-8;
    let e = config.validate().unwrap_err();
    assert_eq!(e.field(), "simulation.dt_s");
    assert!(
        e.message().contains("10000000") && e.message().contains("1e-7"),
        "{e}"
    );
    config.simulation.dt_s = 1e-7;
    assert!(config.validate().is_ok(), "exactly 1e7 substeps is allowed");
    config.simulation.dt_s = 5e-6;
    let mut sim = Simulation::from_config(&config).unwrap();
    assert_eq!(sim.substeps_per_step(), 200_000);
    assert!(!sim.reference_is_tabulated());
    let mut fast = Simulation::from_config(&preset("case1")).unwrap();
    assert!(fast.reference_is_tabulated());
    for _ in 0..200 {
        sim.advance().unwrap();
    }
    fast.advance().unwrap();
    // 1 ms in both: the analytic and the tabulated reference walk the same gait
    for i in 0..N {
        assert!((sim.state().q[i] - fast.state().q[i]).abs() < 1e-6);
    }
    for steps in [0, sim::params::MAX_STEPS + 1] {
        let mut c = preset("case1");
        c.simulation.steps = steps;
        assert_eq!(c.validate().unwrap_err().field(), "simulation.steps");
    }
    // the reference is tabulated up to MAX_TABLE_SUBSTEPS steps per walking step,
    // exactly, and evaluated on demand beyond
    let max = sim::reference_table::MAX_TABLE_SUBSTEPS;
    for (substeps, tabulated) in [(max, true), (max + 1, false)] {
        let mut c = preset("case1");
        c.simulation.dt_s = 1.0 / substeps as f64;
        let s = Simulation::from_config(&c).unwrap();
        assert_eq!(s.substeps_per_step(), substeps);
        assert_eq!(s.reference_is_tabulated(), tabulated, "{substeps} substeps");
    }
    // and a recorded run refuses what it could not hold
    let mut c = preset("case1");
    c.simulation.steps = 1000;
    let e = sim::run(&c).unwrap_err();
    assert!(e.message().contains("stream"), "{e}");
}

/// A plant change scheduled during a step lands, at the next step, on the physical leg
/// the preset names (its indices are those of step 0, leg A on the ground), whether it
/// was scheduled during an even or an odd step.
#[test]
fn scheduled_plant_changes_land_on_the_named_physical_leg() {
    let base = preset("case1");
    let mut changed = base.clone();
    changed.plant.mass_error_pct = [50.0, 0.0, 0.0, 0.0, 0.0]; // leg A's shank
    changed.plant.viscous_friction_nms = [0.0, 2.0, 0.0, 0.0, 0.0]; // leg A's knee
    for schedule_in_step in [0usize, 1] {
        let mut config = base.clone();
        config.simulation.steps = 4;
        let mut sim = Simulation::from_config(&config).unwrap();
        while sim.state().step < schedule_in_step || sim.state().substep < 300 {
            sim.advance().unwrap();
        }
        let gait = sim.gait().clone();
        sim.schedule_next_step(changed.model, changed.plant, gait)
            .unwrap();
        assert!(sim.has_pending_change());
        // still nominal until the step ends
        assert_eq!(sim.plant().links[0].mass_kg, 3.02);
        while sim.state().step == schedule_in_step {
            sim.advance().unwrap();
        }
        assert!(!sim.has_pending_change());
        let stance_leg = sim.state().stance_leg;
        assert_eq!(stance_leg, (schedule_in_step + 1) % 2);
        // leg A is the stance leg when stance_leg == 0, else the swing leg
        let (a_shank, b_shank, a_knee) = if stance_leg == 0 {
            (0, 4, 1)
        } else {
            (4, 0, 4)
        };
        let links = &sim.plant().links;
        assert!(
            (links[a_shank].mass_kg - 3.02 * 1.5).abs() < 1e-12,
            "{links:?}"
        );
        assert_eq!(links[b_shank].mass_kg, 3.02);
        let mut friction = [0.0; N];
        friction[a_knee] = 2.0;
        assert_eq!(sim.plant_params().viscous_friction_nms, friction);
        // and it keeps following the leg afterwards
        let step = sim.state().step;
        while sim.state().step == step {
            sim.advance().unwrap();
        }
        assert!((sim.plant().links[b_shank].mass_kg - 3.02 * 1.5).abs() < 1e-12);
        assert_eq!(sim.controller_model().links[0].mass_kg, 3.02);
    }
}

/// Final state of one walking step of a mismatched plant (full solve path) at step h.
fn final_q(integrator: Integrator, dt: f64) -> [f64; N] {
    let mut config = preset("case2-smc");
    config.disturbance.enabled = false; // sgn(q̇) would cap the order
    config.plant.payload_kg = 10.0;
    config.controller.kind = sim::ControllerKind::SmcBoundaryLayer;
    config.controller.phi = [50.0; N]; // a wide, smooth boundary layer
    config.simulation.dt_s = dt;
    config.simulation.integrator = integrator;
    let mut sim = Simulation::from_config(&config).unwrap();
    while !sim.finished() {
        sim.advance().unwrap();
    }
    sim.state().q
}

/// The product's integrator, through the whole closed loop, converges at the order
/// it states: halving dt divides the error by about 2^order (2⁴ for RK4, 2 for
/// semi-implicit Euler), within 25 % for RK4 (its error at these steps still carries
/// the next order's term) and 15 % for Euler.
#[test]
fn closed_loop_converges_at_the_integrators_order() {
    for (integrator, margin) in [
        (Integrator::Rk4, 0.25),
        (Integrator::SemiImplicitEuler, 0.15),
    ] {
        let expected = 2f64.powi(integrator.order() as i32);
        let (lo, hi) = (expected * (1.0 - margin), expected * (1.0 + margin));
        let exact = final_q(Integrator::Rk4, 1.0 / 4000.0);
        let err = |dt: f64| {
            let q = final_q(integrator, dt);
            (0..N).map(|i| (q[i] - exact[i]).abs()).fold(0.0, f64::max)
        };
        let (coarse, fine) = if integrator == Integrator::Rk4 {
            (err(1.0 / 50.0), err(1.0 / 100.0))
        } else {
            (err(1.0 / 500.0), err(1.0 / 1000.0))
        };
        let ratio = coarse / fine;
        println!("{integrator:?}: errors {coarse:e} -> {fine:e}, ratio {ratio:.2}");
        assert!(
            (lo..hi).contains(&ratio),
            "{integrator:?}: error ratio {ratio} for half the step, 2^{} expected",
            integrator.order()
        );
    }
}

/// The evaluation behind `sample()` is made once per step and reused as the next
/// step's first stage; it must equal a fresh evaluation at every point of a run,
/// across relabelings and after parameter changes.
#[test]
fn the_cached_evaluation_is_never_stale() {
    let mut config = preset("case2-smc-sign");
    config.simulation.steps = 3;
    let mut sim = Simulation::from_config(&config).unwrap();
    let mut k = 0;
    while !sim.finished() {
        sim.advance().unwrap();
        k += 1;
        if k % 97 == 0 || sim.state().substep <= 1 {
            let mut fresh = sim.clone();
            fresh.set_controller(*sim.controller()).unwrap(); // re-evaluates
            assert_eq!(fresh.sample(), sim.sample(), "at sample {k}");
        }
        if k == 1500 {
            let mut c = *sim.controller();
            c.k = [35.0; N];
            sim.set_controller(c).unwrap();
            let mut d = *sim.disturbance();
            d.amplitude_nm = 4.0;
            sim.set_disturbance(d).unwrap();
            assert_eq!(sim.sample().tau, {
                let mut again = sim.clone();
                again.set_actuators(*sim.actuators()).unwrap();
                again.sample().tau
            });
        }
    }
    assert_eq!(k, 3000);
}

/// Failures name the joint and the quantity.
#[test]
fn a_divergence_names_the_joint_and_the_quantity() {
    let mut config = preset("case1");
    config.controller.kp = [1e9; N];
    config.simulation.dt_s = 0.01;
    let out = sim::run(&config).unwrap();
    match out.error {
        Some(SimError::Diverged {
            quantity,
            what,
            joint,
            ..
        }) => {
            assert_eq!(quantity, Quantity::Speed, "{what}");
            assert!(what.contains("speed"), "{what}");
            assert!(gaitlab_sim::JOINT_NAMES.contains(&joint));
        }
        other => panic!("expected a divergence, got {other:?}"),
    }
    // the run keeps its last good state: every recorded sample is finite
    assert!(
        out.samples
            .iter()
            .all(|s| s.q.iter().all(|v| v.is_finite()))
    );
}

/// A sink that has what it needs after `wanted` samples, counting what it hears.
struct FirstSamples {
    wanted: usize,
    samples: usize,
    step_ends: usize,
}

impl FirstSamples {
    fn new(wanted: usize) -> Self {
        Self {
            wanted,
            samples: 0,
            step_ends: 0,
        }
    }
}

impl SampleSink for FirstSamples {
    fn on_sample(&mut self, _: &Sample) -> io::Result<()> {
        self.samples += 1;
        Ok(())
    }
    fn on_step_end(&mut self, _: &StepEnd) -> io::Result<()> {
        self.step_ends += 1;
        Ok(())
    }
    fn done(&self) -> bool {
        self.samples >= self.wanted
    }
}

/// Sinks compose: a pair hears every sample and every step end, through references
/// too, and a run stops when both of its sinks are done, not when one is.
#[test]
fn a_pair_of_sinks_hears_everything_and_stops_when_both_are_done() {
    let mut config = preset("case1");
    config.simulation.steps = 3;
    let valid = config.validated().unwrap();

    let mut rec = Recorder::default();
    let mut early = FirstSamples::new(100);
    let end = run_streaming(&valid, &mut (&mut rec, &mut early)).unwrap();
    assert_eq!(end.samples, 3001, "a recorder is never done");
    assert_eq!((rec.samples.len(), rec.step_ends.len()), (3001, 3));
    assert_eq!((early.samples, early.step_ends), (3001, 3));

    let (mut first, mut second) = (FirstSamples::new(100), FirstSamples::new(1500));
    let end = run_streaming(&valid, &mut (&mut first, &mut second)).unwrap();
    assert_eq!(end.samples, 1500);
    assert_eq!((first.samples, second.samples), (1500, 1500));
    assert_eq!((first.step_ends, second.step_ends), (1, 1));
}

/// Runs in lock step report how many samples each handed its own sink, runs of
/// different lengths included.
#[test]
fn lock_step_runs_count_their_own_samples() {
    let valid: Vec<_> = [1, 2]
        .map(|steps| {
            let mut config = preset("case2-smc");
            config.simulation.steps = steps;
            config.validated().unwrap()
        })
        .into();
    let mut sinks = [Recorder::default(), Recorder::default()];
    let ends = run_in_lock_step_streaming(&valid, &mut sinks).unwrap();
    assert_eq!(ends.len(), 2);
    for (end, sink) in ends.iter().zip(&sinks) {
        assert_eq!(end.samples, sink.samples.len());
        assert!(end.error.is_none());
    }
    assert_eq!((ends[0].samples, ends[1].samples), (1001, 2001));
}

/// The plant's link parameters a run reports are the plant's, not the model's: a
/// 20 kg pack moves the torso's.
#[test]
fn the_plant_parameters_are_the_plants() {
    let mut c = gaitlab_sim::Config::default();
    c.plant.payload_kg = 20.0;
    let valid = c.validated().unwrap();
    let sim = gaitlab_sim::Simulation::new(&valid);
    let plant = gaitlab_sim::regressor::physical_parameters(valid.plant());
    let model = gaitlab_sim::regressor::physical_parameters(valid.model());
    assert_eq!(sim.plant_parameters(), plant);
    assert_ne!(plant, model);
}

/// A live accumulator keeps no per-step record however long it runs; the default one
/// keeps one per step.
#[test]
fn a_live_accumulator_keeps_no_step_list() {
    let mut c = gaitlab_sim::Config::default();
    c.simulation.steps = 2;
    let out = gaitlab_sim::run(&c).unwrap();
    let mut live = gaitlab_sim::MetricsAccumulator::live();
    let mut full = gaitlab_sim::MetricsAccumulator::default();
    for s in &out.samples {
        live.add(s);
        full.add(s);
    }
    assert!(live.metrics().effort.energy_per_step_j.is_empty());
    assert_eq!(full.metrics().effort.energy_per_step_j.len(), 2);
    assert_eq!(live.metrics().rms_error_rad, full.metrics().rms_error_rad);
}

/// The gait check's lowest and highest swing-ankle points are points of the step: the
/// extremes of the reference sampled as the check samples it, with their times and
/// cycle percentages, and its step period the gait's.
#[test]
fn the_gait_checks_extremes_are_the_steps() {
    use gaitlab_sim::gait_check::{CHECK_SAMPLES, GaitCheck};
    let c = gaitlab_sim::Config::default();
    let valid = c.validated().unwrap();
    let gait = valid.gait();
    let check = GaitCheck::of(gait, valid.model(), &c.feasibility);
    let tc = gait.period();
    assert_eq!(check.step_period_s, tc);
    let heights: Vec<(f64, f64)> = (0..=CHECK_SAMPLES)
        .map(|i| {
            let t = tc * i as f64 / CHECK_SAMPLES as f64;
            (t, gait.reference(t).swing_tip[1])
        })
        .collect();
    let low = heights
        .iter()
        .fold((0.0, f64::INFINITY), |a, &b| if b.1 < a.1 { b } else { a });
    let high = heights.iter().fold(
        (0.0, f64::NEG_INFINITY),
        |a, &b| if b.1 > a.1 { b } else { a },
    );
    for (at, (t, h)) in [
        (check.lowest_swing_ankle, low),
        (check.highest_swing_ankle, high),
    ] {
        assert_eq!((at.t_s, at.height_m), (t, h));
        assert_eq!(at.swing_cycle_pct, 50.0 + 50.0 * t / tc);
    }
}
