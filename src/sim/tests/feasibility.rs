//! Feasibility against laws that do not use its formulas: a biped held still (the
//! ground carries its weight, and the centre of pressure lies under its centre of
//! mass), and on walking runs Newton's law for the whole biped from finite
//! differences of the centre of mass, and Euler's law (the moment about the stance
//! ankle) from finite differences of the angular momentum.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use gaitlab_sim::feasibility::{
    FeasibilityParams, FeasibilitySummary, GroundReaction, ground_reaction,
};
use gaitlab_sim::model::UP;
use gaitlab_sim::{self as sim, BipedModel, Config, N, PlantParams, Sample, coords};

fn preset(name: &str) -> Config {
    Config::from_toml_str(sim::config::preset_source(name).unwrap()).unwrap()
}

/// Centres of mass and velocities of the links, and each link's angular velocity
/// counter-clockwise, from the link geometry written out here (not eq. 2's cᵢⱼ): the
/// lower end of link 1 at the origin, links 1-3 pointing up, 4-5 down from the hip.
fn links_state(
    model: &BipedModel,
    theta: &[f64; N],
    theta_dot: &[f64; N],
) -> ([[f64; 2]; N], [[f64; 2]; N], [f64; N]) {
    let l = model.links.map(|k| k.length_m);
    let d = model.links.map(|k| k.com_m);
    let dir = |j: usize| [theta[j].sin(), UP[j] * theta[j].cos()];
    let ddir = |j: usize| {
        [
            theta[j].cos() * theta_dot[j],
            -UP[j] * theta[j].sin() * theta_dot[j],
        ]
    };
    let add = |a: [f64; 2], b: [f64; 2], k: f64| [a[0] + k * b[0], a[1] + k * b[1]];
    // joints and their velocities
    let knee = add([0.0; 2], dir(0), l[0]);
    let knee_v = add([0.0; 2], ddir(0), l[0]);
    let hip = add(knee, dir(1), l[1]);
    let hip_v = add(knee_v, ddir(1), l[1]);
    let swing_knee = add(hip, dir(3), l[3]);
    let swing_knee_v = add(hip_v, ddir(3), l[3]);
    let starts = [[0.0; 2], knee, hip, hip, swing_knee];
    let starts_v = [[0.0; 2], knee_v, hip_v, hip_v, swing_knee_v];
    // dᵢ is measured from a link's lower end: the foot for the stance shank, the knee
    // for the stance thigh, the hip for the torso, and for the swing links (which
    // point down from the hip) the knee and the tip: L − d from where they start
    let along = |j: usize| if j < 3 { d[j] } else { l[j] - d[j] };
    let p = std::array::from_fn(|j| add(starts[j], dir(j), along(j)));
    let v = std::array::from_fn(|j| add(starts_v[j], ddir(j), along(j)));
    // e = (sin θ, s cos θ) turns clockwise with θ where s = +1, counter-clockwise where
    // s = −1
    let omega = std::array::from_fn(|j| -UP[j] * theta_dot[j]);
    (p, v, omega)
}

fn centre_of_mass(model: &BipedModel, theta: &[f64; N]) -> [f64; 2] {
    let (p, _, _) = links_state(model, theta, &[0.0; N]);
    let m = model.links.map(|k| k.mass_kg);
    let total: f64 = m.iter().sum();
    let x = (0..N).map(|i| m[i] * p[i][0]).sum::<f64>() / total;
    let y = (0..N).map(|i| m[i] * p[i][1]).sum::<f64>() / total;
    [x, y]
}

/// Angular momentum about the stance ankle, counter-clockwise, kg m²/s.
fn angular_momentum(model: &BipedModel, theta: &[f64; N], theta_dot: &[f64; N]) -> f64 {
    let (p, v, omega) = links_state(model, theta, theta_dot);
    (0..N)
        .map(|i| {
            let k = model.links[i];
            k.mass_kg * (p[i][0] * v[i][1] - p[i][1] * v[i][0]) + k.inertia_kgm2 * omega[i]
        })
        .sum()
}

