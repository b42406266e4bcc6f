//! The plant moves by its own equations of motion, and replaced models are rechecked.

use super::*;
use gaitlab_sim::closed_loop::StageInput;

fn payload_plant() -> PlantParams {
    PlantParams {
        payload_kg: 8.0,
        payload_height_m: 0.6,
        ..PlantParams::default()
    }
}

/// Whatever the loop's shortcuts, the plant moves by its own equations of motion
/// (eq. 7): q̈ = D_q,plant⁻¹(τ + τ_dist + τ_f − C_q q̇ − G_q), with the applied τ the
/// law's clamped to ±limit, friction −b q̇ − c sgn q̇; and the loop's energy is the
/// plant's K + P. A plant that is not the controller's model (other links, other
/// gravity) is never taken for it.
#[test]
fn the_plant_obeys_its_own_equations_of_motion() {
    let q = [-0.2, 0.3, -0.4, -0.2, 0.3];
    let q_dot = [0.5, -1.0, 0.0, 1.5, -2.0];
    let r = reference();
    let t = 0.37;
    let e_int = [0.01, -0.02, 0.0, 0.03, 0.01];
    let mp = ModelParams::default();
    let heavier = payload_plant().build(&mp).unwrap();
    let moon = ModelParams {
        gravity_mps2: 1.62,
        ..mp
    }
    .build()
    .unwrap();
    let friction = PlantParams {
        viscous_friction_nms: [0.3, 0.0, 1.0, 0.2, 0.5],
        coulomb_friction_nm: [1.0, 2.0, 0.5, 0.0, 1.5],
        ..PlantParams::default()
    };
    let limits = ActuatorParams {
        torque_limit_nm: [30.0, f64::INFINITY, 5.0, 10.0, 2.0],
        ..ActuatorParams::default()
    };
    let free = ActuatorParams::default();
    let on = DisturbanceParams::paper_case2();
    let off = DisturbanceParams::default();
    let cases: [(
        &str,
        BipedModel,
        PlantParams,
        ActuatorParams,
        DisturbanceParams,
        bool,
    ); 6] = [
        ("nominal", model(), PlantParams::default(), free, off, true),
        ("payload", heavier, payload_plant(), free, on, false),
        ("gravity", moon, PlantParams::default(), free, on, false),
        ("friction", model(), friction, free, on, true),
        ("limits", model(), friction, limits, on, true),
        (
            "payload limits",
            payload_plant().build(&mp).unwrap(),
            payload_plant(),
            limits,
            off,
            false,
        ),
    ];
    for kind in ControllerKind::ALL {
        for actuated in [true, false] {
            let c = ControllerParams {
                kind,
                ankle_actuated: actuated,
                ..ControllerParams::default()
            };
            let unlimited = nominal(c).evaluate(t, &r, &q, &q_dot, &e_int).tau;
            for (name, plant, pp, act, dist, same) in cases.clone() {
                let l = lp(c, plant.clone(), dist, pp, act);
                assert_eq!(l.plant_is_model(), same, "{name}");
                let ev = l.evaluate(t, &r, &q, &q_dot, &e_int);
                let what = format!("{kind:?} actuated={actuated} {name}");
                // the applied torque: the law's, clamped
                for i in 0..N {
                    let lim = act.torque_limit_nm[i];
                    assert_eq!(ev.tau[i], unlimited[i].clamp(-lim, lim), "{what} τ{i}");
                    assert_eq!(ev.saturated[i], unlimited[i].abs() > lim, "{what} sat{i}");
                }
                let fric: [f64; N] = std::array::from_fn(|i| {
                    -pp.viscous_friction_nms[i] * q_dot[i]
                        - pp.coulomb_friction_nm[i] * sgn(q_dot[i])
                });
                assert_all_close(&format!("{what} friction"), &ev.friction, &fric, 1e-14);
                let applied: [f64; N] =
                    std::array::from_fn(|i| ev.tau[i] + ev.disturbance[i] + ev.friction[i]);
                let want = plant.forward_dynamics_q(&q, &q_dot, &applied).unwrap();
                assert_all_close(
                    &format!("{what} q̈"),
                    &l.accelerations(&ev).unwrap(),
                    &want,
                    1e-9,
                );
                let (stage, sat) = l
                    .stage_accelerations(&StageInput {
                        t_s: t,
                        r: &r,
                        q: &q,
                        q_dot: &q_dot,
                        e_int: &e_int,
                        estimate: &l.initial_estimate(),
                    })
                    .unwrap();
                assert_all_close(&format!("{what} stage q̈"), &stage, &want, 1e-9);
                assert_eq!(sat, ev.saturated, "{what}");
                let energy = plant.total_energy_q(&q, &q_dot);
                assert!(close(l.energy(&ev), energy, 1e-12), "{what} energy");
            }
        }
    }
}

/// Replacing the models re-decides whether the plant is the controller's model.
#[test]
fn set_models_rechecks_the_plant() {
    let mut l = nominal(ControllerParams::default());
    assert!(l.plant_is_model());
    let heavier = payload_plant().build(&ModelParams::default()).unwrap();
    l.set_models(model(), heavier.clone());
    assert!(!l.plant_is_model());
    let q = [-0.2, 0.3, -0.4, -0.2, 0.3];
    let q_dot = [0.5, -1.0, 0.2, 1.5, -2.0];
    let ev = l.evaluate(0.0, &reference(), &q, &q_dot, &[0.0; N]);
    let want = heavier.forward_dynamics_q(&q, &q_dot, &ev.tau).unwrap();
    assert_all_close("q̈", &l.accelerations(&ev).unwrap(), &want, 1e-9);
    l.set_models(heavier.clone(), heavier);
    assert!(l.plant_is_model());
}
