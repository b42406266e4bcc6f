//! Benchmarks of the simulation core's hot paths.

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
    for preset in ["case1", "case2-smc"] {
        let config = Config::preset(preset).unwrap();
        let fresh = sim::Simulation::new(&config).unwrap();
        c.bench_function(&format!("one RK4 step with controller ({preset})"), |b| {
            b.iter_batched_ref(
                || fresh.clone(),
                |s| s.advance().unwrap(),
                criterion::BatchSize::SmallInput,
            )
        });
        c.bench_function(
            &format!("one simulated second, no recording ({preset})"),
            |b| {
                b.iter_batched_ref(
                    || fresh.clone(),
                    |s| {
                        while !s.finished() {
                            s.advance().unwrap();
                        }
                    },
                    criterion::BatchSize::SmallInput,
                )
            },
        );
    }
    let mut group = c.benchmark_group("one walking step recorded (1000 RK4 steps + samples)");
    group.sample_size(20);
    for preset in ["case1", "case2-smc"] {
        let config = Config::preset(preset).unwrap();
        group.bench_function(preset, |b| b.iter(|| sim::run(black_box(&config)).unwrap()));
    }
    group.finish();
}

criterion_group!(dynamics, benches);
criterion_main!(dynamics);
