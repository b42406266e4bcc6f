//! The cost of one integrator step under a sampled controller (issue 31) against the
//! continuous law's: CTC on Case 1 (no disturbance: the continuous law's stages need
//! no solve at all) and on Case 2 (the disturbance: one solve a stage either way), the
//! law continuous, at 1 kHz and at 250 Hz. A sampled step evaluates the law once a
//! period, and the plant (D, C θ̇ + G and a solve) at every stage.
//! `cargo bench -p gaitlab-study --bench sampled`
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use gaitlab_sim::{Config, Simulation, params::MAX_STEPS};

fn step_cost(c: &mut Criterion) {
    for preset in ["case1", "case2-ctc"] {
        let mut group = c.benchmark_group(format!("rk4 step, {preset} CTC"));
        for (label, rate_hz) in [("continuous", 0.0), ("1 kHz", 1000.0), ("250 Hz", 250.0)] {
            let mut config = Config::preset(preset).unwrap();
            config.controller.rate_hz = rate_hz;
            config.simulation.steps = MAX_STEPS;
            let walker = Simulation::from_config(&config).unwrap();
            group.bench_function(label, |b| {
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
}

criterion_group!(benches, step_cost);
criterion_main!(benches);
