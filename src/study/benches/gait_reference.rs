//! The cost of a measured gait's reference against the paper's polynomial one: one
//! RK4 step of the walk (the reference is tabulated per half step, so the goal is at
//! most 1.1x), one evaluation of q_d, q̇_d, q̈_d (spline and mapping against the
//! polynomials and the inverse kinematics), and the table built for a run.
//! `cargo bench -p gaitlab-study --bench gait_reference`
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gaitlab_sim::measured::builtin_gait;
use gaitlab_sim::{Config, Simulation, params::MAX_STEPS};

fn configs() -> [(&'static str, Config); 2] {
    let mut paper = Config::preset("case2-smc").unwrap();
    paper.simulation.steps = MAX_STEPS;
    let table = builtin_gait("schwartz2008-free").unwrap().unwrap();
    let person = paper.walking_table(&table).unwrap();
    [
        ("polynomial (Section III)", paper),
        ("table (Schwartz 2008)", person),
    ]
}

fn step_cost(c: &mut Criterion) {
    let mut group = c.benchmark_group("rk4 step, case 2 SMC");
    for (name, config) in configs() {
        let walker = Simulation::from_config(&config).unwrap();
        group.bench_function(name, |b| {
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

fn reference_cost(c: &mut Criterion) {
    let mut group = c.benchmark_group("q_d, q̇_d, q̈_d at one instant");
    for (name, config) in configs() {
        let gait = config.gait.build(&config.model.build().unwrap()).unwrap();
        let tc = gait.period();
        let mut i = 0u32;
        group.bench_function(name, |b| {
            b.iter(|| {
                i = (i + 1) % 1000;
                black_box(gait.reference(tc * f64::from(i) / 1000.0))
            })
        });
    }
    group.finish();
}

fn table_cost(c: &mut Criterion) {
    let mut group = c.benchmark_group("a run's reference table (validate + tabulate)");
    for (name, config) in configs() {
        group.bench_function(name, |b| {
            b.iter(|| black_box(config.validated().unwrap().reference_table()))
        });
    }
    group.finish();
}

criterion_group!(benches, step_cost, reference_cost, table_cost);
criterion_main!(benches);
