//! The longest feasible step (`gaitlab feasible`): the search's answer holds, and
//! refused ranges say so.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use gaitlab_sim::{self as sim, Config};
use gaitlab_study::feasible_step::{
    check_search, longest_feasible_step, periodic_gait_config, run_feasibility,
};

fn preset(name: &str) -> Config {
    Config::from_toml_str(sim::config::preset_source(name).unwrap()).unwrap()
}

/// The search's answer holds: the gait it returns is periodic and starts on itself, no
/// sample of it needs glue, and a step one resolution longer does; refused ranges say so.
#[test]
fn the_longest_feasible_step_stands_and_a_longer_one_does_not() {
    let mut config = preset("case1");
    config.simulation.steps = 2;
    let found = longest_feasible_step(&config, 0.02, 0.4, 0.02, 0.002).unwrap();
    assert!(found.tried.len() >= 20, "{} tried", found.tried.len());
    let l = found.longest_m.expect("a short step stands");
    let best = periodic_gait_config(&config, l).unwrap();
    assert_eq!(best.gait.hip_half_travel_m, l / 4.0);
    // started on the gait: CTC on the model tracks it from the first sample
    let first = sim::run(&best).unwrap().samples[0];
    assert!(
        first.error.iter().all(|e| e.abs() < 1e-12),
        "{:?}",
        first.error
    );
    let f = run_feasibility(&best).unwrap();
    assert_eq!(f.infeasible_samples, 0);
    assert_eq!(f.samples, 2001);
    let longer = run_feasibility(&periodic_gait_config(&config, l + 0.002).unwrap()).unwrap();
    assert!(longer.infeasible_samples > 0, "{longer:?}");
    // every point tried on the grid above the answer failed
    assert!(
        found
            .tried
            .iter()
            .filter(|t| t.0 > l + 1e-12)
            .all(|t| t.1 > 0.0)
    );
    assert!(
        found
            .tried
            .iter()
            .any(|t| (t.0 - l).abs() < 1e-12 && t.1 == 0.0)
    );
    // the refinement stops once the bracket is the resolution (binary-exact lengths:
    // 0.125 stands, 0.1875 does not): with the resolution at the grid the three grid
    // points alone are tried, with half of it one bisection (0.15625, which stands)
    for (resolution, tried, longest) in [(0.0625, 3, 0.125), (0.03125, 4, 0.15625)] {
        let s = longest_feasible_step(&config, 0.125, 0.25, 0.0625, resolution).unwrap();
        assert_eq!(
            s.tried.len(),
            tried,
            "resolution {resolution}: {:?}",
            s.tried
        );
        assert_eq!(s.longest_m, Some(longest));
    }
    // the paper's step (1.136 m) does not stand even when started on its gait
    let paper = run_feasibility(&periodic_gait_config(&config, 1.136045).unwrap()).unwrap();
    assert!(paper.tip_samples > paper.samples / 2, "{paper:?}");
    println!(
        "longest feasible step (grid 0.02 m, resolution 2 mm): {l:.4} m; the paper's step tips in {:.1}% of the samples",
        paper.fractions()[2] * 100.0
    );
    for (from, to, grid, res) in [
        (0.0, 0.4, 0.02, 0.002),
        (0.4, 0.2, 0.02, 0.002),
        (0.02, 0.4, 0.0, 0.002),
        (0.02, 0.4, 0.01, 0.02),
        (0.02, 1e9, 0.01, 0.001),
        (f64::NAN, 0.4, 0.02, 0.002),
    ] {
        let e = longest_feasible_step(&config, from, to, grid, res).unwrap_err();
        assert_eq!(e.field(), "step_length_m", "{from} {to} {grid} {res}: {e}");
    }
    // the bounds themselves: exactly 10,000 grid intervals, a resolution of a micron or
    // equal to the grid are accepted; one more interval or a finer resolution are not
    assert!(check_search(0.5, 1.5, 1e-4, 1e-4).is_ok());
    assert!(check_search(0.5, 1.5, 0.99e-4, 0.99e-4).is_err());
    assert!(check_search(0.1, 0.2, 0.01, 1e-6).is_ok());
    assert!(check_search(0.1, 0.2, 0.01, 0.99e-6).is_err());
    assert!(check_search(0.1, 0.2, 0.01, 0.01).is_ok());
    assert!(check_search(0.1, 0.2, 0.01, 0.0101).is_err());
    assert!(check_search(0.1, 0.1, 0.01, 0.001).is_err());
    assert!(check_search(0.1, f64::INFINITY, 0.01, 0.001).is_err());
    assert!(check_search(0.1, 0.2, -0.01, 0.001).is_err());
}

/// The longest feasible step's gait walks ten steps on a foot (`ground.contact =
/// "foot"`): the search judged it against the same sole, and on it no sample is
/// limited and the biped does not fall (issue 32.4).
#[test]
fn the_feasible_step_walks_ten_steps_on_a_foot() {
    let mut config = preset("case1");
    config.simulation.steps = 2;
    let found = longest_feasible_step(&config, 0.02, 0.4, 0.02, 0.002).unwrap();
    let mut best = periodic_gait_config(&config, found.longest_m.unwrap()).unwrap();
    best.simulation.steps = 10;
    best.ground.contact = sim::ground::Contact::Foot;
    let out = sim::run(&best).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    assert!(out.ground_end.is_none(), "{:?}", out.ground_end);
    assert_eq!(out.samples.last().unwrap().step, 9);
    assert!(
        out.samples
            .iter()
            .all(|s| s.sole == sim::foot::SoleContact::Holds)
    );
}
