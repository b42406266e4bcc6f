//! The documented bounds of the model, the plant and the run, exactly at and past them.

use super::*;

fn field_of(p: &ModelParams) -> Result<(), String> {
    p.build().map(|_| ()).map_err(|e| e.field().to_string())
}

/// The documented bounds of ModelParams::build: 0 ≤ g ≤ MAX_GRAVITY; 0 < m ≤ MAX_MASS,
/// 0 < L ≤ MAX_LENGTH, 0 < I ≤ MAX_INERTIA; 0 ≤ d ≤ L; all finite. Exactly at a bound
/// is accepted, one ulp beyond is refused by name.
#[test]
fn model_bounds_are_exact() {
    let base = ModelParams::default();
    let g = |v: f64| ModelParams {
        gravity_mps2: v,
        ..base
    };
    for ok in [0.0, 1e-300, MAX_GRAVITY_MPS2] {
        assert_eq!(field_of(&g(ok)), Ok(()), "g = {ok}");
    }
    for bad in [-1e-300, MAX_GRAVITY_MPS2.next_up(), f64::NAN, f64::INFINITY] {
        assert_eq!(
            field_of(&g(bad)),
            Err("model.gravity_mps2".into()),
            "g = {bad}"
        );
    }
    type Pick = fn(&mut ModelParams) -> &mut LinkParams;
    let picks: [(&str, Pick); 3] = [
        ("shank", |p| &mut p.shank),
        ("thigh", |p| &mut p.thigh),
        ("torso", |p| &mut p.torso),
    ];
    type Field = fn(&mut LinkParams) -> &mut f64;
    let fields: [(&str, Field, f64); 3] = [
        ("mass_kg", |l| &mut l.mass_kg, MAX_MASS_KG),
        ("length_m", |l| &mut l.length_m, MAX_LENGTH_M),
        ("inertia_kgm2", |l| &mut l.inertia_kgm2, MAX_INERTIA_KGM2),
    ];
    for (name, pick) in picks {
        for (field, get, max) in fields {
            let with = |v: f64| {
                let mut p = base;
                pick(&mut p).com_m = 0.0; // on the link whatever its length
                *get(pick(&mut p)) = v;
                field_of(&p)
            };
            for ok in [1e-300, max] {
                assert_eq!(with(ok), Ok(()), "{name}.{field} = {ok}");
            }
            for bad in [0.0, -1.0, max.next_up(), f64::NAN, f64::INFINITY] {
                assert_eq!(
                    with(bad),
                    Err(format!("model.{name}.{field}")),
                    "{name}.{field} = {bad}"
                );
            }
        }
        let com = |d: f64| {
            let mut p = base;
            pick(&mut p).com_m = d;
            field_of(&p)
        };
        let mut b = base;
        let len = pick(&mut b).length_m;
        for ok in [0.0, len / 2.0, len] {
            assert_eq!(com(ok), Ok(()), "{name}.com_m = {ok}");
        }
        for bad in [-1e-300, len.next_up(), f64::NAN, f64::INFINITY] {
            assert_eq!(
                com(bad),
                Err(format!("model.{name}.com_m")),
                "{name}.com_m = {bad}"
            );
        }
    }
}

/// The documented plant bounds: 0 ≤ payload ≤ MAX_MASS, 0 ≤ h ≤ L_torso, percentages
/// in ERROR_PCT_RANGE, friction ≥ 0; limits ≥ 0 or inf.
#[test]
fn plant_bounds_are_exact() {
    let mp = ModelParams::default();
    let check = |pp: PlantParams| pp.validate(&mp).map_err(|e| e.field().to_string());
    let base = PlantParams::default();
    for ok in [0.0, MAX_MASS_KG] {
        assert_eq!(
            check(PlantParams {
                payload_kg: ok,
                ..base
            }),
            Ok(())
        );
    }
    for bad in [-1e-300, MAX_MASS_KG.next_up(), f64::NAN, f64::INFINITY] {
        assert_eq!(
            check(PlantParams {
                payload_kg: bad,
                ..base
            }),
            Err("plant.payload_kg".into()),
            "{bad}"
        );
    }
    for ok in [0.0, TORSO.1] {
        assert_eq!(
            check(PlantParams {
                payload_height_m: ok,
                ..base
            }),
            Ok(())
        );
    }
    for bad in [-1e-300, TORSO.1.next_up(), f64::NAN] {
        assert_eq!(
            check(PlantParams {
                payload_height_m: bad,
                ..base
            }),
            Err("plant.payload_height_m".into())
        );
    }
    let (lo, hi) = ERROR_PCT_RANGE;
    assert_eq!((lo, hi), (-90.0, 500.0));
    for k in [0, 2, 4] {
        for ok in [lo, hi] {
            let mut a = base;
            a.mass_error_pct[k] = ok;
            a.inertia_error_pct[k] = ok;
            assert_eq!(check(a), Ok(()));
        }
        for bad in [lo.next_down(), hi.next_up(), f64::NAN] {
            let mut a = base;
            a.mass_error_pct[k] = bad;
            assert_eq!(check(a), Err(format!("plant.mass_error_pct[{k}]")));
            let mut b = base;
            b.inertia_error_pct[k] = bad;
            assert_eq!(check(b), Err(format!("plant.inertia_error_pct[{k}]")));
        }
        for ok in [0.0, 1e4] {
            let mut a = base;
            a.viscous_friction_nms[k] = ok;
            a.coulomb_friction_nm[k] = ok;
            assert_eq!(check(a), Ok(()));
        }
        for bad in [-1e-300, 1e4f64.next_up(), f64::NAN] {
            let mut a = base;
            a.viscous_friction_nms[k] = bad;
            assert_eq!(check(a), Err(format!("plant.viscous_friction_nms[{k}]")));
            let mut b = base;
            b.coulomb_friction_nm[k] = bad;
            assert_eq!(check(b), Err(format!("plant.coulomb_friction_nm[{k}]")));
        }
        for ok in [0.0, 5.0, f64::INFINITY] {
            let mut a = ActuatorParams::default();
            a.torque_limit_nm[k] = ok;
            assert!(a.validate().is_ok());
        }
        for bad in [-1e-300, f64::NAN, f64::NEG_INFINITY] {
            let mut a = ActuatorParams::default();
            a.torque_limit_nm[k] = bad;
            assert_eq!(
                a.validate().unwrap_err().field(),
                format!("actuators.torque_limit_nm[{k}]")
            );
        }
    }
}

