//! Heel strike as the ground sets it (issue 32.1): `reset`, `carry` and a rigid
//! `impact`, each in a whole run.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

use gaitlab_sim::coords;
use gaitlab_sim::ground::{GroundParams, HeelStrike};
use gaitlab_sim::impact::{angular_momentum_about, impact_map};
use gaitlab_sim::measured::parse_gait_csv;
use gaitlab_sim::run::run;
use gaitlab_sim::{Config, SimError};

const SCHWARTZ: &str = include_str!("../../../assets/gaits/schwartz2008-free.csv");

/// A person's gait (its rates at heel strike are not zero), three steps.
fn person() -> Config {
    let table = parse_gait_csv(SCHWARTZ.as_bytes(), None).unwrap();
    let mut config = Config::default().walking_table(&table).unwrap();
    config.simulation.steps = 3;
    config
}

fn with(mut config: Config, heel_strike: HeelStrike) -> Config {
    config.ground = GroundParams {
        heel_strike: Some(heel_strike),
        ..GroundParams::default()
    };
    config
}

/// Naming a gait's own heel strike changes nothing: `reset` for the paper's gait,
/// `carry` for a measured one, sample for sample; and the key left out is left out of
/// a written preset.
#[test]
fn each_gaits_own_heel_strike_named_is_the_run_without_the_key() {
    let mut paper = Config::default();
    paper.simulation.steps = 3;
    for (config, own) in [(paper, HeelStrike::Reset), (person(), HeelStrike::Carry)] {
        let plain = run(&config).unwrap();
        let named = run(&with(config.clone(), own)).unwrap();
        assert_eq!(plain, named, "{own:?}");
        assert!(plain.impacts.is_empty());
        assert!(!toml::to_string(&config).unwrap().contains("[ground]"));
        let text = toml::to_string(&with(config, HeelStrike::Impact)).unwrap();
        assert!(
            text.contains("[ground]\nheel_strike = \"impact\""),
            "{text}"
        );
    }
}

/// With an impact, each heel strike is two samples at one instant: the state just
/// before (the step's last) and just after, relabeled (the next step's first). The
/// rates after are the impact map's θ̇⁺ of the state before, relabeled (eq. 13); the
/// angular momentum about the landing tip is the same on both; the run reports each
/// impact's impulse and the energy it took.
#[test]
fn an_impact_is_two_samples_at_one_instant_and_keeps_the_angular_momentum() {
    let config = with(person(), HeelStrike::Impact);
    let model = config.model.build().unwrap();
    let out = run(&config).unwrap();
    assert!(out.error.is_none(), "{:?}", out.error);
    assert_eq!(out.impacts.len(), 2, "between three steps");
    for impact in &out.impacts {
        let k = out
            .samples
            .iter()
            .position(|s| s.step == impact.step + 1)
            .unwrap();
        let (before, after) = (&out.samples[k - 1], &out.samples[k]);
        assert_eq!(before.t_s, after.t_s, "one instant");
        assert_eq!(before.t_s, impact.t_s);
        assert_eq!(before.step, impact.step);
        assert_eq!(after.q, coords::relabel(&before.q), "eq. (13) on q");
        let theta = coords::theta_from_q(&before.q);
        let theta_dot = coords::theta_from_q(&before.q_dot);
        let map = impact_map(&model, &theta, &theta_dot).unwrap();
        let want = coords::relabel(&coords::q_from_theta(&map.theta_dot));
        for j in 0..5 {
            assert!(
                (after.q_dot[j] - want[j]).abs() < 1e-12 * (1.0 + want[j].abs()),
                "q̇⁺[{j}]: {} vs {}",
                after.q_dot[j],
                want[j]
            );
        }
        assert_eq!(impact.impulse_ns, map.impulse);
        assert!(impact.impulse_ns[1] > 0.0, "the ground pushes up");
        assert!(impact.kinetic_energy_lost_j > 0.0);
        assert!(impact.kinetic_energy_lost_j < impact.kinetic_energy_before_j);
        assert!(
            impact.stance_ankle_velocity_mps[1] >= 0.0,
            "the old foot lifts"
        );
        // about the landing tip, before and after (the new stance ankle at rest)
        let tip = model.swing_tip(&theta);
        let h0 = angular_momentum_about(&model, &theta, &theta_dot, [0.0, 0.0], tip);
        let h1 = angular_momentum_about(
            &model,
            &theta,
            &map.theta_dot,
            impact.stance_ankle_velocity_mps,
            tip,
        );
        assert!((h0 - h1).abs() < 1e-12 * h0.abs().max(1.0), "{h0} vs {h1}");
        // the kinetic energy of the samples (pinned at the old, then at the new stance
        // foot: the tip is at rest after the impact) drops by what the impact took
        let kinetic = |s: &gaitlab_sim::Sample| {
            model.kinetic_energy(&coords::theta_from_q(&s.q), &coords::theta_from_q(&s.q_dot))
        };
        let drop = kinetic(before) - kinetic(after);
        assert!(
            (drop - impact.kinetic_energy_lost_j).abs() < 1e-9 * (1.0 + drop.abs()),
            "kinetic energy {drop} J vs {} J",
            impact.kinetic_energy_lost_j
        );
        assert!((kinetic(before) - impact.kinetic_energy_before_j).abs() < 1e-9);
    }
    // the carried run's rates are not the impact's
    let carried = run(&person()).unwrap();
    let k = carried.samples.iter().position(|s| s.step == 1).unwrap();
    let j = out.samples.iter().position(|s| s.step == 1).unwrap();
    assert_ne!(carried.samples[k].q_dot, out.samples[j + 1].q_dot);
}

