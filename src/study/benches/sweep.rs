//! A gain map's cost against the same simulated work done as one run, side by side in
//! one run of the benchmark: a 32×32 map of one-step case2-smc cells (k × λ) on one
//! thread, the same 1,024 steps walked as one run of 1,024 steps (the sink a cell uses,
//! [`sweep::run_until_stopped`]), and the map on every core. The cost of a cell beyond
//! its simulation is the first two's ratio; the parallel speed-up the first and third's.
//! `cargo bench -p gaitlab-study --bench sweep`.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;

use gaitlab_sim::Config;
use gaitlab_study::sweep::{self, Axis, Sweep};

fn base() -> Config {
    let mut base = Config::preset("case2-smc").unwrap();
    base.simulation.steps = 1;
    base
}

fn map_32x32() -> Sweep {
    let x = Axis::parse("controller.k=5:40:32").unwrap();
    let y = Axis::parse("controller.lambda=2:20:32").unwrap();
    Sweep::new(&base(), x, Some(y)).unwrap()
}

fn run_all(s: &Sweep) -> usize {
    let stop = AtomicBool::new(false);
    (0..s.cells())
        .into_par_iter()
        .filter_map(|cell| sweep::run_cell(s, cell, &stop))
        .count()
}

fn benches(c: &mut Criterion) {
    let s = map_32x32();
    let mut long = base();
    long.simulation.steps = s.cells();
    let mut g = c.benchmark_group("sweep 32x32 case2-smc, 1 step a cell");
    g.sample_size(10);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    g.bench_function("map, 1 thread", |b| {
        b.iter(|| assert_eq!(one.install(|| run_all(&s)), 1024))
    });
    g.bench_function("one run of 1024 steps", |b| {
        b.iter(|| {
            let stop = AtomicBool::new(false);
            let valid = long.validated().unwrap();
            let (metrics, status) = sweep::run_until_stopped(&valid, &stop).unwrap();
            assert_eq!(status, sweep::Status::Ok);
            metrics
        })
    });
    let threads = rayon::current_num_threads();
    g.bench_function(format!("map, {threads} threads"), |b| {
        b.iter(|| assert_eq!(run_all(&s), 1024))
    });
    g.finish();
}

criterion_group!(sweep_benches, benches);
criterion_main!(sweep_benches);