/// Held still in a leaning posture by the torques that balance gravity, the ground
/// carries the weight, pushes no sideways, and the centre of pressure lies under the
/// centre of mass; leaning forward puts it ahead of the ankle.
#[test]
fn a_biped_held_still_stands_on_its_centre_of_mass() {
    let pack = PlantParams {
        payload_kg: 20.0,
        payload_height_m: 0.4,
        ..PlantParams::default()
    };
    for plant in [PlantParams::default(), pack] {
        let model = plant.build(&sim::ModelParams::default()).unwrap();
        let weight = model.links.iter().map(|k| k.mass_kg).sum::<f64>() * model.gravity_mps2;
        let mut checked = 0;
        for theta in [
            [0.0, 0.0, 0.0, 0.0, 0.0],
            [0.15, -0.3, 0.0, 0.25, -0.1],
            [-0.2, -0.4, 0.05, 0.3, 0.2],
            [0.3, 0.2, 0.1, -0.2, -0.3],
        ] {
            let q = coords::q_from_theta(&theta);
            // the holding torques: D q̈ + C q̇ + G = τ with q̇ = q̈ = 0
            let tau_q: [f64; N] = model.dynamics_q(&q, &[0.0; N]).gravity.into();
            let g = ground_reaction(&model, &theta, &[0.0; N], &[0.0; N], tau_q[0]);
            let com = centre_of_mass(&model, &theta);
            assert!((g.force_n[1] - weight).abs() < 1e-9 * weight, "{g:?}");
            assert!(g.force_n[0].abs() < 1e-9, "{g:?}");
            assert!(
                (g.cop_x_m - com[0]).abs() < 1e-12,
                "CoP {} vs COM {}",
                g.cop_x_m,
                com[0]
            );
            assert!(g.friction_ratio() < 1e-12);
            if com[0] > 0.01 {
                assert!(tau_q[0] < 0.0 && g.cop_x_m > 0.0, "leaning forward: {g:?}");
            }
            checked += 1;
        }
        assert_eq!(checked, 4);
    }
}

/// θ of a sample, and its world centre of mass.
fn com_world(model: &BipedModel, s: &Sample) -> [f64; 2] {
    let c = centre_of_mass(model, &coords::theta_from_q(&s.q));
    [c[0] + s.stance_x_m, c[1]]
}

/// Indices of samples whose two neighbours on each side lie in the same step, under a
/// smooth torque: no sign change among them of a joint's disturbance or velocity, nor
/// of |s| − φ (the kink of sat(s/φ)).
fn smooth_interior(samples: &[Sample], phi: &[f64; N]) -> Vec<usize> {
    (2..samples.len() - 2)
        .filter(|&k| {
            let w = &samples[k - 2..=k + 2];
            // the relabeling resets the velocities between two steps: never across it
            let same_step = w.iter().all(|x| x.step == w[0].step);
            let smooth = (0..N).all(|j| {
                w.iter().all(|x| {
                    x.disturbance[j].signum() == w[0].disturbance[j].signum()
                        && x.q_dot[j].signum() == w[0].q_dot[j].signum()
                        && (x.sliding_surface[j].abs() - phi[j]).signum()
                            == (w[0].sliding_surface[j].abs() - phi[j]).signum()
                })
            });
            same_step && smooth
        })
        .collect()
}