/// The paper's gait comes to rest at heel strike (q̇_d(T_c) = 0): the old stance
/// foot cannot leave the ground there, and the run stops with that reason at the
/// first heel strike, its samples up to it kept.
#[test]
fn the_papers_gait_under_an_impact_stops_at_a_double_support_impact() {
    let mut config = gaitlab_sim::Config::preset("case2-ctc").unwrap();
    config.simulation.steps = 3;
    let out = run(&with(config.clone(), HeelStrike::Impact)).unwrap();
    let Some(SimError::DoubleSupport {
        t_s,
        step,
        stance_ankle_rate_mps,
    }) = out.error.clone()
    else {
        panic!("{:?}", out.error);
    };
    assert_eq!(step, 0);
    assert!((t_s - 1.0).abs() < 1e-12, "at T_c: {t_s}");
    assert!(stance_ankle_rate_mps < 0.0);
    let message = out.error.unwrap().to_string();
    assert!(message.contains("double-support impact"), "{message}");
    assert!(message.contains("ground.heel_strike"), "{message}");
    assert_eq!(out.samples.last().unwrap().t_s, t_s);
    assert!(out.impacts.is_empty());
    let reset = run(&config).unwrap();
    assert_eq!(
        out.samples[..],
        reset.samples[..out.samples.len()],
        "the same walk up to the heel strike"
    );
}

/// Every run loop hands the impacts on: a streamed run to its statistics, through a
/// pair of sinks and a borrowed one, and runs in lock step each to its own sink.
#[test]
fn every_run_loop_hands_the_impacts_to_its_sinks() {
    use gaitlab_sim::run::{Recorder, RunStats, run_in_lock_step_streaming, run_streaming};
    let config = with(person(), HeelStrike::Impact);
    let valid = config.validated().unwrap();
    let mut pair = (Recorder::default(), RunStats::for_config(&config));
    let mut borrowed = &mut pair;
    run_streaming(&valid, &mut borrowed).unwrap();
    assert_eq!(pair.0.impacts.len(), 2);
    assert_eq!(pair.0.impacts, pair.1.impacts);
    let mut sinks = [RunStats::for_config(&config), RunStats::for_config(&config)];
    let plain = person().validated().unwrap();
    run_in_lock_step_streaming(&[valid, plain], &mut sinks).unwrap();
    assert_eq!(sinks[0].impacts, pair.1.impacts);
    assert!(sinks[1].impacts.is_empty(), "carried: no impact");
}

/// A simulation told mid-run to hit the ground with an impact does so from the next
/// heel strike on.
#[test]
fn the_ground_set_mid_run_applies_at_the_next_heel_strike() {
    let config = person();
    let mut sim = gaitlab_sim::Simulation::from_config(&config).unwrap();
    sim.set_ground(
        GroundParams {
            heel_strike: Some(HeelStrike::Impact),
            ..GroundParams::default()
        },
        config.feasibility,
    );
    let mut impacts = Vec::new();
    while !sim.finished() {
        sim.advance().unwrap();
        impacts.extend(sim.take_impact());
    }
    assert_eq!(impacts.len(), 2);
    assert!(impacts.iter().all(|i| i.kinetic_energy_lost_j > 1.0));
}

/// The angular momentum is the real one: a biped turning as one rigid body about its
/// stance ankle has H = I ω about it, that is 2T/ω with T its kinetic energy (every
/// link turns counter-clockwise at ω when θ̇ⱼ = −sⱼ ω).
#[test]
fn the_angular_momentum_of_a_rigid_turn_is_twice_the_energy_over_the_rate() {
    let model = Config::default().model.build().unwrap();
    let theta = [0.2, 0.1, -0.05, 0.3, 0.1];
    let omega = 0.7;
    let theta_dot: [f64; 5] = std::array::from_fn(|j| -gaitlab_sim::model::UP[j] * omega);
    let h = angular_momentum_about(&model, &theta, &theta_dot, [0.0, 0.0], [0.0, 0.0]);
    let t = model.kinetic_energy(&theta, &theta_dot);
    assert!(
        (h - 2.0 * t / omega).abs() < 1e-12 * h.abs(),
        "{h} vs {}",
        2.0 * t / omega
    );
    // about another point, moving: H_p = H_a + (p_a − p) × P with P the momentum
    let moving = angular_momentum_about(&model, &theta, &theta_dot, [0.5, 0.0], [0.0, 1.0]);
    assert!(
        (moving - h).abs() > 1.0,
        "the ankle's motion counts: {moving} vs {h}"
    );
}
