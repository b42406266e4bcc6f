//! Benchmarks of the simulation core's hot paths.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use gaitlab::sim::{self, BipedModel, Config, GaitParams};

fn benches(c: &mut Criterion) {
    let model = BipedModel::paper();
    let theta = [0.1, -0.2, 0.05, 0.3, -0.4];
    let theta_dot = [0.5, -1.0, 0.2, 1.5, -2.0];
    c.bench_function("dynamics_theta (D, C, G)", |b| {
        b.iter(|| model.dynamics_theta(black_box(&theta), black_box(&theta_dot)))
    });
    c.bench_function("dynamics_q (D_q, C_q, G_q)", |b| {
        b.iter(|| model.dynamics_q(black_box(&theta), black_box(&theta_dot)))
    });
    c.bench_function("forward_dynamics_theta", |b| {
        b.iter(|| model.forward_dynamics_theta(black_box(&theta), black_box(&theta_dot), &[1.0; 5]))
    });
    let gait = GaitParams::default().build(&model).unwrap();
    c.bench_function("gait reference (IK + rates)", |b| {
        b.iter(|| gait.reference(black_box(0.37)))
    });
    c.bench_function("eom_terms (D, C q' + G)", |b| {
        b.iter(|| model.eom_terms(black_box(&theta), black_box(&theta_dot)))
    });
    // The issue-8 goals, side by side in one run: an integrator step with the
    // controller, unrecorded (advance) and recorded (advance + sample + the metrics
    // accumulator); and the whole `gaitlab run` path over ten simulated seconds
    // (10,000 steps at dt = 1 ms, set-up included: median / 10,000 is the time per
    // step, 10 s / median the real-time factor). tools/bench-vs-mujoco.sh runs these
    // beside MuJoCo and prints the table.
    for preset in ["case1", "case2-smc"] {
        let config = Config::preset(preset).unwrap();
        // a long walk stepped continuously, as a simulator is used (and as MuJoCo's
        // mj_step is timed in tools/mujoco): time per step in steady state
        let mut long = config.clone();
        long.simulation.steps = sim::params::MAX_STEPS;
        let walker = sim::Simulation::from_config(&long).unwrap();
        let mut group = c.benchmark_group(format!("rk4 step with controller ({preset})"));
        group.bench_function("unrecorded", |b| {
            let mut s = walker.clone();
            b.iter_custom(|iters| {
                let start = std::time::Instant::now();
                for _ in 0..iters {
                    black_box(s.advance().unwrap());
                }
                start.elapsed()
            })
        });
        group.bench_function("sampled", |b| {
            let mut s = walker.clone();
            b.iter_custom(|iters| {
                let start = std::time::Instant::now();
                for _ in 0..iters {
                    black_box(s.advance().unwrap());
                    black_box(s.sample());
                }
                start.elapsed()
            })
        });
        group.bench_function("recorded", |b| {
            let mut s = walker.clone();
            let mut acc = sim::MetricsAccumulator::default();
            b.iter_custom(|iters| {
                let start = std::time::Instant::now();
                for _ in 0..iters {
                    black_box(s.advance().unwrap());
                    acc.add(&s.sample());
                }
                start.elapsed()
            })
        });
        group.finish();
        if preset == "case1" {
            foot_against_pinned(c);
        }
        // the whole `gaitlab run` path over ten simulated seconds (set-up included)
        let mut ten = config.clone();
        ten.simulation.steps = 10;
        let valid = ten.validated().unwrap();
        let mut group = c.benchmark_group(format!("ten simulated seconds ({preset})"));
        group.sample_size(20);
        group.bench_function("gaitlab run path (stream + summary)", |b| {
            b.iter(|| {
                let mut stats = sim::RunStats::default();
                sim::run_streaming(black_box(&valid), &mut stats).unwrap();
                stats
            })
        });
        group.bench_function("with CSV to memory", |b| {
            b.iter(|| {
                let mut sink = (
                    gaitlab::export::CsvSink::new(Vec::with_capacity(1 << 24), false).unwrap(),
                    sim::RunStats::default(),
                );
                sim::run_streaming(black_box(&valid), &mut sink).unwrap();
                sink
            })
        });
        group.finish();
    }
}

/// One integrator step with a foot on the ground (`ground.contact = "foot"`: the sole's
/// limit at every stage, the ground's checks after the step) against the pinned foot,
/// on the gait that stands (Lesson 12: the longest feasible step of Case 1).
fn foot_against_pinned(c: &mut Criterion) {
    let lesson = &gaitlab::lessons::builtin().unwrap()[11];
    let mut config = lesson.config().unwrap();
    config.simulation.steps = sim::params::MAX_STEPS;
    let mut group = c.benchmark_group("rk4 step, feasible gait (case1)");
    for contact in [sim::ground::Contact::Pinned, sim::ground::Contact::Foot] {
        config.ground.contact = contact;
        let walker = sim::Simulation::from_config(&config).unwrap();
        group.bench_function(contact.label(), |b| {
            let mut s = walker.clone();
            b.iter_custom(|iters| {
                let start = std::time::Instant::now();
                for _ in 0..iters {
                    black_box(s.advance().unwrap());
                }
                start.elapsed()
            })
        });
    }
    group.finish();
}

criterion_group!(dynamics, benches);
criterion_main!(dynamics);