/// On walking runs F = d(momentum)/dt − M g, with the momentum from finite differences
/// of the centre of mass, and x_cop F_y = dH/dt + g Σ mᵢ xᵢ (the moment about the
/// stance ankle) with H from finite differences of the angular momentum.
#[test]
fn walking_runs_obey_newton_and_euler_for_the_whole_biped() {
    // case1; case2-smc (with the disturbance of eq. 50 on every joint); and case2-smc
    // on a plant with a 15 kg pack and viscous joint friction, whose ankle torque has
    // all three parts and whose masses are not the model's
    let mut heavy = preset("case2-smc");
    heavy.plant.payload_kg = 15.0;
    heavy.plant.payload_height_m = 0.3;
    heavy.plant.viscous_friction_nms = [3.0, 1.0, 1.0, 1.0, 1.0];
    for (name, mut config) in [
        ("case1", preset("case1")),
        ("case2-smc", preset("case2-smc")),
        ("case2-smc, pack and friction", heavy),
    ] {
        config.simulation.steps = 2;
        let out = sim::run(&config).unwrap();
        let model = config.plant.build(&config.model).unwrap();
        let m_total: f64 = model.links.iter().map(|k| k.mass_kg).sum();
        let g = model.gravity_mps2;
        let h = config.simulation.dt_s;
        let s = &out.samples;
        let idx = smooth_interior(s, &config.controller.phi);
        assert!(
            idx.len() > s.len() * 8 / 10,
            "{name}: {} of {}",
            idx.len(),
            s.len()
        );
        let (mut worst_f, mut worst_cop) = (0.0f64, 0.0f64);
        for &k in &idx {
            // the five-point second difference: error ~ h⁴ x⁽⁶⁾/90
            let c: Vec<[f64; 2]> = (k - 2..=k + 2).map(|i| com_world(&model, &s[i])).collect();
            let second = |i: usize| {
                (-c[0][i] + 16.0 * c[1][i] - 30.0 * c[2][i] + 16.0 * c[3][i] - c[4][i])
                    / (12.0 * h * h)
            };
            let fd = [m_total * second(0), m_total * second(1) + m_total * g];
            for i in 0..2 {
                let e = (fd[i] - s[k].grf_n[i]).abs();
                if e > worst_f {
                    worst_f = e;
                }
            }
            let hm = |x: &Sample| {
                angular_momentum(
                    &model,
                    &coords::theta_from_q(&x.q),
                    &coords::theta_from_q(&x.q_dot),
                )
            };
            // the five-point first difference: error ~ h⁴ H⁽⁵⁾/30
            let dh = (hm(&s[k - 2]) - 8.0 * hm(&s[k - 1]) + 8.0 * hm(&s[k + 1]) - hm(&s[k + 2]))
                / (12.0 * h);
            let theta = coords::theta_from_q(&s[k].q);
            let (p, _, _) = links_state(&model, &theta, &[0.0; N]);
            let gravity_moment: f64 = (0..N).map(|i| model.links[i].mass_kg * g * p[i][0]).sum();
            let cop = (dh + gravity_moment) / s[k].grf_n[1];
            worst_cop = worst_cop.max((cop - s[k].cop_x_m).abs());
        }
        println!(
            "{name}: {} samples, |F − F_fd| ≤ {worst_f:.2e} N, |x_cop − x_cop(H)| ≤ {worst_cop:.2e} m",
            idx.len()
        );
        // five-point differences at dt = 1 ms: measured at most 2e-5 N and 3e-9 m here
        assert!(worst_f < 1e-3, "{name}: force off by {worst_f} N");
        assert!(worst_cop < 1e-6, "{name}: CoP off by {worst_cop} m");
    }
}

