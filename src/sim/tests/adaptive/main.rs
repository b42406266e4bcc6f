//! The adaptive law (Slotine-Li) and its regressor against what they must satisfy:
//! Y p equals the equations of motion it was derived from, the base parameters are
//! the model's constants, the estimates swap with the legs, V = ½sᵀDs + ½p̃ᵀΓ⁻¹p̃ does
//! not increase within a step, the pack is learnt, and bad gains are refused. The tests
//! are in submodules: the regressor's laws, the torque against the textbook law, closed-loop
//! runs, the gains' checks, and the printed measurements.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use gaitlab_sim::controller::adaptive::EstimateLaw;
use gaitlab_sim::regressor::{
    self, NUM_PARAMS, RegressorState, base_parameters, carries, physical_parameters,
};
use gaitlab_sim::{BipedModel, Config, ControllerKind, ModelParams, N, PlantParams, Sample};
use nalgebra::{DMatrix, Vector5};

mod closed_loop_runs;
mod gains;
mod measurements;
mod regressor_laws;
mod textbook_torque;

/// A deterministic uniform stream in [lo, hi) (splitmix64).
struct Stream(u64);

impl Stream {
    fn next(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * (z >> 11) as f64 / (1u64 << 53) as f64
    }
    fn vec(&mut self, lo: f64, hi: f64) -> [f64; N] {
        std::array::from_fn(|_| self.next(lo, hi))
    }
}

fn pack_plant() -> BipedModel {
    PlantParams {
        payload_kg: 20.0,
        payload_height_m: 0.3,
        ..PlantParams::default()
    }
    .build(&ModelParams::default())
    .unwrap()
}

/// The 20 kg pack case of the issue: case 1 (no disturbance), the pack 0.3 m above the
/// hip, `steps` steps.
fn pack_case(kind: ControllerKind, steps: usize) -> Config {
    let mut c = Config::preset("case1").unwrap();
    c.controller.kind = kind;
    c.plant.payload_kg = 20.0;
    c.plant.payload_height_m = 0.3;
    c.simulation.steps = steps;
    c
}

/// Σⱼ RMS eⱼ over the samples of the last `n` steps.
fn rms_last_steps(samples: &[Sample], n: usize) -> f64 {
    let last = samples.last().unwrap().step;
    let tail: Vec<&Sample> = samples.iter().filter(|s| s.step + n > last).collect();
    (0..N)
        .map(|j| (tail.iter().map(|s| s.error[j].powi(2)).sum::<f64>() / tail.len() as f64).sqrt())
        .sum()
}
