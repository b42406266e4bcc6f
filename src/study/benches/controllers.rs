//! The cost of one integrator step (RK4, the controller in every stage) under each
//! law, on the case: case 1's gait, a 20 kg pack 0.3 m above the hip, no
//! disturbance. The adaptive law's goal: at most 3x a CTC step.
//! `cargo bench -p gaitlab-study --bench controllers`
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gaitlab_sim::{Config, ControllerKind, Simulation, params::MAX_STEPS};

fn step_cost(c: &mut Criterion) {
    let mut group = c.benchmark_group("rk4 step, 20 kg pack");
    for kind in ControllerKind::ALL {
        let mut config = Config::preset("case1").unwrap();
        config.controller.kind = kind;
        config.plant.payload_kg = 20.0;
        config.plant.payload_height_m = 0.3;
        config.simulation.steps = MAX_STEPS;
        let walker = Simulation::from_config(&config).unwrap();
        group.bench_function(kind.label(), |b| {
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

criterion_group!(benches, step_cost);
criterion_main!(benches);