/// The paper's gait under CTC: the foot pushes throughout (no lift), and the summary
/// counts what the samples say.
#[test]
fn the_summary_counts_lift_slip_and_tip_from_the_samples() {
    let mut config = preset("case1");
    config.simulation.steps = 2;
    let out = sim::run(&config).unwrap();
    let p = config.feasibility;
    let mut summary = FeasibilitySummary::default();
    for s in &out.samples {
        summary.add(&s.ground_reaction(), s.t_s, &p);
    }
    let count = |f: &dyn Fn(&GroundReaction) -> bool| {
        out.samples
            .iter()
            .filter(|s| f(&s.ground_reaction()))
            .count() as u64
    };
    assert_eq!(summary.samples, out.samples.len() as u64);
    assert_eq!(summary.lift_samples, count(&|g| g.force_n[1] <= 0.0));
    assert_eq!(
        summary.slip_samples,
        count(&|g| g.force_n[1] > 0.0 && g.force_n[0].abs() > p.friction_coefficient * g.force_n[1])
    );
    assert_eq!(
        summary.tip_samples,
        count(&|g| g.force_n[1] > 0.0 && (g.cop_x_m < -p.heel_m || g.cop_x_m > p.toe_m))
    );
    assert_eq!(summary.infeasible_samples, count(&|g| !g.feasible(&p)));
    let min_fy = out
        .samples
        .iter()
        .map(|s| s.grf_n[1])
        .fold(f64::INFINITY, f64::min);
    assert_eq!(summary.min_grf_y_n.value, min_fy);
    let at = out
        .samples
        .iter()
        .find(|s| s.grf_n[1] == min_fy)
        .unwrap()
        .t_s;
    assert_eq!(summary.min_grf_y_n.t_s, at);
    let max_ratio = out
        .samples
        .iter()
        .map(|s| s.ground_reaction().friction_ratio())
        .fold(0.0, f64::max);
    assert_eq!(summary.max_friction_ratio.value, max_ratio);
    let (lo, hi) = out
        .samples
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.cop_x_m), hi.max(s.cop_x_m))
        });
    assert_eq!((summary.cop_min_m, summary.cop_max_m), (lo, hi));
    let overhang = (-p.heel_m - lo).max(hi - p.toe_m);
    assert!((summary.max_cop_overhang_m.value - overhang).abs() < 1e-15);
    let [lift, slip, tip, any] = summary.fractions();
    let n = out.samples.len() as f64;
    assert_eq!(lift, summary.lift_samples as f64 / n);
    assert_eq!(slip, summary.slip_samples as f64 / n);
    assert_eq!(tip, summary.tip_samples as f64 / n);
    assert_eq!(any, summary.infeasible_samples as f64 / n);
    println!(
        "case1: Fy ≥ {min_fy:.1} N, |Fx|/Fy ≤ {max_ratio:.3}, CoP {lo:.3}..{hi:.3} m; infeasible {:.1}% (lift {:.1}%, slip {:.1}%, tip {:.1}%)",
        any * 100.0,
        lift * 100.0,
        slip * 100.0,
        tip * 100.0
    );
}

/// A worst case that happens twice keeps the time it first happened (the summary
/// says when the foot first came to its worst), for each of the three.
#[test]
fn a_worst_case_reached_twice_keeps_its_first_time() {
    let p = FeasibilityParams::default();
    let g = |fx: f64, fy: f64, cop: f64| GroundReaction {
        force_n: [fx, fy],
        cop_x_m: cop,
    };
    let mut s = FeasibilitySummary::default();
    let samples = [
        (g(100.0, 500.0, 0.30), 0.1),
        (g(10.0, 300.0, 0.0), 0.2),
        (g(100.0, 500.0, 0.30), 0.3),
        (g(10.0, 300.0, 0.0), 0.4),
    ];
    for (r, t) in &samples {
        s.add(r, *t, &p);
    }
    assert_eq!(s.samples, samples.len() as u64);
    assert_eq!((s.min_grf_y_n.value, s.min_grf_y_n.t_s), (300.0, 0.2));
    assert_eq!(
        (s.max_friction_ratio.value, s.max_friction_ratio.t_s),
        (0.2, 0.1)
    );
    assert!((s.max_cop_overhang_m.value - (0.30 - p.toe_m)).abs() < 1e-15);
    assert_eq!(s.max_cop_overhang_m.t_s, 0.1);
}

