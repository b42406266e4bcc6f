//! Issue 9's speed goal: a 32×32 gain map of one-step case2-smc runs (k × λ), on one
//! thread and on every core, measured side by side in one run, so the parallel
//! speed-up is their ratio. `cargo bench --no-default-features --bench sweep`.

use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;

use gaitlab::sim::Config;
use gaitlab::sweep::{self, Axis, Sweep};

fn map_32x32() -> Sweep {
    let mut base = Config::preset("case2-smc").unwrap();
    base.simulation.steps = 1;
    let x = Axis::parse("controller.k=5:40:32").unwrap();
    let y = Axis::parse("controller.lambda=2:20:32").unwrap();
    Sweep::new(&base, x, Some(y)).unwrap()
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
    let mut g = c.benchmark_group("sweep 32x32 case2-smc, 1 step a cell");
    g.sample_size(10);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    g.bench_function("1 thread", |b| {
        b.iter(|| assert_eq!(one.install(|| run_all(&s)), 1024))
    });
    let threads = rayon::current_num_threads();
    g.bench_function(format!("{threads} threads"), |b| {
        b.iter(|| assert_eq!(run_all(&s), 1024))
    });
    g.finish();
}

criterion_group!(sweep_benches, benches);
criterion_main!(sweep_benches);