/// The documented run bounds: 0 < dt ≤ T_c with at most MAX_SUBSTEPS steps per walking
/// step; 1 ≤ steps ≤ MAX_STEPS; 0 < max speed ≤ MAX_JOINT_SPEED; |q₀| ≤ 360°;
/// |q̇₀| ≤ max speed. dt is rounded down so that a whole number of steps fills T_c.
#[test]
fn run_bounds_are_exact() {
    let tc = 1.0;
    let check = |p: SimParams| p.validate(tc).map_err(|e| e.field().to_string());
    let base = SimParams::default();
    for ok in [tc, 0.001, tc / 1e7] {
        assert_eq!(check(SimParams { dt_s: ok, ..base }), Ok(()), "dt = {ok}");
    }
    for bad in [0.0, -0.001, tc.next_up(), f64::NAN] {
        assert_eq!(
            check(SimParams { dt_s: bad, ..base }),
            Err("simulation.dt_s".into()),
            "dt = {bad}"
        );
    }
    for ok in [1, MAX_STEPS] {
        assert_eq!(check(SimParams { steps: ok, ..base }), Ok(()));
    }
    for bad in [0, MAX_STEPS + 1] {
        assert_eq!(
            check(SimParams { steps: bad, ..base }),
            Err("simulation.steps".into())
        );
    }
    let speed = |v: f64| {
        let mut p = base;
        p.max_joint_speed_radps = v;
        check(p)
    };
    assert_eq!(speed(MAX_JOINT_SPEED_RADPS), Ok(()));
    for bad in [0.0, -1.0, MAX_JOINT_SPEED_RADPS.next_up(), f64::NAN] {
        assert_eq!(
            speed(bad),
            Err("simulation.max_joint_speed_radps".into()),
            "{bad}"
        );
    }
    for k in [0, 4] {
        for ok in [MAX_INITIAL_ANGLE_DEG, -MAX_INITIAL_ANGLE_DEG] {
            let mut p = base;
            p.initial_q_deg[k] = ok;
            assert_eq!(check(p), Ok(()));
        }
        for bad in [MAX_INITIAL_ANGLE_DEG.next_up(), f64::NAN, f64::INFINITY] {
            let mut p = base;
            p.initial_q_deg[k] = bad;
            assert_eq!(check(p), Err(format!("simulation.initial_q_deg[{k}]")));
        }
        for ok in [100.0, -100.0] {
            let mut p = base;
            p.initial_q_dot_radps[k] = ok;
            assert_eq!(check(p), Ok(()));
        }
        for bad in [100f64.next_up(), -100f64.next_up(), f64::NAN] {
            let mut p = base;
            p.initial_q_dot_radps[k] = bad;
            assert_eq!(
                check(p),
                Err(format!("simulation.initial_q_dot_radps[{k}]"))
            );
        }
    }
    // a whole number n of steps fills T_c, with the dt used at most the one asked for
    for (t, dt) in [
        (1.0, 0.001),
        (1.0, 0.003),
        (0.7, 0.0001),
        (2.0, 2.0),
        (1.0, 0.3),
    ] {
        let n = substeps_per_step(t, dt);
        assert!(
            t / n as f64 <= dt * (1.0 + 1e-12),
            "T = {t}, dt = {dt}: n = {n}"
        );
        assert!(
            n == 1 || t / (n - 1) as f64 > dt,
            "T = {t}, dt = {dt}: n = {n} is not the least"
        );
    }
    // absurd values saturate instead of overflowing or wrapping
    assert_eq!(substeps_per_step(1.0, 1e-300), usize::MAX);
    assert_eq!(substeps_per_step(1.0, 0.0), usize::MAX);
    assert_eq!(substeps_per_step(1.0, f64::NAN), 1);
    assert_eq!(substeps_per_step(1.0, 1e300), 1);
}

/// A new run length and divergence bound are both taken, and a bad one is refused
/// with the field, keeping the old.
#[test]
fn run_limits_are_set_together_and_checked() {
    let config = gaitlab_sim::Config::default();
    let mut sim = gaitlab_sim::Simulation::from_config(&config).unwrap();
    sim.set_run_limits(7, 123.0).unwrap();
    assert_eq!(
        (sim.params().steps, sim.params().max_joint_speed_radps),
        (7, 123.0)
    );
    assert_eq!(sim.params().dt_s, config.simulation.dt_s, "dt is kept");
    let e = sim.set_run_limits(0, 50.0).unwrap_err();
    assert!(e.field().contains("steps"), "{e}");
    assert_eq!(sim.params().steps, 7);
}