/// Each judgement at its edge: pushing with zero force lifts; exactly μ does not slip,
/// just above does; the CoP exactly at heel or toe stays on the sole.
#[test]
fn the_judgements_hold_at_their_edges() {
    let p = FeasibilityParams::default();
    let at = |fx: f64, fy: f64, cop: f64| GroundReaction {
        force_n: [fx, fy],
        cop_x_m: cop,
    };
    assert!(at(0.0, 0.0, 0.0).lifts());
    assert!(at(0.0, -1.0, 0.0).lifts() && !at(0.0, -1.0, 0.0).slips(&p));
    assert_eq!(at(1.0, 0.0, 0.0).friction_ratio(), f64::INFINITY);
    // no push and no sideways force still needs more friction than any (not 0/0)
    assert_eq!(at(0.0, 0.0, 0.0).friction_ratio(), f64::INFINITY);
    assert!(!at(0.0, 1e-9, 0.0).lifts());
    assert!(!at(60.0, 100.0, 0.0).slips(&p) && at(60.0001, 100.0, 0.0).slips(&p));
    assert!(at(-60.0001, 100.0, 0.0).slips(&p));
    assert!(!at(0.0, 100.0, -0.07).tips(&p) && at(0.0, 100.0, -0.0701).tips(&p));
    assert!(!at(0.0, 100.0, 0.18).tips(&p) && at(0.0, 100.0, 0.1801).tips(&p));
    assert!(at(0.0, 100.0, 0.1).feasible(&p));
    assert!(!at(0.0, -100.0, 0.1).feasible(&p));
    assert!(!at(0.0, 100.0, 0.3).feasible(&p) && !at(70.0, 100.0, 0.0).feasible(&p));
    // a lifted foot neither slips nor tips: it is counted once, as lifting
    let mut s = FeasibilitySummary::default();
    s.add(&at(0.0, -5.0, 9.0), 0.5, &p);
    s.add(&at(70.0, 100.0, 0.3), 1.5, &p);
    assert_eq!(
        (
            s.lift_samples,
            s.slip_samples,
            s.tip_samples,
            s.infeasible_samples
        ),
        (1, 1, 1, 2)
    );
    assert_eq!((s.min_grf_y_n.value, s.min_grf_y_n.t_s), (-5.0, 0.5));
    assert_eq!(
        (s.max_friction_ratio.value, s.max_friction_ratio.t_s),
        (0.7, 1.5)
    );
    assert!((s.max_cop_overhang_m.value - 0.12).abs() < 1e-12);
    assert_eq!((s.cop_min_m, s.cop_max_m), (0.3, 0.3));
}

/// The [feasibility] table: the defaults, its bounds, and refusals by key.
#[test]
fn the_feasibility_table_is_checked_by_key() {
    let c =
        Config::from_toml_str("[feasibility]\nfriction_coefficient = 0.8\ntoe_m = 0.2\n").unwrap();
    assert_eq!(c.feasibility.friction_coefficient, 0.8);
    assert_eq!(c.feasibility.toe_m, 0.2);
    assert_eq!(c.feasibility.heel_m, 0.07);
    let d = FeasibilityParams::default();
    assert_eq!(
        (d.friction_coefficient, d.heel_m, d.toe_m),
        (0.6, 0.07, 0.18)
    );
    for (src, key) in [
        (
            "friction_coefficient = 0.0",
            "feasibility.friction_coefficient",
        ),
        (
            "friction_coefficient = -1.0",
            "feasibility.friction_coefficient",
        ),
        (
            "friction_coefficient = 10.5",
            "feasibility.friction_coefficient",
        ),
        (
            "friction_coefficient = nan",
            "feasibility.friction_coefficient",
        ),
        ("heel_m = -0.01", "feasibility.heel_m"),
        ("heel_m = 1.5", "feasibility.heel_m"),
        ("toe_m = nan", "feasibility.toe_m"),
        ("toe_m = 1.01", "feasibility.toe_m"),
    ] {
        let err = Config::from_toml_str(&format!("[feasibility]\n{src}\n"))
            .unwrap_err()
            .to_string();
        assert!(err.contains(key), "{src}: {err}");
    }
    for src in [
        "friction_coefficient = 10.0",
        "heel_m = 0.0",
        "toe_m = 1.0",
        "heel_m = 1.0",
        "toe_m = 0.0",
    ] {
        Config::from_toml_str(&format!("[feasibility]\n{src}\n"))
            .unwrap_or_else(|e| panic!("{src}: {e}"));
    }
}
